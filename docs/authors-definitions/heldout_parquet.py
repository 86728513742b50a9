"""Write the released generator's held-out stream (one environment seeded 100 for all 250
scripted episodes, layouts in its order of draws, cap 100 steps) as one of our held-out
transition files, so the `rollout` verb can score our checkpoints on the authors' episodes.
Usage: python heldout_parquet.py N OUT.parquet"""

import sys

import numpy as np

from swm import config as C
from swm.data import generate, transitions
from swm.io import write_parquet
from swm.plan import authors

n, out = int(sys.argv[1]), sys.argv[2]
study = C.load_study()
cfg = {
    "env": C.env_for(study, n),
    "policies": study["policies"],
    "labels": study["labels"],
    "fingerprint_decimals": study["split"]["fingerprint_decimals"],
}
env = authors.AuthorsTabletop(n, cfg["env"], cfg["env"]["layout"])
stream = np.random.default_rng(100)
generate.rng = lambda *args: stream  # every layout draw continues the one stream, as the released env does
episodes = [
    generate.run_episode(env, e, {"seed": 100, "policy": "scripted", "max_steps": 100}, cfg) for e in range(250)
]
table = generate.to_table(episodes, n)
write_parquet(out, table, transitions.KIND, {"verb": "heldout_parquet.py", "n": n, "stream": "released, seed 100"})
print(f"wrote {out}: {generate.summary(table)}")
