import re

import pytest
import yaml

from conftest import copy_project, snakemake, swm_cli
from swm import config as swm_config
from swm.jobs import invocations


def edit_config(project, edit):
    path = project / "config.yaml"
    cfg = yaml.safe_load(path.read_text())
    edit(cfg)
    path.write_text(yaml.safe_dump(cfg))


def put(path: str, value):
    """An edit of config.yaml: set the dotted key ``path`` to ``value``."""

    def edit(cfg):
        *parents, last = path.split(".")
        for key in parents:
            cfg = cfg[key]
        cfg[last] = value

    return edit


BAD_CONFIGS = {  # what is wrong -> (edit, what the one line must say)
    "misspelt key": (put("labels.eps_xyy", 0.1), "config key labels: Additional properties are not allowed ('eps_xyy'"),
    "out of range": (put("env.timestep", -0.01), "config key env.timestep: -0.01 is less than or equal to the minimum"),
    "unknown model kind": (put("models.noop.kind", "nop"), "config key models.noop.kind: 'nop' is not one of"),
    "match names no model": (put("models.oc_abs.match", "sprase"), "config key models.oc_abs.match: no model 'sprase'"),
    "fractions not summing to 1": (
        put("split.fractions", [0.8, 0.1, 0.05]),
        "config key split.fractions: [0.8, 0.1, 0.05] sum to 0.95, not 1",
    ),
    "an N with no layout": (put("objects", [3, 4]), "config key env.layout.by_count has no entry for n = 4"),
    "deadband model not configured": (
        put("evaluation.deadband.models", ["dens"]),
        "config key evaluation.deadband.models: no model 'dens'",
    ),
    "deadband span not a pair": (
        put("evaluation.deadband.paper_range", [1e-3]),
        "config key evaluation.deadband.paper_range: [0.001] is too short",
    ),
    "deadband by the old points": (
        put("evaluation.deadband.points", 10),
        "config key evaluation.deadband: Additional properties are not allowed ('points'",
    ),
    "qualitative model not configured": (
        put("evaluation.qualitative.models", ["sparse", "oc"]),
        "config key evaluation.qualitative.models: no model 'oc'",
    ),
    "diagnosis variant not configured": (
        put("evaluation.diagnosis.variants", ["sparse_convergd"]),
        "config key evaluation.diagnosis.variants: no model 'sparse_convergd'",
    ),
    "feature mode of a kind without modes": (
        put("models.dense.mode", "contact"),
        "config key models.dense.mode: only sparse models take a feature mode",
    ),
    "no episodes": (
        put("data.heldout.episodes", 0),
        "config key data.heldout.episodes: 0 is less than the minimum of 1",
    ),
    "no epochs": (put("models.sparse.epochs", 0), "config key models.sparse.epochs: 0 is less than the minimum of 1"),
    "planning condition on a model that is not trained there": (
        put("planning.conditions.sparse_contact", {"type": "model", "model": "sparse", "data": "planning"}),
        "config key planning.conditions.sparse_contact.model: no model 'sparse' in planning.models",
    ),
    "planning condition on models of another N": (
        put("planning.conditions.sparse_round1", {"type": "model", "model": "sparse", "data": "N5"}),
        "config key planning.conditions.sparse_round1.data: 'N5' gives models of N=5, but planning scenes have N=3",
    ),
    "a condition beside Table IV's with a name of Table IV's": (
        put("planning.beside.random", {"type": "policy", "policy": "random", "streams": "authors"}),
        "config key planning.beside: random also in planning.conditions",
    ),
    "a condition beside Table IV's on an untrained model": (
        put(
            "planning.beside.sparse_contact_authors",
            {"type": "model", "model": "sparse", "data": "planning", "streams": "authors"},
        ),
        "config key planning.beside.sparse_contact_authors.model: no model 'sparse' in planning.models",
    ),
    "a planning condition that names no type": (
        put("planning.conditions.random", {"policy": "random"}),
        "config key planning.conditions.random: a planning condition names its type: one of model, oracle, policy",
    ),
    "a planning condition with a key of another type": (
        put("planning.conditions.oracle", {"type": "oracle", "policy": "random"}),
        "config key planning.conditions.oracle: Additional properties are not allowed ('policy'",
    ),
    "a policy condition with an unknown policy": (
        put("planning.conditions.random", {"type": "policy", "policy": "lazy"}),
        "config key planning.conditions.random.policy: 'lazy' is not one of ['scripted', 'random']",
    ),
}


@pytest.mark.parametrize("case", BAD_CONFIGS)
def test_a_bad_config_fails_before_any_job_with_one_line_naming_the_key(tmp_path, case):
    edit, needle = BAD_CONFIGS[case]
    project = copy_project(tmp_path)
    edit_config(project, edit)
    done = snakemake(project, "-n", check=False)
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 1, done.stdout + done.stderr
    errors = [line for line in lines if line.startswith("error: ")]
    assert len(errors) == 1 and errors[0].startswith(f"error: {needle}"), done.stderr
    others = [line for line in lines if line not in errors]  # Snakemake's note that it read profiles/default
    assert all(line.startswith("Using workflow specific profile") for line in others), done.stderr
    assert "Traceback" not in done.stdout + done.stderr and 'File "' not in done.stdout + done.stderr
    assert not (project / "data").exists() and not (project / "logs").exists()


def test_full_paper_dag_dry_run(tmp_path):
    done = snakemake(copy_project(tmp_path), "-n", "--quiet", "rules")
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", done.stdout, re.M))
    # 3 N x 3 seeds of prediction data, 3 held-out sets, 1 planning set; all but held-out are split
    assert counts["generate"] == "13" and counts["split"] == "10", done.stdout


def test_cli_rejects_bad_arguments(tmp_path):
    bad_json = swm_cli(tmp_path, "generate", "--n", "3", "--config", "{nope", "--out", "x.parquet", check=False)
    assert bad_json.returncode == 1 and bad_json.stderr.startswith("error: --config of generate is not valid JSON (")
    assert len(bad_json.stderr.splitlines()) == 1 and not (tmp_path / "x.parquet").exists()  # no usage block
    unknown = swm_cli(tmp_path, "frobnicate", check=False)
    assert unknown.returncode == 2 and "unknown verb 'frobnicate'" in unknown.stderr
    missing = swm_cli(tmp_path, "guard", "a.parquet", "b.parquet", "c.parquet", check=False)
    assert missing.returncode == 1 and "a.parquet: file not found" in missing.stderr


def test_every_verb_has_help(tmp_path):
    from swm.verbs import VERBS

    for verb in VERBS:
        done = swm_cli(tmp_path, verb, "--help")
        assert f"python -m swm {verb}" in done.stdout


def test_a_contact_model_gets_its_geometry_from_the_env_config(tmp_path):
    project = copy_project(tmp_path)
    edit_config(
        project,
        lambda c: c["models"].update(
            {
                "sparse_contact": {
                    "kind": "sparse",
                    "mode": "contact",
                    "hidden": 128,
                    "temperature": 1.0,
                    "lambda_s": 0.05,
                    "epochs": 25,
                }
            }
        ),
    )
    done = snakemake(project, "-n", "--printshellcmds", "results/models/sparse_contact/N3/seed0/model.pt")
    geometry = '"geometry":{"contact_offset":0.045,"limit":0.26,"step":0.04}'
    assert geometry in done.stdout.replace("\\", "")


def test_every_job_of_the_paper_dag_passes_a_config_its_verb_accepts(tmp_path):
    """The slice each rule builds fits $defs/slices/VERB, for every job of the full DAG."""
    import json
    import shlex

    from swm.cli import split_runs
    from swm.config import check_slice
    from swm.eval.kinds import metric_kinds

    out = snakemake(copy_project(tmp_path), "-n").stdout
    commands = [
        line.split("Shell command: ", 1)[1] for line in out.splitlines() if "Shell command: python -m swm" in line
    ]
    checked = set()
    for command in commands:
        words = shlex.split(command.split(" > ")[0])[3:]  # after `python -m swm`, before the log redirection
        for run in split_runs(words):
            if "--config" in run:
                check_slice(run[0], json.loads(run[run.index("--config") + 1]))
                checked.add(run[0])
    assert len(commands) > 100 and checked == {
        "generate",
        "split",
        "train",
        *metric_kinds(),  # every metric kind's jobs, as the kinds declare them
        "table",
        "figure",
        "numbers",
        "compare",
        "claims",
        "robustness",
        "forest",
        "heatmap",
        "reproduction",
        "plan",
        "planstats",
    }, checked


def test_a_models_training_slice_is_its_entry_its_budget_its_subset_and_the_labels(study):
    sparse = swm_config.training_slice(study, "sparse", "N3")
    entry = {
        key: value for key, value in study["models"]["sparse"].items() if key != "style"
    }  # render's, not training's
    assert sparse["model"] == entry and sparse["match"] is None and "geometry" not in sparse
    assert (
        sparse["subset"] == "hard" and sparse["labels"] == study["labels"] and sparse["training"] == study["training"]
    )
    matched = swm_config.training_slice(study, "dense_matched", "N5")
    assert matched["match"] == swm_config.architecture(entry)
    everything = swm_config.training_slice(study, "sparse_all", "N3")  # an entry's own subset wins
    assert everything["subset"] == "all" and "subset" not in everything["model"]
    contact = swm_config.training_slice(study, "sparse_contact", "planning")
    assert contact["geometry"] == swm_config.contact_geometry(study) and contact["subset"] == "all"


def test_a_job_of_several_invocations_quotes_each_value_and_joins_them():
    runs = [("train", {"n": 3, "train": ["a b.parquet", "c.parquet"]}), ("onestep", {"seed": 0})]
    assert invocations(runs) == "train --n 3 --train 'a b.parquet' c.parquet :: onestep --seed 0"


def test_a_model_is_unread_when_no_metric_file_planner_or_qualitative_figure_needs_it(study):
    assert "sparse" in study["evaluation"]["qualitative"]["models"] and "dense_matched" in study["models"]
    unread = swm_config.unread_models(study, set())
    assert "sparse" not in unread and "dense_matched" in unread and unread[0] == next(iter(study["models"]))
    assert "dense_matched" not in swm_config.unread_models(study, {"dense_matched"})
    planned = {**study, "planning": {**study["planning"], "beside": {"oc_abs_plan": {"model": "oc_abs"}}}}
    assert "oc_abs" in unread and "oc_abs" not in swm_config.unread_models(planned, set())
    assert swm_config.unread_models(study, set(study["models"])) == []
