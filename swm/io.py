"""Atomic writes and checked reads of the pipeline's artifacts (Parquet, JSON, text)."""

from __future__ import annotations

import errno
import glob
import json
import math
import os
import re
import signal
import socket
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from swm.errors import ArtifactError, PipelineError
from swm.provenance import parquet_metadata

KIND_KEY = b"swm.kind"


def ordinary_mode() -> int:
    """The mode a plain ``open(path, "w")`` would give a new file: 0o666 less the umask."""
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def temporary_prefix(path: Path) -> str:
    """What the temporaries of ``path`` start with: ``.NAME.HOST.`` (then ``PID.XXXXXXXX.tmp``)."""
    return f".{path.name}.{socket.gethostname()}."


def owner_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process: alive
        pass
    return True


def remove_stale_temporaries(path: Path) -> None:
    """Delete temporaries of ``path`` that a writer on this host left when it was killed: those
    whose pid no longer runs. A live writer's temporary stays, and so does another host's."""
    prefix = temporary_prefix(path)
    for tmp in path.parent.glob(f"{glob.escape(prefix)}*.tmp"):
        owner = re.fullmatch(r"(\d+)\.\w+\.tmp", tmp.name[len(prefix) :])  # mkstemp's letters are \w
        if owner and not owner_alive(int(owner.group(1))):
            tmp.unlink(missing_ok=True)  # a second cleaner may have been first


# An output path: its writer stops itself (SIGSTOP) just before renaming the finished temporary
# into place, the moment a kill does most harm, and says so on stderr. For the recovery tests.
STOP_BEFORE_RENAME = "SWM_STOP_BEFORE_RENAME"


def stop_if_asked(path: Path) -> None:
    if os.environ.get(STOP_BEFORE_RENAME) == str(path):
        print(f"swm: stopped before putting {path} in place ({STOP_BEFORE_RENAME})", file=sys.stderr, flush=True)
        os.kill(os.getpid(), signal.SIGSTOP)


class WriteError(PipelineError):
    """An output could not be written: a full disk, no permission, a read-only filesystem."""


@contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``, renamed into place only on success with an ordinary
    file's permissions (it is created 0600); stale temporaries go first; an OSError is a WriteError."""
    path = Path(path)
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(path)
        fd, tmp = tempfile.mkstemp(prefix=f"{temporary_prefix(path)}{os.getpid()}.", suffix=".tmp", dir=path.parent)
        os.close(fd)
        yield Path(tmp)
        os.chmod(tmp, ordinary_mode())
        stop_if_asked(path)
        os.replace(tmp, path)
    except OSError as err:
        cause = os.strerror(err.errno) if err.errno else str(err)  # pyarrow's own wording names the errno
        if tmp is None and err.errno in (errno.EEXIST, errno.ENOTDIR):
            cause = "a file stands where its folder should be"
        raise WriteError(f"{path}: cannot write it: {cause}") from None
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)


def write_text(path: str | Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)


def non_finite_field(obj, where: str = "") -> tuple[str, float] | None:
    """The dotted path (``l2.overall``, ``curve.3``) and value of the first NaN or infinity in a JSON-like object."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return where or "(the whole value)", obj
    items = obj.items() if isinstance(obj, dict) else enumerate(obj) if isinstance(obj, (list, tuple)) else ()
    for key, value in items:
        found = non_finite_field(value, f"{where}.{key}" if where else str(key))
        if found:
            return found
    return None


def dumps(obj, dest: str | Path = "a JSON output") -> str:
    """Indented, sorted JSON; a NaN or infinity (which JSON cannot hold) fails naming ``dest`` and the field."""
    try:
        return json.dumps(obj, indent=1, sort_keys=True, allow_nan=False) + "\n"
    except ValueError:
        found = non_finite_field(obj)
        if found is None:
            raise
        raise ArtifactError(
            f"{dest}: field {found[0]} is {found[1]}, not a number JSON can hold; nothing written"
        ) from None


def write_json(path: str | Path, obj) -> None:
    write_text(path, dumps(obj, path))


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
    with atomic_path(path) as tmp:
        write_parquet_into(tmp, table, kind, provenance)


def write_parquet_into(tmp: Path, table: pa.Table, kind: str, provenance: dict) -> None:
    """Write a Parquet artifact to ``tmp``, a temporary of ``atomic_path`` (whose errors name its output)."""
    meta = {KIND_KEY: kind.encode(), **parquet_metadata(provenance)}
    pq.write_table(table.replace_schema_metadata(meta), tmp, compression="zstd")


def read_parquet(path: str | Path, kind: str) -> pa.Table:
    """Read a Parquet artifact, checking that it is whole and of ``kind``."""
    try:  # one file, not pq.read_table's dataset API, whose import would slow every job
        with pq.ParquetFile(path) as parquet:
            table = parquet.read()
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


def column(table: pa.Table, name: str) -> np.ndarray:
    """A column as numpy; fixed-size list columns become [rows, width] arrays."""
    col = table.column(name).combine_chunks()
    if pa.types.is_fixed_size_list(col.type):
        width = col.type.list_size
        return col.flatten().to_numpy(zero_copy_only=False).reshape(-1, width)
    return col.to_numpy(zero_copy_only=False)
