"""Verb `heatmap`: the robustness axes as a picture, every claim against every axis.

A row is a claim, under a heading row for each part of the paper, in its order; a column its
verdict as built and then under each axis of results/robustness.json (a seed left out, another
build, upright boxes), coloured by that verdict. A cell of the seeds left out is coloured when every such build agrees with the
verdict as built, and grey with the share that agrees when they do not.
"""

from __future__ import annotations

import math

from matplotlib.colors import to_rgb
from matplotlib.patches import Patch

from swm.errors import PipelineError
from swm.io import read_json
from swm.results import figure, parts as paper_parts, verb
from swm.results.verdicts import COLOURS, VERDICTS
from swm.verb import Contract

AS_BUILT = "as built"
SPLIT = "#d1d5db"  # the seeds left out do not agree
ABSENT = "#ffffff"  # the axis did not judge the claim
PANELS = 2  # side by side, so that the claims fit one page


def cells(claim: dict, axes: list[str]) -> list[tuple[str, str]]:
    """(colour, text) of a claim's row: its verdict as built, then under each axis."""
    row = [(COLOURS[claim["verdict"]], "")]
    for axis in axes:
        found = claim["axes"].get(axis)
        if isinstance(found, dict):  # the seeds left out: how many agree
            agree = found["agree"] == found["of"]
            row.append(
                (COLOURS[claim["verdict"]] if agree else SPLIT, "" if agree else f"{found['agree']}/{found['of']}")
            )
        else:
            row.append((COLOURS.get(found, ABSENT), ""))
    return row


def panels_of(groups: list[tuple[dict, list[dict]]], panels: int) -> list[list]:
    """The rows of each panel: a part's title above its claims, again (continued) atop a panel it runs into."""
    rows = [(part["title"], claim) for part, claims in groups for claim in [None, *claims]]  # None: the title's row
    per_panel = math.ceil(len(rows) / panels)
    found = []
    for first in range(0, len(rows), per_panel):
        shown = rows[first : first + per_panel]
        continued = [f"{shown[0][0]} (continued)"] if shown[0][1] is not None else []
        found.append(continued + [title if claim is None else claim for title, claim in shown])
    return found


def plot(groups: list[tuple[dict, list[dict]]]):
    claims = [c for _, these in groups for c in these]
    axes = list(dict.fromkeys(axis for c in claims for axis in c["axes"]))
    columns = [AS_BUILT, *axes]
    panels = panels_of(groups, PANELS)
    fig = figure.figure(figure.TEXT_WIDTH, 0.9 + 0.105 * max(map(len, panels)))
    for ax, shown in zip(fig.subplots(1, PANELS), panels):
        rows = [[(ABSENT, "")] * len(columns) if isinstance(r, str) else cells(r, axes) for r in shown]
        ax.imshow([[to_rgb(colour) for colour, _ in row] for row in rows], aspect="auto", interpolation="nearest")
        for y, (entry, row) in enumerate(zip(shown, rows)):
            if isinstance(entry, str):  # a part's title, across its row
                ax.text(-0.5, y, entry, ha="left", va="center", fontsize=6, fontweight="bold")
            for x, (_, text) in enumerate(row):
                ax.text(x, y, text, ha="center", va="center", fontsize=5)
        ax.set_yticks(range(len(shown)), ["" if isinstance(r, str) else r["id"] for r in shown], fontsize=5.5)
        ax.set_xticks(range(len(columns)), columns, fontsize=6, rotation=30, ha="left")
        ax.xaxis.tick_top()
        ax.set_xticks([x - 0.5 for x in range(1, len(columns))], minor=True)
        ax.set_yticks([y - 0.5 for y in range(1, len(shown))], minor=True)
        ax.grid(which="minor", color="white", linewidth=0.5)
        ax.tick_params(which="both", length=0)
        for side in ax.spines.values():
            side.set_visible(False)
    used = {c["verdict"] for c in claims} | {v for c in claims for v in c["axes"].values() if isinstance(v, str)}
    handles = [Patch(color=COLOURS[v], label=v) for v in VERDICTS if v in used]
    handles += [Patch(color=SPLIT, label="the seeds left out disagree (share agreeing)")]
    handles += [Patch(facecolor=ABSENT, edgecolor="#9ca3af", label="not judged on this axis")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=6, frameon=False)
    return fig


def rendered(args: dict, cfg: dict, prov: verb.Provenance):
    document = read_json(args["robustness"], required=("kind", "claims"))
    if not document["claims"]:
        raise PipelineError(f"{args['robustness']}: no claims to draw")
    parts = paper_parts.read(args["parts"])
    groups = paper_parts.grouped(parts, document["claims"])
    return plot(groups), sum(len(these) for _, these in groups), prov()


ARGUMENTS = verb.arguments(
    files=None,
    robustness="each claim's verdict along the robustness axes, results/robustness.json",
    parts="workflow/reference/parts.yaml (the rows' order: the paper's parts, in its order)",
    out="PDF to write; the PNG goes beside it",
    config="JSON: {}",
)
CONTRACT = Contract(
    ARGUMENTS, verb.drawing(rendered, "The robustness axes of the claims", "claims", "robustness", "parts")
)  # no rebuild: it records no lineage of its numbers
