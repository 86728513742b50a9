"""The binomial and Fisher numbers docs/authors-definitions.md quotes, from the planning metric
files of a built tree (needs scipy).  Usage: python binomial.py BUILD_DIR [PAPER_BUILD_DIR]

BUILD_DIR holds this branch's planning records (the conditions of planning.beside, and random
with its initial distances); PAPER_BUILD_DIR (default BUILD_DIR) holds sparse_contact. The
paper's counts are App. G's 0.25 / 0.15 / 0.30 of 20 (14/60) and the released code's
regenerated run on layouts 5000 + i (0.30 / 0.15 / 0.30: 15/60).
"""

import json
import sys

import numpy as np
from scipy import stats

build = sys.argv[1]
ours_build = sys.argv[2] if len(sys.argv) > 2 else build


def wins(root, condition, seeds):
    records = [json.load(open(f"{root}/results/metrics/planning/{condition}/N3/seed{s}.json")) for s in seeds]
    return sum(int(np.sum(r["per_episode"]["success"])) for r in records), 20 * len(records), records


PAPER, RERUN = 14, 15  # of 60
ours, n, _ = wins(ours_build, "sparse_contact", (0, 1, 2))
theirs_layouts, _, _ = wins(build, "sparse_contact_authors", (0, 1, 2))
warm, _, _ = wins(build, "sparse_contact_warm_best", (0, 1, 2))
random_ours, _, rec_ours = wins(build, "random", (0,))
random_theirs, _, rec_theirs = wins(build, "random_authors", (0,))


def fisher(a, b, n_a=60, n_b=60):
    return stats.fisher_exact([[a, n_a - a], [b, n_b - b]]).pvalue


print(f"random: ours {random_ours}/20, authors' streams {random_theirs}/20")
for p in (0.15, 0.0125, 0.0187):
    zero, three = stats.binom.pmf(0, 20, p), stats.binom.sf(2, 20, p)
    print(f"  p={p}: P(0/20) = {zero:.4f}, P(>=3/20) = {three:.4f}")
print(f"sparse-contact: ours {ours}/{n}, on the authors' layouts {theirs_layouts}/60, warm start best {warm}/60")
print(
    f"  Fisher: ours vs paper {fisher(ours, PAPER):.3f}; "
    f"authors' layouts vs paper {fisher(theirs_layouts, PAPER):.3f}; "
    f"ours vs authors' layouts {fisher(ours, theirs_layouts):.3f}; ours vs warm best {fisher(ours, warm):.3f}; "
    f"ours vs every authors' run {fisher(ours, PAPER + RERUN, 60, 120):.3f}"
)
print(f"  binomial sd of one seed's 20 episodes at p={ours / n:.2f}: {np.sqrt(ours / n * (1 - ours / n) / 20):.3f}")
near_ours = np.array(rec_ours[0]["per_episode"]["initial_distance"])
near_theirs = np.array(rec_theirs[0]["per_episode"]["initial_distance"])
print(
    f"initial box0-goal distance: ours mean {near_ours.mean():.3f}, {int((near_ours < 0.25).sum())}/20 < 0.25 m; "
    f"authors' {near_theirs.mean():.3f}, {int((near_theirs < 0.25).sum())}/20; "
    f"Mann-Whitney p = {stats.mannwhitneyu(near_ours, near_theirs).pvalue:.3f}"
)
for condition, root, distances in (
    ("sparse_contact", ours_build, near_ours),
    ("sparse_contact_authors", build, near_theirs),
    ("sparse_contact_warm_best", build, near_ours),
):
    per_layout = np.sum([wins(root, condition, (s,))[2][0]["per_episode"]["success"] for s in (0, 1, 2)], axis=0)
    near = distances < np.median(distances)
    print(
        f"  {condition}: success on the nearer half {per_layout[near].sum() / (3 * near.sum()):.2f}, "
        f"farther half {per_layout[~near].sum() / (3 * (~near).sum()):.2f}"
    )
