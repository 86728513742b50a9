"""Capacity of a checkpoint (SPEC §7): parameters and forward FLOPs at batch 1, counted by
PyTorch's flop counter on ``predict``. Latency, which differs run to run, is
``swm.eval.latency`` with files of its own, so these counts stay byte-reproducible.
"""

from __future__ import annotations

import torch
from torch.utils.flop_counter import FlopCounterMode

from swm.eval.common import add_arguments, run

__all__ = ["add_arguments", "count_flops", "main"]


def count_flops(model, state, action) -> int:
    with torch.no_grad(), FlopCounterMode(display=False) as counter:
        model.predict(state, action)
    return int(counter.get_total_flops())


def efficiency(ev, cfg: dict) -> dict:
    first = ev.data[:1]
    return {"params": sum(p.numel() for p in ev.model.parameters()),
            "flops": count_flops(ev.model, first.state, first.action)}


def main(job) -> None:
    metrics = run(job, efficiency)
    print(f"{metrics['params']} parameters, {metrics['flops']} FLOPs at batch 1")
