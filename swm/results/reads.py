"""What a declared output (``swm.results.outputs``) reads and the settings it takes, under a study config."""

from __future__ import annotations

from swm.config import slice_for
from swm.declared import DeclarationError
from swm.results.outputs import DECLARATION, entry

REFERENCES = {"table": "tables", "figure": "figures", "macros": "macros"}
NO_MODELS = ("qualitative",)  # kinds of one file per study, not per model
STYLED = ("tables", "figures")  # the outputs that show models


def reads(kind: str, name: str, config: dict) -> list[tuple[str, list[str], list[int]]]:
    """The (metric kind, models or planning conditions, object counts) an output reads, references followed."""
    module, found = entry(kind, name)
    return resolve(found["reads"], config, f"{module}.{DECLARATION[kind]}[{name!r}]")


def resolve(declared_reads: list, config: dict, what: str) -> list[tuple[str, list[str], list[int]]]:
    """``reads`` entries (``swm.results.outputs`` has their forms) under ``config``; ``what`` names them in errors."""
    out = []
    for read in declared_reads:
        if isinstance(read, str):
            scope, _, other = read.partition(":")
            if scope not in REFERENCES:
                raise DeclarationError(f"{what}: read {read!r} is no KIND:NAME reference ({', '.join(REFERENCES)})")
            out += reads(REFERENCES[scope], other, config)
            continue
        metric, models, *objects = read
        if metric in NO_MODELS:
            models = []
        elif not isinstance(models, list):
            models = source(models, config, what)
        ns = sorted(source(objects[0], config, what)) if objects else list(config["objects"])
        out.append((metric, list(models), ns))
    return out


def source(key: str, config: dict, what: str):
    return slice_for(config, {"reads": key}, what)["reads"]


def config_of(kind: str, name: str, config: dict) -> dict:
    """The settings an output takes (its --config), from the study config; a table's or figure's
    also the ``styles`` config ``models`` gives (``swm.render.registry``)."""
    module, found = entry(kind, name)
    settings = slice_for(config, found["config"], f"{module}.{DECLARATION[kind]}[{name!r}]")
    if kind not in STYLED:
        return settings
    return {**settings, "styles": {model: spec["style"] for model, spec in config["models"].items() if "style" in spec}}
