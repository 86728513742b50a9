"""What every render verb shares: `[NAME] METRIC_FILES... --out OUT --config JSON`, the
provenance of its inputs, one output and one line of log."""

from __future__ import annotations

from typing import Iterable

from swm.errors import PipelineError
from swm.io import write_text
from swm.render.lineage import Lineage
from swm.provenance import Job


def add_arguments(
    parser,
    *,
    out: str,
    config: str,
    metrics: str = "metric JSON files",
    name: tuple[str, Iterable[str]] | None = None,
    **required: str,
) -> None:
    """``name`` is (help, choices) of a verb that renders one of several things; each
    keyword of ``required`` becomes a required option placed before --out."""
    if name is not None:
        text, choices = name
        parser.add_argument("name", choices=sorted(choices), help=text)
    parser.add_argument("metrics", nargs="+", help=metrics)
    for option, text in {**required, "out": out, "config": config}.items():
        parser.add_argument(f"--{option}", required=True, help=text)


def settings(what: str, entry: dict, cfg: dict) -> dict:
    """The settings an output's declaration names (``swm.render.outputs``), from --config."""
    missing = [key for key in entry.get("config", {}) if key not in cfg]
    if missing:
        raise PipelineError(f"{what}: --config needs {', '.join(missing)}")
    return {key: cfg[key] for key in entry.get("config", {})}


def inputs(job: Job, *first: str) -> tuple[list[str], dict]:
    """The metric files, sorted, and the job's provenance over ``first`` and then them."""
    paths = sorted(job.args.metrics)
    return paths, job.provenance(inputs=[*first, *paths])


def write(job: Job, text: str, summary: str, lineage: Lineage | None = None) -> None:
    """The artifact, and beside it the lineage of its numbers if it has one."""
    write_text(job.args.out, text)
    if lineage is not None:
        lineage.write(job.args.out)
    report(job, summary)


def report(job: Job, summary: str, written: str | None = None) -> None:
    """``table headline: 4 metric files -> tables/headline.tex``"""
    what = f"{job.verb} {job.args.name}" if "name" in vars(job.args) else job.verb
    print(f"{what}: {summary} -> {written or job.args.out}")
