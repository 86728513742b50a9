"""The models and planning conditions the render stage shows: each one's LaTeX label,
macro stem (and a model's plain text and colour), in order.

``MODELS`` is in display order: the ladder's rungs first, then the models off it.
``CONDITIONS`` is the planning study's (config ``planning.conditions``) in Table IV's order,
round 1 (the prediction-trained models) last; a condition nobody styled yet follows them
(before round 1), labelled by its name. The workflow reads ``LADDER`` while Snakemake
parses the DAG, so this module imports nothing.
"""

from __future__ import annotations

import re
from typing import NamedTuple


class Model(NamedTuple):
    label: str  # LaTeX, as a table head prints it
    colour: str  # in figures
    macro: str  # stem of its macro names in numbers.tex, e.g. \OcAbsLtwoNThree
    rung: bool = True  # a rung of the capacity-matched ladder
    text: str | None = None  # plain text for figures, where the label has LaTeX markup


MODELS = {
    "dense": Model("dense", "#d62728", "Dense"),
    "dense_residual": Model("dense-residual", "#9467bd", "DenseResidual"),
    "oc_abs": Model("\\textsc{oc-abs}", "#8c564b", "OcAbs", text="oc-abs"),
    "oc_res": Model("\\textsc{oc-res}", "#e377c2", "OcRes", text="oc-res"),
    "sparse": Model("sparse", "#1f77b4", "Sparse"),
    "noop": Model("no-op", "#7f7f7f", "Noop"),
    "dense_matched": Model("dense-matched", "#ff7f0e", "DenseMatched", rung=False),
    "sparse_invariant": Model("sparse (invariant)", "#17becf", "SparseInvariant", rung=False),
    # variants that test a cause of the rollout's deviation (issue 18), not the paper's models
    "sparse_converged": Model("sparse (converged)", "#2ca02c", "SparseConverged", rung=False),
    "sparse_all": Model("sparse (every transition)", "#bcbd22", "SparseAll", rung=False),
}

LADDER = tuple(name for name, model in MODELS.items() if model.rung)
ROLLOUT = ("sparse", "dense", "noop", "dense_residual", "oc_res")  # the rollout table's columns, in order
TRANSFER = ("sparse_invariant", "dense")  # the transfer table's models: count-invariant, and count-bound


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


DIGITS = ("Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine")  # macro names are letters
TEX_SPECIAL = {c: f"\\{c}" for c in "_&%$#{}"} | {"\\": "\\textbackslash{}", "~": "\\~{}", "^": "\\^{}"}


def tex_escape(text: str) -> str:
    return "".join(TEX_SPECIAL.get(c, c) for c in text)


def macro_stem(name: str) -> str:
    """A macro stem spelt from a name: its words capitalised, digits spelt, the rest dropped."""
    words = re.findall(r"[A-Za-z]+|[0-9]", name)
    return "".join(DIGITS[int(w)] if w.isdigit() else w.capitalize() for w in words)


def label(name: str) -> str:
    return MODELS[name].label


def text(name: str) -> str:
    """The model's name as a figure prints it."""
    return MODELS[name].text or MODELS[name].label


def macro(name: str) -> str:
    return MODELS[name].macro
