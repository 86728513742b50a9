"""The rollout diagnosis, rendered: what the open-loop rollout error is made of.

Its table (one row per model, N and seed), its figure (four panels over the horizon) and its
macros (in ``numbers.tex``, declared in ``workflow/reference/macros.yaml``), all from the
`diagnosis` metric kind (``swm.eval.diagnosis``), of sparse and no-op at every N and of the
variants that test a cause (config ``evaluation.diagnosis``: sparse trained to convergence,
sparse trained on every transition) where they are trained. None of it is the paper's.
"""

from __future__ import annotations

from functools import partial
from typing import Callable

import numpy as np

from swm.errors import PipelineError
from swm.render import style
from swm.render.figures import Band, series
from swm.results.latex import fixed, row, tabular
from swm.results.lineage import plain
from swm.results.load import Metrics, split_phrase
from swm.render.registry import label, text
from swm.render.tables import Built

MODELS = ("sparse", "sparse_converged", "sparse_all", "noop")  # in order; a model without records is left out
# sparse and no-op at every N, and the variants where config evaluation.diagnosis trains them
TABLES = {
    "rollout_diagnosis": {
        "reads": [
            ["diagnosis", ["sparse", "noop"]],
            ["diagnosis", "evaluation.diagnosis.variants", "evaluation.diagnosis.objects"],
        ],
        "builder": "table",
    }
}
FIGURES = {"rollout_diagnosis": {"reads": ["table:rollout_diagnosis"], "builder": "figure"}}
# its macros: workflow/reference/macros.yaml, per_n.rollout_diagnosis
MACROS = {"rollout_diagnosis": {"reads": ["table:rollout_diagnosis"]}}


def columns_at(h: int) -> list[tuple[str, str, Callable]]:
    """(head, sub-head, record -> text) of one seed's row, at horizon index ``h``; '--' for a
    measure with nothing to measure (no-op gates nothing)."""
    at = f".{h}"

    def number(r, field: str, scale: float, digits: int) -> str:
        value = r.get(field)
        return "--" if value is None else fixed(scale * float(value), digits)

    def pair(a: str, b: str, scale: float = 1.0, digits: int = 2) -> Callable:
        return lambda r: f"{number(r, a, scale, digits)} / {number(r, b, scale, digits)}"

    def one(a: str, scale: float = 1.0, digits: int = 3) -> Callable:
        return lambda r: number(r, a, scale, digits)

    def most_outside(r) -> str:
        shares = r.get("first_off.outside_events")
        if shares is None:
            return "--"
        names = r.get("first_off.features")
        i = int(np.argmax(shares))
        return f"{plain(names[i])} {fixed(100 * shares[i], 0)}"

    return [
        ("$L_2$", "", one("closed_loop.l2.overall" + at)),
        ("transl.", "(m)", one("closed_loop.translation.overall" + at)),
        ("yaw", "(rad)", one("closed_loop.yaw.overall" + at)),
        ("oracle-gate", "$L_2$", one("oracle_gate.l2.overall" + at)),
        ("off table \\%", "gate / oracle", pair("closed_loop.off_table" + at, "oracle_gate.off_table" + at, 100, 1)),
        (
            "gate, changed",
            "1-step / closed",
            pair("closed_loop.onestep_gate.changed" + at, "closed_loop.gate.changed" + at),
        ),
        (
            "gate, unch.",
            "1-step / closed",
            pair("closed_loop.onestep_gate.unchanged" + at, "closed_loop.gate.unchanged" + at),
        ),
        (
            "gated--pusher",
            "1-step / closed (cm)",
            pair(
                "closed_loop.gated_pusher_distance.onestep" + at,
                "closed_loop.gated_pusher_distance.closed" + at,
                100,
                1,
            ),
        ),
        (
            "movers, 1-step",
            "transl.\\ / no-op (cm)",
            pair("onestep.translation.model", "onestep.translation.noop", 100, 2),
        ),
        (
            "step ratio",
            "hard / other",
            pair("heldout_onestep.hard.step_ratio", "heldout_onestep.other.step_ratio", 1, 1),
        ),
        (
            "first off",
            "OOD \\% (most)",
            lambda r: (
                f"{fixed(100 * float(r.get('first_off.outside_any')), 0)} ({most_outside(r)})"
                if r.get("first_off.events")
                else "--"
            ),
        ),
    ]


def table(m: Metrics) -> Built:
    ends = {
        r.get("horizon", note=False)[-1]
        for model in MODELS
        for n in m.ns("diagnosis", model)
        for r in m.take("diagnosis", model, n)
    }
    if len(ends) != 1:
        raise PipelineError(
            f"table rollout_diagnosis: diagnosis records end at horizons {sorted(ends) or 'none'}, "
            "not one (is there a diagnosis file of sparse among the inputs?)"
        )
    horizon = ends.pop()
    columns = columns_at(horizon - 1)
    body = []
    for model in (name for name in MODELS if m.ns("diagnosis", name)):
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
        "range of the train split's inputs (its hard subset), and the feature most often outside (its share). Sparse (converged) and sparse "
        "(every transition) are not the paper's: the same model trained to convergence, and trained on every "
        "transition instead of the hard subset; no-op for reference."
    )
    return Built(
        caption,
        tabular("@{}lcc" + "c" * len(columns) + "@{}", head, body),
        wide=True,
        size="\\scriptsize",
        tabcolsep="2pt",
    )


# ---------------------------------------------------------------- the figure


def curve(m: Metrics, model: str, n: int, field: str, scale: float = 1.0) -> Band:
    """``model``'s diagnosis curve ``field`` (a value per horizon) at N, times ``scale``."""
    records = m.take("diagnosis", model, n)
    return Band.of(
        records[0].get("horizon"), [[None if v is None else scale * v for v in r.get(field)] for r in records]
    )


def figure(m: Metrics, cfg: dict):
    n = min(m.required_ns("diagnosis", "sparse"))
    models = [model for model in MODELS if n in m.ns("diagnosis", model)]
    op = "mean ± sample std over seeds at each horizon"
    fig = style.figure(style.TEXT_WIDTH, 2.9)
    axes = fig.subplots(1, 4)
    panels = (
        (
            "(a) off the table (%)",
            [(model, "closed_loop.off_table", "-", text(model)) for model in models]
            + [("sparse", "oracle_gate.off_table", "--", "sparse, oracle gate")],
            100,
        ),
        (
            "(b) translation error (m)",
            [(model, "closed_loop.translation.overall", "-", text(model)) for model in models]
            + [("sparse", "oracle_gate.translation.overall", "--", "sparse, oracle gate")],
            1,
        ),
        (
            "(c) sparse's gate firing rate",
            [
                ("sparse", "closed_loop.gate.changed", "-", "changed, closed loop"),
                ("sparse", "closed_loop.onestep_gate.changed", "--", "changed, teacher-forced"),
                ("sparse", "closed_loop.gate.unchanged", ":", "unchanged, closed loop"),
                ("sparse", "closed_loop.onestep_gate.unchanged", "-.", "unchanged, teacher-forced"),
            ],
            1,
        ),
        (
            "(d) gated object to pusher (m)",
            [
                ("sparse", "closed_loop.gated_pusher_distance.closed", "-", "closed loop (fed-back pose)"),
                ("sparse", "closed_loop.gated_pusher_distance.onestep", "--", "teacher-forced (logged pose)"),
            ],
            1,
        ),
    )
    for ax, (title, lines, scale) in zip(axes, panels):
        for model, field, dash, name in lines:
            band = series(
                m,
                f"{title.split(' ', 1)[0]} diagnosis N={n}",
                name,
                op,
                partial(curve, m, model, n, field, scale),
            )
            band.draw(
                ax, style.colour(model) if len({mo for mo, *_ in lines}) > 1 else "black", linestyle=dash, label=name
            )
        ax.set_title(title, loc="left", fontsize=7)
        ax.set_xlabel("horizon (steps)", fontsize=6)
        ax.tick_params(labelsize=6)
        style.legend_below(ax, ncol=1, fontsize=5)
    fig.suptitle(f"Rollout diagnosis, N={n}, held-out trajectories", fontsize=7)
    return fig
