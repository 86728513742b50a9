import math

import mujoco
import numpy as np
import pytest

from swm.config import env_for
from swm.sim.env import tilt_from_quat, LayoutError, Tabletop, yaw_from_quat
from swm.state import Layout, poses_of, state_dim
from swm.sim.policies import scripted_action


def make_env(study, n):
    env_cfg = env_for(study, n)
    return Tabletop(n, env_cfg, env_cfg["layout"])


@pytest.mark.parametrize("n", [3, 5, 8])
def test_layout_rules_hold_on_many_seeds(study, n):
    env = make_env(study, n)
    layout, start, goal = env.layout, np.array(env.cfg["pusher"]["start"]), env.goal
    for seed in range(150):
        env.reset(np.random.default_rng(seed))
        poses = poses_of(env.state())
        xy = poses[:, :2]
        assert np.all(np.abs(xy) <= layout["bound"] + 1e-12)
        assert np.all(np.linalg.norm(xy - start, axis=1) >= layout["clearance"])
        assert np.all(np.linalg.norm(xy - goal, axis=1) >= layout["clearance"])
        gaps = np.linalg.norm(xy[:, None] - xy[None], axis=-1)[np.triu_indices(n, 1)]
        assert np.all(gaps > layout["separation"])
        assert np.all(np.abs(poses[:, 2]) <= math.pi)
        assert np.allclose(env.pusher_xy(), start) and np.allclose(env.data.ctrl, start)


def test_layout_failure_is_a_clear_error(study):
    cfg = env_for(study, 8)
    impossible = {**cfg["layout"], "separation": 0.5, "max_tries": 50}
    env = Tabletop(8, cfg, impossible)
    with pytest.raises(
        LayoutError,
        match=r"could not place box \d of 8 in 50 tries .*: loosen config key env\.layout\.by_count for n=8$",
    ):
        env.reset(np.random.default_rng(0))


def test_state_layout_and_yaw_on_hand_set_pose(study):
    n = 3
    env = make_env(study, n)
    env.reset(np.random.default_rng(0))
    d = env.data
    yaw = 2.5
    adr = env.model.joint("box1").qposadr[0]
    d.qpos[adr : adr + 7] = [0.05, -0.07, 0.105, math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]
    vadr = env.model.joint("box1").dofadr[0]
    d.qvel[vadr : vadr + 6] = [0.1, -0.2, 0.03, 0.4, -0.5, 0.6]
    d.qpos[env.model.joint("pusher_x").qposadr[0]] = 0.11
    d.qpos[env.model.joint("pusher_y").qposadr[0]] = -0.13
    mujoco.mj_forward(env.model, d)
    s = env.state()
    assert s.shape == (state_dim(n),) == (31,)
    pusher, poses, velocities, goal = Layout(n).split(s)
    assert np.allclose(pusher, [0.11, -0.13])
    assert np.allclose(poses[1], [0.05, -0.07, yaw])
    assert np.allclose(goal, study["env"]["goal"])
    expected = np.zeros(6)
    mujoco.mj_objectVelocity(env.model, d, mujoco.mjtObj.mjOBJ_BODY, env.model.body("box1").id, expected, 0)
    assert np.allclose(velocities[1], expected)


def test_yaw_formula_across_the_circle():
    for yaw in np.linspace(-math.pi + 1e-6, math.pi - 1e-6, 17):
        quat = np.array([math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)])
        assert yaw_from_quat(quat) == pytest.approx(yaw)


def test_tilt_is_the_angle_of_the_z_axis_from_upright_whatever_the_yaw():
    for yaw in (0.0, 1.0, -2.5):
        for tilt in (0.0, 0.2, math.pi / 2, 3.0):
            turn = np.array([math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)])  # about z, then tipped about x
            tip = np.array([math.cos(tilt / 2), math.sin(tilt / 2), 0, 0])
            w1, x1, y1, z1 = turn
            w2, x2, y2, z2 = tip
            quat = np.array(
                [
                    w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                    w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                    w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                    w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
                ]
            )
            assert tilt_from_quat(quat) == pytest.approx(tilt, abs=1e-7)


def test_generated_steps_carry_each_boxs_tilt_at_both_ends(study):
    from swm.config import generation
    from swm.data.generate import generate

    table = generate(3, generation(study, 3, [{"policy": "scripted", "seed": 0, "episodes": 2, "max_steps": 30}]))
    tilt, after = (np.asarray(table.column(c).to_pylist()) for c in ("tilt", "next_tilt"))
    assert tilt.shape == after.shape == (table.num_rows, 3) and (tilt >= 0).all()
    assert tilt[0].max() < 1e-6  # the layout places every box flat
    same_episode = np.asarray(table.column("episode").to_pylist())
    follows = same_episode[1:] == same_episode[:-1]
    assert np.allclose(after[:-1][follows], tilt[1:][follows])  # one step's after is the next one's before


def test_step_applies_the_action_rule(study):
    env = make_env(study, 3)
    env.reset(np.random.default_rng(1))
    start = env.pusher_xy()
    env.step(np.array([5.0, -0.5]))  # first component clipped to 1
    assert np.allclose(env.data.ctrl, start + 0.04 * np.array([1.0, -0.5]))
    env.data.qpos[env.model.joint("pusher_x").qposadr[0]] = 0.25
    env.step(np.array([1.0, 0.0]))
    assert env.data.ctrl[0] == pytest.approx(0.26)  # target clipped to the range
    assert env.steps == 2


def test_scripted_policy_pushes_box_to_goal(study):
    env = make_env(study, 3)
    wins = 0
    for seed in range(10):
        env.reset(np.random.default_rng(seed))
        for _ in range(100):
            if env.step(scripted_action(env.pusher_xy(), env.box_xy(0), env.goal, study["policies"]["scripted"])):
                wins += 1
                break
    assert wins >= 8
