"""The no-op's error at H20 on our held-out episodes under six candidate sets of "movers".

The paper's mover-only L2^ch rollout column has no code in the released repository, so its
definition is unknown; the no-op's error needs no model, which makes it a probe of the
definition and of the data. Pooled: mean over (start, object) slots in the set; per start:
mean over starts of the mean over that start's slots in the set.

Usage: python noop_masks.py BUILD_DIR   (a built tree: BUILD_DIR/data/heldout/N*/episodes.parquet)
"""

import sys

import numpy as np
import pyarrow.parquet as pq

H = 20


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def column(table, name):
    return np.stack(table[name].to_numpy(zero_copy_only=False))


for n in (3, 5, 8):
    table = pq.read_table(f"{sys.argv[1]}/data/heldout/N{n}/episodes.parquet")
    episode = np.asarray(table["episode"])
    poses = column(table, "state")[:, 2 : 2 + 3 * n].reshape(-1, n, 3)
    next_poses = column(table, "next_state")[:, 2 : 2 + 3 * n].reshape(-1, n, 3)
    changed = column(table, "changed")
    pooled = {k: [] for k in ("overall", "mover", "last_changed", "any_changed", "first_changed", "moved2cm")}
    per_start = {k: [] for k in pooled}
    for e in np.unique(episode):
        rows = np.flatnonzero(episode == e)
        for t0 in range(len(rows) - H + 1):
            d = next_poses[rows[t0 + H - 1]] - poses[rows[t0]]
            d[:, 2] = wrap(d[:, 2])
            err, xy = np.sqrt((d**2).sum(1)), np.hypot(d[:, 0], d[:, 1])
            masks = {
                "overall": np.ones(n, bool),
                "mover": (xy > 1e-3) | (np.abs(d[:, 2]) > 1e-2),  # ours: moved from the start by t+H
                "last_changed": changed[rows[t0 + H - 1]],  # changed in the step into t+H (one-step m*)
                "any_changed": changed[rows[t0 : t0 + H]].any(0),  # changed in some step of the window
                "first_changed": changed[rows[t0]],  # changed in the first step
                "moved2cm": xy > 0.02,  # moved more than the hard-subset threshold
            }
            for k, m in masks.items():
                pooled[k].append(err[m])
                if m.any():
                    per_start[k].append(err[m].mean())
    print(f"N={n}: {len(per_start['overall'])} starts reach H{H}")
    for k in pooled:
        slots = np.concatenate(pooled[k])
        print(f"  {k:14s} pooled {slots.mean():.3f} ({len(slots)} slots)  per start {np.mean(per_start[k]):.3f}")
