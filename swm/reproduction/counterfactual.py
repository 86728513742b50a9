"""Each check's counterfactual: the check with the paper's numbers moved past the margin, or its
compared models (or its direction) swapped. A check whose verdict does not follow its
counterfactual cannot fail, and the claims job says so (docs/claims.md#every-check-can-fail).

A number is moved to twice itself, or to half where twice is more than its quantity can take
(a zero to 0.5); a range to [2, 4] times its upper bound, or below its lower one where that is
more than the quantity can take; the first number of an "about" pair moved the same way. An
ordering's two sides and a significance test's alternative are swapped, a monotone sweep's
direction turned. A constant (an architecture count) and an unchecked claim have none.
"""

from __future__ import annotations

from swm.reproduction.checks import possible


def spelled(x: float) -> str:
    """A moved number as the ledger spells one: decimals, never an exponent."""
    return f"{x:.12f}".rstrip("0").rstrip(".")


def away(x, spec: dict) -> str:
    """``x`` moved past any margin, within what the quantity ``spec`` can take."""
    x, top = float(x), possible(spec)[1]
    return spelled(0.5 if not x else 2 * x if 2 * x <= top else x / 2)


def per_n(paper, move):
    return {n: move(p) for n, p in paper.items()} if isinstance(paper, dict) else move(paper)


def beyond(bounds, spec: dict) -> list[float]:
    lo, hi = (float(b) for b in bounds)
    top = possible(spec)[1]
    if 4 * hi <= top:
        return [2 * hi, 4 * hi]
    return [lo / 4, lo / 2] if lo > 0 else [(hi + top) / 2, top]


FLIPPED = {"increasing": "decreasing", "decreasing": "increasing", "flat": "increasing"}
OTHER_SIDE = {"greater": "less", "less": "greater"}


def moved(check: dict) -> dict | None:
    """The check's counterfactual, or None where it has none."""
    kind = check["kind"]
    if kind == "value":
        return {**check, "paper": per_n(check["paper"], lambda x: away(x, check["quantity"]))}
    if kind in ("range", "ratio"):
        quantity = check.get("quantity", {"of": "ratio"})  # a ratio's num / den is positive
        return {**check, "bounds": beyond(check["bounds"], quantity)}
    if kind == "close":
        return {**check, "paper": per_n(check["paper"], lambda pair: [away(pair[0], check["a"]), pair[1]])}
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
        return {
            **check,
            "checks": [{**p, **({"at": q["at"]} if "at" in q else {})} for p, q in zip(parts, check["checks"])],
        }
    return None
