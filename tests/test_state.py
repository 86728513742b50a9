"""swm.state: the layout, angle wrapping, deltas and masks, and the analytic step."""

import math

import numpy as np
import pytest
import torch

from swm.config import env_for
from swm.sim.env import Tabletop
from swm.state import (
    Layout,
    advance,
    changed_mask,
    goal_distance,
    object_count,
    pose_delta,
    poses_of,
    pusher_target,
    reward,
    state_dim,
    wrap_angle,
)


@pytest.mark.parametrize("n,dim", [(1, 13), (3, 31), (5, 49), (8, 76), (12, 112)])
def test_layout_widths_and_slices_tile_the_state(n, dim):
    layout = Layout(n)
    assert state_dim(n) == layout.dim == dim and object_count(dim) == n
    parts = [layout.pusher, layout.poses, layout.velocities, layout.goal]
    covered = [i for part in parts for i in range(dim)[part]]
    assert covered == list(range(dim))  # in order, no gap, no overlap
    assert [len(range(dim)[p]) for p in parts] == [2, 3 * n, 6 * n, 2]


@pytest.mark.parametrize("width", [0, 12, 14, 30, 32])
def test_a_width_that_is_no_layout_is_refused(width):
    with pytest.raises(ValueError, match=f"state width {width}"):
        object_count(width)


@pytest.mark.parametrize("as_tensor", [False, True])
def test_split_and_join_round_trip(as_tensor):
    n = 3
    state = np.arange(2 * 5 * state_dim(n), dtype=np.float64).reshape(2, 5, state_dim(n))
    state = torch.from_numpy(state) if as_tensor else state
    layout = Layout.of(state)
    pusher, poses, velocities, goal = layout.split(state)
    assert tuple(poses.shape) == (2, 5, n, 3) and tuple(velocities.shape) == (2, 5, n, 6)
    assert poses[1, 2, 1].tolist() == state[1, 2, 5:8].tolist()  # box 1 is columns 2+3 .. 2+6
    assert velocities[0, 0, 0].tolist() == state[0, 0, 11:17].tolist()
    assert goal[0, 0].tolist() == state[0, 0, -2:].tolist()
    again = layout.join(pusher, poses, velocities, goal)
    assert type(again) is type(state) and (again == state).all()
    with pytest.raises(ValueError, match="does not match N=5"):
        Layout(5).split(state)


@pytest.mark.parametrize("as_tensor", [False, True])
def test_wrap_angle_at_and_beyond_pi(as_tensor):
    x = [math.pi, -math.pi, 3 * math.pi, -3.5 * math.pi, 1.5 * math.pi, 7.0, 0.0, 100.0]
    expected = [
        -math.pi,
        -math.pi,
        -math.pi,
        0.5 * math.pi,
        -0.5 * math.pi,
        7.0 - 2 * math.pi,
        0.0,
        100.0 - 32 * math.pi,
    ]
    got = wrap_angle(torch.tensor(x, dtype=torch.float64) if as_tensor else np.array(x))
    assert np.allclose(np.asarray(got), expected, rtol=0, atol=1e-12)
    dense = np.linspace(-50, 50, 100001)
    w = np.asarray(wrap_angle(torch.from_numpy(dense) if as_tensor else dense))
    assert np.all(w >= -math.pi) and np.all(w < math.pi)


@pytest.mark.parametrize("as_tensor", [False, True])
def test_wrap_angle_never_returns_plus_pi(as_tensor):
    # just below -pi and just below 0: (x + pi) mod 2pi rounds onto 2pi, the plain formula's +pi
    xs = [np.nextafter(-math.pi, -4.0), -1e-17, np.nextafter(-3 * math.pi, -10.0)]
    for x in xs:
        w = wrap_angle(torch.tensor(x, dtype=torch.float64) if as_tensor else np.float64(x))
        assert -math.pi <= float(w) < math.pi, x
    if as_tensor:
        w = wrap_angle(torch.tensor([-1e-9, math.pi], dtype=torch.float32))
        assert bool((w < math.pi).all())


def state_with_poses(poses):
    layout = Layout(len(poses))
    s = np.zeros(layout.dim)
    s[layout.poses] = np.ravel(poses)
    return s


@pytest.mark.parametrize("as_tensor", [False, True])
def test_deltas_and_masks_on_hand_made_transitions(as_tensor):
    before = state_with_poses([[0.0, 0.0, 3.13], [0.1, 0.1, 3.14], [0.2, 0.0, 0.0], [0.0, 0.2, 0.0]])
    after = state_with_poses([[0.0, 0.0, -3.13], [0.1, 0.1, -3.14], [0.2009, 0.0, 0.0], [0.0, 0.2011, 0.0]])
    if as_tensor:
        before, after = torch.from_numpy(before), torch.from_numpy(after)
    delta = pose_delta(before, after)
    # across ±π the short way round: 2π − 6.26 and 2π − 6.28
    assert np.allclose(np.asarray(delta[:, 2]), [2 * math.pi - 6.26, 2 * math.pi - 6.28, 0, 0])
    assert changed_mask(delta, eps_xy=1e-3, eps_yaw=1e-2).tolist() == [True, False, False, True]


def test_reward_is_minus_the_target_box_distance_to_the_goal():
    state = state_with_poses([[0.1, 0.2, 0.0], [0.0, 0.0, 0.0]])
    state[Layout(2).goal] = [0.4, 0.6]
    assert goal_distance(state) == pytest.approx(0.5) and reward(state) == pytest.approx(-0.5)


def test_pusher_target_clips_the_action_and_the_range():
    pusher = np.array([[0.0, 0.0], [0.25, -0.25]])
    action = np.array([[5.0, -0.5], [1.0, -1.0]])
    assert pusher_target(pusher, action, 0.04, 0.26).tolist() == [[0.04, -0.02], [0.26, -0.26]]
    torch_target = pusher_target(torch.from_numpy(pusher), torch.from_numpy(action), 0.04, 0.26)
    assert torch_target.tolist() == [[0.04, -0.02], [0.26, -0.26]]


def test_advance_moves_the_pusher_as_the_env_step_does(study):
    """One real step: the env's actuator target is exactly ``advance``'s pusher; the rest
    of the state is the given poses, the old velocities and the goal."""
    cfg = env_for(study, 3)
    env = Tabletop(3, cfg, cfg["layout"])
    env.reset(np.random.default_rng(0))
    rng = np.random.default_rng(1)
    step, limit = cfg["action_scale"], cfg["pusher"]["range"]
    for _ in range(40):
        before, action = env.state(), rng.uniform(-1.5, 1.5, size=2)
        env.step(action)
        after = env.state()
        imagined = advance(before, action, poses_of(after), step=step, limit=limit)
        layout = Layout(3)
        assert np.array_equal(imagined[layout.pusher], env.data.ctrl)  # the target the env step wrote
        assert np.array_equal(imagined[layout.poses], after[layout.poses])
        assert np.array_equal(imagined[layout.velocities], before[layout.velocities])
        assert np.array_equal(imagined[layout.goal], before[layout.goal])
        # the real pusher heads for that target (it lags: the actuator does not reach it in one step)
        planned, moved = imagined[layout.pusher] - before[layout.pusher], after[layout.pusher] - before[layout.pusher]
        if np.linalg.norm(planned) > 1e-3:
            assert planned @ moved > 0
    batch = torch.from_numpy(np.stack([before, after]))
    actions = torch.tensor([[1.0, 0.0], [0.0, -1.0]], dtype=torch.float64)
    out = advance(batch, actions, poses_of(batch), step=step, limit=limit)
    assert torch.equal(out[:, :2], pusher_target(batch[:, :2], actions, step, limit))
    assert torch.equal(out[:, 2:], batch[:, 2:])
