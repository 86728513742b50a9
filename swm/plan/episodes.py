"""Verb `plan`: play planning episodes of one condition and write one row per episode.

`python -m swm plan --condition NAME --seed S --episodes FIRST STOP --config JSON
[--checkpoint MODEL.pt] --out EPISODES.parquet --timing TIMING.json`

Episode i (FIRST <= i < STOP) is played on layout ``layout_seed + i`` for at most
``max_steps`` env steps, ending on success (box 0 within the success radius of the goal).
A condition's ``streams`` (default ``ours``) says how that layout and the episode's action
stream are drawn: ours from (seed, N, role), or the released code's (``swm.plan.authors``).
Each row also records box 0's distance to the goal at the start, the layout's difficulty.
Its rows are reproducible; the wall time of choosing each action is not, so it goes to the
timing file only (as latency metrics do).

A condition type whose module defines ``act_together(choosers)`` (the next action of each of
several episodes, computed together) plays the job's episodes in lockstep, each on its own
env with its own chooser and stream: each round chooses the next action of every episode
still playing in one call, and that call's wall time is split evenly over them. Episodes
drop out when they end. Other types play their episodes one after another.
"""

from __future__ import annotations

import time

import numpy as np
import pyarrow as pa

from swm.codegraph import import_by_name
from swm.io import write_json, write_parquet
from swm.plan import authors, controller_module
from swm.plan.rows import KIND, ROW_SCHEMA
from swm.seeding import rng
from swm.sim.env import Tabletop
from swm.verb import Argument, Contract


def goal_gap(env: Tabletop) -> float:
    """Box 0's distance to the goal (m): at the start, the layout's difficulty; at the end, the outcome."""
    return float(np.linalg.norm(env.box_xy(0) - env.goal))


def one_by_one(choosers: list) -> list[np.ndarray]:
    return [chooser.act() for chooser in choosers]


def play(envs: list[Tabletop], choosers: list, act_together, max_steps: int) -> list[tuple[bool, int, list[float]]]:
    """Per episode, (success, env steps taken, seconds per chosen action) from its env's
    current state, every round one ``act_together`` call for the episodes still playing."""
    success = [env.success() for env in envs]
    seconds: list[list[float]] = [[] for _ in envs]
    playing = [i for i, done in enumerate(success) if not done and max_steps > 0]
    while playing:
        start = time.perf_counter()
        actions = act_together([choosers[i] for i in playing])
        share = (time.perf_counter() - start) / len(playing)
        for i, action in zip(playing, actions):
            seconds[i].append(share)
            success[i] = envs[i].step(action)
        playing = [i for i in playing if not success[i] and len(seconds[i]) < max_steps]
    return [(done, len(times), times) for done, times in zip(success, seconds)]


def streams(condition: dict, n: int, seed: int):
    """(the table, episode i -> (layout seed, its layout stream, its action stream))."""
    kind = condition.get("streams", "ours")
    if kind == "authors":
        return authors.AuthorsTabletop, lambda layout, i: (authors.layout_rng(layout), authors.action_rng(i))
    return Tabletop, lambda layout, i: (rng(layout, n, "planning-layout"), rng(layout, n, "planning-actions", seed))


def played(group: range, module, act_together, args, cfg: dict) -> list[tuple[Tabletop, float, tuple]]:
    """Per episode of ``group`` played side by side: (its env, box 0's initial distance to
    the goal, its outcome from ``play``)."""
    condition, planning = cfg["condition"], cfg["planning"]
    table, draws = streams(condition, cfg["n"], args.seed)
    envs, initials, choosers = [], [], []
    try:
        for i in group:
            layout_stream, action_stream = draws(planning["layout_seed"] + i, i)
            env = table(cfg["n"], cfg["env"], cfg["env"]["layout"])
            env.reset(layout_stream)
            envs.append(env)
            initials.append(goal_gap(env))
            choosers.append(module.controller(env, condition, cfg, action_stream, args.checkpoint))
        return list(zip(envs, initials, play(envs, choosers, act_together, planning["max_steps"])))
    finally:
        for chooser in choosers:
            chooser.close()


def episodes(args, cfg: dict) -> tuple[dict, list[list[float]]]:
    """The episode columns and each episode's action times."""
    module = import_by_name(controller_module(cfg["condition"]))
    act_together = getattr(module, "act_together", None)
    first, stop = args.episodes
    size = stop - first if act_together else 1  # in lockstep, the whole job
    rows = {
        "condition": [],
        "seed": [],
        "episode": [],
        "layout_seed": [],
        "success": [],
        "steps": [],
        "final_distance": [],
        "initial_distance": [],
    }
    times = []
    for start in range(first, stop, size):
        group = range(start, min(start + size, stop))
        for i, (env, initial, (success, steps, seconds)) in zip(
            group, played(group, module, act_together or one_by_one, args, cfg)
        ):
            layout = cfg["planning"]["layout_seed"] + i
            distance = goal_gap(env)
            for key, value in zip(rows, (args.condition, args.seed, i, layout, success, steps, distance, initial)):
                rows[key].append(value)
            times.append(seconds)
            print(
                f"{args.condition} seed {args.seed} layout {layout}: {'success' if success else 'failure'} "
                f"after {steps} steps, final distance {distance:.3f} m"
            )
    return rows, times


ARGUMENTS = (
    Argument("--condition", required=True, help="condition name (config planning.conditions)"),
    Argument("--seed", type=int, required=True, help="training seed of the model (0 for the others)"),
    Argument(
        "--episodes",
        type=int,
        nargs=2,
        required=True,
        metavar=("FIRST", "STOP"),
        help="play episodes FIRST <= i < STOP",
    ),
    Argument("--checkpoint", help="the model of a model condition"),
    Argument("--config", required=True, help="JSON: n, env, policies, planning, condition"),
    Argument("--out", required=True, help="episode Parquet to write"),
    Argument("--timing", required=True, help="JSON of each episode's seconds per action to write"),
)


def main(job) -> None:
    args = job.args
    rows, times = episodes(args, job.config)
    inputs = [args.checkpoint] if args.checkpoint else []
    prov = job.provenance(inputs=inputs)
    write_parquet(args.out, pa.table(rows, schema=ROW_SCHEMA), KIND, prov)
    write_json(
        args.timing,
        {
            "kind": "planning-timing",
            "condition": args.condition,
            "seed": args.seed,
            "episodes": list(range(*args.episodes)),
            "seconds": times,
            "provenance": prov,
        },
    )
    print(f"wrote {args.out} and {args.timing}: {sum(rows['success'])}/{len(rows['success'])} successes")


CONTRACT = Contract(ARGUMENTS, main)
