"""What every render verb shares: its arguments, the provenance of its inputs, its outputs
and one line of log; ``rendering`` makes a render verb's contract (``swm.verb``) of them.

A render verb's ``rendered(args, cfg, prov)`` makes its artifact from its arguments (as the
artifact's provenance records them), its --config and ``prov``, a function it calls once the
artifact is built (a builder loads its module as it builds, and the record lists the code the
job ran); ``run`` calls it for a job, ``rebuilder`` on what a provenance records (``swm audit``).
"""

from __future__ import annotations

from typing import Callable, Iterable

from swm.errors import PipelineError
from swm.io import write_text
from swm.provenance import Job, sha256
from swm.results.lineage import Lineage
from swm.verb import Argument, Contract

Provenance = Callable[[], dict]
Rendered = Callable[[dict, dict, Provenance], tuple]


def arguments(
    *,
    out: str,
    config: str,
    files: tuple[str, str] | None = ("metrics", "metric JSON files"),
    name: tuple[str, Iterable[str]] | None = None,
    **required: str | tuple[str, str],
) -> tuple[Argument, ...]:
    """The arguments of a render verb: ``name`` (help, choices in order) of a verb that renders one
    of several things; ``files`` (name, help) of positional inputs; each keyword of ``required`` a
    required option before --out, its value the help or (help, nargs) ("*": may be left out)."""
    found = []
    if name is not None:
        text, choices = name
        found.append(Argument("name", choices=choices, help=text))
    if files is not None:
        found.append(Argument(files[0], nargs="+", help=files[1]))
    for option, text in {**required, "out": out, "config": config}.items():
        help_text, nargs = text if isinstance(text, tuple) else (text, None)
        optional = {"required": False, "default": []} if nargs == "*" else {"required": True}  # "*": none is a list
        found.append(Argument(f"--{option.replace('_', '-')}", nargs=nargs, help=help_text, **optional))
    return tuple(found)


def settings(what: str, entry: dict, cfg: dict) -> dict:
    """The settings an output's declaration names (the render outputs' ``config``), from --config."""
    missing = [key for key in entry["config"] if key not in cfg]
    if missing:
        raise PipelineError(f"{what}: --config needs {', '.join(missing)}")
    return {key: cfg[key] for key in entry["config"]}


def recorded(args: dict) -> dict:
    """A verb's arguments with its metric files sorted, as it reads them."""
    return {**args, "metrics": sorted(args["metrics"])} if "metrics" in args else dict(args)


def run(job: Job, rendered: Rendered, *inputs: str) -> tuple:
    """``rendered`` on the job's arguments, with the provenance of the files ``inputs`` names
    (argument names, each one file or a list) and then of its metric files."""
    args = recorded(vars(job.args))
    files = [f for key in (*inputs, "metrics") if key in args for f in _listed(args[key])]
    digests = {str(f): sha256(f) for f in files}  # before they are read: a missing one fails naming it
    return rendered(args, job.config, lambda: job.provenance(inputs=files, digests=digests))


def drawing(rendered: Rendered, title: str, counted: str, *inputs: str) -> Callable[[Job], None]:
    """The ``main`` of a verb that draws one figure from the files ``inputs`` names: ``rendered``
    gives (figure, how many ``counted`` it draws, provenance); the PDF and its PNG are saved."""

    def main(job: Job) -> None:
        from swm.results import figure  # matplotlib, for the verbs that draw

        fig, count, prov = run(job, rendered, *inputs)
        png = figure.save(fig, job.args.out, title, prov)
        report(job, f"{count} {counted}", f"{job.args.out}, {png}")

    return main


def rebuilder(rendered: Rendered) -> Callable[[dict], tuple]:
    """A verb's ``rebuild``: its (text or None, lineage) from a provenance, on its inputs as they are now."""

    def rebuild(prov: dict) -> tuple:
        return rendered(recorded(prov["args"]), prov["config"], lambda: prov)[:2]

    return rebuild


def _listed(value) -> list[str]:
    return list(value) if isinstance(value, list) else [value]


def write_out(job: Job, text: str, lineage: Lineage | None = None, *_) -> str:
    """The artifact at --out, and beside it the lineage of its numbers if it has one."""
    write_text(job.args.out, text)
    if lineage is not None:
        lineage.write(job.args.out)
    return job.args.out


def metric_files(args: dict, *_) -> str:
    """The summary of a verb that renders one thing of its metric files."""
    return f"{len(args['metrics'])} metric files"


def report(job: Job, summary: str, written: str | None = None) -> None:
    """``table headline: 4 metric files -> tables/headline.tex``"""
    what = f"{job.verb} {job.args.name}" if "name" in vars(job.args) else job.verb
    print(f"{what}: {summary} -> {written or job.args.out}")


def rendering(
    declared: tuple[Argument, ...],
    rendered: Rendered,
    summary: Callable[..., str],
    *inputs: str,
    save: Callable[..., str] = write_out,
    rebuild: Callable[[dict], tuple] | None = None,
) -> Contract:
    """The contract of a render verb: ``summary(args, *result)`` words its log line; ``inputs`` are
    the arguments besides its metric files whose digests its provenance records (``run``);
    ``save(job, *result)`` writes the result and returns what it wrote."""

    def main(job: Job) -> None:
        result = run(job, rendered, *inputs)
        written = save(job, *result)
        report(job, summary(vars(job.args), *result), written)

    return Contract(declared, main, rebuild or rebuilder(rendered))
