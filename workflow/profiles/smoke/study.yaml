# Overrides of config.yaml for the smoke DAG: one N, one seed, a handful of episodes.
objects: [3]
seeds: [0]
data:
  prediction: {episodes: 12, max_steps: 100}
  heldout: {episodes: 3, max_steps: 60, seed: 100}
  planning:
    n: 3
    scripted: {episodes: 6, max_steps: 40, seed: 200}
    random: {episodes: 6, max_steps: 30, seed: 201}
    split_seed: 0
