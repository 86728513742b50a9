"""How the render stage shows a model: its LaTeX label, plain text and colour, from config ``models.NAME.style``.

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


STYLES: dict[str, Model] = {}  # the models the running verb shows: its --config's ``styles`` (``use``)


def use(styles: dict[str, dict]) -> None:
    """Show models as ``styles`` says (config ``models.NAME.style``, as a table's or figure's --config
    carries it), every other model in the default style."""
    STYLES.clear()
    STYLES.update({name: Model(**fields) for name, fields in styles.items()})


# colours of the models nobody styled, picked by their name (config.yaml's styles use none of them)
DEFAULT_COLOURS = ("#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d", "#31a354")


def style(name: str) -> Model:
    """The model's style: its ``STYLES`` entry, or the default of a model nobody styled."""
    if name in STYLES:
        return STYLES[name]
    return Model(tex_escape(name), DEFAULT_COLOURS[zlib.crc32(name.encode()) % len(DEFAULT_COLOURS)], name)


def label(name: str) -> str:
    return style(name).label


def text(name: str) -> str:
    return style(name).text or style(name).label
