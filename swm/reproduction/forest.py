"""Verb `forest`: the forest plot of the claims' verdicts, one panel per section of the paper.

Each row is one claim of a number (a value, a range or a ratio) at one object count: our
estimate and its interval, the paper's number and the band the margin allows around it, all
divided by the paper's number, so that every claim reads on one axis where 1 is the paper.
The dot's colour is the claim's verdict. What is plotted is read from results/claims.json
alone (its ``detail`` per N), so the figure reruns exactly when the verdicts do.
"""

from __future__ import annotations

import re

from matplotlib.patches import Patch

from swm.errors import PipelineError
from swm.io import read_json
from swm.results import figure, verb
from swm.results.verdicts import COLOURS, VERDICTS
from swm.verb import Contract

PLOTTED = ("value", "range", "ratio")  # the checks of one number against the paper's
ROMAN = {"I": 1, "V": 5, "X": 10}
SPAN = 10.0  # the axis runs from a tenth of the paper's number to ten times it; a longer interval is cut there
BAND = "#e5e7eb"  # the margin's band


def section_order(section: str) -> tuple[int, int]:
    """The paper's order: the abstract, then Sec. I..., then App. A..."""
    found = re.match(r"(Sec|App)\. (\w+)", section)
    if found is None:
        return (0, 0)
    kind, mark = found.groups()
    if kind == "App":
        return (2, ord(mark[0]))
    values = [ROMAN[c] for c in mark]
    return (1, sum(-v if v < after else v for v, after in zip(values, [*values[1:], 0])))


def rows(claims: list[dict]) -> dict[str, list[tuple]]:
    """{section: [(label, verdict, ours, (low, high), (target low, high))]}, each relative to the paper."""
    found: dict[str, list[tuple]] = {}
    for c in claims:
        if c.get("check") not in PLOTTED:
            continue
        per_n = sorted(((int(k), v) for k, v in (c.get("detail") or {}).items() if k.isdigit()))
        for n, at in per_n:
            paper = at.get("paper")
            if not isinstance(paper, (int, float)) or paper <= 0 or "interval" not in at:
                continue  # a claim of zero is judged against its contrast, not relative to the paper
            relative = [value / paper for value in (at["ours"], *at["interval"], *at["target"])]
            label = f"{c['id']} N={n}" if len(per_n) > 1 else c["id"]
            found.setdefault(c["section"], []).append((label, c["verdict"], relative[0], relative[1:3], relative[3:]))
    return dict(sorted(found.items(), key=lambda item: section_order(item[0])))


def plot(by_section: dict[str, list[tuple]], margin: float):
    counts = [len(found) for found in by_section.values()]
    fig = figure.figure(figure.TEXT_WIDTH, 0.6 + 0.125 * sum(counts) + 0.3 * len(counts))
    axes = fig.subplots(len(counts), 1, sharex=True, gridspec_kw={"height_ratios": counts})
    axes = list(axes) if len(counts) > 1 else [axes]
    for ax, (section, found) in zip(axes, by_section.items()):
        for y, (_, verdict, ours, (low, high), (t_low, t_high)) in enumerate(found):
            ax.barh(y, t_high - t_low, left=t_low, height=0.7, color=BAND, zorder=0)
            ax.plot([max(low, 1 / SPAN), min(high, SPAN)], [y, y], color=COLOURS[verdict], lw=1.0, zorder=2)
            ax.plot([ours], [y], "o", color=COLOURS[verdict], ms=3.5, zorder=3)
        ax.axvline(1.0, color="#333333", lw=0.8, zorder=1)
        ax.set_yticks(range(len(found)), [label for label, *_ in found], fontsize=5.5)
        ax.set_ylim(len(found) - 0.5, -0.5)
        ax.set_title(section, loc="left", fontsize=7)
    axes[-1].set_xscale("log")
    axes[-1].set_xlim(1 / SPAN, SPAN)
    axes[-1].set_xlabel("ours / the paper's number (1: the paper; grey: the margin's band)")
    shown = {verdict for found in by_section.values() for _, verdict, *_ in found}
    handles = [axes[-1].plot([], [], "o-", color=COLOURS[v], ms=3.5, label=v)[0] for v in VERDICTS if v in shown]
    handles.append(Patch(color=BAND, label=f"within the margin (m = {margin:g})"))
    figure.legend_below(axes[-1], handles=handles, ncol=3, fontsize=6)
    return fig


def rendered(args: dict, cfg: dict, prov: verb.Provenance):
    document = read_json(args["claims"], required=("claims", "margin"))
    by_section = rows(document["claims"])
    if not by_section:
        raise PipelineError(f"{args['claims']}: no claim of a value, range or ratio to plot")
    return plot(by_section, document["margin"]["m"]), sum(map(len, by_section.values())), prov()


def main(job) -> None:
    fig, count, prov = verb.run(job, rendered, "claims")
    png = figure.save(fig, job.args.out, "Forest plot of the claims", prov)
    verb.report(job, f"{count} rows", f"{job.args.out}, {png}")


ARGUMENTS = verb.arguments(
    files=None,
    claims="the claims' verdicts, results/claims.json",
    out="PDF to write; the PNG goes beside it",
    config="JSON: {}",
)
CONTRACT = Contract(ARGUMENTS, main)  # no rebuild: it records no lineage of its numbers
