"""How many of the paper DAG's jobs an edit to each swm module reruns: the table of
docs/architecture.md, generated from the workflow itself.

`python -m swm.keytable` dry-runs the paper DAG (`snakemake -n --forceall`, the default
config) with SWM_JOB_CODE set, so that every job's rule writes what its code key holds (its
verbs' modules and what they load by name, ``workflow/rules/common.smk``), then asks
``swm.codegraph`` which definitions each job can run. For each module it prints how many jobs
an edit to one of its definitions reruns, fewest and most, and the core every job holds.
``--write FILE`` puts the table between FILE's markers; ``--check FILE`` exits 1 if FILE's
table is not the one the tree gives.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

from swm import codegraph
from swm.errors import PipelineError

BEGIN, END = "<!-- key table: python -m swm.keytable --write docs/architecture.md -->", "<!-- end of key table -->"


def dag_jobs(project: Path, *snakemake_args: str) -> list[tuple[tuple[str, ...], tuple[str, ...]]]:
    """(verb modules, modules loaded by name) of every job of the project's DAG that runs code."""
    with tempfile.TemporaryDirectory() as scratch:
        log = Path(scratch) / "jobs.jsonl"
        command = [
            sys.executable,
            "-m",
            "snakemake",
            "-n",
            "--forceall",
            "--nolock",
            "-c1",
            "--quiet",
            "all",
            *snakemake_args,
        ]
        done = subprocess.run(
            command, cwd=project, env={**os.environ, "SWM_JOB_CODE": str(log)}, capture_output=True, text=True
        )
        if done.returncode != 0:
            raise PipelineError(f"{' '.join(command)} failed in {project}:\n{done.stderr[-2000:]}")
        return [tuple(map(tuple, json.loads(line))) for line in log.read_text().splitlines()]


def reruns(jobs: list[tuple[tuple[str, ...], tuple[str, ...]]]) -> Counter:
    """{(module, definition): how many of ``jobs`` an edit to it reruns}."""
    by_roots = Counter(jobs)
    count: Counter = Counter()
    for (verbs, loaded), n in by_roots.items():
        for node in codegraph.job_nodes(verbs, loaded):
            count[node] += n
    return count


def table(jobs: list) -> str:
    count = reruns(jobs)
    every = [node for node, n in count.items() if n == len(jobs)]
    core_lines = sum(codegraph.parse(m).nodes[name][3] for m, name in every)
    rows = []
    for path in sorted((codegraph.ROOT / codegraph.PACKAGE).rglob("*.py")):
        relative = path.relative_to(codegraph.ROOT).as_posix()
        module = codegraph.module_name(relative)
        nodes = codegraph.parse(module).nodes
        n = [count[module, name] for name, node in nodes.items() if name != codegraph.EFFECTS or node[3]]
        spread = "no code" if not n else f"{min(n)}" if min(n) == max(n) else f"{min(n)}–{max(n)}"
        rows.append(f"| `{relative}` | {spread} |")
    core_modules = sorted({m for m, _ in every})
    return "\n".join(
        [
            f"Of the paper DAG's {len(jobs)} jobs that run code, how many an edit to one definition of a "
            f"module (a def, a class, a top-level name, its import-time statements) reruns, fewest and most over its definitions. "
            f"Every job holds {len(every)} definitions, {core_lines} lines, of "
            + ", ".join(f"`{m}`" for m in core_modules)
            + ".",
            "",
            "| module | jobs an edit reruns |",
            "|---|---|",
            *rows,
        ]
    )


def placed(document: str, text: str, file: str) -> str:
    if BEGIN not in document or END not in document:
        raise PipelineError(f"{file}: has no key table markers; put {BEGIN} and {END} where it goes")
    head, rest = document.split(BEGIN, 1)
    return f"{head}{BEGIN}\n{text}\n{END}{rest.split(END, 1)[1]}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m swm.keytable", description=__doc__.split("\n\n")[0])
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--write", metavar="FILE", help="put the table between FILE's markers")
    where.add_argument("--check", metavar="FILE", help="exit 1 if FILE's table is not the tree's")
    args = parser.parse_args(argv)
    try:
        text = table(dag_jobs(codegraph.ROOT))
        file = args.write or args.check
        if file is None:
            print(text)
            return 0
        document = Path(file).read_text()
        wanted = placed(document, text, file)
        if args.check:
            if wanted != document:
                print(f"{file}: its key table is not the tree's; run python -m swm.keytable --write {file}")
                return 1
            print(f"{file}: the key table is current")
            return 0
        Path(file).write_text(wanted)
        print(f"key table -> {file}")
        return 0
    except PipelineError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
