"""Verb `planstats`: one condition and seed's planning metrics from its episode files.

`python -m swm planstats --episodes A.parquet B.parquet ... --timing A.json B.json ...
--n 3 --seed S --condition NAME --config JSON --out METRICS.json --out-timing TIMING.json`

The metric file (kind ``planning``) holds the success rate (and the count of successes),
the mean final distance and steps over the episodes, the mean steps of the successful ones,
the mean initial distance of box 0 to the goal (how hard the layouts are), and every
episode's row.
The timing file (kind ``plantime``, not reproducible) holds the mean wall time of choosing
an action over every step of every episode (of episodes played in lockstep, each its even
share of the round's time: swm.plan.episodes).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pyarrow as pa

from swm.errors import ArtifactError
from swm.io import read_json, read_parquet, write_json
from swm.plan.rows import KIND, ROW_SCHEMA
from swm.verb import Argument, Contract


def read_episodes(paths: list[str], condition: str, seed: int) -> pa.Table:
    tables = [read_parquet(path, KIND) for path in paths]
    for path, table in zip(paths, tables):
        missing = sorted(set(ROW_SCHEMA.names) - set(table.column_names))
        if missing:
            raise ArtifactError(f"{path}: no column {', '.join(missing)} (written by an older `plan`: rerun it)")
        if set(table.column("condition").to_pylist()) - {condition} or set(table.column("seed").to_pylist()) - {seed}:
            raise ArtifactError(f"{path}: episodes of another condition or seed than {condition} seed {seed}")
    table = pa.concat_tables([t.cast(ROW_SCHEMA) for t in tables]).sort_by("episode")
    if len(set(table.column("episode").to_pylist())) != table.num_rows:
        raise ArtifactError(f"{', '.join(paths)}: an episode appears twice")
    return table


class Field(NamedTuple):
    means: str  # what its value, a mean over one condition and seed's episodes, is the mean of
    format: str  # how a value of it is shown (``swm.results.macros.FORMATS``)
    episodes: str  # the per-episode list (``per_episode``) it is the mean of


# the planning metric's fields of its episodes, besides ``episodes``, ``layout_seeds`` and ``successes``
FIELDS = {
    "success": Field("the episodes that end with box 0 at the goal (a rate)", "rate", "success"),
    "final_distance": Field("box 0's final distance to the goal (m)", "value", "final_distance"),
    "steps": Field("the steps an episode plays", "steps", "steps"),
    "steps_success": Field("the steps of the successful episodes (None: none)", "steps", "steps"),
    "initial_distance": Field(
        "box 0's initial distance to the goal (m): how hard the layouts are", "value", "initial_distance"
    ),
}


def summary(table: pa.Table) -> dict:
    per_episode = {f.episodes: np.asarray(table.column(f.episodes).to_pylist()) for f in FIELDS.values()}
    success, steps = per_episode["success"].astype(bool), per_episode["steps"]
    return {
        "episodes": table.num_rows,
        "layout_seeds": table.column("layout_seed").to_pylist(),
        **{name: float(per_episode[f.episodes].mean()) for name, f in FIELDS.items() if name != "steps_success"},
        "successes": int(success.sum()),
        "steps_success": float(steps[success].mean()) if success.any() else None,
        "per_episode": {name: values.tolist() for name, values in per_episode.items()},
    }


def seconds_per_step(paths: list[str]) -> tuple[float, int]:
    seconds = [s for path in paths for episode in read_json(path, ("seconds",))["seconds"] for s in episode]
    return (float(np.mean(seconds)) if seconds else 0.0), len(seconds)


ARGUMENTS = (
    Argument("--episodes", nargs="+", required=True, help="episode Parquet files from `plan`"),
    Argument("--timing", nargs="+", required=True, help="their timing JSON files"),
    Argument("--condition", required=True),
    Argument("--n", type=int, required=True),
    Argument("--seed", type=int, required=True),
    Argument("--config", required=True, help="JSON: the condition's config entry and threads"),
    Argument("--out", required=True, help="planning metric JSON to write"),
    Argument("--out-timing", required=True, help="planning time metric JSON to write"),
)


def main(job) -> None:
    args, cfg = job.args, job.config
    header = {"model": args.condition, "n": args.n, "seed": args.seed, "condition": cfg["condition"]}
    metrics = summary(read_episodes(args.episodes, args.condition, args.seed))
    write_json(args.out, {"kind": "planning", **header, **metrics, "provenance": job.provenance(inputs=args.episodes)})
    mean, steps = seconds_per_step(args.timing)
    write_json(
        args.out_timing,
        {
            "kind": "plantime",
            **header,
            "seconds_per_step": mean,
            "threads": cfg["threads"],
            "steps": steps,
            "provenance": job.provenance(inputs=args.timing),
        },
    )
    print(
        f"{args.condition} seed {args.seed}: success {metrics['success']:.2f}, final distance "
        f"{metrics['final_distance']:.3f} m over {metrics['episodes']} episodes; {mean:.3f} s per step"
    )


CONTRACT = Contract(ARGUMENTS, main)
