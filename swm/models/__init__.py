"""World-model families, built by name.

Families are imported lazily so that a job imports (and depends on) only its own family
module plus ``base``/``features``; families never import each other. The functions that
name these modules are the ones that import them, and the workflow asks the same
functions which modules a job loads (``swm.codegraph``).
"""

from __future__ import annotations

from typing import Any

from swm.codegraph import import_by_name

FAMILIES: dict[str, str] = {"noop": "noop", "dense": "dense", "sparse": "sparse", "oc": "objcentric"}
BUDGET = f"{__name__}.budget"  # sizes a model with `match` against another's parameter count


def family_module(kind: str) -> str:
    if kind not in FAMILIES:
        raise ValueError(f"unknown model kind {kind!r}; expected one of {sorted(FAMILIES)}")
    return f"{__name__}.{FAMILIES[kind]}"


def training_modules(spec: dict[str, Any]) -> list[str]:
    """The modules that building config entry ``spec`` for training loads by name."""
    return [family_module(spec["kind"]), *([BUDGET] if spec.get("match") else [])]


def load_module(name: str):
    """Import one of the modules named by ``family_module`` or ``training_modules``."""
    return import_by_name(name)


def build_model(kind: str, n: int, options: dict[str, Any] | None = None):
    """Build a family's model: ``kind`` in FAMILIES, ``options`` its keyword options."""
    return load_module(family_module(kind)).build(n, **(options or {}))


def model_from_config(config: dict[str, Any]):
    """Rebuild an (untrained) model from its ``config`` dict; then load its state_dict."""
    options = {k: v for k, v in config.items() if k not in ("kind", "n")}
    return build_model(config["kind"], config["n"], options)
