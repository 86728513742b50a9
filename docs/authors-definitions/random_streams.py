"""Random's success probability on each set of 20 planning layouts (ours 1000+i; the
released code's 1000+i, on which the paper's Table IV ran, and 5000+i, its regenerated
run): every layout played with K uniform action streams default_rng(k), k < K, 60 steps
(the authors' own episode i pairs layout i with stream i).  Needs scipy for the interval.
Usage: python random_streams.py [K=40]"""

import sys
import numpy as np
from swm import config as C
from swm.plan import authors
from swm.seeding import rng
from swm.sim.env import Tabletop
from swm.sim.policies import random_action
from scipy import stats

K = int(sys.argv[1]) if len(sys.argv) > 1 else 40
study = C.load_study()
env_cfg = C.env_for(study, 3)
sets = {
    "ours 1000+i": (Tabletop, lambda L: rng(L, 3, "planning-layout"), 1000),
    "authors 1000+i": (authors.AuthorsTabletop, authors.layout_rng, 1000),
    "authors 5000+i": (authors.AuthorsTabletop, authors.layout_rng, 5000),
}
for name, (cls, lay, base) in sets.items():
    env = cls(3, env_cfg, env_cfg["layout"])
    wins = np.zeros((20, K), bool)
    initial = []
    for i in range(20):
        for k in range(K):
            env.reset(lay(base + i))
            if k == 0:
                initial.append(float(np.linalg.norm(env.box_xy(0) - env.goal)))
            a = np.random.default_rng(k)
            wins[i, k] = any(env.step(random_action(a)) for _ in range(60))  # any() stops at the first success
    p = wins.mean()
    lo, hi = stats.binomtest(int(wins.sum()), wins.size).proportion_ci()
    print(
        f"{name}: {wins.sum()}/{wins.size} = {p:.4f} (95% CI {lo:.4f}-{hi:.4f}); layouts ever solved "
        f"{int(wins.any(1).sum())}/20; initial box0-goal distance mean {np.mean(initial):.3f} "
        f"median {np.median(initial):.3f} min {np.min(initial):.3f} max {np.max(initial):.3f}"
    )
