"""Extension in one place: a planning condition of a new type is its module in
swm/plan/, its config entry and this test. Added to a finished smoke build, it plans its own
episodes and the planning tables and macros that gain its row, and nothing that was there."""

from __future__ import annotations

import json
import re
import shutil

import pytest

from conftest import SMOKE, copy_project, scratch_package, snakemake
from swm import provenance
from test_workflow import planned, planned_jobs

STILL = '''"""A toy condition type: the pusher holds still."""

import numpy as np

CONDITION_TYPE = {
    "type": "still",
    "keys": {},
    "required": [],
    "planning": [],
    "study": [],
    "threads": 1,
    "seeds": "once",
}


class Still:
    def act(self):
        return np.zeros(2)

    def close(self):
        pass


def controller(env, condition, cfg, rng, checkpoint):
    return Still()
'''
ENTRY = "    still: {type: still}\n"  # a condition of Table IV (config planning.conditions)
PER_JOB = "still: 1, "  # the episodes a job of its type plays (config planning.episodes_per_job)


def add_condition(project, entry=ENTRY, per_job=PER_JOB):
    config = project / "config.yaml"
    text = config.read_text()
    first, opening = "    oracle: {type: oracle}", "episodes_per_job: {"
    assert text.count(first) == 1 and text.count(opening) == 1
    config.write_text(text.replace(first, entry + first).replace(opening, opening + per_job))


@pytest.fixture(scope="module")
def extended(smoke_project, tmp_path_factory):
    """The finished smoke build with the `still` type's module and one condition of it."""
    project = tmp_path_factory.mktemp("extended")
    shutil.copytree(smoke_project, project, dirs_exist_ok=True)
    (project / "swm/plan/still.py").write_text(STILL)
    add_condition(project)
    return project


# what reads every planning metric, so gains the new condition: Table IV and the per-seed
# table (its inputs, though it shows learned conditions only), the macros, plan time, and
# what reads them (the paper comparison, the claims and how sure each verdict is, their
# pictures, the report)
READERS = {
    ("table", (("table", "planning"),)),
    ("table", (("table", "planseed"),)),
    ("numbers", ()),
    ("timing", ()),
    ("compare", ()),
    ("claims", ()),
    ("robustness", ()),
    ("forest", ()),
    ("heatmap", ()),
    ("reproduction", ()),
    ("all", ()),
}


def test_a_condition_of_a_new_type_plans_its_jobs_and_its_readers_only(extended):
    jobs = planned(extended)
    played = {(rule, w["condition"], w["seed"], w.get("first")) for rule, w in jobs if "condition" in w}
    assert played == {("plan", "still", "0", "0"), ("plan", "still", "0", "1"), ("planstats", "still", "0", None)}
    others = {(rule, tuple(sorted(w.items()))) for rule, w in jobs if "condition" not in w}
    assert others <= READERS, others - READERS
    assert {("table", (("table", "planning"),)), ("numbers", ())} <= others


def test_its_row_and_macros_appear_once_built(extended):
    snakemake(extended, *SMOKE)
    table = (extended / "tables/planning.tex").read_text()
    rows = [line for line in table.splitlines() if line.startswith("still & ")]
    assert len(rows) == 1 and rows[0].startswith("still & 1 & $"), table
    assert table.index("still & ") < table.index("round 1: prediction-trained")  # before round 1
    assert "\\newcommand{\\StillSuccessNThree}" in (extended / "tables/numbers.tex").read_text()
    record = json.loads((extended / "results/metrics/planning/still/N3/seed0.json").read_text())
    assert record["condition"] == {"type": "still"} and record["episodes"] == 2
    code = provenance.read(extended / "results/planning/still/seed0/episodes0-1.parquet")["code"]
    assert "swm/plan/still.py" in code and "swm/plan/oracle.py" not in code  # loaded by name: its own module
    assert planned_jobs(extended) == {}


def test_a_condition_of_an_unknown_type_fails_the_config_check_with_one_line(tmp_path):
    project = copy_project(tmp_path)
    add_condition(project, "    mine: {type: mppi}\n", per_job="")
    done = snakemake(project, "-n", check=False)
    errors = [line for line in done.stderr.splitlines() if line.startswith("error: ")]
    assert done.returncode == 1 and errors == [
        "error: config key planning.conditions.mine.type: unknown condition type 'mppi'; known: model, oracle, policy"
    ], done.stderr
    assert "Traceback" not in done.stdout + done.stderr
    assert not re.search(r"^\s*rule ", done.stdout, re.M)


def test_the_types_are_what_the_controller_modules_declare(study):
    from swm.plan import TYPES, seeds, threads

    assert {name: t.module for name, t in TYPES.items()} == {
        "model": "swm.plan.learned",
        "oracle": "swm.plan.oracle",
        "policy": "swm.plan.baseline",
    }
    oracle, model = study["planning"]["conditions"]["oracle"], study["planning"]["conditions"]["sparse_contact"]
    assert threads(study["planning"], oracle) == study["planning"]["oracle_threads"] and threads({}, model) == 1
    assert seeds([0, 1, 2], model) == [0, 1, 2] and seeds([0, 1, 2], oracle) == [0]


def test_a_declaration_that_breaks_the_contract_fails_naming_its_module(tmp_path, monkeypatch):
    from swm.declared import DeclarationError
    from swm.plan import check_declarations

    folder = scratch_package(tmp_path, monkeypatch, "plan")
    declared = {"type": "still", "keys": {}, "required": [], "planning": [], "study": [], "threads": 1}
    (folder / "still.py").write_text(f"CONDITION_TYPE = { ({**declared, 'gpus': 1})!r}\n")
    with pytest.raises(
        DeclarationError,
        match=r"^swm.plan.still: CONDITION_TYPE: 'seeds' is a required property; Additional properties are not"
        r" allowed \('gpus' was unexpected\) \(swm.plan.CONDITION_SCHEMA describes each field\)$",
    ):
        check_declarations()
    (folder / "still.py").write_text(f"CONDITION_TYPE = { ({**declared, 'seeds': 'all'})!r}\n")
    with pytest.raises(
        DeclarationError, match=r"^swm.plan.still: CONDITION_TYPE key seeds: 'all' is not one of \['training', 'once'\]"
    ):
        check_declarations()
