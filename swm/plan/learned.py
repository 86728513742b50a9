"""A learned model's imagination (SPEC §8): the pusher advanced analytically as the env step
moves it, velocities held at their plan-time values, the goal copied; the model predicts the
object poses (sparse: p + g·Δ; dense: absolute poses). One batched call per imagined step."""

from __future__ import annotations

import functools

import numpy as np
import torch

from swm.errors import PipelineError
from swm.models.base import WorldModel
from swm.models.checkpoint import load as load_checkpoint
from swm.plan.cem import receding
from swm.sim.env import Tabletop
from swm.state import advance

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
        self.model, self.step, self.limit = model, step, limit

    def imagine(self, state: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Imagined states [P, H, D] after each of ``actions`` [P, H, 2] from ``state`` [D]."""
        population, horizon, _ = actions.shape
        current = torch.as_tensor(state, dtype=torch.float32).expand(population, -1)
        acts = torch.as_tensor(actions, dtype=torch.float32)
        out = []
        with torch.no_grad():
            for h in range(horizon):
                poses, _ = self.model.predict(current, acts[:, h])
                current = advance(current, acts[:, h], poses, step=self.step, limit=self.limit)
                out.append(current)
        return torch.stack(out, dim=1).double().numpy()


class LearnedPlanner:
    def __init__(self, env: Tabletop, model: WorldModel, cfg: dict, rng: np.random.Generator):
        self.env = env
        self.imagination = LearnedImagination(model, env.cfg["action_scale"], env.limit)
        self.planner = receding(cfg, rng)

    def act(self) -> np.ndarray:
        state = self.env.state()  # plan-time state: its velocities are held over the horizon
        return self.planner.act(lambda actions: self.imagination.imagine(state, actions))

    def close(self) -> None:
        pass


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
