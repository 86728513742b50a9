import numpy as np

from swm.data.labels import fingerprint, hard_mask
from swm.state import changed_mask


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
