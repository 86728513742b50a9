import math

import numpy as np

from swm.data.labels import changed_mask, fingerprint, hard_mask, pose_delta, wrap_angle


def state_with_poses(poses):
    n = len(poses)
    s = np.zeros(4 + 9 * n)
    s[2 : 2 + 3 * n] = np.ravel(poses)
    return s


def test_wrap_angle_range():
    x = np.array([-math.pi, math.pi, 3 * math.pi, -3.5 * math.pi, 0.0])
    w = wrap_angle(x)
    assert np.all((w >= -math.pi) & (w < math.pi))
    assert np.allclose(w, [-math.pi, -math.pi, -math.pi, 0.5 * math.pi, 0.0])


def test_deltas_and_masks_on_hand_made_transitions():
    before = state_with_poses([[0.0, 0.0, 3.13], [0.1, 0.1, 3.14], [0.2, 0.0, 0.0], [0.0, 0.2, 0.0]])
    after = state_with_poses([[0.0, 0.0, -3.13], [0.1, 0.1, -3.14], [0.2009, 0.0, 0.0], [0.0, 0.2011, 0.0]])
    delta = pose_delta(before, after, 4)
    # across ±π the short way round: 2π − 6.26 and 2π − 6.28
    assert np.allclose(delta[:, 2], [2 * math.pi - 6.26, 2 * math.pi - 6.28, 0, 0])
    changed = changed_mask(delta, eps_xy=1e-3, eps_yaw=1e-2)
    assert changed.tolist() == [True, False, False, True]


def test_hard_filter_needs_a_big_move_and_a_change():
    delta = np.zeros((3, 2, 3))
    delta[0, 1, 0] = 0.025  # big move
    delta[1, 0, 0] = 0.015  # changed, but small
    changed = changed_mask(delta, 1e-3, 1e-2)
    assert hard_mask(delta, changed, 0.02).tolist() == [True, False, False]


def test_fingerprint_rounds_and_ignores_signed_zero():
    poses = np.array([[0.1, -0.00001, 1.0], [0.2, 0.3, -2.0]])
    assert fingerprint(poses, 4) == fingerprint(poses + 1e-7, 4)
    assert fingerprint(poses, 4) == fingerprint(np.where(poses == -0.00001, 0.0, poses), 4)
    assert fingerprint(poses, 4) != fingerprint(poses + np.array([[0, 0, 2e-4], [0, 0, 0]]), 4)
