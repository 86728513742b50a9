"""The numbers of a rendered artifact: found by name in its lineage, read back from its text,
and re-derived from the metric files through the verb that made them.

A number is a table's cell, a figure's series or a macro (``kind``). A figure prints no text
of its series: what it plots is what its lineage recorded, as long as the PDF is the one the
lineage hashed (``Chain.lineage`` checks that), so its recompute compares recorded and
recomputed."""

from __future__ import annotations

import difflib
from pathlib import Path

from swm import provenance
from swm.verbs import contract
from swm.errors import ArtifactError, PipelineError
from swm.io import read_json
from swm.results.lineage import SUFFIX, sidecar

TABLES = Path("tables")


def lineage_of(artifact: str) -> dict:
    side = sidecar(artifact)
    if not Path(side).is_file():
        raise ArtifactError(f"{side}: not found; {artifact} has no lineage of its numbers")
    return read_json(side, required=("numbers",))["numbers"]


def find_macro(name: str) -> tuple[str, str]:
    """(artifact, macro) of a macro name with or without its backslash (case ignored if
    nothing matches exactly)."""
    name = name.lstrip("\\")
    sides = sorted(TABLES.glob(f"*{SUFFIX}"))
    for exact in (True, False):
        for side in sides:
            artifact = str(side)[: -len(SUFFIX)]
            for found in read_json(side).get("numbers", {}):
                if found == name if exact else found.lower() == name.lower():
                    return artifact, found
    raise PipelineError(f"'{name}' is neither a file nor a macro of any lineage under {TABLES}/")


def select(artifact: str, numbers: dict, row: str | None, col: str | None) -> list[str]:
    """The cells of a row and/or column (plain text, spaces and case ignored); a name that
    matches nothing fails listing the nearest rows, or the columns there are."""

    def squash(text: str) -> str:
        return "".join(text.split()).lower()

    def same(a: str | None, b: str | None) -> bool:
        return b is None or (a is not None and squash(a) == squash(b))

    placed = [(name, e) for name, e in numbers.items() if "row" in e]
    chosen = [name for name, e in placed if same(e["row"], row) and same(e["col"], col)]
    if chosen:
        return chosen
    if not placed:
        raise PipelineError(f"{artifact} has no cells or series (a macro is named on its own: audit '\\Name')")
    rows = list(dict.fromkeys(e["row"] for _, e in placed))
    if row is not None and not any(same(r, row) for r in rows):
        near = difflib.get_close_matches(row, rows, n=5, cutoff=0)
        raise PipelineError(
            f"{artifact}: no row {row!r} among {len(rows)} rows; the nearest: "
            + ", ".join(f"--row '{r}'" for r in near)
        )
    cols = list(dict.fromkeys(e["col"] for _, e in placed if same(e["row"], row)))
    raise PipelineError(
        f"{artifact}: no column {col!r}"
        + (f" in row {row!r}" if row else "")
        + "; columns: "
        + ", ".join(f"--col '{c}'" for c in cols)
    )


def kind(entry: dict) -> str:
    """'cell' of a table (it has a column in its row), 'series' of a figure, or 'macro'."""
    if "row" not in entry:
        return "macro"
    return "cell" if "column" in entry else "series"


def printed(artifact: str, name: str, entry: dict) -> str | None:
    """The text the artifact shows for a number now: its cell at the recorded line and column,
    its macro's body, or a series' recorded text."""
    if kind(entry) == "series":
        return entry["text"]
    lines = Path(artifact).read_text().splitlines()
    if kind(entry) == "cell":
        if entry["line"] >= len(lines):
            return None
        cells = lines[entry["line"]].removesuffix(" \\\\").split(" & ")
        return cells[entry["column"]] if entry["column"] < len(cells) else None
    found = [ln for ln in lines if ln.startswith(f"\\newcommand{{\\{name}}}{{")]
    if not found:
        return None
    return found[0][len(f"\\newcommand{{\\{name}}}{{") : -1]


def recompute(artifact: str, names: list[str], numbers: dict) -> list[dict]:
    """Each number as printed, as its lineage recorded it, and as the verb computes it from
    the metric files now; ``ok`` when all three agree."""
    record = provenance.read(artifact)
    rebuild = getattr(contract(record["verb"]), "rebuild", None)
    if rebuild is None:
        raise PipelineError(f"{artifact}: its verb '{record['verb']}' cannot recompute its numbers")
    try:
        fresh = rebuild(record)[1].numbers
        why = None
    except PipelineError as err:
        fresh, why = {}, str(err)
    out = []
    for name in names:
        shown = printed(artifact, name, numbers[name])
        now = fresh.get(name, {}).get("text")
        out.append(
            {
                "name": name,
                "printed": shown,
                "recorded": numbers[name]["text"],
                "recomputed": now,
                "ok": shown == numbers[name]["text"] == now,
                **({"error": why} if why else {}),
            }
        )
    return out


def describe(artifact: str, check: dict, entry: dict) -> str:
    """A failed recompute as a stale link."""
    what = f"{artifact}: {label(check['name'], entry)} {shows(entry)} {check['printed']!r}"
    if check["recomputed"] is None:
        return f"{what} but cannot be recomputed from its metric files ({check.get('error', 'not computed')})"
    return f"{what} but its metric files give {check['recomputed']!r}"


def label(name: str, entry: dict) -> str:
    """``cell --row 'N=3' --col 'sparse F1'``, ``series --row ... --col ...`` or ``\\Macro``."""
    if kind(entry) == "macro":
        return f"\\{name}"
    return f"{kind(entry)} --row '{entry['row']}' --col '{entry['col']}'"


def shows(entry: dict) -> str:
    return "plots" if kind(entry) == "series" else "prints"


def reads_by_file(entry: dict) -> dict[str, list[dict]]:
    out: dict[str, list[dict]] = {}
    for r in entry["reads"]:
        out.setdefault(r["file"], []).append(r)
    return out
