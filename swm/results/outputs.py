"""The render stage's outputs: every table, figure and macro set, as its module declares it.

A module of ``swm.render`` declares them in top-level literals ``TABLES``, ``FIGURES`` and ``MACROS``
(``{NAME: {...}}``), read from source (``swm.declared``) so the workflow plans every output without importing
render code. ``OUTPUT_SCHEMA`` describes the fields of an entry.

A kind's outputs come in order: its verb's own module's first, then the others' by module name.
"""

from __future__ import annotations

from swm import codegraph
from swm.declared import DeclarationError, check_each, literal

DECLARATION = {"tables": "TABLES", "figures": "FIGURES", "macros": "MACROS"}  # the literal a module declares them in
VERB_MODULE = {
    "tables": "swm.render.tables",
    "figures": "swm.render.figures",
    "macros": "swm.render.numbers",
}  # whose outputs come first
OUTPUT_DEFAULTS = {"reads": [], "config": {}, "timed": False}  # what an entry that leaves a field out means


OUTPUT_SCHEMA = {
    "type": "object",
    "properties": {
        "reads": {
            "type": "array",
            "items": {
                "oneOf": [
                    {"type": "string"},
                    {"type": "array", "minItems": 2, "maxItems": 3},
                ]
            },
            "default": OUTPUT_DEFAULTS["reads"],
            "description": "the metric files it reads, a list of `[KIND, MODELS]` or `[KIND, MODELS, OBJECTS]` (MODELS a"
            " list of names or a config source: a dotted key, or a name of `swm.config.DERIVED` whose dict's keys are"
            " the models; OBJECTS a config source, every N by default; planning kinds name conditions), or"
            " `table:NAME`, `figure:NAME` or `macros:NAME`: what that output reads",
        },
        "config": {
            "type": "object",
            "additionalProperties": {"type": "string"},
            "default": OUTPUT_DEFAULTS["config"],
            "description": "the settings it takes that its records do not carry, `{KEY: SOURCE}` (`swm.config.slice_for`)",
        },
        "builder": {
            "type": "string",
            "description": "the function that builds it (a macro set's: the list of its macros), when not named as the output",
        },
        "timed": {
            "type": "boolean",
            "default": OUTPUT_DEFAULTS["timed"],
            "description": "a macro set of wall times, which no rerun reproduces",
        },
    },
    "additionalProperties": False,
}


def declared(kind: str) -> dict[str, tuple[str, dict]]:
    """``{name: (module, entry)}`` of every output of ``kind``, in order (see the module doc), each
    entry with ``OUTPUT_DEFAULTS`` filled in."""
    folder = codegraph.module_path("swm.render").parent
    modules = [VERB_MODULE[kind], *sorted(f"swm.render.{p.stem}" for p in folder.glob("*.py") if p.stem != "__init__")]
    found: dict[str, tuple[str, dict]] = {}
    for module in dict.fromkeys(modules):
        for name, entry in (literal(module, DECLARATION[kind]) or {}).items():
            if name in found:
                raise DeclarationError(f"{module} and {found[name][0]} both declare {DECLARATION[kind]} {name!r}")
            found[name] = (module, {**OUTPUT_DEFAULTS, **entry})
    return found


class Names:
    """A verb's choices of output: read when its parser asks, not when its module's arguments are imported."""

    def __init__(self, kind: str) -> None:
        self.kind = kind

    def __iter__(self):
        return iter(sorted(declared(self.kind)))

    def __contains__(self, name) -> bool:
        return name in declared(self.kind)


def entry(kind: str, name: str) -> tuple[str, dict]:
    outputs = declared(kind)
    if name not in outputs:
        raise DeclarationError(f"no {kind[:-1]} {name!r} is declared (there are: {', '.join(outputs)})")
    return outputs[name]


def loaded(kind: str, name: str) -> str:
    """What building the output loads by name, ``module:builder``: the workflow keys its job on it."""
    module, found = entry(kind, name)
    return f"{module}:{found.get('builder', name)}"


def builder(kind: str, name: str):
    return codegraph.import_by_name(*loaded(kind, name).split(":"))


def roles(kind: str, name: str, metric: str) -> list[str]:
    """The models a fixed-role output reads of ``metric``, as its entry lists them."""
    _, found = entry(kind, name)
    return next(list(models) for m, models, *_ in (r for r in found["reads"] if isinstance(r, list)) if m == metric)


def check_declarations() -> None:
    """Every output's entry against ``OUTPUT_SCHEMA`` (``swm.declared.check_each``)."""
    found = (
        (f"{module}: {DECLARATION[kind]}[{name!r}]", entry)
        for kind in DECLARATION
        for name, (module, entry) in declared(kind).items()
    )
    check_each(found, OUTPUT_SCHEMA, f"{__name__}.OUTPUT_SCHEMA")
