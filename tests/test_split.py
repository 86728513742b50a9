import numpy as np
import pandas as pd
import pyarrow as pa
import pytest

from swm.config import generation
from swm.data import transitions
from swm.data.generate import generate
from swm.data.split import LeakageError, SPLITS, assign_episodes, guard, split_table
from swm.io import ArtifactError, column, write_parquet

PROV = {"verb": "test"}


@pytest.fixture(scope="module")
def episodes(study) -> pa.Table:
    stream = {"policy": "scripted", "episodes": 20, "max_steps": 60, "seed": 7}
    return generate(3, generation(study, 3, [stream]))


def write_splits(tmp_path, parts: dict[str, pa.Table]) -> dict[str, str]:
    paths = {}
    for name, table in parts.items():
        paths[name] = str(tmp_path / f"{name}.parquet")
        write_parquet(paths[name], table, transitions.KIND, PROV)
    return paths


def test_episode_split_is_disjoint_and_sized(episodes):
    assignment = assign_episodes(column(episodes, "episode"), [0.8, 0.1, 0.1], seed=0, n=3)
    assert [len(assignment[s]) for s in SPLITS] == [16, 2, 2]
    assert sorted(np.concatenate(list(assignment.values()))) == list(range(20))
    again = assign_episodes(column(episodes, "episode"), [0.8, 0.1, 0.1], seed=0, n=3)
    assert all(np.array_equal(assignment[s], again[s]) for s in SPLITS)


def test_guard_passes_on_a_correct_split(tmp_path, episodes):
    parts = split_table(episodes, assign_episodes(column(episodes, "episode"), [0.8, 0.1, 0.1], 0, 3))
    counts = guard(write_splits(tmp_path, parts))
    assert sum(c["episodes"] for c in counts.values()) == 20


def released_code_split(table: pa.Table, within_episodes: bool, chunk: int = 4) -> dict[str, pa.Table]:
    """The authors' defect: hard-filter first, then cut the filtered rows into chunks,
    number the chunks as if they were episodes and split those. Chunks either run across
    episode boundaries or stay inside one episode."""
    hard = table.filter(table.column("hard"))
    if within_episodes:
        episode = column(hard, "episode")
        starts = np.r_[0, np.flatnonzero(episode[1:] != episode[:-1]) + 1]
        position = np.arange(hard.num_rows) - np.repeat(starts, np.diff(np.r_[starts, hard.num_rows]))
        chunk_ids = np.cumsum((position % chunk) == 0) - 1
    else:
        chunk_ids = np.arange(hard.num_rows) // chunk
    hard = hard.set_column(0, "episode", pa.array(chunk_ids, type=pa.int32()))
    ids = np.unique(chunk_ids)
    order = np.random.default_rng(0).permutation(ids)
    cut1, cut2 = int(0.8 * len(ids)), int(0.9 * len(ids))
    return split_table(hard, {"train": order[:cut1], "val": order[cut1:cut2], "test": order[cut2:]})


@pytest.mark.parametrize(
    "within_episodes, message", [(True, "shared fingerprint"), (False, "carries two fingerprints")]
)
def test_guard_fails_on_the_released_codes_leak(tmp_path, episodes, within_episodes, message):
    parts = released_code_split(episodes, within_episodes)
    ids = {s: set(column(p, "episode").tolist()) for s, p in parts.items()}
    assert not ids["train"] & ids["test"]  # the ids it assigned itself are disjoint...
    with pytest.raises(LeakageError, match=message):  # ...but the configurations are not
        guard(write_splits(tmp_path, parts))


def test_guard_fails_on_a_shared_episode(tmp_path, episodes):
    parts = split_table(episodes, assign_episodes(column(episodes, "episode"), [0.8, 0.1, 0.1], 0, 3))
    stolen = parts["train"].slice(0, 3)
    stolen = stolen.set_column(stolen.schema.get_field_index("split"), "split", pa.array(["test"] * 3))
    parts["test"] = pa.concat_tables([parts["test"], stolen])
    with pytest.raises(LeakageError, match=r"shared episode"):
        guard(write_splits(tmp_path, parts))


def test_truncated_parquet_fails_naming_the_file(tmp_path, episodes):
    path = tmp_path / "episodes.parquet"
    write_parquet(path, episodes, transitions.KIND, PROV)
    path.write_bytes(path.read_bytes()[:-100])
    with pytest.raises(ArtifactError, match=f"{path}: not a readable Parquet file"):
        transitions.read(path)


def test_foreign_parquet_fails_naming_the_file(tmp_path):
    path = tmp_path / "foreign.parquet"
    pd.DataFrame({"a": [1, 2]}).to_parquet(path)
    with pytest.raises(ArtifactError, match=f"{path}: expected an swm 'transitions' file"):
        transitions.read(path)


def test_wrong_column_type_fails_naming_file_and_column(tmp_path, episodes):
    path = tmp_path / "bad.parquet"
    bad = episodes.set_column(1, "step", pa.array(np.zeros(episodes.num_rows), type=pa.float64()))
    write_parquet(path, bad, transitions.KIND, PROV)
    with pytest.raises(ArtifactError, match=f"{path}: column 'step' has type double"):
        transitions.read(path)


def test_generated_table_is_consistent(episodes):
    state, next_state = column(episodes, "state"), column(episodes, "next_state")
    ep, step = column(episodes, "episode"), column(episodes, "step")
    same = ep[1:] == ep[:-1]
    assert np.array_equal(next_state[:-1][same], state[1:][same])  # s_{t+1} is the next row's s_t
    assert np.all(step[1:][same] == step[:-1][same] + 1)
    assert len(set(column(episodes, "fingerprint").tolist())) == 20
