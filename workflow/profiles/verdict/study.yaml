# Overrides of config.yaml for the verdict-grade study: twenty seeds (data, training, evaluation and
# the learned planning models), each learned planning condition's 20 episodes per seed, so 400 of
# them pooled. Claims the paper's own noise leaves open ("limited by the paper's precision") stay
# open at any seed count; more planning episodes of ours cannot narrow the paper's 20 either.
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
