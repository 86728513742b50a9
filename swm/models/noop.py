"""No-op baseline: every object stays where it is."""

from __future__ import annotations

import torch
from torch import Tensor

from swm.models.base import WorldModel
from swm.state import Layout

FAMILY = {"kind": "noop", "trainable": False, "gated": False, "thresholds": False, "options": {}}


class NoopModel(WorldModel):
    """Predicts no change for any object count; has no parameters."""

    kind = FAMILY["kind"]
    trainable = FAMILY["trainable"]
    transferable = True

    def __init__(self, n: int) -> None:
        super().__init__(n, {})

    def predict(self, state: Tensor, action: Tensor) -> tuple[Tensor, Tensor]:
        poses = Layout(self.count(state)).split(state)[1]
        return poses.clone(), torch.zeros(poses.shape[:2], dtype=torch.bool, device=poses.device)


def build(n: int) -> NoopModel:
    return NoopModel(n)
