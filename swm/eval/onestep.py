"""One-step accuracy on a split's hard subset (SPEC §7), with the oracle gate for gated models."""

from __future__ import annotations

import torch

from swm.eval.common import add_io_arguments, load, write
from swm.eval.metrics import detection, l2_summary, pose_error


def onestep(ev) -> dict:
    d = ev.data
    changed = d["changed"]
    with torch.no_grad():
        pred, mask = ev.model.predict(d["state"], d["action"])
        metrics = {
            "transitions": ev.rows,
            "slots": int(changed.numel()),
            "changed_slots": int(changed.sum()),
            "l2": l2_summary(pose_error(pred, d["next_poses"]), changed),
            "detection": detection(mask, changed),
            # the released code's convention (yaw difference not wrapped), to show what it changes
            "l2_unwrapped_yaw": l2_summary(pose_error(pred, d["next_poses"], wrap=False), changed),
        }
        if hasattr(ev.model, "gate_logits"):
            oracle, _ = ev.model.predict(d["state"], d["action"], gate=changed)
            summary = l2_summary(pose_error(oracle, d["next_poses"]), changed)
            metrics["oracle_gate"] = {"l2_overall": summary["overall"], "l2_changed": summary["changed"]}
    return metrics


def add_arguments(parser) -> None:
    add_io_arguments(parser)


def main(args, cfg: dict) -> None:
    ev = load(args.checkpoint, args.data)
    metrics = onestep(ev)
    write("onestep", args, cfg, ev, {"split": cfg["split"], "subset": "hard", **metrics})
    l2, det = metrics["l2"], metrics["detection"]
    print(f"L2 overall {l2['overall']:.4f} changed {l2['changed']} unchanged {l2['unchanged']}; F1 {det['f1']:.3f}")
