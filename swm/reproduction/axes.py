"""The robustness axes of the claims, the ledger judged again with one thing moved: each seed
left out in turn, the paper's seeds alone, pose error on upright boxes only (shown beside the
verdict by ``swm.reproduction.robustness``)."""

from __future__ import annotations

from swm.results.lineage import Lineage
from swm.results.load import Metrics
from swm.reproduction.judging import PAPER_SEEDS, PaperNumbers, judge_all
from swm.results import verdicts


def leave_one_out(m: Metrics, claims: list[dict], cfg: dict, papers_: PaperNumbers) -> dict[str, dict[int, str]]:
    """{claim id: {seed left out: the verdict on the others}}, leaving no claim of seed 0 without
    seed 0, nor counting a verdict not run."""
    seeds, found = m.seeds(), {c["id"]: {} for c in claims}
    for out in seeds if len(seeds) > 2 else []:  # two seeds left: a spread of one difference
        kept = [s for s in seeds if s != out]
        outcomes = judge_all(m.of_seeds(kept, Lineage()), claims, cfg, papers_)
        for claim, outcome in zip(claims, outcomes):
            if outcome.verdict != verdicts.NOT_RUN and not (claim.get("seeds") == [0] and out == 0):
                found[claim["id"]][out] = outcome.verdict
    return found


def agreeing(verdicts: dict[int, str], verdict: str) -> dict:
    return {"agree": sum(v == verdict for v in verdicts.values()), "of": len(verdicts), "verdicts": verdicts}


def agreement(found: dict) -> str:
    return f"{found['agree']}/{found['of']}" if found["of"] else "--"


UPRIGHT = ("l2.", "l2_upright.")  # a pose-error field, and the same error over upright boxes only


def fields_of(spec) -> list[str]:
    if isinstance(spec, dict):
        own = [spec["field"]] if isinstance(spec.get("field"), str) else []
        return own + [f for v in spec.values() for f in fields_of(v)]
    return [f for v in spec for f in fields_of(v)] if isinstance(spec, list) else []


def upright_check(spec: dict) -> dict | None:
    """The check with every pose-error field scored on upright boxes only; None when it reads
    none, or one with no upright variant (the oracle gate's, the unwrapped yaw's)."""
    fields = [f for f in fields_of(spec) if "l2" in f]
    if not fields or not all(f.startswith(UPRIGHT[0]) for f in fields):
        return None

    def swapped(value):
        if isinstance(value, dict):
            found = {k: swapped(v) for k, v in value.items()}
            if isinstance(value.get("field"), str) and value["field"].startswith(UPRIGHT[0]):
                found["field"] = UPRIGHT[1] + value["field"].removeprefix(UPRIGHT[0])
            return found
        return [swapped(v) for v in value] if isinstance(value, list) else value

    return swapped(spec)


def paper_seeds_and_upright(m: Metrics, claims: list[dict], cfg: dict, papers_: PaperNumbers) -> list[dict]:
    """Each claim's verdict on the paper's seeds alone (a build with more) and with pose error on
    upright boxes only, each axis corrected over the ledger; None where it does not apply or ran not."""
    found = [{"paper_seeds": None, "upright": None} for _ in claims]
    if set(m.seeds()) > set(PAPER_SEEDS):
        for axes, outcome in zip(found, judge_all(m.of_seeds(PAPER_SEEDS, Lineage()), claims, cfg, papers_)):
            axes["paper_seeds"] = outcome.verdict
    upright = [upright_check(c["check"]) for c in claims]
    if any(u is not None for u in upright):
        outcomes = judge_all(m.of_seeds(m.seeds(), Lineage()), claims, cfg, papers_, checks_=upright)
        for axes, check, outcome in zip(found, upright, outcomes):
            if check is not None and outcome.verdict != verdicts.NOT_RUN:
                axes["upright"] = outcome.verdict
    return found
