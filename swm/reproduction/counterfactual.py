"""Each check's counterfactual (docs/claims.md, "Every check can fail"): the paper's numbers
moved past the margin, or the compared models, the test's side or the sweep's direction turned;
a check whose verdict does not follow it cannot fail."""

from __future__ import annotations

from swm.reproduction.checks import OTHER_SIDE, possible


def spelled(x: float) -> str:
    """A moved number as the ledger spells one: decimals, never an exponent."""
    return f"{x:.12f}".rstrip("0").rstrip(".")


def away(x, spec: dict) -> str:
    """``x`` doubled, or halved where the quantity ``spec`` cannot take twice it (a zero to 0.5)."""
    x, top = float(x), possible(spec)[1]
    return spelled(0.5 if not x else 2 * x if 2 * x <= top else x / 2)


def per_n(paper, move):
    return {n: move(p) for n, p in paper.items()} if isinstance(paper, dict) else move(paper)


def beyond(bounds, spec: dict) -> list[float]:
    """A range of two to four times the upper bound, or below the lower one where the quantity cannot take that."""
    lo, hi = (float(b) for b in bounds)
    top = possible(spec)[1]
    if 4 * hi <= top:
        return [2 * hi, 4 * hi]
    return [lo / 4, lo / 2] if lo > 0 else [(hi + top) / 2, top]


FLIPPED = {"increasing": "decreasing", "decreasing": "increasing", "flat": "increasing"}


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
