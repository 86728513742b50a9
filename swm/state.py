"""The state vector and what every stage computes from it (docs/definitions.md#labels), said once.

Layout, D = 4 + 9N: ``pusher_xy(2) | (x, y, yaw) x N | body velocity (6) x N | goal_xy(2)``.

Functions take numpy arrays or torch tensors with any leading batch axes and return the
same kind. Torch is never imported here: a tensor argument means the caller has it
loaded, so simulation and rendering jobs stay free of torch, and nothing imports MuJoCo.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

XY = 2  # pusher, goal and the position part of a pose
POSE = 3  # x, y, yaw
VELOCITY = 6  # MuJoCo body velocity: rotational (3), linear (3)
ACTION = 2  # pusher target offset, in [-1, 1]^2
PER_OBJECT = POSE + VELOCITY


def _is_tensor(x) -> bool:
    return type(x).__module__.startswith("torch")


def _torch():
    import torch  # already loaded by whoever passed a tensor

    return torch


def norm(v):
    """Euclidean norm over the last axis."""
    return _torch().linalg.vector_norm(v, dim=-1) if _is_tensor(v) else np.linalg.norm(v, axis=-1)


def _concat(parts: list):
    return _torch().cat(parts, dim=-1) if _is_tensor(parts[0]) else np.concatenate(parts, axis=-1)


# ---------------------------------------------------------------- layout


def state_dim(n: int) -> int:
    return 2 * XY + PER_OBJECT * n


def object_count(width: int) -> int:
    """The N of a state of width D = 4 + 9N; raise if there is none."""
    if width < state_dim(1) or (width - 2 * XY) % PER_OBJECT:
        raise ValueError(f"state width {width} is not {2 * XY} + {PER_OBJECT}N for any N >= 1")
    return (width - 2 * XY) // PER_OBJECT


@dataclass(frozen=True)
class Layout:
    """Where each part of the state of N objects lives."""

    n: int

    @classmethod
    def of(cls, state) -> "Layout":
        return cls(object_count(state.shape[-1]))

    @property
    def dim(self) -> int:
        return state_dim(self.n)

    @property
    def pusher(self) -> slice:
        return slice(0, XY)

    @property
    def poses(self) -> slice:
        return slice(XY, XY + POSE * self.n)

    @property
    def velocities(self) -> slice:
        return slice(XY + POSE * self.n, XY + PER_OBJECT * self.n)

    @property
    def goal(self) -> slice:
        return slice(XY + PER_OBJECT * self.n, self.dim)

    def check(self, state) -> None:
        if state.shape[-1] != self.dim:
            raise ValueError(f"state width {state.shape[-1]} does not match N={self.n} (expected {self.dim})")

    def split(self, state):
        """(pusher [..., 2], poses [..., N, 3], velocities [..., N, 6], goal [..., 2])."""
        self.check(state)
        lead = tuple(state.shape[:-1])
        return (
            state[..., self.pusher],
            state[..., self.poses].reshape(*lead, self.n, POSE),
            state[..., self.velocities].reshape(*lead, self.n, VELOCITY),
            state[..., self.goal],
        )

    def join(self, pusher, poses, velocities, goal):
        """The inverse of ``split``."""
        lead = tuple(pusher.shape[:-1])
        flat_poses = poses.reshape(*lead, POSE * self.n)
        return _concat([pusher, flat_poses, velocities.reshape(*lead, VELOCITY * self.n), goal])


def poses_of(state):
    """Object poses [..., N, 3] of states [..., D]."""
    return Layout.of(state).split(state)[1]


# ---------------------------------------------------------------- labels


def wrap_angle(x):
    """Wrap to [-π, π); float rounding that lands on +π is moved to -π."""
    if _is_tensor(x):
        torch = _torch()
        w = torch.remainder(x + math.pi, 2 * math.pi) - math.pi
        return torch.where(w >= math.pi, w - 2 * math.pi, w)
    w = np.mod(np.asarray(x) + np.pi, 2 * np.pi) - np.pi
    return np.where(w >= np.pi, w - 2 * np.pi, w)


def pose_change(before, after):
    """after − before per object pose [..., N, 3], yaw wrapped."""
    delta = after - before
    delta[..., 2] = wrap_angle(delta[..., 2])
    return delta


def pose_delta(state, next_state):
    """next − current pose per object of two states, yaw wrapped: [..., N, 3]."""
    return pose_change(poses_of(state), poses_of(next_state))


def changed_mask(delta, eps_xy: float, eps_yaw: float):
    """m* = ‖Δxy‖ > eps_xy or |wrap(Δyaw)| > eps_yaw, per object: [..., N] bool."""
    return (norm(delta[..., :XY]) > eps_xy) | (abs(wrap_angle(delta[..., 2])) > eps_yaw)


def goal_distance(state):
    """Distance of box 0 (the target) to the goal: [...]."""
    layout = Layout.of(state)
    _, object_poses, _, goal = layout.split(state)
    return norm(object_poses[..., 0, :XY] - goal)


def reward(next_state):
    """The reward of reaching ``next_state``: minus the target box's distance to the goal."""
    return -goal_distance(next_state)


# ---------------------------------------------------------------- one step of the world


def pusher_target(pusher, action, step: float, limit: float):
    """Where the env step sends the pusher: pusher + step·clip(a, −1, 1), clipped to ±limit."""
    return (pusher + step * action.clip(-1.0, 1.0)).clip(-limit, limit)


def with_poses(state, object_poses):
    """``state`` with its object poses replaced by ``object_poses`` [..., N, 3]."""
    layout = Layout.of(state)
    pusher, _, velocities, goal = layout.split(state)
    return layout.join(pusher, object_poses, velocities, goal)


def advance(state, action, next_poses, *, step: float, limit: float):
    """The next state with the pusher moved analytically to its target, the object poses
    replaced by ``next_poses`` [..., N, 3], velocities and goal carried over."""
    layout = Layout.of(state)
    pusher, _, velocities, goal = layout.split(state)
    return layout.join(pusher_target(pusher, action, step, limit), next_poses, velocities, goal)
