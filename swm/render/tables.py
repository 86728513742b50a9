"""Verb `table`: one LaTeX table (booktabs, `\\input`-able) from metric JSON files.

`python -m swm table NAME --out PATH --config '{}' METRIC_FILES...`, NAME a declared table.
Each builder lists its rows from a `Metrics` index; the caption's seed count and split
come from the records the builder actually used. Cells are mean ± sample std over seeds
(the mean alone for one seed); ratios are ratios of those means. A table that needs a
setting the records do not carry names it in its TABLES entry (the planning table: the
success radius, `--config '{"success_radius": 0.05}'`); a table of another module is
declared there the same way (``swm.render.outputs``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable


from swm.provenance import latex_header
from swm.render import outputs
from swm.results import verb
from swm.results.latex import cell, factor, fixed, integer_cell, row, table, tabular
from swm.results.lineage import MEAN_STD, Cell, Lineage, operation, plain
from swm.results.load import (
    Metrics,
    ablation_groups,
    episodes_phrase,
    load,
    seeds_phrase,
    split_names,
    split_phrase,
    tex_escape,
)
from swm.results.quantities import L2, Quantity, at_end, mean, mean_at_end, ratio, ratio_at_end, retention, values
from swm.render.registry import COUNT_INVARIANT, label
from swm.results.conditions import condition, table_conditions
from swm.results.macros import DECIMALS
from swm.plan.stats import FIELDS as PLAN_FIELDS

Render = Callable[[Metrics, int], str]


@dataclass(frozen=True)
class Column:
    head: str
    render: Render
    sub: str = ""  # second header line

    def cell(self, m: Metrics, n: int, row_name: str) -> Cell | str:
        """The cell at N of the row ``row_name``, computed with its lineage (a column without an
        operation is text)."""
        op = getattr(self.render, "op", None)
        if op is None:
            return self.render(m, n)
        with m.lineage.cell(row_name, plain(f"{self.head} {self.sub}"), op) as found:
            found.text = self.render(m, n)
        return found


@dataclass(frozen=True)
class Built:
    caption: str
    body: str
    wide: bool = False  # table* across both columns
    size: str = "\\footnotesize"
    tabcolsep: str = "4pt"


# ---------------------------------------------------------------- cells and rows


def rendered_as(quantity: Quantity, fmt: Callable[[object], str]) -> Render:
    """A quantity's value at N as a cell text, keeping the quantity's operation."""
    return operation(quantity.op)(lambda m, n: fmt(quantity(m, n)))


def stat(model: str, field: str, bold: bool = False) -> Render:
    return rendered_as(values(model, field), lambda v: cell(v, bold=bold))


def count(model: str, field: str) -> Render:
    return operation("integer, identical over seeds (else mean ± sample std)")(
        lambda m, n: integer_cell(values(model, field, "efficiency")(m, n))
    )


def times(quantity: Quantity) -> Render:
    """A ratio quantity as '$1.1\\times$'."""
    return rendered_as(quantity, lambda x: f"${factor(x)}$")


def model_column(model: str, render: Callable[[str, str], Render], field: str, sub: str = "") -> Column:
    """A column of one model's ``field`` (``render`` is ``stat`` or ``count``), headed by its label."""
    return Column(label(model), render(model, field), sub)


def blank(m: Metrics, n: int) -> str:
    return "--"


# The paper's tables, in its order (swm.render.outputs): what each reads and the settings it
# takes; a table's builder is the function of its name.
TABLES = {
    "headline": {"reads": [["onestep", ["sparse", "dense"]], ["efficiency", ["sparse", "dense"]]]},
    "ladder": {"reads": [["onestep", "tables.ladder"]], "config": {"models": "tables.ladder"}},
    "efficiency": {"reads": [["efficiency", ["sparse", "dense"]], ["latency", ["sparse", "dense"]]]},
    "ablation": {
        "reads": [["onestep", "ablation_names()", "ablation.objects"]],
        "config": {"sweep": "ablation_names()"},
    },
    "matched": {"reads": [["onestep", ["sparse", "dense_matched"]]]},
    "oraclegate": {"reads": [["onestep", ["sparse", "noop"]]]},
    "rollout": {"reads": [["rollout", "tables.rollout"]], "config": {"models": "tables.rollout"}},
    "transfer": {"reads": [["transfer", "tables.transfer"]], "config": {"models": "tables.transfer"}},
    "planning": {"reads": [["planning", "planning.conditions"]], "config": {"success_radius": "env.success_radius"}},
    "planseed": {"reads": [["planning", "planning.conditions"]]},
}


def roles(table: str, kind: str) -> list[str]:
    """The models a table of fixed roles reads of ``kind``, as TABLES lists them."""
    return outputs.roles("tables", table, kind)


@operation("seed means, sparse / dense")
def latency(m: Metrics, n: int) -> str:
    return " / ".join(
        fixed(mean(model, "latency_ms.median", "latency")(m, n), 2) for model in roles("efficiency", "latency")
    )


def header(lead: str, columns: list[Column]) -> list[str]:
    rows = [row([lead, *(c.head for c in columns)])]
    if any(c.sub for c in columns):
        rows.append(row(["", *(c.sub for c in columns)]))
    return rows


def per_n_rows(m: Metrics, ns: list[int], columns: list[Column], block: str = "") -> list[str]:
    """One row per N, named 'N=3' (in a block of rows, 'TITLE: N=3')."""
    prefix = f"{plain(block)}: " if block else ""
    rows = []
    for n in ns:
        name = f"{prefix}N={n}"
        rows.append(row(m.lineage.row(name, [str(n), *(c.cell(m, n, name) for c in columns)])))
    return rows


def per_n_table(m: Metrics, kind: str, primary: str, columns: list[Column]) -> str:
    """One row per N at which ``primary`` has ``kind`` metrics; every column must exist there."""
    body = per_n_rows(m, m.required_ns(kind, primary), columns)
    return tabular("@{}" + "c" * (len(columns) + 1) + "@{}", header("$N$", columns), body)


def describe(m: Metrics, spread: bool = True) -> str:
    where = split_phrase(m.used)
    return seeds_phrase(m.used, spread) + (f", {where}" if where else "")


# ---------------------------------------------------------------- the tables


def headline(m: Metrics) -> Built:
    sparse, dense = roles("headline", "onestep")
    columns = [
        model_column(sparse, stat, "detection.f1", "F1"),
        model_column(sparse, stat, "l2.overall", "$L_2$"),
        model_column(dense, stat, "l2.overall", "$L_2$"),
        Column("params", times(ratio(dense, sparse, "params", "efficiency")), "dense/sparse"),
    ]
    body = per_n_table(m, "onestep", sparse, columns)
    caption = (
        "Prediction accuracy and efficiency: overall per-object pose $L_2$, change-detection F1 "
        f"and the ratio of parameter counts ({describe(m)})."
    )
    return Built(caption, body, tabcolsep="3pt")


LADDER_BLOCKS = [  # title, field, whether a rung shows it (no-op has no change detection)
    ("overall $L_2$", "l2.overall", lambda model: True),
    ("unchanged-object $L_2$", "l2.unchanged", lambda model: True),
    ("F1", "detection.f1", lambda model: model != "noop"),
]


def rung_label(model: str) -> str:
    """The ladder sets sparse, the rung it argues for, in bold."""
    return f"\\textbf{{{label(model)}}}" if model == "sparse" else label(model)


def ladder(m: Metrics, models: list[str]) -> Built:
    """``models``: the rungs, in order (config ``tables.ladder``)."""
    ns = m.required_ns("onestep", "sparse")
    body = []
    for title, field, shown in LADDER_BLOCKS:
        if body:
            body.append("\\midrule")
        body.append(row([f"\\multicolumn{{{len(models) + 1}}}{{@{{}}l}}{{{title}}}"]))
        columns = [
            Column(rung_label(model), stat(model, field, bold=model == "sparse") if shown(model) else blank)
            for model in models
        ]
        body += per_n_rows(m, ns, columns, block=title)
    head = header("$N$", [Column(rung_label(model), blank) for model in models])
    caption = (
        "Capacity-matched ladder: each rung adds one ingredient (dense-residual: a dense MLP "
        "predicting residuals; \\textsc{oc-abs}: shared per-object MLP, absolute poses; "
        "\\textsc{oc-res}: always-applied residual; sparse: gated residual). Blocks: overall "
        "and unchanged-object per-object pose $L_2$, and change-detection F1 (ungated masks "
        f"thresholded at $\\epsilon_p$); {describe(m)}."
    )
    return Built(caption, tabular("@{}c" + "c" * len(models) + "@{}", head, body), wide=True)


def efficiency(m: Metrics) -> Built:
    sparse, dense = roles("efficiency", "efficiency")
    columns = [
        model_column(sparse, count, "params", "params"),
        model_column(dense, count, "params", "params"),
        Column("param", times(ratio(dense, sparse, "params", "efficiency")), "ratio"),
        model_column(sparse, count, "flops", "FLOPs"),
        model_column(dense, count, "flops", "FLOPs"),
        Column("lat.\\ (ms)", latency, "sparse/dense"),
    ]
    body = per_n_table(m, "efficiency", sparse, columns)
    caption = (
        "Efficiency: parameters, forward FLOPs at batch 1, and median CPU latency per call at batch 1 "
        f"({latency_setting(m, 'threads')} thread(s), {latency_setting(m, 'warmup')} warm-up and {latency_setting(m, 'calls')} "
        f"timed calls); {describe(m, spread=False)}."
    )
    return Built(caption, body, tabcolsep="3.5pt")


def latency_setting(m: Metrics, field: str) -> str:
    """The values of a setting over the records used, e.g. '1', or '1/4' if they differ."""
    return "/".join(str(v) for v in sorted({r.data[field] for r in m.used if r.data["kind"] == "latency"}))


ABLATION_COLUMNS = [
    ("F1", "", "detection.f1"),
    ("precision", "", "detection.precision"),
    ("recall", "", "detection.recall"),
    ("changed-obj", "$L_2$", "l2.changed"),
    ("overall", "$L_2$", "l2.overall"),
]


def ablation(m: Metrics, sweep: dict[str, float]) -> Built:
    groups = ablation_groups(m, sweep)  # (N, lambda_s) -> model
    ns = sorted({n for n, _ in groups})
    several = len(ns) > 1  # an N column only when the sweep spans several counts
    body = []
    for (n, lam), model in groups.items():
        name = f"N={n}, lambda_s={lam:g}"
        cells = [*([str(n)] if several else []), f"{lam:g}"]
        for h, sub, field in ABLATION_COLUMNS:
            with m.lineage.cell(name, plain(f"{h} {sub}"), MEAN_STD) as found:
                found.text = cell(values(model, field)(m, n))
            cells.append(found)
        body.append(row(m.lineage.row(name, cells)))
    lead = ["$N$"] if several else []
    head = [
        row([*lead, "$\\lambda_s$", *(h for h, _, _ in ABLATION_COLUMNS)]),
        row([*("" for _ in lead), "", *(s for _, s, _ in ABLATION_COLUMNS)]),
    ]
    spec = "@{}" + "c" * (len(lead) + 1 + len(ABLATION_COLUMNS)) + "@{}"
    objects = " and ".join(f"$N{{=}}{n}$" for n in ns)
    caption = f"Effect of the sparsity weight $\\lambda_s$ on the gate ({objects} objects); {describe(m)}."
    return Built(caption, tabular(spec, head, body), wide=True)


def matched(m: Metrics) -> Built:
    sparse, matched_dense = roles("matched", "onestep")
    columns = [
        model_column(sparse, stat, "l2.overall", "$L_2$"),
        model_column(matched_dense, stat, "l2.overall", "$L_2$"),
        model_column(sparse, stat, "detection.f1", "F1"),
        model_column(matched_dense, stat, "detection.f1", "F1"),
    ]
    body = per_n_table(m, "onestep", sparse, columns)
    caption = (
        "Sparse vs.\\ a dense MLP shrunk to the sparse parameter budget: overall per-object "
        f"pose $L_2$ and change-detection F1 ({describe(m)})."
    )
    return Built(caption, body, size="\\scriptsize", tabcolsep="3pt")


def oraclegate(m: Metrics) -> Built:
    sparse, noop = roles("oraclegate", "onestep")
    columns = [
        Column("predicted gate", stat(sparse, "l2.changed")),
        Column("oracle gate", stat(sparse, "oracle_gate.l2_changed")),
        model_column(noop, stat, "l2.changed"),
    ]
    body = per_n_table(m, "onestep", sparse, columns)
    caption = (
        "Changed-object $L_2$ of sparse with its predicted gate and with the ground-truth "
        f"mask as gate, and of no-op ({describe(m)})."
    )
    return Built(caption, body)


def rollout(m: Metrics, models: list[str]) -> Built:
    """``models``: its columns' models, in order (config ``tables.rollout``)."""
    h = m.last_horizon()

    @operation(f"seed means at horizon {h}, sparse / no-op")
    def movers(m: Metrics, n: int) -> str:
        return " / ".join(fixed(mean_at_end(model, "l2.mover")(m, n), 2) for model in ("sparse", "noop"))

    def overall(model: str) -> Render:
        return rendered_as(at_end(model, L2), cell)

    versus = times(ratio_at_end("dense", "sparse"))
    columns = [Column(label(model), overall(model)) for model in models]
    columns += [Column("sparse vs.", versus, "dense"), Column("movers $L_2$", movers, "sparse / no-op")]
    body = per_n_table(m, "rollout", "sparse", columns)
    caption = (
        f"Open-loop rollout on held-out trajectories from every start step: per-object pose $L_2$ at horizon {h} "
        "(yaw wrapped), dense's mean over sparse's, and the mover-only $L_2$ (objects whose pose at the horizon "
        f"differs from the start by more than the change thresholds), sparse / no-op; {seeds_phrase(m.used)}."
    )
    return Built(caption, body, size="\\scriptsize", tabcolsep="2.5pt")


def transfer(m: Metrics, models: list[str]) -> Built:
    """``models``: its rows' models, in order (config ``tables.transfer``)."""
    ns = m.required_ns("transfer", COUNT_INVARIANT)
    body = []
    for model in models:
        for trained in m.required_ns("transfer", model):
            name = f"{plain(label(model))} trained on N={trained}"
            cells = [label(model), f"$N{{=}}{trained}$"]
            for evaluated in ns:
                with m.lineage.cell(name, f"N={evaluated}", MEAN_STD + " (or cannot run)") as found:
                    f1 = m.transfer_f1_by_seed(model, trained, evaluated)
                    found.text = "cannot run" if f1 is None else cell(f1)
                cells.append(found)
            body.append(row(m.lineage.row(name, cells)))
    head = [
        row(["", "trained on", f"\\multicolumn{{{len(ns)}}}{{c}}{{F1 on $N$ objects}}"]),
        row(["", "", *(f"$N{{=}}{n}$" for n in ns)]),
    ]
    held = retention(m, COUNT_INVARIANT, ns)
    held = "needs at least two object counts" if held is None else f"{fixed(100 * held, 1)}\\%"
    split, subset = (tex_escape("/".join(names)) for names in split_names(m.used))
    caption = (
        f"Cross-count transfer: change-detection F1 of models trained at one object count on the {split} split "
        f"({subset} subset) of each; {label(COUNT_INVARIANT)} has count-invariant features, dense cannot take another "
        f"count. Retention of {label(COUNT_INVARIANT)} (mean over off-diagonal cells of F1 over the diagonal F1 of "
        f"its column, from the mean matrix): {held}; {seeds_phrase(m.used)}."
    )
    return Built(caption, tabular("@{}ll" + "c" * len(ns) + "@{}", head, body))


# ---------------------------------------------------------------- planning (Table IV, App. G)

# metric field, row or column title, digits (of its format, swm.plan.stats.FIELDS)
PLAN_COLUMNS = tuple(
    (f, title, DECIMALS[PLAN_FIELDS[f].format])
    for f, title in (("success", "success"), ("final_distance", "final dist.\\ (m)"))
)
POPULATION_NOTE = "the paper's $\\pm$ is the population std"


def planning(m: Metrics, success_radius: float) -> Built:
    n = m.only_n("planning")
    width = 2 + len(PLAN_COLUMNS)
    body = []
    for round1 in (False, True):  # the prediction-trained models in a block of their own
        if round1:
            body += ["\\midrule", row([f"\\multicolumn{{{width}}}{{@{{}}l}}{{\\emph{{round 1: prediction-trained}}}}"])]
        for name in (k for k in table_conditions(m.models("planning")) if condition(k).round1 == round1):
            shown = condition(name).label
            cells = [shown]
            with m.lineage.cell(plain(shown), "seeds", "the number of seeds with records") as found:
                found.text = str(len({r.get("seed") for r in m.take("planning", name, n)}))
            cells.append(found)
            for field, title, digits in PLAN_COLUMNS:
                with m.lineage.cell(plain(shown), plain(title), MEAN_STD) as found:
                    found.text = cell(values(name, field, "planning")(m, n), digits)
                cells.append(found)
            body.append(row(m.lineage.row(plain(shown), cells)))
    head = [row(["condition", "seeds", *(title for _, title, _ in PLAN_COLUMNS)])]
    caption = (
        f"Planning on the push-to-goal task ($N{{=}}{n}$ objects; success: box 0 within "
        f"{100 * success_radius:g}\\,cm of the goal): success rate and final box--goal distance, "
        f"{episodes_phrase(m.used)}; {seeds_phrase(m.used)} (seeds: how many a condition ran), where "
        f"{POPULATION_NOTE}. Round 1: the models trained for prediction, under the same planner."
    )
    return Built(caption, tabular("@{}l" + "c" * (width - 1) + "@{}", head, body))


def planseed(m: Metrics) -> Built:
    n = m.only_n("planning")
    learned = [name for name in table_conditions(m.models("planning")) if m.learned(name, n)]
    records = {name: {r.seed: r for r in m.take("planning", name, n)} for name in learned}
    seeds = sorted({seed for found in records.values() for seed in found})
    body = []
    for field, title, digits in PLAN_COLUMNS:
        if body:
            body.append("\\midrule")
        body.append(row([f"\\multicolumn{{{len(seeds) + 2}}}{{@{{}}l}}{{{title}}}"]))
        for name in learned:
            shown = condition(name).label
            row_name = f"{plain(title)}: {plain(shown)}"
            cells = [shown]
            for s in seeds:
                if s not in records[name]:
                    cells.append("--")
                    continue
                with m.lineage.cell(row_name, f"seed {s}", "one seed's value") as found:
                    found.text = fixed(float(records[name][s].get(field)), digits)
                cells.append(found)
            with m.lineage.cell(row_name, "mean ± std", MEAN_STD) as found:
                found.text = cell(values(name, field, "planning")(m, n), digits)
            body.append(row(m.lineage.row(row_name, [*cells, found])))
    head = [row(["condition", *(f"seed {s}" for s in seeds), "mean $\\pm$ std"])]
    caption = (
        f"Planning per training seed ($N{{=}}{n}$): success rate and final box--goal distance (m) of each "
        f"condition played per training seed (a checkpoint, or random actions, per seed; the same layouts), "
        f"{episodes_phrase(m.used)}; the last column: {seeds_phrase(m.used)} "
        f"(the paper's App.~G uses the population std)."
    )
    return Built(caption, tabular("@{}l" + "c" * (len(seeds) + 1) + "@{}", head, body))


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, Lineage]:
    """The table's text and the lineage of its cells."""
    name = args["name"]
    settings = verb.settings(f"table {name}", outputs.entry("tables", name)[1], cfg)
    m = load(args["metrics"], context=f"table {name}")
    built = outputs.builder("tables", name)(m, **settings)
    text = table(built.body, built.caption, f"tab:{name}", built.wide, built.size, built.tabcolsep)
    return latex_header(prov()) + text, m.lineage


ARGUMENTS = verb.arguments(
    name=("which table", outputs.Names("tables")),
    out="LaTeX file to write",
    config="JSON config slice: '{}', or the settings a table's TABLES entry names",
)
CONTRACT = verb.rendering(ARGUMENTS, rendered, verb.metric_files)
