"""`python -m swm VERB ...`: one verb per rule kind.

The CLI dispatches through ``swm.verbs.VERBS``, the one map from a verb to its module, and
builds each verb's parser and runs it from the contract its module declares (``swm.verb``).
Verb modules are imported only when their verb runs, so a job loads its own verb's modules
and nothing else.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import sys
import time

from swm import codegraph
from swm.config import check_slice
from swm.errors import PipelineError
from swm.provenance import Job
from swm.verbs import THEN, VERBS, contract


WORK_MARK = "swm work:"
COMMAND_MARK = "swm command:"


def top_parser() -> argparse.ArgumentParser:
    lines = "\n".join(f"  {name:<12}{verb.help}" for name, verb in VERBS.items())
    return argparse.ArgumentParser(
        prog="python -m swm",
        description=f"Sparse world models pipeline.\n\nverbs:\n{lines}\n\n`python -m swm VERB --help` for a verb. "
        f"`VERB ARGS {THEN} VERB ARGS ...` runs several in one process (what grouped rules do).",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def verb_parser(name: str) -> argparse.ArgumentParser:
    """The parser of verb ``name``: the arguments its contract declares."""
    parser = argparse.ArgumentParser(prog=f"python -m swm {name}", description=VERBS[name].help)
    contract(name).add_arguments(parser)
    return parser


def parse(argv: list[str]) -> Job:
    """One ``VERB ARGS...`` invocation, parsed (argparse exits on bad arguments; a bad --config
    raises a PipelineError, one line like every other bad input)."""
    name, rest = argv[0], argv[1:]
    args = verb_parser(name).parse_args(rest)
    cfg = {}
    if getattr(args, "config", None) is not None:
        try:
            cfg = json.loads(args.config)
        except json.JSONDecodeError as err:
            raise PipelineError(f"--config of {name} is not valid JSON ({err}); pass one JSON object") from None
        check_slice(name, cfg)
    return Job(name, VERBS[name].module, args, cfg)


def run(job: Job) -> None:
    codegraph.LOADED_BY_NAME.clear()  # each run's provenance names what that run loaded by name
    start = time.perf_counter()
    contract(job.verb).main(job)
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
