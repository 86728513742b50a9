"""Verb `table`: one LaTeX table (booktabs, `\\input`-able) of ``TABLES`` or another module's, from metric JSON files.

Cells are mean ± sample std over seeds (the mean alone for one seed), ratios ratios of those means; a caption's
seeds and split are those of the records its table used.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from swm.provenance import latex_header
from swm.results import outputs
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
from swm.render import registry
from swm.render.registry import label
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
        """The cell at N of the row ``row_name``, with its lineage (a column without an operation is text)."""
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
    return operation(quantity.op)(lambda m, n: fmt(quantity(m, n)))


def stat(model: str, field: str, bold: bool = False, kind: str = "onestep", digits: int = 3) -> Render:
    return rendered_as(values(model, field, kind), lambda v: cell(v, digits, bold))


def count(model: str, field: str) -> Render:
    return operation("integer, identical over seeds (else mean ± sample std)")(
        lambda m, n: integer_cell(values(model, field, "efficiency")(m, n))
    )


def times(quantity: Quantity) -> Render:
    """A ratio quantity as '$1.1\\times$'."""
    return rendered_as(quantity, lambda x: f"${factor(x)}$")


def means(models: list[str], quantity: Callable[[str], Quantity], op: str) -> Render:
    """The seed means of ``models`` at N, two digits, as 'a / b'."""
    return operation(f"{op}, {' / '.join(map(label, models))}")(
        lambda m, n: " / ".join(fixed(quantity(model)(m, n), 2) for model in models)
    )


def blank(m: Metrics, n: int) -> str:
    return "--"


def header(lead: list[str], columns: list[Column]) -> list[str]:
    """The head row, and the sub-head row under it if a column has one."""
    rows = [row([*lead, *(c.head for c in columns)])]
    if any(c.sub for c in columns):
        rows.append(row([*("" for _ in lead), *(c.sub for c in columns)]))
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
    return tabular("@{}" + "c" * (len(columns) + 1) + "@{}", header(["$N$"], columns), body)


def block_title(width: int, title: str) -> str:
    return row([f"\\multicolumn{{{width}}}{{@{{}}l}}{{{title}}}"])


def describe(m: Metrics, spread: bool = True) -> str:
    where = split_phrase(m.used)
    return seeds_phrase(m.used, spread) + (f", {where}" if where else "")


# ---------------------------------------------------------------- the tables

# The paper's tables, in its order (swm.results.outputs); a table's builder is the function of
# its name. A read of listed models names the roles a builder takes by position (``roles``).
TABLES = {
    "headline": {"reads": [["onestep", ["sparse", "dense"]], ["efficiency", ["sparse", "dense"]]]},
    "ladder": {
        # the rung it argues for (in bold), and one without change detection (no F1)
        "reads": [["onestep", ["sparse", "noop"]], ["onestep", "tables.ladder"]],
        "config": {"models": "tables.ladder"},
    },
    "efficiency": {"reads": [["efficiency", ["sparse", "dense"]], ["latency", ["sparse", "dense"]]]},
    "ablation": {
        "reads": [["onestep", "ablation_names()", "ablation.objects"]],
        "config": {"sweep": "ablation_names()"},
    },
    "matched": {"reads": [["onestep", ["sparse", "dense_matched"]]]},
    "oraclegate": {"reads": [["onestep", ["sparse", "noop"]]]},
    "rollout": {
        # the ratio's numerator over its denominator, and the movers' pair
        "reads": [["rollout", ["sparse", "dense", "noop"]], ["rollout", "tables.rollout"]],
        "config": {"models": "tables.rollout"},
    },
    "transfer": {
        # the count-invariant model, whose retention the caption quotes, and the table's models
        "reads": [["transfer", ["sparse_invariant"]], ["transfer", "tables.transfer"]],
        "config": {"models": "tables.transfer"},
    },
    "planning": {"reads": [["planning", "planning.conditions"]], "config": {"success_radius": "env.success_radius"}},
    "planseed": {"reads": [["planning", "planning.conditions"]]},
}


def roles(table: str, kind: str) -> list[str]:
    return outputs.roles("tables", table, kind)


def headline(m: Metrics) -> Built:
    sparse, dense = roles("headline", "onestep")
    columns = [
        Column(label(sparse), stat(sparse, "detection.f1"), "F1"),
        Column(label(sparse), stat(sparse, "l2.overall"), "$L_2$"),
        Column(label(dense), stat(dense, "l2.overall"), "$L_2$"),
        Column("params", times(ratio(dense, sparse, "params", "efficiency")), f"{label(dense)}/{label(sparse)}"),
    ]
    body = per_n_table(m, "onestep", sparse, columns)
    caption = (
        "Prediction accuracy and efficiency: overall per-object pose $L_2$, change-detection F1 "
        f"and the ratio of parameter counts ({describe(m)})."
    )
    return Built(caption, body, tabcolsep="3pt")


LADDER_BLOCKS = [("overall $L_2$", "l2.overall"), ("unchanged-object $L_2$", "l2.unchanged"), ("F1", "detection.f1")]


def ladder(m: Metrics, models: list[str]) -> Built:
    argued, undetecting = roles("ladder", "onestep")

    def head(model: str) -> str:
        return f"\\textbf{{{label(model)}}}" if model == argued else label(model)

    def render(model: str, field: str) -> Render:
        return blank if field.startswith("detection.") and model == undetecting else stat(model, field, model == argued)

    ns = m.required_ns("onestep", argued)
    body = []
    for title, field in LADDER_BLOCKS:
        body += ["\\midrule"] if body else []
        body.append(block_title(len(models) + 1, title))
        body += per_n_rows(m, ns, [Column(head(model), render(model, field)) for model in models], block=title)
    caption = (
        "Capacity-matched ladder: each rung adds one ingredient (dense-residual: a dense MLP "
        "predicting residuals; \\textsc{oc-abs}: shared per-object MLP, absolute poses; "
        "\\textsc{oc-res}: always-applied residual; sparse: gated residual). Blocks: overall "
        "and unchanged-object per-object pose $L_2$, and change-detection F1 (ungated masks "
        f"thresholded at $\\epsilon_p$); {describe(m)}."
    )
    heads = header(["$N$"], [Column(head(model), blank) for model in models])
    return Built(caption, tabular("@{}c" + "c" * len(models) + "@{}", heads, body), wide=True)


def efficiency(m: Metrics) -> Built:
    sparse, dense = roles("efficiency", "efficiency")
    pair = roles("efficiency", "latency")
    latency = means(pair, lambda model: mean(model, "latency_ms.median", "latency"), "seed means")
    columns = [
        Column(label(sparse), count(sparse, "params"), "params"),
        Column(label(dense), count(dense, "params"), "params"),
        Column("param", times(ratio(dense, sparse, "params", "efficiency")), "ratio"),
        Column(label(sparse), count(sparse, "flops"), "FLOPs"),
        Column(label(dense), count(dense, "flops"), "FLOPs"),
        Column("lat.\\ (ms)", latency, "/".join(map(label, pair))),
    ]
    body = per_n_table(m, "efficiency", sparse, columns)
    setting = {
        field: "/".join(str(v) for v in sorted({r.data[field] for r in m.used if r.data["kind"] == "latency"}))
        for field in ("threads", "warmup", "calls")
    }  # a setting over the records used, e.g. '1', or '1/4' if they differ
    caption = (
        "Efficiency: parameters, forward FLOPs at batch 1, and median CPU latency per call at batch 1 "
        f"({setting['threads']} thread(s), {setting['warmup']} warm-up and {setting['calls']} "
        f"timed calls); {describe(m, spread=False)}."
    )
    return Built(caption, body, tabcolsep="3.5pt")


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
    lead = ["$N$"] if len(ns) > 1 else []  # an N column only when the sweep spans several counts
    body = []
    for (n, lam), model in groups.items():
        name = f"N={n}, lambda_s={lam:g}"
        cells = [*([str(n)] if lead else []), f"{lam:g}"]
        cells += [Column(h, stat(model, field), sub).cell(m, n, name) for h, sub, field in ABLATION_COLUMNS]
        body.append(row(m.lineage.row(name, cells)))
    head = header([*lead, "$\\lambda_s$"], [Column(h, blank, sub) for h, sub, _ in ABLATION_COLUMNS])
    spec = "@{}" + "c" * (len(lead) + 1 + len(ABLATION_COLUMNS)) + "@{}"
    objects = " and ".join(f"$N{{=}}{n}$" for n in ns)
    caption = f"Effect of the sparsity weight $\\lambda_s$ on the gate ({objects} objects); {describe(m)}."
    return Built(caption, tabular(spec, head, body), wide=True)


def matched(m: Metrics) -> Built:
    sparse, matched_dense = roles("matched", "onestep")
    columns = [
        Column(label(model), stat(model, field), sub)
        for field, sub in (("l2.overall", "$L_2$"), ("detection.f1", "F1"))
        for model in (sparse, matched_dense)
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
        Column(label(noop), stat(noop, "l2.changed")),
    ]
    body = per_n_table(m, "onestep", sparse, columns)
    caption = (
        f"Changed-object $L_2$ of {label(sparse)} with its predicted gate and with the ground-truth "
        f"mask as gate, and of {label(noop)} ({describe(m)})."
    )
    return Built(caption, body)


def rollout(m: Metrics, models: list[str]) -> Built:
    h = m.last_horizon()
    sparse, dense, noop = roles("rollout", "rollout")
    movers = means([sparse, noop], lambda model: mean_at_end(model, "l2.mover"), f"seed means at horizon {h}")
    columns = [Column(label(model), rendered_as(at_end(model, L2), cell)) for model in models]
    columns += [
        Column(f"{label(sparse)} vs.", times(ratio_at_end(dense, sparse)), label(dense)),
        Column("movers $L_2$", movers, f"{label(sparse)} / {label(noop)}"),
    ]
    body = per_n_table(m, "rollout", sparse, columns)
    caption = (
        f"Open-loop rollout on held-out trajectories from every start step: per-object pose $L_2$ at horizon {h} "
        f"(yaw wrapped), {label(dense)}'s mean over {label(sparse)}'s, and the mover-only $L_2$ (objects whose pose "
        "at the horizon differs from the start by more than the change thresholds), "
        f"{label(sparse)} / {label(noop)}; {seeds_phrase(m.used)}."
    )
    return Built(caption, body, size="\\scriptsize", tabcolsep="2.5pt")


def transfer(m: Metrics, models: list[str]) -> Built:
    (invariant,) = outputs.roles("tables", "transfer", "transfer")
    ns = m.required_ns("transfer", invariant)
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
    held = retention(m, invariant, ns)
    held = "needs at least two object counts" if held is None else f"{fixed(100 * held, 1)}\\%"
    split, subset = (tex_escape("/".join(names)) for names in split_names(m.used))
    fixed_count = " and ".join(label(model) for model in models if model != invariant)
    caption = (
        f"Cross-count transfer: change-detection F1 of models trained at one object count on the {split} split "
        f"({subset} subset) of each; {label(invariant)} has count-invariant features, {fixed_count} cannot "
        f"take another count. Retention of {label(invariant)} (mean over off-diagonal cells of F1 over the "
        f"diagonal F1 of its column, from the mean matrix): {held}; {seeds_phrase(m.used)}."
    )
    return Built(caption, tabular("@{}ll" + "c" * len(ns) + "@{}", head, body))


# ---------------------------------------------------------------- planning (Table IV, App. G)

# metric field, row or column title, digits (of its format, swm.plan.stats.FIELDS)
PLAN_COLUMNS = tuple(
    (f, title, DECIMALS[PLAN_FIELDS[f].format])
    for f, title in (("success", "success"), ("final_distance", "final dist.\\ (m)"))
)


def planning(m: Metrics, success_radius: float) -> Built:
    n = m.only_n("planning")
    width = 2 + len(PLAN_COLUMNS)
    body = []
    for round1 in (False, True):  # the prediction-trained models in a block of their own
        if round1:
            body += ["\\midrule", block_title(width, "\\emph{round 1: prediction-trained}")]
        for name in (k for k in table_conditions(m.models("planning")) if condition(k).round1 == round1):
            shown = plain(condition(name).label)
            with m.lineage.cell(shown, "seeds", "the number of seeds with records") as seeds:
                seeds.text = str(len({r.get("seed") for r in m.take("planning", name, n)}))
            cells = [condition(name).label, seeds]
            for field, title, digits in PLAN_COLUMNS:
                cells.append(Column(title, stat(name, field, kind="planning", digits=digits)).cell(m, n, shown))
            body.append(row(m.lineage.row(shown, cells)))
    head = [row(["condition", "seeds", *(title for _, title, _ in PLAN_COLUMNS)])]
    caption = (
        f"Planning on the push-to-goal task ($N{{=}}{n}$ objects; success: box 0 within "
        f"{100 * success_radius:g}\\,cm of the goal): success rate and final box--goal distance, "
        f"{episodes_phrase(m.used)}; {seeds_phrase(m.used)} (seeds: how many a condition ran), where "
        "the paper's $\\pm$ is the population std. Round 1: the models trained for prediction, under the same planner."
    )
    return Built(caption, tabular("@{}l" + "c" * (width - 1) + "@{}", head, body))


def planseed(m: Metrics) -> Built:
    n = m.only_n("planning")
    learned = [name for name in table_conditions(m.models("planning")) if m.learned(name, n)]
    records = {name: {r.seed: r for r in m.take("planning", name, n)} for name in learned}
    seeds = sorted({seed for found in records.values() for seed in found})
    body = []
    for field, title, digits in PLAN_COLUMNS:
        body += ["\\midrule"] if body else []
        body.append(block_title(len(seeds) + 2, title))
        for name in learned:
            row_name = f"{plain(title)}: {plain(condition(name).label)}"
            cells = [condition(name).label]
            for s in seeds:
                if s not in records[name]:
                    cells.append("--")
                    continue
                with m.lineage.cell(row_name, f"seed {s}", "one seed's value") as found:
                    found.text = fixed(float(records[name][s].get(field)), digits)
                cells.append(found)
            mean_std = Column("mean ± std", stat(name, field, kind="planning", digits=digits)).cell(m, n, row_name)
            body.append(row(m.lineage.row(row_name, [*cells, mean_std])))
    head = [row(["condition", *(f"seed {s}" for s in seeds), "mean $\\pm$ std"])]
    caption = (
        f"Planning per training seed ($N{{=}}{n}$): success rate and final box--goal distance (m) of each "
        f"condition played per training seed (a checkpoint, or random actions, per seed; the same layouts), "
        f"{episodes_phrase(m.used)}; the last column: {seeds_phrase(m.used)} "
        f"(the paper's App.~G uses the population std)."
    )
    return Built(caption, tabular("@{}l" + "c" * (len(seeds) + 1) + "@{}", head, body))


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, Lineage]:
    name = args["name"]
    settings = verb.settings(f"table {name}", outputs.entry("tables", name)[1], cfg)
    registry.use(cfg.get("styles", {}))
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
