import re

import yaml

from conftest import copy_project, snakemake, swm_cli


def edit_config(project, edit):
    path = project / "config.yaml"
    cfg = yaml.safe_load(path.read_text())
    edit(cfg)
    path.write_text(yaml.safe_dump(cfg))


def test_misspelt_key_fails_before_any_job_naming_it(tmp_path):
    project = copy_project(tmp_path)
    edit_config(project, lambda c: c["labels"].update({"eps_xyy": 0.1}))
    done = snakemake(project, "-n", check=False)
    assert done.returncode != 0
    assert "eps_xyy" in done.stdout + done.stderr
    assert not (project / "data").exists()


def test_out_of_range_value_fails_naming_it(tmp_path):
    project = copy_project(tmp_path)
    edit_config(project, lambda c: c["env"].update({"timestep": -0.01}))
    done = snakemake(project, "-n", check=False)
    assert done.returncode != 0
    assert "timestep" in done.stdout + done.stderr


def test_missing_layout_for_an_object_count_fails_naming_the_key(tmp_path):
    project = copy_project(tmp_path)
    edit_config(project, lambda c: c.update({"objects": [3, 4]}))
    done = snakemake(project, "-n", check=False)
    assert done.returncode != 0
    assert "env.layout.by_count has no entry for n = 4" in done.stdout + done.stderr


def test_full_paper_dag_dry_run(tmp_path):
    done = snakemake(copy_project(tmp_path), "-n", "--quiet", "rules")
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", done.stdout, re.M))
    # 3 N x 3 seeds of prediction data, 3 held-out sets, 1 planning set; all but held-out are split
    assert counts["generate"] == "13" and counts["split"] == "10", done.stdout


def test_cli_rejects_bad_arguments(tmp_path):
    bad_json = swm_cli(tmp_path, "generate", "--n", "3", "--config", "{nope", "--out", "x.parquet", check=False)
    assert bad_json.returncode == 2 and "--config is not valid JSON" in bad_json.stderr
    unknown = swm_cli(tmp_path, "frobnicate", check=False)
    assert unknown.returncode == 2 and "unknown verb 'frobnicate'" in unknown.stderr
    missing = swm_cli(tmp_path, "guard", "a.parquet", "b.parquet", "c.parquet", check=False)
    assert missing.returncode == 1 and "a.parquet: file not found" in missing.stderr


def test_every_verb_has_help(tmp_path):
    from swm.cli import VERBS

    for verb in VERBS:
        done = swm_cli(tmp_path, verb, "--help")
        assert f"python -m swm {verb}" in done.stdout


def test_a_contact_model_gets_its_geometry_from_the_env_config(tmp_path):
    project = copy_project(tmp_path)
    edit_config(project, lambda c: c["models"].update(
        {"sparse_contact": {"kind": "sparse", "mode": "contact", "hidden": 128, "temperature": 1.0,
                            "lambda_s": 0.05, "epochs": 25}}))
    done = snakemake(project, "-n", "--printshellcmds", "results/models/sparse_contact/N3/seed0/model.pt")
    geometry = '"geometry":{"contact_offset":0.045,"limit":0.26,"step":0.04}'
    assert geometry in done.stdout.replace("\\", "")
