"""Capacity and cost of a checkpoint (SPEC §7): parameters and forward FLOPs at batch 1
(PyTorch's flop counter), and, as a separate verb, batch-1 single-thread CPU latency of
``predict`` (feature construction included).

Latency is a measurement of this machine that differs run to run, so it has a file of
its own: everything that reads only parameters and FLOPs stays byte-reproducible.
"""

from __future__ import annotations

import time

import torch
from torch.utils.flop_counter import FlopCounterMode

from swm.eval.common import add_io_arguments, load, write


def count_flops(model, state, action) -> int:
    with torch.no_grad(), FlopCounterMode(display=False) as counter:
        model.predict(state, action)
    return int(counter.get_total_flops())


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
    state, action = ev.data["state"][:1], ev.data["action"][:1]
    metrics = {"params": sum(p.numel() for p in ev.model.parameters()), "flops": count_flops(ev.model, state, action)}
    write("efficiency", args, cfg, ev, metrics)
    print(f"{metrics['params']} parameters, {metrics['flops']} FLOPs at batch 1")


def main_latency(args, cfg: dict) -> None:
    ev = load(args.checkpoint, args.data)
    torch.set_num_threads(cfg["threads"])
    state, action = ev.data["state"][:1], ev.data["action"][:1]
    metrics = {"latency_ms": latency_ms(ev.model, state, action, cfg["warmup"], cfg["calls"]), **cfg}
    write("latency", args, cfg, ev, metrics)
    print(f"latency {metrics['latency_ms']['median']:.4f} ms median over {cfg['calls']} calls")
