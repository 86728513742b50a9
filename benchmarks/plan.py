"""Time per replanning step of the CEM planners against the bare work they wrap.

(a) The oracle's step against MuJoCo's batched rollout of the same physics with no planner
    around it: `iterations` calls of samples x (horizon x substeps) steps with fixed controls.
(b) Each learned planner's step (planning.models: sparse contact, dense), three ways:
    - before: the imagination as it was, `predict` then `advance` per imagined step
      (`PredictLoop` below, kept here as the baseline);
    - alone: today's `LearnedPlanner.act`, one episode;
    - lockstep k: `act_together` over k episodes (different layouts) divided by k, the time
      an episode is charged in a `plan` job that plays k episodes side by side;
    against the arithmetic floor: the FLOPs of iterations x horizon `predict` calls on a
    batch of `samples` (every linear layer's, as swm.eval.efficiency counts them) at this
    machine's fp32 GEMM rate, measured in the same run on a 1024 x 1024 matmul.
Each is measured in the same run, for 1 and 2 threads, best of `--repeats`; the ratios are
before / step and step / floor. Models are freshly initialised: their time does not depend
on weights. `--clock cpu` times the process's CPU time instead of wall time (steadier on a
loaded machine; with 2 threads it counts both).

    python benchmarks/plan.py [--repeats 3] [--threads 1 2] [--lockstep 1 2 3 4 5 8] [--clock wall]
"""

from __future__ import annotations

import argparse
import functools
import sys
import time
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from swm.config import contact_geometry, env_for, load_study  # noqa: E402
from swm.eval.efficiency import count_flops  # noqa: E402
from swm.models import build_model  # noqa: E402
from swm.plan.learned import LearnedPlanner, act_together  # noqa: E402
from swm.plan.oracle import OraclePlanner  # noqa: E402
from swm.seeding import rng  # noqa: E402
from swm.sim.env import Tabletop  # noqa: E402
from swm.state import advance  # noqa: E402
from swm.train import model_options  # noqa: E402


CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}


def best_of(repeats: int, clock, work) -> float:
    times = []
    for _ in range(repeats):
        start = clock()
        work()
        times.append(clock() - start)
    return min(times)


GEMM = 1024


def gemm_rate(threads: int, timed) -> float:
    """FLOP/s of a GEMM x GEMM fp32 matmul on ``threads`` threads (``timed``: best_of's time)."""
    torch.set_num_threads(threads)
    a, b = torch.randn(GEMM, GEMM), torch.randn(GEMM, GEMM)
    a @ b  # warm up
    return 2 * GEMM**3 / timed(lambda: a @ b)


def scene(study: dict, episode: int = 0) -> Tabletop:
    n = study["data"]["planning"]["n"]
    env = env_for(study, n)
    table = Tabletop(n, env, env["layout"])
    table.reset(rng(study["planning"]["layout_seed"] + episode, n, "planning-layout"))
    return table


def oracle(study: dict, cfg: dict, threads: int, timed) -> tuple[float, float]:
    env, cem = scene(study), cfg["planning"]["cem"]
    cfg = {**cfg, "planning": {**cfg["planning"], "oracle_threads": threads}}
    planner = OraclePlanner(env, cfg, rng(0, env.n, "benchmark"))
    physics = np.repeat(planner.oracle.physics()[None], cem["samples"], axis=0)
    steps = cem["horizon"] * env.cfg["substeps"]
    control = np.repeat(env.data.ctrl[None, None], cem["samples"], axis=0).repeat(steps, axis=1)

    def bare():
        for _ in range(cem["iterations"]):
            planner.oracle.runner.rollout(env.model, planner.oracle.datas, physics, control)

    try:
        return timed(planner.act), timed(bare)
    finally:
        planner.close()


class PredictLoop:
    """The learned imagination before the planning fast path: `predict`, then `advance`, per step."""

    def __init__(self, model, step: float, limit: float):
        self.model, self.step, self.limit = model, step, limit

    def imagine(self, starts: np.ndarray, actions: np.ndarray) -> np.ndarray:
        population, horizon, _ = actions.shape
        current = torch.as_tensor(starts, dtype=torch.float32).expand(population, -1)
        acts = torch.as_tensor(actions, dtype=torch.float32)
        out = []
        with torch.no_grad():
            for h in range(horizon):
                poses, _ = self.model.predict(current, acts[:, h])
                current = advance(current, acts[:, h], poses, step=self.step, limit=self.limit)
                out.append(current)
        return torch.stack(out, dim=1).double().numpy()


def learned(study: dict, cfg: dict, name: str, threads: int, timed, lockstep: list[int]) -> tuple[dict, int]:
    """({"before", "alone", k: seconds per episode's step}, the FLOPs of one step)."""
    torch.set_num_threads(threads)
    cem = cfg["planning"]["cem"]
    envs = [scene(study, i) for i in range(max(lockstep))]
    spec = study["planning"]["models"][name]
    options = model_options(spec, study["labels"], envs[0].n, None, contact_geometry(study))
    model = build_model(spec["kind"], envs[0].n, options).eval()
    planners = [LearnedPlanner(env, model, cfg, rng(i, env.n, "benchmark")) for i, env in enumerate(envs)]
    before = LearnedPlanner(envs[0], model, cfg, rng(0, envs[0].n, "benchmark"))
    before.imagination = PredictLoop(model, envs[0].cfg["action_scale"], envs[0].limit)
    times = {"before": timed(before.act), "alone": timed(planners[0].act)}
    for k in lockstep:
        times[k] = timed(functools.partial(act_together, planners[:k])) / k
    states = torch.as_tensor(envs[0].state(), dtype=torch.float32).expand(cem["samples"], -1)
    flops = cem["iterations"] * cem["horizon"] * count_flops(model, states, torch.zeros(cem["samples"], 2))
    return times, flops


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--lockstep", type=int, nargs="+", default=[1, 2, 3, 4, 5, 8], help="episodes side by side")
    parser.add_argument("--clock", choices=CLOCKS, default="wall", help="wall time, or the process's CPU time")
    args = parser.parse_args()
    timed = functools.partial(best_of, args.repeats, CLOCKS[args.clock])
    study = load_study()
    cfg = {"planning": {k: study["planning"][k] for k in ("cem", "cost")}, "condition": {}}  # our warm start
    for threads in args.threads:
        rate = gemm_rate(threads, timed)
        print(f"fp32 GEMM {GEMM}x{GEMM} on {threads} thread(s): {rate / 1e9:.0f} GFLOP/s")
        step, bare = oracle(study, cfg, threads, timed)
        print(
            f"oracle, {threads} thread(s): step {step:.4f} s, batched MuJoCo rollout {bare:.4f} s, {step / bare:.2f}x"
        )
        for name in study["planning"]["models"]:
            times, flops = learned(study, cfg, name, threads, timed, args.lockstep)
            floor = flops / rate
            print(
                f"{name}, {threads} thread(s), seconds per episode's step (floor {floor:.4f} s: "
                f"{flops / 1e6:.0f} MFLOP at {rate / 1e9:.0f} GFLOP/s)"
            )
            print(f"  {'':<12}{'step s':>10}{'before/':>9}{'/floor':>8}")
            for way, seconds in times.items():
                label = way if isinstance(way, str) else f"lockstep {way}"
                print(f"  {label:<12}{seconds:>10.4f}{times['before'] / seconds:>8.2f}x{seconds / floor:>7.1f}x")


if __name__ == "__main__":
    main()
