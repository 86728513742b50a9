"""The file of planning episodes: its kind and its schema, one row per episode, which the
`plan` verb writes and `planstats` reads. A leaf, so that summarising episodes imports
nothing of the simulator they were played in."""

from __future__ import annotations

import pyarrow as pa

KIND = "planning-episodes"

ROW_SCHEMA = pa.schema(
    [
        ("condition", pa.string()),
        ("seed", pa.int32()),
        ("episode", pa.int32()),
        ("layout_seed", pa.int32()),
        ("success", pa.bool_()),
        ("steps", pa.int32()),
        ("final_distance", pa.float64()),
        ("initial_distance", pa.float64()),
    ]
)
