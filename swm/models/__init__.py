"""World-model families, built by name.

Families are imported lazily so that a job imports (and depends on) only its own family
module plus ``base``/``features``; families never import each other.
"""

from __future__ import annotations

import importlib
from typing import Any

FAMILIES: dict[str, str] = {"noop": "noop", "dense": "dense", "sparse": "sparse", "oc": "objcentric"}


def build_model(kind: str, n: int, options: dict[str, Any] | None = None):
    """Build a family's model: ``kind`` in FAMILIES, ``options`` its keyword options."""
    if kind not in FAMILIES:
        raise ValueError(f"unknown model kind {kind!r}; expected one of {sorted(FAMILIES)}")
    module = importlib.import_module(f"{__name__}.{FAMILIES[kind]}")
    return module.build(n, **(options or {}))


def model_from_config(config: dict[str, Any]):
    """Rebuild an (untrained) model from its ``config`` dict; then load its state_dict."""
    options = {k: v for k, v in config.items() if k not in ("kind", "n")}
    return build_model(config["kind"], config["n"], options)
