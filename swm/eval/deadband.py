"""Change detection of an ungated model over a deadband τ on its predicted ‖Δ̂xy‖ (SPEC §7)."""

from __future__ import annotations

import numpy as np
import torch

from swm.eval.common import add_arguments, run
from swm.eval.metrics import detection
from swm.state import XY, norm

__all__ = ["add_arguments", "main", "sweep"]


def sweep(ev, taus: list[float]) -> dict[str, list[float]]:
    d = ev.data
    with torch.no_grad():
        pred, _ = ev.model.predict(d.state, d.action)
    moved = norm((pred - ev.model.layout.split(d.state)[1])[..., :XY])
    scores = [detection(moved > tau, d.changed) for tau in taus]
    return {key: [s[key] for s in scores] for key in ("precision", "recall", "f1")}


def deadband(ev, cfg: dict) -> dict:
    taus = np.linspace(cfg["tau_min"], cfg["tau_max"], cfg["points"]).round(12).tolist()
    return {"split": cfg["split"], "taus": taus, **sweep(ev, taus)}


def main(job) -> None:
    metrics = run(job, deadband)
    print("tau " + " ".join(f"{t:.4f}" for t in metrics["taus"]))
    print("F1  " + " ".join(f"{f:.3f}" for f in metrics["f1"]))
