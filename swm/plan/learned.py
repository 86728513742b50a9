"""A learned model's imagination (docs/definitions.md#planning): the pusher advanced analytically as the env step
moves it, velocities held at their plan-time values, the goal copied; the model predicts the
object poses (sparse: p + g·Δ; dense: absolute poses). One batched call per imagined step,
through its family's fast path where swm.plan.fast has one (``predict``'s arithmetic in fewer
operations, float rounding apart), else through ``predict``.

A job's episodes plan in lockstep (``act_together``, driven by swm.plan.episodes): each
keeps its own env, CEM state and random stream, and every CEM iteration is one imagination
call over the candidates of all of them."""

from __future__ import annotations

import functools

import numpy as np
import torch

from swm.errors import PipelineError
from swm.models.base import WorldModel
from swm.models.checkpoint import load as load_checkpoint
from swm.plan.cem import lockstep, receding
from swm.plan.fast import imagined_step
from swm.sim.env import Tabletop
from swm.state import ACTION, Layout, object_count, pusher_target

CONDITION_TYPE = {  # CEM on a trained model (what the keys mean: swm/plan/__init__.py)
    "type": "model",
    "keys": {
        "model": {"type": "string"},
        "data": {"type": "string", "pattern": "^(N[0-9]+|planning)$"},  # the `train` rule's data wildcard
        "warm_start": {"$ref": "#/$defs/warm_start"},
    },
    "required": ["model", "data"],
    "planning": ["cem", "cost"],
    "study": [],
    "threads": 1,
    "seeds": "training",
    "checkpoint": True,
}


class LearnedImagination:
    def __init__(self, model: WorldModel, step: float, limit: float):
        self.model_step, self.step, self.limit = imagined_step(model), step, limit

    def imagine(self, starts: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Imagined states [P, H, D] (float32) after each of ``actions`` [P, H, 2] from
        ``starts``: one state [D] for every sequence, or one each [P, D]."""
        population, horizon, _ = actions.shape
        width = starts.shape[-1]
        layout = Layout(object_count(width))
        with torch.inference_mode():
            # rows[h]: the states before action h, then action h, feature-major (a row per component,
            # the sequences along it: the fast paths' products and the cost read whole rows);
            # velocities and goal held throughout, copied from the start
            rows = torch.empty(horizon + 1, width + ACTION, population)
            rows[0, :width] = torch.as_tensor(starts, dtype=torch.float32).reshape(-1, width).t()
            held = slice(layout.velocities.start, width)
            rows[1:, held] = rows[0, held]
            rows[:horizon, width:] = torch.as_tensor(actions, dtype=torch.float32).permute(1, 2, 0)
            rows[horizon, width:] = 0.0
            for h in range(horizon):
                now, after = rows[h], rows[h + 1]
                after[layout.pusher] = pusher_target(now[layout.pusher], now[width:], self.step, self.limit)
                self.model_step(now, after[layout.poses])
            return rows[1:, :width].permute(2, 0, 1).numpy()  # float32: the cost needs no more


class LearnedPlanner:
    def __init__(self, env: Tabletop, model: WorldModel, cfg: dict, rng: np.random.Generator):
        self.env = env
        self.imagination = LearnedImagination(model, env.cfg["action_scale"], env.limit)
        self.planner = receding(cfg, rng)

    def act(self) -> np.ndarray:
        return act_together([self])[0]

    def close(self) -> None:
        pass


def act_together(planners: list[LearnedPlanner]) -> list[np.ndarray]:
    """The next action of each of ``planners`` (a job's: one model), each from its own CEM and
    stream, every CEM iteration one imagination call over all their candidates."""
    starts = [p.env.state() for p in planners]  # plan-time states: their velocities are held over the horizon
    imagination = planners[0].imagination

    def imagine(which: list[int], candidates: list[np.ndarray]) -> list[np.ndarray]:
        sizes = [len(c) for c in candidates]
        states = imagination.imagine(np.repeat([starts[i] for i in which], sizes, axis=0), np.concatenate(candidates))
        return np.split(states, np.cumsum(sizes)[:-1])

    return lockstep([p.planner.choose() for p in planners], imagine)


@functools.lru_cache(maxsize=None)
def planning_model(checkpoint: str) -> WorldModel:
    """The checkpoint's model, read once per job however many episodes it plays."""
    return load_checkpoint(checkpoint)[0]


def controller(env: Tabletop, condition: dict, cfg: dict, rng: np.random.Generator, checkpoint: str | None):
    torch.set_num_threads(1)
    model = planning_model(checkpoint)
    if model.n != env.n:
        raise PipelineError(f"{checkpoint}: a model of N={model.n} cannot plan in a scene of N={env.n}")
    return LearnedPlanner(env, model, cfg, rng)
