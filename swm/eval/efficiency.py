"""Capacity of a checkpoint (SPEC §7): parameters and forward FLOPs at batch 1, counted by
PyTorch's flop counter on ``predict``. Latency, which differs run to run, is
``swm.eval.latency`` with files of its own, so these counts stay byte-reproducible.
"""

from __future__ import annotations

import torch
from torch.utils.flop_counter import FlopCounterMode

from swm.eval.common import add_io_arguments, load, write


def count_flops(model, state, action) -> int:
    with torch.no_grad(), FlopCounterMode(display=False) as counter:
        model.predict(state, action)
    return int(counter.get_total_flops())


def add_arguments(parser) -> None:
    add_io_arguments(parser)


def main(args, cfg: dict) -> None:
    ev = load(args.checkpoint, args.data)
    state, action = ev.data["state"][:1], ev.data["action"][:1]
    metrics = {"params": sum(p.numel() for p in ev.model.parameters()), "flops": count_flops(ev.model, state, action)}
    write("efficiency", args, cfg, ev, metrics)
    print(f"{metrics['params']} parameters, {metrics['flops']} FLOPs at batch 1")
