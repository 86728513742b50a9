"""The one figure style, render's and the reproduction's: Agg backend, DejaVu fonts, sizes,
constrained layout, legends outside the axes, and saving without timestamps (provenance in the
metadata), so two renders from the same inputs give the same bytes.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.transforms import ScaledTranslation  # noqa: E402

from swm.io import atomic_path  # noqa: E402
from swm.provenance import figure_metadata  # noqa: E402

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
