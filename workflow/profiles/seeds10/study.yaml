# Overrides of config.yaml for the ten-seed study: data, training and the learned planning
# models and random at seeds 0-9 (the oracle runs once; scripted and the released code's
# streams do not depend on a training seed: swm/plan/perseed.py).
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
