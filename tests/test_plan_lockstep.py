"""The learned planner's fast paths and its lockstep episodes: the fast
imagination gives the numbers of `predict` to float rounding, an episode plays the same whichever episodes
share its job, finished episodes drop out, and a rerun gives the same rows."""

from __future__ import annotations

import types

import numpy as np
import pytest
import torch

from swm.config import contact_geometry, env_for, plan_slice
from swm.models import build_model
from swm.models.checkpoint import save
from swm.plan.episodes import episodes, play
from swm.plan.fast import predicted
from swm.plan.learned import LearnedImagination, LearnedPlanner, act_together
from swm.seeding import rng
from swm.sim.env import Tabletop
from swm.state import Layout, advance
from swm.train import model_options

THRESHOLDS = {"eps_xy": 1e-3, "eps_yaw": 1e-2}
FAMILIES = {  # what planning plans on (the config's widths), and a family without a fast path
    "sparse contact": ("sparse", {"mode": "contact", "hidden": 128, "lambda_s": 0.05}),
    "sparse global": ("sparse", {"mode": "global", "hidden": 128, "lambda_s": 0.2}),
    "dense": ("dense", {"hidden": 256, **THRESHOLDS}),
    "dense residual": ("dense", {"hidden": 256, "residual": True, **THRESHOLDS}),
    "oc": ("oc", {"hidden": 64, **THRESHOLDS}),
}


def fresh(study, name: str):
    kind, options = FAMILIES[name]
    torch.manual_seed(0)
    geometry = contact_geometry(study) if options.get("mode") == "contact" else {}
    return build_model(kind, 3, {**options, **geometry}).eval()


def table(study, episode: int) -> Tabletop:
    env = env_for(study, 3)
    scene = Tabletop(3, env, env["layout"])
    scene.reset(rng(1000 + episode, 3, "planning-layout"))
    return scene


CLOSE = 1e-5  # metres / radians: a fast path's float rounding, far below any move a model predicts


def imagined_both_ways(model, starts: np.ndarray, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The imagination through the family's fast path, and through `predict`."""
    fast, slow = LearnedImagination(model, 0.04, 0.26), LearnedImagination(model, 0.04, 0.26)
    slow.model_step = predicted(model)
    return fast.imagine(starts, actions), slow.imagine(starts, actions)


@pytest.mark.parametrize("name", FAMILIES)
def test_the_fast_imagination_gives_the_numbers_of_predict(study, name):
    model = fresh(study, name)
    starts = np.stack([table(study, i).state() for i in range(4)]).repeat(16, axis=0)  # 64 sequences
    actions = rng(3, 3, "test-actions").uniform(-1.5, 1.5, size=(64, 6, 2))
    imagined, predicted_states = imagined_both_ways(model, starts, actions)
    np.testing.assert_allclose(imagined, predicted_states, rtol=0, atol=CLOSE)
    with torch.no_grad():  # the first step is `advance` of `predict`, as the planner imagined before
        start, first = torch.as_tensor(starts, dtype=torch.float32), torch.as_tensor(actions[:, 0], dtype=torch.float32)
        step = advance(start, first, model.predict(start, first)[0], step=0.04, limit=0.26)
    np.testing.assert_allclose(imagined[:, 0], step.double().numpy(), rtol=0, atol=CLOSE)
    assert np.abs(np.diff(imagined[:, :, 2:11], axis=1)).max() > 1e-3  # the model moves boxes: poses are its


@pytest.mark.parametrize("n", [1, 2])
def test_the_contact_fast_path_holds_at_other_object_counts(study, n):
    torch.manual_seed(0)
    _, options = FAMILIES["sparse contact"]
    model = build_model("sparse", n, {**options, **contact_geometry(study)}).eval()
    pusher, poses, velocities, goal = Layout(3).split(np.stack([table(study, i).state() for i in range(3)]))
    starts = Layout(n).join(pusher, poses[:, :n], velocities[:, :n], goal).repeat(8, axis=0)  # the first n boxes
    actions = rng(4, n, "test-actions").uniform(-1.5, 1.5, size=(24, 5, 2))
    imagined, predicted_states = imagined_both_ways(model, starts, actions)
    np.testing.assert_allclose(imagined, predicted_states, rtol=0, atol=CLOSE)
    assert np.abs(np.diff(imagined[..., 2 : 2 + 3 * n], axis=1)).max() > 1e-3


def small_cem(cfg: dict) -> dict:
    cem = {"horizon": 5, "samples": 32, "iterations": 2, "elite_fraction": 0.1, "init_std": 0.6, "min_std": 0.05}
    return {**cfg, "planning": {**cfg["planning"], "cem": cem, "max_steps": 3}}


def test_an_episodes_actions_do_not_depend_on_the_episodes_beside_it(study):
    model = fresh(study, "sparse contact")
    cfg = small_cem(plan_slice(study, "sparse_contact"))

    def actions(played: list[int]) -> dict[int, np.ndarray]:
        envs = {i: table(study, i) for i in played}
        planners = [LearnedPlanner(envs[i], model, cfg, rng(1000 + i, 3, "planning-actions", 0)) for i in played]
        taken = []
        for _ in range(3):
            chosen = act_together(planners)
            for i, action in zip(played, chosen):
                envs[i].step(action)
            taken.append(chosen)
        return dict(zip(played, np.swapaxes(taken, 0, 1)))

    together = actions([0, 1, 2])
    for alone in ([1], [2, 0]):
        for i, taken in actions(alone).items():
            np.testing.assert_array_equal(taken, together[i])
    assert not np.allclose(together[0], together[1])  # episodes plan apart


class Countdown:
    """An env that succeeds at its ``left``-th step."""

    def __init__(self, left: int):
        self.left = left

    def success(self) -> bool:
        return self.left == 0

    def step(self, action) -> bool:
        self.left -= 1
        return self.success()


def test_finished_episodes_drop_out_of_the_lockstep(study):
    rounds = []

    def act_together(choosers):
        rounds.append(list(choosers))
        return [np.zeros(2)] * len(choosers)

    envs = [Countdown(left) for left in (2, 0, 5, 1)]
    outcomes = play(envs, ["a", "b", "c", "d"], act_together, max_steps=4)
    assert rounds == [["a", "c", "d"], ["a", "c"], ["c"], ["c"]]
    assert [(success, steps) for success, steps, _ in outcomes] == [(True, 2), (True, 0), (False, 4), (True, 1)]
    assert [len(seconds) for _, _, seconds in outcomes] == [2, 0, 4, 1]


def test_a_jobs_episodes_play_as_they_do_alone_and_again_the_same(study, tmp_path):
    cfg = small_cem(plan_slice(study, "sparse_contact"))
    spec = study["planning"]["models"]["sparse_contact"]
    torch.manual_seed(0)
    model = build_model("sparse", 3, model_options(spec, study["labels"], 3, None, contact_geometry(study)))
    save(tmp_path / "model.pt", model.eval(), {"verb": "test"})

    def rows(first: int, stop: int) -> dict:
        args = types.SimpleNamespace(
            condition="sparse_contact", seed=0, episodes=(first, stop), checkpoint=str(tmp_path / "model.pt")
        )
        return episodes(args, cfg)[0]

    job = rows(0, 3)
    alone = [rows(i, i + 1) for i in range(3)]
    assert job == {key: [value for one in alone for value in one[key]] for key in job}
    assert rows(0, 3) == job
    assert len(set(job["final_distance"])) == 3
