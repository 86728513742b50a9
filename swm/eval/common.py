"""What every evaluation verb shares: loading a checkpoint with its split, and the output."""

from __future__ import annotations

from dataclasses import dataclass

import torch

from swm.data import transitions
from swm.io import write_json
from swm.models import checkpoint
from swm.models.base import WorldModel
from swm.provenance import provenance
from swm.train import tensors


@dataclass
class Evaluation:
    model: WorldModel
    facts: dict
    data: dict[str, torch.Tensor]
    rows: int


def load(checkpoint_path: str, data_path: str) -> Evaluation:
    torch.set_num_threads(1)
    model, facts = checkpoint.load(checkpoint_path)
    arrays = transitions.load(data_path, hard_only=True)
    return Evaluation(model, facts, tensors(arrays), len(arrays.state))


def add_io_arguments(parser) -> None:
    parser.add_argument("--checkpoint", required=True, help="model checkpoint from `train`")
    parser.add_argument("--data", required=True, help="split Parquet file (its hard subset is used)")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--config", required=True, help="JSON config slice of this evaluation")
    parser.add_argument("--out", required=True, help="metric JSON to write")


def write(kind: str, args, cfg: dict, ev: Evaluation, metrics: dict) -> None:
    """The metric file of ``kind``; the verb that writes it has the same name."""
    prov = provenance(kind, {k: v for k, v in vars(args).items() if k != "config"}, cfg, [args.checkpoint, args.data])
    header = {"kind": kind, "model": ev.facts["name"], "model_config": ev.facts["model_config"], "n": ev.model.n,
              "seed": args.seed}
    write_json(args.out, {**header, **metrics, "provenance": prov})
    print(f"wrote {args.out}")
