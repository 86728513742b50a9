"""The reference conditions that do not plan: the scripted controller that collected the
data (SPEC §2) and uniform random actions."""

from __future__ import annotations

import numpy as np

from swm.sim.env import Tabletop
from swm.sim.policies import random_action, scripted_action

CONDITION_TYPE = {  # a policy that does not plan (what the keys mean: swm/plan/__init__.py)
    "type": "policy",
    "keys": {"policy": {"enum": ["scripted", "random"]}},
    "required": ["policy"],
    "planning": [],
    "study": ["policies"],
    "threads": 1,
    "seeds": "once",
}


class Baseline:
    def __init__(self, env: Tabletop, policy: str, scripted: dict, rng: np.random.Generator):
        self.env, self.policy, self.scripted, self.rng = env, policy, scripted, rng

    def act(self) -> np.ndarray:
        if self.policy == "scripted":
            return scripted_action(self.env.pusher_xy(), self.env.box_xy(0), self.env.goal, self.scripted)
        return random_action(self.rng)

    def close(self) -> None:
        pass


def controller(env: Tabletop, condition: dict, cfg: dict, rng: np.random.Generator, checkpoint: str | None):
    return Baseline(env, condition["policy"], cfg["policies"]["scripted"], rng)
