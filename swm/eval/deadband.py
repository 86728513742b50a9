"""Change detection of an ungated model over a deadband τ on its predicted ‖Δ̂xy‖ (SPEC §7)."""

from __future__ import annotations

import numpy as np
import torch

from swm.eval.common import add_io_arguments, load, write
from swm.eval.metrics import detection
from swm.models.base import split_state


def sweep(ev, taus: list[float]) -> dict[str, list[float]]:
    d = ev.data
    with torch.no_grad():
        pred, _ = ev.model.predict(d["state"], d["action"])
    _, poses, _, _ = split_state(d["state"], ev.model.n)
    moved = torch.linalg.vector_norm((pred - poses)[..., :2], dim=-1)
    scores = [detection(moved > tau, d["changed"]) for tau in taus]
    return {key: [s[key] for s in scores] for key in ("precision", "recall", "f1")}


def add_arguments(parser) -> None:
    add_io_arguments(parser)


def main(args, cfg: dict) -> None:
    ev = load(args.checkpoint, args.data)
    taus = np.linspace(cfg["tau_min"], cfg["tau_max"], cfg["points"]).round(12).tolist()
    curves = sweep(ev, taus)
    write("deadband", args, cfg, ev, {"split": cfg["split"], "taus": taus, **curves})
    print("tau " + " ".join(f"{t:.4f}" for t in taus) + "\nF1  " + " ".join(f"{f:.3f}" for f in curves["f1"]))
