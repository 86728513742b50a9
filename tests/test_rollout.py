"""Rollout on whole trajectories: horizon 1 is the one-step evaluation (upright boxes too), no-op is exact."""

import numpy as np
import pytest

from conftest import eval_args, evaluated, swm_cli
from swm.config import generation
from swm.data import transitions
from swm.data.generate import episode_columns, generate, to_table
from swm.io import write_parquet
from swm.models import build_model
from swm.models.checkpoint import save
from swm.state import Layout, changed_mask, pose_change, poses_of, wrap_angle

HORIZON = 6


@pytest.fixture(scope="module")
def heldout(study, tmp_path_factory):
    """Eight real scripted episodes, whole, and a noop and a dense checkpoint."""
    root = tmp_path_factory.mktemp("rollout")
    stream = {"policy": "scripted", "episodes": 8, "max_steps": 30, "seed": 7}
    write_parquet(
        root / "episodes.parquet", generate(3, generation(study, 3, [stream])), transitions.KIND, {"verb": "test"}
    )
    for kind, options in (("noop", {}), ("dense", {"eps_xy": 1e-3, "eps_yaw": 1e-2})):
        save(root / f"{kind}.pt", build_model(kind, 3, options).eval(), {"verb": "test"}, name=kind, best_epoch=0)
    return root


def rollout(study, root, model, data="episodes.parquet"):
    cfg = {"horizon": HORIZON, "subset": "all", "upright_tilt_deg": 10}
    cfg |= {k: study["labels"][k] for k in ("eps_xy", "eps_yaw")}
    return evaluated(root, "rollout", f"{model}.pt", data, cfg, f"rollout_{model}_{data}.json")


@pytest.mark.parametrize("model", ["noop", "dense"])
def test_horizon_one_is_the_one_step_evaluation_of_the_same_transitions(study, heldout, model):
    # `split` only labels the metric file and must be one of config's splits; the data is held-out episodes
    onestep = evaluated(
        heldout,
        "onestep",
        f"{model}.pt",
        "episodes.parquet",
        {"split": "test", "subset": "all", "upright_tilt_deg": 10},
        f"onestep_{model}.json",
    )
    first = rollout(study, heldout, model)
    assert first["horizon"] == list(range(1, HORIZON + 1)) and first["starts"][0] == onestep["transitions"]
    for key in ("overall", "changed", "unchanged"):
        assert first["l2"][key][0] == onestep["l2"][key], key
        assert first["l2_unwrapped_yaw"][key][0] == onestep["l2_unwrapped_yaw"][key], key
        assert first["l2_upright"][key][0] == onestep["l2_upright"][key], key
    assert first["l2"]["mover"][0] == onestep["l2"]["changed"]  # one step: moved from the start = changed


def test_copying_every_object_errs_by_exactly_the_movers_displacement(study, heldout):
    got = rollout(study, heldout, "noop")
    table = transitions.read(heldout / "episodes.parquet")
    episode = transitions.column(table, "episode")
    state, next_state = (transitions.column(table, c) for c in ("state", "next_state"))
    eps = study["labels"]["eps_xy"], study["labels"]["eps_yaw"]
    for h in range(1, HORIZON + 1):  # by hand, one start at a time
        movers, static, starts = [], [], 0
        for t in range(len(episode)):
            if t + h - 1 >= len(episode) or episode[t + h - 1] != episode[t]:
                continue
            starts += 1
            start, truth = poses_of(state[t]), poses_of(next_state[t + h - 1])
            moved = changed_mask(pose_change(start, truth), *eps)
            gap = start - truth
            gap[:, 2] = wrap_angle(gap[:, 2])
            error = np.linalg.norm(gap, axis=-1)
            movers += error[moved].tolist()
            static += error[~moved].tolist()
        assert got["starts"][h - 1] == starts
        assert got["l2"]["mover"][h - 1] == pytest.approx(np.mean(movers), rel=1e-5)
        assert max(static) < 2e-2 and got["l2"]["static"][h - 1] == pytest.approx(np.mean(static), rel=1e-4, abs=1e-7)


def test_nothing_moves_so_no_op_is_exact(study, heldout):
    layout = Layout(3)
    rng = np.random.default_rng(0)
    still = np.tile(rng.uniform(-0.2, 0.2, layout.dim), (12, 1))  # 11 steps of a scene that never moves
    columns = episode_columns(
        0,
        "scripted",
        still,
        rng.uniform(-1, 1, (11, 2)),
        np.zeros(11, bool),
        {"labels": study["labels"], "fingerprint_decimals": 4},
        np.zeros((12, 3)),
    )
    write_parquet(heldout / "still.parquet", to_table([columns], 3), transitions.KIND, {"verb": "test"})
    got = rollout(study, heldout, "noop", "still.parquet")
    assert got["starts"] == [11 - k for k in range(HORIZON)]
    assert got["l2"]["overall"] == [0.0] * HORIZON and got["l2"]["mover"] == [None] * HORIZON


def test_rows_that_are_not_whole_episodes_are_refused(study, heldout):
    table = transitions.read(heldout / "episodes.parquet")
    shuffled = table.take(np.random.default_rng(1).permutation(table.num_rows))
    write_parquet(heldout / "shuffled.parquet", shuffled, transitions.KIND, {"verb": "test"})
    cfg = {"horizon": 2, "subset": "all", "eps_xy": 1e-3, "eps_yaw": 1e-2, "upright_tilt_deg": 10}
    done = swm_cli(heldout, *eval_args("rollout", "noop.pt", "shuffled.parquet", cfg, "x.json"), check=False)
    assert done.returncode == 1 and "shuffled.parquet: rows are not whole episodes" in done.stderr
    assert not (heldout / "x.json").exists()
