"""The models and planning conditions the render stage shows: each one's LaTeX label,
macro stem (and a model's plain text and colour), in order.

``MODELS`` is in display order. Which models a table that lists models shows, and in
which order, is config ``tables``; a model nobody styled here gets ``style``'s default (its
name as label, a colour, a macro stem from its name). ``CONDITIONS`` is the planning
study's (config ``planning.conditions``) in Table IV's order, round 1 (the
prediction-trained models) last; a condition nobody styled yet follows them (before round
1), labelled by its name.
"""

from __future__ import annotations

import re
import zlib
from typing import NamedTuple

from swm.results.load import tex_escape


class Model(NamedTuple):
    label: str  # LaTeX, as a table head prints it
    colour: str  # in figures
    macro: str  # stem of its macro names in numbers.tex, e.g. \OcAbsLtwoNThree
    text: str | None = None  # plain text for figures, where the label has LaTeX markup


MODELS = {
    "dense": Model("dense", "#d62728", "Dense"),
    "dense_residual": Model("dense-residual", "#9467bd", "DenseResidual"),
    "oc_abs": Model("\\textsc{oc-abs}", "#8c564b", "OcAbs", text="oc-abs"),
    "oc_res": Model("\\textsc{oc-res}", "#e377c2", "OcRes", text="oc-res"),
    "sparse": Model("sparse", "#1f77b4", "Sparse"),
    "noop": Model("no-op", "#7f7f7f", "Noop"),
    "dense_matched": Model("dense-matched", "#ff7f0e", "DenseMatched"),
    "sparse_invariant": Model("sparse (invariant)", "#17becf", "SparseInvariant"),
    # variants that test a cause of the rollout's deviation, not the paper's models
    "sparse_converged": Model("sparse (converged)", "#2ca02c", "SparseConverged"),
    "sparse_all": Model("sparse (every transition)", "#bcbd22", "SparseAll"),
}

COUNT_INVARIANT = "sparse_invariant"  # the transfer table's model whose retention the text quotes

# colours of the models nobody styled, picked by their name (none is one of MODELS')
DEFAULT_COLOURS = ("#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d", "#31a354")
DIGITS = ("Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine")  # macro names are letters


class Condition(NamedTuple):
    label: str  # LaTeX, as Table IV's rows print it
    macro: str  # stem of its macro names in numbers.tex, e.g. \SparseContactSuccessNThree
    round1: bool = False  # a prediction-trained model ("round 1"), shown below the others


CONDITIONS = {
    "oracle": Condition("oracle (true simulator)", "Oracle"),
    "scripted": Condition("scripted (hand controller)", "Scripted"),
    "sparse_contact": Condition("sparse (contact features)", "SparseContact"),
    "random": Condition("random", "Random"),
    "dense_planning": Condition("dense (diverse data)", "DensePlanning"),
    "sparse_round1": Condition("sparse (prediction-trained)", "SparseRoundOne", round1=True),
    "dense_round1": Condition("dense (prediction-trained)", "DenseRoundOne", round1=True),
}


# the conditions beside Table IV's (config ``planning.beside``): the released code's layout and
# action streams, and its CEM warm start; in numbers.tex (and so the claims' causes), in no table
BESIDE = {
    "random_authors": Condition("random (released code's streams)", "RandomAuthors"),
    "scripted_authors": Condition("scripted (released code's layouts)", "ScriptedAuthors"),
    "sparse_contact_authors": Condition("sparse (contact), released code's layouts", "SparseContactAuthors"),
    "sparse_contact_warm_best": Condition("sparse (contact), released code's warm start", "SparseContactWarmBest"),
}


def style(name: str) -> Model:
    """The model's style: its ``MODELS`` entry, or the default of a model nobody styled."""
    if name in MODELS:
        return MODELS[name]
    return Model(
        tex_escape(name), DEFAULT_COLOURS[zlib.crc32(name.encode()) % len(DEFAULT_COLOURS)], macro_stem(name), name
    )


def condition(name: str) -> Condition:
    """A condition's style: the registry's, or for one nobody styled yet its name as its
    label and a macro stem spelt from its name (``my_cond2`` -> ``my\\_cond2``, ``MyCondTwo``)."""
    return CONDITIONS.get(name) or BESIDE.get(name) or Condition(tex_escape(name), macro_stem(name))


def unstyled(names) -> list[str]:
    """Of ``names`` (conditions with records), those the registry does not style, by name."""
    return sorted(set(names) - set(CONDITIONS) - set(BESIDE))


def table_conditions(names) -> list[str]:
    """Table IV's conditions in order: the registry's, then the unstyled ones among ``names``."""
    return [*CONDITIONS, *unstyled(names)]


def macro_stem(name: str) -> str:
    """A macro stem spelt from a name (TeX macro names are letters): its words capitalised,
    digits spelt, the rest dropped (``linear_v2`` -> ``LinearVTwo``)."""
    return "".join(
        DIGITS[int(part)] if part.isdigit() else part.capitalize() for part in re.findall(r"[A-Za-z]+|\d", name)
    )


def label(name: str) -> str:
    return style(name).label


def text(name: str) -> str:
    """The model's name as a figure prints it."""
    return style(name).text or style(name).label


def macro(name: str) -> str:
    return style(name).macro
