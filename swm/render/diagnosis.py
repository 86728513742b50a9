"""The rollout diagnosis, not the paper's: what the open-loop rollout error is made of.

Its table, figure and macros (``workflow/reference/macros.yaml``) read the `diagnosis` metric kind of sparse and
no-op at every N, and of the variants that test a cause (config ``evaluation.diagnosis``) where they are trained.
"""

from __future__ import annotations

from functools import partial
from typing import Callable

import numpy as np

from swm.errors import PipelineError
from swm.render import style
from swm.results import outputs
from swm.render.figures import horizon_band, series
from swm.results.latex import fixed, row, tabular
from swm.results.lineage import plain
from swm.results.load import Metrics, split_phrase
from swm.render.registry import label, text
from swm.render.tables import Built

# the model diagnosed and the reference, at every N, and the variants where config evaluation.diagnosis trains them
TABLES = {
    "rollout_diagnosis": {
        "reads": [
            ["diagnosis", ["sparse", "noop"]],
            ["diagnosis", "evaluation.diagnosis.variants", "evaluation.diagnosis.objects"],
        ],
        "config": {"variants": "evaluation.diagnosis.variants"},
        "builder": "table",
    }
}
FIGURES = {
    "rollout_diagnosis": {
        "reads": ["table:rollout_diagnosis"],
        "config": {"variants": "evaluation.diagnosis.variants"},
        "builder": "figure",
    }
}


def shown(variants: list[str]) -> tuple[str, list[str]]:
    """The model diagnosed, and every model of the table in order: it, its variants, the reference
    (a model without records is left out where they are read)."""
    diagnosed, reference = outputs.roles("tables", "rollout_diagnosis", "diagnosis")
    return diagnosed, [diagnosed, *variants, reference]


# its macros: workflow/reference/macros.yaml, per_n.rollout_diagnosis
MACROS = {"rollout_diagnosis": {"reads": ["table:rollout_diagnosis"]}}


# head, sub-head, the fields shown as the cell shows them ('a / b' for two; {h}: at the table's horizon), scale, digits
COLUMNS = [
    ("$L_2$", "", "closed_loop.l2.overall.{h}", 1, 3),
    ("transl.", "(m)", "closed_loop.translation.overall.{h}", 1, 3),
    ("yaw", "(rad)", "closed_loop.yaw.overall.{h}", 1, 3),
    ("oracle-gate", "$L_2$", "oracle_gate.l2.overall.{h}", 1, 3),
    ("off table \\%", "gate / oracle", "closed_loop.off_table.{h} / oracle_gate.off_table.{h}", 100, 1),
    ("gate, changed", "1-step / closed", "closed_loop.onestep_gate.changed.{h} / closed_loop.gate.changed.{h}", 1, 2),
    ("gate, unch.", "1-step / closed", "closed_loop.onestep_gate.unchanged.{h} / closed_loop.gate.unchanged.{h}", 1, 2),
    (
        "gated--pusher",
        "1-step / closed (cm)",
        "closed_loop.gated_pusher_distance.onestep.{h} / closed_loop.gated_pusher_distance.closed.{h}",
        100,
        1,
    ),
    ("movers, 1-step", "transl.\\ / no-op (cm)", "onestep.translation.model / onestep.translation.noop", 100, 2),
    ("step ratio", "hard / other", "heldout_onestep.hard.step_ratio / heldout_onestep.other.step_ratio", 1, 1),
]


def number(r, field: str, scale: float, digits: int) -> str:
    value = r.get(field)
    return "--" if value is None else fixed(scale * float(value), digits)


def first_off(r) -> str:
    """The share of first steps off the table with an input outside the train range, and the feature most often so."""
    if not r.get("first_off.events"):
        return "--"
    outside = fixed(100 * float(r.get("first_off.outside_any")), 0)
    shares = r.get("first_off.outside_events")
    if shares is None:
        return f"{outside} (--)"
    i = int(np.argmax(shares))
    return f"{outside} ({plain(r.get('first_off.features')[i])} {fixed(100 * shares[i], 0)})"


def columns_at(h: int) -> list[tuple[str, str, Callable]]:
    """(head, sub-head, record -> text) of one seed's row at horizon index ``h``; '--' where no-op gates nothing."""

    def shown(fields: str, scale: float, digits: int) -> Callable:
        return lambda r: " / ".join(number(r, field.format(h=h), scale, digits) for field in fields.split(" / "))

    columns = [(head, sub, shown(fields, scale, digits)) for head, sub, fields, scale, digits in COLUMNS]
    return [*columns, ("first off", "OOD \\% (most)", first_off)]


def table(m: Metrics, variants: list[str]) -> Built:
    diagnosed, models = shown(variants)
    ends = {
        r.get("horizon", note=False)[-1]
        for model in models
        for n in m.ns("diagnosis", model)
        for r in m.take("diagnosis", model, n)
    }
    if len(ends) != 1:
        raise PipelineError(
            f"table rollout_diagnosis: diagnosis records end at horizons {sorted(ends) or 'none'}, "
            f"not one (is there a diagnosis file of {diagnosed} among the inputs?)"
        )
    horizon = ends.pop()
    columns = columns_at(horizon - 1)
    body = []
    for model in (name for name in models if m.ns("diagnosis", name)):
        if body:
            body.append("\\midrule")
        for n in m.ns("diagnosis", model):
            for r in m.take("diagnosis", model, n):
                name = f"{plain(label(model))}, N={n}, seed {r.seed}"
                cells = [label(model), str(n), str(r.seed)]
                for head, sub, render in columns:
                    with m.lineage.cell(name, plain(f"{head} {sub}"), "one seed's value(s)") as found:
                        found.text = render(r)
                    cells.append(found)
                body.append(row(m.lineage.row(name, cells)))
    head = [row(["model", "$N$", "seed", *(h for h, _, _ in columns)]), row(["", "", "", *(s for _, s, _ in columns)])]
    half = {r.data["table_half"] for r in m.used}
    seeds = sorted({r.seed for r in m.used})
    not_the_papers = " and ".join(label(variant) for variant in variants)
    not_the_papers = not_the_papers[:1].upper() + not_the_papers[1:]
    caption = (
        f"What the open-loop rollout error is made of, one row per seed ({len(seeds)} seed{'s' * (len(seeds) > 1)}: "
        f"{', '.join(map(str, seeds))}), at horizon {horizon} on the held-out trajectories "
        "unless said: pose $L_2$ and its translation and wrapped-yaw parts (mean over objects and starts); $L_2$ with "
        "the step's true change mask as the gate; the share of predicted objects off the table "
        f"($|x|$ or $|y| > {'/'.join(fixed(v, 2) for v in sorted(half))}$\\,m) with the model's gate and the oracle "
        "gate; the gate's firing rate on changed and unchanged objects teacher-forced on the same logged steps and "
        "in closed loop; the median distance of a gated object to the pusher (teacher-forced: the logged pose; "
        "closed loop: the fed-back one); on the changed objects of the "
        f"{split_phrase(m.used)}, the one-step translation error against no-op's; the median ratio of predicted to "
        "true step on gated changed objects of the held-out transitions in the hard subset and of the others; "
        "at each object's first predicted step off the table, the share of its inputs with a feature outside the "
        "range of the train split's inputs (its hard subset), and the feature most often outside (its share). "
        f"{not_the_papers} are not the paper's: the same model trained to convergence, "
        f"and trained on every transition instead of the hard subset; {label(models[-1])} for reference."
    )
    spec = "@{}lcc" + "c" * len(columns) + "@{}"
    return Built(caption, tabular(spec, head, body), wide=True, size="\\scriptsize", tabcolsep="2pt")


# ---------------------------------------------------------------- the figure


def figure(m: Metrics, cfg: dict):
    diagnosed, models = shown(cfg["variants"])
    n = min(m.required_ns("diagnosis", diagnosed))
    models = [model for model in models if n in m.ns("diagnosis", model)]
    op = "mean ± sample std over seeds at each horizon"
    fig = style.figure(style.TEXT_WIDTH, 2.9)
    axes = fig.subplots(1, 4)

    def every_model(field: str, oracle: str) -> list[tuple[str, str, str, str]]:
        """(model, field, line style, name) of ``field`` of every model, and of ``oracle`` of sparse."""
        lines = [(model, field, "-", text(model)) for model in models]
        return [*lines, (diagnosed, oracle, "--", f"{text(diagnosed)}, oracle gate")]

    panels = (
        ("(a) off the table (%)", every_model("closed_loop.off_table", "oracle_gate.off_table"), 100),
        (
            "(b) translation error (m)",
            every_model("closed_loop.translation.overall", "oracle_gate.translation.overall"),
            1,
        ),
        (
            f"(c) {text(diagnosed)}'s gate firing rate",
            [
                (diagnosed, "closed_loop.gate.changed", "-", "changed, closed loop"),
                (diagnosed, "closed_loop.onestep_gate.changed", "--", "changed, teacher-forced"),
                (diagnosed, "closed_loop.gate.unchanged", ":", "unchanged, closed loop"),
                (diagnosed, "closed_loop.onestep_gate.unchanged", "-.", "unchanged, teacher-forced"),
            ],
            1,
        ),
        (
            "(d) gated object to pusher (m)",
            [
                (diagnosed, "closed_loop.gated_pusher_distance.closed", "-", "closed loop (fed-back pose)"),
                (diagnosed, "closed_loop.gated_pusher_distance.onestep", "--", "teacher-forced (logged pose)"),
            ],
            1,
        ),
    )
    for ax, (title, lines, scale) in zip(axes, panels):
        panel = f"{title.split(' ', 1)[0]} diagnosis N={n}"
        several = len({model for model, *_ in lines}) > 1  # colours tell models apart, else line styles fields
        for model, field, dash, name in lines:
            band = series(m, panel, name, op, partial(horizon_band, m, "diagnosis", model, n, field, scale))
            band.draw(ax, style.colour(model) if several else "black", linestyle=dash, label=name)
        ax.set_title(title, loc="left", fontsize=7)
        ax.set_xlabel("horizon (steps)", fontsize=6)
        ax.tick_params(labelsize=6)
        style.legend_below(ax, ncol=1, fontsize=5)
    fig.suptitle(f"Rollout diagnosis, N={n}, held-out trajectories", fontsize=7)
    return fig
