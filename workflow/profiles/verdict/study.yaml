# Overrides of config.yaml for the verdict-grade study: twenty seeds (data, training, evaluation and
# the learned planning models). What the ten-seed build left undecided (2026-12-23, 928dd3e): 17 of
# its 20 undecided claims are limited by the paper's precision, which no seed count of ours narrows;
# C73 would need about 193 seeds; C77 sits on its margin's edge (a gap of exactly 0 at N=5); C33 was
# decided at p = 0.057 over its parts and lost to the correction. Twenty seeds aim at C33 alone.
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
