"""numbers.tex's macros: a LaTeX macro for every number the paper's text quotes, of the
metrics in one store, as the ``numbers`` verb writes them and the comparison and the claims'
causes look them up.

The macros are data, ``FILE``, each a quantity of ``swm.results.quantities``; those named
from the study's settings (the sparsity sweep, the sample-efficiency fractions) are spelt
here. A per-N macro ends in its count spelt digit by digit (``\\SparseLtwoNThree``); a
model's or a condition's stem is spelt from its name (``macro_stem``); ``\\<A><B><Metric>Ratio``
is B / A, how many times A beats B. A ranged quantity also gets ``...Min``, ``...Max`` and
``...Range``, only when every expected N (config ``objects``, else every N present) has a
value. A macro whose inputs are absent is not written; a ``% skipped`` line names what is
missing. Values are means over seeds, or ratios or differences of those means.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import yaml

import swm.schema
from swm import codegraph
from swm.errors import PipelineError
from swm.results.conditions import BESIDE, CONDITIONS, table_conditions, unstyled
from swm.results.latex import fixed, integer, pm
from swm.results.lineage import Lineage
from swm.results.load import Metrics, ablation_groups
from swm.results.quantities import EVERY, F1, MEAN, mean, parse, percent, percent_of

FILE = "workflow/reference/macros.yaml"  # under the tree that holds the swm package
DIGITS = ("Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine")  # macro names are letters
COUNTS = range(1, 13)  # every object count a study may take (the config schema's ``objects``)


def macro_stem(name: str) -> str:
    """Its words capitalised, digits spelt, the rest dropped (``linear_v2`` -> ``LinearVTwo``)."""
    return "".join(
        DIGITS[int(part)] if part.isdigit() else part.capitalize() for part in re.findall(r"[A-Za-z]+|\d", name)
    )


def spelt(n: int) -> str:
    return "".join(DIGITS[int(d)] for d in str(n))


def n_word(n: int) -> str:
    return "N" + spelt(n)


# format name -> (decimals of the bare number, None: an integer; suffix of a single value or a range)
STYLES = {
    "value": (3, ""),
    "rate": (2, ""),  # a success rate over 20 episodes: two digits are exact
    "steps": (1, ""),
    "seconds": (3, ""),
    "ms": (2, ""),
    "count": (None, ""),
    "times": (1, "\\ensuremath{\\times}"),  # a ratio, shown as how many times
    "percent": (0, "\\%"),
    "percent2": (2, "\\%"),
}
DECIMALS = {name: decimals for name, (decimals, _) in STYLES.items()}
FORMATS = {name: (integer if d is None else functools.partial(fixed, digits=d), s) for name, (d, s) in STYLES.items()}
PM_DIGITS = {"pm": 3, "ratepm": 2}  # mean ± std formats (their value is every seed's)


def macro_text(fmt: str, value) -> str:
    if fmt in PM_DIGITS:
        return f"\\ensuremath{{{pm(value, PM_DIGITS[fmt])}}}"
    bare, suffix = FORMATS[fmt]
    return bare(value) + suffix


@dataclass(frozen=True)
class Macro:
    """A quantity's macro (``ranged``: and its range over N)."""

    name: str
    fmt: str
    value: Callable[[Metrics, int], object]  # carries its operation (``.op``)
    ranged: bool = False
    learned: bool = False  # a planning condition's, only of those played per training seed


# ---------------------------------------------------------------- the declarations

ONE_MACRO = {
    "type": "object",
    **swm.schema.exactly(
        ("name", "format", "quantity"), ("ranged", "percent", "learned"), "a macro takes name, format, quantity"
    ),
    "properties": {
        "name": {"type": "string", "pattern": "^[A-Za-z{}]+$"},
        "format": {"enum": [*FORMATS, *PM_DIGITS]},
        "quantity": {"type": "object"},  # parsed by quantities.parse, naming the macro
        "ranged": {"type": "boolean"},
        "percent": {"type": "boolean"},
        "learned": {"type": "boolean"},
    },
}
MACRO_SCHEMA = {  # a macro, or a group of macros repeated for each model
    "type": "object",
    "if": {"required": ["each"]},
    "then": {
        **swm.schema.exactly(("each", "macros"), (), "a group of macros takes each (a list of models), macros"),
        "properties": {
            "each": {"type": "array", "items": {"type": "string"}},
            "macros": {"type": "array", "items": ONE_MACRO},
        },
    },
    "else": ONE_MACRO,
}
LIST = {"type": "array", "items": {"type": "object"}}  # of entries, each checked by ``expand``
FILE_SCHEMA = {
    **swm.schema.exactly(("per_n", "transfer", "planning"), (), "the macros file takes per_n, transfer, planning"),
    "properties": {
        "per_n": {"type": "object", "additionalProperties": LIST},
        "transfer": LIST,
        "planning": {
            **swm.schema.exactly(("conditions", "compared"), (), "planning takes conditions, compared"),
            "properties": {"conditions": LIST, "compared": LIST},
        },
    },
}


@functools.cache
def declared(path: str | Path | None = None) -> dict:
    """A macros file (the project's, ``FILE``), checked against ``FILE_SCHEMA`` (its entries: as
    they are expanded)."""
    path = path or codegraph.ROOT / FILE
    try:
        found = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise PipelineError(f"{path}: not a readable macros file ({err})") from None
    swm.schema.check(found, swm.schema.validator(FILE_SCHEMA), str(path))
    return found


def expand(entries: list[dict], where: str) -> list[Macro]:
    """The macros of the file's ``entries`` (a group's model-major); one that does not fit
    ``MACRO_SCHEMA`` fails naming ``where`` and the entry."""
    found = []
    for i, entry in enumerate(entries):
        swm.schema.check(entry, _macro_checker(), f"{where}, entry {i}")
        if "each" in entry:
            named = [
                {**e, "name": e["name"].replace("{Model}", macro_stem(k)), "quantity": {**e["quantity"], "model": k}}
                for k in entry["each"]
                for e in entry["macros"]
            ]
            found += expand(named, f"{where}, entry {i}")
            continue
        value = parse(entry["quantity"], f"{where}, macro {entry['name']}")
        value = percent(value) if entry.get("percent") else value
        found.append(
            Macro(entry["name"], entry["format"], value, entry.get("ranged", False), entry.get("learned", False))
        )
    return found


@functools.cache
def _macro_checker():
    return swm.schema.validator(MACRO_SCHEMA)


# ---------------------------------------------------------------- computing them


class Macros:
    """The macro lines in order, each scalar macro's value with its format (what `compare`
    sets beside the paper's), and the names the declarations give at an object count outside
    the study (``elsewhere``: a cause may quote them)."""

    def __init__(self, lineage: Lineage | None = None) -> None:
        self.lines: list[str] = []
        self.defined: list[str] = []
        self.values: dict[str, tuple[str, float]] = {}
        self.skipped: dict[str, str] = {}  # name (or fnmatch pattern, ``Ablation*``) -> why
        self.stems: set[str] = set()  # of the per-N macros
        self.elsewhere: set[str] = set()
        self.lineage = lineage or Lineage()

    def at(self, stem: str, n: int) -> str:
        """The name of a per-N macro at N."""
        self.stems.add(stem)
        return stem + n_word(n)

    def define(self, name: str, text: str) -> None:
        self.defined.append(name)
        self.lines.append(f"\\newcommand{{\\{name}}}{{{text}}}")

    def compute(self, name: str, fmt: str, op: str, value: Callable[[], object]):
        """Compute a macro's value with its lineage, and define it; returns the value."""
        found = self.lineage.number(name, op, value, lambda v: macro_text(fmt, v))
        self.define(name, macro_text(fmt, found))
        if fmt not in PM_DIGITS:
            self.values[name] = (fmt, float(found))
        return found

    def text(self, name: str, op: str, compute: Callable[[], str]) -> None:
        """A macro of plain text (a count, a list of values) with its lineage."""
        self.define(name, self.lineage.number(name, op, compute))

    def skip(self, name: str, why: str) -> None:
        self.skipped[name] = why
        self.lines.append(f"% skipped \\{name}: {why}")


PREDICTION_KINDS = ("onestep", "efficiency", "rollout", "transfer")


def compute(m: Metrics, cfg: dict, path: str | Path | None = None) -> Macros:
    """Every macro of the metrics in ``m``, for the config slice ``cfg``, as the macros file at
    ``path`` declares them (see the module doc)."""
    out, declarations, source = Macros(m.lineage), declared(path), str(path or FILE)
    present = sorted(set(m.ns("onestep")) | set(m.ns("efficiency")))
    ns = sorted(int(n) for n in cfg.get("objects", present))
    if any(kind in PREDICTION_KINDS for kind, _, _ in m.records):
        prediction(out, m, cfg, ns, declarations, source)
    planning(out, m, declarations["planning"], source)
    timing(out, m)
    out.elsewhere = {stem + n_word(n) for stem in out.stems for n in COUNTS if n not in ns}
    return out


def prediction(out: Macros, m: Metrics, cfg: dict, ns: list[int], declarations: dict, source: str) -> None:
    if m.ns("onestep"):
        out.text(
            "SeedCount",
            "the number of distinct seeds of the onestep records",
            lambda: str(len(distinct(m, "onestep", "seed"))),
        )
    else:
        out.skip("SeedCount", "no onestep metrics among the inputs")
    for name, entries in declarations["per_n"].items():
        for q in expand(entries, f"{source}, macro set {name}"):
            one(out, m, ns, q)
    ablation(out, m, cfg.get("ablation", {}))
    for q in expand(declarations["transfer"], f"{source}, transfer"):  # over every object count: no N in the name
        attempt(out, q.name, q, m, EVERY)
    sample_efficiency(out, m, ns, cfg.get("fractions", {}))


def attempt(out: Macros, name: str, q: Macro, m: Metrics, n: int):
    """Define the macro ``name`` of ``q`` at N and return its value, or skip it naming what is missing."""
    try:
        return out.compute(name, q.fmt, q.value.op, lambda: q.value(m, n))
    except (PipelineError, ZeroDivisionError) as err:
        out.skip(name, str(err) or "division by zero")


def one(out: Macros, m: Metrics, ns: list[int], q: Macro) -> None:
    """A quantity's macro per N, and its range."""
    found = {n: attempt(out, out.at(q.name, n), q, m, n) for n in ns}
    if q.ranged:
        ranges(out, q, {n: v for n, v in found.items() if v is not None}, ns)


def ranges(out: Macros, q: Macro, found: dict[int, float], ns: list[int]) -> None:
    names = [q.name + s for s in ("Min", "Max", "Range")]
    absent = [n for n in ns if n not in found]
    if absent or len(ns) < 2:
        why = f"needs N {', '.join(map(str, absent))}" if absent else "needs at least two object counts"
        for name in names:
            out.skip(name, why)
        return
    bare, suffix = FORMATS[q.fmt]
    lo, hi = bare(min(found.values())), bare(max(found.values()))
    parts = [q.name + n_word(n) for n in ns]
    for name, text, op in zip(
        names, (lo, hi, f"{lo}--{hi}{suffix}"), ("min over N", "max over N", "range (min--max) over N")
    ):
        out.define(name, text)
        out.lineage.derived(name, f"{op} of {q.name} ({q.value.op})", text, parts)


ABLATION_FIELDS = {"Fone": F1, "Precision": "detection.precision", "Recall": "detection.recall"}


def ablation(out: Macros, m: Metrics, sweep: dict[str, float]) -> None:
    """F1, precision and recall at the smallest and largest lambda_s, per N of the sparsity
    sweep (config ``ablation``: name -> lambda_s, ``swm.config.ablation_names``)."""
    try:
        groups = ablation_groups(m, sweep)
    except PipelineError as err:
        out.skip("Ablation*", str(err))
        return
    for n in sorted({n for n, _ in groups}):
        lams = sorted(lam for k, lam in groups if k == n)
        for end, model in (("LambdaMin", groups[(n, lams[0])]), ("LambdaMax", groups[(n, lams[-1])])):
            out.text(
                out.at(f"Ablation{end}", n),
                "lambda_s of the model config (one value over seeds)",
                lambda model=model, n=n: f"{m.mean('onestep', model, n, 'model_config.lambda_s'):g}",
            )
            for what, field in ABLATION_FIELDS.items():
                q = mean(model, field)
                out.compute(out.at(f"Ablation{what}{end}", n), "value", q.op, lambda q=q, n=n: q(m, n))


def sample_efficiency(out: Macros, m: Metrics, ns: list[int], fractions: dict[str, list]) -> None:
    """Per model of config ``fractions`` (name -> [base model, fraction f of the train episodes]): its F1
    as a percent of its base's (\\SparseFoneSharePctTwoFiveNThree: f = 25 %, N=3)."""
    for name, (base, fraction) in sorted(fractions.items()):
        stem = f"{macro_stem(base)}FoneSharePct{spelt(round(100 * fraction))}"
        one(out, m, ns, Macro(stem, "percent", percent_of(name, base), ranged=True))


def planning(out: Macros, m: Metrics, declaration: dict, source: str) -> None:
    """At the planning N: the episode counts; per condition with records, in
    ``swm.results.conditions``' order, the macros file's per-condition macros (those marked
    ``learned`` only of the conditions played per training seed); then its compared ones."""
    for n in m.ns("planning"):
        out.text(
            out.at("PlanEpisodes", n),
            "the distinct episode counts of the planning records",
            lambda n=n: "/".join(map(str, distinct(m, "planning", "episodes", n))),
        )
        for name in [*CONDITIONS, *BESIDE, *unstyled(m.models("planning"))]:
            try:
                learned = m.learned(name, n)
            except PipelineError as err:
                out.skip(f"{macro_stem(name)}*{n_word(n)}", str(err))
                continue
            for q in expand([{"each": [name], "macros": declaration["conditions"]}], f"{source}, planning"):
                if learned or not q.learned:
                    one(out, m, [n], q)
        for q in expand(declaration["compared"], f"{source}, planning compared"):
            one(out, m, [n], q)


def distinct(m: Metrics, kind: str, field: str, n: int | None = None) -> list:
    """The distinct values of ``field`` over every record of ``kind`` (at N, if given), sorted."""
    return sorted(
        {r.get(field) for (k, _, at), records in m.records.items() if k == kind and n in (None, at) for r in records}
    )


def timing(out: Macros, m: Metrics) -> None:
    """Mean wall time per replanning step of every condition with plantime records, and their thread counts."""
    for n in m.ns("plantime"):
        for name in table_conditions(m.models("plantime")):
            if n in m.ns("plantime", name):
                out.compute(
                    out.at(f"{macro_stem(name)}SecondsPerStep", n),
                    "seconds",
                    MEAN,
                    lambda name=name, n=n: m.mean("plantime", name, n, "seconds_per_step"),
                )
        out.text(
            out.at("PlanTimeThreads", n),
            "the distinct thread counts of the plan-time records",
            lambda n=n: "/".join(map(str, distinct(m, "plantime", "threads", n))),
        )
