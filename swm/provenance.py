"""What made an artifact: verb, arguments, config slice, input and code hashes, commit, versions.

Only facts a rerun reproduces go in: no times, hosts or durations.
"""

from __future__ import annotations

import hashlib
import subprocess
import sys
from importlib import metadata
from pathlib import Path

PACKAGES = ("numpy", "mujoco", "torch", "pyarrow", "pandas", "matplotlib")
_PACKAGE_DIR = Path(__file__).resolve().parent


def sha256(path: str | Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def code_files() -> dict[str, str]:
    """sha256 of every swm module loaded in this process, keyed by path inside the package."""
    files = {}
    for name, module in sorted(sys.modules.items()):
        path = getattr(module, "__file__", None)
        if name.split(".")[0] == "swm" and path:
            files[str(Path(path).resolve().relative_to(_PACKAGE_DIR.parent))] = sha256(path)
    return files


def git_state() -> dict:
    def git(*args: str) -> str:
        out = subprocess.run(["git", "-C", str(_PACKAGE_DIR.parent), *args], capture_output=True, text=True)
        if out.returncode != 0:
            raise OSError(out.stderr)
        return out.stdout.strip()

    try:
        return {"commit": git("rev-parse", "HEAD"), "dirty": bool(git("status", "--porcelain", "--", "swm"))}
    except OSError:
        return {"commit": None, "dirty": None}


def versions() -> dict[str, str]:
    found = {"python": sys.version.split()[0]}
    for name in PACKAGES:
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            pass
    return found


def provenance(verb: str, args: dict, config: dict, inputs: list[str | Path]) -> dict:
    return {
        "verb": verb,
        "args": args,
        "config": config,
        "inputs": {str(p): sha256(p) for p in inputs},
        "code": code_files(),
        "git": git_state(),
        "versions": versions(),
    }
