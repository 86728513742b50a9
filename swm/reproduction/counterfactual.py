"""Each check's counterfactual: the check with the paper's numbers moved past the margin, or its
compared models (or its direction) swapped. A check whose verdict does not follow its
counterfactual cannot fail, and the claims job says so (docs/claims.md#every-check-can-fail).

A number is moved to twice itself (a zero to 0.5), a range to [2, 4] times its upper bound, the
first number of an "about" pair past the other by twice the larger; an ordering's two sides and
a significance test's alternative are swapped, a monotone sweep's direction turned. A constant
(an architecture count) and an unchecked claim have none.
"""

from __future__ import annotations


def spelled(x: float) -> str:
    """A moved number as the ledger spells one: decimals, never an exponent."""
    return f"{x:.12f}".rstrip("0").rstrip(".")


def far(x) -> str:
    return spelled(2 * float(x)) if float(x) else "0.5"


def per_n(paper, move):
    return {n: move(p) for n, p in paper.items()} if isinstance(paper, dict) else move(paper)


def pushed(pair) -> list[float]:
    a, b = (float(x) for x in pair)
    return [a + 2 * max(abs(a), abs(b), 0.01), b]


FLIPPED = {"increasing": "decreasing", "decreasing": "increasing", "flat": "increasing"}
OTHER_SIDE = {"greater": "less", "less": "greater"}


def moved(check: dict) -> dict | None:
    """The check's counterfactual, or None where it has none."""
    kind = check["kind"]
    if kind == "value":
        return {**check, "paper": per_n(check["paper"], far)}
    if kind in ("range", "ratio"):
        hi = float(check["bounds"][1])
        return {**check, "bounds": [2 * hi, 4 * hi]}
    if kind == "close":
        return {**check, "paper": per_n(check["paper"], pushed)}
    if kind == "ordering":
        return {**check, "lower": check["higher"], "higher": check["lower"]}
    if kind == "monotone":
        return {**check, "direction": FLIPPED[check["direction"]]}
    if kind == "significance" and check.get("alternative", "greater") in OTHER_SIDE:
        return {**check, "alternative": OTHER_SIDE[check.get("alternative", "greater")]}
    if kind == "all":
        parts = [moved({k: v for k, v in part.items() if k != "at"}) for part in check["checks"]]
        if any(p is None for p in parts):
            return None
        return {**check, "checks": [{**p, **({"at": q["at"]} if "at" in q else {})} for p, q in zip(parts, check["checks"])]}
    return None
