"""Render's colours, per model, per N and of the scene, over the figure style every figure shares
(``swm.results.figure``, whose names render's figures take from here)."""

from __future__ import annotations

from swm.render.registry import style
from swm.results.figure import COLUMN_WIDTH, TEXT_WIDTH, close, figure, legend_below, save  # noqa: F401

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
