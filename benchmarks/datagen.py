"""Data-generation throughput against bare MuJoCo stepping of the same scenes.

Both sides replay the same episodes: the generator (policy, env step, state extraction,
labels, Arrow table), and a bare loop that resets to the same layouts and only writes the
recorded controls and calls ``mj_step`` for the same physics steps per action. The ratio
generator/bare throughput is printed per N (goal: at least 0.75).

    python benchmarks/datagen.py [--episodes 100] [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np

from swm.config import generation, load_study
from swm.data.generate import run_episode, to_table
from swm.io import column
from swm.seeding import rng
from swm.sim.env import Tabletop


def generator_pass(env: Tabletop, cfg: dict) -> tuple[float, object]:
    start = time.perf_counter()
    table = to_table([run_episode(env, e, cfg["streams"][0], cfg) for e in range(cfg["streams"][0]["episodes"])], env.n)
    return time.perf_counter() - start, table


def bare_pass(env: Tabletop, cfg: dict, controls: list[np.ndarray]) -> float:
    stream, substeps = cfg["streams"][0], env.cfg["substeps"]
    model, data = env.model, env.data
    start = time.perf_counter()
    for e, ctrl in enumerate(controls):
        env.reset(rng(stream["seed"], env.n, "layout", e))
        for target in ctrl:
            data.ctrl[:] = target
            mujoco.mj_step(model, data, nstep=substeps)
    return time.perf_counter() - start


def recorded_controls(table, env: Tabletop) -> list[np.ndarray]:
    """The ctrl targets the generator wrote, rebuilt from the logged states and actions."""
    pusher, action = column(table, "state")[:, :2], np.clip(column(table, "action"), -1, 1)
    ctrl = np.clip(pusher + env.cfg["action_scale"] * action, -env.limit, env.limit)
    episode = column(table, "episode")
    return [ctrl[episode == e] for e in np.unique(episode)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    study = load_study()
    print(f"{'N':>2} {'transitions':>11} {'generator/s':>12} {'bare/s':>10} {'ratio':>6}")
    for n in study["objects"]:
        stream = {"policy": "scripted", "episodes": args.episodes, "max_steps": 100, "seed": 0}
        cfg = generation(study, n, [stream])
        env = Tabletop(n, cfg["env"], cfg["env"]["layout"])
        _, table = generator_pass(env, cfg)  # warm-up, and the controls to replay
        controls = recorded_controls(table, env)
        gen = min(generator_pass(env, cfg)[0] for _ in range(args.repeats))
        bare = min(bare_pass(env, cfg, controls) for _ in range(args.repeats))
        rows = table.num_rows
        print(f"{n:>2} {rows:>11} {rows / gen:>12.0f} {rows / bare:>10.0f} {bare / gen:>6.2f}")


if __name__ == "__main__":
    main()
