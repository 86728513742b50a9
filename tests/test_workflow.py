"""The smoke DAG end to end in a scratch copy: outputs, reruns, determinism."""

import hashlib
import json
import re
from contextlib import contextmanager

import pyarrow.parquet as pq

from conftest import SMOKE, snakemake

DATA_OUTPUTS = [
    "data/N3/seed0/episodes.parquet",
    "data/N3/seed0/train.parquet",
    "data/N3/seed0/val.parquet",
    "data/N3/seed0/test.parquet",
    "data/N3/seed0/split.json",
    "data/heldout/N3/episodes.parquet",
    "data/planning/train.parquet",
    "data/planning/split.json",
]


def planned_jobs(project, *targets) -> dict[str, int]:
    """Job counts per rule of a dry run (empty when there is nothing to do)."""
    out = snakemake(project, *SMOKE, "-n", *targets).stdout
    table = out.split("Job stats:")[1].split("Reasons:")[0] if "Job stats:" in out else ""
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M) if m[1] != "total"}


@contextmanager
def edited(path, suffix="\n# an edit\n"):
    original = path.read_text()
    path.write_text(original + suffix)
    try:
        yield
    finally:
        path.write_text(original)


def digests(project, paths):
    return {p: hashlib.sha256((project / p).read_bytes()).hexdigest() for p in paths}


def test_smoke_dag_builds_data_with_provenance(smoke_project):
    for path in DATA_OUTPUTS:
        assert (smoke_project / path).stat().st_size > 0, path
    meta = json.loads((smoke_project / "data/N3/seed0/split.json").read_text())
    assert meta["guard"] == "passed"
    assert sum(s["episodes"] for s in meta["splits"].values()) == 12
    assert all(s["hard_transitions"] <= s["transitions"] for s in meta["splits"].values())
    prov = json.loads(pq.read_schema(smoke_project / "data/N3/seed0/train.parquet").metadata[b"swm.provenance"])
    assert prov["verb"] == "split" and "data/N3/seed0/episodes.parquet" in prov["inputs"]
    assert "swm/data/split.py" in prov["code"] and "swm/sim/env.py" in prov["code"]
    assert {"numpy", "mujoco", "pyarrow"} <= set(prov["versions"])
    log = (smoke_project / "logs/generate/N3_seed0.log").read_text()
    assert "12/12" in log and "success rate" in log


def test_complete_run_has_nothing_to_do(smoke_project):
    assert planned_jobs(smoke_project) == {}


def test_touching_a_source_file_reruns_nothing(smoke_project):
    (smoke_project / "swm/sim/policies.py").touch()
    (smoke_project / "swm/data/generate.py").touch()
    assert planned_jobs(smoke_project) == {}


def test_editing_the_scripted_policy_reruns_the_data_jobs(smoke_project):
    with edited(smoke_project / "swm/sim/policies.py"):
        jobs = planned_jobs(smoke_project)
    for rule in ("generate_prediction", "generate_heldout", "generate_planning", "split_prediction"):
        assert jobs.get(rule) == 1, jobs
    assert planned_jobs(smoke_project) == {}  # reverted: checksums match again


def test_editing_a_module_no_data_job_imports_reruns_nothing(smoke_project):
    with edited(smoke_project / "swm/models/dense.py"):
        assert planned_jobs(smoke_project, "all_data") == {}


def test_editing_the_split_module_reruns_splits_only(smoke_project):
    with edited(smoke_project / "swm/data/split.py"):
        jobs = planned_jobs(smoke_project, "all_data")
    assert jobs.get("split_prediction") == 1 and jobs.get("split_planning") == 1
    assert not any(rule.startswith("generate") for rule in jobs), jobs


def test_regenerating_and_resplitting_gives_identical_bytes(smoke_project):
    before = digests(smoke_project, DATA_OUTPUTS)
    snakemake(smoke_project, *SMOKE, "--forcerun", "generate_prediction", "generate_heldout", "generate_planning")
    assert digests(smoke_project, DATA_OUTPUTS) == before
