"""Cross-count transfer (docs/definitions.md#metrics): one checkpoint's one-step metrics on the test split of
every object count. A model that cannot take another count (dense: its input is as wide as
the state) gets the reason recorded in place of numbers, never a crash."""

from __future__ import annotations

from swm.batch import Batch
from swm.eval.common import Evaluation, arguments, open_checkpoint, write
from swm.eval.onestep import onestep
from swm.verb import Contract

METRIC = {
    "kind": "transfer",
    "help": "one-step metrics of a checkpoint on the test split of every object count",
    "fields": ["model", "n", "seed", "split", "subset", "targets"],
    "data": "every_count",
    "config": {
        "split": "evaluation.split",
        "subset": "evaluation.subset",
        "upright_tilt_deg": "evaluation.upright_tilt_deg",
    },
    "job": "evaluate",
}


ARGUMENTS = arguments(data_files="split Parquet files, one per object count to run on")


def on(model, facts: dict, path: str, cfg: dict) -> dict:
    """The metrics of ``model`` on one data file, or why it cannot run there."""
    data = Batch.load(path, cfg["subset"])
    if not model.takes(data.n):
        return {
            "n": data.n,
            "data": path,
            "cannot_run": f"{model.kind} model built for N={model.n} takes only N={model.n} states",
        }
    return {"n": data.n, "data": path, **onestep(Evaluation(model, facts, data, path), cfg)}


def main(job) -> None:
    args, cfg = job.args, job.config
    model, facts = open_checkpoint(args.checkpoint)
    targets = sorted((on(model, facts, path, cfg) for path in args.data), key=lambda t: t["n"])
    metrics = {"split": cfg["split"], "subset": cfg["subset"], "targets": targets}
    write(job, model, facts, metrics, inputs=[args.checkpoint, *args.data])
    print(
        "F1 by N: "
        + ", ".join(f"{t['n']}: {t['detection']['f1']:.3f}" if "detection" in t else f"{t['n']}: --" for t in targets)
    )


CONTRACT = Contract(ARGUMENTS, main)
