"""The one figure style: Agg backend, DejaVu fonts, colours per model and per N, sizes, and saving without
timestamps (provenance in the metadata), so two renders from the same inputs give the same bytes.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.transforms import ScaledTranslation  # noqa: E402

from swm.io import atomic_path  # noqa: E402
from swm.provenance import figure_metadata  # noqa: E402
from swm.render.registry import style  # noqa: E402

RC = {
    "font.family": "DejaVu Sans",
    "mathtext.fontset": "dejavusans",
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "legend.fontsize": 7,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "axes.linewidth": 0.6,
    "lines.linewidth": 1.2,
    "lines.markersize": 4,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "savefig.dpi": 200,
    "pdf.fonttype": 42,
    "svg.hashsalt": "swm",
}

COLUMN_WIDTH = 3.5  # inches, one IEEE column
TEXT_WIDTH = 7.16  # inches, both columns

TRUTH_COLOUR = "#333333"  # the ground truth, drawn beside the models
N_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02")
SCENE = {
    "table": "#f4f1ea",
    "table_edge": "#8a8170",
    "box": "#d9d9d9",
    "box_edge": "#555555",
    "goal": "#2ca02c",
    "pusher": "#444444",
}


def colour(name: str) -> str:
    """The colour of a model (``registry.style``) or of the ground truth ("truth")."""
    return TRUTH_COLOUR if name == "truth" else style(name).colour


def n_colour(index: int) -> str:
    return N_COLOURS[index % len(N_COLOURS)]


def figure(width: float, height: float):
    """A figure with constrained layout: panels, titles and legends below fit the width without hand-set margins."""
    plt.rcParams.update(RC)
    return plt.figure(figsize=(width, height), layout="constrained")


GAP = 3  # points between an axis label and the legend under it


def legend_below(ax, **kwargs):
    """``ax``'s legend centred under its tick labels and axis label (call it once they are set)."""
    under = ax.bbox.y0 - ax.xaxis.get_tightbbox(ax.figure.canvas.get_renderer()).y0  # pixels
    offset = ScaledTranslation(0, -(under / ax.figure.dpi + GAP / 72), ax.figure.dpi_scale_trans)
    return ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0), bbox_transform=ax.transAxes + offset, **kwargs)


def save(fig, pdf_path: str | Path, title: str, prov: dict) -> Path:
    metadata = figure_metadata(prov, title)
    for fmt in ("pdf", "png"):
        with atomic_path(Path(pdf_path).with_suffix(f".{fmt}")) as tmp:
            fig.savefig(tmp, format=fmt, metadata=metadata[fmt])
    close(fig)
    return Path(pdf_path).with_suffix(".png")


def close(fig) -> None:
    plt.close(fig)
