"""The box motion a planning model predicts on the states its planner visits where nothing
touches a box (paper Sec. VIII: there dense "hallucinates" motion; docs/definitions.md#metrics).

For one model planning condition and training seed, the job replays the condition's recorded
planning episodes (the `plan` jobs' files, one per job) in the simulator and records, per env
step t of every episode, the state s_t the planner acted from, the action it executed, the
state s_{t+1} it led to, and which boxes were touched during the step. The episode files
hold one row per episode, not the states, and storing the states there would change the
`plan` verb's code and so rerun every planning job of a built tree (the oracle's are its
longest jobs); a model condition's episodes replay in seconds. The replay is exact:

- each file is played again as its job played it, from the configuration and arguments its
  provenance records (the same episodes in one lockstep group, the same layouts and action
  streams, ``swm.plan.episodes.played``) on a checkpoint of the same sha256 as the one the
  file was played on; every episode's success, steps, initial and final distance must equal
  the recorded row, or the job fails naming the file;
- the touches of a step are read from a shadow copy of the env's MuJoCo data
  (``mj_copyData``) stepped one physics step at a time with the control the env's step sets;
  the shadow's state after the step must equal the env's own bit for bit, or the job fails.

A box is touched during step t when MuJoCo's collision detection reports a contact between
it and the pusher or another box at the positions of any of the step's physics steps
(``env.substeps`` of them: the contacts ``mj_step`` finds before it integrates, from s_t up
to the last position before s_{t+1}). Contacts with the table and the walls do not count: a
box at rest lies on the table. A **no-contact state** is a visited s_t in whose step no box
is touched and no box moves: every box's step is no change by the labels' thresholds
(|Δxy| ≤ ``eps_xy`` and |Δyaw| ≤ ``eps_yaw``, as the data's changed mask). A box the pusher
kicked can slide on untouched for a step or more; those steps
(``coasting``) are apart, as a model that predicts that motion predicts what happens. The
box-steps of a no-contact state are every box of it. On them, per box, the job reports
the model's predicted translation |Δxy| = ‖x̂y_{t+1} − xy_t‖ (``predict`` on (s_t, a_t),
the inputs as float32 as the data sets hold them; a gated model's closed gate predicts 0)
and the true one ‖xy_{t+1} − xy_t‖, metres: mean, median and 90th percentile of the
predicted, mean, median and largest of the true (at most ``eps_xy`` there), and the share
of box-steps whose true step is a change. The same summaries are given over the coasting
steps' box-steps, the touched box-steps and every visited box-step, to set beside them.
"""

from __future__ import annotations

import argparse

import mujoco
import numpy as np
import torch

from swm.codegraph import import_by_name
from swm.errors import ArtifactError, PipelineError
from swm.eval.common import open_checkpoint
from swm.io import read_parquet, write_json
from swm.plan import condition_type, controller_module
from swm.plan.episodes import goal_gap, one_by_one, played
from swm.plan.rows import KIND as EPISODES_KIND
from swm.provenance import read as read_provenance
from swm.provenance import sha256
from swm.sim.env import Tabletop
from swm.state import XY, changed_mask, norm, pose_delta, poses_of, pusher_target
from swm.verb import Argument, Contract

METRIC = {
    "kind": "nocontact",
    "help": "a planning model's predicted box motion on the no-contact states its planner visits",
    "fields": ["model", "n", "seed", "condition", "episodes", "visited", "no_contact", "coasting", "touched"],
    "data": "planning_episodes",  # a condition's recorded episodes at a training seed (common.smk)
    "config": {"eps_xy": "labels.eps_xy", "eps_yaw": "labels.eps_yaw"},
    "job": "evaluate_nocontact",  # one job per (model condition, training seed): evaluate.smk
}

__all__ = ["CONTRACT", "Trace", "main", "measure", "replay", "touched_boxes"]
ROWS = ("episode", "layout_seed", "success", "steps", "initial_distance", "final_distance")  # replayed exactly


# ---------------------------------------------------------------- what touches a box


class Toucher:
    """Which boxes a MuJoCo state's contacts touch: a contact between a box's geom and the
    pusher's or another box's (the table and the walls do not touch)."""

    def __init__(self, env: Tabletop):
        model = env.model
        box = np.full(model.nbody, -1)
        for i in range(env.n):
            box[model.body(f"box{i}").id] = i
        self.n, self.geom_box = env.n, box[model.geom_bodyid]
        self.geom_pusher = model.geom_bodyid == model.body("pusher").id

    def __call__(self, data: mujoco.MjData) -> np.ndarray:
        """[N] bool: the boxes in a pusher-box or box-box contact among ``data``'s contacts."""
        out = np.zeros(self.n, dtype=bool)
        if data.ncon:
            geoms = np.asarray(data.contact.geom[: data.ncon])  # [ncon, 2]
            box, pusher = self.geom_box[geoms], self.geom_pusher[geoms]
            toucher = (box >= 0) | pusher
            for side in (0, 1):
                hit = (box[:, side] >= 0) & toucher[:, 1 - side]
                out[box[hit, side]] = True
        return out


def touched_boxes(
    env: Tabletop, action, shadow: mujoco.MjData | None = None, toucher: Toucher | None = None
) -> tuple[np.ndarray, mujoco.MjData]:
    """[N] bool: the boxes touched during the env step ``action`` would take from the env's
    current state, found on a copy of its data (``shadow``, reused if given) stepped one
    physics step at a time, the env itself not moved; and that copy after the step, to check
    against the env's own step."""
    shadow = mujoco.MjData(env.model) if shadow is None else shadow
    toucher = Toucher(env) if toucher is None else toucher
    mujoco.mj_copyData(shadow, env.model, env.data)
    pusher = shadow.qpos[env.pusher_qpos]
    shadow.ctrl[:] = pusher_target(pusher, np.asarray(action, dtype=float), env.cfg["action_scale"], env.limit)
    touched = np.zeros(env.n, dtype=bool)
    for _ in range(env.cfg["substeps"]):
        mujoco.mj_step(env.model, shadow)  # its contacts: those of the position it stepped from
        touched |= toucher(shadow)
    return touched, shadow


class Trace:
    """One episode's visited steps, recorded as its env plays them: before each step, the
    state, the action and the boxes the step touches (``touched_boxes``)."""

    def __init__(self, env: Tabletop, what: str):
        self.env, self.what = env, what
        self.shadow, self.toucher = mujoco.MjData(env.model), Toucher(env)
        self.states: list[np.ndarray] = []
        self.actions: list[np.ndarray] = []
        self.touched: list[np.ndarray] = []
        self.expected: tuple[np.ndarray, np.ndarray] | None = None

    def _check(self) -> None:
        """The env's state is the shadow's after the last step: the shadow stepped as the env did."""
        if self.expected is None:
            return
        qpos, qvel = self.expected
        if not (np.array_equal(qpos, self.env.data.qpos) and np.array_equal(qvel, self.env.data.qvel)):
            raise PipelineError(
                f"{self.what}: step {len(self.states) - 1} of an episode ended elsewhere than the shadow step that"
                " found its touches (swm/eval/nocontact.py touched_boxes no longer steps as Tabletop.step does)"
            )

    def step(self, action) -> None:
        """Note the step ``action`` is about to take from the env's current state."""
        self._check()
        touched, shadow = touched_boxes(self.env, action, self.shadow, self.toucher)
        self.states.append(self.env.state())
        self.actions.append(np.array(action, dtype=float))
        self.touched.append(touched)
        self.expected = (shadow.qpos.copy(), shadow.qvel.copy())

    def visits(self) -> dict[str, np.ndarray]:
        """The episode's steps: ``state`` [T, D], ``action`` [T, 2], ``next_state`` [T, D] (float64)
        and ``touched`` [T, N] bool."""
        self._check()
        states = np.array([*self.states, self.env.state()])
        n, width = self.env.n, states.shape[-1]
        return {
            "state": states[:-1].reshape(-1, width),
            "action": np.array(self.actions, dtype=float).reshape(-1, 2),
            "next_state": states[1:].reshape(-1, width),
            "touched": np.array(self.touched, dtype=bool).reshape(-1, n),
        }


class Recorder:
    """A stand-in for a condition type's ``act_together`` that lets it choose the actions and
    traces every episode's env (each chooser's ``env``) as it plays."""

    def __init__(self, act_together, what: str):
        self.act_together, self.what = act_together, what
        self.traces: dict[int, Trace] = {}

    def __call__(self, choosers: list) -> list[np.ndarray]:
        actions = self.act_together(choosers)
        for chooser, action in zip(choosers, actions):
            env = chooser.env
            if id(env) not in self.traces:
                self.traces[id(env)] = Trace(env, self.what)
            self.traces[id(env)].step(action)
        return actions

    def visits(self, env: Tabletop) -> dict[str, np.ndarray]:
        trace = self.traces.get(id(env)) or Trace(env, self.what)  # an episode that took no step
        return trace.visits()


# ---------------------------------------------------------------- replaying the recorded episodes


def replay(path: str, condition: str, seed: int, checkpoint: str) -> tuple[dict, list[dict]]:
    """Play the episodes of one `plan` job's file again as that job played them, on
    ``checkpoint``: the --config the job played them with, and per episode its ``layout_seed``
    and visits (``Trace.visits``). Fails
    naming the file where it is not a file of ``condition`` and ``seed``, was played on
    another checkpoint, or an episode plays otherwise than it records."""
    record = read_provenance(path)
    args, cfg = record["args"], record["config"]
    if record["verb"] != "plan" or args.get("condition") != condition or args.get("seed") != seed:
        raise ArtifactError(f"{path}: not the `plan` episodes of {condition} seed {seed}")
    played_on = record["inputs"].get(args.get("checkpoint"))
    if played_on != sha256(checkpoint):
        raise ArtifactError(f"{path}: played on another checkpoint than {checkpoint} (rerun its plan job)")
    if not condition_type(cfg["condition"]).checkpoint:
        raise ArtifactError(f"{path}: {condition} plans on no checkpoint, so no model predicts its motion")
    recorded = read_parquet(path, EPISODES_KIND).to_pydict()
    module = import_by_name(controller_module(cfg["condition"]))
    together = getattr(module, "act_together", None)
    first, stop = args["episodes"]
    size = stop - first if together else 1  # as swm.plan.episodes plays them
    job = argparse.Namespace(seed=seed, checkpoint=checkpoint)
    found = []
    for start in range(first, stop, size):
        group = range(start, min(start + size, stop))
        recorder = Recorder(together or one_by_one, f"{path}: episodes {group.start}-{group.stop}")
        for i, (env, initial, (success, steps, _)) in zip(group, played(group, module, recorder, job, cfg)):
            replayed = {
                "episode": i,
                "layout_seed": cfg["planning"]["layout_seed"] + i,
                "success": success,
                "steps": steps,
                "initial_distance": initial,
                "final_distance": goal_gap(env),
            }
            row = recorded["episode"].index(i) if i in recorded["episode"] else None
            was = None if row is None else {key: recorded[key][row] for key in ROWS}
            if was != replayed:
                raise ArtifactError(
                    f"{path}: episode {i} replays as {replayed}, not as recorded ({was}); the file was played by"
                    " other code or packages: rerun its plan job"
                )
            found.append({"layout_seed": replayed["layout_seed"], **recorder.visits(env)})
    return cfg, found


# ---------------------------------------------------------------- the measures


def summary(predicted: np.ndarray, true: np.ndarray, changed: np.ndarray, box_steps: np.ndarray) -> dict:
    """Predicted and true |Δxy| (m) over the box-steps of ``box_steps`` [T, N]: None where there are none."""
    pred, truth = predicted[box_steps], true[box_steps]
    some = bool(box_steps.any())

    def stat(f, x):
        return float(f(x)) if some else None

    return {
        "states": int(box_steps.any(axis=1).sum()),
        "box_steps": int(box_steps.sum()),
        "pred_xy_mean": stat(np.mean, pred),
        "pred_xy_median": stat(np.median, pred),
        "pred_xy_p90": stat(lambda x: np.quantile(x, 0.9), pred),
        "true_xy_mean": stat(np.mean, truth),
        "true_xy_median": stat(np.median, truth),
        "true_xy_max": stat(np.max, truth),
        "true_changed": stat(np.mean, changed[box_steps]),
    }


def measure(model, visits: list[dict], eps_xy: float, eps_yaw: float) -> dict:
    """The summaries of a model's predicted motion over ``visits`` (``Trace.visits`` of each
    episode): on the no-contact states, on the untouched steps in which a box still moves,
    on the touched box-steps and on every visited one."""
    state = np.concatenate([v["state"] for v in visits])
    action = np.concatenate([v["action"] for v in visits])
    next_state = np.concatenate([v["next_state"] for v in visits])
    touched = np.concatenate([v["touched"] for v in visits])
    inputs = torch.as_tensor(state, dtype=torch.float32)
    predicted = np.zeros(touched.shape)
    if len(inputs):  # episodes that took no step have no prediction
        with torch.no_grad():
            pred, _ = model.predict(inputs, torch.as_tensor(action, dtype=torch.float32))
        predicted = norm((pred - poses_of(inputs))[..., :XY].double()).numpy()
    delta = pose_delta(state, next_state)
    true, changed = norm(delta[..., :XY]), changed_mask(delta, eps_xy, eps_yaw)
    untouched = ~touched.any(axis=1, keepdims=True)
    still = ~changed.any(axis=1, keepdims=True)
    return {
        "visited": summary(predicted, true, changed, np.ones_like(touched)),
        "no_contact": summary(predicted, true, changed, np.broadcast_to(untouched & still, touched.shape)),
        "coasting": summary(predicted, true, changed, np.broadcast_to(untouched & ~still, touched.shape)),
        "touched": summary(predicted, true, changed, touched),
    }


# ---------------------------------------------------------------- the verb


ARGUMENTS = (
    Argument("--checkpoint", required=True, help="the checkpoint the condition plans on"),
    Argument("--episodes", nargs="+", required=True, help="the condition's episode Parquet files from `plan`"),
    Argument("--condition", required=True, help="a model planning condition (config planning.conditions)"),
    Argument("--seed", type=int, required=True, help="its training seed"),
    Argument("--config", required=True, help="JSON: eps_xy, eps_yaw (the labels' change thresholds)"),
    Argument("--out", required=True, help="metric JSON to write"),
)


def main(job) -> None:
    args, cfg = job.args, job.config
    model, facts = open_checkpoint(args.checkpoint)
    played_with, episodes = [], []
    for path in args.episodes:
        plan, found = replay(path, args.condition, args.seed, args.checkpoint)
        played_with.append(plan)
        episodes += found
    if any(p != played_with[0] for p in played_with):
        raise ArtifactError(
            f"{', '.join(args.episodes)}: episodes of {args.condition} played under different configurations"
        )
    layouts = [e["layout_seed"] for e in episodes]
    if len(set(layouts)) != len(layouts):
        raise ArtifactError(f"{', '.join(args.episodes)}: an episode appears twice")
    episodes.sort(key=lambda e: e["layout_seed"])
    metrics = measure(model, episodes, cfg["eps_xy"], cfg["eps_yaw"])
    write_json(
        args.out,
        {
            "kind": "nocontact",
            "model": args.condition,  # as the planning metrics: the condition's name
            "n": played_with[0]["n"],
            "seed": args.seed,
            "condition": played_with[0]["condition"],
            "checkpoint_model": facts["name"],
            "model_config": facts["model_config"],
            "episodes": len(episodes),
            "layout_seeds": [e["layout_seed"] for e in episodes],
            **metrics,
            "per_episode": {
                "states": [len(e["touched"]) for e in episodes],
                "untouched_states": [int((~e["touched"].any(axis=1)).sum()) for e in episodes],
            },
            "provenance": job.provenance(inputs=[args.checkpoint, *args.episodes]),
        },
    )
    quiet = metrics["no_contact"]
    mean = "none" if quiet["pred_xy_mean"] is None else f"{quiet['pred_xy_mean']:.4f} m"
    print(
        f"wrote {args.out}: {args.condition} seed {args.seed}, {quiet['states']} no-contact states of"
        f" {metrics['visited']['states']}; predicted |dxy| there {mean} mean"
    )


CONTRACT = Contract(ARGUMENTS, main)
