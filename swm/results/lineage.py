"""What each rendered number was computed from, recorded by the code that computes it.

While ``Lineage.number`` (or ``cell``, ``series``) computes a number, every field a metric
record hands out is noted with its file and seed; the number is kept under its name (a table
cell and a figure's series as ``key(row, col)`` in plain text, a macro by its name) with its
operation and printed text. ``write`` saves it beside the artifact as ``ARTIFACT.lineage.json``
with the artifact's sha256 and each table cell's line, which ``swm audit`` reads.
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

    @contextmanager
    def _reading(self) -> Iterator[list[dict]]:
        """The reads of the block; a failure (a missing input) propagates and keeps nothing."""
        outer, self._reads = self._reads, []
        reads = self._reads
        try:
            yield reads
        finally:
            self._reads = outer
        if outer is not None:  # a number computed inside another: its reads belong to both
            outer.extend(r for r in reads if r not in outer)

    def number(self, name: str, op: str, compute: Callable[[], object], fmt: Callable[[object], str] = str, **where):
        """Run ``compute`` noting its reads, keep ``name`` with the text ``fmt`` gives its value."""
        with self._reading() as reads:
            value = compute()
        self.numbers[name] = {**where, "op": op, "text": fmt(value), "reads": reads}
        return value

    @contextmanager
    def cell(self, row: str, col: str, op: str) -> Iterator[Cell]:
        """Compute a table cell in the ``with`` block, noting its reads; kept with the text the
        block set, and placed in its row by ``row``."""
        found = Cell(row, col)
        with self._reading() as reads:
            yield found
        self.numbers[key(row, col)] = {"row": row, "col": col, "op": op, "text": found.text, "reads": reads}

    def derived(self, name: str, op: str, text: str, parts: list[str]) -> None:
        """A number made from numbers already kept (a range over N): their reads, in order."""
        reads = []
        for part in parts:
            reads += [r for r in self.numbers[part]["reads"] if r not in reads]
        self.numbers[name] = {"op": op, "text": text, "of": parts, "reads": reads}

    def row(self, name: str, cells: list) -> list[str]:
        """The texts of a table row: strings as they are, each ``Cell`` of row ``name`` given its column."""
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
        """The sidecar of ``artifact`` as saved."""
        data = Path(artifact).read_bytes()
        if self.rows:
            self.locate(data.decode())
        record = {
            "artifact": artifact,
            "sha256": hashlib.sha256(data).hexdigest(),
            "numbers": dict(sorted(self.numbers.items())),
        }
        write_text(sidecar(artifact), dumps(record))
