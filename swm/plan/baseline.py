"""The reference conditions that do not plan: the scripted controller that collected the
data (docs/definitions.md#policies) and uniform random actions.

Random is played once per training seed: each seed's episode i draws its actions from
(layout ``layout_seed + i``, N, that seed) (``swm.plan.episodes``) on the layouts every condition
plays, so its success rests on as many draws as a learned model's. Those in ``SEED_FREE``
play the same episodes at every seed and run once (``swm.plan.perseed``)."""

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
    "seeds": "training",
}

# The policies of this type that play the same episodes at every training seed, so run once
# (swm.plan.perseed): scripted is deterministic on layouts no training seed enters, and the
# released code seeds the action stream of episode i by i alone (swm.plan.authors).
SEED_FREE = [{"policy": "scripted"}, {"streams": "authors"}]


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
