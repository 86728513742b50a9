"""Planning's fast paths of the model families' ``predict``, keyed by family kind; a model
of any other kind plans through ``predict`` itself, so a new family needs nothing here.

A path is built once per model (``imagined_step(model)``) and called once per imagined step
as ``step(now, out)``: ``now`` [D + 2, P] is the state then the action of P sequences,
feature-major (one row per state component, as swm.plan.learned keeps its imagination), and
the next object poses [3N, P] go into ``out``. The paths are ``predict``'s arithmetic in fewer,
larger operations: weights rearranged once (as they are when the path is built), biases
folded into the products, products transposed so that the long axis is the sequences, their
inputs in buffers reused from step to step. Float rounding may differ from ``predict``'s
(summation order, the contact features' folds); the features, gate and layers are the same.
"""

from __future__ import annotations

from collections.abc import Callable

import torch
from torch import Tensor

from swm.models.base import WorldModel
from swm.models.features import CONTACT, NEIGHBOURS, object_features
from swm.state import ACTION, POSE, XY, Layout, pusher_target

Step = Callable[[Tensor, Tensor], None]


def predicted(model: WorldModel) -> Step:
    """Any family: ``predict`` on the sample-major rows."""
    width = model.layout.dim

    def step(now: Tensor, out: Tensor) -> None:
        poses, _ = model.predict(now[:width].t(), now[width:].t())
        out.copy_(poses.reshape(now.shape[1], -1).t())

    return step


class Folded:
    """Linear layers with a ReLU between each two on feature-major columns, each bias its
    weight's last column, met by a row of ones under that layer's input. The inputs are
    buffers kept per column count (an imagination's few population sizes)."""

    def __init__(self, layers: list[tuple[Tensor, Tensor]]):
        self.weights = [torch.cat([weight, bias[:, None]], dim=1).detach() for weight, bias in layers]
        self.kept: dict[int, list[Tensor]] = {}

    def inputs(self, columns: int) -> list[Tensor]:
        """Each layer's input [in + 1, columns], its last row ones; the caller fills the first."""
        if columns not in self.kept:
            self.kept[columns] = [torch.ones(weight.shape[1], columns) for weight in self.weights]
        return self.kept[columns]

    def __call__(self, columns: int, out: Tensor | None = None) -> Tensor:
        inputs = self.inputs(columns)
        for weight, x, y in zip(self.weights, inputs, inputs[1:]):
            torch.mm(weight, x, out=y[:-1]).relu_()
        return torch.mm(self.weights[-1], inputs[-1], out=out)


def dense(model) -> Step:
    """The MLP on the rows as they are (absolute poses, or deltas if residual)."""
    net = Folded([(layer.weight, layer.bias) for layer in model.net if isinstance(layer, torch.nn.Linear)])
    poses_at = model.layout.poses

    def step(now: Tensor, out: Tensor) -> None:
        net.inputs(now.shape[1])[0][:-1] = now
        net(now.shape[1], out)
        if model.residual:
            out += now[poses_at]

    return step


# The contact features' rows in the fast path's buffer (their order in swm.models.features),
# then a row of ones that carries the first layer's bias.
POSE_AT, GOAL_AT, PUSHER_AT, CLIP_AT, NEXT_AT = 0, 3, 5, 7, 9
DIST_AT, DIRECTION_AT, MEAN_AT, NEAR_AT, NEAR_DIST_AT = 11, 12, 14, 16, 18
ONES_AT = CONTACT + NEIGHBOURS


def contact_weights(weight: Tensor, bias: Tensor, n: int, contact_offset: float) -> tuple[Tensor, Tensor]:
    """The first layer (weight [H, F], bias [H]) on the fast path's rows: the contact
    distance unshifted (its offset moves to the bias), the direction pusher_next -> box
    unnegated (the sign moves to its weights), the neighbours' mean relative xy as their sum."""
    weight = weight.clone()
    bias = bias - contact_offset * weight[:, DIST_AT]
    weight[:, DIRECTION_AT : DIRECTION_AT + XY] *= -1
    weight[:, MEAN_AT : MEAN_AT + XY] /= max(n - 1, 1)
    return weight, bias


def contact_features(n: int, geometry: dict) -> Callable[[Tensor, Tensor], None]:
    """``object_features(mode="contact")`` of rows ``now`` written into ``phi`` [F + 1, N, P]
    (feature, object, sequence) in ``contact_weights``' form."""
    step, limit = geometry["step"], geometry["limit"]
    layout = Layout(n)
    beside = torch.zeros(n, n).fill_diagonal_(float("inf"))[..., None]  # an object is not its own neighbour

    def features(now: Tensor, phi: Tensor) -> None:
        pusher, goal, action = now[layout.pusher, None], now[layout.goal, None], now[layout.dim :]
        poses = now[layout.poses].view(n, POSE, -1).transpose(0, 1)  # [3, N, P]
        xy = poses[:XY]
        phi[POSE_AT : POSE_AT + POSE] = poses
        torch.sub(goal, xy, out=phi[GOAL_AT : GOAL_AT + XY])
        torch.sub(pusher, xy, out=phi[PUSHER_AT : PUSHER_AT + XY])
        clipped = action.clamp(-1.0, 1.0)
        phi[CLIP_AT : CLIP_AT + ACTION] = clipped[:, None]
        rel_next = torch.sub(pusher_target(pusher, clipped[:, None], step, limit), xy, out=phi[NEXT_AT : NEXT_AT + XY])
        dist = torch.hypot(rel_next[0], rel_next[1], out=phi[DIST_AT])
        torch.div(rel_next, dist.clamp_min(torch.finfo(dist.dtype).tiny), out=phi[DIRECTION_AT : DIRECTION_AT + XY])
        if n == 1:  # no neighbours: the block is zero
            phi[MEAN_AT:ONES_AT] = 0.0
            return
        rel = xy[:, None, :, :] - xy[:, :, None, :]  # rel[:, i, j] = xy_j - xy_i
        torch.sum(rel, dim=2, out=phi[MEAN_AT : MEAN_AT + XY])
        near_dist, j = (torch.hypot(rel[0], rel[1]) + beside).min(dim=1)
        phi[NEAR_DIST_AT] = near_dist
        phi[NEAR_AT : NEAR_AT + XY] = rel.gather(2, j[None, :, None, :].expand(XY, n, 1, -1)).squeeze(2)

    return features


def generic_features(mode: str, n: int, geometry: dict) -> Callable[[Tensor, Tensor], None]:
    """``object_features`` of any mode written into ``phi`` [F + 1, N, P]."""
    width = Layout(n).dim

    def features(now: Tensor, phi: Tensor) -> None:
        phi[:-1] = object_features(now[:width].t(), now[width:].t(), mode, **geometry).permute(2, 1, 0)

    return features


def sparse(model) -> Step:
    """Both heads' first layers as one product over every object of every sequence, the
    second layers as one block-diagonal product [1 + 3, 2H], the gate p + g·Δ in one op."""
    n = model.n
    (gate_in, _, gate_out), (delta_in, _, delta_out) = model.gate_head, model.delta_head
    first = torch.cat([gate_in.weight, delta_in.weight]).detach(), torch.cat([gate_in.bias, delta_in.bias]).detach()
    if model.mode == "contact":
        first = contact_weights(*first, n, model.geometry["contact_offset"])
        features = contact_features(n, model.geometry)
    else:
        features = generic_features(model.mode, n, model.geometry)
    second = torch.block_diag(gate_out.weight, delta_out.weight), torch.cat([gate_out.bias, delta_out.bias])
    heads = Folded([first, second])
    poses_at = model.layout.poses

    def step(now: Tensor, out: Tensor) -> None:
        columns = n * now.shape[1]
        phi = heads.inputs(columns)[0].view(-1, n, now.shape[1])
        features(now, phi)
        logit_delta = heads(columns)  # [1 + 3, N·P]
        changed = logit_delta[0].sigmoid_().ge(0.5).view(n, 1, -1)
        now_poses = now[poses_at].view(n, POSE, -1)
        delta = logit_delta[1:].view(POSE, n, -1).transpose(0, 1)
        torch.where(changed, now_poses + delta, now_poses, out=out.view(n, POSE, -1))

    return step


FAST = {"sparse": sparse, "dense": dense}


def imagined_step(model: WorldModel) -> Step:
    """The model's step: its family's fast path if it has one, else ``predict``."""
    return FAST.get(model.kind, predicted)(model)
