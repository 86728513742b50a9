"""Sparse/residual world model: per-object change gate plus residual delta head.

p_hat_i = p_i + g_i * Delta_i, with gate and delta heads (Linear(F, h)-ReLU-Linear(h, 1|3))
shared over objects, objects folded into the batch dimension.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import Tensor

from swm.models.base import WorldModel, gated_heads
from swm.models.features import feature_width, object_features
from swm.state import POSE, Layout

FAMILY = {
    "kind": "sparse",
    "trainable": True,
    "gated": True,
    "thresholds": False,
    "options": {
        "required": ["lambda_s"],
        "properties": {
            "mode": {"$ref": "#/$defs/feature_mode", "description": "a feature mode"},
            "hidden": {"type": "integer", "minimum": 1, "description": "a hidden width"},
            "temperature": {"$ref": "#/$defs/positive", "description": "a gate temperature"},
            "lambda_s": {"type": "number", "minimum": 0, "description": "a sparsity weight"},
        },
    },
}


def straight_through_gate(logits: Tensor, generator: torch.Generator, temperature: float) -> Tensor:
    """Hard {0, 1} gate whose gradient is that of y = sigmoid((logit + logistic noise) / T)."""
    fi = torch.finfo(logits.dtype)
    u = torch.rand(logits.shape, generator=generator, dtype=logits.dtype, device=logits.device)
    u = u.clamp(fi.tiny, 1 - fi.eps)  # keep both logs finite
    noise = torch.log(u) - torch.log1p(-u)  # difference of two Gumbels
    y = torch.sigmoid((logits + noise) / temperature)
    hard = (y >= 0.5).to(y.dtype)
    return hard - y.detach() + y


class SparseModel(WorldModel):
    """Gated residual model; ``prepare(train)`` fixes the class balance of the gate loss before training."""

    kind = FAMILY["kind"]
    gated = FAMILY["gated"]

    def __init__(
        self,
        n: int,
        *,
        lambda_s: float,
        mode: str = "global",
        hidden: int = 128,
        temperature: float = 1.0,
        step: float | None = None,
        limit: float | None = None,
        contact_offset: float | None = None,
    ) -> None:
        geometry = {"step": step, "limit": limit, "contact_offset": contact_offset}
        if mode == "contact" and None in geometry.values():
            raise ValueError("contact features need step, limit and contact_offset")
        super().__init__(
            n, {"lambda_s": lambda_s, "mode": mode, "hidden": hidden, "temperature": temperature, **geometry}
        )
        self.lambda_s = lambda_s
        self.mode = mode
        self.temperature = temperature
        self.geometry = geometry if mode == "contact" else {}
        self.transferable = mode != "global"  # global features are as wide as N allows
        width = feature_width(mode, n)
        self.gate_head, self.delta_head = gated_heads(width, hidden)
        self.register_buffer("pos_fraction", torch.tensor(float("nan")))

    def prepare(self, train) -> None:
        self.set_class_balance(int(train.changed.sum()) / train.changed.numel())

    def set_class_balance(self, p: float) -> None:
        """Positive fraction of train object slots; BCE uses pos_weight = (1 - p) / p."""
        if not 0.0 < p < 1.0:
            raise ValueError(f"positive fraction must lie in (0, 1), got {p}")
        self.pos_fraction.fill_(p)

    def _features(self, state: Tensor, action: Tensor) -> Tensor:
        self.count(state)
        phi = object_features(state, action, self.mode, **self.geometry)
        return phi.reshape(-1, phi.shape[-1])  # objects folded into the batch: [B*N, F]

    def heads(self, state: Tensor, action: Tensor) -> tuple[Tensor, Tensor]:
        """Gate logits [B, N] and deltas [B, N, 3]."""
        flat = self._features(state, action)
        b = state.shape[0]
        return self.gate_head(flat).reshape(b, -1), self.delta_head(flat).reshape(b, -1, POSE)

    def forward(self, state: Tensor, action: Tensor, generator: torch.Generator) -> tuple[Tensor, Tensor]:
        """Training-mode prediction with the noisy straight-through gate: (next poses, gate)."""
        logits, delta = self.heads(state, action)
        g = straight_through_gate(logits, generator, self.temperature)
        poses = Layout.of(state).split(state)[1]
        return poses + g[..., None] * delta, g

    def predict(self, state: Tensor, action: Tensor, gate: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """Evaluation: g = sigmoid(logit) >= 0.5 (or the given oracle mask); ungated poses copied."""
        logits, delta = self.heads(state, action)
        g = torch.sigmoid(logits) >= 0.5 if gate is None else gate.to(torch.bool)
        poses = Layout.of(state).split(state)[1]
        return torch.where(g[..., None], poses + delta, poses), g

    def loss(self, batch, generator=None) -> Tensor:
        """Class-balanced gate BCE + gate-weighted delta MSE on changed slots + lambda_s * mean gate."""
        p = self.pos_fraction
        if torch.isnan(p):
            raise RuntimeError("call prepare(train) or set_class_balance(p) before training the sparse model")
        logits, delta_hat = self.heads(batch.state, batch.action)
        delta, m = batch.delta, batch.changed.to(logits.dtype)
        bce = F.binary_cross_entropy_with_logits(logits, m, pos_weight=(1 - p) / p)
        prob = torch.sigmoid(logits)
        w = m * prob
        err = (delta_hat - delta).square().sum(dim=-1)
        reg = (err * w).sum() / (POSE * w.sum()).clamp_min(1e-8)
        return bce + reg + self.lambda_s * prob.mean()


def build(n: int, **options) -> SparseModel:
    return SparseModel(n, **options)
