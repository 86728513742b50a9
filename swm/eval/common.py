"""What every checkpoint evaluation shares: its arguments, loading the checkpoint with the
chosen subset of a split, and writing the metric file named after the verb."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch

from swm.batch import Batch
from swm.io import write_json
from swm.models import checkpoint
from swm.models.base import WorldModel


@dataclass
class Evaluation:
    model: WorldModel
    facts: dict
    data: Batch
    data_path: str


def add_arguments(parser) -> None:
    parser.add_argument("--checkpoint", required=True, help="model checkpoint from `train`")
    parser.add_argument("--data", required=True, help="split Parquet file (config `subset` chooses its transitions)")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--config", required=True, help="JSON config slice of this evaluation, with `subset`")
    parser.add_argument("--out", required=True, help="metric JSON to write")


def load(checkpoint_path: str, data_path: str, subset: str) -> Evaluation:
    torch.set_num_threads(1)
    model, facts = checkpoint.load(checkpoint_path)
    return Evaluation(model, facts, Batch.load(data_path, subset), data_path)


def run(job, measure: Callable[[Evaluation, dict], dict]) -> dict:
    """Evaluate the job's checkpoint with ``measure`` and write the metric file of kind ``job.verb``."""
    args, cfg = job.args, job.config
    ev = load(args.checkpoint, args.data, cfg["subset"])
    metrics = measure(ev, cfg)
    header = {"kind": job.verb, "model": ev.facts["name"], "model_config": ev.facts["model_config"],
              "n": ev.model.n, "seed": args.seed}
    write_json(args.out, {**header, **metrics, "provenance": job.provenance(inputs=[args.checkpoint, args.data])})
    print(f"wrote {args.out}")
    return metrics
