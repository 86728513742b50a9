"""The locked environment: the lock against pyproject's ranges and this interpreter, the conda
file rendered from it, and the numeric packages' versions in each job's rerun key."""

from __future__ import annotations

import re
import tomllib

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from conftest import ROOT, SMOKE, snakemake, swm_cli
from swm import codegraph, environment
from swm.audit.chain import Chain
from swm.verbs import VERBS


def requirements() -> list[Requirement]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = [r for group in project["optional-dependencies"].values() for r in group]
    return [Requirement(r) for r in [*project["dependencies"], *extras]]


def test_the_lock_pins_every_dependency_within_the_ranges_of_pyproject():
    pins = environment.locked()
    for req in requirements():
        name = canonicalize_name(req.name)
        assert name in pins, f"{req.name} is not in requirements.lock: run ./relock.sh"
        assert req.specifier.contains(pins[name], prereleases=True), f"{name}=={pins[name]} is outside {req}"
    lock = environment.LOCK.read_text()
    for name in pins:  # every pin carries the hashes pip checks
        assert re.search(rf"^{re.escape(name)}==\S+ \\\n\s+--hash=sha256:[0-9a-f]{{64}}", lock, re.M | re.I), name


def test_the_choices_of_requirements_in_are_what_the_lock_holds():
    pins = environment.locked()
    chosen = environment.locked((ROOT / "requirements.in").read_text())
    assert chosen["mujoco"] == pins["mujoco"] == pins["mujoco-core"]
    assert {name: pins[name] for name in chosen} == chosen


def test_this_interpreter_has_exactly_the_locked_versions():
    assert environment.drift() == [], "reinstall with ./install.sh"


def test_the_conda_environment_is_rendered_from_the_lock():
    text = environment.CONDA_ENV.read_text()
    assert text == environment.conda_env(environment.locked()), "stale: run ./relock.sh"
    assert f"      - mujoco=={environment.locked()['mujoco']}\n" in text and "      - scipy==" in text


def keyed(verb: str) -> set[str]:
    return set(codegraph.job_environment(codegraph.job_code([VERBS[verb].module])))


def test_a_jobs_key_names_the_numeric_packages_its_code_imports():
    assert keyed("generate") == {"mujoco", "mujoco-core", "numpy"}  # simulates; torch only in lazy readers
    assert keyed("train") == keyed("onestep") == {"numpy", "torch"}
    assert keyed("split") == keyed("table") == keyed("planstats") == {"numpy"}
    assert keyed("claims") == {"numpy", "scipy"}
    key = codegraph.job_key([VERBS["generate"].module])
    assert key.split(" ", 1)[1] == f"mujoco=={environment.installed('mujoco')} " + (
        f"mujoco-core=={environment.installed('mujoco-core')} numpy=={environment.installed('numpy')}"
    )


def fake_version(tmp_path, dist: str, version: str) -> dict:
    """An environment in which importlib.metadata reports ``dist`` at ``version`` (a
    dist-info ahead of site-packages): what the workflow and the audit would see after an
    upgrade, without installing one."""
    info = tmp_path / f"{dist}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: {version}\n")
    return {"PYTHONPATH": str(tmp_path)}


def dry_run(project, env=None) -> tuple[dict[str, int], str]:
    out = snakemake(project, *SMOKE, "-n", env=env).stdout
    table = out.split("Job stats:")[1].split("Reasons:")[0] if "Job stats:" in out else ""
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M) if m[1] != "total"}, out


def test_an_upgrade_reruns_the_jobs_whose_numbers_it_can_change_naming_both_versions(smoke_project, tmp_path):
    torch_now = environment.installed("torch")
    jobs, out = dry_run(smoke_project, fake_version(tmp_path / "torch", "torch", "9.9.9"))
    assert "generate" not in jobs and "split" not in jobs and jobs["train"] > 0 and jobs["evaluate"] > 0
    assert f"torch=={torch_now}' now: '" in out and "torch==9.9.9'" in out
    # planning reruns only where a learned model imagines: the oracle and the policies keep their episodes
    assert "condition=sparse_contact" in out and "condition=oracle" not in out and "condition=scripted" not in out

    mujoco_now = environment.installed("mujoco")
    env = fake_version(tmp_path / "mujoco", "mujoco", "9.9.9")
    jobs, out = dry_run(smoke_project, env)
    assert jobs["generate"] == 3 and jobs["split"] == 2 and jobs["train"] > 0  # and all that reads the data
    assert f"mujoco=={mujoco_now} mujoco-core" in out and "mujoco==9.9.9 mujoco-core" in out
    audit = swm_cli(smoke_project, "audit", "--all", check=False, env=env)
    assert audit.returncode == 1
    assert (
        f"data/N3/seed0/episodes.parquet was generated under other versions than this environment has: "
        f"mujoco {mujoco_now} -> 9.9.9"
    ) in audit.stdout
    assert dry_run(smoke_project)[0] == {}  # the locked versions again: nothing to do


def test_the_audit_names_a_tree_made_under_two_versions_of_one_package():
    chain = Chain()
    chain.nodes = {
        "data/N3/seed0/episodes.parquet": {"environment": {"mujoco": "4.0.1", "numpy": "2.4.6"}},
        "data/N3/seed1/episodes.parquet": {"environment": {"mujoco": "4.1.0", "numpy": "2.4.6"}},
        "data/N3/seed2/episodes.parquet": {"environment": {"mujoco": "4.1.0", "numpy": "2.4.6"}},
        "tables/headline.tex": {"environment": {"numpy": "2.4.6"}},
    }
    assert chain.mixed() == [
        "the tree mixes environments: mujoco 4.0.1 (1 artifacts, e.g. data/N3/seed0/episodes.parquet), "
        "4.1.0 (2 artifacts, e.g. data/N3/seed1/episodes.parquet)"
    ]
