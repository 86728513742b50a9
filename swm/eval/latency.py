"""Batch-1, single-thread CPU latency of a checkpoint's ``predict``, feature construction
included (docs/definitions.md#metrics): a measurement of this machine, so it differs run to run.
"""

from __future__ import annotations

import time

import torch

from swm.eval.common import measuring

METRIC = {
    "kind": "latency",
    "help": "batch-1, single-thread CPU latency of a checkpoint",
    "fields": ["model", "n", "seed", "latency_ms", "threads", "warmup", "calls"],
    "data": "split",
    "config": {
        "warmup": "evaluation.latency.warmup",
        "calls": "evaluation.latency.calls",
        "threads": "evaluation.latency.threads",
        "subset": "evaluation.subset",
    },
    "timed": True,
    "job": "evaluate",
}

__all__ = ["CONTRACT", "latency_ms"]
SETTINGS = ("warmup", "calls", "threads")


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


def latency(ev, cfg: dict) -> dict:
    torch.set_num_threads(cfg["threads"])
    first = ev.data[:1]
    return {
        "latency_ms": latency_ms(ev.model, first.state, first.action, cfg["warmup"], cfg["calls"]),
        **{k: cfg[k] for k in SETTINGS},
    }


def summary(metrics: dict) -> str:
    return f"latency {metrics['latency_ms']['median']:.4f} ms median over {metrics['calls']} calls"


CONTRACT = measuring(latency, summary)
