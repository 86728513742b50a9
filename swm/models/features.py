"""Per-object features phi_i, vectorised over objects: [B, D] state + [B, 2] action -> [B, N, F].

Modes:
- ``global``: pose(3), vel(6), goal-xy_i(2), pusher-xy_i(2), action(2), all poses (3N).
- ``invariant``: as global with the 3N block replaced by the 5-D neighbour block.
- ``contact``: pose(3), goal-xy_i(2), pusher-xy_i(2), clip(a)(2), pusher_next-xy_i(2),
  signed contact distance(1), unit direction pusher_next->box(2), neighbour block(5).
Neighbour block: mean_{j!=i}(xy_j - xy_i)(2), nearest other's (xy_j - xy_i)(2), its distance(1).
No matmuls here, so FLOP counters see only the model's linear layers.
"""

from __future__ import annotations

import torch
from torch import Tensor

from swm.state import ACTION, POSE, VELOCITY, XY, Layout, pusher_target

MODES = ("global", "invariant", "contact")
NEIGHBOURS = 2 * XY + 1  # mean relative xy, nearest relative xy, nearest distance
OWN_WIDTH = POSE + VELOCITY + 2 * XY + ACTION  # pose, velocity, goal - xy_i, pusher - xy_i, action
CONTACT = POSE + 2 * XY + ACTION + XY + 1 + XY  # ..., pusher_next - xy_i, contact distance, direction


def feature_width(mode: str, n: int) -> int:
    """Width F of the features of ``mode`` at N objects."""
    widths = {"global": OWN_WIDTH + POSE * n, "invariant": OWN_WIDTH + NEIGHBOURS, "contact": CONTACT + NEIGHBOURS}
    if mode not in widths:
        raise ValueError(f"unknown feature mode {mode!r}; expected one of {MODES}")
    return widths[mode]


def neighbour_block(xy: Tensor) -> Tensor:
    """[B, N, 2] positions -> [B, N, 5]: mean relative xy, nearest relative xy, nearest distance.

    With a single object there are no neighbours and the block is zero. Ties in the
    nearest neighbour go to the lower index.
    """
    b, n, _ = xy.shape
    if n == 1:
        return xy.new_zeros(b, 1, NEIGHBOURS)
    rel = xy[:, None, :, :] - xy[:, :, None, :]  # rel[b, i, j] = xy_j - xy_i (zero on the diagonal)
    mean = rel.sum(dim=2) / (n - 1)
    dist = torch.linalg.vector_norm(rel, dim=-1)
    eye = torch.eye(n, dtype=torch.bool, device=xy.device)
    near_dist, j = dist.masked_fill(eye, float("inf")).min(dim=2)
    near = rel.gather(2, j[:, :, None, None].expand(b, n, 1, XY)).squeeze(2)
    return torch.cat([mean, near, near_dist[..., None]], dim=-1)


def object_features(
    state: Tensor,
    action: Tensor,
    mode: str,
    *,
    step: float | None = None,
    limit: float | None = None,
    contact_offset: float | None = None,
) -> Tensor:
    """Features [B, N, F] of every object; ``step``/``limit``/``contact_offset`` for ``contact``."""
    feature_width(mode, 1)  # validates the mode
    layout = Layout.of(state)
    pusher, poses, vel, goal = layout.split(state)
    b, n = state.shape[0], layout.n
    xy = poses[..., :XY]
    to_goal = goal[:, None, :] - xy
    to_pusher = pusher[:, None, :] - xy
    if mode == "global":
        act = action[:, None, :].expand(b, n, ACTION)
        all_poses = poses.reshape(b, 1, POSE * n).expand(b, n, POSE * n)
        return torch.cat([poses, vel, to_goal, to_pusher, act, all_poses], dim=-1)
    if mode == "invariant":
        act = action[:, None, :].expand(b, n, ACTION)
        return torch.cat([poses, vel, to_goal, to_pusher, act, neighbour_block(xy)], dim=-1)
    if step is None or limit is None or contact_offset is None:
        raise ValueError("contact features need step, limit and contact_offset")
    clipped = action.clamp(-1.0, 1.0)
    pusher_next = pusher_target(pusher, action, step, limit)
    rel_next = pusher_next[:, None, :] - xy  # pusher_next - xy_i
    dist = torch.linalg.vector_norm(rel_next, dim=-1, keepdim=True)
    direction = -rel_next / torch.where(dist > 0, dist, torch.ones_like(dist))  # zero if coincident
    return torch.cat(
        [
            poses,
            to_goal,
            to_pusher,
            clipped[:, None, :].expand(b, n, ACTION),
            rel_next,
            dist - contact_offset,
            direction,
            neighbour_block(xy),
        ],
        dim=-1,
    )
