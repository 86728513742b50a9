"""The transitions table: its typed schema, and reading it back with checks."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa

from swm.data.names import SUBSETS
from swm.io import ArtifactError, check_schema, column, read_parquet
from swm.state import ACTION, POSE, Layout, poses_of

KIND = "transitions"


def schema(n: int, with_split: bool = False) -> pa.Schema:
    d = Layout(n).dim
    fields = [
        ("episode", pa.int32()),
        ("step", pa.int32()),
        ("fingerprint", pa.string()),
        ("policy", pa.string()),
        ("state", pa.list_(pa.float64(), d)),
        ("action", pa.list_(pa.float64(), ACTION)),
        ("next_state", pa.list_(pa.float64(), d)),
        ("delta", pa.list_(pa.float64(), POSE * n)),
        ("changed", pa.list_(pa.bool_(), n)),
        ("tilt", pa.list_(pa.float64(), n)),  # each box's tilt (rad) before the step, swm.sim.env.tilt_from_quat
        ("next_tilt", pa.list_(pa.float64(), n)),  # and after it
        ("hard", pa.bool_()),
        ("reward", pa.float64()),
        ("success", pa.bool_()),
        ("done", pa.bool_()),
    ]
    if with_split:
        fields.append(("split", pa.string()))
    return pa.schema(fields)


def n_objects(table: pa.Table, path: str | Path) -> int:
    field = table.schema.field("changed") if "changed" in table.schema.names else None
    if field is None or not pa.types.is_fixed_size_list(field.type):
        raise ArtifactError(f"{path}: missing fixed-size column 'changed'")
    return field.type.list_size


def read(path: str | Path, with_split: bool = False) -> pa.Table:
    """Read a transitions file, checking kind, the full schema for its object count and that
    every number is finite."""
    table = read_parquet(path, KIND)
    check_schema(path, table, schema(n_objects(table, path), with_split))
    return check_finite(path, table)


def check_finite(path: str | Path, table: pa.Table) -> pa.Table:
    """Fail naming the column and the first row (episode, step) that holds a NaN or infinity."""
    if table.num_rows == 0:  # nothing to check, and an empty column has no row width to reshape by
        return table
    for field in table.schema:
        if pa.types.is_floating(field.type) or pa.types.is_floating(getattr(field.type, "value_type", pa.null())):
            values = column(table, field.name).reshape(table.num_rows, -1)
            finite = np.isfinite(values)
            if not finite.all():
                row = int(np.argmin(finite.all(axis=1)))
                value = values[row][~finite[row]][0]
                episode, step = (table.column(name)[row].as_py() for name in ("episode", "step"))
                raise ArtifactError(
                    f"{path}: column '{field.name}' holds {value} at episode {episode}, step {step} "
                    f"(row {row}), not a finite number; regenerate the file"
                )
    return table


@dataclass
class Arrays:
    """A transitions table as float32/bool numpy arrays, ready for training or evaluation."""

    n: int
    episode: np.ndarray
    step: np.ndarray
    state: np.ndarray  # [T, D]
    action: np.ndarray  # [T, 2]
    next_poses: np.ndarray  # [T, N, 3]
    delta: np.ndarray  # [T, N, 3]
    changed: np.ndarray  # [T, N] bool
    tilt: np.ndarray  # [T, N] the larger of each box's tilts before and after the step (rad)
    hard: np.ndarray  # [T] bool

    @classmethod
    def from_table(cls, table: pa.Table, n: int) -> "Arrays":
        return cls(
            n=n,
            episode=column(table, "episode").copy(),  # writable, as torch wants
            step=column(table, "step").copy(),
            state=column(table, "state").astype(np.float32),
            action=column(table, "action").astype(np.float32),
            next_poses=poses_of(column(table, "next_state")).astype(np.float32),
            delta=column(table, "delta").reshape(-1, n, POSE).astype(np.float32),
            changed=column(table, "changed").astype(bool),
            tilt=np.maximum(column(table, "tilt"), column(table, "next_tilt")).astype(np.float32),
            hard=column(table, "hard").astype(bool),
        )


def load(path: str | Path, subset: str) -> Arrays:
    """Read a transitions file (a split, or whole episodes) and keep ``subset`` of its rows
    (one of SUBSETS)."""
    if subset not in SUBSETS:
        raise ValueError(f"unknown subset {subset!r}; expected one of {SUBSETS}")
    table = read(path)
    if subset == "hard":
        table = table.filter(table.column("hard"))
    return Arrays.from_table(table, n_objects(table, path))
