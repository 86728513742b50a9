"""What each rendered number was computed from, recorded by the code that computes it.

A render verb computes every cell, macro or plotted series inside ``Lineage.number``: while
it runs, every field a metric record hands out (``Record.get``, through ``Metrics``) is noted
with its file and seed, and the number is kept under its name with the operation that made
it and the text it printed (for a series, a line of the values it plotted). The verb writes
the result beside its artifact as ``ARTIFACT.lineage.json`` (``sidecar``), with the sha256
of the artifact's bytes, which ``swm audit`` reads without re-running the render.

Names: a table cell is (row, column) in plain text (``N=3``, ``sparse F1``), a figure's
series (panel, series) the same way (``(a) rollout N=3``, ``sparse``; ``Lineage.series``),
a macro its macro name. Table rows are recorded with their LaTeX line, so ``locate`` can
place each cell at its line and column of the finished file, where the audit reads the
printed text; a series has no place in its PDF, whose hash stands for what it plots.
"""

from __future__ import annotations

import hashlib
import re
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

from swm.io import dumps, write_text
from swm.results import latex

SUFFIX = ".lineage.json"
MEAN_STD = "mean ± sample std over seeds"


def sidecar(artifact: str) -> str:
    return artifact + SUFFIX


def key(row: str, col: str) -> str:
    """The name a table cell or a figure's series is kept under."""
    return f"{row} | {col}"


GREEK = r"\\(alpha|beta|gamma|delta|Delta|epsilon|lambda|mu|sigma|tau)(?![a-zA-Z])"


def plain(latex: str) -> str:
    """A cell or head as plain text: '\\textbf{sparse}' -> 'sparse', '$L_2$' -> 'L2',
    '$\\lambda_s{=}0$' -> 'lambda_s=0'."""
    text = re.sub(GREEK, r"\1", latex)
    text = re.sub(r"\\[a-zA-Z]+\*?(\[[^]]*\])?", "", text)
    text = re.sub(r"\\([%&#_])", r"\1", text)
    text = re.sub(r"_(?=\{?\d)", "", text)  # a numeric subscript joins its symbol; lambda_s keeps its _
    text = re.sub(r"[{}$~]|\\[,;! ]", lambda m: " " if m[0] in ("~", "\\,", "\\ ") else "", text)
    return " ".join(text.split())


def operation(text: str):
    """Attach the description of how a value is computed to the function computing it."""

    def attach(fn):
        fn.op = text
        return fn

    return attach


@dataclass
class Cell:
    """A table cell computed under ``Lineage.cell``: the code inside sets its ``text``."""

    row: str
    col: str
    text: str = ""


class Lineage:
    def __init__(self) -> None:
        self.numbers: dict[str, dict] = {}
        self.rows: list[tuple[str, list[dict]]] = []  # (LaTeX row, its cells) in body order
        self._reads: list[dict] | None = None

    def note(self, path: str, field: str, seed, value) -> None:
        """A field a record handed out; kept only while a number is being computed."""
        if self._reads is not None:
            read = {"file": path, "field": field, "seed": seed}
            if isinstance(value, (int, float, str, bool)) or value is None:
                read["value"] = value
            if read not in self._reads:
                self._reads.append(read)

    def replay(self, reads: list[dict]) -> None:
        """Reads noted under another lineage (a number computed once for several cells), noted
        here for the number being computed."""
        if self._reads is not None:
            self._reads.extend(r for r in reads if r not in self._reads)

    def number(self, name: str, op: str, compute: Callable[[], object], fmt: Callable[[object], str] = str, **where):
        """Run ``compute`` noting its reads, keep ``name`` with the text ``fmt`` gives its value.
        A failure (a missing input) keeps nothing and propagates."""
        outer, self._reads = self._reads, []
        try:
            value = compute()
            reads = self._reads
        finally:
            self._reads = outer
        text = fmt(value)
        if outer is not None:  # a number computed inside another: its reads belong to both
            outer.extend(r for r in reads if r not in outer)
        self.numbers[name] = {**where, "op": op, "text": text, "reads": reads}
        return value

    @contextmanager
    def cell(self, row: str, col: str, op: str) -> Iterator[Cell]:
        """Compute a table cell in the ``with`` block, noting its reads; it is kept as (``row``,
        ``col``) with the text the block set, and placed in its row by ``row``. A failure (a
        missing input) keeps nothing and propagates."""
        found = Cell(row, col)
        outer, self._reads = self._reads, []
        try:
            yield found
            reads = self._reads
        finally:
            self._reads = outer
        if outer is not None:
            outer.extend(r for r in reads if r not in outer)
        self.numbers[key(row, col)] = {"row": row, "col": col, "op": op, "text": found.text, "reads": reads}

    def derived(self, name: str, op: str, text: str, parts: list[str]) -> None:
        """A number made from numbers already kept (a range over N): their reads, in order."""
        reads = []
        for part in parts:
            reads += [r for r in self.numbers[part]["reads"] if r not in reads]
        self.numbers[name] = {"op": op, "text": text, "of": parts, "reads": reads}

    def row(self, name: str, cells: list) -> list[str]:
        """The texts of a table row: strings as they are, each ``Cell`` (computed under
        ``cell`` with row ``name``) given its column; the row is placed in the finished file by
        ``locate``."""
        out, kept = [], []
        for i, c in enumerate(cells):
            if isinstance(c, Cell):
                assert c.row == name, f"cell of row {c.row!r} in row {name!r}"
                entry = self.numbers[key(name, c.col)]
                entry["column"] = i
                out.append(entry["text"])
                kept.append(entry)
            else:
                out.append(c)
        self.rows.append((latex.row(out), kept))
        return out

    def series(self, panel: str, name: str, op: str, compute: Callable[[], object], fmt: Callable[[object], str]):
        """A plotted series, kept as (``panel``, ``name``) with ``fmt``'s line of what it plots."""
        return self.number(key(panel, name), op, compute, fmt, row=panel, col=name)

    def locate(self, text: str) -> None:
        """Give each table cell the line of ``text`` its row is on (rows matched in order)."""
        lines, at = text.splitlines(), 0
        for line, cells in self.rows:
            at = lines.index(line, at)
            for c in cells:
                c["line"] = at
            at += 1

    def write(self, artifact: str) -> None:
        """The sidecar of ``artifact`` as saved: the hash of its bytes and, for a table, the
        line of each cell."""
        data = Path(artifact).read_bytes()
        if self.rows:
            self.locate(data.decode())
        record = {
            "artifact": artifact,
            "sha256": hashlib.sha256(data).hexdigest(),
            "numbers": dict(sorted(self.numbers.items())),
        }
        write_text(sidecar(artifact), dumps(record))
