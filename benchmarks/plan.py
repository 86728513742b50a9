"""Time per replanning step of the CEM planners against the bare work they wrap.

(a) The oracle's step against MuJoCo's batched rollout of the same physics with no planner
    around it: `iterations` calls of samples x (horizon x substeps) steps with fixed controls.
(b) The sparse (contact) and dense planners' step against the bare batched forward passes
    the planner needs: iterations x horizon calls of `predict` on a batch of `samples`,
    and against the arithmetic floor of those passes: their FLOPs (every linear layer's,
    as swm.eval.efficiency counts them) at this machine's fp32 GEMM rate, measured in the
    same run on a 1024 x 1024 matmul.
Each is measured in the same run, for 1 and 2 threads, best of `--repeats`; the ratios are
planner / bare and planner / floor. Models are freshly initialised: their time does not
depend on weights.

    python benchmarks/plan.py [--repeats 3] [--threads 1 2]
"""

from __future__ import annotations

import argparse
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
from swm.plan.learned import LearnedPlanner  # noqa: E402
from swm.plan.oracle import OraclePlanner  # noqa: E402
from swm.seeding import rng  # noqa: E402
from swm.sim.env import Tabletop  # noqa: E402
from swm.train import model_options  # noqa: E402


def best_of(repeats: int, work) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return min(times)


GEMM = 1024


def gemm_rate(threads: int, repeats: int) -> float:
    """FLOP/s of a GEMM x GEMM fp32 matmul on ``threads`` threads (best of ``repeats``)."""
    torch.set_num_threads(threads)
    a, b = torch.randn(GEMM, GEMM), torch.randn(GEMM, GEMM)
    a @ b  # warm up
    return 2 * GEMM**3 / best_of(repeats, lambda: a @ b)


def scene(study: dict) -> Tabletop:
    n = study["data"]["planning"]["n"]
    env = env_for(study, n)
    table = Tabletop(n, env, env["layout"])
    table.reset(rng(study["planning"]["layout_seed"], n, "planning-layout"))
    return table


def oracle(study: dict, cfg: dict, threads: int, repeats: int) -> tuple[float, float]:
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
        return best_of(repeats, planner.act), best_of(repeats, bare)
    finally:
        planner.close()


def learned(study: dict, cfg: dict, name: str, threads: int, repeats: int, rate: float) -> tuple[float, float, float]:
    torch.set_num_threads(threads)
    env, cem = scene(study), cfg["planning"]["cem"]
    spec = study["planning"]["models"][name]
    options = model_options(spec, study["labels"], env.n, None, contact_geometry(study))
    model = build_model(spec["kind"], env.n, options).eval()
    planner = LearnedPlanner(env, model, cfg, rng(0, env.n, "benchmark"))
    states = torch.as_tensor(env.state(), dtype=torch.float32).expand(cem["samples"], -1)
    actions = torch.zeros(cem["samples"], 2)

    def bare():
        with torch.no_grad():
            for _ in range(cem["iterations"] * cem["horizon"]):
                model.predict(states, actions)

    floor = cem["iterations"] * cem["horizon"] * count_flops(model, states, actions) / rate
    return best_of(repeats, planner.act), best_of(repeats, bare), floor


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    args = parser.parse_args()
    study = load_study()
    cfg = {"planning": {k: study["planning"][k] for k in ("cem", "cost")}, "condition": {}}  # our warm start
    print(f"{'planner':<16}{'threads':>8}{'step s':>10}{'bare s':>10}{'floor s':>10}{'/bare':>8}{'/floor':>8}  bare = ")
    for threads in args.threads:
        rate = gemm_rate(threads, args.repeats)
        print(f"fp32 GEMM {GEMM}x{GEMM} on {threads} thread(s): {rate / 1e9:.0f} GFLOP/s")
        step, bare = oracle(study, cfg, threads, args.repeats)
        print(
            f"{'oracle':<16}{threads:>8}{step:>10.4f}{bare:>10.4f}{'':>10}{step / bare:>7.2f}x{'':>8}  batched MuJoCo rollout"
        )
        for name in study["planning"]["models"]:
            step, bare, floor = learned(study, cfg, name, threads, args.repeats, rate)
            print(
                f"{name:<16}{threads:>8}{step:>10.4f}{bare:>10.4f}{floor:>10.4f}{step / bare:>7.2f}x{step / floor:>7.1f}x"
                "  batched forward passes"
            )


if __name__ == "__main__":
    main()
