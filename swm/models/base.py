"""Shared pieces of every world-model family: MLPs, parameter counts, the interface.

States follow `swm.state`'s layout (float32, metres/radians, no normalisation).
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, ClassVar

import torch
from torch import Tensor, nn

from swm.state import POSE, Layout, changed_mask, object_count

if TYPE_CHECKING:
    from swm.batch import Batch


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


GATE_OUT, DELTA_OUT = 1, POSE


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
    Capabilities: ``trainable`` (has a loss) and ``gated`` (predicts a change gate, so
    ``predict`` takes an oracle ``gate``) are its family's FAMILY declaration
    (``swm.models``); ``transferable`` (``predict`` accepts states with another object count).
    """

    kind: ClassVar[str]
    trainable: ClassVar[bool] = True
    gated: ClassVar[bool] = False
    transferable: bool = False

    def __init__(self, n: int, options: dict[str, Any]) -> None:
        super().__init__()
        self.n = n
        self.layout = Layout(n)
        self.config: dict[str, Any] = {"kind": self.kind, "n": n, **options}

    def takes(self, n: int) -> bool:
        """Whether ``predict`` accepts states with ``n`` objects."""
        return n == self.n or self.transferable

    def count(self, state: Tensor) -> int:
        """Object count of ``state``; raises if this model cannot take that count."""
        n = object_count(state.shape[-1])
        if not self.takes(n):
            raise ValueError(f"{self.kind} model built for N={self.n} cannot take a state with N={n}")
        return n

    @abc.abstractmethod
    def predict(self, state: Tensor, action: Tensor) -> tuple[Tensor, Tensor]:
        """Deterministic evaluation: (next poses [B, N, 3], changed mask [B, N] bool)."""

    def prepare(self, train: Batch) -> None:
        """Fix what the model takes from its training data before the first step (default: nothing)."""

    def loss(self, batch: Batch, generator: torch.Generator | None = None) -> Tensor:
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
        poses = self.layout.split(state)[1]
        nxt = poses + out if self.residual else out
        return nxt, changed_mask(nxt - poses, self.eps_xy, self.eps_yaw)

    def loss(self, batch: Batch, generator: torch.Generator | None = None) -> Tensor:
        target = batch.delta if self.residual else batch.next_poses
        return nn.functional.mse_loss(self.regress(batch.state, batch.action), target)
