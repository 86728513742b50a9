"""The cross-entropy method over action sequences, and the cost it minimises (docs/definitions.md#planning).

The planner sees the world only through an ``imagine`` function: action sequences
[P, H, 2] -> the imagined states after each action [P, H, D]. Conditions differ only in
that function. Each iteration is one call of it for the whole population.

The search is also a coroutine (``CEM.search``, ``RecedingHorizon.choose``) that yields its
candidates and is sent their imagined states, so that ``lockstep`` can step the planners of
several episodes side by side with one imagination call per iteration for all of them;
each keeps its own random stream, so its samples do not depend on which others it runs with.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator
from dataclasses import dataclass

import numpy as np

from swm.errors import PipelineError
from swm.state import ACTION, XY, Layout, norm

Imagine = Callable[[np.ndarray], np.ndarray]
Search = Generator[np.ndarray, np.ndarray, tuple]  # yields candidates, is sent their imagined states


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
        """(the best sequence seen [H, 2], the refitted mean [H, 2]) from the mean ``warm``."""
        return alone(self.search(cost, warm, rng), imagine)

    def search(self, cost: Callable[[np.ndarray], np.ndarray], warm: np.ndarray, rng: np.random.Generator) -> Search:
        """``plan`` as a coroutine: yields each iteration's candidates [P, H, 2], is sent their
        imagined states [P, H, D], returns (best, mean).

        Samples are mean + std·noise clipped to [-1, 1]; mean and std are refitted to the
        elites, the std kept at least ``min_std``.
        """
        mean, std = warm.astype(float), np.full_like(warm, self.init_std, dtype=float)
        best, best_cost = mean, math.inf
        for _ in range(self.iterations):
            noise = rng.standard_normal((self.samples, self.horizon, ACTION))
            candidates = np.clip(mean + std * noise, -1.0, 1.0)
            costs = cost((yield candidates))
            order = np.argsort(costs, kind="stable")
            if costs[order[0]] < best_cost:
                best, best_cost = candidates[order[0]], float(costs[order[0]])
            elite = candidates[order[: self.elites]]
            mean, std = elite.mean(axis=0), np.maximum(elite.std(axis=0), self.min_std)
        return best, mean


def lockstep(searches: list[Search], imagine: Callable[[list[int], list[np.ndarray]], list[np.ndarray]]) -> list:
    """Run search coroutines side by side to their returns: each round is one ``imagine``
    call on (which searches ask, their candidates), answered with their imagined states."""
    asking: dict[int, np.ndarray] = {}
    returned: dict[int, object] = {}

    def send(i: int, states: np.ndarray | None) -> None:
        try:
            asking[i] = searches[i].send(states)
        except StopIteration as stop:
            asking.pop(i, None)
            returned[i] = stop.value

    for i in range(len(searches)):
        send(i, None)
    while asking:
        which = list(asking)
        for i, states in zip(which, imagine(which, [asking[i] for i in which])):
            send(i, states)
    return [returned[i] for i in range(len(searches))]


def alone(search: Search, imagine: Imagine):
    """Run one search coroutine to its return."""
    return lockstep([search], lambda _, candidates: [imagine(candidates[0])])[0]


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
        return alone(self.choose(), imagine)

    def choose(self) -> Search:
        """``act`` as a coroutine (``CEM.search``'s protocol) that returns the action."""
        best, mean = yield from self.cem.search(self.cost, self.warm, self.rng)
        self.warm = shifted(best if self.warm_start == "best" else mean)
        return best[0]


def receding(cfg: dict, rng: np.random.Generator) -> RecedingHorizon:
    """The planner of the `plan` verb's config slice: its planning ``cem`` and ``cost``, and
    its condition's ``warm_start`` if it names one."""
    planning = cfg["planning"]
    return RecedingHorizon(
        CEM(**planning["cem"]), Cost(**planning["cost"]), rng, cfg["condition"].get("warm_start", "mean")
    )
