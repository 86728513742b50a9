"""Killed and repeated runs with real processes and signals: nothing a killed job leaves is
taken as finished, the rerun gives the bytes of an uninterrupted run, a locked tree is
refused, a finished tree does nothing, a deleted intermediate rebuilds its branch only.

Local jobs run in Snakemake's process group (`bash -c` children of its threads), so "the
job's process group" is Snakemake's: killing it kills Snakemake and every job at once."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil

from conftest import SMOKE, UMASK, copy_project, run_env, snakemake
from swm.io import STOP_BEFORE_RENAME
from test_workflow import deterministic_outputs, digests, planned

MODEL = "results/models/dense/N3/seed0/model.pt"  # generate, split, then a 25-epoch training job
LOCKED = "Error: Directory cannot be locked."


def start(project, *targets, stop_before: str | None = None) -> subprocess.Popen:
    """Snakemake on the smoke profile in the background, leading a process group of its own;
    ``stop_before``: an output whose writer stops itself just before putting it in place."""
    log = open(project / "snakemake.out", "w")
    env = run_env() | ({STOP_BEFORE_RENAME: stop_before} if stop_before else {})
    return subprocess.Popen(
        [sys.executable, "-m", "snakemake", "--cores", "2", *SMOKE, *targets],
        cwd=project,
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,
        preexec_fn=lambda: os.umask(UMASK),
    )


def said(done: subprocess.CompletedProcess) -> str:
    return done.stdout + done.stderr  # Snakemake logs to stderr, some errors to stdout


def wait_for(condition, what, timeout=300.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = condition()
        if found:
            return found
        time.sleep(0.01)
    raise AssertionError(f"timed out waiting for {what}")


def verb_process(run: subprocess.Popen, verb: str) -> psutil.Process | None:
    """The running `python -m swm VERB` under Snakemake, once it has started."""
    for child in psutil.Process(run.pid).children(recursive=True):
        try:
            cmd = child.cmdline()
        except psutil.NoSuchProcess:
            continue
        if cmd[1:4] == ["-m", "swm", verb]:
            return child
    return None


def stopped(proc: psutil.Process) -> bool:
    try:
        return proc.status() == psutil.STATUS_STOPPED
    except psutil.NoSuchProcess:
        return False


def frozen_training(project, run) -> psutil.Process:
    """The training job's verb, stopped by itself with its checkpoint written to a temporary,
    just before the rename (io.STOP_BEFORE_RENAME): the moment a kill leaves most behind. By
    then it has asked to die with its parent (swm/__main__.py)."""
    verb = wait_for(lambda: verb_process(run, "train"), "the training job's verb")
    wait_for(lambda: stopped(verb), "the training verb to stop before putting its checkpoint in place")
    log = (project / "logs/train/dense_N3.log").read_text()
    assert f"swm: stopped before putting {MODEL} in place" in log and "wrote" not in log
    assert not (project / MODEL).exists() and temporaries_of(project / MODEL)
    return verb


def temporaries_of(path: Path) -> list[Path]:
    return list(path.parent.glob(f".{path.name}.*.tmp"))


def gone(proc: psutil.Process) -> bool:
    try:
        return proc.status() == psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return True


def same_bytes_as_uninterrupted(project, reference):
    """Every artifact of the rerun tree, byte for byte as the session's uninterrupted smoke run."""
    paths = deterministic_outputs(project)
    assert paths and not [p for p in paths if p.rsplit("/", 1)[-1].startswith(".")], paths  # no temporaries left
    assert digests(project, paths) == digests(reference, paths)


def test_killing_the_job_process_group_mid_training_then_unlock_and_rerun(smoke_project, tmp_path):
    project = copy_project(tmp_path)
    run = start(project, MODEL, stop_before=MODEL)
    verb = frozen_training(project, run)
    assert os.getpgid(verb.pid) == run.pid
    os.killpg(run.pid, signal.SIGSTOP)  # the whole run frozen inside the training job, holding the lock
    second = snakemake(project, *SMOKE, MODEL, check=False)
    assert second.returncode == 1 and LOCKED in said(second)  # Snakemake's own refusal
    os.killpg(run.pid, signal.SIGKILL)
    run.wait()
    wait_for(lambda: gone(verb), "the training verb to die")
    assert not (project / MODEL).exists() and temporaries_of(project / MODEL)  # the rerun's write removes it
    refused = snakemake(project, *SMOKE, MODEL, check=False)  # the killed run's lock is still there
    assert refused.returncode == 1 and LOCKED in said(refused) and "--unlock" in said(refused)
    snakemake(project, *SMOKE, "--unlock")
    rerun = snakemake(project, *SMOKE, MODEL)
    assert "rule train:" in said(rerun) and "rule generate:" not in said(rerun)  # data was done before the kill
    same_bytes_as_uninterrupted(project, smoke_project)


def test_killing_snakemake_mid_generation_leaves_its_job_marked_incomplete(smoke_project, tmp_path):
    project = copy_project(tmp_path)
    target = "data/N3/seed0/split.json"
    run = start(project, target)
    verb = wait_for(lambda: verb_process(run, "generate"), "the generation job")
    os.kill(run.pid, signal.SIGKILL)  # Snakemake alone: its job runs on, orphaned, and writes its file
    run.wait()
    psutil.wait_procs([verb], timeout=120)
    episodes = project / "data/N3/seed0/episodes.parquet"
    assert episodes.is_file()
    strict = snakemake(
        project,
        "--workflow-profile",
        "none",
        "-n",
        target,
        "--configfile",
        "config.yaml",
        "workflow/profiles/smoke/study.yaml",
        check=False,
    )
    assert strict.returncode == 1 and "IncompleteFilesException" in said(strict), said(strict)
    assert "Incomplete files:\ndata/N3/seed0/episodes.parquet" in said(strict)
    snakemake(project, *SMOKE, "--unlock")
    rerun = snakemake(project, *SMOKE, target)  # profiles/default: --rerun-incomplete
    assert "rule generate:" in said(rerun) and "rule split:" in said(rerun)
    same_bytes_as_uninterrupted(project, smoke_project)


def test_killing_a_jobs_shell_takes_its_verb_along(tmp_path):
    """The verb dies with its parent (PR_SET_PDEATHSIG), so nothing writes the outputs of the
    job after Snakemake has failed it and removed its incomplete marker."""
    project = copy_project(tmp_path)
    run = start(project, MODEL, stop_before=MODEL)
    verb = frozen_training(project, run)
    shell = verb.parent()
    assert shell.cmdline()[0].endswith("bash") and shell.ppid() == run.pid
    shell.kill()  # the stopped verb cannot finish on its own: only its death signal ends it
    try:
        wait_for(lambda: gone(verb), "the training verb to die with its shell", timeout=10)
    finally:
        if not gone(verb):
            verb.kill()
    assert run.wait(timeout=120) == 1
    assert "Error in rule train:" in (project / "snakemake.out").read_text()
    assert not (project / MODEL).exists()
    assert {w.get("model") for rule, w in planned(project, MODEL) if rule == "train"} == {"dense"}


def test_a_second_run_after_a_finished_one_does_nothing(smoke_project):
    before = {p: os.stat(smoke_project / p).st_mtime_ns for p in deterministic_outputs(smoke_project)}
    done = snakemake(smoke_project, *SMOKE)
    assert "Nothing to be done" in said(done)
    assert {p: os.stat(smoke_project / p).st_mtime_ns for p in before} == before


def test_deleting_one_split_file_rebuilds_just_its_branch(smoke_project):
    val = smoke_project / "data/N3/seed0/val.parquet"
    branch = planned(smoke_project, "--forcerun", "data/N3/seed0/val.parquet")
    aside = val.with_name("val.parquet.aside")
    os.replace(val, aside)
    try:
        jobs = planned(smoke_project)
    finally:
        os.replace(aside, val)  # the same file, mtime and all
    assert sorted(map(str, jobs)) == sorted(map(str, branch))
    assert [w for rule, w in jobs if rule == "split"] == [{"dataset": "N3/seed0"}]
    assert not any(rule == "generate" for rule, _ in jobs)  # the episodes it is split from are kept
    assert ("train", {"model": "dense", "data": "N3"}) in jobs
