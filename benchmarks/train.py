"""Training throughput of the sparse and dense models against a bare loop.

Ours: `swm.train.fit` on real hard transitions (shuffled batches, per-epoch validation,
best-checkpoint copies). Bare: the same model's forward/backward/Adam step on random
tensors of the same batch shapes, nothing else. Both run the same number of optimiser
steps on one thread in the same process; the ratio ours/bare throughput is printed.

    python benchmarks/train.py [--episodes 250] [--repeats 3]
"""

from __future__ import annotations

import argparse
import time

import torch

from swm.batch import Batch
from swm.config import generation, load_study, model_spec
from swm.data import transitions
from swm.data.generate import generate
from swm.models import build_model
from swm.train import fit, model_options


def real_data(study: dict, n: int, episodes: int) -> Batch:
    stream = {"policy": "scripted", "episodes": episodes, "max_steps": 100, "seed": 0}
    table = generate(n, generation(study, n, [stream]))
    table = table.filter(table.column("hard"))
    return Batch.from_arrays(transitions.Arrays.from_table(table, n))


def random_like(data: Batch) -> Batch:
    g = torch.Generator().manual_seed(0)
    noise = {k: torch.randn(getattr(data, k).shape, generator=g) for k in ("state", "action", "next_poses", "delta")}
    changed = torch.rand(data.changed.shape, generator=g) < data.changed.float().mean()
    return Batch(**noise, changed=changed, hard=data.hard, episode=data.episode, step=data.step)


def new_model(study: dict, name: str, n: int, train: Batch):
    spec = model_spec(study, name)
    model = build_model(spec["kind"], n, model_options(spec, study["labels"], n, None))
    model.prepare(train)
    return model, spec["epochs"]


def bare_loop(model, data: Batch, steps: int, cfg: dict) -> float:
    optimiser = torch.optim.Adam(model.parameters(), lr=cfg["lr"])
    noise = torch.Generator().manual_seed(1)
    batch = data[: cfg["batch_size"]]
    start = time.perf_counter()
    for _ in range(steps):
        loss = model.loss(batch, noise)
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=250)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(1)
    study = load_study()
    cfg = study["training"]
    print(f"{'model':<8}{'N':>3}{'rows':>7}{'steps':>7}{'ours/s':>10}{'bare/s':>10}{'ratio':>7}")
    for n in study["objects"]:
        data = real_data(study, n, args.episodes)
        rows = len(data)
        val = data[: rows // 8]
        noise = random_like(data)
        for name in ("sparse", "dense"):
            model, epochs = new_model(study, name, n, data)
            steps = epochs * -(-rows // cfg["batch_size"])
            ours = min(_timed(fit, model, data, val, epochs, cfg, 0, n) for _ in range(args.repeats))
            bare = min(bare_loop(new_model(study, name, n, data)[0], noise, steps, cfg) for _ in range(args.repeats))
            samples = epochs * rows
            print(
                f"{name:<8}{n:>3}{rows:>7}{steps:>7}{samples / ours:>10.0f}{samples / bare:>10.0f}{bare / ours:>7.2f}"
            )


def _timed(fn, *args) -> float:
    start = time.perf_counter()
    fn(*args)
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
