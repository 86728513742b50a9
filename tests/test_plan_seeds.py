"""Which training seeds a planning condition is played for (swm.plan.perseed): random on our
streams once per training seed, each seed's actions its own draw on the same layouts; the
oracle, scripted and the released code's streams once, the last two because their episodes
are the same at every seed."""

from __future__ import annotations

import types

import numpy as np
import pytest

from swm.codegraph import import_by_name
from swm.config import plan_slice, planning_conditions
from swm.plan import controller_module
from swm.plan import perseed
from swm.plan import episodes as plan_episodes
from swm.plan.episodes import episodes, goal_gap, one_by_one, played
from swm.results.load import Metrics, Record

SEEDS = [0, 1, 2]


def args(name: str, seed: int, first: int, stop: int):
    return types.SimpleNamespace(condition=name, seed=seed, episodes=(first, stop), checkpoint=None)


def rows(study, name: str, seed: int, first: int = 0, stop: int = 3) -> dict:
    """The episode rows of condition ``name`` at training seed ``seed``, as its `plan` job writes them."""
    return episodes(args(name, seed, first, stop), plan_slice(study, name))[0]


def scenes(study, name: str, seed: int, first: int = 0, stop: int = 3) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per episode its `plan` job plays, (the pusher's and every box's xy at the start, the
    same at the end)."""
    cfg = plan_slice(study, name)
    module = import_by_name(controller_module(cfg["condition"]))
    starts = []

    def recording(env):  # `played` asks it once per episode, at reset, before any step
        starts.append(placed(env))
        return goal_gap(env)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(plan_episodes, "goal_gap", recording)
        found = played(range(first, stop), module, one_by_one, args(name, seed, first, stop), cfg)
    return list(zip(starts, [placed(env) for env, _, _ in found]))


def placed(env) -> np.ndarray:
    return np.concatenate([env.pusher_xy(), *(env.box_xy(k) for k in range(env.n))])


def test_the_study_plays_random_per_training_seed_and_the_oracle_scripted_and_authors_streams_once(study):
    conditions = planning_conditions(study)
    played_at = {name: perseed.seeds(SEEDS, c) for name, c in conditions.items()}
    once = {"oracle", "scripted", "random_authors", "scripted_authors"}
    assert {name for name, s in played_at.items() if s == [0]} == once
    assert all(s == SEEDS for name, s in played_at.items() if name not in once)  # random and every model condition
    assert played_at["random"] == SEEDS and played_at["sparse_contact_authors"] == SEEDS
    assert perseed.seeds([3, 4], conditions["oracle"]) == [3]  # once: the first seed of the study


def test_two_training_seeds_draw_different_random_actions_on_the_same_layouts(study):
    zero, one = scenes(study, "random", 0), scenes(study, "random", 1)
    for (start0, end0), (start1, end1) in zip(zero, one):
        np.testing.assert_array_equal(start0, start1)  # the same layout: the pusher and every box
        assert not np.allclose(end0[:2], end1[:2])  # the pusher went elsewhere: another draw of actions
    r0, r1 = rows(study, "random", 0), rows(study, "random", 1)
    assert r0["layout_seed"] == r1["layout_seed"] == [1000, 1001, 1002]
    assert r0["initial_distance"] == r1["initial_distance"]
    assert r0["seed"] == [0] * 3 and r1["seed"] == [1] * 3
    # and episode i's draw is its own: episode 1 played alone is episode 1 of the slice
    assert rows(study, "random", 1, 1, 2)["final_distance"] == r1["final_distance"][1:2]


def test_the_same_training_seed_twice_plays_identical_episodes(study):
    assert rows(study, "random", 2) == rows(study, "random", 2)
    for (s, e), (s2, e2) in zip(scenes(study, "random", 2), scenes(study, "random", 2)):
        np.testing.assert_array_equal(s, s2)
        np.testing.assert_array_equal(e, e2)


@pytest.mark.parametrize("name", ["scripted", "random_authors"])
def test_the_conditions_that_run_once_would_play_the_same_episodes_at_another_seed(study, name):
    """What SEED_FREE declares (swm/plan/baseline.py): scripted is deterministic, and the
    released code seeds episode i's actions by i alone, so a second seed adds no draw."""
    assert not perseed.per_training_seed(planning_conditions(study)[name])
    zero, one = rows(study, name, 0), rows(study, name, 1)
    assert {k: v for k, v in zero.items() if k != "seed"} == {k: v for k, v in one.items() if k != "seed"}
    for (s0, e0), (s1, e1) in zip(scenes(study, name, 0), scenes(study, name, 1)):
        np.testing.assert_array_equal(s0, s1)
        np.testing.assert_array_equal(e0, e1)


def record(name: str, condition: dict, seed: int) -> Record:
    return Record(f"results/metrics/planning/{name}/N3/seed{seed}.json", {"seed": seed, "condition": condition})


def test_the_render_stage_reads_random_per_seed_and_the_oracle_once(study):
    conditions = planning_conditions(study)
    names = ("oracle", "scripted", "random", "random_authors", "sparse_contact")
    m = Metrics(
        {
            ("planning", name, 3): [record(name, conditions[name], s) for s in perseed.seeds(SEEDS, conditions[name])]
            for name in names
        }
    )
    learned = {name: m.learned(name, 3) for name in names}
    assert learned == {
        "oracle": False,
        "scripted": False,
        "random": True,
        "random_authors": False,
        "sparse_contact": True,
    }
    assert [r.seed for r in m.take("planning", "random", 3)] == SEEDS


def test_a_seed_free_entry_naming_no_key_of_its_conditions_fails_naming_its_module(monkeypatch, study):
    from swm import declared
    from swm.declared import DeclarationError

    real = declared.literal
    monkeypatch.setattr(
        declared,
        "literal",
        lambda module, name: [{"gait": "trot"}] if name == "SEED_FREE" else real(module, name),
    )
    with pytest.raises(DeclarationError, match="^swm.plan.baseline: SEED_FREE names gait, not a key of its conditions"):
        perseed.seeds(SEEDS, planning_conditions(study)["random"])
