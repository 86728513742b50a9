"""Verb `numbers`: a LaTeX macro for every number the paper's text quotes (prediction,
rollout, transfer, sample efficiency, planning).

`python -m swm numbers --out tables/numbers.tex --config '{"objects": [3, 5, 8]}' METRIC_FILES...`

Per-N macros end in the count spelled digit by digit (`\\SparseLtwoNThree`, N=12 ->
`NOneTwo`). Ratios are named `\\<A><B><Metric>Ratio` = B / A, i.e. how many times A beats
B (`\\SparseDenseLtwoRatioNThree` = dense L2 / sparse L2). A ranged quantity also gets
`...Min`, `...Max` (bare numbers) and `...Range` (`2.5--4.6\\ensuremath{\\times}`), only
when every expected N (config `objects`, else every N present) has a value. A macro whose
inputs are absent is not written; a `% skipped` line names it and what is missing.
All values are means over seeds (and ratios or differences of those means). Config
`fractions` names the sample-efficiency models (name -> [base model, fraction]), `ablation`
the sparsity sweep's (name -> lambda_s, ``swm.config.ablation_names``).

Each section runs only on its own metric kinds, so one verb writes two files: numbers.tex
from the reproducible metrics (prediction kinds and `planning`), and timing.tex from the
`plantime` files alone (wall time, which no rerun reproduces). Planning macros, per
condition with records (stem: the registry's, e.g. `SparseContact`, or spelt from its
name, ``swm.render.registry.condition``) at the planning N: `...Success`,
`...FinalDist`, `...Steps` (mean over episodes, then seeds), `...StepsSuccess` (of the
successful episodes, mean over the seeds that have any); for conditions played per
training seed also `...SuccessPm`, `...FinalDistPm` (mean ± sample std over training seeds) and
`...SuccessSeedMin`/`...SuccessSeedMax` (the weakest and strongest seed). `\\<A><B>SuccessGain`
is A's success minus B's (`\\SparseContactSparseRoundOneSuccessGainNThree`: round 2 over
round 1); `\\SparseContactSparseRoundOneFinalDistRatio` is round 1's final distance over
round 2's (the text's "halves final distance"). Timing: `...SecondsPerStep` (mean wall time per replanning step over seeds) and
`PlanTimeThreads`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable

import numpy as np

import swm.schema
from swm.errors import PipelineError
from swm.provenance import latex_header
from swm.render import outputs, verb
from swm.results.latex import fixed, integer, pm
from swm.results.lineage import MEAN_STD, Lineage
from swm.results.load import Metrics, ablation_groups, load
from swm.results.quantities import (
    EVERY,
    F1,
    MEAN,
    difference,
    extreme,
    mean,
    parse,
    percent,
    percent_of,
    ratio,
    values,
)
from swm.render.registry import (
    BESIDE,
    CONDITIONS,
    COUNT_INVARIANT,
    DIGITS,
    condition,
    macro,
    table_conditions,
    unstyled,
)


def n_word(n: int) -> str:
    return "N" + "".join(DIGITS[int(d)] for d in str(n))


# format name -> (bare number, suffix of a single value or a range)
FORMATS: dict[str, tuple[Callable[[float], str], str]] = {
    "value": (lambda x: fixed(x, 3), ""),
    "rate": (lambda x: fixed(x, 2), ""),  # a success rate over 20 episodes: two digits are exact
    "steps": (lambda x: fixed(x, 1), ""),
    "seconds": (lambda x: fixed(x, 3), ""),
    "ms": (lambda x: fixed(x, 2), ""),
    "count": (integer, ""),
    "ratio": (lambda x: fixed(x, 1), "\\ensuremath{\\times}"),
    "percent": (lambda x: fixed(x, 0), "\\%"),
    "percent2": (lambda x: fixed(x, 2), "\\%"),
}


PM_DIGITS = {"pm": 3, "ratepm": 2}  # mean ± std formats (their value is every seed's)


def macro_text(fmt: str, value) -> str:
    if fmt in PM_DIGITS:
        return f"\\ensuremath{{{pm(value, PM_DIGITS[fmt])}}}"
    bare, suffix = FORMATS[fmt]
    return bare(value) + suffix


@dataclass(frozen=True)
class Macro:
    """A quantity's macro at every N (``ranged``: and its range over N)."""

    name: str
    fmt: str
    value: Callable[[Metrics, int], object]  # carries its operation (``operation``)
    ranged: bool = False


# What the macros read (swm.render.outputs): the paper's, of the reproducible metrics, into
# numbers.tex; the wall time per replanning step, which no rerun reproduces, into timing.tex
MACROS = {
    "paper": {
        "reads": [
            "table:headline",
            "table:ladder",
            "table:ablation",
            "table:matched",
            "table:oraclegate",
            "table:rollout",
            "table:transfer",
            "table:planning",
            ["efficiency", ["sparse", "dense", "oc_abs", "oc_res"]],  # not latency: no rerun reproduces it
            ["onestep", "fraction_names()"],
            ["planning", "beside_conditions()"],
            ["nocontact", ["dense_round1", "sparse_round1", "dense_planning", "sparse_contact"]],
        ],
        "config": {"objects": "objects", "fractions": "fraction_names()", "ablation": "ablation_names()"},
        "builder": "PAPER_MACROS",
    },
    "timing": {"reads": [["plantime", "planning.conditions"]], "timed": True},
}

# The per-N macros of the paper's text, as data in the claims ledger's vocabulary (a
# quantity of ``swm.results.quantities``): name, format (``FORMATS``), quantity, optional ranged
# (also ...Min, ...Max, ...Range over N) and percent (the quantity times 100). A group
# ``{each: MODELS, macros: [...]}`` is each of its entries per model, model-major: the model's
# macro stem stands for ``{Model}`` in the name and the model is the quantity's ``model``.
PAPER_MACROS = [
    # headline and abstract
    {
        "name": "SparseDenseLtwoRatio",
        "format": "ratio",
        "ranged": True,
        "quantity": {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"},
    },
    {
        "name": "SparseDenseLtwoUnwrappedRatio",
        "format": "ratio",
        "ranged": True,
        "quantity": {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2_unwrapped_yaw.overall"},
    },
    {
        "name": "SparseDenseParamsRatio",
        "format": "ratio",
        "ranged": True,
        "quantity": {"of": "ratio", "num": "dense", "den": "sparse", "field": "params", "kind": "efficiency"},
    },
    {
        "name": "SparseFone",
        "format": "value",
        "ranged": True,
        "quantity": {"of": "mean", "model": "sparse", "field": "detection.f1"},
    },
    {"name": "SparseFonePm", "format": "pm", "quantity": {"of": "values", "model": "sparse", "field": "detection.f1"}},
    {
        "name": "SparsePrecision",
        "format": "value",
        "ranged": True,
        "quantity": {"of": "mean", "model": "sparse", "field": "detection.precision"},
    },
    {
        "name": "SparseRecall",
        "format": "value",
        "ranged": True,
        "quantity": {"of": "mean", "model": "sparse", "field": "detection.recall"},
    },
    {
        "each": ["dense"],
        "macros": [
            {"name": "{Model}Fone", "format": "value", "quantity": {"of": "mean", "field": "detection.f1"}},
            {"name": "{Model}Precision", "format": "value", "quantity": {"of": "mean", "field": "detection.precision"}},
            {"name": "{Model}Recall", "format": "value", "quantity": {"of": "mean", "field": "detection.recall"}},
        ],
    },
    # sparse vs no-op, overall and on the objects that move (not the registry's order: numbers.tex keeps its own)
    {
        "each": ["sparse", "dense", "dense_residual", "dense_matched", "oc_abs", "oc_res", "noop"],
        "macros": [
            {"name": "{Model}Ltwo", "format": "value", "quantity": {"of": "mean", "field": "l2.overall"}},
        ],
    },
    {
        "each": ["sparse", "dense"],
        "macros": [
            {"name": "{Model}LtwoPm", "format": "pm", "quantity": {"of": "values", "field": "l2.overall"}},
        ],
    },
    {
        "each": ["sparse", "noop"],
        "macros": [
            {"name": "{Model}LtwoChanged", "format": "value", "quantity": {"of": "mean", "field": "l2.changed"}},
        ],
    },
    {
        "name": "SparseOracleLtwoChanged",
        "format": "value",
        "quantity": {"of": "mean", "model": "sparse", "field": "oracle_gate.l2_changed"},
    },
    # the same errors with the yaw difference left unwrapped, as the released code computed them
    {
        "each": ["sparse", "dense", "noop"],
        "macros": [
            {
                "name": "{Model}LtwoUnwrapped",
                "format": "value",
                "quantity": {"of": "mean", "field": "l2_unwrapped_yaw.overall"},
            },
            {
                "name": "{Model}LtwoChangedUnwrapped",
                "format": "value",
                "quantity": {"of": "mean", "field": "l2_unwrapped_yaw.changed"},
            },
        ],
    },
    # the ladder's unchanged-object column, rung by rung
    {
        "each": ["dense", "dense_residual", "oc_abs", "oc_res", "sparse"],
        "macros": [
            {"name": "{Model}LtwoUnchanged", "format": "value", "quantity": {"of": "mean", "field": "l2.unchanged"}},
        ],
    },
    {
        "name": "SparseOcResLtwoRatio",
        "format": "ratio",
        "ranged": True,  # the gate step
        "quantity": {"of": "ratio", "num": "oc_res", "den": "sparse", "field": "l2.overall"},
    },
    {
        "name": "OcAbsDenseLtwoRatio",
        "format": "ratio",
        "ranged": True,  # the featurisation step
        "quantity": {"of": "ratio", "num": "dense", "den": "oc_abs", "field": "l2.overall"},
    },
    {
        "name": "OcResOcAbsLtwoRatio",
        "format": "ratio",
        "ranged": True,  # the residual step
        "quantity": {"of": "ratio", "num": "oc_abs", "den": "oc_res", "field": "l2.overall"},
    },
    {
        "name": "FeaturisationShare",
        "format": "percent",
        "ranged": True,
        "quantity": {"of": "gap_share", "upper": "dense", "lower": "oc_abs"},
    },
    {
        "name": "ResidualShare",
        "format": "percent",
        "ranged": True,
        "quantity": {"of": "gap_share", "upper": "oc_abs", "lower": "oc_res"},
    },
    {
        "name": "GateShare",
        "format": "percent",
        "ranged": True,
        "quantity": {"of": "gap_share", "upper": "oc_res", "lower": "sparse"},
    },
    {"name": "OcParamMismatch", "format": "percent2", "ranged": True, "quantity": {"of": "oc_param_mismatch"}},
    {
        "name": "DenseResidualDenseLtwoRatio",
        "format": "ratio",
        "ranged": True,
        "quantity": {"of": "ratio", "num": "dense", "den": "dense_residual", "field": "l2.overall"},
    },
    # parameter-matched dense
    {
        "name": "SparseDenseMatchedLtwoRatio",
        "format": "ratio",
        "ranged": True,
        "quantity": {"of": "ratio", "num": "dense_matched", "den": "sparse", "field": "l2.overall"},
    },
    {
        "name": "DenseMatchedFone",
        "format": "value",
        "quantity": {"of": "mean", "model": "dense_matched", "field": "detection.f1"},
    },
    # efficiency
    {
        "name": "SparseDenseFlopsRatio",
        "format": "ratio",
        "ranged": True,
        "quantity": {"of": "ratio", "num": "dense", "den": "sparse", "field": "flops", "kind": "efficiency"},
    },
    {
        "each": ["sparse", "dense"],
        "macros": [
            {
                "name": "{Model}Params",
                "format": "count",
                "quantity": {"of": "mean", "field": "params", "kind": "efficiency"},
            },
            {
                "name": "{Model}Flops",
                "format": "count",
                "quantity": {"of": "mean", "field": "flops", "kind": "efficiency"},
            },
        ],
    },
    # planning: the box step a model predicts on the planner's no-contact states, where nothing
    # moves: the prediction-trained models (round one) and Table IV's contact-trained pair
    {
        "each": ["dense_round1", "sparse_round1", "dense_planning", "sparse_contact"],
        "macros": [
            {
                "name": "{Model}NoContactStep",
                "format": "value",
                "quantity": {"of": "mean", "field": "no_contact.pred_xy_mean", "kind": "nocontact"},
            },
        ],
    },
    # rollout at the last horizon: sparse against dense and against no-op, overall and on movers
    {
        "name": "SparseDenseRolloutRatio",
        "format": "ratio",
        "ranged": True,
        "quantity": {"of": "ratio_at_end", "num": "dense", "den": "sparse"},
    },
    {
        "each": ["sparse", "dense", "noop"],
        "macros": [
            {"name": "{Model}RolloutLtwo", "format": "value", "quantity": {"of": "mean_at_end", "field": "l2.overall"}},
        ],
    },
    {
        "name": "SparseRolloutLtwoPm",
        "format": "pm",
        "quantity": {"of": "at_end", "model": "sparse", "field": "l2.overall"},
    },
    {
        "each": ["sparse", "noop"],
        "macros": [
            {"name": "{Model}RolloutMover", "format": "value", "quantity": {"of": "mean_at_end", "field": "l2.mover"}},
        ],
    },
]


ONE_MACRO = {
    "type": "object",
    **swm.schema.exactly(("name", "format", "quantity"), ("ranged", "percent"), "a macro takes name, format, quantity"),
    "properties": {
        "name": {"type": "string", "pattern": "^[A-Za-z{}]+$"},
        "format": {"enum": [*FORMATS, *PM_DIGITS]},
        "quantity": {"type": "object"},  # parsed by quantities.parse, naming the macro
        "ranged": {"type": "boolean"},
        "percent": {"type": "boolean"},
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


def expand(entries: list[dict], where: str) -> list[Macro]:
    """The macros a macro set's entries describe (see ``PAPER_MACROS``); one that does not fit
    ``MACRO_SCHEMA`` fails naming ``where`` and the entry."""
    found = []
    for i, entry in enumerate(entries):
        swm.schema.check(entry, _macro_checker(), f"{where}, entry {i}")
        if "each" in entry:
            named = [
                {**e, "name": e["name"].replace("{Model}", macro(k)), "quantity": {**e["quantity"], "model": k}}
                for k in entry["each"]
                for e in entry["macros"]
            ]
            found += expand(named, f"{where}, entry {i}")
            continue
        value = parse(entry["quantity"], f"{where}, macro {entry['name']}")
        value = percent(value) if entry.get("percent") else value
        found.append(Macro(entry["name"], entry["format"], value, entry.get("ranged", False)))
    return found


@functools.cache
def _macro_checker():
    return swm.schema.validator(MACRO_SCHEMA)


class Macros:
    """The macro lines in order, and each scalar macro's value with its format (what
    `compare` sets beside the paper's)."""

    def __init__(self, lineage: Lineage | None = None) -> None:
        self.lines: list[str] = []
        self.values: dict[str, tuple[str, float]] = {}
        self.skipped: dict[str, str] = {}  # name (or fnmatch pattern, ``Ablation*``) -> why
        self.lineage = lineage or Lineage()

    def define(self, name: str, text: str) -> None:
        self.lines.append(f"\\newcommand{{\\{name}}}{{{text}}}")

    def number(self, name: str, fmt: str, value) -> None:
        self.define(name, macro_text(fmt, value))
        if fmt not in PM_DIGITS:
            self.values[name] = (fmt, float(value))

    def compute(self, name: str, fmt: str, op: str, value: Callable[[], object]):
        """Compute a macro's value with its lineage, and define it; returns the value."""
        found = self.lineage.number(name, op, value, lambda v: macro_text(fmt, v))
        self.number(name, fmt, found)
        return found

    def text(self, name: str, op: str, compute: Callable[[], str]) -> None:
        """A macro of plain text (a count, a list of values) with its lineage."""
        self.define(name, self.lineage.number(name, op, compute))

    def skip(self, name: str, why: str) -> None:
        self.skipped[name] = why
        self.lines.append(f"% skipped \\{name}: {why}")


def per_n_macros(out: Macros, m: Metrics, ns: list[int]) -> None:
    """The per-N macros of every macro set, the paper's first (``swm.render.outputs``)."""
    for name, (_, entry) in outputs.declared("macros").items():
        for q in expand(outputs.builder("macros", name), f"macro set {name}") if "builder" in entry else ():
            one(out, m, ns, q)


def one(out: Macros, m: Metrics, ns: list[int], q: Macro) -> None:
    """A quantity's macro per N (and its range), or a skipped line naming what is missing."""
    found = {}
    for n in ns:
        try:
            found[n] = out.compute(q.name + n_word(n), q.fmt, q.value.op, lambda n=n: q.value(m, n))
        except (PipelineError, ZeroDivisionError) as err:
            out.skip(q.name + n_word(n), str(err) or "division by zero")
            continue
    if q.ranged:
        ranges(out, q, found, ns)


def ranges(out: Macros, q: Macro, found: dict[int, float], ns: list[int]) -> None:
    names = [q.name + s for s in ("Min", "Max", "Range")]
    absent = [n for n in ns if n not in found]
    if absent or len(ns) < 2:
        why = f"needs N {', '.join(map(str, absent))}" if absent else "needs at least two object counts"
        for name in names:
            out.skip(name, why)
        return
    bare, suffix = FORMATS[q.fmt]
    lo, hi = min(found.values()), max(found.values())
    parts = [q.name + n_word(n) for n in ns]
    for name, text, op in zip(
        names,
        (bare(lo), bare(hi), f"{bare(lo)}--{bare(hi)}{suffix}"),
        ("min over N", "max over N", "range (min--max) over N"),
    ):
        out.define(name, text)
        out.lineage.derived(name, f"{op} of {q.name} ({q.value.op})", text, parts)


ABLATION_FIELDS = {"Fone": F1, "Precision": "detection.precision", "Recall": "detection.recall"}


def ablation(out: Macros, m: Metrics, sweep: dict[str, float]) -> None:
    """F1, precision and recall at the smallest and largest lambda_s, per N of the sweep."""
    try:
        groups = ablation_groups(m, sweep)
    except PipelineError as err:
        out.skip("Ablation*", str(err))
        return
    for n in sorted({n for n, _ in groups}):
        lams = sorted(lam for k, lam in groups if k == n)
        for end, lam in (("LambdaMin", lams[0]), ("LambdaMax", lams[-1])):
            out.text(
                f"Ablation{end}{n_word(n)}",
                "lambda_s of the model config (one value over seeds)",
                lambda model=groups[(n, lam)], n=n: f"{m.mean('onestep', model, n, 'model_config.lambda_s'):g}",
            )
            for what, field in ABLATION_FIELDS.items():
                out.compute(
                    f"Ablation{what}{end}{n_word(n)}",
                    "value",
                    MEAN,
                    lambda model=groups[(n, lam)], n=n, field=field: mean(model, field)(m, n),
                )


# over every object count the count-invariant model has transfer metrics at (no N in the name)
TRANSFER_MACROS = [
    {"name": "TransferRetention", "format": "percent2", "quantity": {"of": "retention", "model": COUNT_INVARIANT}},
    *(
        {
            "name": f"TransferFone{name}",
            "format": "value",
            "quantity": {"of": "transfer_mean", "model": COUNT_INVARIANT, "diagonal": diagonal},
        }
        for name, diagonal in (("Diagonal", True), ("OffDiagonal", False))
    ),
]


def transfer(out: Macros, m: Metrics) -> None:
    """Retention and the mean diagonal and off-diagonal F1 of the count-invariant model."""
    for q in expand(TRANSFER_MACROS, "the transfer macros"):
        try:
            out.compute(q.name, q.fmt, q.value.op, lambda q=q: q.value(m, EVERY))
        except PipelineError as err:
            out.skip(q.name, str(err))


def sample_efficiency(out: Macros, m: Metrics, ns: list[int], fractions: dict[str, list]) -> None:
    """Per model and fraction f of the train episodes: F1 with f as a percent of F1 with all
    (\\SparseFoneSharePctTwoFiveNThree: 25 %, N=3), each a ratio of seed means."""
    for name, (base, fraction) in sorted(fractions.items()):
        digits = "".join(DIGITS[int(d)] for d in f"{round(100 * fraction)}")
        one(out, m, ns, Macro(f"{macro(base)}FoneSharePct{digits}", "percent", percent_of(name, base), ranged=True))


PLAN_MACROS = (
    ("Success", "success", "rate"),
    ("FinalDist", "final_distance", "value"),
    ("Steps", "steps", "steps"),
    ("InitialDist", "initial_distance", "value"),
)  # box 0's start: how hard the layouts are
SPREAD = ("Success", "FinalDist")  # the fields whose spread over training seeds gets a macro
GAINS = (("sparse_contact", "sparse_round1"), ("sparse_contact", "random"))  # round 2 over round 1; over random


def planning(out: Macros, m: Metrics) -> None:
    """Per condition at the planning N: success, final distance, steps; spread and per-seed
    extremes of the conditions played per training seed (the model conditions, random); success
    gains (see the module doc)."""
    for n in m.ns("planning"):
        suffix = n_word(n)
        out.text(
            "PlanEpisodes" + suffix,
            "the distinct episode counts of the planning records",
            lambda n=n: "/".join(map(str, distinct(m, "planning", "episodes", n))),
        )
        for name in [*CONDITIONS, *BESIDE, *unstyled(m.models("planning"))]:
            stem = condition(name).macro
            try:
                learned = m.learned(name, n)
            except PipelineError as err:
                out.skip(f"{stem}*{suffix}", str(err))
                continue
            for what, field, fmt in PLAN_MACROS:
                out.compute(
                    stem + what + suffix,
                    fmt,
                    MEAN,
                    lambda field=field, name=name, n=n: mean(name, field, "planning")(m, n),
                )
                if learned and what in SPREAD:
                    out.compute(
                        f"{stem}{what}Pm{suffix}",
                        "ratepm" if fmt == "rate" else "pm",
                        MEAN_STD,
                        lambda field=field, name=name, n=n: values(name, field, "planning")(m, n),
                    )
            if learned:
                for end, pick in (("Min", min), ("Max", max)):
                    q = extreme(name, "success", pick, "planning")
                    out.compute(f"{stem}SuccessSeed{end}{suffix}", "rate", q.op, lambda q=q, n=n: q(m, n))

            def solved(name=name, n=n) -> list[float]:  # read inside the macro's computation: its lineage
                found = (r.get("steps_success") for r in m.take("planning", name, n))
                return [float(v) for v in found if v is not None]

            if solved():
                out.compute(
                    f"{stem}StepsSuccess{suffix}",
                    "steps",
                    "mean over the seeds with a solved episode",
                    lambda solved=solved: np.mean(solved()),
                )
            else:
                out.skip(f"{stem}StepsSuccess{suffix}", "no successful episode")
        for a, b in GAINS:
            one(
                out,
                m,
                [n],
                Macro(
                    f"{CONDITIONS[a].macro}{CONDITIONS[b].macro}SuccessGain",
                    "rate",
                    difference(a, b, "success", "planning"),
                ),
            )
        one(
            out,
            m,
            [n],
            Macro(
                "SparseContactSparseRoundOneFinalDistRatio",
                "ratio",  # round 1's over round 2's
                ratio("sparse_round1", "sparse_contact", "final_distance", "planning"),
            ),
        )


def distinct(m: Metrics, kind: str, field: str, n: int | None = None) -> list:
    """The distinct values of ``field`` over every record of ``kind`` (at N, if given), sorted."""
    return sorted(
        {r.get(field) for (k, _, at), records in m.records.items() if k == kind and n in (None, at) for r in records}
    )


def timing(out: Macros, m: Metrics) -> None:
    """Mean wall time per replanning step of every condition with plantime records."""
    for n in m.ns("plantime"):
        suffix = n_word(n)
        for name in (k for k in table_conditions(m.models("plantime")) if k in m.models("plantime")):
            if n in m.ns("plantime", name):
                out.compute(
                    f"{condition(name).macro}SecondsPerStep{suffix}",
                    "seconds",
                    MEAN,
                    lambda name=name, n=n: m.mean("plantime", name, n, "seconds_per_step"),
                )
        out.text(
            "PlanTimeThreads" + suffix,
            "the distinct thread counts of the plan-time records",
            lambda n=n: "/".join(map(str, distinct(m, "plantime", "threads", n))),
        )


PREDICTION_KINDS = ("onestep", "efficiency", "rollout", "transfer")


def compute(m: Metrics, cfg: dict) -> Macros:
    """Every macro of the metrics in ``m``, for the config slice ``cfg`` (see the module doc)."""
    out = Macros(m.lineage)
    if any(kind in PREDICTION_KINDS for kind, _, _ in m.records):
        prediction(out, m, cfg)
    planning(out, m)
    timing(out, m)
    return out


def prediction(out: Macros, m: Metrics, cfg: dict) -> None:
    present = sorted(set(m.ns("onestep")) | set(m.ns("efficiency")))
    ns = sorted(int(n) for n in cfg.get("objects", present))
    if m.ns("onestep"):
        out.text(
            "SeedCount",
            "the number of distinct seeds of the onestep records",
            lambda: str(len(distinct(m, "onestep", "seed"))),
        )
    else:
        out.skip("SeedCount", "no onestep metrics among the inputs")
    per_n_macros(out, m, ns)
    ablation(out, m, cfg.get("ablation", {}))
    transfer(out, m)
    sample_efficiency(out, m, ns, cfg.get("fractions", {}))


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, Lineage]:
    """The macros' text and their lineage."""
    macros = compute(load(args["metrics"], context="numbers"), cfg)
    return latex_header(prov()) + "\n".join(macros.lines) + "\n", macros.lineage


def summary(args: dict, text: str, lineage: Lineage) -> str:
    defined = sum(line.startswith("\\newcommand") for line in text.splitlines())
    skipped = sum(line.startswith("% skipped") for line in text.splitlines())
    return f"{defined} macros, {skipped} skipped"


ARGUMENTS = verb.arguments(
    files=("metrics", "metric JSON files (prediction kinds and planning; or plantime alone, for timing.tex)"),
    out="LaTeX file of \\newcommand lines to write",
    config='JSON config slice: {"objects": [3, 5, 8], "fractions": {"sparse_frac0.25": ["sparse", 0.25]}} '
    "(both keys optional)",
)
CONTRACT = verb.rendering(ARGUMENTS, rendered, summary)
