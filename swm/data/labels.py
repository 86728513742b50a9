"""What the data records per transition besides the states (docs/definitions.md#labels): the hard filter and
the configuration fingerprint. Deltas and change masks are `swm.state`'s."""

from __future__ import annotations

import hashlib

import numpy as np

from swm.state import XY, norm


def hard_mask(delta: np.ndarray, changed: np.ndarray, min_xy: float) -> np.ndarray:
    """Keep a transition if some object moved at least ``min_xy`` and some object changed."""
    return (norm(delta[..., :XY]).max(axis=-1) >= min_xy) & changed.any(axis=-1)


def fingerprint(initial_poses: np.ndarray, decimals: int) -> str:
    """Hash of an episode's initial box poses [N, 3], rounded to 10^-decimals."""
    rounded = np.round(np.asarray(initial_poses, dtype=np.float64), decimals) + 0.0  # no -0.0
    text = ";".join(f"{v:.{decimals}f}" for v in rounded.ravel())
    return hashlib.sha256(text.encode()).hexdigest()[:16]
