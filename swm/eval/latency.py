"""Batch-1, single-thread CPU latency of a checkpoint's ``predict``, feature construction
included (SPEC §7): a measurement of this machine, so it differs run to run.
"""

from __future__ import annotations

import time

import torch

from swm.eval.common import add_io_arguments, load, write


def latency_ms(model, state, action, warmup: int, calls: int) -> dict[str, float]:
    times = []
    with torch.no_grad():
        for i in range(warmup + calls):
            start = time.perf_counter_ns()
            model.predict(state, action)
            if i >= warmup:
                times.append((time.perf_counter_ns() - start) / 1e6)
    times.sort()
    return {"median": times[len(times) // 2], "mean": sum(times) / len(times)}


def add_arguments(parser) -> None:
    add_io_arguments(parser)


def main(args, cfg: dict) -> None:
    ev = load(args.checkpoint, args.data)
    torch.set_num_threads(cfg["threads"])
    state, action = ev.data["state"][:1], ev.data["action"][:1]
    metrics = {"latency_ms": latency_ms(ev.model, state, action, cfg["warmup"], cfg["calls"]), **cfg}
    write("latency", args, cfg, ev, metrics)
    print(f"latency {metrics['latency_ms']['median']:.4f} ms median over {cfg['calls']} calls")
