"""Shared pieces of every world-model family: state layout, masks, MLPs, the interface.

State layout (float32, metres/radians, no normalisation), D = 4 + 9N:
``pusher_xy(2) | poses (x, y, yaw) x N | body velocity (6) x N | goal_xy(2)``.
"""

from __future__ import annotations

import abc
import math
from collections.abc import Callable
from typing import Any, ClassVar

import torch
from torch import Tensor, nn


def object_count(state: Tensor) -> int:
    """Number of objects N encoded in a state of width D = 4 + 9N."""
    d = state.shape[-1]
    if d < 13 or (d - 4) % 9:
        raise ValueError(f"state width {d} is not 4 + 9N for any N >= 1")
    return (d - 4) // 9


def split_state(state: Tensor, n: int) -> tuple[Tensor, Tensor, Tensor, Tensor]:
    """Split [B, D] into pusher [B, 2], poses [B, N, 3], velocities [B, N, 6], goal [B, 2]."""
    if state.shape[-1] != 4 + 9 * n:
        raise ValueError(f"state width {state.shape[-1]} does not match N={n} (expected {4 + 9 * n})")
    b = state.shape[0]
    pusher = state[:, :2]
    poses = state[:, 2 : 2 + 3 * n].reshape(b, n, 3)
    vel = state[:, 2 + 3 * n : 2 + 9 * n].reshape(b, n, 6)
    goal = state[:, -2:]
    return pusher, poses, vel, goal


def wrap_angle(x: Tensor) -> Tensor:
    """Wrap angles to [-pi, pi): (x + pi) mod 2pi - pi (guarding float rounding onto +pi)."""
    w = torch.remainder(x + math.pi, 2 * math.pi) - math.pi
    return torch.where(w >= math.pi, w - 2 * math.pi, w)


def change_mask_from_delta(delta: Tensor, eps_xy: float, eps_yaw: float) -> Tensor:
    """Changed mask [B, N] from a pose delta [B, N, 3]: |dxy| > eps_xy or |wrap(dyaw)| > eps_yaw."""
    moved = torch.linalg.vector_norm(delta[..., :2], dim=-1) > eps_xy
    turned = wrap_angle(delta[..., 2]).abs() > eps_yaw
    return moved | turned


def mlp(inp: int, hidden: list[int], out: int) -> nn.Sequential:
    """Linear-ReLU stack: Linear(inp, h0)-ReLU-...-Linear(h_last, out)."""
    widths = [inp, *hidden]
    layers: list[nn.Module] = []
    for a, b in zip(widths[:-1], widths[1:]):
        layers += [nn.Linear(a, b), nn.ReLU()]
    layers.append(nn.Linear(widths[-1], out))
    return nn.Sequential(*layers)


def mlp_param_count(inp: int, hidden: list[int], out: int) -> int:
    """Parameter count of ``mlp(inp, hidden, out)`` without building it."""
    widths = [inp, *hidden, out]
    return sum(a * b + b for a, b in zip(widths[:-1], widths[1:]))


GATE_OUT, DELTA_OUT = 1, 3


def gated_heads(width: int, hidden: int) -> tuple[nn.Sequential, nn.Sequential]:
    """The sparse model's gate head (-> 1 logit) and delta head (-> 3), one hidden layer each."""
    return mlp(width, [hidden], GATE_OUT), mlp(width, [hidden], DELTA_OUT)


def gated_param_count(width: int, hidden: int) -> int:
    """Parameters of ``gated_heads(width, hidden)`` without building them."""
    return mlp_param_count(width, [hidden], GATE_OUT) + mlp_param_count(width, [hidden], DELTA_OUT)


def match_width(count: Callable[[int], int], target: int) -> int:
    """Integer width h >= 1 minimising |count(h) - target| (count increasing; ties -> smaller h)."""
    h = 1
    while count(h) < target:
        h += 1
    if h > 1 and abs(count(h - 1) - target) <= abs(count(h) - target):
        return h - 1
    return h


class WorldModel(nn.Module, abc.ABC):
    """Interface of every family.

    ``config`` is a JSON-serialisable dict ``{"kind", "n", **options}`` that, with the
    ``state_dict``, rebuilds the model through ``swm.models.build_model``.
    ``transferable`` says whether ``predict`` accepts states with another object count.
    """

    kind: ClassVar[str]
    trainable: ClassVar[bool] = True
    transferable: bool = False

    def __init__(self, n: int, options: dict[str, Any]) -> None:
        super().__init__()
        self.n = n
        self.config: dict[str, Any] = {"kind": self.kind, "n": n, **options}

    def count(self, state: Tensor) -> int:
        """Object count of ``state``; raises if this model cannot take that count."""
        n = object_count(state)
        if n != self.n and not self.transferable:
            raise ValueError(f"{self.kind} model built for N={self.n} cannot take a state with N={n}")
        return n

    @abc.abstractmethod
    def predict(self, state: Tensor, action: Tensor) -> tuple[Tensor, Tensor]:
        """Deterministic evaluation: (next poses [B, N, 3], changed mask [B, N] bool)."""

    def loss(
        self,
        state: Tensor,
        action: Tensor,
        next_poses: Tensor,
        delta: Tensor,
        changed: Tensor,
        generator: torch.Generator | None = None,
    ) -> Tensor:
        """Scalar training loss on a batch (targets: next poses, wrapped deltas, changed mask)."""
        raise NotImplementedError(f"{self.kind} model is not trainable")


class UngatedModel(WorldModel):
    """A regressor f(s, a) -> [B, N, 3] read as absolute next poses or, if ``residual``, deltas.

    The changed mask is derived by thresholding the predicted delta with the m* rule.
    """

    def __init__(self, n: int, options: dict[str, Any], *, residual: bool, eps_xy: float, eps_yaw: float) -> None:
        super().__init__(n, {**options, "residual": residual, "eps_xy": eps_xy, "eps_yaw": eps_yaw})
        self.residual = residual
        self.eps_xy = eps_xy
        self.eps_yaw = eps_yaw

    @abc.abstractmethod
    def regress(self, state: Tensor, action: Tensor) -> Tensor:
        """Raw output [B, N, 3]: next poses, or deltas when ``residual``."""

    def predict(self, state: Tensor, action: Tensor) -> tuple[Tensor, Tensor]:
        out = self.regress(state, action)  # validates the object count
        _, poses, _, _ = split_state(state, self.n)
        nxt = poses + out if self.residual else out
        return nxt, change_mask_from_delta(nxt - poses, self.eps_xy, self.eps_yaw)

    def loss(self, state, action, next_poses, delta, changed, generator=None) -> Tensor:
        target = delta if self.residual else next_poses
        return nn.functional.mse_loss(self.regress(state, action), target)
