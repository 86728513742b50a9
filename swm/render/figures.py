"""Verb `figure`: a figure of ``FIGURES`` or another module's (PDF, and a PNG beside it) from metric JSON files.

Every plotted series is computed inside ``Lineage.series`` and recorded as the values it plots (``Plotted``),
so that ``rebuild`` can re-derive it for ``swm audit --recompute``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import partial
from typing import Callable

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon, Rectangle

from swm.errors import ArtifactError, PipelineError
from swm.render import style
from swm.results import outputs
from swm.results import verb
from swm.results.latex import mean_std
from swm.results.lineage import Lineage
from swm.results.load import Metrics, Record, load, split_names
from swm.render import registry
from swm.render.registry import text
from swm.state import wrap_angle


def numbers(values) -> str:
    """Values as plotted, at 6 significant digits; '--' where there is none."""
    return " ".join("--" if v is None or v != v else f"{float(v):.6g}" for v in values)


class Plotted:
    """A series as plotted; the lineage records its fields (flattened, None left out) as 'x 0 1 2; mean 0.1 0.2'."""

    def text(self) -> str:
        fields = [(name, np.ravel(v)) for name, v in vars(self).items() if v is not None]
        return "; ".join(f"{name} {numbers(values)}" for name, values in fields)


def series(m: Metrics, panel: str, name: str, op: str, compute: Callable[[], Plotted]):
    return m.lineage.series(panel, name, op, compute, Plotted.text)


@dataclass(frozen=True)
class Band(Plotted):
    """A curve as plotted: x, the mean over seeds at each x, ± the sample std (None for one seed)."""

    x: np.ndarray
    mean: np.ndarray
    std: np.ndarray | None = None

    @classmethod
    def of(cls, x, rows) -> Band:
        """The band of ``rows`` ([seeds, x], None for a missing value) over ``x``."""
        values = np.array([[np.nan if v is None else v for v in row] for row in rows], float)
        return cls(np.asarray(x), values.mean(axis=0), values.std(axis=0, ddof=1) if len(values) > 1 else None)

    def draw(self, ax, colour: str, **line) -> None:
        ax.plot(self.x, self.mean, color=colour, **line)
        if self.std is not None:
            ax.fill_between(self.x, self.mean - self.std, self.mean + self.std, color=colour, alpha=0.15, linewidth=0)


# ---------------------------------------------------------------- qualitative
# scenes (rows) x the truth and each model of the declaration: an object
# that moved past the change thresholds has its next pose outlined, an arrow when it moved in xy

TRUTH = ("truth", "ground truth")  # the first panel: its name for ``panel_data`` and its title


def corners(x: float, y: float, yaw: float, half: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    square = np.array([[-half, -half], [half, -half], [half, half], [-half, half]])
    return square @ np.array([[c, s], [-s, c]]) + np.array([x, y])


@dataclass(frozen=True)
class Scene(Plotted):
    """One panel of a scene: the objects' current and next poses, which are outlined, the goal and the pusher."""

    current: list
    next: list
    outlined: list[bool]
    goal: list
    pusher: list


SURFACE = {"facecolor": style.SCENE["table"], "edgecolor": style.SCENE["table_edge"]}  # the table, the paper's span
# an arrow at true length in data units, and a dot at its tip that keeps a displacement far
# shorter than a box visible without lengthening it
ARROW = {"angles": "xy", "scale_units": "xy", "scale": 1, "width": 0.007, "headwidth": 3, "headlength": 3.5}
TIP = {"marker": "o", "markersize": 2.2, "linestyle": "none", "zorder": 3}
NEXT_POSE = {"closed": True, "fill": False, "linewidth": 0.6, "linestyle": (0, (2, 1.5)), "zorder": 2}


def scene_panel(ax, scene: Scene, colour: str, cfg: dict) -> None:
    half, table = cfg["box_half_size"], cfg["table_half"]
    ax.add_patch(Rectangle((-table, -table), 2 * table, 2 * table, **SURFACE, linewidth=0.8, zorder=0))
    ax.plot(*scene.goal, marker="*", markersize=8, color=style.SCENE["goal"], zorder=2, linestyle="none")
    ax.plot(*scene.pusher, marker="o", markersize=5, color=style.SCENE["pusher"], zorder=4, linestyle="none")
    arrows = []
    for cur, new, lit in zip(scene.current, scene.next, scene.outlined):
        edge = (
            {"edgecolor": colour, "linewidth": 1.6} if lit else {"edgecolor": style.SCENE["box_edge"], "linewidth": 0.6}
        )
        ax.add_patch(Polygon(corners(*cur, half), closed=True, facecolor=style.SCENE["box"], **edge, zorder=1))
        dx, dy = new[0] - cur[0], new[1] - cur[1]
        if math.hypot(dx, dy) > cfg["eps_xy"] or abs(wrap_angle(new[2] - cur[2])) > cfg["eps_yaw"]:
            ax.add_patch(Polygon(corners(*new, half), edgecolor=colour, **NEXT_POSE))
        if math.hypot(dx, dy) > cfg["eps_xy"]:
            arrows.append((cur[0], cur[1], dx, dy))
    if arrows:
        x, y, u, v = np.array(arrows).T
        ax.quiver(x, y, u, v, color=colour, **ARROW, headaxislength=3, zorder=3)
        ax.plot(x + u, y + v, color=colour, **TIP)
    ax.set(xlim=(-table * 1.04, table * 1.04), ylim=(-table * 1.04, table * 1.04), aspect="equal", xticks=[], yticks=[])
    ax.spines[:].set_visible(False)


def qualitative(m: Metrics, cfg: dict):
    models = outputs.roles("figures", "qualitative", "qualitative")
    panels = [TRUTH, *((model, text(model)) for model in models)]
    scenes = [
        (r, i, scene)
        for n in m.required_ns("qualitative")
        for r in m.take("qualitative", None, n)
        for i, scene in enumerate(r.get("scenes", note=False))
    ]
    if not scenes:
        raise PipelineError(f"{m.context}: no qualitative scenes among the inputs")
    fig = style.figure(style.COLUMN_WIDTH * 1.3, 1.45 * len(scenes) + 0.45)
    axes = fig.subplots(len(scenes), len(panels), squeeze=False)
    for i, (record, index, scene) in enumerate(scenes):
        where = f"N={record.data['n']} seed {record.seed} episode {scene['episode']} step {scene['step']}"
        for j, (model, title) in enumerate(panels):
            shown = series(m, where, title, "as stored (one scene)", partial(panel_data, record, index, model))
            scene_panel(axes[i, j], shown, style.colour(model), cfg)
            if i == 0:
                axes[i, j].set_title(title)
        ylabel = f"N={record.data['n']}, seed {record.seed}\nepisode {scene['episode']}, step {scene['step']}"
        axes[i, 0].set_ylabel(ylabel, fontsize=6)
    gated = ", ".join(text(model) for model in models if model in scenes[0][2].get("gates", {}))
    fig.supxlabel(
        "arrows: current to next xy at true scale, dot at the next xy; dashed: next pose;\n"
        f"thick outline: truly changed (ground truth), gate on ({gated})",
        fontsize=6,
    )
    return fig


def panel_data(record: Record, index: int, model: str) -> Scene:
    """Panel ``model`` of scene ``index``: the truth with its changed mask, a model with its gate (or none)."""
    at = f"scenes.{index}"
    current = record.get(f"{at}.current")
    if model == TRUTH[0]:
        nxt, lit = record.get(f"{at}.truth"), record.get(f"{at}.changed")
    else:
        nxt = record.get(f"{at}.predictions.{model}")
        gated = model in record.get(at, note=False).get("gates", {})
        lit = record.get(f"{at}.gates.{model}") if gated else [False] * len(current)
    if len(nxt) != len(current) or len(lit) != len(current):
        raise ArtifactError(
            f"{record.path}: scene {index} has {model} for {len(nxt)} objects, current for {len(current)}"
        )
    return Scene(current, nxt, [bool(x) for x in lit], record.get(f"{at}.goal"), record.get(f"{at}.pusher"))


# ---------------------------------------------------------------- deadband
# (a) the swept model's precision/recall/F1 against the deadband tau (log axis), a colour per N,
# the paper's span shaded; (b) its precision-recall curve over tau, beside the operating point
# of the model that gates

CURVES = (("f1", "F1", "-"), ("precision", "precision", "--"), ("recall", "recall", ":"))
MM = 1e3  # the sweep is drawn in millimetres
DOT = {"marker": "o", "markersize": 2.5}  # a tau of the precision-recall curve: filled in the paper's span
HOLLOW = {**DOT, "markerfacecolor": "white", "markeredgewidth": 0.6}
STAR = {"marker": "*", "markersize": 9, "markeredgecolor": "black", "markeredgewidth": 0.5, "linestyle": "none"}
PAPER_RANGE = "paper's range"


def sweep(m: Metrics, model: str, n: int, key: str, scale: float = 1.0) -> Band:
    """The swept model's ``key`` (a curve over the taus every seed shares) at N, over the taus times ``scale``."""
    records = m.take("deadband", model, n)
    taus = records[0].get("taus")
    for r in records:
        if r.get("taus") != taus:
            raise ArtifactError(f"{r.path}: taus differ from {records[0].path}")
        if len(r.get(key, note=False)) != len(taus):
            raise ArtifactError(f"{r.path}: {key} has {len(r.get(key, note=False))} values for {len(taus)} taus")
    return Band.of(np.asarray(taus, float) * scale, [r.get(key) for r in records])


@dataclass(frozen=True)
class Curve(Plotted):
    """Dense's precision against its recall, one point per tau (seed means), and its tau (mm)."""

    recall: np.ndarray
    precision: np.ndarray
    tau: np.ndarray


@dataclass(frozen=True)
class Point(Plotted):
    """Sparse's operating point: mean recall and precision over seeds, ± their sample std."""

    recall: float
    precision: float
    recall_std: float | None
    precision_std: float | None


def pr_curve(m: Metrics, model: str, n: int) -> Curve:
    recall = sweep(m, model, n, "recall", MM)
    return Curve(recall.mean, sweep(m, model, n, "precision").mean, recall.x)


def swept_model(m: Metrics) -> str:
    """The one model of the deadband records (config evaluation.deadband.models)."""
    models = m.models("deadband")
    if len(models) != 1:
        raise PipelineError(f"{m.context}: draws one model's deadband sweep, got {models or 'none'}")
    return models[0]


def operating_point(m: Metrics, model: str, n: int) -> Point:
    (r, sr), (p, sp) = (mean_std(m.values("onestep", model, n, f"detection.{key}")) for key in ("recall", "precision"))
    return Point(r, p, sr, sp)


def paper_range(cfg: dict) -> tuple[float, float]:
    """The paper's swept tau span in mm, from --config ``paper_range`` (metres)."""
    low, high = cfg["paper_range"]
    if not 0 < low < high:
        raise PipelineError(f"figure deadband: --config paper_range {cfg['paper_range']} is not 0 < low < high")
    return low * MM, high * MM


def deadband(m: Metrics, cfg: dict):
    low, high = paper_range(cfg)
    model, (gating,) = swept_model(m), outputs.roles("figures", "deadband", "onestep")
    name = text(model)
    ns = m.required_ns("deadband", model)
    fig = style.figure(style.TEXT_WIDTH * 0.75, 2.9)
    ax_a, ax_b = fig.subplots(1, 2)
    band = ax_a.axvspan(low, high, **SURFACE, linewidth=0.5, zorder=0, label=PAPER_RANGE)
    middle = math.sqrt(low * high)  # of the span, on the log axis
    ax_a.text(middle, 0.8, PAPER_RANGE, ha="center", va="center", fontsize=6, color=style.SCENE["table_edge"])
    for i, n in enumerate(ns):
        colour = style.n_colour(i)
        for key, _, dash in CURVES:
            op = f"{name}, mean ± sample std over seeds at each tau (mm)"
            curve = series(m, f"(a) deadband N={n}", key, op, partial(sweep, m, model, n, key, MM))
            curve.draw(ax_a, colour, linestyle=dash)
        panel = f"(b) precision-recall N={n}"
        op = f"{name}, mean recall and precision over seeds at each tau (mm)"
        pr = series(m, panel, name, op, partial(pr_curve, m, model, n))
        inside = (pr.tau >= low * (1 - 1e-9)) & (pr.tau <= high * (1 + 1e-9))
        ax_b.plot(pr.recall, pr.precision, color=colour, **HOLLOW, label=f"{name}, N={n}")
        ax_b.plot(pr.recall[inside], pr.precision[inside], color=colour, **DOT, linestyle="none")
        op = f"{text(gating)}, mean ± sample std over seeds"
        point = series(m, panel, text(gating), op, partial(operating_point, m, gating, n))
        errors = {"xerr": point.recall_std, "yerr": point.precision_std}
        ax_b.errorbar(point.recall, point.precision, **errors, color=colour, **STAR, label=f"{text(gating)}, N={n}")
    ax_a.set(xscale="log", xlabel=r"deadband $\tau$ on $\|\hat\Delta_{xy}\|$ (mm, log)", ylim=(-0.02, 1.02))
    ax_a.set_ylabel(f"{name}, pooled over slots")
    ax_a.set_title(f"(a) {name} deadband sweep", loc="left")
    handles = [Line2D([], [], color=style.n_colour(i), label=f"N={n}") for i, n in enumerate(ns)]
    handles += [Line2D([], [], color="black", linestyle=dash, label=label) for _, label, dash in CURVES]
    style.legend_below(ax_a, handles=[*handles, band], ncol=3, fontsize=6)
    ax_b.set(xlabel="recall", ylabel="precision", xlim=(-0.02, 1.02), ylim=(-0.02, 1.02))
    ax_b.set_title(r"(b) precision-recall over $\tau$", loc="left")
    marks = [
        Line2D([], [], color="black", **DOT, linestyle="none", markerfacecolor=face, label=label)
        for face, label in (("black", f"τ in {PAPER_RANGE}"), ("white", "τ outside it"))
    ]
    style.legend_below(ax_b, handles=[*ax_b.get_legend_handles_labels()[0], *marks], ncol=2, fontsize=6)
    return fig


# ---------------------------------------------------------------- world model
# (a) open-loop rollout L2 per horizon (movers in an inset), (b) transfer F1 per trained and
# evaluated N, (c) F1 against the train-episode fraction


def horizon_band(m: Metrics, kind: str, model: str, n: int, field: str, scale: float = 1.0) -> Band:
    """``model``'s ``field`` of ``kind`` (a value per horizon) at N over the horizons, times ``scale``."""
    records = m.take(kind, model, n)
    horizons = records[0].get("horizon")
    return Band.of(horizons, [[None if v is None else scale * v for v in r.get(field)] for r in records])


def rollout_panel(ax, m: Metrics, n: int, models: list[str]) -> None:
    inset = ax.inset_axes([0.1, 0.5, 0.38, 0.42])
    op = "mean ± sample std over seeds at each horizon"
    movers_op = f"{op}, movers only (-- where none moved)"
    for model in models:
        colour, name = style.colour(model), text(model)
        overall = partial(horizon_band, m, "rollout", model, n, "l2.overall")
        series(m, f"(a) rollout N={n}", name, op, overall).draw(ax, colour, label=name)
        movers = partial(horizon_band, m, "rollout", model, n, "l2.mover")
        series(m, f"(a) rollout movers N={n}", name, movers_op, movers).draw(inset, colour)
    ax.set(xlabel="horizon (steps)", ylabel="per-object $L_2$, all objects")
    ax.set_title(f"(a) open-loop rollout, N={n}", loc="left")
    style.legend_below(ax, ncol=3, fontsize=6)
    inset.set_title("movers only", fontsize=6)
    inset.tick_params(labelsize=5)


def transfer_row(m: Metrics, model: str, trained: int, ns: list[int]) -> Band:
    return Band.of(ns, [[m.transfer_mean(model, trained, j) for j in ns]])


def transfer_panel(ax, m: Metrics, models: list[str]) -> None:
    (invariant,) = outputs.roles("tables", "transfer", "transfer")  # the figure reads table:transfer
    ns = m.required_ns("transfer", invariant)
    rows = [(model, trained) for model in models for trained in m.required_ns("transfer", model)]
    op = "mean F1 over seeds per evaluated N (-- where it cannot run)"
    grid = []
    for model, trained in rows:
        f1 = partial(transfer_row, m, model, trained, ns)
        grid.append(series(m, f"(b) transfer trained N={trained}", text(model), op, f1).mean)
    grid = np.array(grid)
    ax.imshow(grid, cmap="viridis", vmin=0, vmax=1, aspect="auto")
    for i in range(len(rows)):
        for j in range(len(ns)):
            shown = "cannot\nrun" if np.isnan(grid[i, j]) else f"{grid[i, j]:.2f}"
            ax.text(j, i, shown, ha="center", va="center", fontsize=6, color="white" if grid[i, j] < 0.6 else "black")
    ax.set_xticks(range(len(ns)), [f"N={n}" for n in ns])
    ax.set_yticks(range(len(rows)), [f"{text(model)}, N={trained}" for model, trained in rows], fontsize=6)
    ax.set_xlabel("evaluated on")
    ax.set_title("(b) transfer F1", loc="left")


def efficiency_band(m: Metrics, points: list[tuple[float, str]], n: int) -> Band:
    """F1 at N of the models of ``points`` (train-episode fraction, model) over the fractions in %."""
    per_model = [m.values("onestep", name, n, "detection.f1") for _, name in points]
    return Band.of([100 * f for f, _ in points], np.array(per_model, float).T)


def efficiency_panel(ax, m: Metrics, fractions: dict[str, list], named: str) -> None:
    """``named``: the model whose object counts and split the panel shows."""
    by_base: dict[str, list[tuple[float, str]]] = {}
    for name, (base, fraction) in fractions.items():
        by_base.setdefault(base, []).append((fraction, name))
    ns, dashes = m.required_ns("onestep", named), dict(zip(sorted(by_base), ("-", "--", ":")))
    op = "mean ± sample std of F1 over seeds at each train-episode fraction (%)"
    for i, n in enumerate(ns):
        for base, dash in dashes.items():
            points = sorted([*by_base[base], (1.0, base)])
            band = series(m, f"(c) efficiency N={n}", text(base), op, partial(efficiency_band, m, points, n))
            band.draw(ax, style.n_colour(i), linestyle=dash, marker="o", markersize=2.5)
    split, subset = ("/".join(names) for names in split_names([r for n in ns for r in m.take("onestep", named, n)]))
    ax.set(xlabel="train episodes (%)", ylabel=f"F1 ({split}, {subset} subset)", ylim=(-0.02, 1.02))
    ax.set_title("(c) sample efficiency", loc="left")
    handles = [Line2D([], [], color=style.n_colour(i), label=f"N={n}") for i, n in enumerate(ns)]
    handles += [Line2D([], [], color="black", linestyle=dash, label=text(base)) for base, dash in dashes.items()]
    style.legend_below(ax, handles=handles, ncol=2, fontsize=6)


def worldmodel(m: Metrics, cfg: dict):
    """``cfg``: ``rollout`` and ``transfer``, the models of those tables (config ``tables``), and ``fractions``."""
    (named,) = outputs.roles("figures", "worldmodel", "rollout")
    fig = style.figure(style.TEXT_WIDTH, 2.9)
    ax_a, ax_b, ax_c = fig.subplots(1, 3)
    rollout_panel(ax_a, m, min(m.required_ns("rollout", named)), cfg["rollout"])
    transfer_panel(ax_b, m, cfg["transfer"])
    efficiency_panel(ax_c, m, cfg["fractions"], named)
    return fig


# The paper's figures, in its order (swm.results.outputs); a figure's builder is the function of
# its name. A read of listed models names the roles a builder takes by position (``outputs.roles``).
FIGURES = {
    "qualitative": {
        "reads": [["qualitative", ["sparse", "dense"]]],  # the panels' models, of evaluation.qualitative.models
        "config": {
            "box_half_size": "env.box.half_size",
            "table_half": "env.table.half_size.0",
            "eps_xy": "labels.eps_xy",
            "eps_yaw": "labels.eps_yaw",
        },
    },
    "deadband": {
        "reads": [["deadband", "evaluation.deadband.models"], ["onestep", ["sparse"]]],  # the operating point
        "config": {"paper_range": "evaluation.deadband.paper_range"},
    },
    "worldmodel": {
        "reads": [
            ["rollout", ["sparse"]],  # the model whose object counts and split the panels name
            "table:rollout",
            "table:transfer",
            ["onestep", "fraction_names()"],
            ["onestep", "sample_efficiency.models"],
        ],
        "config": {"fractions": "fraction_names()", "rollout": "tables.rollout", "transfer": "tables.transfer"},
    },
}


def rendered(args: dict, cfg: dict, prov: verb.Provenance):
    """The figure, unsaved, the lineage of its series and the provenance it will carry."""
    name = args["name"]
    verb.settings(f"figure {name}", outputs.entry("figures", name)[1], cfg)
    registry.use(cfg.get("styles", {}))
    m = load(args["metrics"], context=f"figure {name}")
    fig = outputs.builder("figures", name)(m, cfg)
    return fig, m.lineage, prov()


def rebuild(prov: dict) -> tuple[None, Lineage]:
    """The series of the figure ``prov`` describes, from its metric files as they are now; nothing is saved."""
    fig, lineage = verb.rebuilder(rendered)(prov)
    style.close(fig)
    return None, lineage


def save(job, fig, lineage: Lineage, prov: dict) -> str:
    png = style.save(fig, job.args.out, job.args.name, prov)
    lineage.write(job.args.out)
    return f"{job.args.out}, {png}"


ARGUMENTS = verb.arguments(
    name=("which figure", outputs.Names("figures")),
    out="PDF to write; the PNG goes beside it",
    config="JSON config slice: the keys a figure's FIGURES entry names",
)
CONTRACT = verb.rendering(ARGUMENTS, rendered, verb.metric_files, save=save, rebuild=rebuild)
