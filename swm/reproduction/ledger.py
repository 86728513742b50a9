"""The claims ledger (``workflow/reference/claims.yaml``, whose header says what a claim holds):
reading it, the check of what its causes require (docs/claims.md, "Causes"), and its plain text
as LaTeX."""

from __future__ import annotations

import functools
import re
from pathlib import Path

import yaml

import swm.schema
from swm.errors import ArtifactError, PipelineError
from swm.results.load import tex_escape
from swm.reproduction import checks
from swm.reproduction.causes import MACRO, Causes
from swm.results import verdicts

TAGS = ("qualified", "retracted", "no table", "timed")
CLAIM_KEYS = ("id", "section", "claim", "paper", "check")
OPTIONAL = ("tags", "at", "seeds", "cause", "requires", "disagrees")
ORDERS = {"<": float.__lt__, "<=": float.__le__, ">": float.__gt__, ">=": float.__ge__}
REQUIREMENT = (
    "a requirement is {claim: ID, verdict: V} or {order: [MACRO, OP, MACRO]}"
    f" (OP one of {' '.join(ORDERS)}), not {{value}}"
)


@functools.cache
def claim_checker():
    """A claim's schema: its keys, tags, requirements (each part failing with ``REQUIREMENT``), check."""
    op = {"enum": list(ORDERS)}
    requirement = {
        "type": "object",
        "if": {"required": ["claim"]},
        "then": swm.schema.exactly(("claim", "verdict"), (), ""),
        "else": swm.schema.exactly(("order",), (), ""),
        "properties": {
            "verdict": {"enum": list(verdicts.VERDICTS)},
            "order": {"type": "array", "prefixItems": [{}, op, {}], "minItems": 3, "maxItems": 3},
        },
    }
    for part in (requirement, requirement["then"], requirement["else"], *requirement["properties"].values(), op):
        part["message"] = REQUIREMENT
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
    """The ledger's claims, checked against the claim schema and for what it cannot say."""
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


def unmet(need: dict, verdicts: dict[str, str], causes: Causes) -> str | None:
    """How a cause's requirement fails on this build's macros (every seed), or None when it holds."""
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


def unmet_requirements(claims: list[dict], rows: list[dict], causes: Causes) -> dict[str, str]:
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


SYMBOLS = {
    "\u00d7": "$\\times$",
    "\u2248": "$\\approx$",
    "\u2192": "$\\to$",
    "\u00b1": "$\\pm$",
    "\u2264": "$\\leq$",
    "\u2265": "$\\geq$",
    "\u00ac": "$\\neg$",
}  # the ledger's and the checks' symbols, for pdflatex


def plain_tex(text: str) -> str:
    """The ledger's plain text for LaTeX (its own math, in $...$, kept)."""
    parts = re.split(r"(\$[^$]*\$)", text)
    return "".join(
        p if p.startswith("$") else re.sub("|".join(SYMBOLS), lambda m: SYMBOLS[m[0]], tex_escape(p)) for p in parts
    )
