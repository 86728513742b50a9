"""What every checkpoint evaluation shares: its arguments, loading the checkpoint with the
chosen subset of a split, and writing the metric file named after the verb."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch

from swm.batch import Batch
from swm.errors import ArtifactError
from swm.io import write_json
from swm.models import checkpoint
from swm.models.base import WorldModel


@dataclass
class Evaluation:
    model: WorldModel
    facts: dict
    data: Batch
    data_path: str


def add_arguments(parser, data_files: str | None = None) -> None:
    """The arguments of every evaluation; ``data_files`` (a help text) makes --data take several."""
    parser.add_argument("--checkpoint", required=True, help="model checkpoint from `train`")
    if data_files is None:
        parser.add_argument(
            "--data", required=True, help="split Parquet file (config `subset` chooses its transitions)"
        )
    else:
        parser.add_argument("--data", required=True, nargs="+", help=data_files)
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--config", required=True, help="JSON config slice of this evaluation, with `subset`")
    parser.add_argument("--out", required=True, help="metric JSON to write")


def open_checkpoint(path: str) -> tuple[WorldModel, dict]:
    """A checkpoint's model in eval mode and its facts, on the one thread evaluations use."""
    torch.set_num_threads(1)
    return checkpoint.load(path)


def load(checkpoint_path: str, data_path: str, subset: str) -> Evaluation:
    """The checkpoint and ``subset`` of a data file it can run on (its object count)."""
    model, facts = open_checkpoint(checkpoint_path)
    data = Batch.load(data_path, subset)
    if not model.takes(data.n):
        raise ArtifactError(
            f"{data_path}: has N={data.n} objects, but {checkpoint_path} is a {model.kind} model "
            f"for N={model.n} only; give it data of N={model.n}"
        )
    return Evaluation(model, facts, data, data_path)


def run(job, measure: Callable[[Evaluation, dict], dict]) -> dict:
    """Evaluate the job's checkpoint with ``measure`` and write the metric file of kind ``job.verb``."""
    args, cfg = job.args, job.config
    ev = load(args.checkpoint, args.data, cfg["subset"])
    metrics = measure(ev, cfg)
    write(job, ev.model, ev.facts, metrics, inputs=[args.checkpoint, args.data])
    return metrics


def write(job, model: WorldModel, facts: dict, metrics: dict, inputs: list[str]) -> None:
    """The metric file of kind ``job.verb``: who was measured, the metrics, the provenance."""
    header = {
        "kind": job.verb,
        "model": facts["name"],
        "model_config": facts["model_config"],
        "n": model.n,
        "seed": job.args.seed,
    }
    write_json(job.args.out, {**header, **metrics, "provenance": job.provenance(inputs=inputs)})
    print(f"wrote {job.args.out}")
