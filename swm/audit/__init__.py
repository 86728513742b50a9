"""Verb `audit`: where a number comes from, and whether its chain still holds.

`python -m swm audit TARGET [--row R --col C] [--json] [--recompute] [--brief]` or `audit --all`.
TARGET is an artifact path (every input back to the episodes), a table and one of its
cells (`tables/headline.tex --row 'N=3' --col 'sparse F1'`), a figure and one of its plotted
series (`figures/worldmodel.pdf --row '(a) rollout N=3' --col 'sparse'`), or a macro
(`'\\SparseFoneNThree'`, backslash optional). A number's chain starts at the metric files and
fields its lineage recorded (``swm.results.lineage``) and goes through each checkpoint, split
and episodes file (``chain``). Every recorded input hash and code fingerprint is compared
with the file now, and every recorded version of a numeric package (MuJoCo, torch, numpy,
scipy: ``swm.environment``) with this interpreter's; each difference is a stale link, printed
by name, and the exit status is 1, as is a tree made under two versions of one package. `--recompute` re-derives the numbers from the metric files and compares them with the
printed text (a series: with the values its lineage recorded). `--all` checks every
artifact under data/, results/, tables/ and figures/ (each file hashed once), and with
`--recompute` every number of every table and every series of every figure.
"""

from __future__ import annotations

import json
from pathlib import Path

from swm.audit import cells, show
from swm.audit.chain import LINEAGE_VERBS, Chain, artifacts
from swm.errors import PipelineError
from swm.verb import Argument, Contract


ARGUMENTS = (
    Argument("target", nargs="?", help="artifact path, or a macro name of tables/numbers.tex"),
    Argument("--row", help="a table row or a figure's panel, e.g. 'N=3', '(a) rollout N=3'"),
    Argument("--col", help="a table column or a figure's series, e.g. 'sparse F1', 'sparse'"),
    Argument("--json", action="store_true", help="the audit as one JSON document"),
    Argument("--recompute", action="store_true", help="re-derive the numbers and compare the printed text"),
    Argument("--all", action="store_true", help="check every artifact of the tree"),
    Argument("--brief", action="store_true", help="list a step's code files only where they differ"),
)


def resolve(args) -> tuple[str, list[str] | None]:
    """(artifact, the names of its numbers to audit, or None for the artifact as a whole)."""
    if args.target is None:
        raise PipelineError("audit: name a TARGET (an artifact or a macro), or --all")
    if Path(args.target).is_file():
        if args.row is None and args.col is None:
            return args.target, None
        return args.target, cells.select(args.target, cells.lineage_of(args.target), args.row, args.col)
    if args.row is not None or args.col is not None:
        raise PipelineError(
            f"{args.target}: file not found (--row and --col select a cell of a table or a series of a figure)"
        )
    artifact, name = cells.find_macro(args.target)
    return artifact, [name]


def audit_numbers(chain: Chain, artifact: str, names: list[str], recompute: bool) -> list[dict]:
    numbers = cells.lineage_of(artifact)
    found = [{"name": n, "entry": numbers[n]} for n in names]
    if recompute:
        for item, check in zip(found, cells.recompute(artifact, names, numbers)):
            item["recompute"] = check
            if not check["ok"]:
                chain.flag(cells.describe(artifact, check, item["entry"]))
    return found


def run(args) -> dict:
    chain = Chain()
    report = {"numbers": [], "roots": []}
    if args.all:
        report["roots"] = artifacts()
        for path in report["roots"]:
            node = chain.walk(path)
            if args.recompute and node.get("verb") in LINEAGE_VERBS and Path(cells.sidecar(path)).is_file():
                numbers = cells.lineage_of(path)
                audit_numbers(chain, path, sorted(numbers), True)
    else:
        artifact, names = resolve(args)
        only = None
        if names is not None:
            numbers = cells.lineage_of(artifact)
            only = {r["file"] for n in names for r in numbers[n]["reads"]}
        chain.walk(artifact, only)
        if names is None and args.recompute and Path(cells.sidecar(artifact)).is_file():
            names = sorted(cells.lineage_of(artifact))
        if names is not None:
            report["numbers"] = audit_numbers(chain, artifact, names, args.recompute)
        report["roots"] = [artifact]
    for line in chain.mixed():
        chain.flag(line)
    return {**report, "artifacts": chain.nodes, "stale": chain.stale}


def main(job) -> None:
    args = job.args
    report = run(args)
    if args.json:
        print(json.dumps(report, indent=1, sort_keys=True))
    elif args.all:
        print(show.summary(report))
    else:
        print(show.tree(report, args.brief))
    if report["stale"]:
        raise PipelineError(f"audit: {len(report['stale'])} stale link(s), first: {report['stale'][0]}")


CONTRACT = Contract(ARGUMENTS, main)
