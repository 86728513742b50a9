"""The true simulator as the planner's imagination (docs/definitions.md#planning), on MuJoCo's batched rollout.

Every candidate starts from the exact current physics state. Each imagined env step is one
`Rollout.rollout` call over the whole population: the controls of that step (the pusher's
actuator target, which depends on where each candidate's pusher is) held for its physics
substeps. A candidate that succeeds keeps its state from then on, so the cost counts the
success for the rest of its horizon. The rollout's thread pool and per-thread MjData live
as long as the Oracle, i.e. the whole episode.
"""

from __future__ import annotations

import mujoco
import numpy as np
from mujoco import rollout

from swm.plan.cem import receding
from swm.sim.env import Tabletop
from swm.state import goal_distance, pusher_target

CONDITION_TYPE = {  # CEM on the true simulator (what the keys mean: swm/plan/__init__.py)
    "type": "oracle",
    "keys": {"warm_start": {"$ref": "#/$defs/warm_start"}},
    "required": [],
    "planning": ["cem", "cost", "oracle_threads"],
    "study": [],
    "threads": "oracle_threads",
    "seeds": "once",
}

PHYSICS = mujoco.mjtState.mjSTATE_FULLPHYSICS


class Oracle:
    def __init__(self, env: Tabletop, threads: int):
        self.env = env
        self.runner = rollout.Rollout(nthread=threads)
        self.datas = [mujoco.MjData(env.model) for _ in range(threads)]
        qpos_at = mujoco.mj_stateSize(env.model, mujoco.mjtState.mjSTATE_TIME)  # FULLPHYSICS: time, qpos, qvel, ...
        self.qpos = slice(qpos_at, qpos_at + env.model.nq)
        self.qvel = slice(self.qpos.stop, self.qpos.stop + env.model.nv)

    def close(self) -> None:
        self.runner.close()

    def __enter__(self) -> "Oracle":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def physics(self) -> np.ndarray:
        """The env's current full physics state."""
        out = np.empty(mujoco.mj_stateSize(self.env.model, PHYSICS))
        mujoco.mj_getState(self.env.model, self.env.data, out, PHYSICS)
        return out

    def imagine(self, actions: np.ndarray) -> np.ndarray:
        """States [P, H, D] after each of ``actions`` [P, H, 2], every candidate from the env's
        current physics; successful candidates frozen from their first success on."""
        env, cfg = self.env, self.env.cfg
        population, horizon, _ = actions.shape
        physics = np.repeat(self.physics()[None], population, axis=0)
        warmstart = np.repeat(env.data.qacc_warmstart[None], population, axis=0)
        trajectory = np.empty((population, horizon, physics.shape[1]))
        pusher_q = self.qpos.start + env.pusher_qpos
        for h in range(horizon):
            target = pusher_target(physics[:, pusher_q], actions[:, h], cfg["action_scale"], env.limit)
            control = np.repeat(target[:, None, :], cfg["substeps"], axis=1)
            steps, _ = self.runner.rollout(
                env.model, self.datas, physics, control, initial_warmstart=warmstart if h == 0 else None
            )
            physics = trajectory[:, h] = steps[:, -1]
        states = env.states(trajectory[..., self.qpos], trajectory[..., self.qvel])
        return freeze_after_success(states, cfg["success_radius"])


def freeze_after_success(states: np.ndarray, radius: float) -> np.ndarray:
    """``states`` [P, H, D] with every step after a sequence's first success set to that step."""
    success = goal_distance(states) < radius  # [P, H]
    first = np.where(success.any(axis=1), success.argmax(axis=1), states.shape[1])
    steps = np.minimum(np.arange(states.shape[1])[None, :], first[:, None])  # [P, H]: the step to read
    return np.take_along_axis(states, steps[..., None], axis=1)


class OraclePlanner:
    def __init__(self, env: Tabletop, cfg: dict, rng: np.random.Generator):
        self.oracle = Oracle(env, cfg["planning"]["oracle_threads"])
        self.planner = receding(cfg, rng)

    def act(self) -> np.ndarray:
        return self.planner.act(self.oracle.imagine)

    def close(self) -> None:
        self.oracle.close()


def controller(env: Tabletop, condition: dict, cfg: dict, rng: np.random.Generator, checkpoint: str | None):
    return OraclePlanner(env, cfg, rng)
