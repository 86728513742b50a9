"""What a declared output reads and the settings it takes, under a study config.

The workflow plans each table, figure and macro set from these (``swm.render.outputs`` has
the declarations and their vocabulary).
"""

from __future__ import annotations

from swm.config import slice_for
from swm.declared import DeclarationError
from swm.render.outputs import DECLARED, entry

REFERENCES = {"table": "tables", "figure": "figures", "macros": "macros"}
NO_MODELS = ("qualitative",)  # kinds of one file per study, not per model


def reads(kind: str, name: str, config: dict) -> list[tuple[str, list[str], list[int]]]:
    """The (metric kind, models, object counts) an output reads under ``config``, references
    followed; models are condition names for the planning kinds."""
    module, found = entry(kind, name)
    return resolve(found.get("reads", []), config, f"{module}.{DECLARED[kind]}[{name!r}]")


def resolve(declared_reads: list, config: dict, what: str) -> list[tuple[str, list[str], list[int]]]:
    """``reads`` entries (``swm.render.outputs`` says what they can be) under ``config``; ``what`` names them in an error."""
    out = []
    for read in declared_reads:
        if isinstance(read, str):
            scope, _, other = read.partition(":")
            if scope not in REFERENCES:
                raise DeclarationError(f"{what}: read {read!r} is no KIND:NAME reference ({', '.join(REFERENCES)})")
            out += reads(REFERENCES[scope], other, config)
            continue
        metric, models, *objects = read
        out.append(
            (
                metric,
                [] if metric in NO_MODELS else names(models, config, what),
                sorted(source(objects[0], config, what)) if objects else list(config["objects"]),
            )
        )
    return out


def names(models, config: dict, what: str) -> list[str]:
    return list(models) if isinstance(models, list) else list(source(models, config, what))


def source(key: str, config: dict, what: str):
    return slice_for(config, {"reads": key}, what)["reads"]


def config_of(kind: str, name: str, config: dict) -> dict:
    """The settings an output takes (its --config), from the study config."""
    module, found = entry(kind, name)
    return slice_for(config, found.get("config", {}), f"{module}.{DECLARED[kind]}[{name!r}]")
