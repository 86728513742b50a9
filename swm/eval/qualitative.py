"""Predicted next poses of several models on a few test scenes, for the displacement figure.

Scenes are the hard test transitions with the largest true single-object displacement,
one per episode.
"""

from __future__ import annotations

import numpy as np
import torch

from swm.data import transitions
from swm.io import write_json
from swm.models import checkpoint
from swm.provenance import provenance
from swm.train import tensors


def choose_scenes(arrays: transitions.Arrays, count: int) -> list[int]:
    moved = np.linalg.norm(arrays.delta[..., :2], axis=-1).max(axis=-1)
    chosen, episodes = [], set()
    for row in np.argsort(-moved, kind="stable"):
        if arrays.episode[row] not in episodes:
            chosen.append(int(row))
            episodes.add(arrays.episode[row])
        if len(chosen) == count:
            break
    return chosen


def add_arguments(parser) -> None:
    parser.add_argument("--data", required=True, help="split Parquet file (its hard subset is used)")
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--config", required=True, help="JSON: split, scenes")
    parser.add_argument("--out", required=True, help="scene JSON to write")
    parser.add_argument("checkpoints", nargs="+", metavar="NAME=PATH", help="model checkpoints to show")


def main(args, cfg: dict) -> None:
    torch.set_num_threads(1)
    arrays = transitions.load(args.data, hard_only=True)
    rows = choose_scenes(arrays, cfg["scenes"])
    d = tensors(arrays)
    state, action = d["state"][rows], d["action"][rows]
    n = arrays.n
    scenes = [
        {
            "episode": int(arrays.episode[r]),
            "step": int(arrays.step[r]),
            "pusher": arrays.state[r, :2].tolist(),
            "goal": arrays.state[r, -2:].tolist(),
            "action": arrays.action[r].tolist(),
            "current": arrays.state[r, 2 : 2 + 3 * n].reshape(n, 3).tolist(),
            "truth": arrays.next_poses[r].tolist(),
            "changed": arrays.changed[r].tolist(),
            "predictions": {},
            "gates": {},
        }
        for r in rows
    ]
    paths = dict(item.split("=", 1) for item in args.checkpoints)
    for name, path in paths.items():
        model, facts = checkpoint.load(path)
        with torch.no_grad():
            pred, mask = model.predict(state, action)
        for scene, p, m in zip(scenes, pred.tolist(), mask.tolist()):
            scene["predictions"][name] = p
            if hasattr(model, "gate_logits"):
                scene["gates"][name] = m
    prov = provenance("qualitative", {k: v for k, v in vars(args).items() if k != "config"}, cfg,
                      [args.data, *paths.values()])
    write_json(args.out, {"kind": "qualitative", "n": n, "seed": args.seed, "split": cfg["split"], "scenes": scenes,
                          "provenance": prov})
    print(f"wrote {args.out}: scenes from episodes {[s['episode'] for s in scenes]}")
