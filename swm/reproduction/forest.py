"""Verb `forest`: the forest plot of the claims' verdicts, one panel per part of the paper.

Each row is one claim of a number (a value, a range or a ratio) at one object count: our
estimate and its interval, the paper's number and the band the margin allows around it, all
divided by the paper's number, so that every claim reads on one axis where 1 is the paper.
The dot's colour is the claim's verdict. What is plotted is read from results/claims.json
alone (its ``detail`` per N), so the figure reruns exactly when the verdicts do.
"""

from __future__ import annotations

from matplotlib.patches import Patch

from swm.errors import PipelineError
from swm.io import read_json
from swm.results import figure, parts as paper_parts, verb
from swm.results.verdicts import COLOURS, VERDICTS
from swm.verb import Contract

PLOTTED = ("value", "range", "ratio")  # the checks of one number against the paper's
SPAN = 10.0  # the axis runs from a tenth of the paper's number to ten times it; a longer interval is cut there
BAND = "#e5e7eb"  # the margin's band


def rows(claims: list[dict], parts: list[dict]) -> dict[str, list[tuple]]:
    """{part's title: [(label, verdict, ours, (low, high), (target low, high))]}, each relative to
    the paper, the parts in the paper's order."""
    found: dict[str, list[tuple]] = {}
    for part, these in paper_parts.grouped(parts, [c for c in claims if c.get("check") in PLOTTED]):
        for c in these:
            per_n = sorted(((int(k), v) for k, v in (c.get("detail") or {}).items() if k.isdigit()))
            for n, at in per_n:
                paper = at.get("paper")
                if "paper_count" in at:  # a success rate: solved / played
                    paper = at["paper_count"][0] / at["paper_count"][1]
                if not isinstance(paper, (int, float)) or paper <= 0 or "interval" not in at:
                    continue  # a claim of zero is judged against its contrast, a range without a number by its bounds
                relative = [value / paper for value in (at["ours"], *at["interval"], *at["target"])]
                label = f"{c['id']} N={n}" if len(per_n) > 1 else c["id"]
                title = paper_parts.category(parts, part)
                found.setdefault(title, []).append((label, c["verdict"], relative[0], relative[1:3], relative[3:]))
    return found


def plot(by_part: dict[str, list[tuple]], margin: float):
    counts = [len(found) for found in by_part.values()]
    fig = figure.figure(figure.TEXT_WIDTH, 0.6 + 0.125 * sum(counts) + 0.3 * len(counts))
    axes = fig.subplots(len(counts), 1, sharex=True, gridspec_kw={"height_ratios": counts})
    axes = list(axes) if len(counts) > 1 else [axes]
    for ax, (part, found) in zip(axes, by_part.items()):
        for y, (_, verdict, ours, (low, high), (t_low, t_high)) in enumerate(found):
            ax.barh(y, t_high - t_low, left=t_low, height=0.7, color=BAND, zorder=0)
            ax.plot([max(low, 1 / SPAN), min(high, SPAN)], [y, y], color=COLOURS[verdict], lw=1.0, zorder=2)
            marker = "<" if ours < 1 / SPAN else ">" if ours > SPAN else "o"  # off the axis: at its edge
            ax.plot(
                [min(max(ours, 1 / SPAN), SPAN)], [y], marker, color=COLOURS[verdict], ms=3.5, zorder=3, clip_on=False
            )
        ax.axvline(1.0, color="#333333", lw=0.8, zorder=1)
        ax.set_yticks(range(len(found)), [label for label, *_ in found], fontsize=5.5)
        ax.set_ylim(len(found) - 0.5, -0.5)
        ax.set_title(part, loc="left", fontsize=7)
    axes[-1].set_xscale("log")
    axes[-1].set_xlim(1 / SPAN, SPAN)
    axes[-1].set_xlabel("ours / the paper's number (1: the paper; grey: the margin's band)")
    shown = {verdict for found in by_part.values() for _, verdict, *_ in found}
    handles = [axes[-1].plot([], [], "o-", color=COLOURS[v], ms=3.5, label=v)[0] for v in VERDICTS if v in shown]
    handles.append(Patch(color=BAND, label=f"within the margin (m = {margin:g})"))
    figure.legend_below(axes[-1], handles=handles, ncol=3, fontsize=6)
    return fig


def rendered(args: dict, cfg: dict, prov: verb.Provenance):
    document = read_json(args["claims"], required=("claims", "margin"))
    by_part = rows(document["claims"], paper_parts.read(args["parts"]))
    if not by_part:
        raise PipelineError(f"{args['claims']}: no claim of a value, range or ratio to plot")
    return plot(by_part, document["margin"]["m"]), sum(map(len, by_part.values())), prov()


ARGUMENTS = verb.arguments(
    files=None,
    claims="the claims' verdicts, results/claims.json",
    parts="workflow/reference/parts.yaml (the panels: the paper's parts, in its order)",
    out="PDF to write; the PNG goes beside it",
    config="JSON: {}",
)
CONTRACT = Contract(
    ARGUMENTS, verb.drawing(rendered, "Forest plot of the claims", "rows", "claims", "parts")
)  # no rebuild: it records no lineage of its numbers
