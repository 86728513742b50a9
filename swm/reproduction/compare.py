"""Verb `compare`: the paper's reported numbers beside ours, a table per paper table. A row names a
metric field of a model (ours: mean ± sample std over the paper's seeds) or a macro of numbers.tex;
a cell we did not run shows "--": the comparison never fills a gap."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache, partial
from pathlib import Path
from typing import Callable

import yaml

import swm.schema
from swm.errors import ArtifactError, PipelineError
from swm.provenance import latex_header
from swm.results import macros as numbers, verb  # numbers.tex's macros
from swm.results.latex import fixed, mean_std, pm, row, table, tabular
from swm.results.lineage import MEAN_STD, Lineage, plain
from swm.results.load import Metrics, episodes_phrase, load, split_phrase

UNWRAPPED = {f"l2.{k}": f"l2_unwrapped_yaw.{k}" for k in ("overall", "changed", "mover")}
YAW_KINDS = ("onestep", "rollout")  # the kinds whose records carry the unwrapped-yaw variant
# what each says of the unwrapped variant: the released code leaves yaw unwrapped in its
# one-step metric only (its rollout wraps it; docs/authors-definitions.md)
UNWRAPPED_NOTE = {"onestep": "as the released code scores it", "rollout": "which the released rollout does not do"}


def kind(group: dict) -> str:
    """The metric kind of a paper group's rows (planning: a row's model is a condition)."""
    return group.get("kind", "onestep")


ROW = "a row needs label, model, field, values or label, macro (with values per N or one value)"
SEEDS = {"type": "array", "items": {"type": "integer"}, "message": "seeds are a list of seeds, not {value}"}
PAPER_SCHEMA = {
    "type": "array",
    "message": "the paper's numbers are a list of tables",
    "items": {
        **swm.schema.exactly(
            ("table", "seeds", "rows"), ("kind", "horizon", "note"), "a table needs table, seeds, rows"
        ),
        "properties": {
            "table": {"type": "string"},
            "seeds": {"anyOf": [{"const": "all"}, SEEDS], "message": "a table's seeds are all or a list of seeds"},
            "kind": {"type": "string"},
            "horizon": {"type": "integer"},
            "note": {"type": "string"},
            "rows": {
                "type": "array",
                "items": {
                    "if": {"required": ["macro"]},
                    "then": swm.schema.exactly(
                        ("label", "macro"), ("values", "value", "digits", "seeds", "episodes"), ROW
                    ),
                    "else": swm.schema.exactly(
                        ("label", "model", "field", "values"), ("digits", "seeds", "episodes"), ROW
                    ),
                    "properties": {"seeds": SEEDS, "values": {"type": "object"}},
                },
            },
        },
    },
}


def read_paper(path: str) -> list[dict]:
    try:
        groups = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise ArtifactError(f"{path}: not a readable paper-numbers file ({err})") from None
    try:
        swm.schema.check(groups, _paper_checker(), path)
    except PipelineError as err:
        raise ArtifactError(str(err)) from None
    return groups


@cache
def _paper_checker():
    return swm.schema.validator(PAPER_SCHEMA)


def reads(groups: list[dict]) -> tuple[set[tuple[str, str]], bool]:
    """The (metric kind, model) of every field row, and whether a row reads numbers.tex's macros."""
    fields = {(kind(group), spec["model"]) for group in groups for spec in group["rows"] if "macro" not in spec}
    return fields, any("macro" in spec for group in groups for spec in group["rows"])


@dataclass(frozen=True)
class Compared:
    table: str
    label: str
    n: int | None  # None: a number over all object counts
    paper: float
    read: Callable[[], list[float] | None]  # ours per seed; one derived value for a macro row; None: not run
    read_unwrapped: Callable[[], list[float] | None] | None = None
    op: str = MEAN_STD
    fmt: str | None = None  # a macro's format (numbers.FORMATS); None: mean +- std of a field
    digits: int = 3  # of a field row's numbers (a row's `digits`, e.g. 2 for a success rate)

    @property
    def ours(self) -> list[float] | None:
        return self.read()

    @property
    def unwrapped(self) -> list[float] | None:
        return None if self.read_unwrapped is None else self.read_unwrapped()


def ours(m: Metrics, group: dict, model: str, n: int, field: str, seeds: list[int]) -> list[float] | None:
    """Our values over ``seeds``, or None when one was not run or has no value (no episode solved)."""
    records = {r.seed: r for r in m.records.get((kind(group), model, n), [])}
    if not all(s in records for s in seeds):
        return None
    values = [records[s].get(field) for s in seeds]
    if "horizon" in group:
        values = [v[records[s].get("horizon").index(group["horizon"])] for s, v in zip(seeds, values)]
    return None if None in values else [float(v) for v in values]


def data_phrase(group: dict, m: Metrics) -> str:
    """What the group's numbers were measured on, as the records of its kind say."""
    found = [r for (k, _, _), records in m.records.items() if k == kind(group) for r in records]
    if kind(group) == "rollout":
        return f"held-out trajectories, horizon {group['horizon']}"
    if kind(group) == "planning":
        return episodes_phrase(found, "planning episodes") if found else "planning episodes"
    return split_phrase(found)


def seeds_of(group: dict, all_seeds: list[int], spec: dict | None = None) -> list[int]:
    """The seeds of a group, or of one of its rows when the row names its own."""
    if spec is not None and "seeds" in spec:
        return spec["seeds"]
    return all_seeds if group["seeds"] == "all" else group["seeds"]


def over(seeds: list[int]) -> str:
    return f"{MEAN_STD} {', '.join(map(str, seeds))}" if len(seeds) > 1 else f"the value of seed {seeds[0]}"


class Derived(dict):
    """numbers.tex's macros per seed set, computed once for all rows under a lineage of their own."""

    def __init__(self, m: Metrics, cfg: dict, macros_file: str) -> None:
        super().__init__()
        self.m, self.cfg, self.macros_file = m, cfg, macros_file

    def __missing__(self, seeds: tuple) -> numbers.Macros:
        self[seeds] = numbers.compute(self.m.of_seeds(list(seeds), Lineage()), self.cfg, self.macros_file)
        return self[seeds]


def macro_cells(m: Metrics, group: dict, spec: dict, cfg: dict, derived: Derived):
    """A macro row's cells, per N or once."""
    seeds = tuple(seeds_of(group, cfg["seeds"], spec))
    macros = derived[seeds]
    points = sorted(spec["values"].items()) if "values" in spec else [(None, spec["value"])]
    for n, paper in points:
        name = spec["macro"] + ("" if n is None else numbers.n_word(int(n)))
        fmt, value = macros.values.get(name, (None, None))

        def read(name=name, value=value) -> list[float] | None:
            if value is None:
                return None
            m.lineage.replay(macros.lineage.numbers[name]["reads"])
            return [value]

        op = f"numbers.tex's \\{name} over seeds {', '.join(map(str, seeds))}"
        if name in macros.lineage.numbers:
            op += f": {macros.lineage.numbers[name]['op']}"
        yield Compared(
            group["table"], spec["label"], None if n is None else int(n), float(paper), read, op=op, fmt=fmt or "value"
        )


def field_cells(m: Metrics, group: dict, spec: dict, cfg: dict, derived: Derived):
    seeds, field = seeds_of(group, cfg["seeds"], spec), spec["field"]
    for n, paper in sorted(spec["values"].items()):
        read = partial(ours, m, group, spec["model"], int(n), field, seeds)
        alt = partial(ours, m, group, spec["model"], int(n), UNWRAPPED[field], seeds) if field in UNWRAPPED else None
        op, digits = f"{field}: {over(seeds)}", spec.get("digits", 3)
        yield Compared(group["table"], spec["label"], int(n), float(paper), read, alt, op=op, digits=digits)


def comparisons(m: Metrics, groups: list[dict], cfg: dict, macros_file: str):
    derived = Derived(m, cfg, macros_file)
    for group in groups:
        for spec in group["rows"]:
            yield from (macro_cells if "macro" in spec else field_cells)(m, group, spec, cfg, derived)


def short(table: str) -> str:
    """'Table I (headline)' -> 'Table I'"""
    return table.split(" (")[0]


def key(table: str) -> str:
    """'Table I (headline)' -> 'tableiheadline': its label, and the name the document sets it by."""
    return "".join(c for c in table.lower() if c.isalnum())


# Each paper table is set as \swmcompared{key}{table}: as it is where the file is input alone;
# the reproduction document defines it to keep each table for the part of the paper it belongs to.
SET_AS = "\\providecommand{\\swmcompared}[2]{#2}"


def shown(m: Metrics, name: str, cell: Compared, yaw: bool) -> list:
    """The row ``name``: quantity, N, paper, ours, ours unwrapped (with yaw), ours - paper, with lineage."""
    bare = numbers.FORMATS[cell.fmt][0] if cell.fmt else (lambda x: fixed(x, cell.digits))
    cells = [cell.label, "all" if cell.n is None else str(cell.n)]
    with m.lineage.cell(name, "paper", "the paper's reported value, from the --paper file") as paper:
        paper.text = bare(cell.paper)
    cells.append(paper)
    with m.lineage.cell(name, "ours", cell.op) as ours:  # each cell reads ours itself: its lineage
        found = cell.ours
        if found is None:
            ours.text = "--"
        else:
            ours.text = numbers.macro_text(cell.fmt, found[0]) if cell.fmt else f"${pm(found, cell.digits)}$"
    cells.append(ours)
    if yaw:
        with m.lineage.cell(name, "ours, yaw unwrapped", f"{cell.op}, yaw unwrapped") as unwrapped:
            values = cell.unwrapped
            unwrapped.text = f"${pm(values)}$" if values else "--"
        cells.append(unwrapped)
    with m.lineage.cell(name, "ours - paper", "the mean of ours minus the paper's value") as diff:
        found = cell.ours
        diff.text = bare(mean_std(found)[0] - cell.paper) if found else "--"
    cells.append(diff)
    return m.lineage.row(name, cells)


def comparison_text(cells: list[Compared], groups: list[dict], all_seeds: list[int], prov: dict, m: Metrics) -> str:
    """The comparison tables, each cell in ``m``'s lineage as row ``Table I: sparse F1, N=3``."""
    out = [latex_header(prov), SET_AS]
    for group in groups:
        items = [c for c in cells if c.table == group["table"]]
        seeds, note = seeds_of(group, all_seeds), group.get("note")
        yaw = kind(group) in YAW_KINDS
        where = data_phrase(group, m)
        head = ["quantity", "$N$", "paper", "ours", *(["ours, yaw unwrapped"] if yaw else []), "ours $-$ paper"]
        own = any("seeds" in spec for spec in group["rows"])
        spread = (
            f"mean $\\pm$ sample std over seeds {', '.join(map(str, seeds))}" if len(seeds) > 1 else f"seed {seeds[0]}"
        )
        caption = (
            f"{group['table']}: the paper's value beside ours ({spread}"
            + (", or the seeds a row names" if own else "")
            + (f", {where}" if where else "")
            + (f"; yaw error wrapped, and for $L_2$ also unwrapped, {UNWRAPPED_NOTE[kind(group)]})" if yaw else ")")
            + (f"; {note}." if note else ".")
        )
        label = f"tab:compare-{key(group['table'])}"
        body = [
            row(shown(m, f"{short(c.table)}: {plain(c.label)}, N={'all' if c.n is None else c.n}", c, yaw))
            for c in items
        ]
        columns = tabular("@{}l" + "c" * (len(head) - 1) + "@{}", [row(head)], body)
        out.append(
            f"\\swmcompared{{{key(group['table'])}}}{{%\n" + table(columns, caption, label, size="\\scriptsize") + "}"
        )
    return "\n".join(out)


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, Lineage]:
    groups = read_paper(args["paper"])
    m = load(args["metrics"], context="compare")
    compared = list(comparisons(m, groups, cfg, args["macros"]))
    return comparison_text(compared, groups, cfg["seeds"], prov(), m), m.lineage


def summary(args: dict, text: str, lineage: Lineage) -> str:
    ours = [e["text"] for e in lineage.numbers.values() if e.get("col") == "ours"]
    return f"{len(ours)} cells, {ours.count('--')} not run"


ARGUMENTS = verb.arguments(
    files=("metrics", "metric JSON files (those of the paper's cells and of numbers.tex)"),
    paper="YAML of the paper's reported numbers",
    macros="the macros file (workflow/reference/macros.yaml), for the macro rows",
    out="LaTeX file to write",
    config='JSON: {"seeds": [...], "objects": [...], "fractions": {...}}: the seeds "all" means, and '
    "numbers.tex's slice for macro rows",
)
CONTRACT = verb.rendering(ARGUMENTS, rendered, summary, "paper", "macros")
