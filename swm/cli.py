"""`python -m swm VERB ...`: one verb per rule kind.

``VERBS`` is the one map from a verb to its module: the CLI dispatches through it and the
workflow derives each rule's code from it (``swm.codegraph``). Verb modules are imported
only when their verb runs, so a job loads its own verb's import graph and nothing else.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import shlex
import sys
import time
from typing import NamedTuple

from swm import codegraph
from swm.config import check_slice
from swm.errors import PipelineError
from swm.eval.kinds import metric_kinds
from swm.provenance import Job


WORK_MARK = "swm work:"
COMMAND_MARK = "swm command:"
THEN = "::"  # separates invocations run one after another in one process


class Verb(NamedTuple):
    module: str
    help: str
    job: bool = True  # run by a rule: its log gets the work line benchmarks/dag.py reads


# the verbs of the metric kinds come from their modules' declarations (swm.eval.kinds)
VERBS = {
    "generate": Verb("swm.data.generate", "simulate episodes and write transitions"),
    "split": Verb("swm.data.split", "episode-level train/val/test split with the leakage guard"),
    "guard": Verb("swm.data.guard", "check written split files for shared episodes or fingerprints"),
    "train": Verb("swm.train", "train one model on one (N, seed) and keep the best-validation checkpoint"),
    **{kind: Verb(metric["module"], metric["help"]) for kind, metric in metric_kinds().items()},
    "plan": Verb("swm.plan.episodes", "play planning episodes of one condition (CEM on a model or the simulator)"),
    "planstats": Verb("swm.plan.stats", "success rate, final distance and time per step of a condition's episodes"),
    "table": Verb("swm.render.tables", "render a LaTeX table from metric files"),
    "figure": Verb("swm.render.figures", "render a figure (PDF and PNG) from metric files"),
    "numbers": Verb("swm.render.numbers", "render the LaTeX macros of every number the text quotes"),
    "compare": Verb("swm.reproduction.compare", "the paper's reported numbers beside ours, cell by cell"),
    "claims": Verb("swm.reproduction.claims", "the paper's claims, each with a verdict computed from our metrics"),
    "robustness": Verb(
        "swm.reproduction.robustness", "how sure each verdict is: the seeds, the simulator, the yaw metric"
    ),
    "reproduction": Verb(
        "swm.reproduction.document",
        "the reproduction PDF (every table, figure and claim; pdflatex) and the claims as HTML",
    ),
    "audit": Verb(
        "swm.audit", "trace a number or artifact to its files, code and config, and check every link", job=False
    ),
    "claims-diff": Verb(
        "swm.audit.claims_diff",
        "two builds' verdicts side by side, flips first, and what differs between them",
        job=False,
    ),
}


def top_parser() -> argparse.ArgumentParser:
    lines = "\n".join(f"  {name:<12}{verb.help}" for name, verb in VERBS.items())
    return argparse.ArgumentParser(
        prog="python -m swm",
        description=f"Sparse world models pipeline.\n\nverbs:\n{lines}\n\n`python -m swm VERB --help` for a verb. "
        f"`VERB ARGS {THEN} VERB ARGS ...` runs several in one process (what grouped rules do).",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def parse(argv: list[str]) -> Job:
    """One ``VERB ARGS...`` invocation, parsed (argparse exits on bad arguments; a bad --config
    raises a PipelineError, one line like every other bad input)."""
    name, rest = argv[0], argv[1:]
    verb = VERBS[name]
    module = importlib.import_module(verb.module)
    parser = argparse.ArgumentParser(prog=f"python -m swm {name}", description=verb.help)
    module.add_arguments(parser)
    args = parser.parse_args(rest)
    cfg = {}
    if getattr(args, "config", None) is not None:
        try:
            cfg = json.loads(args.config)
        except json.JSONDecodeError as err:
            raise PipelineError(f"--config of {name} is not valid JSON ({err}); pass one JSON object") from None
        check_slice(name, cfg)
    return Job(name, verb.module, args, cfg)


def run(job: Job) -> None:
    codegraph.LOADED_BY_NAME.clear()  # each run's provenance names what that run loaded by name
    start = time.perf_counter()
    importlib.import_module(job.module).main(job)
    if VERBS[job.verb].job:  # the job's own work, after start-up and imports
        print(f"{WORK_MARK} {time.perf_counter() - start:.3f} s", file=sys.stderr)


def split_runs(argv: list[str]) -> list[list[str]]:
    runs, current = [], []
    for arg in argv:
        if arg == THEN:
            runs.append(current)
            current = []
        else:
            current.append(arg)
    return [*runs, current]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    runs = split_runs(argv)
    if not runs[0] or runs[0][0] not in VERBS:
        parser = top_parser()
        if runs[0] and runs[0][0] not in ("-h", "--help"):
            parser.error(f"unknown verb '{runs[0][0]}'; choose one of {', '.join(VERBS)}")
        parser.print_help()
        return 0 if runs[0] else 2
    unknown = [r[0] if r else "(nothing)" for r in runs if not r or r[0] not in VERBS]
    if unknown:
        top_parser().error(f"after '{THEN}' comes a verb, not {unknown[0]}; choose one of {', '.join(VERBS)}")
    try:
        jobs = [parse(r) for r in runs]  # every invocation's arguments are checked before any runs
        if all(VERBS[job.verb].job for job in jobs):  # a rule's job: its log starts with how to rerun it by hand
            print(f"{COMMAND_MARK} python -m swm {shlex.join(argv)}", flush=True)  # stdout: an error stays one line
        for job in jobs:
            run(job)
    except PipelineError as err:
        print(f"error: {' '.join(str(err).split())}", file=sys.stderr)  # one line, whatever the message holds
        return 1
    except BrokenPipeError:  # the reader stopped early (`audit ... | head`): not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error at exit's flush
        return 0
    return 0
