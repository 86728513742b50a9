"""Verb `claims`: every claim of the paper with a verdict computed from our metrics.

`python -m swm claims --ledger workflow/reference/claims.yaml --out tables/claims.tex
--json results/claims.json --config '{"seeds": [...], "objects": [...], "fractions": {...}}'
METRIC_FILES...`

The ledger lists each claim: its id, section, our paraphrase, the paper's numbers (text),
optional tags (``qualified``: the paper itself hedges it; ``retracted``: the paper takes it
back; ``no table``: the paper prints no number behind it; ``timed``: a claim of wall time), the object counts it is about
(``at``: a list, or ``planning`` for the planning study's N; default the config's objects),
a check (``swm.reproduction.checks``) and a cause. A claim whose metrics are absent is "not run".
A claim that does not hold (or holds in direction only) shows its cause, "not yet
diagnosed" if the ledger has none; a cause states its numbers as macros of numbers.tex
(``\\SparseLtwoNThree``), replaced here by their values from the same metric files, so no
number in it is typed. What a cause asserts beyond its numbers it states in ``requires``, a
list of small checks run wherever the cause is shown: another claim's verdict
(``{claim: C34, verdict: not reproduced}``) or an order of two macros (``{order: [\\A, '<', \\B]}``);
one that fails stops the verb with one line naming the claim (config ``unmet_requirement:
withhold``, the smoke DAG's, shows what it requires in the cause's place instead), so a cause
that stopped being true never reaches a reader. The table is a longtable of (id, claim, paper, ours, verdict) with
the cause on a line below; every cell has lineage (`swm audit tables/claims.tex --row C12
--col ours`), and `rebuild` re-derives the verdicts for `--recompute`.
"""

from __future__ import annotations

import fnmatch
import functools
import math
import re
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import yaml

import swm.schema
from swm.errors import ArtifactError, PipelineError
from swm.io import write_json
from swm.provenance import latex_header
from swm.render import numbers, verb
from swm.reproduction import checks, counterfactual, papers
from swm.reproduction.compare import read_paper
from swm.render.latex import ragged_columns, row
from swm.render.lineage import Lineage, key as lineage_key
from swm.render.load import Metrics, load, tex_escape
from swm.render.quantities import EVERY
from swm.reproduction import equivalence as eq
from swm.reproduction.equivalence import MARGIN, SENSITIVITY

TAGS = ("qualified", "retracted", "no table", "timed")
CLAIM_KEYS = ("id", "section", "claim", "paper", "check")
OPTIONAL = ("tags", "at", "seeds", "cause", "requires", "disagrees")
ORDERS = {"<": float.__lt__, "<=": float.__le__, ">": float.__gt__, ">=": float.__ge__}
# What the claims read (workflow/rules/reproduction.smk resolves it, swm.render.outputs): the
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
# tables/claims_timed.tex and results/claims_timed.json, which swm.timed counts as timed.
TIMED_READS = [["latency", ["sparse", "dense"]]]
TIMED = "a claim of wall time: judged apart in tables/claims_timed.tex, since no rerun reproduces its numbers"
UNDIAGNOSED = "not yet diagnosed"
MACRO = re.compile(r"\\([A-Za-z]+)")
COLUMNS = ragged_columns([0.04, 0.24, 0.1, 0.25, 0.075, 0.07, 0.055])  # id, claim, paper, ours, verdict, ...


NOT_A_REQUIREMENT = f"a requirement is {{claim: ID, verdict: V}} or {{order: [MACRO, OP, MACRO]}} (OP one of {' '.join(ORDERS)}), not {{value}}"


@functools.cache
def claim_checker():
    """A claim's schema: its keys, tags, requirements (``{claim: ID, verdict: V}`` or ``{order:
    [MACRO, OP, MACRO]}``) and check (``checks.schema``)."""
    requirement = {
        "type": "object",
        "if": {"required": ["claim"]},
        "then": {**swm.schema.exactly(("claim", "verdict"), (), "a verdict requirement"), "message": NOT_A_REQUIREMENT},
        "else": {**swm.schema.exactly(("order",), (), "an order requirement"), "message": NOT_A_REQUIREMENT},
        "properties": {
            "verdict": {"enum": list(checks.VERDICTS), "message": NOT_A_REQUIREMENT},
            "order": {
                "type": "array",
                "prefixItems": [{}, {"enum": list(ORDERS), "message": NOT_A_REQUIREMENT}, {}],
                "minItems": 3,
                "maxItems": 3,
                "message": NOT_A_REQUIREMENT,
            },
        },
        "message": NOT_A_REQUIREMENT,
    }
    claim = swm.schema.exactly(
        CLAIM_KEYS, OPTIONAL, f"a claim needs keys {', '.join(CLAIM_KEYS)} (optional {', '.join(OPTIONAL)})"
    )
    claim["properties"] |= {
        "tags": {
            "type": "array",
            "items": {"enum": list(TAGS), "message": f"unknown tag {{value}}; tags are {', '.join(TAGS)}"},
        },
        "requires": {"type": "array", "items": requirement},
        "check": checks.schema(),
    }
    return swm.schema.validator(claim)


def read_ledger(path: str) -> list[dict]:
    """The ledger's claims, each checked against the claim schema and for what a schema cannot
    say (ids used once, causes with no typed number and no unescaped LaTeX, requirements
    naming claims of the ledger); fails naming the file and the claim."""
    try:
        claims = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise ArtifactError(f"{path}: not a readable claims ledger ({err})") from None
    if not isinstance(claims, list) or not claims:
        raise ArtifactError(f"{path}: a claims ledger is a list of claims")
    seen = set()
    for i, claim in enumerate(claims):
        where = f"{path}: claim {claim.get('id', i) if isinstance(claim, dict) else i}"
        try:
            swm.schema.check(claim, claim_checker(), where)
            checks.validate(claim["check"], f"{where} key check")
        except PipelineError as err:
            raise ArtifactError(str(err)) from None
        if claim["id"] in seen:
            raise ArtifactError(f"{where}: id used twice")
        seen.add(claim["id"])
        typed = re.findall(r"(?<![A-Za-z])\d", MACRO.sub("", claim.get("cause", "")))  # F1, L2 are names
        if typed:
            raise ArtifactError(f"{where}: its cause types a number; state numbers as macros of numbers.tex")
        if re.search(r"(?<!\\)[_&%#]", claim.get("cause", "")):
            raise ArtifactError(f"{where}: its cause is LaTeX; escape _ & % # with a backslash")
    known = {c["id"] for c in claims}
    for claim in claims:
        for need in claim.get("requires", []):
            if "claim" in need and need["claim"] not in known:
                raise ArtifactError(f"{path}: claim {claim['id']} requires {need['claim']}, which the ledger lacks")
    return claims


def unmet(need: dict, verdicts: dict[str, str], causes: "Causes") -> str | None:
    """How a cause's requirement fails on this build (its macros on every seed of the build),
    or None when it holds."""
    if "claim" in need:
        found = verdicts[need["claim"]]
        return None if found == need["verdict"] else f"{need['claim']} {need['verdict']}, but it is {found}"
    a, op, b = need["order"]
    values = causes.macros().values
    names = [x.lstrip("\\") for x in (a, b)]
    for name in names:
        if name not in values:
            return f"{a} {op} {b}, but numbers.tex has no number \\{name} on these metrics"
    x, y = (values[name][1] for name in names)
    return None if ORDERS[op](x, y) else f"{a} {op} {b}, but they are {x:.4g} and {y:.4g}"


def unmet_requirements(claims: list[dict], rows: list[dict], causes: "Causes") -> dict[str, str]:
    """{claim id: how its first unmet requirement fails} of every cause the table shows."""
    verdicts = {r["id"]: r["verdict"] for r in rows}
    found = {}
    for claim, r in zip(claims, rows):
        whys = (unmet(need, verdicts, causes) for need in claim.get("requires", []) if r["cause"] is not None)
        why = next((w for w in whys if w is not None), None)
        if why is not None:
            found[claim["id"]] = why
    return found


def requirement_error(ledger: str, claim: str, why: str) -> ArtifactError:
    return ArtifactError(
        f"{ledger}: claim {claim}'s cause requires {why}; state the cause anew or drop the requirement"
    )


def object_counts(m: Metrics, claim: dict, cfg: dict) -> list[int]:
    """``at``: a list of counts, ``planning`` (the planning records' N), ``all`` (one value
    over every count); by default the config's objects."""
    at = claim.get("at", cfg.get("objects"))
    if at == "planning":
        return m.ns("planning")
    if at == "all":
        return [EVERY]
    return [int(n) for n in (at or m.ns("onestep"))]


def judge(
    m: Metrics, claim: dict, cfg: dict, paper: Metrics | None = None, exact: bool = False, margin: float = MARGIN
) -> checks.Outcome:
    """The claim's outcome on every seed of ``m`` against ``paper`` (the paper's numbers under
    the claim's protocol), or "not run" when its metrics (or its object counts) are absent;
    ``exact``: ``m`` is the paper's own numbers; ``margin``: of every margin rule."""
    if ("timed" in claim.get("tags", [])) != bool(cfg.get("timed")):
        return checks.Outcome(checks.NOT_RUN, "--", {"why": TIMED})
    ns = object_counts(m, claim, cfg)
    if not ns:
        return checks.Outcome(checks.NOT_RUN, "--", {"why": "no object count to check it at"})
    behind = len(claim["seeds"]) if "seeds" in claim else claim["check"].get("paper_seeds", len(PAPER_SEEDS))
    evidence = checks.Evidence(m, paper, behind, exact, margin, str(claim["paper"]), checks.discrete(claim["check"]))
    try:
        return checks.run_on(evidence, claim["check"], ns, cfg)
    except PipelineError as err:  # absent metrics (the ledger was checked when read)
        return checks.Outcome(checks.NOT_RUN, "--", {"why": " ".join(str(err).split())})
    except ZeroDivisionError:  # a quantity's own ratio over a zero mean
        return checks.Outcome(checks.NOT_RUN, "--", {"why": "a quantity divides by a zero mean"})


def judge_all(
    m: Metrics, claims: list[dict], cfg: dict, papers_: "PaperNumbers | None", margin: float = MARGIN, checks_=None
) -> list[checks.Outcome]:
    """Every claim judged on ``m`` (``checks_``: a check per claim in place of its own, None
    to keep it; ``papers_`` None: against the ledger's numbers alone, not the paper's tables),
    the deciding p-values corrected over the ledger (``checks.settled``)."""
    found = []
    for i, claim in enumerate(claims):
        if checks_ is not None and checks_[i] is not None:
            claim = {**claim, "check": checks_[i]}
        found.append(judge(m, claim, cfg, papers_.of(claim) if papers_ else None, margin=margin))
    return checks.settled(found)


class PaperNumbers:
    """The paper's numbers as metrics under each protocol (seed 0, or every seed), built once."""

    def __init__(self, groups: list[dict], cfg: dict) -> None:
        self.groups, self.cfg, self._found = groups, cfg, {}

    def of(self, claim: dict) -> Metrics:
        seed_zero = claim.get("seeds") == [0]
        if seed_zero not in self._found:
            self._found[seed_zero] = papers.paper_metrics(self.groups, seed_zero, self.cfg.get("ablation"))
        return self._found[seed_zero]


def leave_one_out(m: Metrics, claims: list[dict], cfg: dict, papers_: PaperNumbers) -> dict[str, dict[int, str]]:
    """{claim id: {seed left out: the verdict on the others}}: the ledger judged with each seed
    of the build left out in turn (a claim of seed 0 keeps its protocol, so seed 0 is never left
    out of it); a verdict that is not run there is not counted."""
    seeds, found = m.seeds(), {c["id"]: {} for c in claims}
    for out in seeds if len(seeds) > 2 else []:  # two seeds left: a spread of one difference
        kept = [s for s in seeds if s != out]
        outcomes = judge_all(m.of_seeds(kept, Lineage()), claims, cfg, papers_)
        for claim, outcome in zip(claims, outcomes):
            if outcome.verdict != checks.NOT_RUN and not (claim.get("seeds") == [0] and out == 0):
                found[claim["id"]][out] = outcome.verdict
    return found


def agreeing(verdicts: dict[int, str], verdict: str) -> dict:
    return {"agree": sum(v == verdict for v in verdicts.values()), "of": len(verdicts), "verdicts": verdicts}


PAPER_SEEDS = [0, 1, 2]  # the paper's seeds: a build with more also judges every claim on these
UPRIGHT = ("l2.", "l2_upright.")  # a pose-error field, and the same error over upright boxes only


def fields_of(spec) -> list[str]:
    if isinstance(spec, dict):
        own = [spec["field"]] if isinstance(spec.get("field"), str) else []
        return own + [f for v in spec.values() for f in fields_of(v)]
    return [f for v in spec for f in fields_of(v)] if isinstance(spec, list) else []


def upright_check(spec: dict) -> dict | None:
    """The check with every pose-error field scored on upright boxes only, or None when it
    reads none, or one with no upright variant (the oracle gate's, the unwrapped yaw's)."""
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


def robustness(m: Metrics, claims: list[dict], cfg: dict, papers_: PaperNumbers) -> list[dict]:
    """Each claim's verdict on the paper's seeds alone (a build with more seeds), and with pose
    error scored on upright boxes only (a claim about pose error, one-step or rollout), each
    axis corrected over the ledger as the verdicts are; None where the axis does not apply or
    its metrics are absent."""
    found = [{"paper_seeds": None, "upright": None} for _ in claims]
    if set(m.seeds()) > set(PAPER_SEEDS):
        for axes, outcome in zip(found, judge_all(m.of_seeds(PAPER_SEEDS, Lineage()), claims, cfg, papers_)):
            axes["paper_seeds"] = outcome.verdict
    upright = [upright_check(c["check"]) for c in claims]
    if any(u is not None for u in upright):
        outcomes = judge_all(m.of_seeds(m.seeds(), Lineage()), claims, cfg, papers_, checks_=upright)
        for axes, check, outcome in zip(found, upright, outcomes):
            if check is not None and outcome.verdict != checks.NOT_RUN:
                axes["upright"] = outcome.verdict
    return found


def agreement(found: dict) -> str:
    return f"{found['agree']}/{found['of']}" if found["of"] else "--"


ON_PAPER = {"reproduced": "reproduced", "self": "contradicts itself", "absent": "no table", "timed": "timed"}


def on_paper(groups: list[dict], claim: dict, cfg: dict) -> dict:
    """The claim's check on the paper's own numbers under its protocol: how it reads there
    (``ON_PAPER``; any other verdict is a misreading, which the tests refuse) and the outcome."""
    m = groups.of(claim) if isinstance(groups, PaperNumbers) else PaperNumbers(groups, cfg).of(claim)
    outcome = judge(m, claim, {**cfg, "objects": None}, m, exact=True)
    if outcome.verdict == checks.REPRODUCED:
        reading = ON_PAPER["reproduced"]
    elif "disagrees" in claim:
        reading = ON_PAPER["self"]
    elif outcome.verdict == checks.NOT_RUN and "no table" in claim.get("tags", []):
        reading = ON_PAPER["absent"]
    elif outcome.verdict == checks.NOT_RUN and "timed" in claim.get("tags", []):
        reading = ON_PAPER["timed"]  # wall time: no check of ours runs on it
    else:
        reading = f"misread: {outcome.verdict}"
    return {"reading": reading, "verdict": outcome.verdict, "ours": outcome.ours, "disagrees": claim.get("disagrees")}


class Causes:
    """Cause sentences with their macros replaced by the values numbers.tex computes from the
    same metric files, on every seed of the build as the verdicts are (computed once, under a
    lineage of its own)."""

    def __init__(self, m: Metrics, cfg: dict) -> None:
        self.m, self.cfg, self._macros = m, cfg, None

    def macros(self) -> numbers.Macros:
        """numbers.tex's macros on every seed of the build."""
        if self._macros is None:
            self._macros = numbers.compute(
                self.m.of_seeds(self.m.seeds(), Lineage()),
                {k: self.cfg[k] for k in ("objects", "fractions", "ablation") if k in self.cfg},
            )
        return self._macros

    def other_count(self, name: str) -> bool:
        """Whether a per-N macro name is of an object count outside the config's (\\...NFive
        in a study of N=3 alone)."""
        found = re.search(r"N((?:" + "|".join(numbers.DIGITS) + r")+)$", name)
        if found is None:
            return False
        n = int("".join(str(numbers.DIGITS.index(d)) for d in re.findall("|".join(numbers.DIGITS), found[1])))
        return n not in self.cfg.get("objects", [])

    def text(self, cause: str) -> str:
        """The cause as LaTeX, each macro replaced by its value ('--' where numbers.tex skipped
        it): a cause quotes the seeds its claim is judged on."""
        if not MACRO.search(cause):
            return cause
        macros = self.macros()
        found = macros.lineage.numbers

        def value(match: re.Match) -> str:
            name = match[1]
            if name in found:
                self.m.lineage.replay(found[name]["reads"])
                return found[name]["text"]
            if name[0].islower():  # a LaTeX command (\emph) stays
                return match[0]
            if any(fnmatch.fnmatchcase(name, pattern) for pattern in macros.skipped) or self.other_count(name):
                return "--"  # numbers.tex skips it on these metrics, or it is of a count not studied here
            raise ArtifactError(f"claims: a cause names \\{name}, which numbers.tex neither defines nor skips")

        return MACRO.sub(value, cause)


SYMBOLS = {
    "\u00d7": "$\\times$",
    "\u2248": "$\\approx$",
    "\u2192": "$\\to$",
    "\u00b1": "$\\pm$",
    "\u2264": "$\\leq$",
    "\u2265": "$\\geq$",
}  # the ledger's and the checks' symbols, for pdflatex


def plain_tex(text: str) -> str:
    """The ledger's plain text for LaTeX (its own math, in $...$, kept)."""
    parts = re.split(r"(\$[^$]*\$)", text)
    return "".join(
        p if p.startswith("$") else re.sub("|".join(SYMBOLS), lambda m: SYMBOLS[m[0]], tex_escape(p)) for p in parts
    )


def render_rows(
    m: Metrics, claims: list[dict], cfg: dict, paper: list[dict], withheld: dict[str, str] | None = None
) -> tuple[list[str], list[dict], Causes]:
    """The table's body (a row per claim, a line below where it needs one), the JSON rows and
    the causes' macros; ``paper``: the paper's numbers (``compare.read_paper``), each claim's
    check run on them too and judged against them; a ``withheld`` claim's cause is replaced by
    the requirement it fails. The verdicts are settled over the whole ledger (the correction),
    so every claim is judged before any row is written."""
    causes, papers_ = Causes(m, cfg), PaperNumbers(paper, cfg)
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
    axes = robustness(m, claims, cfg, papers_)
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
        if outcome.verdict in (checks.NOT_REPRODUCED, checks.DIRECTION):
            cause = claim.get("cause") or UNDIAGNOSED
            if name in withheld:  # its macros named, not computed; the order in math
                why = MACRO.sub(r"\1", withheld[name])
                cause = "withheld: it requires " + re.sub(r" ([<>]=?) ", r" $\1$ ", why)
            with below(m, name, "cause") as line:  # macros replaced once, table and JSON
                cause = causes.text(cause)
                line.text = cause
            body.append(line.row)
        elif outcome.verdict == checks.NOT_RUN:
            with below(m, name, "not run") as line:  # the table names what is absent; the JSON also what is there
                line.text = plain_tex(outcome.detail["why"].split(" (have ")[0].removeprefix("claims: "))
            body.append(line.row)
        elif outcome.verdict == checks.UNDECIDED and outcome.decide:
            with below(m, name, "to decide") as line:
                line.text = plain_tex(outcome.decide)
            body.append(line.row)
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


@dataclass
class Line:
    """The line under a claim's row: the ``with below(...)`` block sets its ``text``."""

    text: str = ""
    row: str = ""  # the LaTeX row, once the block is done


@contextmanager
def below(m: Metrics, claim: str, what: str) -> Iterator[Line]:
    """The line under a claim's row, its cause or why it was not run, computed in the block
    with its lineage and set across the table."""
    op = {
        "cause": "the ledger's cause, its macros computed by numbers.tex",
        "not run": "the absent metrics, as the check found them",
        "to decide": "the seeds or episodes that would decide the check at its observed value and spread",
    }[what]
    line = Line()
    with m.lineage.cell(claim, what, op) as found:
        yield line
        found.text = f"\\multicolumn{{6}}{{p{{0.86\\linewidth}}}}{{\\emph{{{what}:}} {line.text}}}"
    line.row = row(m.lineage.row(claim, ["", found]))


def counts(rows: list[dict]) -> dict[str, int]:
    return {v: sum(r["verdict"] == v for r in rows) for v in checks.VERDICTS}


def correction(rows: list[dict]) -> dict:
    """The correction's summary: decisions, at most how many expected false, and how many
    survive Benjamini-Yekutieli (the sensitivity: valid however the claims' metrics depend)."""
    decided = [r for r in rows if r["verdict"] in checks.DECISIVE]
    by = eq.corrected([r["p"] if r["verdict"] in checks.DECISIVE else None for r in rows], "by")
    return {
        "method": "Benjamini-Hochberg",
        "alpha": eq.ALPHA,
        "decisive": len(decided),
        "expected_false": checks.expected_false([r["verdict"] for r in rows]),
        "survive_by": sum(q is not None and q < eq.ALPHA for q in by),
    }


def can_fail(rows: list[dict]) -> dict:
    """How the reproduced verdicts follow their counterfactuals: each should then be reproduced
    no longer; ``held``: those still reproduced, ``none``: those with no counterfactual."""
    reproduced = [r for r in rows if r["verdict"] == checks.REPRODUCED]
    return {
        "reproduced": len(reproduced),
        "turned": sum(r["counterfactual"] not in (None, checks.REPRODUCED) for r in reproduced),
        "held": [r["id"] for r in reproduced if r["counterfactual"] == checks.REPRODUCED],
        "none": [r["id"] for r in reproduced if r["counterfactual"] is None],
    }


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
    lo, hi, about = eq.margin_percents()
    head = row(["id", "claim", "paper", "ours", "verdict", "on paper", "one seed out"])
    caption = (
        "The paper's claims of wall time, judged on this build's timings, which no rerun reproduces. " if timed else ""
    ) + (
        f"The paper's claims, each judged on our metrics ({summary}; of the {fdr['decisive']} decided, at most "
        f"{fdr['expected_false']:g} are expected false under the Benjamini-Hochberg correction at {fdr['alpha']:g}, "
        f"{fdr['survive_by']} survive Benjamini-Yekutieli's; {failing_text(failing)}: the paper's numbers moved "
        "past the margin, or the compared models swapped). Reproduced: our interval, which carries our spread "
        "over seeds and the paper's own noise, lies within the margin of the paper's number "
        f"({lo}-{hi}~\\% for a magnitude, {about}~\\% of the compared level for an equality), or an ordering is "
        "significant; not reproduced: "
        "it lies wholly outside, or the reverse order is significant; undecided: neither, with the seeds or "
        "episodes that would decide it below (the policy: docs/claims.md). Ours: the mean over every seed, its "
        "90~\\% interval, against the paper's number (the band that counts as it). A claim not reproduced gives "
        "its cause below it. On the paper: the same check on the paper's own numbers (no table: it prints none "
        "behind the claim; contradicts itself: a table of the paper says otherwise than its text). One seed out: of "
        "the verdicts on every seed but one, in turn, how many agree (at three seeds it judges two)."
    )
    lines = [
        f"\\begin{{longtable}}{{{COLUMNS}}}",
        f"\\caption{{{caption}}}\\label{{tab:claims{'-timed' if timed else ''}}}\\\\",
        "\\toprule",
        head,
        "\\midrule",
        "\\endfirsthead",
        "\\toprule",
        head,
        "\\midrule",
        "\\endhead",
        "\\bottomrule",
        "\\endfoot",
        *body,
        "\\end{longtable}",
    ]
    return latex_header(prov) + "{\\footnotesize\n" + "\n".join(lines) + "\n}\n"


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, Lineage, dict]:
    """The claims table, its lineage, and the JSON document of every claim."""
    ledger, paths = args["ledger"], args["metrics"]
    claims, paper = read_ledger(ledger), read_paper(args["paper"])
    if cfg.get("timed"):  # the claims of wall time alone
        claims = [c for c in claims if "timed" in c.get("tags", [])]
    m = load(paths, context="claims")
    body, rows, causes = render_rows(m, claims, cfg, paper)
    unmet_ = unmet_requirements(claims, rows, causes)
    if unmet_ and cfg.get("unmet_requirement", "fail") == "fail":
        raise requirement_error(ledger, *next(iter(unmet_.items())))
    if unmet_:  # withheld: the table again, those causes replaced (a fresh lineage)
        m = load(paths, context="claims")
        body, rows, _ = render_rows(m, claims, cfg, paper, withheld=unmet_)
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


rebuild = verb.rebuilder(rendered)


def add_arguments(parser) -> None:
    verb.add_arguments(
        parser,
        files=("metrics", "metric JSON files (every kind a claim reads)"),
        ledger="YAML claims ledger",
        paper="YAML of the paper's own numbers (each check also runs on them)",
        json="JSON file of every claim, its verdict and detail",
        out="LaTeX file (a longtable) to write",
        config='JSON: {"seeds": [...], "objects": [...], "fractions": {...}}',
    )


def main(job) -> None:
    text, lineage, document = verb.run(job, rendered, "ledger", "paper")
    write_json(job.args.json, document)
    tally = ", ".join(f"{k} {v}" for v, k in document["counts"].items())
    verb.write(job, text, f"{len(document['claims'])} claims ({tally})", lineage)
