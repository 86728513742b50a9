"""The rollout diagnosis on real scripted episodes: no-op is exact, a model that
pushes every box the same way leaves the table when arithmetic says, the closed loop is the
rollout's, and the table and macros read it."""

import json

import numpy as np
import pytest
import torch

from conftest import eval_args, evaluated, numbers_args, swm_cli
from swm.config import generation
from swm.data import transitions
from swm.data.generate import generate
from swm.errors import ArtifactError
from swm.eval.diagnosis import FEATURES
from swm.io import write_parquet
from swm.models import build_model
from swm.models.checkpoint import save
from swm.models.features import OWN_WIDTH
from swm.results.load import load
from swm.state import poses_of

HORIZON, HALF, PUSH = 6, 0.34, 0.1
DATA = "episodes.parquet"


def pushing_model():
    """A sparse model whose gate always fires and whose delta is +PUSH in x, whatever it sees."""
    model = build_model("sparse", 3, {"lambda_s": 0.2})
    with torch.no_grad():
        for head in (model.gate_head, model.delta_head):
            head[-1].weight.zero_()
        model.gate_head[-1].bias.fill_(10.0)
        model.delta_head[-1].bias.copy_(torch.tensor([PUSH, 0.0, 0.0]))
    model.set_class_balance(0.5)
    return model.eval()


@pytest.fixture(scope="module")
def project(study, tmp_path_factory):
    root = tmp_path_factory.mktemp("diagnosis")
    stream = {"policy": "scripted", "episodes": 8, "max_steps": 30, "seed": 7}
    write_parquet(root / DATA, generate(3, generation(study, 3, [stream])), transitions.KIND, {"verb": "test"})
    save(root / "noop.pt", build_model("noop", 3).eval(), {"verb": "test"}, name="noop", best_epoch=0)
    save(
        root / "dense.pt",
        build_model("dense", 3, {"eps_xy": 1e-3, "eps_yaw": 1e-2}).eval(),
        {"verb": "test"},
        name="dense",
        best_epoch=0,
    )
    save(root / "push.pt", pushing_model(), {"verb": "test"}, name="sparse", best_epoch=0)
    return root


def config(study):
    return {
        "horizon": HORIZON,
        "table_half": HALF,
        "split": "test",
        "subset": "all",
        "train_subset": "all",
        "upright_tilt_deg": 10,
        **{k: study["labels"][k] for k in ("eps_xy", "eps_yaw")},
    }


def diagnose(study, root, model):
    """The diagnosis of ``model`` with DATA as its train, val and test files."""
    return evaluated(root, "diagnosis", f"{model}.pt", [DATA] * 3, config(study), f"diagnosis_{model}.json")


def logged(root):
    table = transitions.read(root / DATA)
    return {c: transitions.column(table, c) for c in ("episode", "state", "next_state", "changed")}


def test_the_features_named_are_the_models_own(study, project):
    assert len(FEATURES) == OWN_WIDTH
    got = diagnose(study, project, "noop")
    assert got["first_off"]["features"] == list(FEATURES) and len(got["first_off"]["train_min"]) == OWN_WIDTH


def test_no_op_never_gates_never_leaves_the_table_and_errs_by_the_true_motion(study, project):
    got = diagnose(study, project, "noop")
    cl, oracle, one = got["closed_loop"], got["oracle_gate"], got["onestep"]
    assert got["horizon"] == list(range(1, HORIZON + 1))
    assert cl["gate"]["changed"] == [0.0] * HORIZON and cl["onestep_gate"]["unchanged"] == [0.0] * HORIZON
    assert cl["off_table"] == [0.0] * HORIZON and got["first_off"]["events"] == 0
    assert got["first_off"]["outside_events"] is None
    assert oracle["l2"] == cl["l2"]  # no-op under any gate is no-op
    assert one["translation"]["model"] == one["translation"]["noop"] and one["step_ratio"] is None
    assert one["raw_step_ratio"] == 0.0
    # at h = 1 the translation error of no-op is the mean true step of the logged transitions
    log = logged(project)
    step = np.linalg.norm(poses_of(log["next_state"])[..., :2] - poses_of(log["state"])[..., :2], axis=-1)
    assert cl["translation"]["overall"][0] == pytest.approx(step.mean(), rel=1e-5)


def test_the_closed_loop_is_the_rollouts(study, project):
    got = diagnose(study, project, "dense")
    cfg = {
        "horizon": HORIZON,
        "subset": "all",
        "upright_tilt_deg": 10,
        **{k: study["labels"][k] for k in ("eps_xy", "eps_yaw")},
    }
    rollout = evaluated(project, "rollout", "dense.pt", DATA, cfg, "rollout_dense.json")
    for subset in ("overall", "mover", "static"):
        assert got["closed_loop"]["l2"][subset] == rollout["l2"][subset], subset


def test_a_model_that_pushes_every_box_leaves_the_table_when_arithmetic_says(study, project):
    got = diagnose(study, project, "push")
    log = logged(project)
    episode, x0 = log["episode"], poses_of(log["state"])[..., 0]  # [T], [T, N]
    rows = len(episode)
    reach = np.array([np.sum(episode[t:] == episode[t]) for t in range(rows)])  # steps left from each row
    exit_at = np.floor((HALF - x0) / PUSH).astype(int) + 1  # first h with x0 + PUSH h > HALF
    exits = exit_at <= np.minimum(reach, HORIZON)[:, None]  # [T, N]: leaves within the rollout's reach
    fo = got["first_off"]
    assert fo["pairs"] == rows * 3 and fo["events"] == int(exits.sum()) > 0
    assert fo["horizon_median"] == pytest.approx(float(np.median(exit_at[exits])))
    assert fo["step_median"] == pytest.approx(PUSH, rel=1e-5)
    # the input at that step has x = x0 + PUSH (h - 1): outside the training range where that exceeds its max
    x_in = (x0 + PUSH * (exit_at - 1))[exits]
    assert fo["outside_events"][0] == pytest.approx(np.mean(x_in > fo["train_max"][0]))
    # off the table at h: the objects of the starts reaching h whose exit came by then
    for h in range(1, HORIZON + 1):
        alive = reach >= h
        assert got["closed_loop"]["off_table"][h - 1] == pytest.approx((exit_at[alive] <= h).mean(), rel=1e-6)
    assert got["closed_loop"]["gate"]["unchanged"] == [1.0] * HORIZON
    # the oracle gate pushes only the objects the log changes: at h = 1 by hand
    start, truth, changed = poses_of(log["state"]), poses_of(log["next_state"]), log["changed"]
    pred = start[..., :2] + PUSH * changed[..., None] * np.array([1.0, 0.0])
    err = np.linalg.norm(pred - truth[..., :2], axis=-1)
    assert got["oracle_gate"]["translation"]["overall"][0] == pytest.approx(err.mean(), rel=1e-5)


NO_VARIANTS = json.dumps({"variants": []})  # sparse alone, of the diagnosed and their variants


def test_the_table_and_the_macros_read_the_diagnosis(study, project):
    got = diagnose(study, project, "push")
    swm_cli(project, "table", "rollout_diagnosis", "--out", "diag.tex", "--config", NO_VARIANTS, "diagnosis_push.json")
    text = (project / "diag.tex").read_text()
    off = 100 * got["closed_loop"]["off_table"][-1]
    oracle = 100 * got["oracle_gate"]["off_table"][-1]
    assert f"sparse & 3 & 0 & {got['closed_loop']['l2']['overall'][-1]:.3f} &" in text
    assert f"& {off:.1f} / {oracle:.1f} &" in text
    lineage = json.loads((project / "diag.tex.lineage.json").read_text())
    cell = lineage["numbers"]["sparse, N=3, seed 0 | off table % gate / oracle"]
    assert {r["field"] for r in cell["reads"]} == {
        f"closed_loop.off_table.{HORIZON - 1}",
        f"oracle_gate.off_table.{HORIZON - 1}",
    }


def test_the_figure_plots_the_diagnosis_curves(study, project):
    got = diagnose(study, project, "push")
    swm_cli(project, "figure", "rollout_diagnosis", "--out", "diag.pdf", "--config", NO_VARIANTS, "diagnosis_push.json")
    lineage = json.loads((project / "diag.pdf.lineage.json").read_text())
    off = lineage["numbers"]["(a) diagnosis N=3 | sparse"]
    assert off["text"].startswith("x 1 2 3 4 5 6; mean ")
    assert [float(v) for v in off["text"].split("mean ")[1].split()] == pytest.approx(
        [100 * v for v in got["closed_loop"]["off_table"]], rel=1e-5
    )
    assert (project / "diag.png").stat().st_size > 0


def test_the_macros_read_the_last_horizon(study, project):
    got = diagnose(study, project, "push")
    onestep = {"split": "test", "subset": "all", "upright_tilt_deg": 10}
    swm_cli(project, *eval_args("onestep", "push.pt", DATA, onestep, "onestep_push.json"))
    swm_cli(project, *numbers_args("numbers.tex", {"objects": [3]}, "diagnosis_push.json", "onestep_push.json"))
    text = (project / "numbers.tex").read_text()
    assert f"\\newcommand{{\\SparseOffTableShareNThree}}{{{100 * got['closed_loop']['off_table'][-1]:.0f}\\%}}" in text
    assert (
        f"\\newcommand{{\\SparseStepPredictedGatedNThree}}{{{got['closed_loop']['step']['predicted_gated'][-1]:.3f}}}"
        in text
    )
    assert (
        "% skipped \\SparseConvergedRolloutLtwoNThree: numbers: no diagnosis metrics for model 'sparse_converged'"
        in text
    )
    lineage = json.loads((project / "numbers.tex.lineage.json").read_text())
    reads = lineage["numbers"]["SparseOffTableShareNThree"]["reads"]
    assert [r["field"] for r in reads] == [f"closed_loop.off_table[horizon={HORIZON}]"]


def test_a_null_measure_is_named_not_crashed_on(study, project):
    diagnose(study, project, "noop")
    m = load([project / "diagnosis_noop.json"], context="test")
    with pytest.raises(ArtifactError, match="diagnosis_noop.json: 'onestep.step_ratio' is null"):
        m.values("diagnosis", "noop", 3, "onestep.step_ratio")


def test_three_data_files_or_a_clear_line(study, project):
    done = swm_cli(project, *eval_args("diagnosis", "noop.pt", DATA, config(study), "x.json"), check=False)
    assert done.returncode == 2 and "--data" in done.stderr and not (project / "x.json").exists()
