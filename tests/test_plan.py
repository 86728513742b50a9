"""The planner (docs/definitions.md#planning): CEM, its warm start and bounds, the learned imagination and the
true-simulator oracle against the real environment."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from swm.config import env_for
from swm.models import build_model
from swm.plan.cem import CEM, Cost, RecedingHorizon, shifted
from swm.plan.learned import LearnedImagination
from swm.plan.oracle import Oracle, freeze_after_success
from swm.seeding import rng
from swm.sim.env import Tabletop
from swm.state import Layout, goal_distance, pusher_target

TARGET = np.array([0.3, -0.5])


def quadratic(sequences: np.ndarray) -> np.ndarray:
    return ((sequences - TARGET) ** 2).sum(axis=(1, 2))


def identity(actions: np.ndarray) -> np.ndarray:
    return actions


def cem(**overrides) -> CEM:
    return CEM(
        **{
            "horizon": 3,
            "samples": 256,
            "iterations": 3,
            "elite_fraction": 0.1,
            "init_std": 0.6,
            "min_std": 0.05,
            **overrides,
        }
    )


def test_elites_are_the_rounded_up_fraction():
    assert cem().elites == 26


def test_cem_finds_the_minimum_of_a_quadratic_in_a_few_iterations():
    warm = np.zeros((3, 2))
    _, one = cem(iterations=1).plan(identity, quadratic, warm, np.random.default_rng(0))
    best, mean = cem(iterations=5).plan(identity, quadratic, warm, np.random.default_rng(0))
    assert np.abs(mean - TARGET).max() < 0.05
    assert quadratic(mean[None])[0] < quadratic(one[None])[0] / 10  # refits converge, not luck
    assert quadratic(best[None])[0] < quadratic(warm[None])[0] / 10


def test_samples_are_clipped_to_the_action_bounds():
    seen = []

    def recording(actions):
        seen.append(actions.copy())
        return actions

    cem().plan(recording, quadratic, np.full((3, 2), 0.9), np.random.default_rng(1))
    samples = np.concatenate(seen)
    assert samples.min() >= -1.0 and samples.max() <= 1.0
    assert (samples == 1.0).any()  # mean 0.9, std 0.6: many draws were clipped, not redrawn


def test_receding_horizon_executes_the_best_first_action_and_warm_starts_from_the_shifted_mean():
    planner = RecedingHorizon(cem(), Cost(3.0, 0.3), np.random.default_rng(2))
    best, mean = cem().plan(identity, quadratic, np.zeros((3, 2)), np.random.default_rng(2))
    planner.cost = quadratic
    action = planner.act(identity)
    np.testing.assert_array_equal(action, best[0])
    np.testing.assert_array_equal(planner.warm, np.concatenate([mean[1:], np.zeros((1, 2))]))
    np.testing.assert_array_equal(shifted(np.array([[1.0, 2.0], [3.0, 4.0]])), [[3.0, 4.0], [0.0, 0.0]])


def states_with_box0(xy: np.ndarray, pusher: np.ndarray, n: int = 3) -> np.ndarray:
    """States [P, H, D] with box 0 at ``xy`` [P, H, 2], the pusher at ``pusher``, goal (0.18, 0.18)."""
    lead = xy.shape[:-1]
    poses = np.zeros((*lead, n, 3))
    poses[..., 0, :2] = xy
    return Layout(n).join(
        np.broadcast_to(pusher, (*lead, 2)), poses, np.zeros((*lead, n, 6)), np.broadcast_to([0.18, 0.18], (*lead, 2))
    )


def test_cost_is_mean_distance_plus_terminal_and_proximity_terms():
    xy = np.array([[[0.18, 0.28], [0.18, 0.18]]])  # 0.1 m off, then at the goal
    states = states_with_box0(xy, np.array([0.18, 0.08]))
    expected = (0.1 + 0.0) / 2 + 3.0 * 0.0 + 0.3 * (0.2 + 0.1) / 2
    assert Cost(3.0, 0.3)(states)[0] == pytest.approx(expected)


def test_a_successful_candidate_stays_at_its_success_pose():
    path = np.linspace([0.0, 0.0], [0.3, 0.3], 6)[None]  # passes the goal at step 3 and moves on
    states = states_with_box0(path, np.zeros(2))
    frozen = freeze_after_success(states, 0.05)
    first = int(np.argmax(goal_distance(states[0]) < 0.05))
    assert 0 < first < 5
    np.testing.assert_array_equal(frozen[0, : first + 1], states[0, : first + 1])
    assert (frozen[0, first:] == states[0, first]).all()


def warm_tabletop(study) -> Tabletop:
    """The planning table, a few steps in; built the same way twice it is in the same state."""
    env = env_for(study, 3)
    table = Tabletop(3, env, env["layout"])
    table.reset(rng(1000, 3, "planning-layout"))
    for _ in range(3):
        table.step([0.3, 1.0])  # moving, with contacts ahead: warm starts and velocities matter
    return table


@pytest.fixture
def tabletop(study) -> Tabletop:
    return warm_tabletop(study)


def test_the_oracle_imagines_what_stepping_the_real_environment_gives(study, tabletop):
    actions = rng(0, 3, "test-actions").uniform(-1, 1, size=(4, 10, 2))
    actions[:, :, 1] = 1.0  # push up, into the boxes
    with Oracle(tabletop, threads=2) as oracle:
        imagined = oracle.imagine(actions)
    for p in range(len(actions)):
        real_table = warm_tabletop(study)  # the same start, stepped for real
        real = []
        for a in actions[p]:
            real_table.step(a)
            real.append(real_table.state())
        np.testing.assert_allclose(imagined[p], np.array(real), atol=1e-6, rtol=0)
    assert not np.allclose(imagined[0, -1], imagined[1, -1])  # candidates differ


def test_the_oracle_freezes_a_candidate_from_its_success_on(tabletop):
    adr = tabletop.model.joint("box0").qposadr[0]
    tabletop.data.qpos[adr : adr + 2] = tabletop.goal + [0.03, -0.03]  # inside the success radius
    mujoco.mj_forward(tabletop.model, tabletop.data)
    with Oracle(tabletop, threads=1) as oracle:
        imagined = oracle.imagine(rng(1, 3, "test-actions").uniform(-1, 1, size=(3, 5, 2)))
    assert (goal_distance(imagined[:, 0]) < 0.05).all()
    assert (imagined[:, 1:] == imagined[:, :1]).all()


def test_learned_imagination_moves_the_pusher_analytically_and_holds_velocities(tabletop):
    noop = build_model("noop", 3)
    state = tabletop.state()
    actions = rng(2, 3, "test-actions").uniform(-1.5, 1.5, size=(5, 4, 2))
    imagined = LearnedImagination(noop, 0.04, 0.26).imagine(state, actions)
    layout = Layout(3)
    pusher = np.broadcast_to(state[layout.pusher], (5, 2))
    for h in range(4):
        pusher = pusher_target(pusher, actions[:, h], 0.04, 0.26)
        np.testing.assert_allclose(imagined[:, h, layout.pusher], pusher, atol=1e-6)
    for part in (layout.poses, layout.velocities, layout.goal):  # no-op poses; held velocities; the goal
        np.testing.assert_allclose(
            imagined[..., part], np.broadcast_to(state[part], (5, 4, part.stop - part.start)), atol=1e-6
        )
    assert np.abs(state[layout.velocities]).max() > 1e-3  # the held velocities are not trivially zero
