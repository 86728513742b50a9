"""Episode-level train/val/test splits with a leakage guard (docs/definitions.md#splits).

Episodes are shuffled and cut 80/10/10 *before* the hard filter; the hard subset is a
flag inside each split. The guard reads the written files back and fails if any episode
id or configuration fingerprint appears in two splits.
"""

from __future__ import annotations

from contextlib import ExitStack
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from swm.data import transitions
from swm.data.names import SPLITS
from swm.errors import PipelineError
from swm.io import atomic_path, column, write_json, write_parquet_into
from swm.verb import Argument, Contract
from swm.seeding import rng


class LeakageError(PipelineError):
    """Two splits share an episode or an initial configuration."""


def assign_episodes(episodes: np.ndarray, fractions: list[float], seed: int, n: int) -> dict[str, np.ndarray]:
    """Shuffle the distinct episode ids with a seeded stream and cut them by ``fractions``."""
    ids = np.unique(episodes)
    order = rng(seed, n, "split").permutation(ids)
    n_train = int(round(fractions[0] * len(ids)))
    n_val = int(round(fractions[1] * len(ids)))
    cuts = {"train": order[:n_train], "val": order[n_train : n_train + n_val], "test": order[n_train + n_val :]}
    empty = [name for name, part in cuts.items() if len(part) == 0]
    if empty:
        raise PipelineError(f"split.fractions {fractions} leave {', '.join(empty)} empty with {len(ids)} episodes")
    return {name: np.sort(part) for name, part in cuts.items()}


def split_table(table: pa.Table, assignment: dict[str, np.ndarray]) -> dict[str, pa.Table]:
    parts = {}
    for name, ids in assignment.items():
        part = table.filter(pc.is_in(table.column("episode"), value_set=pa.array(ids, type=pa.int32())))
        parts[name] = part.append_column("split", pa.array([name] * part.num_rows, type=pa.string()))
    return parts


def guard(paths: dict[str, str | Path]) -> dict[str, dict]:
    """Read split files back; raise LeakageError on any shared episode or fingerprint."""
    seen: dict[str, dict[str, set]] = {}
    for name, path in paths.items():
        table = transitions.read(path, with_split=True)
        episodes, prints = column(table, "episode"), column(table, "fingerprint")
        per_episode = {}
        for e, f in zip(episodes.tolist(), prints.tolist()):
            if per_episode.setdefault(e, f) != f:
                raise LeakageError(f"{path}: episode {e} carries two fingerprints")
        seen[name] = {"episode": set(per_episode), "fingerprint": set(per_episode.values())}
    names = list(seen)
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            for key in ("episode", "fingerprint"):
                shared = seen[a][key] & seen[b][key]
                if shared:
                    sample = ", ".join(map(str, sorted(shared)[:5]))
                    raise LeakageError(
                        f"leak between {paths[a]} and {paths[b]}: {len(shared)} shared {key}(s), e.g. {sample}"
                    )
    return {name: {"episodes": len(s["episode"]), "fingerprints": len(s["fingerprint"])} for name, s in seen.items()}


def split_counts(part: pa.Table) -> dict:
    hard = column(part, "hard")
    return {
        "episodes": len(np.unique(column(part, "episode"))),
        "transitions": part.num_rows,
        "hard_transitions": int(hard.sum()),
        "hard_fraction": round(float(hard.mean()) if part.num_rows else 0.0, 4),
    }


ARGUMENTS = (
    Argument("episodes", help="transitions Parquet file from `generate`"),
    Argument("--seed", type=int, required=True, help="split seed"),
    Argument("--config", required=True, help="JSON config slice: fractions"),
    *(Argument(f"--{name}", required=True, help=f"{name} split Parquet file to write") for name in SPLITS),
    Argument("--meta", required=True, help="split metadata JSON to write"),
)


def main(job) -> None:
    args = job.args
    table = transitions.read(args.episodes)
    if table.num_rows == 0:
        raise PipelineError(f"{args.episodes}: no transitions to split; generate it with episodes > 0")
    n = transitions.n_objects(table, args.episodes)
    assignment = assign_episodes(column(table, "episode"), job.config["fractions"], args.seed, n)
    parts = split_table(table, assignment)
    outputs = {name: getattr(args, name) for name in SPLITS}
    prov = job.provenance(inputs=[args.episodes])
    # Write to temporaries, let the guard read those back, and only then put them in place.
    # A write that fails reaches the innermost temporary's context first: enter each just before its write.
    with ExitStack() as temporaries:
        temps = {}
        for name, part in parts.items():
            temps[name] = temporaries.enter_context(atomic_path(outputs[name]))
            write_parquet_into(temps[name], part, transitions.KIND, prov)
        checked = guard(temps)
    counts = {name: {**split_counts(part), **checked[name]} for name, part in parts.items()}
    write_json(args.meta, {"provenance": prov, "n": n, "guard": "passed", "splits": counts})
    for name, c in counts.items():
        print(f"{name}: {c['episodes']} episodes, {c['transitions']} transitions, {c['hard_transitions']} hard")
    print("guard passed: no episode or fingerprint in two splits")


CONTRACT = Contract(ARGUMENTS, main)
