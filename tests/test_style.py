"""The project's own style checks, as CI runs them (pinned ruff and snakefmt, Snakemake's lint).

Layout never reaches a code key (``swm.codegraph`` hashes syntax trees), so a reformat
reruns nothing; these keep the tree in the layout its tools give it."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, run_env

BIN = Path(sys.executable).parent
SNAKEFILES = ["Snakefile", "workflow/rules"]


def run(*cmd: str) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=ROOT, env=run_env(), capture_output=True, text=True)


@pytest.mark.parametrize(
    "cmd",
    [
        ("ruff", "check", "."),
        ("ruff", "format", "--check", "."),
        ("snakefmt", "--check", *SNAKEFILES),
    ],
    ids=["ruff check", "ruff format", "snakefmt"],
)
def test_tree_is_clean(cmd):
    done = run(str(BIN / cmd[0]), *cmd[1:])
    assert done.returncode == 0, (
        f"`{' '.join(cmd)}` is not clean; run it without --check to fix:\n{done.stdout}{done.stderr}"
    )


def test_snakemake_lint_is_clean():
    done = run(sys.executable, "-m", "snakemake", "--lint")
    assert done.returncode == 0 and "Lints for" not in done.stdout + done.stderr, done.stdout + done.stderr
