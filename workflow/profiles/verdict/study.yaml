# Overrides of config.yaml for the verdict-grade study: twenty seeds (data, training, evaluation and
# the learned planning models). Why twenty, and what they decided (2026-12-23, 070e76f, MuJoCo 4.0.1):
# of the ten-seed build's 20 undecided claims, 17 are limited by the paper's precision, which no seed
# count of ours narrows; C73 would need about 193 seeds, C77 sits on its margin's edge, and C33 was
# decided at p = 0.057 and lost to the correction. Twenty seeds aimed at C33, and left it undecided
# (about 39 seeds would decide it). They decided the other claims as ten seeds did (no verdict moved;
# C01's three parts together give p = 0.083 and stay undecided). Its cost: benchmarks/README.md.
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
