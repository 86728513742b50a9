"""Shared fixtures: the study config, small real data sets, and a scratch project copy."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from swm import config as swm_config
from swm.golden import copy_project  # noqa: F401  (the tests copy the project as bless does)

ROOT = Path(__file__).resolve().parent.parent
MACROS_FILE = str(ROOT / "workflow" / "reference" / "macros.yaml")  # what numbers.tex's macros are
SMOKE = ["--profile", "workflow/profiles/smoke"]


@pytest.fixture(scope="session")
def study() -> dict:
    return swm_config.load_study()


def run_env() -> dict:
    """Environment in which `python` is this interpreter (the rules call `python -m swm`)."""
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    return env


UMASK = 0o022  # jobs run under the usual umask, so the tests can check artifact permissions


def snakemake(
    project: Path, *args: str, check: bool = True, env: dict | None = None, timeout: float | None = None
) -> subprocess.CompletedProcess:
    """Snakemake run in ``project`` by this interpreter, ``env`` added to its environment;
    a run past ``timeout`` seconds raises subprocess.TimeoutExpired."""
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", *args]
    done = subprocess.run(
        cmd,
        cwd=project,
        env={**run_env(), **(env or {})},
        capture_output=True,
        text=True,
        preexec_fn=lambda: os.umask(UMASK),
        timeout=timeout,
    )
    if check and done.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} failed:\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}")
    return done


def swm_cli(project: Path, *args, check: bool = True, env: dict | None = None) -> subprocess.CompletedProcess:
    """`python -m swm ARGS` run in ``project`` (the one CLI runner of the tests); a failure
    raises with what it printed unless ``check`` is off."""
    args = tuple(map(str, args))
    done = subprocess.run(
        [sys.executable, "-m", "swm", *args],
        cwd=project,
        env={**run_env(), **(env or {})},
        capture_output=True,
        text=True,
    )
    if check and done.returncode != 0:
        raise AssertionError(f"swm {' '.join(args)} failed:\n{done.stdout}\n{done.stderr}")
    return done


def eval_args(verb: str, checkpoint, data, cfg: dict, out) -> list[str]:
    """The words of an evaluation verb (onestep, rollout, transfer, diagnosis, ...): ``checkpoint``
    on the ``data`` file (or list of files) at seed 0, ``cfg`` its --config, written to ``out``."""
    data = [data] if isinstance(data, (str, Path)) else data
    return [
        verb,
        "--checkpoint",
        str(checkpoint),
        "--data",
        *map(str, data),
        "--seed",
        "0",
        "--config",
        json.dumps(cfg),
        "--out",
        str(out),
    ]


def numbers_args(out, cfg: dict, *metrics) -> list[str]:
    """The words of the numbers verb: the project's macros of the ``metrics`` files, ``cfg`` its
    --config, written to ``out``."""
    return ["numbers", "--macros", MACROS_FILE, "--out", str(out), "--config", json.dumps(cfg), *map(str, metrics)]


def evaluated(project: Path, verb: str, checkpoint, data, cfg: dict, out) -> dict:
    """The metric record the evaluation verb of ``eval_args`` writes to ``out`` in ``project``."""
    swm_cli(project, *eval_args(verb, checkpoint, data, cfg, out))
    return json.loads((project / out).read_text())


def scratch_package(tmp_path: Path, monkeypatch, package: str, **modules: str) -> Path:
    """A scratch swm/PACKAGE/ holding ``modules`` (name -> source), where the declarations are read."""
    from swm import codegraph

    folder = tmp_path / "swm" / package
    folder.mkdir(parents=True)
    for path in (tmp_path / "swm" / "__init__.py", folder / "__init__.py"):
        path.write_text("")
    for name, source in modules.items():
        (folder / f"{name}.py").write_text(source)
    monkeypatch.setattr(codegraph, "ROOT", tmp_path)
    return folder


def python_in(project: Path, code: str) -> subprocess.CompletedProcess:
    """``python -c CODE`` in ``project``, whose swm it imports (the current directory comes
    first on sys.path)."""
    return subprocess.run([sys.executable, "-c", code], cwd=project, env=run_env(), capture_output=True, text=True)


@pytest.fixture(scope="session")
def smoke_project(tmp_path_factory) -> Path:
    """A copy of the project in which the whole smoke DAG has been built once."""
    project = copy_project(tmp_path_factory.mktemp("smoke"))
    snakemake(project, *SMOKE)
    return project
