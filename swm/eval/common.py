"""What every checkpoint evaluation shares: its arguments, loading the checkpoint with the
chosen subset of a split, and writing the metric file named after the verb; ``measuring``
makes the contract (``swm.verb``) of a kind that measures one checkpoint on one data file."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch

from swm.batch import Batch
from swm.errors import ArtifactError
from swm.io import write_json
from swm.models import checkpoint
from swm.models.base import WorldModel
from swm.verb import Argument, Contract


@dataclass
class Evaluation:
    model: WorldModel
    facts: dict
    data: Batch
    data_path: str


def arguments(data_files: str | None = None) -> tuple[Argument, ...]:
    """The arguments of every evaluation; ``data_files`` (a help text) makes --data take several."""
    if data_files is None:
        data = Argument("--data", required=True, help="split Parquet file (config `subset` chooses its transitions)")
    else:
        data = Argument("--data", required=True, nargs="+", help=data_files)
    return (
        Argument("--checkpoint", required=True, help="model checkpoint from `train`"),
        data,
        Argument("--seed", type=int, required=True),
        Argument("--config", required=True, help="JSON config slice of this evaluation, with `subset`"),
        Argument("--out", required=True, help="metric JSON to write"),
    )


def measuring(measure: Callable[[Evaluation, dict], dict], summary: Callable[[dict], str]) -> Contract:
    """The contract of a metric kind that measures one checkpoint on one data file: ``run``
    with ``measure``, then ``summary`` of the metrics as its log's line."""

    def main(job) -> None:
        print(summary(run(job, measure)))

    return Contract(arguments(), main)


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
