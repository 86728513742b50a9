"""Atomic writes and checked reads of the pipeline's artifacts (Parquet, JSON, text)."""

from __future__ import annotations

import fnmatch
import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from swm.errors import ArtifactError
from swm.eval.kinds import metric_kinds

PROVENANCE_KEY = b"swm.provenance"
KIND_KEY = b"swm.kind"

# Artifacts that hold wall times (and the tables that show them): the only ones a rerun does
# not reproduce byte for byte. Shell patterns on paths relative to the project; the metric
# kinds that are timed say so themselves (swm.eval.kinds).
TIMED = (
    *(f"results/metrics/{kind}/*" for kind, metric in metric_kinds().items() if metric["timed"]),
    "results/metrics/plantime/*",
    "results/plantime/*",
    "tables/efficiency.tex",
    "tables/timing.tex",
    "tables/efficiency.tex.lineage.json",
    "tables/timing.tex.lineage.json",
)


def reproducible(path: str) -> bool:
    """Whether a rerun writes the artifact at ``path`` (relative to the project) byte for byte."""
    return not any(fnmatch.fnmatch(path, pattern) for pattern in TIMED)


def ordinary_mode() -> int:
    """The mode a plain ``open(path, "w")`` would give a new file: 0o666 less the umask."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it into place only on success, with the
    permissions of an ordinary file (the temporary file is created private, 0600)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, ordinary_mode())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_text(path: str | Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def dumps(obj) -> str:
    return json.dumps(obj, indent=1, sort_keys=True, allow_nan=False) + "\n"


def write_json(path: str | Path, obj) -> None:
    write_text(path, dumps(obj))


def read_json(path: str | Path, required: tuple[str, ...] = ()) -> dict:
    try:
        obj = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ArtifactError(f"{path}: file not found") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise ArtifactError(f"{path}: not valid JSON ({err})") from None
    missing = [k for k in required if k not in obj]
    if missing:
        raise ArtifactError(f"{path}: missing field(s) {', '.join(missing)}")
    return obj


def write_parquet(path: str | Path, table: pa.Table, kind: str, provenance: dict) -> None:
    meta = {KIND_KEY: kind.encode(), PROVENANCE_KEY: dumps(provenance).encode()}
    table = table.replace_schema_metadata(meta)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp, compression="zstd")


def read_parquet(path: str | Path, kind: str) -> pa.Table:
    """Read a Parquet artifact, checking that it is whole and of ``kind``."""
    try:
        table = pq.read_table(path)
    except FileNotFoundError:
        raise ArtifactError(f"{path}: file not found") from None
    except (pa.ArrowException, OSError) as err:
        raise ArtifactError(f"{path}: not a readable Parquet file, truncated or corrupt? ({err})") from None
    found = (table.schema.metadata or {}).get(KIND_KEY)
    if found != kind.encode():
        what = found.decode() if found else "no swm metadata"
        raise ArtifactError(f"{path}: expected an swm '{kind}' file, found {what}")
    return table


def check_schema(path: str | Path, table: pa.Table, schema: pa.Schema) -> pa.Table:
    """Fail naming the file and column unless ``table`` has every field of ``schema``."""
    for field in schema:
        if field.name not in table.schema.names:
            raise ArtifactError(f"{path}: missing column '{field.name}'")
        got = table.schema.field(field.name).type
        if got != field.type:
            raise ArtifactError(f"{path}: column '{field.name}' has type {got}, expected {field.type}")
    return table


def provenance_of(table: pa.Table) -> dict:
    return json.loads(table.schema.metadata[PROVENANCE_KEY])


def column(table: pa.Table, name: str) -> np.ndarray:
    """A column as numpy; fixed-size list columns become [rows, width] arrays."""
    col = table.column(name).combine_chunks()
    if pa.types.is_fixed_size_list(col.type):
        width = col.type.list_size
        return col.flatten().to_numpy(zero_copy_only=False).reshape(-1, width)
    return col.to_numpy(zero_copy_only=False)
