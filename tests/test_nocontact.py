"""The no-contact motion metric (swm/eval/nocontact.py) on real MuJoCo scenes: the touches
MuJoCo reports select the steps, a model that predicts no motion scores 0 and one that
predicts a 5 cm step scores 5 cm there, touched and coasting steps stay out, and a planning
job's episodes replay exactly (or the job fails naming the file)."""

from __future__ import annotations

import json
import math
import types

import mujoco
import numpy as np
import pyarrow.parquet as pq
import pytest
import torch

from swm import codegraph
from swm.cli import main as swm_main
from swm.config import env_for, plan_slice
from swm.errors import ArtifactError
from swm.eval.nocontact import METRIC, Trace, measure, replay, touched_boxes
from swm.models import build_model, family_module
from swm.models.checkpoint import save
from swm.plan import episodes as plan_episodes
from swm.provenance import Job
from swm.results.load import load
from swm.results.quantities import parse
from swm.sim.env import Tabletop
from swm.state import Layout
from swm.train import model_options

EPS = {"eps_xy": 1e-3, "eps_yaw": 1e-2}
UP = np.array([0.0, 1.0])  # the pusher's action: its full step along +y


def scene(study, boxes: list[tuple[float, float]]) -> Tabletop:
    """N=3 on the study's table, the pusher at its start (0, -0.22) and the boxes where given, unturned."""
    env = env_for(study, 3)
    table = Tabletop(3, env, env["layout"])
    table.reset(np.random.default_rng(0))
    for i, (x, y) in enumerate(boxes):
        adr = table._qadr[i]
        table.data.qpos[adr : adr + 7] = [x, y, env["box"]["z"], 1, 0, 0, 0]
    mujoco.mj_forward(table.model, table.data)
    return table


def walk(table: Tabletop, actions) -> dict:
    """The trace of ``actions`` played on ``table``, as the metric records a planner's episode."""
    trace = Trace(table, "test")
    for action in actions:
        trace.step(action)
        table.step(action)
    return trace.visits()


class Constant:
    """A model that moves every box by ``step`` (x, y) and nothing else."""

    def __init__(self, step):
        self.step = torch.tensor([*step, 0.0])

    def predict(self, state, action):
        poses = Layout(3).split(state)[1]
        return poses + self.step, torch.ones(poses.shape[:2], dtype=torch.bool)


class Truth:
    """A model that predicts the true next poses of the visits it is given (an oracle)."""

    def __init__(self, visits: dict):
        self.next = torch.as_tensor(Layout(3).split(visits["next_state"])[1], dtype=torch.float32)

    def predict(self, state, action):
        return self.next, torch.ones(self.next.shape[:2], dtype=torch.bool)


@pytest.fixture(scope="module")
def pushed(study) -> dict:
    """Box 0 straight ahead of the pusher, 27 cm away, the others aside: the pusher moves up
    untouched for a few steps, kicks box 0, and backs off while the box slides on untouched."""
    return walk(scene(study, [(0.0, 0.05), (0.2, -0.2), (-0.2, 0.2)]), [UP] * 5 + [-UP] * 5)


def moved(visits: dict) -> np.ndarray:
    """[T, N] each box's true translation in each step (m)."""
    before, after = Layout(3).split(visits["state"])[1], Layout(3).split(visits["next_state"])[1]
    return np.linalg.norm((after - before)[..., :2], axis=-1)


def test_the_touches_are_the_pushers_and_only_box_0s(pushed):
    touched, motion = pushed["touched"], moved(pushed)
    assert touched.shape == (10, 3) and not touched[:, 1:].any() and touched[:, 0].any()
    first = int(np.argmax(touched[:, 0]))
    assert 2 <= first <= 6  # free steps first, then the kick
    assert motion[:first].max() < 1e-6 and motion[first, 0] > 0.02  # boxes at rest until box 0 is kicked
    assert motion[:, 1:].max() < 1e-6  # the boxes aside never move


def test_the_shadow_step_finds_a_contact_the_last_physics_step_does_not_show(study):
    """A touch within a step counts though the env's own data after the step may have none."""
    table = scene(study, [(0.0, -0.16), (0.2, -0.2), (-0.2, 0.2)])  # box 0 just ahead of the pusher
    touched, shadow = touched_boxes(table, UP)
    assert touched.tolist() == [True, False, False]
    table.step(UP)
    np.testing.assert_array_equal(shadow.qpos, table.data.qpos)  # the shadow stepped as the env


def quiet_steps(visits: dict) -> np.ndarray:
    """[T] the steps no box is touched in and no box moves more than the labels' eps (m*)."""
    return ~visits["touched"].any(axis=1) & (moved(visits).max(axis=1) <= EPS["eps_xy"])


def test_no_motion_scores_zero_and_a_5_cm_step_scores_5_cm(pushed):
    zero = measure(Constant((0.0, 0.0)), [pushed], **EPS)
    five = measure(Constant((0.03, 0.04)), [pushed], **EPS)
    first = int(np.argmax(pushed["touched"][:, 0]))
    quiet = quiet_steps(pushed)
    assert quiet[:first].all() and not quiet[first:-2].any()  # before the kick; not while box 0 is pushed or slides
    for found in (zero, five):
        selected = found["no_contact"]
        assert selected["states"] == quiet.sum() and selected["box_steps"] == 3 * quiet.sum()
        assert selected["true_xy_max"] <= EPS["eps_xy"] and selected["true_changed"] == 0.0
        assert found["visited"]["states"] == 10 and found["touched"]["box_steps"] == int(pushed["touched"].sum())
    assert zero["no_contact"]["pred_xy_mean"] == zero["no_contact"]["pred_xy_median"] == 0.0
    for key in ("pred_xy_mean", "pred_xy_median", "pred_xy_p90"):
        assert math.isclose(five["no_contact"][key], 0.05, abs_tol=1e-6), key
        assert math.isclose(five["touched"][key], 0.05, abs_tol=1e-6), key


def test_touched_and_coasting_steps_are_not_no_contact_states(pushed):
    """An oracle of the true motion predicts nothing on the selected steps, and the motion of
    the kick (touched) and of box 0 sliding on untouched (coasting) elsewhere."""
    found = measure(Truth(pushed), [pushed], **EPS)
    assert found["no_contact"]["pred_xy_mean"] < EPS["eps_xy"] and found["no_contact"]["pred_xy_median"] < 1e-6
    assert found["touched"]["pred_xy_mean"] > 0.02 and found["touched"]["true_changed"] == 1.0
    coasting = found["coasting"]
    assert coasting["states"] >= 2 and coasting["true_xy_max"] > 0.02 and coasting["pred_xy_mean"] > 0.01
    counted = found["no_contact"]["states"] + coasting["states"] + found["touched"]["states"]
    assert counted == found["visited"]["states"] == 10
    # a box that is touched or moving takes its whole step out of the selection, not only its own slot
    assert found["no_contact"]["box_steps"] == 3 * found["no_contact"]["states"]


def test_a_trace_with_no_quiet_step_has_no_means(study):
    kicked = walk(scene(study, [(0.0, -0.16), (0.2, -0.2), (-0.2, 0.2)]), [UP])
    found = measure(Constant((0.0, 0.0)), [kicked], **EPS)["no_contact"]
    assert found["states"] == found["box_steps"] == 0 and found["pred_xy_mean"] is None


# ---------------------------------------------------------------- the verb on a `plan` job's file


def small(cfg: dict) -> dict:
    cem = {"horizon": 3, "samples": 16, "iterations": 2, "elite_fraction": 0.1, "init_std": 0.6, "min_std": 0.05}
    return {**cfg, "planning": {**cfg["planning"], "cem": cem, "max_steps": 8}}


@pytest.fixture(scope="module")
def planned(study, tmp_path_factory):
    """Two episodes of dense_planning on a fresh (untrained) dense model, as a `plan` job writes them."""
    folder = tmp_path_factory.mktemp("nocontact")
    spec = study["planning"]["models"]["dense_planning"]
    torch.manual_seed(0)
    model = build_model("dense", 3, {**model_options(spec, study["labels"], 3, None), "hidden": 32})
    checkpoint = str(folder / "model.pt")
    save(checkpoint, model.eval(), {"verb": "test"}, name="dense_planning")
    args = types.SimpleNamespace(
        condition="dense_planning",
        seed=0,
        episodes=[0, 2],
        checkpoint=checkpoint,
        out=str(folder / "episodes0-2.parquet"),
        timing=str(folder / "timing.json"),
    )
    plan_episodes.main(Job("plan", "swm.plan.episodes", args, small(plan_slice(study, "dense_planning"))))
    return folder


def nocontact(folder, *episodes: str, out: str = "nocontact.json") -> dict:
    out = folder / out
    code = swm_main(
        [
            "nocontact",
            "--checkpoint",
            str(folder / "model.pt"),
            "--episodes",
            *(str(folder / e) for e in episodes),
            "--condition",
            "dense_planning",
            "--seed",
            "0",
            "--config",
            json.dumps(EPS),
            "--out",
            str(out),
        ]
    )
    if code != 0:
        raise ArtifactError("nocontact failed")
    return json.loads(out.read_text())


def test_the_verb_replays_a_plan_jobs_episodes_and_writes_a_quantity(planned):
    found = nocontact(planned, "episodes0-2.parquet")
    rows = pq.read_table(planned / "episodes0-2.parquet").to_pydict()
    assert set(METRIC["fields"]) <= set(found) and found["kind"] == "nocontact"
    assert found["model"] == "dense_planning" and found["n"] == 3 and found["layout_seeds"] == [1000, 1001]
    assert found["per_episode"]["states"] == rows["steps"] and found["visited"]["states"] == sum(rows["steps"])
    assert found["no_contact"]["states"] >= 1 and found["no_contact"]["true_xy_max"] <= EPS["eps_xy"]
    assert found["no_contact"]["pred_xy_mean"] > 0.01  # an untrained dense model moves boxes that are still
    assert found["provenance"]["config"] == EPS and len(found["provenance"]["inputs"]) == 2
    record = found["provenance"]  # the code it ran is the code its rule is keyed on (evaluate.smk)
    rule_key = codegraph.job_key(["swm.eval.nocontact"], ["swm.plan.learned", family_module("dense")])
    assert codegraph.key(record["code"], record["environment"]) == rule_key
    # the render layer reads it as the claims ledger's quantity
    metrics = load([planned / "nocontact.json"], "test")
    quantity = parse(
        {"of": "mean", "model": "dense_planning", "field": "no_contact.pred_xy_mean", "kind": "nocontact"}, "test"
    )
    assert quantity(metrics, 3) == found["no_contact"]["pred_xy_mean"]


def test_an_episode_that_replays_otherwise_than_recorded_fails_naming_the_file(planned):
    table = pq.read_table(planned / "episodes0-2.parquet")
    rows = table.to_pydict()
    rows["final_distance"][1] += 1e-9
    forged = table.from_pydict(rows, schema=table.schema)  # the same provenance, one number moved
    pq.write_table(forged, planned / "forged.parquet")
    with pytest.raises(ArtifactError, match=r"forged.parquet: episode 1 replays as .* not as recorded"):
        replay(str(planned / "forged.parquet"), "dense_planning", 0, str(planned / "model.pt"))
    with pytest.raises(ArtifactError, match="nocontact failed"):
        nocontact(planned, "forged.parquet", out="forged.json")  # the verb stops, exit 1, and writes nothing
    assert not (planned / "forged.json").exists()


def test_episodes_played_on_another_checkpoint_are_refused(planned, study):
    torch.manual_seed(1)
    spec = study["planning"]["models"]["dense_planning"]
    other = build_model("dense", 3, {**model_options(spec, study["labels"], 3, None), "hidden": 32})
    save(planned / "other.pt", other.eval(), {"verb": "test"}, name="dense_planning")
    with pytest.raises(ArtifactError, match=r"episodes0-2.parquet: played on another checkpoint"):
        replay(str(planned / "episodes0-2.parquet"), "dense_planning", 0, str(planned / "other.pt"))
    with pytest.raises(ArtifactError, match=r"not the `plan` episodes of sparse_contact seed 0"):
        replay(str(planned / "episodes0-2.parquet"), "sparse_contact", 0, str(planned / "model.pt"))
