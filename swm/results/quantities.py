"""Each paper quantity defined once, so that tables, numbers.tex, the comparison and the
claims ledger never re-derive it: a function ``(Metrics, N) -> value`` carrying its operation
(``.op``, the sentence the lineage records). ``parse`` builds one from its description in the
claims ledger (``{of: ratio, num: dense, den: sparse, field: l2.overall}``).
"""

from __future__ import annotations

import functools
import inspect
from typing import Callable

import numpy as np

from swm import schema
from swm.errors import PipelineError
from swm.results.lineage import MEAN_STD, operation
from swm.results.load import Metrics

Quantity = Callable[[Metrics, int], object]  # with .op

MEAN, RATIO = "mean over seeds", "ratio of seed means"
L2, F1 = "l2.overall", "detection.f1"


def values(model: str, field: str, kind: str = "onestep") -> Quantity:
    """Every seed's ``field`` of (kind, model) at N, by seed."""
    return operation(MEAN_STD)(lambda m, n: m.values(kind, model, n, field))


def mean(model: str, field: str, kind: str = "onestep") -> Quantity:
    return operation(MEAN)(lambda m, n: m.mean(kind, model, n, field))


def ratio(num: str, den: str, field: str, kind: str = "onestep") -> Quantity:
    """How many times ``den``'s mean ``num``'s is: mean(num) / mean(den)."""
    return operation(f"{RATIO}, {num} / {den}")(lambda m, n: m.mean(kind, num, n, field) / m.mean(kind, den, n, field))


def difference(a: str, b: str, field: str, kind: str = "onestep") -> Quantity:
    return operation(f"difference of seed means, {a} - {b}")(
        lambda m, n: m.mean(kind, a, n, field) - m.mean(kind, b, n, field)
    )


def extreme(model: str, field: str, pick: Callable = min, kind: str = "onestep") -> Quantity:
    """The weakest (``min``) or strongest (``max``) seed's value."""
    return operation(f"{pick.__name__} over seeds")(lambda m, n: pick(m.values(kind, model, n, field)))


def percent_of(name: str, base: str, field: str = F1) -> Quantity:
    """``name``'s seed mean as a percent of ``base``'s (a train-episode fraction's F1 of all episodes')."""
    return operation(f"{RATIO}, {name} / {base}, percent")(
        lambda m, n: 100 * m.mean("onestep", name, n, field) / m.mean("onestep", base, n, field)
    )


def at_end(model: str, field: str) -> Quantity:
    """Every seed's rollout ``field`` (a per-horizon curve) at the horizon the curves end at."""
    return operation(f"{MEAN_STD} at the last horizon")(lambda m, n: m.at_horizon(model, n, field, m.last_horizon()))


def mean_at_end(model: str, field: str) -> Quantity:
    return operation(f"{MEAN} at the last horizon")(lambda m, n: float(np.mean(at_end(model, field)(m, n))))


def ratio_at_end(num: str, den: str, field: str = L2) -> Quantity:
    return operation(f"{RATIO} at the last horizon, {num} / {den}")(
        lambda m, n: mean_at_end(num, field)(m, n) / mean_at_end(den, field)(m, n)
    )


def last_mean(model: str, field: str, kind: str = "diagnosis") -> Quantity:
    """The seed mean of a per-horizon curve of ``kind`` at its record's last horizon."""
    return operation(f"{MEAN} at the last horizon")(lambda m, n: float(np.mean(m.last_of(kind, model, n, field))))


def field_ratio(model: str, num: str, den: str, kind: str = "diagnosis") -> Quantity:
    """One model's seed mean of ``num`` over its seed mean of ``den``."""
    return operation(f"{RATIO}, {num} / {den}")(lambda m, n: m.mean(kind, model, n, num) / m.mean(kind, model, n, den))


def part_share(model: str, part: str, rest: str, kind: str = "diagnosis") -> Quantity:
    """``part``'s share of part + rest, of one model's seed means (as a fraction)."""
    return operation(f"seed means, {part} / ({part} + {rest})")(
        lambda m, n: m.mean(kind, model, n, part) / (m.mean(kind, model, n, part) + m.mean(kind, model, n, rest))
    )


def percent(q: Quantity) -> Quantity:
    """A fraction quantity as a percent."""
    return operation(f"{q.op}, percent")(lambda m, n: 100 * q(m, n))


def reduction(model: str, base: str, field: str = L2) -> Quantity:
    """Percent by which ``model``'s seed mean is below ``base``'s: 100 (1 - model / base)."""
    return operation(f"{RATIO}, 100 (1 - {model} / {base})")(
        lambda m, n: 100 * (1 - m.mean("onestep", model, n, field) / m.mean("onestep", base, n, field))
    )


def at_horizon(model: str, field: str, horizon: int) -> Quantity:
    """Every seed's rollout ``field`` at ``horizon``."""
    return operation(f"{MEAN_STD} at horizon {horizon}")(lambda m, n: m.at_horizon(model, n, field, horizon))


def gap_share(upper: str, lower: str) -> Quantity:
    """Percent of the dense -> sparse overall-L2 gap closed by the step upper -> lower."""

    @operation(f"percent of the dense - sparse L2 gap closed by {upper} - {lower}, of seed means")
    def share(m: Metrics, n: int) -> float:
        l2 = {k: m.mean("onestep", k, n, L2) for k in (upper, lower, "dense", "sparse")}
        return 100 * (l2[upper] - l2[lower]) / (l2["dense"] - l2["sparse"])

    return share


@operation("largest |oc - sparse| / sparse of seed-mean parameter counts, percent")
def oc_param_mismatch(m: Metrics, n: int) -> float:
    sparse = m.mean("efficiency", "sparse", n, "params")
    return max(100 * abs(m.mean("efficiency", oc, n, "params") - sparse) / sparse for oc in ("oc_abs", "oc_res"))


def solved_mean(model: str) -> Quantity:
    """A planning condition's steps of the successful episodes, mean over the seeds that have any."""

    @operation("mean over the seeds with a solved episode")
    def solved(m: Metrics, n: int) -> float:
        found = [v for r in m.take("planning", model, n) if (v := r.get("steps_success")) is not None]
        if not found:
            raise PipelineError("no successful episode")
        return float(np.mean(found))

    return solved


# ---------------------------------------------------------------- over every object count

RETENTION = "mean off-diagonal F1 / mean diagonal F1 of the seed-mean matrix"


def retention(m: Metrics, model: str, ns: list[int]) -> float | None:
    """The paper's retention (``RETENTION``; off-diagonal: trained at one count, run at another);
    None with fewer than two object counts."""
    if len(ns) < 2:
        return None
    return mean_transfer_f1(m, model, ns, diagonal=False) / mean_transfer_f1(m, model, ns, diagonal=True)


def mean_transfer_f1(m: Metrics, model: str, ns: list[int], diagonal: bool) -> float:
    """Mean over the (off-)diagonal cells of the seed-mean transfer F1 matrix."""
    return float(np.mean([v for (i, j), v in m.transfer_means(model, ns).items() if (i == j) == diagonal]))


EVERY = 0  # the "object count" a quantity over every count is evaluated at


def over_counts(compute: Callable[[Metrics, list[int]], float], model: str, op: str) -> Quantity:
    """A quantity of every object count ``model`` has transfer metrics at, evaluated at ``EVERY``;
    fails (as absent metrics) with fewer than two counts."""

    @operation(op)
    def over(m: Metrics, n: int) -> float:
        ns = m.required_ns("transfer", model)
        if len(ns) < 2:
            raise PipelineError(
                f"{m.context}: transfer metrics of '{model}' at N {', '.join(map(str, ns))}, not at two object counts"
            )
        return compute(m, ns)

    return over


def transfer_retention(model: str) -> Quantity:
    return over_counts(lambda m, ns: 100 * retention(m, model, ns), model, f"{RETENTION}, percent")


def transfer_mean(model: str, diagonal: bool) -> Quantity:
    return over_counts(
        lambda m, ns: mean_transfer_f1(m, model, ns, diagonal),
        model,
        f"mean over {'' if diagonal else 'off-'}diagonal cells of seed-mean F1",
    )


def transfer_runs(model: str) -> Quantity:
    """The share of off-diagonal cells (trained at one count, run at another) where ``model`` runs."""
    return over_counts(
        lambda m, ns: float(
            np.mean([m.transfer_f1_by_seed(model, i, j) is not None for i in ns for j in ns if i != j])
        ),
        model,
        "share of off-diagonal transfer cells the model can run",
    )


def deadband_curve(m: Metrics, model: str, n: int, field: str, taus: list[float] | None) -> np.ndarray:
    """The seed-mean ``field`` over a model's deadband sweep, only at taus within ``taus: [lo, hi]``."""
    records = m.take("deadband", model, n)
    found = np.asarray(records[0].get("taus"), float)
    lo, hi = taus or (-np.inf, np.inf)
    keep = (found >= lo * (1 - 1e-9)) & (found <= hi * (1 + 1e-9))
    return np.mean([r.get(field) for r in records], axis=0)[keep]


def best_deadband(model: str, field: str = "f1", taus: list[float] | None = None) -> Quantity:
    """The best seed-mean ``field`` over a model's deadband sweep (within ``taus``)."""
    return operation(f"max over the deadband taus of the {MEAN}")(
        lambda m, n: float(np.max(deadband_curve(m, model, n, field, taus)))
    )


def deadband_share(model: str, field: str, taus: list[float]) -> Quantity:
    """The seed-mean ``field`` at the last tau within ``taus`` over its value at the first."""

    @operation(f"{MEAN} at the last deadband tau / at the first, within {taus[0]:g}--{taus[1]:g}")
    def share(m: Metrics, n: int) -> float:
        curve = deadband_curve(m, model, n, field, taus)
        return float(curve[-1] / curve[0])

    return share


# ---------------------------------------------------------------- from the claims ledger

# "of" -> the quantity's constructor: its parameters are the keys a description takes (with a default: optional)
QUANTITY_KINDS: dict[str, Callable[..., Quantity]] = {
    "values": values,
    "mean": mean,
    "ratio": ratio,
    "difference": difference,
    "percent_of": percent_of,
    "at_end": at_end,
    "mean_at_end": mean_at_end,
    "ratio_at_end": ratio_at_end,
    "gap_share": gap_share,
    "reduction": reduction,
    "at_horizon": at_horizon,
    "deadband_share": deadband_share,
    "seed_min": lambda model, field, kind="onestep": extreme(model, field, min, kind),
    "seed_max": lambda model, field, kind="onestep": extreme(model, field, max, kind),
    "oc_param_mismatch": lambda: oc_param_mismatch,
    "retention": transfer_retention,
    "transfer_mean": transfer_mean,
    "transfer_runs": transfer_runs,
    "best_deadband": best_deadband,
    "last_mean": last_mean,
    "field_ratio": field_ratio,
    "part_share": part_share,
    "solved_mean": solved_mean,
}


def keys(of: str) -> tuple[list[str], list[str]]:
    """The keys a description of kind ``of`` takes: (required, optional)."""
    params = inspect.signature(QUANTITY_KINDS[of]).parameters.values()
    return [p.name for p in params if p.default is p.empty], [p.name for p in params if p.default is not p.empty]


def takes(of: str) -> str:
    required, optional = keys(of)
    return f"quantity '{of}' takes {', '.join(required) or 'nothing'}" + (
        f" (optional {', '.join(optional)})" if optional else ""
    )


NEEDS_OF = f"a quantity needs 'of', one of {', '.join(QUANTITY_KINDS)} (got {{value}})"
QUANTITY_SCHEMA = {
    "type": "object",
    "required": ["of"],
    "properties": {"of": {"enum": list(QUANTITY_KINDS), "message": NEEDS_OF}},
    "message": NEEDS_OF,
    "allOf": schema.by_kind(
        "of",
        {of: schema.exactly(*keys(of), takes(of), also=("of",)) for of in QUANTITY_KINDS},
    ),
}


def parse(spec: dict, where: str) -> Quantity:
    """The quantity a description names, e.g. ``{of: mean, model: sparse, field: l2.overall}``;
    one that does not fit ``QUANTITY_SCHEMA`` fails naming ``where`` and what its kind takes."""
    schema.check(spec, _checker(), where)
    return QUANTITY_KINDS[spec["of"]](**{k: v for k, v in spec.items() if k != "of"})


@functools.cache
def _checker():
    return schema.validator(QUANTITY_SCHEMA)
