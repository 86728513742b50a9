"""Judging the claims: each claim's check (``swm.reproduction.checks``) on our metrics and on the
paper's own numbers, the deciding p-values corrected over the ledger, and the ledger's summaries."""

from __future__ import annotations

from swm.errors import PipelineError
from swm.results.load import Metrics
from swm.results.quantities import EVERY
from swm.reproduction import checks, papers
from swm.reproduction import equivalence as eq
from swm.reproduction.equivalence import MARGIN
from swm.results import verdicts

PAPER_SEEDS = [0, 1, 2]  # the paper's seeds: a build with more also judges every claim on these
TIMED = "a claim of wall time: judged apart in tables/claims_timed.tex, since no rerun reproduces its numbers"


def object_counts(m: Metrics, claim: dict, cfg: dict) -> list[int]:
    """The claim's ``at``: counts, ``planning`` (the planning records' N) or ``all`` (every count at once)."""
    at = claim.get("at", cfg.get("objects"))
    if at == "planning":
        return m.ns("planning")
    if at == "all":
        return [EVERY]
    return [int(n) for n in (at or m.ns("onestep"))]


def judge(
    m: Metrics, claim: dict, cfg: dict, paper: Metrics | None = None, exact: bool = False, margin: float = MARGIN
) -> checks.Outcome:
    """The claim's outcome on every seed of ``m`` against ``paper`` (``checks.Evidence``), or
    "not run" when its metrics (or its object counts) are absent."""
    if ("timed" in claim.get("tags", [])) != bool(cfg.get("timed")):
        return checks.not_run(TIMED)
    ns = object_counts(m, claim, cfg)
    if not ns:
        return checks.not_run("no object count to check it at")
    behind = len(claim["seeds"]) if "seeds" in claim else claim["check"].get("paper_seeds", len(PAPER_SEEDS))
    evidence = checks.Evidence(m, paper, behind, exact, margin, str(claim["paper"]), checks.discrete(claim["check"]))
    try:
        return checks.run_on(evidence, claim["check"], ns, cfg)
    except PipelineError as err:  # absent metrics (the ledger was checked when read)
        return checks.not_run(" ".join(str(err).split()))
    except ZeroDivisionError:  # a quantity's own ratio over a zero mean
        return checks.not_run("a quantity divides by a zero mean")


class PaperNumbers:
    """The paper's numbers as metrics under each protocol (seed 0, or every seed), built once."""

    def __init__(self, groups: list[dict], cfg: dict) -> None:
        self.groups, self.cfg, self._found = groups, cfg, {}

    def of(self, claim: dict) -> Metrics:
        seed_zero = claim.get("seeds") == [0]
        if seed_zero not in self._found:
            self._found[seed_zero] = papers.paper_metrics(self.groups, seed_zero, self.cfg.get("ablation"))
        return self._found[seed_zero]


def judge_all(
    m: Metrics, claims: list[dict], cfg: dict, papers_: PaperNumbers | None, margin: float = MARGIN, checks_=None
) -> list[checks.Outcome]:
    """Every claim judged on ``m``, corrected over the ledger (``checks_``: a check per claim in
    place of its own, None to keep it; ``papers_`` None: against the ledger's numbers alone)."""
    found = []
    for i, claim in enumerate(claims):
        if checks_ is not None and checks_[i] is not None:
            claim = {**claim, "check": checks_[i]}
        found.append(judge(m, claim, cfg, papers_.of(claim) if papers_ else None, margin=margin))
    return checks.settled(found)


ON_PAPER = {"reproduced": "reproduced", "self": "contradicts itself", "absent": "no table", "timed": "timed"}


def on_paper(groups: list[dict], claim: dict, cfg: dict) -> dict:
    """The claim's check on the paper's own numbers: how it reads there (``ON_PAPER``; any other
    verdict is a misreading, which the tests refuse) and the outcome."""
    m = groups.of(claim) if isinstance(groups, PaperNumbers) else PaperNumbers(groups, cfg).of(claim)
    outcome = judge(m, claim, {**cfg, "objects": None}, m, exact=True)
    if outcome.verdict == verdicts.REPRODUCED:
        reading = ON_PAPER["reproduced"]
    elif "disagrees" in claim:
        reading = ON_PAPER["self"]
    elif outcome.verdict == verdicts.NOT_RUN and "no table" in claim.get("tags", []):
        reading = ON_PAPER["absent"]
    elif outcome.verdict == verdicts.NOT_RUN and "timed" in claim.get("tags", []):
        reading = ON_PAPER["timed"]  # wall time: no check of ours runs on it
    else:
        reading = f"misread: {outcome.verdict}"
    return {"reading": reading, "verdict": outcome.verdict, "ours": outcome.ours, "disagrees": claim.get("disagrees")}


def counts(rows: list[dict]) -> dict[str, int]:
    return {v: sum(r["verdict"] == v for r in rows) for v in verdicts.VERDICTS}


def correction(rows: list[dict]) -> dict:
    """The correction's summary: decisions, at most how many expected false, and how many survive
    the stricter method (valid however the claims' metrics depend on each other)."""
    decided = [r for r in rows if r["verdict"] in verdicts.DECISIVE]
    by = eq.corrected([r["p"] if r["verdict"] in verdicts.DECISIVE else None for r in rows], "by")
    return {
        "method": eq.METHODS["bh"],
        "alpha": eq.ALPHA,
        "decisive": len(decided),
        "expected_false": checks.expected_false([r["verdict"] for r in rows]),
        "survive_by": sum(q is not None and q < eq.ALPHA for q in by),
    }


def can_fail(rows: list[dict]) -> dict:
    """How the reproduced verdicts turn under their counterfactuals (``held``: still reproduced,
    ``none``: no counterfactual)."""
    reproduced = [r for r in rows if r["verdict"] == verdicts.REPRODUCED]
    return {
        "reproduced": len(reproduced),
        "turned": sum(r["counterfactual"] not in (None, verdicts.REPRODUCED) for r in reproduced),
        "held": [r["id"] for r in reproduced if r["counterfactual"] == verdicts.REPRODUCED],
        "none": [r["id"] for r in reproduced if r["counterfactual"] is None],
    }
