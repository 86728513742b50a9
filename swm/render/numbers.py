"""Verb `numbers`: a LaTeX macro for every number the paper's text quotes (prediction,
rollout, transfer, sample efficiency, planning), ``swm.results.macros``' of its metric files.

`python -m swm numbers --macros workflow/reference/macros.yaml --out tables/numbers.tex --config '{"objects": [3, 5, 8]}' METRIC_FILES...`

Each section runs only on its own metric kinds, so one verb writes two files: numbers.tex
from the reproducible metrics (prediction kinds and `planning`), and timing.tex from the
`plantime` files alone (wall time, which no rerun reproduces).
"""

from __future__ import annotations

from swm.provenance import latex_header
from swm.results import verb
from swm.results.lineage import Lineage
from swm.results.load import load
from swm.results.macros import Macros, compute

# What the macros read (swm.results.outputs): the paper's, of the reproducible metrics, into
# numbers.tex; the wall time per replanning step, which no rerun reproduces, into timing.tex.
# What each set's macros are: workflow/reference/macros.yaml
MACROS = {
    "paper": {
        "reads": [
            "table:headline",
            "table:ladder",
            "table:ablation",
            "table:matched",
            "table:oraclegate",
            "table:rollout",
            "table:transfer",
            "table:planning",
            ["efficiency", ["sparse", "dense", "oc_abs", "oc_res"]],  # not latency: no rerun reproduces it
            ["onestep", "fraction_names()"],
            ["planning", "beside_conditions()"],
            ["nocontact", ["dense_round1", "sparse_round1", "dense_planning", "sparse_contact"]],
        ],
        "config": {"objects": "objects", "fractions": "fraction_names()", "ablation": "ablation_names()"},
    },
    "timing": {"reads": [["plantime", "planning.conditions"]], "timed": True},
}


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, Lineage, Macros]:
    """The macros' text, their lineage, and the macros."""
    macros = compute(load(args["metrics"], context="numbers"), cfg, args["macros"])
    return latex_header(prov()) + "\n".join(macros.lines) + "\n", macros.lineage, macros


def summary(args: dict, text: str, lineage: Lineage, macros: Macros) -> str:
    return f"{len(macros.defined)} macros, {len(macros.lines) - len(macros.defined)} skipped"


ARGUMENTS = verb.arguments(
    files=("metrics", "metric JSON files (prediction kinds and planning; or plantime alone, for timing.tex)"),
    macros="the macros file (workflow/reference/macros.yaml): what each macro is",
    out="LaTeX file of \\newcommand lines to write",
    config='JSON config slice: {"objects": [3, 5, 8], "fractions": {"sparse_frac0.25": ["sparse", 0.25]}} '
    "(both keys optional)",
)
CONTRACT = verb.rendering(ARGUMENTS, rendered, summary, "macros")
