"""Verb `figure`: a figure (PDF, and a PNG beside it) from metric JSON files.

`python -m swm figure NAME --out figures/NAME.pdf --config JSON METRIC_FILES...`
- qualitative: scenes (rows) x ground truth / sparse / dense; config needs
  `box_half_size` and `table_half` (metres), optional `arrow_floor` (default 1e-3 m, the
  change threshold eps_p) and `yaw_floor` (1e-2 rad).
- deadband: (a) dense precision/recall/F1 against the deadband tau, one colour per N;
  (b) dense precision-recall curve over tau with sparse's operating point.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon, Rectangle

from swm.errors import ArtifactError, PipelineError
from swm.render import style, verb
from swm.render.latex import mean_std
from swm.render.load import Metrics, Record, load
from swm.render.registry import ROLLOUT, TRANSFER, text
from swm.state import wrap_angle

# ---------------------------------------------------------------- qualitative

PANELS = (("truth", "ground truth"), ("sparse", "sparse"), ("dense", "dense"))


def corners(x: float, y: float, yaw: float, half: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    square = np.array([[-half, -half], [half, -half], [half, half], [-half, half]])
    return square @ np.array([[c, s], [-s, c]]) + np.array([x, y])


def scene_panel(ax, scene: dict, nxt: list, highlight: list[bool], colour: str, cfg: dict) -> None:
    half, table = cfg["box_half_size"], cfg["table_half"]
    ax.add_patch(
        Rectangle(
            (-table, -table),
            2 * table,
            2 * table,
            facecolor=style.SCENE["table"],
            edgecolor=style.SCENE["table_edge"],
            linewidth=0.8,
            zorder=0,
        )
    )
    ax.plot(*scene["goal"], marker="*", markersize=8, color=style.SCENE["goal"], zorder=2, linestyle="none")
    ax.plot(*scene["pusher"], marker="o", markersize=5, color=style.SCENE["pusher"], zorder=4, linestyle="none")
    arrows = []
    for cur, new, lit in zip(scene["current"], nxt, highlight):
        ax.add_patch(
            Polygon(
                corners(*cur, half),
                closed=True,
                facecolor=style.SCENE["box"],
                edgecolor=colour if lit else style.SCENE["box_edge"],
                linewidth=1.6 if lit else 0.6,
                zorder=1,
            )
        )
        dx, dy = new[0] - cur[0], new[1] - cur[1]
        if math.hypot(dx, dy) > cfg["arrow_floor"] or abs(wrap_angle(new[2] - cur[2])) > cfg["yaw_floor"]:
            ax.add_patch(
                Polygon(
                    corners(*new, half),
                    closed=True,
                    fill=False,
                    edgecolor=colour,
                    linewidth=0.6,
                    linestyle=(0, (2, 1.5)),
                    zorder=2,
                )
            )
        if math.hypot(dx, dy) > cfg["arrow_floor"]:
            arrows.append((cur[0], cur[1], dx, dy))
    if arrows:
        x, y, u, v = np.array(arrows).T
        # True length in data units. A dot of fixed size at every arrow's tip keeps displacements
        # far shorter than a box visible without lengthening them.
        ax.quiver(
            x,
            y,
            u,
            v,
            angles="xy",
            scale_units="xy",
            scale=1,
            color=colour,
            width=0.007,
            headwidth=3,
            headlength=3.5,
            headaxislength=3,
            zorder=3,
        )
        ax.plot(x + u, y + v, marker="o", markersize=2.2, color=colour, linestyle="none", zorder=3)
    ax.set_xlim(-table * 1.04, table * 1.04)
    ax.set_ylim(-table * 1.04, table * 1.04)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    for spine in ax.spines.values():
        spine.set_visible(False)


def qualitative_cfg(cfg: dict) -> dict:
    missing = [k for k in ("box_half_size", "table_half") if k not in cfg]
    if missing:
        raise PipelineError(f"figure qualitative: --config lacks {', '.join(missing)} (metres)")
    return {"arrow_floor": 1e-3, "yaw_floor": 1e-2, **cfg}


def qualitative(m: Metrics, cfg: dict):
    cfg = qualitative_cfg(cfg)
    scenes = [
        (r, scene)
        for n in m.required_ns("qualitative")
        for r in m.take("qualitative", None, n)
        for scene in r.data["scenes"]
    ]
    if not scenes:
        raise PipelineError(f"{m.context}: no qualitative scenes among the inputs")
    fig = style.figure(style.COLUMN_WIDTH * 1.3, 1.45 * len(scenes) + 0.45)
    axes = fig.subplots(len(scenes), len(PANELS), squeeze=False)
    for i, (record, scene) in enumerate(scenes):
        for j, (model, title) in enumerate(PANELS):
            nxt, highlight = panel_data(record, scene, model)
            scene_panel(axes[i, j], scene, nxt, highlight, style.colour(model), cfg)
            if i == 0:
                axes[i, j].set_title(title)
        axes[i, 0].set_ylabel(
            f"N={record.data['n']}, seed {record.seed}\nepisode {scene['episode']}, " f"step {scene['step']}",
            fontsize=6,
        )
    fig.text(
        0.5,
        0.01,
        "arrows: current to next xy at true scale, dot at the next xy; dashed: next pose;\n"
        "thick outline: truly changed (ground truth), gate on (sparse)",
        ha="center",
        va="bottom",
        fontsize=6,
    )
    fig.subplots_adjust(left=0.08, right=0.99, top=0.94, bottom=0.1, wspace=0.04, hspace=0.06)
    return fig


def panel_data(record: Record, scene: dict, model: str) -> tuple[list, list[bool]]:
    """Next poses and highlighted objects of one panel: truth with its changed mask, sparse with its gate."""
    count = len(scene["current"])
    if model == "truth":
        nxt, lit = scene.get("truth"), scene.get("changed")
    else:
        nxt = scene.get("predictions", {}).get(model)
        lit = scene.get("gates", {}).get(model, [False] * count)
    if nxt is None or lit is None:
        raise ArtifactError(f"{record.path}: scene (episode {scene.get('episode')}) lacks {model} poses or mask")
    if len(nxt) != count or len(lit) != count:
        raise ArtifactError(
            f"{record.path}: scene (episode {scene.get('episode')}) has {model} for "
            f"{len(nxt)} objects, current for {count}"
        )
    return nxt, [bool(x) for x in lit]


# ---------------------------------------------------------------- deadband

CURVES = (("f1", "F1", "-"), ("precision", "precision", "--"), ("recall", "recall", ":"))


def sweep(m: Metrics, n: int) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Taus (shared by every seed) and a [seeds, taus] array per curve of dense at N."""
    records = m.take("deadband", "dense", n)
    taus = records[0].data["taus"]
    for r in records:
        if r.data["taus"] != taus:
            raise ArtifactError(f"{r.path}: taus differ from {records[0].path}")
        for key, _, _ in CURVES:
            if len(r.data[key]) != len(taus):
                raise ArtifactError(f"{r.path}: {key} has {len(r.data[key])} values for {len(taus)} taus")
    return np.asarray(taus, float), {key: np.array([r.data[key] for r in records], float) for key, _, _ in CURVES}


def band(values: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    mean = values.mean(axis=0)
    return mean, (values.std(axis=0, ddof=1) if len(values) > 1 else None)


def deadband(m: Metrics, cfg: dict):
    ns = m.required_ns("deadband", "dense")
    fig = style.figure(style.TEXT_WIDTH * 0.75, 2.3)
    ax_a, ax_b = fig.subplots(1, 2)
    for i, n in enumerate(ns):
        colour = style.n_colour(i)
        taus, curves = sweep(m, n)
        for key, _, dash in CURVES:
            mean, std = band(curves[key])
            ax_a.plot(taus * 1e3, mean, color=colour, linestyle=dash)
            if std is not None:
                ax_a.fill_between(taus * 1e3, mean - std, mean + std, color=colour, alpha=0.15, linewidth=0)
        precision, recall = band(curves["precision"])[0], band(curves["recall"])[0]
        ax_b.plot(recall, precision, color=colour, marker="o", markersize=2.5, label=f"dense, N={n}")
        p, sp = mean_std(m.values("onestep", "sparse", n, "detection.precision"))
        r, sr = mean_std(m.values("onestep", "sparse", n, "detection.recall"))
        ax_b.errorbar(
            r,
            p,
            xerr=sr,
            yerr=sp,
            color=colour,
            marker="*",
            markersize=9,
            markeredgecolor="black",
            markeredgewidth=0.5,
            linestyle="none",
            label=f"sparse, N={n}",
        )
    ax_a.set_xlabel(r"deadband $\tau$ on $\|\hat\Delta_{xy}\|$ (mm)")
    ax_a.set_ylabel("dense, pooled over slots")
    ax_a.set_title("(a) dense deadband sweep", loc="left")
    ax_a.set_ylim(-0.02, 1.02)
    handles = [Line2D([], [], color=style.n_colour(i), label=f"N={n}") for i, n in enumerate(ns)]
    handles += [Line2D([], [], color="black", linestyle=dash, label=label) for _, label, dash in CURVES]
    ax_a.legend(handles=handles, loc="best", ncol=2)
    ax_b.set_xlabel("recall")
    ax_b.set_ylabel("precision")
    ax_b.set_title(r"(b) precision-recall over $\tau$", loc="left")
    ax_b.set_xlim(-0.02, 1.02)
    ax_b.set_ylim(-0.02, 1.02)
    ax_b.legend(loc="lower left", ncol=1 if len(ns) < 3 else 2)
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------- world model


def seed_band(ax, x, rows: np.ndarray, colour: str, **line) -> None:
    """Mean over seeds (rows) as a line, ± sample std as a band when there are several seeds."""
    mean, std = band(rows)
    ax.plot(x, mean, color=colour, **line)
    if std is not None:
        ax.fill_between(x, mean - std, mean + std, color=colour, alpha=0.15, linewidth=0)


def rollout_panel(ax, m: Metrics, n: int) -> None:
    inset = ax.inset_axes([0.1, 0.5, 0.38, 0.42])
    for model in ROLLOUT:
        records = m.take("rollout", model, n)
        horizons = np.asarray(records[0].data["horizon"])
        colour = style.colour(model)
        seed_band(ax, horizons, np.array([r.get("l2.overall") for r in records], float), colour, label=text(model))
        movers = np.array([[np.nan if v is None else v for v in r.get("l2.mover")] for r in records], float)
        seed_band(inset, horizons, movers, colour)
    ax.set_xlabel("horizon (steps)")
    ax.set_ylabel("per-object $L_2$, all objects")
    ax.set_title(f"(a) open-loop rollout, N={n}", loc="left")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=3, fontsize=6)
    inset.set_title("movers only", fontsize=6)
    inset.tick_params(labelsize=5)


def transfer_panel(ax, m: Metrics) -> None:
    ns = m.required_ns("transfer", TRANSFER[0])
    rows = [(model, trained) for model in TRANSFER for trained in m.required_ns("transfer", model)]
    means = {model: m.transfer_means(model, ns) for model in TRANSFER}
    grid = np.array([[np.nan if means[model][trained, j] is None else means[model][trained, j] for j in ns]
                     for model, trained in rows])
    ax.imshow(grid, cmap="viridis", vmin=0, vmax=1, aspect="auto")
    for i in range(len(rows)):
        for j in range(len(ns)):
            shown = "cannot\nrun" if np.isnan(grid[i, j]) else f"{grid[i, j]:.2f}"
            ax.text(j, i, shown, ha="center", va="center", fontsize=6, color="white" if grid[i, j] < 0.6 else "black")
    ax.set_xticks(range(len(ns)), [f"N={n}" for n in ns])
    ax.set_yticks(range(len(rows)), [f"{text(model)}, N={trained}" for model, trained in rows], fontsize=6)
    ax.set_xlabel("evaluated on")
    ax.set_title("(b) transfer F1", loc="left")


def efficiency_panel(ax, m: Metrics, fractions: dict[str, list]) -> None:
    series: dict[str, list[tuple[float, str]]] = {}
    for name, (base, fraction) in fractions.items():
        series.setdefault(base, []).append((fraction, name))
    ns, dashes = m.required_ns("onestep", "sparse"), dict(zip(sorted(series), ("-", "--", ":")))
    for i, n in enumerate(ns):
        for base, dash in dashes.items():
            points = sorted([*series[base], (1.0, base)])
            rows = np.array([m.values("onestep", name, n, "detection.f1") for _, name in points], float).T
            seed_band(ax, [100 * f for f, _ in points], rows, style.n_colour(i), linestyle=dash, marker="o",
                      markersize=2.5)
    ax.set_xlabel("train episodes (%)")
    ax.set_ylabel("F1 (test, hard subset)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title("(c) sample efficiency", loc="left")
    handles = [Line2D([], [], color=style.n_colour(i), label=f"N={n}") for i, n in enumerate(ns)]
    handles += [Line2D([], [], color="black", linestyle=dash, label=text(base)) for base, dash in dashes.items()]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=2, fontsize=6)


def worldmodel(m: Metrics, cfg: dict):
    fig = style.figure(style.TEXT_WIDTH, 2.9)
    ax_a, ax_b, ax_c = fig.subplots(1, 3)
    rollout_panel(ax_a, m, min(m.required_ns("rollout", "sparse")))
    transfer_panel(ax_b, m)
    efficiency_panel(ax_c, m, cfg.get("fractions", {}))
    fig.tight_layout()
    return fig


FIGURES = {"qualitative": qualitative, "deadband": deadband, "worldmodel": worldmodel}


def add_arguments(parser) -> None:
    verb.add_arguments(
        parser,
        name=("which figure", FIGURES),
        out="PDF to write; the PNG goes beside it",
        config="JSON config slice (qualitative: box_half_size, table_half)",
    )


def main(job) -> None:
    paths, prov = verb.inputs(job)
    fig = FIGURES[job.args.name](load(paths, context=f"figure {job.args.name}"), job.config)
    png = style.save(fig, job.args.out, job.args.name, prov)
    verb.report(job, f"{len(paths)} metric files", f"{job.args.out}, {png}")
