"""The planning conditions the results show, in order, each with its LaTeX label: Table IV's
rows and numbers.tex's planning macros take them in this order. ``CONDITIONS`` is the planning
study's (config ``planning.conditions``), round 1 (the prediction-trained models) last; a
condition nobody styled yet comes before round 1, labelled by its name.
"""

from __future__ import annotations

from typing import NamedTuple

from swm.results.load import tex_escape


class Condition(NamedTuple):
    label: str  # LaTeX, as Table IV's rows print it
    round1: bool = False  # a prediction-trained model ("round 1"), shown below the others


CONDITIONS = {
    "oracle": Condition("oracle (true simulator)"),
    "scripted": Condition("scripted (hand controller)"),
    "sparse_contact": Condition("sparse (contact features)"),
    "random": Condition("random"),
    "dense_planning": Condition("dense (diverse data)"),
    "sparse_round1": Condition("sparse (prediction-trained)", round1=True),
    "dense_round1": Condition("dense (prediction-trained)", round1=True),
}


# the conditions beside Table IV's (config ``planning.beside``): the released code's layout and
# action streams, and its CEM warm start; in numbers.tex (and so the claims' causes), in no table
BESIDE = {
    "random_authors": Condition("random (released code's streams)"),
    "scripted_authors": Condition("scripted (released code's layouts)"),
    "sparse_contact_authors": Condition("sparse (contact), released code's layouts"),
    "sparse_contact_warm_best": Condition("sparse (contact), released code's warm start"),
}


def condition(name: str) -> Condition:
    """A condition's style: the registry's, or its name as its label (``my_cond2`` -> ``my\\_cond2``)."""
    return CONDITIONS.get(name) or BESIDE.get(name) or Condition(tex_escape(name))


def unstyled(names) -> list[str]:
    """Of ``names`` (conditions with records), those the registry does not style, by name."""
    return sorted(set(names) - set(CONDITIONS) - set(BESIDE))


def table_conditions(names) -> list[str]:
    """Table IV's conditions in order: the registry's, then the unstyled ones among ``names``."""
    return [*CONDITIONS, *unstyled(names)]
