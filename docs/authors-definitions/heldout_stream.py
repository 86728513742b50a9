"""The released code's held-out stream (one environment seeded 100 for all 250 scripted
episodes, layouts drawn in its order, cap 100 steps, ending on success) replayed in our
environment, and the no-op's error at H20 on it (overall; movers as ours; boxes changed in
the step into t+H).  Usage: python heldout_stream.py 3 5 8"""

import os
import sys

import numpy as np
from swm import config as C
from swm.plan import authors
from swm.sim.policies import scripted_action

H = 20
SEED = int(os.environ.get("HELDOUT_SEED", 100))  # the released held-out seed; 0-2 are its training data seeds


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


study = C.load_study()


def noop(episodes, n):
    res = {"overall": [], "mover": [], "changed_last": []}
    movers = 0
    starts = 0
    for P in episodes:  # P: [T+1, n, 3]
        T = len(P) - 1
        step = P[1:] - P[:-1]
        step[..., 2] = wrap(step[..., 2])
        ch = (np.hypot(step[..., 0], step[..., 1]) > 1e-3) | (np.abs(step[..., 2]) > 1e-2)
        for t0 in range(T - H + 1):
            d = P[t0 + H] - P[t0]
            d[:, 2] = wrap(d[:, 2])
            e = np.sqrt((d**2).sum(1))
            m = (np.hypot(d[:, 0], d[:, 1]) > 1e-3) | (np.abs(d[:, 2]) > 1e-2)
            res["overall"].append(e)
            res["mover"].append(e[m])
            res["changed_last"].append(e[ch[t0 + H - 1]])
            movers += m.sum()
            starts += 1
    return {k: float(np.concatenate(v).mean()) for k, v in res.items()}, starts, movers / starts


for n in map(int, sys.argv[1:]):
    env_cfg = C.env_for(study, n)
    env = authors.AuthorsTabletop(n, env_cfg, env_cfg["layout"])
    stream = np.random.default_rng(SEED)
    eps, succ, lengths = [], 0, []
    for _episode in range(250):
        env.reset(stream)
        P = [env.state()[2 : 2 + 3 * n].reshape(n, 3)]
        for _step in range(100):
            ok = env.step(scripted_action(env.pusher_xy(), env.box_xy(0), env.goal, study["policies"]["scripted"]))
            P.append(env.state()[2 : 2 + 3 * n].reshape(n, 3))
            if ok:
                succ += 1
                break
        eps.append(np.array(P))
        lengths.append(len(P) - 1)
    m, starts, mps = noop(eps, n)
    print(
        f"N={n} authors' held-out stream: success {succ}/250, mean length {np.mean(lengths):.1f}, "
        f"starts {starts}, movers/start {mps:.2f}, no-op H20: " + ", ".join(f"{k} {v:.3f}" for k, v in m.items())
    )
