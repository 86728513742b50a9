"""The models the render stage shows, in display order: each one's LaTeX label, plain text and colour.

Planning conditions have theirs in ``swm.results.conditions``; macro stems are spelt from the names
(``swm.results.macros.macro_stem``); which models a table shows, in which order, is config ``tables``.
"""

from __future__ import annotations

import zlib
from typing import NamedTuple

from swm.results.load import tex_escape


class Model(NamedTuple):
    label: str  # LaTeX, as a table head prints it
    colour: str  # in figures
    text: str | None = None  # plain text for figures, where the label has LaTeX markup


MODELS = {
    "dense": Model("dense", "#d62728"),
    "dense_residual": Model("dense-residual", "#9467bd"),
    "oc_abs": Model("\\textsc{oc-abs}", "#8c564b", text="oc-abs"),
    "oc_res": Model("\\textsc{oc-res}", "#e377c2", text="oc-res"),
    "sparse": Model("sparse", "#1f77b4"),
    "noop": Model("no-op", "#7f7f7f"),
    "dense_matched": Model("dense-matched", "#ff7f0e"),
    "sparse_invariant": Model("sparse (invariant)", "#17becf"),
    # variants that test a cause of the rollout's deviation, not the paper's models
    "sparse_converged": Model("sparse (converged)", "#2ca02c"),
    "sparse_all": Model("sparse (every transition)", "#bcbd22"),
}

# colours of the models nobody styled, picked by their name (none is one of MODELS')
DEFAULT_COLOURS = ("#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d", "#31a354")


def style(name: str) -> Model:
    """The model's style: its ``MODELS`` entry, or the default of a model nobody styled."""
    if name in MODELS:
        return MODELS[name]
    return Model(tex_escape(name), DEFAULT_COLOURS[zlib.crc32(name.encode()) % len(DEFAULT_COLOURS)], name)


def label(name: str) -> str:
    return style(name).label


def text(name: str) -> str:
    return style(name).text or style(name).label
