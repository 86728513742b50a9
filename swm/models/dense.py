"""Dense baseline: one MLP on concat(s, a) -> 3N (absolute next poses, or deltas if residual)."""

from __future__ import annotations

import torch
from torch import Tensor

from swm.models.base import UngatedModel, match_width, mlp, mlp_param_count
from swm.state import ACTION, POSE, state_dim

FAMILY = {
    "kind": "dense",
    "trainable": True,
    "gated": False,
    "thresholds": True,
    "options": {
        "properties": {
            "hidden": {"type": "integer", "minimum": 1, "description": "a hidden width"},
            "match": {"type": "string", "description": "a model to match in parameters"},
            "residual": {"type": "boolean", "description": "a residual option"},
        },
    },
}


def dense_param_count(n: int, hidden: int) -> int:
    """Parameters of Linear(D+2, h)-ReLU-Linear(h, h)-ReLU-Linear(h, 3N)."""
    return mlp_param_count(state_dim(n) + ACTION, [hidden, hidden], POSE * n)


class DenseModel(UngatedModel):
    """Dense MLP; ``match_params``, when given, overrides ``hidden`` with the best-matching width."""

    kind = FAMILY["kind"]

    def __init__(
        self,
        n: int,
        *,
        eps_xy: float,
        eps_yaw: float,
        hidden: int = 256,
        residual: bool = False,
        match_params: int | None = None,
    ) -> None:
        super().__init__(
            n, {"hidden": hidden, "match_params": match_params}, residual=residual, eps_xy=eps_xy, eps_yaw=eps_yaw
        )
        if match_params is not None:
            hidden = match_width(lambda h: dense_param_count(n, h), match_params)
        self.width = hidden
        self.net = mlp(state_dim(n) + ACTION, [hidden, hidden], POSE * n)

    def regress(self, state: Tensor, action: Tensor) -> Tensor:
        self.count(state)
        return self.net(torch.cat([state, action], dim=-1)).reshape(-1, self.n, POSE)


def build(n: int, **options) -> DenseModel:
    return DenseModel(n, **options)
