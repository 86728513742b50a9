"""Per-object deltas, change masks and the hard filter (SPEC §3)."""

from __future__ import annotations

import hashlib

import numpy as np


def wrap_angle(x: np.ndarray) -> np.ndarray:
    """Wrap to [-π, π)."""
    return np.mod(np.asarray(x) + np.pi, 2 * np.pi) - np.pi


def poses(state: np.ndarray, n: int) -> np.ndarray:
    """Object poses [..., N, 3] (x, y, yaw) from state vectors [..., 4+9N]."""
    return state[..., 2 : 2 + 3 * n].reshape(*state.shape[:-1], n, 3)


def pose_delta(state: np.ndarray, next_state: np.ndarray, n: int) -> np.ndarray:
    """next − current pose per object, yaw wrapped: [..., N, 3]."""
    delta = poses(next_state, n) - poses(state, n)
    delta[..., 2] = wrap_angle(delta[..., 2])
    return delta


def changed_mask(delta: np.ndarray, eps_xy: float, eps_yaw: float) -> np.ndarray:
    """m* = |Δxy| > eps_xy or |Δyaw| > eps_yaw, per object: [..., N] bool."""
    return (np.linalg.norm(delta[..., :2], axis=-1) > eps_xy) | (np.abs(wrap_angle(delta[..., 2])) > eps_yaw)


def hard_mask(delta: np.ndarray, changed: np.ndarray, min_xy: float) -> np.ndarray:
    """Keep a transition if some object moved at least ``min_xy`` and some object changed."""
    return (np.linalg.norm(delta[..., :2], axis=-1).max(axis=-1) >= min_xy) & changed.any(axis=-1)


def fingerprint(initial_poses: np.ndarray, decimals: int) -> str:
    """Hash of an episode's initial box poses [N, 3], rounded to 10^-decimals."""
    rounded = np.round(np.asarray(initial_poses, dtype=np.float64), decimals) + 0.0  # no -0.0
    text = ";".join(f"{v:.{decimals}f}" for v in rounded.ravel())
    return hashlib.sha256(text.encode()).hexdigest()[:16]
