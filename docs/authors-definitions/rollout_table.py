"""H20 rollout L2 (overall / mover) of each model and seed on two held-out sets: ours (a built
tree's results/metrics/rollout) and the released generator's stream (DIR/rollout_M_NN_seedS.json
written by `python -m swm rollout` on heldout_parquet.py's files).
Usage: python rollout_table.py BUILD_DIR DIR"""

import json
import sys
from pathlib import Path

import numpy as np

build, theirs = Path(sys.argv[1]), Path(sys.argv[2])
for n in (3, 5, 8):
    for model in ("noop", "sparse", "dense"):
        cells = []
        for name, path in (
            ("ours", lambda s, model=model, n=n: build / f"results/metrics/rollout/{model}/N{n}/seed{s}.json"),
            ("released stream", lambda s, model=model, n=n: theirs / f"rollout_{model}_N{n}_seed{s}.json"),
        ):
            found = [json.load(open(path(s))) for s in (0, 1, 2) if path(s).exists()]
            overall = [r["l2"]["overall"][-1] for r in found]
            mover = [r["l2"]["mover"][-1] for r in found]
            cells.append(
                f"{name}: {' / '.join(f'{v:.3f}' for v in overall)} (mean {np.mean(overall):.3f}), "
                f"mover mean {np.mean(mover):.3f}"
            )
        print(f"N={n} {model:6s} " + "; ".join(cells))
