"""The smoke build's golden fingerprint: the numbers CI expects, and the command that re-blesses them.

The fingerprint (``tests/golden/smoke.json``) holds the sha256 of the content of every data
set, checkpoint and planning-episodes file of the smoke DAG, and the text of every cell of
its headline table, with the versions of the numeric packages (``swm.environment.NUMERIC``)
they were made under and the processor they were made on. Content, not bytes: provenance (commit, code fingerprints) changes with
every commit and is left out; a Parquet file is hashed as its table without schema metadata,
a checkpoint as its model config and tensors.

`python -m swm.golden check TREE` compares a built smoke tree with it and prints one line
naming the first artifact that differs and the package versions that differ from the
fingerprint's (the test suite runs it on its smoke build). `python -m swm.golden bless`
builds the smoke DAG in a scratch copy of this checkout, writes the fingerprint and commits
it, the commit message naming the versions that changed.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from swm import environment

ROOT = environment.ROOT
GOLDEN = ROOT / "tests" / "golden" / "smoke.json"
PROJECT_FILES = ("Snakefile", "config.yaml", "requirements.lock", "profiles", "workflow", "swm")  # what a build needs
SMOKE = ("--profile", "workflow/profiles/smoke")
# what is fingerprinted, upstream first, so the first difference is the one that caused the rest
STAGES = (
    "data/**/episodes.parquet",
    "data/**/train.parquet",
    "data/**/val.parquet",
    "data/**/test.parquet",
    "results/models/**/model.pt",
    "results/planning/**/*.parquet",
)
HEADLINE = "tables/headline.tex"


def versions() -> dict[str, str]:
    """The installed versions of every numeric package."""
    return {dist: v for dist in environment.DISTRIBUTIONS if (v := environment.installed(dist)) is not None}


def machine() -> dict[str, str]:
    """The processor, and the instruction set torch's kernels dispatch to: float results of
    the same packages can differ between processors (the fingerprint is made on one kind)."""
    import torch

    return {"cpu": environment.processor(), "torch_cpu_capability": torch.backends.cpu.get_cpu_capability()}


def parquet_digest(path: Path) -> str:
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pq.ParquetFile(path).read().replace_schema_metadata(None)
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, table.schema) as writer:
        writer.write_table(table)
    return hashlib.sha256(sink.getvalue().to_pybytes()).hexdigest()


def checkpoint_digest(path: Path) -> str:
    import torch

    payload = torch.load(path, map_location="cpu", weights_only=True)
    digest = hashlib.sha256(json.dumps(payload["model_config"], sort_keys=True).encode())
    for name, tensor in sorted(payload["state_dict"].items()):
        digest.update(f"{name} {tensor.dtype} {tuple(tensor.shape)}\n".encode())
        digest.update(tensor.contiguous().numpy().tobytes())
    return digest.hexdigest()


def fingerprint(tree: Path) -> dict:
    tree = Path(tree)
    artifacts = {}
    for pattern in STAGES:
        for path in sorted(tree.glob(pattern)):
            digest = checkpoint_digest if path.suffix == ".pt" else parquet_digest
            artifacts[path.relative_to(tree).as_posix()] = digest(path)
    lineage = json.loads((tree / f"{HEADLINE}.lineage.json").read_text())
    cells = {name: entry["text"] for name, entry in sorted(lineage["numbers"].items())}
    return {"versions": versions(), "machine": machine(), "artifacts": artifacts, "headline": cells}


def first_difference(golden: dict, found: dict) -> str | None:
    """The first artifact (in STAGES order) or headline cell that differs, or None."""
    for path, digest in golden["artifacts"].items():
        if path not in found["artifacts"]:
            return f"{path} is missing"
        if found["artifacts"][path] != digest:
            return f"{path} differs"
    extra = sorted(set(found["artifacts"]) - set(golden["artifacts"]))
    if extra:
        return f"{extra[0]} is not in the fingerprint"
    for cell in sorted(set(golden["headline"]) | set(found["headline"])):
        was, now = golden["headline"].get(cell), found["headline"].get(cell)
        if was != now:
            return f"{HEADLINE} cell '{cell}' is {now} (fingerprint: {was})"
    return None


def check(tree: Path, golden_file: Path = GOLDEN) -> str | None:
    """None when the smoke tree ``tree`` matches the fingerprint; else the one line that says how not."""
    try:
        golden = json.loads(Path(golden_file).read_text())
    except (OSError, ValueError) as err:
        return f"golden fingerprint: {golden_file} cannot be read ({err}); make it with python -m swm.golden bless"
    found = fingerprint(tree)
    difference = first_difference(golden, found)
    if difference is None:
        return None
    moved = environment.differences(golden["versions"], found["versions"])
    other = environment.differences(golden.get("machine", {}), found["machine"])
    return (
        f"golden fingerprint: {difference} ({Path(golden_file).name}); versions differing from the fingerprint's: "
        f"{', '.join(moved) or 'none'}{'; machine: ' + ', '.join(other) if other else ''}"
        "; if intended, re-bless: python -m swm.golden bless"
    )


def copy_project(dest: Path) -> Path:
    for name in PROJECT_FILES:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(src, dest / name)
    return dest


def build_smoke(dest: Path) -> None:
    copy_project(dest)
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    done = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", *SMOKE], cwd=dest, env=env)
    if done.returncode != 0:
        raise SystemExit(f"error: the smoke build in {dest} failed (snakemake exit {done.returncode})")


def bless(commit: bool, why: str | None) -> str:
    """Build the smoke DAG, write the fingerprint, commit it; returns the commit message."""
    old = json.loads(GOLDEN.read_text()) if GOLDEN.is_file() else None
    with tempfile.TemporaryDirectory(prefix="swm-golden-") as scratch:
        build_smoke(Path(scratch))
        found = fingerprint(Path(scratch))
    if old is not None and first_difference(old, found) is None and old["versions"] == found["versions"]:
        return ""
    moved = environment.differences(old["versions"], found["versions"]) if old else []
    what = (first_difference(old, found) or "the same numbers") if old else "the first fingerprint"
    message = (
        f"Golden fingerprint re-blessed: {', '.join(moved) if moved else 'no package version changed'}"
        f" ({what}{'; ' + why if why else ''})"
    )
    GOLDEN.parent.mkdir(parents=True, exist_ok=True)
    tmp = GOLDEN.with_name(f".{GOLDEN.name}.tmp")
    tmp.write_text(json.dumps(found, indent=1, sort_keys=False) + "\n")
    tmp.replace(GOLDEN)
    if commit:
        subprocess.run(["git", "-C", str(ROOT), "commit", "-q", "-m", message, "--", str(GOLDEN)], check=True)
    return message


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m swm.golden", description=__doc__.split("\n")[0])
    verbs = parser.add_subparsers(dest="verb", required=True)
    checking = verbs.add_parser("check", help="compare a built smoke tree with the fingerprint")
    checking.add_argument("tree", type=Path)
    checking.add_argument("--golden", type=Path, default=GOLDEN)
    blessing = verbs.add_parser("bless", help="build the smoke DAG, write the fingerprint and commit it")
    blessing.add_argument("--no-commit", action="store_true", help="write the fingerprint only")
    blessing.add_argument("--why", help="what changed the numbers, for the commit message")
    args = parser.parse_args(argv)
    if args.verb == "check":
        line = check(args.tree, args.golden)
        print(line or f"golden fingerprint: {args.tree} matches {args.golden}")
        return 1 if line else 0
    message = bless(not args.no_commit, args.why)
    print(message or f"golden fingerprint: {GOLDEN} already matches the smoke build; nothing to bless")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
