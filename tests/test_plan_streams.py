"""Planning episodes under the released code's layout and action streams beside ours
(swm.plan.authors), and the layout difficulty every episode row records."""

from __future__ import annotations

import types

import numpy as np
import pyarrow as pa
import pytest

from swm.config import env_for, plan_slice
from swm.plan import authors
from swm.plan.episodes import ROW_SCHEMA, episodes
from swm.plan.stats import summary
from swm.seeding import rng
from swm.sim.env import Tabletop


def play(study, name: str, first: int = 0, stop: int = 20) -> dict:
    """The episode rows of config condition ``name``, played as its `plan` job would."""
    args = types.SimpleNamespace(condition=name, seed=0, episodes=(first, stop), checkpoint=None)
    return episodes(args, plan_slice(study, name))[0]


def test_the_authors_layouts_draw_a_box_yaw_once_after_its_spot_is_free(study):
    env = env_for(study, 3)
    table = authors.AuthorsTabletop(3, env, env["layout"])
    start = np.asarray(env["pusher"]["start"])
    placed = table.sample_layout(authors.layout_rng(1000), start)
    # by hand: per box, x and y until free, then one yaw draw
    draws, expected = np.random.default_rng(1000), []
    for _ in range(3):
        while True:
            x, y = draws.uniform(-0.18, 0.18, size=2)
            free = (
                np.hypot(x, y + 0.22) >= 0.1
                and np.hypot(x - 0.18, y - 0.18) >= 0.1
                and all(np.hypot(x - px, y - py) > 0.12 for px, py, _ in expected)
            )
            if free:
                break
        expected.append((x, y, draws.uniform(-np.pi, np.pi)))
    np.testing.assert_allclose(placed, expected, rtol=0, atol=0)
    ours = Tabletop(3, env, env["layout"]).sample_layout(np.random.default_rng(1000), start)
    assert not np.allclose(ours, placed)  # ours draws a yaw on every try: another layout from the same seed


def test_random_under_the_authors_streams_replays_the_papers_random_row(study):
    """The paper's random baseline (3/20, final distance 0.281, 21.7 steps on success) is
    these episodes: layouts 1006, 1013 and 1016 succeed; our own streams solve none."""
    rows = play(study, "random_authors")
    won = [layout for layout, ok in zip(rows["layout_seed"], rows["success"]) if ok]
    assert won == [1006, 1013, 1016]
    assert [s for s, ok in zip(rows["steps"], rows["success"]) if ok] == [33, 18, 14]
    assert np.mean(rows["final_distance"]) == pytest.approx(0.281, abs=0.001)
    ours = play(study, "random")
    assert not any(ours["success"]) and ours["layout_seed"] == rows["layout_seed"]


def test_every_episode_records_box0s_initial_distance_to_the_goal(study):
    rows = play(study, "scripted", 3, 5)
    env = env_for(study, 3)
    table = Tabletop(3, env, env["layout"])
    for layout, initial in zip(rows["layout_seed"], rows["initial_distance"]):
        table.reset(rng(layout, 3, "planning-layout"))
        assert initial == float(np.linalg.norm(table.box_xy(0) - table.goal))
    assert all(0.1 <= d for d in rows["initial_distance"])  # the layout keeps boxes clear of the goal
    metrics = summary(pa.table(rows, schema=ROW_SCHEMA))
    assert metrics["initial_distance"] == pytest.approx(np.mean(rows["initial_distance"]))
    assert metrics["per_episode"]["initial_distance"] == rows["initial_distance"]
    assert metrics["successes"] == sum(rows["success"]) and metrics["success"] == metrics["successes"] / 2


def test_planstats_names_an_episode_file_without_a_column(tmp_path, study):
    from swm.errors import ArtifactError
    from swm.io import write_parquet
    from swm.plan.episodes import KIND
    from swm.plan.stats import read_episodes

    rows = play(study, "random", 0, 1)
    old = pa.table({k: v for k, v in rows.items() if k != "initial_distance"})
    path = str(tmp_path / "episodes0-1.parquet")
    write_parquet(path, old, KIND, {"verb": "plan"})
    with pytest.raises(ArtifactError, match="episodes0-1.parquet: no column initial_distance"):
        read_episodes([path], "random", 0)


def test_the_released_codes_warm_start_is_the_best_sequence_shifted():
    from swm.errors import PipelineError
    from swm.plan.cem import CEM, RecedingHorizon, shifted

    cem = CEM(horizon=3, samples=64, iterations=2, elite_fraction=0.1, init_std=0.6, min_std=0.05)
    target = np.array([0.3, -0.5])

    def cost(seqs):
        return ((seqs - target) ** 2).sum(axis=(1, 2))

    best, mean = cem.plan(lambda a: a, cost, np.zeros((3, 2)), np.random.default_rng(5))
    assert not np.allclose(best, mean)
    for warm_start, solution in (("best", best), ("mean", mean)):
        planner = RecedingHorizon(cem, cost, np.random.default_rng(5), warm_start)
        np.testing.assert_array_equal(planner.act(lambda a: a), best[0])
        np.testing.assert_array_equal(planner.warm, shifted(solution))
    with pytest.raises(PipelineError, match="planning warm_start is one of mean, best, not 'elite'"):
        RecedingHorizon(cem, cost, np.random.default_rng(5), "elite")
