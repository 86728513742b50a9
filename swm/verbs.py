"""The verbs of `python -m swm` and the module that runs each: the one map from a verb to its
module. The CLI dispatches through it, the workflow derives each rule's code key from it
(``swm.codegraph``) and the audit re-derives an artifact's numbers through its verb's
``contract``; none of them imports another's entry point for it.
"""

from __future__ import annotations

import importlib
from typing import NamedTuple

from swm.eval.kinds import metric_kinds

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
    "forest": Verb("swm.reproduction.forest", "the forest plot of the claims: ours against the paper's, by part"),
    "heatmap": Verb("swm.reproduction.heatmap", "the robustness axes as a picture: every claim's verdict on each"),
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
    "outputs-diff": Verb(
        "swm.audit.outputs_diff",
        "two builds' outputs compared with their provenance taken out: what a change changed",
        job=False,
    ),
}


def contract(name: str):
    """The ``swm.verb.Contract`` the module of verb ``name`` declares."""
    return importlib.import_module(VERBS[name].module).CONTRACT
