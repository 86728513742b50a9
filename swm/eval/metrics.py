"""One-step metrics (docs/definitions.md#metrics): pose error with wrapped yaw, L2 summaries, detection scores."""

from __future__ import annotations

import torch
from torch import Tensor

from swm.state import XY, wrap_angle


def pose_error(pred: Tensor, truth: Tensor, wrap: bool = True) -> Tensor:
    """‖p̂ − p*‖ over (x, y, yaw) per object slot: [B, N]. The yaw difference is wrapped;
    ``wrap=False`` is the released code's convention, kept only as a diagnostic."""
    diff = pred - truth
    if wrap:
        diff = torch.cat([diff[..., :XY], wrap_angle(diff[..., XY:])], dim=-1)
    return torch.linalg.vector_norm(diff, dim=-1)


def pooled(error: Tensor, masks: dict[str, Tensor]) -> dict[str, float | None]:
    """Mean error over all slots and over each mask's slots (None where a mask is empty)."""
    out = {"overall": float(error.double().mean())}
    for name, mask in masks.items():
        out[name] = float(error[mask].double().mean()) if mask.any() else None
    return out


def l2_summary(error: Tensor, changed: Tensor) -> dict[str, float | None]:
    """Mean error over all slots, over changed slots and over unchanged slots."""
    return pooled(error, {"changed": changed, "unchanged": ~changed})


def detection(predicted: Tensor, changed: Tensor) -> dict[str, float | int]:
    """Precision, recall and F1 of a predicted change mask, pooled over slots."""
    tp = int((predicted & changed).sum())
    fp = int((predicted & ~changed).sum())
    fn = int((~predicted & changed).sum())
    precision = tp / (tp + fp) if tp + fp else 0.0
    recall = tp / (tp + fn) if tp + fn else 0.0
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return {"precision": precision, "recall": recall, "f1": f1, "tp": tp, "fp": fp, "fn": fn}
