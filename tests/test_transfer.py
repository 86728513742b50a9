"""Cross-count transfer: a checkpoint on every object count's test split."""

import pytest

from conftest import evaluated
from swm.config import generation
from swm.data import transitions
from swm.data.generate import generate
from swm.io import write_parquet
from swm.models import build_model
from swm.models.checkpoint import save

EPS = {"eps_xy": 1e-3, "eps_yaw": 1e-2}
CFG = {"split": "test", "subset": "hard", "upright_tilt_deg": 10}


@pytest.fixture(scope="module")
def counts(study, tmp_path_factory):
    """Test-like data at N=3 and N=5, and untrained dense and invariant-sparse checkpoints built for N=3."""
    root = tmp_path_factory.mktemp("transfer")
    for n in (3, 5):
        stream = {"policy": "scripted", "episodes": 6, "max_steps": 40, "seed": 3}
        table = generate(n, generation(study, n, [stream]))
        write_parquet(root / f"N{n}.parquet", table, transitions.KIND, {"verb": "test"})
    models = {
        "dense": build_model("dense", 3, EPS),
        "invariant": build_model("sparse", 3, {"lambda_s": 0.2, "mode": "invariant"}),
    }
    for name, model in models.items():
        save(root / f"{name}.pt", model.eval(), {"verb": "test"}, name=name, best_epoch=0)
    return root


def run(root, verb, model, *data):
    return evaluated(root, verb, f"{model}.pt", data, CFG, f"{verb}_{model}.json")


def test_own_count_is_the_one_step_evaluation_bit_for_bit(counts):
    for model in ("dense", "invariant"):
        got = run(counts, "transfer", model, "N5.parquet", "N3.parquet")
        own = run(counts, "onestep", model, "N3.parquet")
        assert [t["n"] for t in got["targets"]] == [3, 5]
        assert got["targets"][0]["detection"] == own["detection"] and got["targets"][0]["l2"] == own["l2"]


def test_a_count_bound_model_records_why_it_cannot_run_off_count(counts):
    dense = run(counts, "transfer", "dense", "N3.parquet", "N5.parquet")["targets"][1]
    assert dense["n"] == 5 and "detection" not in dense and "l2" not in dense
    assert dense["cannot_run"] == "dense model built for N=3 takes only N=3 states"
    invariant = run(counts, "transfer", "invariant", "N3.parquet", "N5.parquet")["targets"][1]
    assert invariant["n"] == 5 and 0.0 <= invariant["detection"]["f1"] <= 1.0 and "cannot_run" not in invariant
