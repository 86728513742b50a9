"""Predicted next poses of several models on a few test scenes, for the displacement figure.

Scenes are the transitions (of the configured subset) with the largest true single-object
displacement, one per episode.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from swm import batch
from swm.batch import Batch
from swm.data import transitions
from swm.eval.common import open_checkpoint
from swm.io import write_json
from swm.state import XY, Layout, norm
from swm.verb import Argument, Contract

METRIC = {
    "kind": "qualitative",
    "help": "predicted displacements of models on chosen test scenes",
    "fields": ["n", "seed", "split", "scenes"],
    "data": "split",
    "config": {"split": "evaluation.split", "subset": "evaluation.subset", "scenes": "evaluation.qualitative.scenes"},
    "job": "evaluate_qualitative",  # one job per (N, seed) shows several models (evaluate.smk)
}


def choose_scenes(arrays: transitions.Arrays, count: int) -> list[int]:
    moved = norm(arrays.delta[..., :XY]).max(axis=-1)
    chosen, episodes = [], set()
    for row in np.argsort(-moved, kind="stable"):
        if arrays.episode[row] not in episodes:
            chosen.append(int(row))
            episodes.add(arrays.episode[row])
        if len(chosen) == count:
            break
    return chosen


def named_path(text: str) -> str:
    name, sep, path = text.partition("=")
    if not (name and sep and path):
        raise argparse.ArgumentTypeError(
            f"{text!r} is not NAME=PATH (e.g. sparse=results/models/sparse/N3/seed0/model.pt)"
        )
    return text


ARGUMENTS = (
    Argument("--data", required=True, help="split Parquet file (config `subset` chooses its transitions)"),
    Argument("--seed", type=int, required=True),
    Argument("--config", required=True, help="JSON: split, subset, scenes"),
    Argument("--out", required=True, help="scene JSON to write"),
    Argument("checkpoints", nargs="+", metavar="NAME=PATH", type=named_path, help="model checkpoints to show"),
)


def main(job) -> None:
    args, cfg = job.args, job.config
    arrays = batch.arrays(args.data, cfg["subset"])
    rows = choose_scenes(arrays, cfg["scenes"])
    chosen = Batch.from_arrays(arrays)[rows]
    pusher, current, _, goal = Layout(arrays.n).split(arrays.state[rows])
    scenes = [
        {
            "episode": int(arrays.episode[r]),
            "step": int(arrays.step[r]),
            "pusher": pusher[i].tolist(),
            "goal": goal[i].tolist(),
            "action": arrays.action[r].tolist(),
            "current": current[i].tolist(),
            "truth": arrays.next_poses[r].tolist(),
            "changed": arrays.changed[r].tolist(),
            "predictions": {},
            "gates": {},
        }
        for i, r in enumerate(rows)
    ]
    paths = dict(item.split("=", 1) for item in args.checkpoints)
    for name, path in paths.items():
        model, _ = open_checkpoint(path)
        with torch.no_grad():
            pred, mask = model.predict(chosen.state, chosen.action)
        for scene, p, m in zip(scenes, pred.tolist(), mask.tolist()):
            scene["predictions"][name] = p
            if model.gated:
                scene["gates"][name] = m
    prov = job.provenance(inputs=[args.data, *paths.values()])
    write_json(
        args.out,
        {
            "kind": "qualitative",
            "n": arrays.n,
            "seed": args.seed,
            "split": cfg["split"],
            "scenes": scenes,
            "provenance": prov,
        },
    )
    print(f"wrote {args.out}: scenes from episodes {[s['episode'] for s in scenes]}")


CONTRACT = Contract(ARGUMENTS, main)
