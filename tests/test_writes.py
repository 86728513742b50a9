"""An output that cannot be written, tried for real: a full disk and a read-only filesystem
(a tiny tmpfs, so root), a folder that cannot be made; and the temporaries a killed writer
leaves, removed when the output is next written, while a live writer's stay."""

import errno
import os
import signal
import subprocess
import sys

import pytest

from conftest import ROOT
from swm.errors import ArtifactError
from swm.io import atomic_path, write_json
from test_errors import SPARSE, TEST, fails_naming, onestep


@pytest.fixture
def tmpfs(tmp_path):
    """A 64 KiB tmpfs, unmounted afterwards."""
    if os.geteuid() != 0:
        pytest.skip("needs root to mount a tmpfs")
    folder = tmp_path / "tmpfs"
    folder.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(folder)], check=True)
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], check=True)


def fill(folder):
    fd = os.open(folder / "filler", os.O_WRONLY | os.O_CREAT)
    try:
        while True:
            os.write(fd, b"\0" * 4096)
    except OSError as err:
        assert err.errno == errno.ENOSPC
    finally:
        os.close(fd)


def split_args(outputs, meta):
    return (
        "split",
        "data/N3/seed0/episodes.parquet",
        "--seed",
        "0",
        "--config",
        '{"fractions": [0.8, 0.1, 0.1]}',
        *(f"--{name}={path}" for name, path in outputs.items()),
        "--meta",
        str(meta),
    )


def test_a_full_disk(smoke_project, tmpfs):
    fill(tmpfs)
    out = tmpfs / "o.json"
    fails_naming(smoke_project, out, f"{out}: cannot write it: No space left on device", *onestep(SPARSE, TEST, out))
    parquet = {name: tmpfs / f"{name}.parquet" for name in ("train", "val", "test")}
    split = split_args(parquet, tmpfs / "split.json")
    fails_naming(
        smoke_project, parquet["train"], f"{parquet['train']}: cannot write it: No space left on device", *split
    )
    assert sorted(p.name for p in tmpfs.iterdir()) == ["filler"]  # no temporary left behind


def test_a_read_only_filesystem(smoke_project, tmpfs):
    subprocess.run(["mount", "-o", "remount,ro", str(tmpfs)], check=True)
    for out in (tmpfs / "o.json", tmpfs / "results" / "o.json"):  # its folder there, and to be made
        fails_naming(smoke_project, out, f"{out}: cannot write it: Read-only file system", *onestep(SPARSE, TEST, out))


def test_an_output_folder_that_cannot_be_made(smoke_project, tmp_path):
    (tmp_path / "results").write_text("a file, not a folder")
    for out in (tmp_path / "results" / "o.json", tmp_path / "results" / "onestep" / "o.json"):
        fails_naming(
            smoke_project,
            out,
            f"{out}: cannot write it: a file stands where its folder should be",
            *onestep(SPARSE, TEST, out),
        )


WRITER = """
import os, signal, sys
from swm.io import atomic_path
with atomic_path(sys.argv[1]) as tmp:
    tmp.write_text("half")
    os.kill(os.getpid(), signal.SIGSTOP)  # stopped just before the rename
"""


def stopped_writer(out) -> int:
    """A process that stops inside its atomic write of ``out``, its temporary written."""
    pid = subprocess.Popen([sys.executable, "-c", WRITER, str(out)], cwd=ROOT).pid
    _, status = os.waitpid(pid, os.WUNTRACED)
    assert os.WIFSTOPPED(status)
    return pid


def temporaries(out):
    return sorted(p.name for p in out.parent.iterdir() if p.name.endswith(".tmp"))


def test_a_killed_writers_temporary_goes_when_the_output_is_next_written(tmp_path):
    out = tmp_path / "metrics.json"
    killed = stopped_writer(out)
    (left,) = temporaries(out)
    os.kill(killed, signal.SIGKILL)
    os.waitpid(killed, 0)
    live = stopped_writer(out)  # a writer of the same output still at work
    try:
        (kept,) = set(temporaries(out)) - {left}
        assert f".{os.uname().nodename}.{live}." in kept and f".{killed}." in left
        write_json(out, {"x": 1})
        assert temporaries(out) == [kept] and out.read_text() == '{\n "x": 1\n}\n'
    finally:
        os.kill(live, signal.SIGKILL)
        os.waitpid(live, 0)
    with atomic_path(tmp_path / "other.json"):  # another output's temporaries are not its business
        pass
    assert temporaries(out) == [kept]
    write_json(out, {"x": 2})
    assert temporaries(out) == []


def test_a_non_finite_number_in_a_json_output(tmp_path):
    out = tmp_path / "m.json"
    with pytest.raises(ArtifactError, match=rf"^{out}: field l2\.per_slot\.1 is nan, not a number JSON can hold"):
        write_json(out, {"kind": "onestep", "l2": {"overall": 0.5, "per_slot": [0.1, float("nan")]}})
    assert list(tmp_path.iterdir()) == []
