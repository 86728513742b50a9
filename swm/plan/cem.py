"""The cross-entropy method over action sequences, and the cost it minimises (SPEC §8).

The planner sees the world only through an ``imagine`` function: action sequences
[P, H, 2] -> the imagined states after each action [P, H, D]. Conditions differ only in
that function. Each iteration is one call of it for the whole population.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from swm.errors import PipelineError
from swm.state import ACTION, XY, Layout, norm

Imagine = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Cost:
    """mean_h d_h + terminal·d_H + proximity·mean_h |pusher_h - box0_h|, d_h = |box0_h - goal|."""

    terminal: float
    proximity: float

    def __call__(self, states: np.ndarray) -> np.ndarray:
        """Per sequence [P] of imagined states [P, H, D]."""
        pusher, poses, _, goal = Layout.of(states).split(states)
        box = poses[..., 0, :XY]
        distance = norm(box - goal)
        return (
            distance.mean(axis=1) + self.terminal * distance[:, -1] + self.proximity * norm(pusher - box).mean(axis=1)
        )


@dataclass(frozen=True)
class CEM:
    horizon: int
    samples: int
    iterations: int
    elite_fraction: float
    init_std: float
    min_std: float

    @property
    def elites(self) -> int:
        return math.ceil(self.elite_fraction * self.samples)

    def plan(
        self, imagine: Imagine, cost: Callable[[np.ndarray], np.ndarray], warm: np.ndarray, rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray]:
        """(the best sequence seen [H, 2], the refitted mean [H, 2]) from the mean ``warm``.

        Samples are mean + std·noise clipped to [-1, 1]; mean and std are refitted to the
        elites, the std kept at least ``min_std``.
        """
        mean, std = warm.astype(float), np.full_like(warm, self.init_std, dtype=float)
        best, best_cost = mean, math.inf
        for _ in range(self.iterations):
            noise = rng.standard_normal((self.samples, self.horizon, ACTION))
            candidates = np.clip(mean + std * noise, -1.0, 1.0)
            costs = cost(imagine(candidates))
            order = np.argsort(costs, kind="stable")
            if costs[order[0]] < best_cost:
                best, best_cost = candidates[order[0]], float(costs[order[0]])
            elite = candidates[order[: self.elites]]
            mean, std = elite.mean(axis=0), np.maximum(elite.std(axis=0), self.min_std)
        return best, mean


def shifted(solution: np.ndarray) -> np.ndarray:
    """The warm start of the next replanning step: ``solution`` one step on, zero-padded."""
    return np.concatenate([solution[1:], np.zeros_like(solution[:1])])


WARM_STARTS = ("mean", "best")  # ours; the released code's


class RecedingHorizon:
    """Replan at every env step: plan from the warm start, execute the first action of the
    best sequence seen, warm-start the next step from the refitted mean shifted by one
    (``warm_start="best"``: from the best sequence shifted by one, as the released code did)."""

    def __init__(self, cem: CEM, cost: Cost, rng: np.random.Generator, warm_start: str = "mean"):
        if warm_start not in WARM_STARTS:
            raise PipelineError(f"planning warm_start is one of {', '.join(WARM_STARTS)}, not {warm_start!r}")
        self.cem, self.cost, self.rng, self.warm_start = cem, cost, rng, warm_start
        self.warm = np.zeros((cem.horizon, ACTION))

    def act(self, imagine: Imagine) -> np.ndarray:
        best, mean = self.cem.plan(imagine, self.cost, self.warm, self.rng)
        self.warm = shifted(best if self.warm_start == "best" else mean)
        return best[0]


def receding(cfg: dict, rng: np.random.Generator) -> RecedingHorizon:
    """The planner of the `plan` verb's config slice: its planning ``cem`` and ``cost``, and
    its condition's ``warm_start`` if it names one."""
    planning = cfg["planning"]
    return RecedingHorizon(
        CEM(**planning["cem"]), Cost(**planning["cost"]), rng, cfg["condition"].get("warm_start", "mean")
    )
