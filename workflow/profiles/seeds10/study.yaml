# Overrides of config.yaml for the ten-seed study: data, training and the learned planning
# models at seeds 0-9 (the oracle and the policies do not depend on a training seed).
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
