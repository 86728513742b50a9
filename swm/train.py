"""Train one model on one (N, seed) (docs/definitions.md#training): Adam, shuffled in-memory batches, keep the
checkpoint with the best validation loss, and save the per-epoch curve beside it.

Deterministic: initialisation and shuffling draw from (seed, N, role) streams, torch runs
deterministic algorithms on a fixed number of threads.
"""

from __future__ import annotations

import copy
import math
import sys
import time

import numpy as np
import torch
from torch.optim.adam import adam

from swm.batch import Batch
from swm.data import transitions
from swm.errors import ArtifactError, PipelineError
from swm.io import write_json
from swm.models import BUDGET, build_model, family, load_module, model_from_config
from swm.models.checkpoint import save
from swm.seeding import rng, torch_seed
from swm.verb import Argument, Contract

NON_OPTIONS = ("kind", "epochs", "match", "fraction")


def model_options(spec: dict, labels: dict, n: int, match_spec: dict | None, geometry: dict | None = None) -> dict:
    """Constructor options of a model from its config entry, the change thresholds if its
    family takes them (FAMILY ``thresholds``), the parameter count of the model it is matched
    to, and, for contact features, the env geometry they need."""
    options = {k: v for k, v in spec.items() if k not in NON_OPTIONS}
    if family(spec["kind"])["thresholds"]:
        options.update(eps_xy=labels["eps_xy"], eps_yaw=labels["eps_yaw"])
    if spec.get("mode") == "contact":
        options.update(geometry)
    if match_spec is not None:
        budget = load_module(BUDGET)  # only matched models depend on it
        options.update(match_params=budget.parameter_budget(match_spec, n))
        options.pop("hidden", None)
    return options


def train_episodes(path: str, fraction: float, seed: int, n: int) -> list[int]:
    """A seeded random ``fraction`` of the episodes of a train split (at least one). Every
    fraction takes the front of one permutation, so smaller subsets nest in larger ones."""
    ids = np.unique(transitions.load(path, "all").episode)
    order = rng(seed, n, "sample-efficiency").permutation(ids)
    return sorted(int(e) for e in order[: max(1, math.ceil(fraction * len(ids)))])


def deterministic(threads: int) -> None:
    """A fixed thread count and deterministic kernels (a rerun writes the same bytes, docs/architecture.md). The flag is set
    directly: ``torch.use_deterministic_algorithms`` first imports ``torch._inductor`` to
    copy it into the compiler's config, a cost paid at every job's start, and nothing here is compiled."""
    torch.set_num_threads(threads)
    torch._C._set_deterministic_algorithms(True)


class Adam:
    """``torch.optim.Adam`` at its defaults, step for step (its arithmetic is torch's functional
    ``adam``, with the state the class keeps), without ``torch.optim.Optimizer``, whose step
    and zero_grad import ``torch._dynamo`` first, a cost paid at every training job's start."""

    def __init__(self, params, lr: float):
        self.params, self.lr, self.state = list(params), lr, {}

    def zero_grad(self) -> None:
        for p in self.params:
            p.grad = None

    @torch.no_grad()
    def step(self) -> None:
        params = [p for p in self.params if p.grad is not None]
        for p in params:  # created at a parameter's first gradient, as torch.optim.Adam does
            if p not in self.state:
                self.state[p] = (torch.tensor(0.0), torch.zeros_like(p), torch.zeros_like(p))
        steps, exp_avgs, exp_avg_sqs = ([self.state[p][i] for p in params] for i in range(3))
        adam(
            params,
            [p.grad for p in params],
            exp_avgs,
            exp_avg_sqs,
            [],
            steps,
            amsgrad=False,
            has_complex=False,
            beta1=0.9,
            beta2=0.999,
            lr=self.lr,
            weight_decay=0.0,
            eps=1e-8,
            maximize=False,
        )


def fit(model, train: Batch, val: Batch, epochs: int, cfg: dict, seed: int, n: int) -> tuple[dict, list[dict], int]:
    """Train; return the best-validation state_dict, the per-epoch curve and the best epoch."""
    optimiser = Adam(model.parameters(), lr=cfg["lr"])
    order = torch.Generator().manual_seed(torch_seed(seed, n, "shuffle"))
    noise = torch.Generator().manual_seed(torch_seed(seed, n, "gate-noise"))
    rows, size = len(train), cfg["batch_size"]
    best, best_state, best_epoch, curve = math.inf, None, 0, []
    for epoch in range(1, epochs + 1):
        start = time.perf_counter()
        model.train()
        total = 0.0
        perm = torch.randperm(rows, generator=order)
        for i in range(0, rows, size):
            idx = perm[i : i + size]
            loss = model.loss(train[idx], noise)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            total += loss.item() * len(idx)
        model.eval()
        with torch.no_grad():
            val_loss = model.loss(val, noise).item()
        curve.append({"epoch": epoch, "train_loss": total / rows, "val_loss": val_loss})
        if val_loss < best:
            best, best_state, best_epoch = val_loss, copy.deepcopy(model.state_dict()), epoch
        print(
            f"epoch {epoch}/{epochs}: train {total / rows:.5f} val {val_loss:.5f}"
            f"{' *' if best_epoch == epoch else ''} ({time.perf_counter() - start:.2f}s)",
            file=sys.stderr,
        )
    return best_state, curve, best_epoch


ARGUMENTS = (
    Argument("--n", type=int, required=True),
    Argument("--seed", type=int, required=True, help="initialisation and shuffling seed"),
    Argument("--name", required=True, help="model name in config (recorded in the outputs)"),
    Argument("--config", required=True, help="JSON: model, match (or null), training, subset, labels[, geometry]"),
    Argument("--train", required=True, help="train split Parquet"),
    Argument("--val", required=True, help="validation split Parquet"),
    Argument("--out", required=True, help="checkpoint to write"),
    Argument("--curve", required=True, help="per-epoch loss curve JSON to write"),
)


def main(job) -> None:
    args, cfg = job.args, job.config
    subset = cfg["subset"]  # of both splits: hard for prediction data, all for the planning data
    train, val = Batch.load(args.train, subset), Batch.load(args.val, subset)  # checked for every model
    for path, data in ((args.train, train), (args.val, val)):
        if data.n != args.n:
            raise ArtifactError(f"{path}: has N={data.n} objects, but --n is {args.n}; give it N={args.n} data")
    deterministic(cfg["training"]["threads"])
    spec = cfg["model"]
    options = model_options(spec, cfg["labels"], args.n, cfg.get("match"), cfg.get("geometry"))
    with torch.random.fork_rng():
        torch.manual_seed(torch_seed(args.seed, args.n, "init"))
        model = build_model(spec["kind"], args.n, options)
        model_from_config(model.config)  # what loading its checkpoint does: fails now, not after training
    prov = job.provenance(inputs=[args.train, args.val])
    curve, best_epoch = [], 0
    if model.trainable:
        if "fraction" in spec:  # the sample-efficiency series: whole episodes, recorded in provenance
            prov["train_episodes"] = train_episodes(args.train, spec["fraction"], args.seed, args.n)
            train = train[torch.isin(train.episode, torch.tensor(prov["train_episodes"], dtype=train.episode.dtype))]
            if len(train) == 0:
                raise PipelineError(
                    f"{args.train}: the {spec['fraction']:g} share of its episodes has no {subset} "
                    "transition to train on; raise sample_efficiency.fractions or the episode count"
                )
        model.prepare(train)
        print(
            f"{args.name} N={args.n} seed={args.seed}: {len(train)} train / {len(val)} val {subset} transitions, "
            f"{sum(p.numel() for p in model.parameters())} parameters",
            file=sys.stderr,
        )
        best_state, curve, best_epoch = fit(model, train, val, spec["epochs"], cfg["training"], args.seed, args.n)
        model.load_state_dict(best_state)
    save(args.out, model, prov, name=args.name, best_epoch=best_epoch)
    write_json(
        args.curve,
        {
            "kind": "curve",
            "model": args.name,
            "n": args.n,
            "seed": args.seed,
            "best_epoch": best_epoch,
            "epochs": curve,
            "provenance": prov,
        },
    )
    print(f"wrote {args.out} (best epoch {best_epoch}) and {args.curve}")


CONTRACT = Contract(ARGUMENTS, main)
