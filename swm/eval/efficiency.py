"""Capacity of a checkpoint (docs/definitions.md#metrics): parameters and forward FLOPs at batch 1 of
``predict``. Latency, which differs run to run, is ``swm.eval.latency`` with files of its
own, so these counts stay byte-reproducible.
"""

from __future__ import annotations

import torch
from torch import nn

from swm.eval.common import measuring

METRIC = {
    "kind": "efficiency",
    "help": "parameters and forward FLOPs at batch 1 of a checkpoint",
    "fields": ["model", "n", "seed", "params", "flops"],
    "data": "split",
    "config": {"subset": "evaluation.subset"},
    "job": "evaluate",
}

__all__ = ["CONTRACT", "count_flops"]


def count_flops(model, state, action) -> int:
    """Forward FLOPs of ``predict``: 2 x the multiply-accumulates of every linear layer it
    runs (docs/definitions.md#metrics). Hooks on the layers count them; the tests check that the count equals
    ``torch.utils.flop_counter``'s, which is not used here because its first use imports
    torch._dynamo, a cost paid at every process's start."""
    total = 0

    def count(layer, inputs, output) -> None:
        nonlocal total
        total += 2 * inputs[0].numel() * layer.out_features  # rows x in x out, twice

    hooks = [m.register_forward_hook(count) for m in model.modules() if isinstance(m, nn.Linear)]
    try:
        with torch.no_grad():
            model.predict(state, action)
    finally:
        for hook in hooks:
            hook.remove()
    return total


def efficiency(ev, cfg: dict) -> dict:
    first = ev.data[:1]
    return {
        "params": sum(p.numel() for p in ev.model.parameters()),
        "flops": count_flops(ev.model, first.state, first.action),
    }


def summary(metrics: dict) -> str:
    return f"{metrics['params']} parameters, {metrics['flops']} FLOPs at batch 1"


CONTRACT = measuring(efficiency, summary)
