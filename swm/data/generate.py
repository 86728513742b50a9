"""Roll policies in the tabletop and write transitions to Parquet (docs/definitions.md#data).

A generation job is a list of streams, each a policy with its own episode count, step cap
and seed; episode ids run on across streams. Every episode draws its layout (and, for the
random policy, its actions) from a stream of its own, so episodes do not depend on order.
"""

from __future__ import annotations

import sys

import numpy as np
import pyarrow as pa
from tqdm import tqdm

from swm import state
from swm.data import labels, transitions
from swm.errors import PipelineError
from swm.io import write_parquet
from swm.seeding import rng
from swm.sim.env import Tabletop
from swm.sim.policies import random_action, scripted_action
from swm.verb import Argument, Contract


def run_episode(env: Tabletop, episode: int, stream: dict, cfg: dict) -> dict:
    """One episode as columns; states come from qpos/qvel recorded at every step."""
    seed = stream["seed"]
    env.reset(rng(seed, env.n, "layout", episode))
    actions_rng = rng(seed, env.n, "random-policy", episode)
    scripted = cfg["policies"]["scripted"]
    recorded, actions, successes = [env.raw()], [], []
    for _ in range(stream["max_steps"]):
        if stream["policy"] == "scripted":
            action = scripted_action(env.pusher_xy(), env.box_xy(0), env.goal, scripted)
        else:
            action = random_action(actions_rng)
        success = env.step(action)
        if env.blew_up():
            raise PipelineError(
                f"generation of N={env.n}, stream seed {seed}: episode {episode} went unstable at step "
                f"{len(actions)} (non-finite or huge accelerations); nothing written; try a smaller "
                "env.timestep or env.actuator_kp"
            )
        recorded.append(env.raw())
        actions.append(action)
        successes.append(success)
        if success:
            break
    qpos, qvel = (np.array(column) for column in zip(*recorded))
    states = env.states(qpos, qvel)
    return episode_columns(
        episode, stream["policy"], states, np.array(actions), np.array(successes), cfg, env.tilts(qpos)
    )


def episode_columns(episode, policy, states, actions, successes, cfg, tilts) -> dict:
    """The columns of one episode from its T+1 states, T actions, T success flags and T+1
    tilts of each box."""
    lab = cfg["labels"]
    before, after = states[:-1], states[1:]
    delta = state.pose_delta(before, after)
    changed = state.changed_mask(delta, lab["eps_xy"], lab["eps_yaw"])
    steps = len(actions)
    done = successes.copy()
    done[-1] = True
    return {
        "episode": np.full(steps, episode, dtype=np.int32),
        "step": np.arange(steps, dtype=np.int32),
        "fingerprint": [labels.fingerprint(state.poses_of(states[0]), cfg["fingerprint_decimals"])] * steps,
        "policy": [policy] * steps,
        "state": before,
        "action": actions,
        "next_state": after,
        "delta": delta.reshape(steps, -1),
        "changed": changed,
        "tilt": tilts[:-1],
        "next_tilt": tilts[1:],
        "hard": labels.hard_mask(delta, changed, lab["hard_min_xy"]),
        "reward": state.reward(after),
        "success": successes,
        "done": done,
    }


def to_table(episodes: list[dict], n: int) -> pa.Table:
    schema = transitions.schema(n)
    arrays = []
    for field in schema:
        stacked = np.concatenate([np.asarray(ep[field.name]) for ep in episodes])
        if pa.types.is_fixed_size_list(field.type):
            flat = pa.array(np.ascontiguousarray(stacked).ravel(), type=field.type.value_type)
            arrays.append(pa.FixedSizeListArray.from_arrays(flat, field.type.list_size))
        else:
            arrays.append(pa.array(stacked, type=field.type))
    return pa.Table.from_arrays(arrays, schema=schema)


def generate(n: int, cfg: dict) -> pa.Table:
    env = Tabletop(n, cfg["env"], cfg["env"]["layout"])
    total = sum(s["episodes"] for s in cfg["streams"])
    episodes, next_id = [], 0
    with tqdm(total=total, desc=f"N={n} episodes", file=sys.stderr, mininterval=2.0, ascii=True) as bar:
        for stream in cfg["streams"]:
            for _ in range(stream["episodes"]):
                episodes.append(run_episode(env, next_id, stream, cfg))
                next_id += 1
                bar.update()
    return to_table(episodes, n)


def summary(table: pa.Table) -> str:
    episodes = len(set(table.column("episode").to_pylist()))
    successes = sum(table.column("success").to_pylist())
    hard = sum(table.column("hard").to_pylist())
    return (
        f"{episodes} episodes, {table.num_rows} transitions, {hard} hard "
        f"({hard / max(table.num_rows, 1):.1%}), success rate {successes / max(episodes, 1):.3f}"
    )


ARGUMENTS = (
    Argument("--n", type=int, required=True, help="number of boxes"),
    Argument("--config", required=True, help="JSON config slice: env, policies, labels, streams"),
    Argument("--out", required=True, help="transitions Parquet file to write"),
)


def main(job) -> None:
    args = job.args
    table = generate(args.n, job.config)
    write_parquet(args.out, table, transitions.KIND, job.provenance(inputs=[]))
    print(f"wrote {args.out}: {summary(table)}")


CONTRACT = Contract(ARGUMENTS, main)
