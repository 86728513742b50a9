"""Data-collection policies (docs/definitions.md#policies): uniform random and a deterministic scripted push."""

from __future__ import annotations

import math

import numpy as np


def random_action(rng: np.random.Generator) -> np.ndarray:
    return rng.uniform(-1.0, 1.0, size=2)


def scripted_action(pusher: np.ndarray, box: np.ndarray, goal: np.ndarray, p: dict) -> np.ndarray:
    """Go behind the target box (seen from the goal), then push through it."""
    dx, dy = goal[0] - box[0], goal[1] - box[1]
    norm = math.hypot(dx, dy) or 1.0
    dx, dy = dx / norm, dy / norm
    bx, by = box[0] - p["behind"] * dx, box[1] - p["behind"] * dy
    if math.hypot(pusher[0] - bx, pusher[1] - by) > p["switch"]:
        wx, wy = bx, by
    else:
        wx, wy = box[0] + p["lead"] * dx, box[1] + p["lead"] * dy
    gain = p["gain"]
    return np.array(
        [
            min(max(gain * (wx - pusher[0]), -1.0), 1.0),
            min(max(gain * (wy - pusher[1]), -1.0), 1.0),
        ]
    )
