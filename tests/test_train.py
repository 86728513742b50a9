import hashlib
import json
import math

import numpy as np
import pytest
import torch

from conftest import ROOT, swm_cli
from swm.batch import Batch
from swm.config import contact_geometry, generation, model_spec
from swm.data.generate import generate
from swm.data.split import assign_episodes, split_table
from swm.data import transitions
from swm.io import column, write_parquet
from swm.models import checkpoint


@pytest.fixture(scope="module")
def splits(study, tmp_path_factory):
    stream = {"policy": "scripted", "episodes": 30, "max_steps": 100, "seed": 11}
    table = generate(3, generation(study, 3, [stream]))
    parts = split_table(table, assign_episodes(column(table, "episode"), [0.8, 0.1, 0.1], 11, 3))
    root = tmp_path_factory.mktemp("splits")
    for name, part in parts.items():
        write_parquet(root / f"{name}.parquet", part, transitions.KIND, {"verb": "test"})
    return root


def train_config(study, spec):
    """The --config of `swm train` for ``spec``: the architecture it is sized against (None
    unless it names a match) and, for a contact-feature model, the env's geometry."""
    match = model_spec(study, spec["match"]) if "match" in spec else None
    cfg = {"model": spec, "match": match, "training": study["training"], "subset": "hard", "labels": study["labels"]}
    if spec.get("mode") == "contact":
        cfg["geometry"] = contact_geometry(study)
    return cfg


def train_args(cfg, name, out, curve, seed=0):
    """`swm train` words: model ``name`` at N=3 on the splits' train and val files."""
    return [
        "train",
        "--n",
        "3",
        "--seed",
        str(seed),
        "--name",
        name,
        "--config",
        json.dumps(cfg),
        "--train",
        "train.parquet",
        "--val",
        "val.parquet",
        "--out",
        str(out),
        "--curve",
        str(curve),
    ]


def train(study, root, name, out_dir, seed=0, spec=None):
    out, curve = out_dir / f"{name}.pt", out_dir / f"{name}.json"
    swm_cli(root, *train_args(train_config(study, spec or model_spec(study, name)), name, out, curve, seed))
    return out, json.loads(curve.read_text())


def test_training_twice_gives_identical_checkpoint_bytes(study, splits):
    digests = []
    for _ in range(2):
        out, _ = train(study, splits, "sparse", splits)
        digests.append(hashlib.sha256(out.read_bytes()).hexdigest())
    assert digests[0] == digests[1]
    other, _ = train(study, splits, "sparse", splits, seed=1)
    assert hashlib.sha256(other.read_bytes()).hexdigest() != digests[0]


def test_checkpoint_keeps_the_best_validation_epoch(study, splits):
    out, curve = train(study, splits, "dense", splits)
    losses = [e["val_loss"] for e in curve["epochs"]]
    assert len(losses) == study["models"]["dense"]["epochs"]
    assert curve["best_epoch"] == 1 + losses.index(min(losses))
    model, facts = checkpoint.load(out)
    assert facts["best_epoch"] == curve["best_epoch"] and facts["name"] == "dense"
    assert facts["model_config"]["hidden"] == 256
    val = Batch.load(splits / "val.parquet", "hard")
    with torch.no_grad():
        loss = model.loss(val)
    assert loss.item() == pytest.approx(min(losses), rel=1e-5)


def test_noop_checkpoint_has_no_training(study, splits):
    out, curve = train(study, splits, "noop", splits)
    assert curve["epochs"] == [] and checkpoint.load(out)[0].trainable is False


def test_corrupt_checkpoint_fails_naming_the_file(tmp_path):
    bad = tmp_path / "model.pt"
    bad.write_bytes(b"not a checkpoint")
    from swm.io import ArtifactError

    with pytest.raises(ArtifactError, match=f"{bad}: not a readable checkpoint"):
        checkpoint.load(bad)


def test_a_contact_feature_model_trains_with_the_env_geometry(study, splits):
    spec = {**model_spec(study, "sparse"), "mode": "contact", "lambda_s": 0.05, "epochs": 2}
    out, curve = train(study, splits, "sparse_contact", splits, spec=spec)
    model, facts = checkpoint.load(out)
    assert facts["model_config"]["mode"] == "contact" and len(curve["epochs"]) == 2
    assert {k: facts["model_config"][k] for k in ("step", "limit", "contact_offset")} == {
        "step": 0.04,
        "limit": 0.26,
        "contact_offset": 0.045,
    }
    assert sum(p.numel() for p in model.parameters()) == 2 * (19 * 128 + 128) + (128 + 1) + (128 * 3 + 3)


def test_invocations_in_one_process_write_what_each_writes_alone(study, splits, tmp_path):
    """`python -m swm train ARGS :: train ARGS` (how a (model, N) job trains every seed)
    gives each checkpoint the bytes of a process of its own."""
    runs = []
    for name, seed in (("sparse", 0), ("sparse", 1), ("dense", 0)):
        cfg = train_config(study, model_spec(study, name))
        runs.append(train_args(cfg, name, tmp_path / f"{name}{seed}.pt", tmp_path / f"{name}{seed}.json", seed))
    swm_cli(splits, *[word for run in runs for word in (*run, "::")][:-1])
    together = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    for run in runs:
        swm_cli(splits, *run)
    assert len(together) == 6 and together == {p.name: p.read_bytes() for p in tmp_path.iterdir()}


def test_a_bad_invocation_anywhere_stops_the_process_before_any_work(splits, tmp_path):
    done = swm_cli(splits, "train", "--help", check=False)
    assert done.returncode == 0
    done = swm_cli(splits, "guard", "train.parquet", "val.parquet", "test.parquet", "::", "frobnicate", check=False)
    assert done.returncode == 2 and "after '::' comes a verb, not frobnicate" in done.stderr
    done = swm_cli(
        splits, "guard", "train.parquet", "val.parquet", "test.parquet", "::", "guard", "--bogus", check=False
    )
    assert done.returncode == 2 and "guard passed" not in done.stdout  # arguments are checked before any run


def test_sample_efficiency_subsets_are_whole_seeded_nested_episodes(splits):
    from swm.train import train_episodes

    ids = set(column(transitions.read(splits / "train.parquet"), "episode").tolist())
    ten, quarter, half = (train_episodes(str(splits / "train.parquet"), f, 0, 3) for f in (0.1, 0.25, 0.5))
    assert set(ten) < set(quarter) < set(half) < ids  # nested, and never the whole split
    assert (len(ten), len(quarter)) == (math.ceil(0.1 * len(ids)), math.ceil(0.25 * len(ids)))
    assert train_episodes(str(splits / "train.parquet"), 0.25, 1, 3) != quarter  # another seed, another subset


def test_a_sample_efficiency_model_trains_on_its_episodes_only(study, splits):
    from swm import provenance
    from swm.config import fraction_names
    from swm.train import train_episodes

    assert all(f < 1 for _, f in fraction_names(study).values())  # the 100% point is the model itself
    cfg = train_config(study, model_spec(study, "sparse_frac0.25"))
    done = swm_cli(splits, *train_args(cfg, "sparse_frac0.25", "frac.pt", "frac.json"))
    kept = train_episodes(str(splits / "train.parquet"), 0.25, 0, 3)
    assert provenance.read(splits / "frac.pt")["train_episodes"] == kept
    table = transitions.read(splits / "train.parquet")
    hard = column(table, "hard") & np.isin(column(table, "episode"), kept)
    assert f"sparse_frac0.25 N=3 seed=0: {int(hard.sum())} train / " in done.stderr
    assert 0 < hard.sum() < column(table, "hard").sum()


def test_the_optimiser_steps_as_torch_adam_does_without_importing_the_compiler(study, splits):
    import subprocess
    import sys

    from swm.models import build_model
    from swm.train import Adam, model_options

    batch = Batch.load(splits / "train.parquet", "hard")[torch.arange(64)]
    spec = model_spec(study, "sparse")
    params = []
    for make in (lambda p: torch.optim.Adam(p, lr=1e-3), lambda p: Adam(p, lr=1e-3)):
        torch.manual_seed(0)
        model = build_model("sparse", 3, model_options(spec, study["labels"], 3, None))
        model.prepare(batch)
        optimiser, noise = make(model.parameters()), torch.Generator().manual_seed(1)
        for _ in range(5):
            optimiser.zero_grad()
            model.loss(batch, noise).backward()
            optimiser.step()
        params.append([p.detach().clone() for p in model.parameters()])
    assert all(torch.equal(a, b) for a, b in zip(*params)) and len(params[0]) > 2
    # torch.optim.Optimizer's step would have imported torch._dynamo (1.2-1.6 s a job)
    script = """
import sys, torch
from swm.train import Adam
p = torch.nn.Parameter(torch.ones(3))
o = Adam([p], lr=0.1)
(p * p).sum().backward(); o.step(); o.zero_grad()
assert p.grad is None and float(p[0]) < 1
assert "torch._dynamo" not in sys.modules, "torch._dynamo imported"
"""
    subprocess.run([sys.executable, "-c", script], check=True, cwd=ROOT)
