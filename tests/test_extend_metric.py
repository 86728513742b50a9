"""A new metric kind is its module in swm/eval/ (and its test): added to a copy of the finished
smoke build, it plans exactly its own jobs, one per checkpoint the study evaluates, and no
evaluation that was; its verb, its config slice's schema and its readers come with it."""

import json
import re
import shutil

import pytest

from conftest import SMOKE, python_in, scratch_package, snakemake, swm_cli
from swm.errors import PipelineError
from test_workflow import planned

TOY = '''"""A toy metric kind: the mean predicted x of a checkpoint's objects on the evaluation split."""

import torch

from swm.eval.common import measuring

METRIC = {
    "kind": "toykind",
    "help": "mean predicted x of a checkpoint's objects (a test's toy kind)",
    "fields": ["model", "n", "seed", "subset", "mean_x"],
    "data": "split",
    "config": {"subset": "evaluation.subset"},
}


def toykind(ev, cfg):
    with torch.no_grad():
        pred, _ = ev.model.predict(ev.data.state, ev.data.action)
    return {"subset": cfg["subset"], "mean_x": float(pred[..., 0].double().mean())}


CONTRACT = measuring(toykind, lambda metrics: f"mean x {metrics['mean_x']:.4f}")
'''


@pytest.fixture(scope="module")
def extended(smoke_project, tmp_path_factory):
    """A copy of the finished smoke build with the toy kind's module added, nothing else."""
    project = tmp_path_factory.mktemp("extend_metric") / "project"
    shutil.copytree(smoke_project, project, symlinks=True)
    (project / "swm/eval/toykind.py").write_text(TOY)
    return project


def evaluated(project) -> set[tuple[str, str]]:
    """(model, N) of every checkpoint the finished build evaluated (its one-step files)."""
    return {(p.parts[-3], p.parts[-2][1:]) for p in (project / "results/metrics/onestep").glob("*/N*/seed*.json")}


def test_adding_a_metric_kind_plans_only_its_own_jobs(extended):
    jobs = [(rule, w) for rule, w in planned(extended) if rule != "all"]
    assert {rule for rule, _ in jobs} == {"evaluate_toykind"}, jobs  # no evaluation that was, no render
    checkpoints = evaluated(extended)
    assert len(checkpoints) > 10
    assert sorted((w["model"], w["n"]) for _, w in jobs) == sorted(checkpoints)  # one job per (model, N)


def test_the_toy_kind_runs_as_a_verb_and_as_a_job(extended):
    assert "toykind" in swm_cli(extended, "--help").stdout
    assert "python -m swm toykind" in swm_cli(extended, "toykind", "--help").stdout
    out = "results/metrics/toykind/sparse/N3/seed0.json"
    snakemake(extended, *SMOKE, out)
    metric = json.loads((extended / out).read_text())
    assert metric["kind"] == "toykind" and metric["subset"] == "hard" and isinstance(metric["mean_x"], float)
    assert metric["provenance"]["config"] == {"subset": "hard"}
    assert "swm/eval/toykind.py" in metric["provenance"]["code"]
    log = (extended / "logs/evaluate/toykind/sparse_N3.log").read_text()
    assert "mean x" in log
    left = [(rule, w["model"]) for rule, w in planned(extended) if rule != "all"]
    assert ("evaluate_toykind", "sparse") not in left and len(left) == len(evaluated(extended)) - 1
    # the renderers' reader knows its fields, from its declaration
    read = python_in(extended, f"from swm.results.load import load; print(load([{out!r}], 'toy').models('toykind'))")
    assert read.stdout.strip() == "['sparse']", read.stderr
    partial = extended / "partial.json"
    partial.write_text(json.dumps({k: v for k, v in metric.items() if k != "mean_x"}))
    read = python_in(extended, "from swm.results.load import load; load(['partial.json'], 'toy')")
    assert "partial.json: missing field(s) mean_x of a 'toykind' file" in read.stderr
    bad = swm_cli(
        extended,
        "toykind",
        "--checkpoint",
        "results/models/sparse/N3/seed0/model.pt",
        "--data",
        "data/N3/seed0/test.parquet",
        "--seed",
        "0",
        "--config",
        '{"subset": "most"}',
        "--out",
        "x.json",
        check=False,
    )
    assert bad.returncode == 1 and re.search(r"--config of toykind key subset: .*most", bad.stderr), bad.stderr


def test_a_declaration_that_lacks_a_key_fails_naming_its_module(tmp_path, monkeypatch):
    from swm.declared import DeclarationError
    from swm.eval.kinds import check_declarations

    scratch_package(
        tmp_path, monkeypatch, "eval", bad='METRIC = {"kind": "bad", "help": "h", "data": "split", "timd": True}\n'
    )
    with pytest.raises(
        DeclarationError,
        match=r"^swm\.eval\.bad: METRIC: 'fields' is a required property; Additional properties are not allowed"
        r" \('timd' was unexpected\) \(swm\.eval\.kinds\.METRIC_SCHEMA describes each field\)$",
    ):
        check_declarations()


def test_a_declared_config_key_the_schema_lacks_fails_naming_its_module(monkeypatch):
    from swm import config
    from swm.eval.kinds import metric_kinds

    declared = {**metric_kinds()["onestep"], "kind": "k", "module": "swm.eval.k", "config": {"x": "evaluation.nope"}}
    monkeypatch.setattr(config, "metric_kinds", lambda: {"k": declared})
    with pytest.raises(PipelineError, match=r"^swm\.eval\.k: config key evaluation\.nope is not in the config schema"):
        config.schema.__wrapped__()  # uncached: with the declaration above


def test_a_slice_entry_has_the_schema_of_its_config_key_and_a_constant_is_const():
    from swm.config import check_slice, schema

    slices = schema()["$defs"]["slices"]
    assert slices["diagnosis"]["properties"]["table_half"] == {"$ref": "#/$defs/positive"}  # env.table.half_size.0
    assert slices["rollout"]["properties"]["subset"] == {"const": "all"}
    check_slice("rollout", {"horizon": 2, "eps_xy": 0.1, "eps_yaw": 0.1, "subset": "all", "upright_tilt_deg": 10})
    with pytest.raises(PipelineError, match="--config of rollout key subset"):
        check_slice("rollout", {"horizon": 2, "eps_xy": 0.1, "eps_yaw": 0.1, "subset": "hard", "upright_tilt_deg": 10})
