"""World-model families, built by name.

A family is one module of this package that declares itself in a literal ``FAMILY = {...}``
(read from source by ``swm.declared``, without importing it), whose fields ``FAMILY_SCHEMA``
describes. The module defines ``build(n, **options)``; the model records every option in its
``config``, and ``build(n, **config)`` must rebuild it. Families are imported lazily, so a
job imports (and depends on) only its own family module plus ``base``/``features``, and
adding a family edits no other module. The functions that name these modules are the ones
that import them, and the workflow asks the same functions which modules a job loads
(``swm.codegraph``).
"""

from __future__ import annotations

from typing import Any

from swm.codegraph import import_by_name
from swm import declared
from swm.errors import PipelineError

BUDGET = f"{__name__}.budget"  # sizes a model with `match` against another's parameter count


class FamilyError(PipelineError):
    """A family module breaks the family contract (see this module's docstring)."""


FAMILY_SCHEMA = {
    "type": "object",
    "required": ["kind", "trainable", "gated", "thresholds", "options"],
    "properties": {
        "kind": {"type": "string", "description": "the name config entries give in `kind`"},
        "trainable": {"type": "boolean", "description": "it has a loss (its config entry then needs `epochs`)"},
        "gated": {"type": "boolean", "description": "it predicts a change gate (`predict` takes an oracle `gate`)"},
        "thresholds": {
            "type": "boolean",
            "description": "its constructor takes the change thresholds `eps_xy`, `eps_yaw` (config `labels`),"
            " which an ungated model's changed mask is thresholded with",
        },
        "options": {
            "type": "object",
            "description": "a JSON-schema fragment of its config entry's keys (`properties`, and `required`,"
            " `oneOf`, ...), which `swm.config` puts into the config schema",
        },
    },
    "additionalProperties": False,
}


def families() -> dict[str, dict]:
    """``{kind: FAMILY}`` of every family module, in module order."""
    return {kind: family for kind, (_, family) in declared.declarations(__name__, "FAMILY", "kind").items()}


def check_declarations() -> None:
    """Every FAMILY against ``FAMILY_SCHEMA`` (``swm.declared.check``)."""
    declared.check(__name__, "FAMILY", "kind", FAMILY_SCHEMA, f"{__name__}.FAMILY_SCHEMA")


def _declaration(kind: str) -> tuple[str, dict]:
    found = declared.declarations(__name__, "FAMILY", "kind")
    if kind not in found:
        raise ValueError(f"unknown model kind {kind!r}; expected one of {sorted(found)}")
    return found[kind]


def family_module(kind: str) -> str:
    return _declaration(kind)[0]


def family(kind: str) -> dict:
    """The FAMILY declaration of ``kind``."""
    return _declaration(kind)[1]


def training_modules(spec: dict[str, Any]) -> list[str]:
    """The modules that building config entry ``spec`` for training loads by name."""
    return [family_module(spec["kind"]), *([BUDGET] if spec.get("match") else [])]


def load_module(name: str):
    """Import one of the modules named by ``family_module`` or ``training_modules``."""
    return import_by_name(name)


def build_model(kind: str, n: int, options: dict[str, Any] | None = None, given: str = "the pipeline passes it"):
    """Build a family's model: ``kind`` a declared FAMILY kind, ``options`` its keyword options.
    A module without ``build``, or whose constructor rejects an option, fails naming it."""
    name = family_module(kind)
    build = getattr(load_module(name), "build", None)
    if not callable(build):
        raise FamilyError(f"{name}: a model family module needs a function build(n, **options); it has none")
    options = options or {}
    try:
        return build(n, **options)
    except TypeError as err:
        if "argument" not in str(err):  # not a call that does not fit the signature
            raise
        raise FamilyError(
            f"{name}: build(n, **options) rejects the options {given} ({', '.join(sorted(options)) or 'none'}): "
            f"{err}; its constructor must take each of them as a keyword option"
        ) from None


def model_from_config(config: dict[str, Any]):
    """Rebuild an (untrained) model from its ``config`` dict; then load its state_dict."""
    options = {k: v for k, v in config.items() if k not in ("kind", "n")}
    return build_model(config["kind"], config["n"], options, given="its model records in its config to be rebuilt")
