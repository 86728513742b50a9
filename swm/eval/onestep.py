"""One-step accuracy on a split's transitions (docs/definitions.md#metrics), with the oracle gate for gated models."""

from __future__ import annotations

import math

import torch

from swm.eval.common import measuring
from swm.eval.metrics import detection, l2_summary, pose_error

METRIC = {
    "kind": "onestep",
    "help": "one-step metrics of a checkpoint on a split's hard subset",
    "fields": ["model", "n", "seed", "split", "subset", "l2", "detection"],
    "data": "split",
    "config": {
        "split": "evaluation.split",
        "subset": "evaluation.subset",
        "upright_tilt_deg": "evaluation.upright_tilt_deg",
    },
    "job": "evaluate",
}

__all__ = ["CONTRACT", "onestep"]


def onestep(ev, cfg: dict) -> dict:
    d = ev.data
    upright = d.tilt <= math.radians(cfg["upright_tilt_deg"])
    with torch.no_grad():
        pred, mask = ev.model.predict(d.state, d.action)
        error = pose_error(pred, d.next_poses)
        metrics = {
            "split": cfg["split"],
            "subset": cfg["subset"],
            "transitions": len(d),
            "slots": int(d.changed.numel()),
            "changed_slots": int(d.changed.sum()),
            "l2": l2_summary(error, d.changed),
            "detection": detection(mask, d.changed),
            # the released code's convention (yaw difference not wrapped), to show what it changes
            "l2_unwrapped_yaw": l2_summary(pose_error(pred, d.next_poses, wrap=False), d.changed),
            # only slots whose box stays upright, where the yaw is the box's heading (a tilted
            # box's ZYX yaw can swing far more than the box turns)
            "l2_upright": l2_summary(error[upright], d.changed[upright]),
            "upright": {"slots": float(upright.double().mean()), "changed": upright_share(upright, d.changed)},
        }
        if ev.model.gated:
            oracle, _ = ev.model.predict(d.state, d.action, gate=d.changed)
            summary = l2_summary(pose_error(oracle, d.next_poses), d.changed)
            metrics["oracle_gate"] = {"l2_overall": summary["overall"], "l2_changed": summary["changed"]}
    return metrics


def upright_share(upright, changed) -> float | None:
    return float(upright[changed].double().mean()) if changed.any() else None


def summary(metrics: dict) -> str:
    l2, det = metrics["l2"], metrics["detection"]
    return f"L2 overall {l2['overall']:.4f} changed {l2['changed']} unchanged {l2['unchanged']}; F1 {det['f1']:.3f}"


CONTRACT = measuring(onestep, summary)
