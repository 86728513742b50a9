"""Open-loop rollout on whole held-out trajectories (docs/definitions.md#metrics).

From every start step of every episode, the model's predicted object poses are fed back
for up to ``horizon`` steps while the pusher, velocities and goal come from the log. At
each horizon h the per-object pose error (yaw wrapped) is pooled over the starts that
reach h and their objects, overall and split two ways:
- ``changed`` / ``unchanged``: by the change mask of the step into t+h, as in one-step
  metrics (at h = 1 both evaluations see the same transitions and agree);
- ``mover`` / ``static``: by whether the object's true pose at t+h differs from its pose
  at the start t by more than the change thresholds (the mover-only error, which the
  released code did not have).
``l2_upright`` pools the same splits over the slots whose box is upright in the step into t+h
(tilt at most ``evaluation.upright_tilt_deg``), where the yaw is the box's heading.
Every start advances at once: one batched prediction per horizon step (``closed_loop``,
which the diagnostics of ``swm.eval.diagnosis`` walk too, with a predictor of their own).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import NamedTuple

import math

import numpy as np
import torch
from torch import Tensor

from swm.errors import ArtifactError
from swm.eval.common import measuring
from swm.eval.metrics import pooled, pose_error
from swm.state import changed_mask, pose_change, poses_of, with_poses

METRIC = {
    "kind": "rollout",
    "help": "open-loop rollout error by horizon of a checkpoint on whole trajectories",
    "fields": ["model", "n", "seed", "data", "horizon", "starts", "l2"],
    "data": "heldout",
    "config": {
        "horizon": "evaluation.rollout.horizon",
        "eps_xy": "labels.eps_xy",
        "eps_yaw": "labels.eps_yaw",
        "upright_tilt_deg": "evaluation.upright_tilt_deg",
    },
    "constants": {"subset": "all"},  # whole held-out trajectories
    "job": "evaluate",
}

__all__ = ["CONTRACT", "closed_loop", "rollout"]
SUBSETS = ("overall", "changed", "unchanged", "mover", "static")
ERRORS = ("l2", "l2_unwrapped_yaw", "l2_upright")  # the paper's pose error and its two variants
# (state, action, logged rows) -> (next poses, gate); the default is the model's own predict
Predictor = Callable[[Tensor, Tensor, Tensor], tuple[Tensor, Tensor]]


def steps_left(episode: np.ndarray, step: np.ndarray, path: str) -> np.ndarray:
    """Per row, how many rows of its episode start there (1 for the last): how far a
    rollout from it can go. Rows must be whole episodes, each in step order."""
    rows = len(step)
    first = np.r_[True, episode[1:] != episode[:-1]]
    block_start = np.maximum.accumulate(np.where(first, np.arange(rows), 0))
    if len(np.unique(episode[first])) != first.sum() or not np.array_equal(step, np.arange(rows) - block_start):
        raise ArtifactError(f"{path}: rows are not whole episodes, each in step order")
    block_end = np.r_[np.flatnonzero(first)[1:], rows]
    return block_end[np.cumsum(first) - 1] - np.arange(rows)


class Step(NamedTuple):
    """One horizon step of every rollout still running."""

    horizon: int  # h = 1, 2, ...
    starts: Tensor  # [R] start row of each running rollout
    now: Tensor  # [R] the logged row each takes: start + h - 1
    inputs: Tensor  # [R, D] the state fed to the model: the log's, with the fed-back poses
    predicted: Tensor  # [R, N, 3] the poses predicted for t + h
    gate: Tensor  # [R, N] bool, the change mask the prediction came with


def closed_loop(ev, horizon: int, predict: Predictor | None = None) -> Iterator[Step]:
    """Roll every row of ``ev.data`` out for up to ``horizon`` steps, feeding the predicted
    poses back; ``predict`` replaces the model's own prediction (e.g. an oracle gate)."""
    d = ev.data
    if predict is None:

        def predict(state: Tensor, action: Tensor, now: Tensor) -> tuple[Tensor, Tensor]:
            return ev.model.predict(state, action)

    reach = torch.from_numpy(steps_left(d.episode.numpy(), d.step.numpy(), ev.data_path))
    starts = torch.arange(len(d))  # one rollout from every row
    predicted = poses_of(d.state).clone()
    for k in range(horizon):
        alive = reach[starts] > k
        starts, predicted = starts[alive], predicted[alive]
        if len(starts) == 0:
            return
        now = starts + k  # the logged step each rollout takes next
        inputs = with_poses(d.state[now], predicted)
        predicted, gate = predict(inputs, d.action[now], now)
        yield Step(k + 1, starts, now, inputs, predicted, gate)


def rollout(ev, cfg: dict) -> dict:
    d = ev.data
    start_poses = poses_of(d.state)
    upright_tilt = math.radians(cfg["upright_tilt_deg"])
    curves = {"horizon": [], "starts": []} | {key: {k: [] for k in SUBSETS} for key in ERRORS}
    with torch.no_grad():
        for step in closed_loop(ev, cfg["horizon"]):
            truth = d.next_poses[step.now]
            moved = changed_mask(pose_change(start_poses[step.starts], truth), cfg["eps_xy"], cfg["eps_yaw"])
            masks = {
                "changed": d.changed[step.now],
                "unchanged": ~d.changed[step.now],
                "mover": moved,
                "static": ~moved,
            }
            upright = d.tilt[step.now] <= upright_tilt
            error = pose_error(step.predicted, truth)
            curves["horizon"].append(step.horizon)
            curves["starts"].append(len(step.starts))
            for key, (errors, kept) in {
                "l2": (error, masks),
                "l2_unwrapped_yaw": (pose_error(step.predicted, truth, wrap=False), masks),
                "l2_upright": (error[upright], {name: mask[upright] for name, mask in masks.items()}),
            }.items():
                for name, value in pooled(errors, kept).items():
                    curves[key][name].append(value)
    return {"data": "heldout", "subset": cfg["subset"], "transitions": len(d), **curves}


def summary(metrics: dict) -> str:
    last = metrics["horizon"][-1]
    l2 = {k: v[-1] for k, v in metrics["l2"].items()}
    return f"H{last}: L2 overall {l2['overall']:.4f}, mover {l2['mover']}, static {l2['static']}"


CONTRACT = measuring(rollout, summary)
