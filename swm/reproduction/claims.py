"""Verb `claims`: every claim of the ledger judged on our metrics (and at the other margins, under its
counterfactual, along the robustness axes), as a longtable with lineage and as JSON."""

from __future__ import annotations

import math
import re
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Iterator

from swm.io import write_json
from swm.provenance import latex_header
from swm.results import verb
from swm.results.latex import ragged_columns, row
from swm.results.lineage import Lineage, key as lineage_key
from swm.results.load import Metrics, load
from swm.reproduction import checks, counterfactual, policy
from swm.reproduction.axes import agreeing, agreement, leave_one_out, paper_seeds_and_upright
from swm.reproduction.causes import MACRO, UNDIAGNOSED, Causes
from swm.reproduction.compare import read_paper
from swm.reproduction.equivalence import MARGIN, SENSITIVITY
from swm.reproduction.judging import PaperNumbers, can_fail, correction, counts, judge, judge_all, on_paper
from swm.reproduction.ledger import plain_tex, read_ledger, requirement_error, unmet_requirements
from swm.results import verdicts

# What the claims read (workflow/rules/reproduction.smk resolves it, as the render outputs' reads): the
# macros' metrics, the figures' and sparse (invariant)'s parameters; no timed kind, so a claim
# of wall time is a row marked timed, not checked here.
READS = [
    "macros:paper",
    "macros:rollout_diagnosis",
    "figure:deadband",
    "figure:worldmodel",
    ["efficiency", ["sparse_invariant"]],
]
# What the claims of wall time (tagged timed) read: judged apart (config "timed": true), into
# tables/claims_timed.tex and results/claims_timed.json, which swm.audit.timed counts as timed.
TIMED_READS = [["latency", ["sparse", "dense"]]]
COLUMNS = ragged_columns([0.04, 0.24, 0.1, 0.25, 0.075, 0.07, 0.055])  # id, claim, paper, ours, verdict, ...


def render_rows(
    m: Metrics, claims: list[dict], cfg: dict, paper: list[dict], causes: Causes, withheld: dict[str, str] | None = None
) -> tuple[list[str], list[dict], Causes]:
    """The table's body, the JSON rows and the causes, settled over the whole ledger before any row
    is written; a ``withheld`` claim's cause is the requirement it fails."""
    papers_ = PaperNumbers(paper, cfg)
    withheld = withheld or {}
    ours_cells, raw = [], []
    for claim in claims:
        op = f"check '{claim['check']['kind']}' of the claims ledger"
        with m.lineage.cell(claim["id"], "ours", op) as ours:
            outcome = judge(m, claim, cfg, papers_.of(claim))
            ours.text = plain_tex(outcome.ours)
        ours_cells.append(ours)
        raw.append(outcome)
    outcomes = checks.settled(raw)
    apart = m.of_seeds(m.seeds(), Lineage())  # every seed again, its reads kept out of the table's lineage
    margins = {f"{round(100 * x)} %": judge_all(apart, claims, cfg, papers_, x) for x in SENSITIVITY}
    counters = [counterfactual.moved(c["check"]) for c in claims]
    # against the moved numbers alone: a range is otherwise held against the paper's tables
    countered = judge_all(apart, claims, cfg, None, checks_=counters)
    loo = leave_one_out(m, claims, cfg, papers_)
    axes = paper_seeds_and_upright(m, claims, cfg, papers_)
    body, rows, section = [], [], None
    for i, (claim, outcome, ours) in enumerate(zip(claims, outcomes, ours_cells)):
        if claim["section"] != section:
            section = claim["section"]
            body += (["\\midrule"] if body else []) + [
                row([f"\\multicolumn{{7}}{{@{{}}l}}{{\\textbf{{{plain_tex(section)}}}}}"])
            ]
        tags = "".join(f" \\emph{{({t})}}" for t in claim.get("tags", []))
        reading = on_paper(papers_, claim, cfg)
        op = f"check '{claim['check']['kind']}' of the claims ledger"
        name = claim["id"]
        cells = [name, plain_tex(claim["claim"]) + tags, plain_tex(str(claim["paper"]))]
        with m.lineage.cell(name, "verdict", f"verdict of {op}, corrected over the ledger") as verdict:
            m.lineage.replay(m.lineage.numbers[lineage_key(name, "ours")]["reads"])
            verdict.text = outcome.verdict
        with m.lineage.cell(
            name, "leave-one-out", f"the {op} on every seed but one, agreeing with the verdict"
        ) as kept:
            m.lineage.replay(m.lineage.numbers[lineage_key(name, "ours")]["reads"])
            agreed = agreeing(loo[name], outcome.verdict)
            kept.text = agreement(agreed)
        body.append(row(m.lineage.row(name, [*cells, ours, verdict, plain_tex(reading["reading"]), kept])))
        cause = None
        if outcome.verdict in (verdicts.NOT_REPRODUCED, verdicts.DIRECTION):
            cause = claim.get("cause") or UNDIAGNOSED
            if name in withheld:  # its macros named, not computed; the order in math
                why = MACRO.sub(r"\1", withheld[name])
                cause = "withheld: it requires " + re.sub(r" ([<>]=?) ", r" $\1$ ", why)
            with below(m, name, "cause", body) as line:  # macros replaced once, table and JSON
                cause = causes.text(cause)
                line.text = cause
        elif outcome.verdict == verdicts.NOT_RUN:
            with below(m, name, "not run", body) as line:  # the table names what is absent; the JSON also what is there
                line.text = plain_tex(absent(outcome.detail))
        elif outcome.verdict == verdicts.UNDECIDED and outcome.decide:
            with below(m, name, "to decide", body) as line:
                line.text = plain_tex(outcome.decide)
        rows.append(
            {
                "id": claim["id"],
                "section": claim["section"],
                "tags": claim.get("tags", []),
                "claim": claim["claim"],
                "paper": str(claim["paper"]),
                "check": claim["check"]["kind"],
                "ours": outcome.ours,
                "verdict": outcome.verdict,
                "p": outcome.p,
                "p_adjusted": outcome.detail.get("p_adjusted"),
                "decide": outcome.decide,
                "margins": {k: found[i].verdict for k, found in margins.items()},
                "counterfactual": None if counters[i] is None else countered[i].verdict,
                "cause": cause,
                "detail": json_safe(outcome.detail),
                "on_paper": json_safe(reading),
                "leave_one_out": json_safe(agreed),
                **axes[i],
            }
        )
    return body, rows, causes


def json_safe(value):
    """The detail with an infinite ratio (a zero denominator) spelled as text, which JSON can hold."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    return value


def absent(detail: dict) -> str:
    """What a claim not run lacks, as its table says it (the JSON's ``why`` also says what is there)."""
    return detail["why"].split(" (have ")[0].removeprefix("claims: ")


def under(what: str, text: str, span: int = 6, width: float = 0.86) -> str:
    """The cell under a claim's row, across the ``span`` columns after its id: ``what:`` and the text."""
    return f"\\multicolumn{{{span}}}{{p{{{width}\\linewidth}}}}{{\\emph{{{what}:}} {text}}}"


@dataclass
class Line:
    text: str = ""  # set by the ``with below(...)`` block


@contextmanager
def below(m: Metrics, claim: str, what: str, body: list[str]) -> Iterator[Line]:
    """The line under a claim's row (its cause, why it was not run), computed in the block, added to ``body``."""
    op = {
        "cause": "the ledger's cause, its macros computed by numbers.tex",
        "not run": "the absent metrics, as the check found them",
        "to decide": "the seeds or episodes that would decide the check at its observed value and spread",
    }[what]
    line = Line()
    with m.lineage.cell(claim, what, op) as found:
        yield line
        found.text = under(what, line.text)
    body.append(row(m.lineage.row(claim, ["", found])))


def failing_text(failing: dict) -> str:
    if not failing["reproduced"]:
        return "no reproduced verdict to turn under its counterfactual"
    found = f"{failing['turned']} of the {failing['reproduced']} reproduced verdicts turn under their counterfactual"
    others = [*(f"{c} holds" for c in failing["held"]), *(f"{c} has none" for c in failing["none"])]
    return found + (f" ({', '.join(others)})" if others else "")


def claims_text(
    body: list[str], tally: dict[str, int], fdr: dict, failing: dict, prov: dict, timed: bool = False
) -> str:
    summary = "; ".join(f"{v}: {k}" for v, k in tally.items())
    head = row(["id", "claim", "paper", "ours", "verdict", "on paper", "one seed out"])
    caption = (
        "The paper's claims of wall time, judged on this build's timings, which no rerun reproduces. " if timed else ""
    ) + (
        f"The paper's claims, each judged on our metrics ({summary}; {policy.caption_correction(fdr)}; "
        f"{failing_text(failing)}: the paper's numbers moved past the margin, or the compared models swapped). "
        f"{policy.caption_verdicts()} A claim not reproduced gives its cause below it. On the paper: the same "
        "check on the paper's own numbers (no table: it prints none behind the claim; contradicts itself: a table "
        "of the paper says otherwise than its text). One seed out: of the verdicts on every seed but one, in turn, "
        "how many agree (at three seeds it judges two)."
    )
    label = f"tab:claims{'-timed' if timed else ''}"
    return latex_header(prov) + longtable(COLUMNS, caption, label, head, body, first_head=True)


def longtable(columns: str, caption: str, label: str, head: str, body: list[str], first_head: bool = False) -> str:
    """A footnotesize longtable, ``head`` atop every page (``first_head``: set apart on the first)."""
    heads = ["\\toprule", head, "\\midrule"]
    lines = [
        f"\\begin{{longtable}}{{{columns}}}",
        f"\\caption{{{caption}}}\\label{{{label}}}\\\\",
        *heads,
        *(["\\endfirsthead", *heads] if first_head else []),
        *["\\endhead", "\\bottomrule", "\\endfoot", *body, "\\end{longtable}"],
    ]
    return "{\\footnotesize\n" + "\n".join(lines) + "\n}\n"


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, Lineage, dict]:
    ledger, paths = args["ledger"], args["metrics"]
    claims, paper = read_ledger(ledger), read_paper(args["paper"])
    if cfg.get("timed"):  # the claims of wall time alone
        claims = [c for c in claims if "timed" in c.get("tags", [])]
    m = load(paths, context="claims")
    body, rows, causes = render_rows(m, claims, cfg, paper, Causes(m, cfg, args["macros"]))
    unmet_ = unmet_requirements(claims, rows, causes)
    if unmet_ and cfg.get("unmet_requirement", "fail") == "fail":
        raise requirement_error(ledger, *next(iter(unmet_.items())))
    if unmet_:  # withheld: the table again, those causes replaced (a fresh lineage)
        m = load(paths, context="claims")
        body, rows, _ = render_rows(m, claims, cfg, paper, Causes(m, cfg, args["macros"]), withheld=unmet_)
    tally, fdr, failing, record = counts(rows), correction(rows), can_fail(rows), prov()
    text = claims_text(body, tally, fdr, failing, record, bool(cfg.get("timed")))
    document = {
        "kind": "claims",
        "counts": tally,
        "margin": {"m": MARGIN, "sensitivity": list(SENSITIVITY)},
        "correction": fdr,
        "can_fail": failing,
        "claims": rows,
        "provenance": record,
    }
    return text, m.lineage, document


ARGUMENTS = verb.arguments(
    files=("metrics", "metric JSON files (every kind a claim reads)"),
    ledger="YAML claims ledger",
    paper="YAML of the paper's own numbers (each check also runs on them)",
    macros="the macros file (workflow/reference/macros.yaml), for the causes' macros",
    json="JSON file of every claim, its verdict and detail",
    out="LaTeX file (a longtable) to write",
    config='JSON: {"seeds": [...], "objects": [...], "fractions": {...}}',
)


def save(job, text: str, lineage: Lineage, document: dict) -> str:
    write_json(job.args.json, document)
    return verb.write_out(job, text, lineage)


def summary(args: dict, text: str, lineage: Lineage, document: dict) -> str:
    tally = ", ".join(f"{k} {v}" for v, k in document["counts"].items())
    return f"{len(document['claims'])} claims ({tally})"


CONTRACT = verb.rendering(ARGUMENTS, rendered, summary, "ledger", "paper", "macros", save=save)
