"""Change detection of an ungated model over a deadband τ on its predicted ‖Δ̂xy‖ (docs/definitions.md#metrics).

The taus are log-spaced: ``per_decade`` of them a decade from ``tau_min`` (so every decade
of tau_min is on the grid), then ``tau_max`` itself, which closes the sweep."""

from __future__ import annotations

import math

import numpy as np
import torch

from swm.errors import PipelineError
from swm.eval.common import measuring
from swm.eval.metrics import detection
from swm.state import XY, norm

METRIC = {
    "kind": "deadband",
    "help": "precision/recall/F1 of an ungated model over a deadband threshold",
    "fields": ["model", "n", "seed", "split", "taus", "precision", "recall", "f1"],
    "data": "split",
    "config": {
        "tau_min": "evaluation.deadband.tau_min",
        "tau_max": "evaluation.deadband.tau_max",
        "per_decade": "evaluation.deadband.per_decade",
        "split": "evaluation.split",
        "subset": "evaluation.subset",
    },
    "job": "evaluate",
}

__all__ = ["CONTRACT", "sweep", "taus"]


def taus(tau_min: float, tau_max: float, per_decade: int) -> list[float]:
    """tau_min·10^(k/per_decade) for every k that stays below tau_max, then tau_max (metres)."""
    if not tau_max > tau_min:
        raise PipelineError(f"config key evaluation.deadband.tau_max: {tau_max:g} is not above tau_min {tau_min:g}")
    steps = math.floor(per_decade * math.log10(tau_max / tau_min) * (1 + 1e-12))
    grid = tau_min * 10.0 ** (np.arange(steps + 1) / per_decade)
    if not math.isclose(grid[-1], tau_max, rel_tol=1e-9):
        grid = np.append(grid, tau_max)
    return grid.round(12).tolist()


def sweep(ev, thresholds: list[float]) -> dict[str, list[float]]:
    d = ev.data
    with torch.no_grad():
        pred, _ = ev.model.predict(d.state, d.action)
    moved = norm((pred - ev.model.layout.split(d.state)[1])[..., :XY])
    scores = [detection(moved > tau, d.changed) for tau in thresholds]
    return {key: [s[key] for s in scores] for key in ("precision", "recall", "f1")}


def deadband(ev, cfg: dict) -> dict:
    grid = taus(cfg["tau_min"], cfg["tau_max"], cfg["per_decade"])
    return {"split": cfg["split"], "taus": grid, **sweep(ev, grid)}


def summary(metrics: dict) -> str:
    taus = " ".join(f"{t:.4f}" for t in metrics["taus"])
    f1 = " ".join(f"{f:.3f}" for f in metrics["f1"])
    return f"tau {taus}\nF1  {f1}"


CONTRACT = measuring(deadband, summary)
