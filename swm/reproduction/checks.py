"""The claims ledger's check kinds and the one statistical policy every one of them applies.

A check is a dict of the ledger (``workflow/reference/claims.yaml``) with a ``kind`` and the
quantities it compares (``swm.render.quantities.parse``), evaluated at the object counts
``ns`` on ``Evidence``: the claim's own seeds (the paper's protocol for it: seed 0 where the
paper used seed 0) and every seed of the build. It returns an ``Outcome``: a verdict, the
text of our numbers with their interval or p-value, and its detail. A check whose metrics
are absent raises ``PipelineError``; the claims verb turns that into "not run".

The policy (alpha = 0.05 throughout; each p-value as computed, no correction across claims):
- **Uncertainty of a value.** A quantity is computed on the claim's seeds (a ratio of seed
  means is a ratio of means) and, separately, on each seed of the build; the spread of those
  per-seed values (sample std, n seeds) is how far one seed's value wanders, so a value over
  k of the seeds has the 95 % interval value ± t(0.975, n-1) · std / sqrt(k). A value the
  architecture fixes (a parameter count) has no spread and an interval of one point. A
  planning condition that runs once (oracle, scripted, random) is judged over its episodes:
  a success rate by its Clopper–Pearson interval, a distance or a step count by the t
  interval over episodes.
- **A number the paper prints** stands for every value it rounds from: 0.23 for
  [0.225, 0.235], 2.5--4.6x for [2.45, 4.65]. No other tolerance is written per claim.
- **value, range, ratio, close** (a value, a range over N, a ratio, a difference of two
  values): *holds* when our interval meets the paper's number (or range) at every N; where
  the paper prints a spread over seeds (its ±, ``paper_sd``), by Welch's test of our seeds
  against its mean, std and seeds (p >= alpha: no evidence they differ). A success rate with
  the paper's episode count (``episodes``) is compared with the paper's count by a
  two-sided Fisher exact test (p >= alpha holds). *Holds in direction only*: the magnitude
  misses, but our interval lies wholly on the side the claim states (``direction``: a
  factor above 1, a value below another). *Does not hold*: the interval misses both.
- **ordering, monotone** (A below B; a sweep rising or falling from its first point to its
  last): a one-sided t test over seeds of the difference (per-seed differences, so paired by
  seed). *Holds*: significant at every N; *does not hold*: the opposite order significant at
  some N; otherwise *inconclusive*. ``every: seed`` also asks each seed's order: significant
  on average but reversed at a seed holds in direction only.
- **significance** (a test the paper itself reports): planning success of two conditions
  played on the same layouts by an exact test within layouts (``stratified``: layouts as
  strata, the exact form of Cochran–Mantel–Haenszel; training seeds replay one layout, so
  pooling their episodes as independent overstates the evidence), per training seed in the
  detail; ``fisher``, ``binomial``, ``welch``, ``paired`` where the data are of that shape.
  *Holds* when significance agrees with ``expect``; a difference expected significant that
  goes the right way but is not significant is *inconclusive*.
- **constant** and exact values of architecture counts: the counts themselves, no statistics.
- **Inconclusive at n seeds**: what the data cannot decide. At 3 seeds t(0.975, 2) = 4.30,
  so an interval is about 2.5 standard deviations of a seed wide on each side: a verdict of
  holds says the paper's number is within our seed-to-seed noise, not that we measured it to
  the paper's precision; an ordering needs a gap of about 2.9 standard errors to count. One
  seed gives no spread at all: every statistical verdict there is inconclusive.
- **On the paper's own numbers** (``Evidence.exact``) the same checks run with no spread:
  each value is taken as printed, an ordering by its sign.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from decimal import Decimal
from typing import Callable

import numpy as np
from scipy import stats

import swm.schema
from swm.errors import PipelineError
from swm.render.load import Metrics, ablation_groups
from swm.render import quantities
from swm.render.quantities import EVERY, parse

HOLDS, DIRECTION, FAILS, NOT_RUN = "holds", "holds in direction only", "does not hold", "not run"
INCONCLUSIVE = "inconclusive"
VERDICTS = (HOLDS, DIRECTION, INCONCLUSIVE, FAILS, NOT_RUN)  # best to worst: a claim over N takes its worst
ALPHA = 0.05


@dataclass(frozen=True)
class Outcome:
    verdict: str
    ours: str  # our numbers, as the claims table prints them
    detail: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Evidence:
    """What a check reads: ``m``, the claim's own seeds; ``pool``, every seed of the build (the
    spread of one seed's value); ``exact``: the paper's own numbers, taken as printed."""

    m: Metrics
    pool: Metrics
    exact: bool = False

    @classmethod
    def of(cls, m: Metrics, seeds: list[int] | None = None, exact: bool = False) -> Evidence:
        return cls(m if seeds is None else m.of_seeds(seeds, m.lineage), m, exact)


@dataclass(frozen=True)
class Estimate:
    """A value with its standard error over ``df + 1`` units (seeds, or episodes); ``se``
    None when one unit gives no spread, 0 for an exact value."""

    value: float
    se: float | None
    df: int = 0
    units: str = "seeds"
    log: bool = False  # a ratio: its standard error, and so its interval, on the log scale

    @property
    def known(self) -> bool:
        return self.se is not None and np.isfinite(self.value)

    def interval(self, level: float = 0.95) -> tuple[float, float]:
        if not self.known:
            raise PipelineError("an interval of a value with no spread")
        half = 0.0 if self.se == 0 else float(stats.t.ppf(0.5 + level / 2, self.df)) * self.se
        if self.log:
            return self.value * float(np.exp(-half)), self.value * float(np.exp(half))
        return self.value - half, self.value + half

    def text(self) -> str:
        if not self.known or self.se == 0:
            return number(self.value)
        lo, hi = self.interval()
        if number(lo) == number(hi):  # a spread below the printed digits (a count the seeds share)
            return number(self.value)
        return f"{number(self.value)} [{number(lo)}, {number(hi)}]"

    def distance(self, x: float) -> float:
        """(value - x) in standard errors, on the estimate's scale."""
        return (float(np.log(self.value / x)) if self.log else self.value - x) / self.se

    def p_above(self, x: float = 0.0) -> float:
        """One-sided p of the value being above ``x`` (small: it is)."""
        if self.se == 0:
            return 0.0 if self.value > x else 1.0
        return float(stats.t.sf(self.distance(x), self.df))

    def p_below(self, x: float = 0.0) -> float:
        if self.se == 0:
            return 0.0 if self.value < x else 1.0
        return float(stats.t.cdf(self.distance(x), self.df))


def number(x: float) -> str:
    """A value at three significant digits (0.0123, 4.56, 78.9); a count whole (1,234)."""
    if abs(x) >= 1000 or (abs(x) >= 10 and float(x).is_integer()):
        return f"{x:,.0f}"
    return f"{x:.3g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.1e}"


def at_each_n(ns: list[int], texts: list[str]) -> str:
    return "; ".join(f"N={n}: {t}" for n, t in zip(ns, texts)) if len(ns) > 1 else texts[0]


def scalar(value) -> float:
    """A quantity's value as one number: a list of seeds' values gives their mean."""
    return float(np.mean(value)) if isinstance(value, (list, tuple, np.ndarray)) else float(value)


def printed(x) -> tuple[float, float]:
    """The values a number printed in the paper rounds from: '0.23' (or 0.23) is 0.225--0.235,
    6916 is 6915.5--6916.5. A string keeps trailing zeros the YAML float would drop ('1.00')."""
    text = x if isinstance(x, str) else str(x) if isinstance(x, int) else repr(float(x))
    half = 0.5 * 10.0 ** Decimal(text).as_tuple().exponent
    return float(text) - half, float(text) + half


def worst(verdicts: list[str]) -> str:
    return max(verdicts, key=VERDICTS.index)


# ---------------------------------------------------------------- estimates


def at_seed(m: Metrics, seed: int) -> Metrics:
    """The records of one seed, and every record of a planning condition that runs once (its
    value is the same whichever training seed it is compared with)."""
    once = {key for key in m.records if key[0] == "planning" and not m.learned(key[1], key[2])}
    kept = m.of_seeds([seed], m.lineage)
    kept.records.update({key: m.records[key] for key in once})
    return kept


def estimate(e: Evidence, q: Callable[[Metrics, int], object], n: int, log: bool = False) -> Estimate:
    """The quantity on the claim's seeds, its standard error from its spread over every seed
    (``log``: a ratio, whose spread is taken on the log scale, so its interval stays positive)."""
    value = scalar(q(e.m, n))
    if e.exact:
        return Estimate(value, 0.0, log=log)
    per_seed = []
    for seed in e.pool.seeds():
        alone = at_seed(e.pool, seed)
        try:
            found = scalar(q(alone, n))
        except (PipelineError, ZeroDivisionError):  # the quantity has no value at this seed
            continue
        if any(r.seed == seed for r in alone.used):  # not a condition that runs once, read again
            per_seed.append(found)
    log = log and value > 0 and all(x > 0 for x in per_seed)
    if len(per_seed) < 2 or not np.all(np.isfinite(per_seed)):
        return Estimate(value, None, max(len(per_seed) - 1, 0))
    k = max(1, min(len(e.m.seeds()), len(per_seed)))
    spread = np.std(np.log(per_seed) if log else per_seed, ddof=1)
    return Estimate(value, float(spread / np.sqrt(k)), len(per_seed) - 1, log=log)


EPISODE_FIELDS = {"success": "success", "final_distance": "final_distance", "steps": "steps", "steps_success": "steps"}


def over_episodes(m: Metrics, q: dict, n: int) -> Estimate:
    """A planning mean of a condition that runs once, with its standard error over episodes
    (the steps of solved episodes over those alone)."""
    if q.get("of") != "mean" or q.get("kind") != "planning" or q.get("field") not in EPISODE_FIELDS:
        return Estimate(float("nan"), None)
    records = m.take("planning", q["model"], n)
    values = [
        float(v)
        for r in records
        for v, won in zip(r.get(f"per_episode.{EPISODE_FIELDS[q['field']]}"), r.get("per_episode.success"))
        if won or q["field"] != "steps_success"
    ]
    if len(values) < 2:
        return Estimate(float("nan"), None)
    return Estimate(
        float(np.mean(values)), float(np.std(values, ddof=1) / np.sqrt(len(values))), len(values) - 1, "episodes"
    )


def meets(est: Estimate, band: tuple[float, float]) -> bool:
    lo, hi = est.interval()
    return lo <= band[1] and hi >= band[0]


def on_side(est: Estimate, reference: dict | None) -> bool:
    """Whether the interval lies wholly on the side ``reference`` names (``{above: 1}``)."""
    if reference is None:
        return False
    if set(reference) == {"above"}:
        return est.interval()[0] > reference["above"]
    if set(reference) == {"below"}:
        return est.interval()[1] < reference["below"]
    raise PipelineError(f"a direction is {{above: X}} or {{below: X}}, not {reference!r}")


def judged(est: Estimate, band: tuple[float, float], reference: dict | None) -> str:
    """The verdict of one value against the paper's printed band (see the policy)."""
    if not est.known:
        return INCONCLUSIVE
    if meets(est, band):
        return HOLDS
    return DIRECTION if on_side(est, reference) else FAILS


def of_paper(paper, n: int):
    return paper[n] if isinstance(paper, dict) else paper


# ---------------------------------------------------------------- the check kinds


def value(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """Our value against the paper's ``paper`` (one, or one per N): by its printed digits, by
    Welch's test where it prints a spread over seeds (``paper_sd``, over ``paper_seeds``), by
    Fisher's test of counts where it is a rate of ``episodes`` episodes."""
    if "episodes" in spec:
        return rate(e, spec, ns)
    q = parse(spec["quantity"], "value check")
    verdicts, texts, detail = [], [], {}
    for n in ns:
        est, paper = estimate(e, q, n, spec["quantity"]["of"] in RATIOS), of_paper(spec["paper"], n)
        if not est.known and not e.exact:
            est = over_episodes(e.m, spec["quantity"], n)
        if "paper_sd" in spec and est.known and not e.exact:
            p = welch_against(est, float(paper), spec["paper_sd"], spec.get("paper_seeds", 3))
            verdict = HOLDS if p >= ALPHA else DIRECTION if on_side(est, spec.get("direction")) else FAILS
            texts.append(f"{est.text()}, {p_text(p)}")
            detail[n] = {"ours": est.value, "paper": float(paper), "p": p}
        else:
            verdict = judged(est, printed(paper), spec.get("direction"))
            texts.append(est.text() + (" over episodes" if est.known and est.units == "episodes" else ""))
            detail[n] = {"ours": est.value, "paper": float(paper), "band": printed(paper)}
        verdicts.append(verdict)
    return Outcome(worst(verdicts), at_each_n(ns, texts), detail)


def welch_against(est: Estimate, mean: float, sd: float, seeds: int) -> float:
    """Two-sided Welch test of our seeds (their mean and std) against the paper's mean ± sd
    over ``seeds`` (the paper's ± is the population std, ddof 0)."""
    ours_sd, ours_n = est.se * np.sqrt(est.df + 1), est.df + 1
    paper_sd = sd * np.sqrt(seeds / (seeds - 1))
    if ours_sd == 0 and paper_sd == 0:
        return 1.0 if est.value == mean else 0.0
    return float(stats.ttest_ind_from_stats(est.value, ours_sd, ours_n, mean, paper_sd, seeds, equal_var=False).pvalue)


def rate(e: Evidence, spec: dict, ns: list[int]) -> Outcome:
    """A planning success rate (of one condition, or its weakest or strongest seed) against the
    paper's rate of ``episodes`` episodes: a two-sided Fisher exact test of the two counts."""
    q = spec["quantity"]
    verdicts, texts, detail = [], [], {}
    for n in ns:
        hits, total = successes(e.m, q, n)
        paper = float(of_paper(spec["paper"], n))
        theirs = round(paper * spec["episodes"])
        p = float(stats.fisher_exact([[hits, total - hits], [theirs, spec["episodes"] - theirs]]).pvalue)
        lo, hi = clopper_pearson(hits, total)
        verdicts.append(HOLDS if p >= ALPHA else FAILS)
        texts.append(f"{hits}/{total} [{number(lo)}, {number(hi)}] vs {theirs}/{spec['episodes']}, {p_text(p)}")
        detail[n] = {"ours": [hits, total], "paper": [theirs, spec["episodes"]], "p": p}
    return Outcome(worst(verdicts), at_each_n(ns, texts), detail)


def is_rate(q: dict) -> bool:
    """Whether a quantity is a planning success rate whose episodes can be counted."""
    return q.get("kind") == "planning" and q.get("field") == "success" and q["of"] in ("mean", "seed_min", "seed_max")


def successes(m: Metrics, q: dict, n: int) -> tuple[int, int]:
    """(successes, episodes) of a rate quantity: every seed's episodes pooled (``of: mean``), or
    the weakest or strongest seed's (``of: seed_min``, ``seed_max``)."""
    if not is_rate(q):
        raise PipelineError(f"a rate is the planning success of a condition, not {q!r}")
    counts = [
        (int(sum(r.get("per_episode.success"))), len(r.get("per_episode.success")))
        for r in m.take("planning", q["model"], n)
    ]
    if q["of"] == "mean":
        return sum(h for h, _ in counts), sum(t for _, t in counts)
    return (min if q["of"] == "seed_min" else max)(counts, key=lambda c: c[0] / c[1])


def clopper_pearson(hits: int, total: int, level: float = 0.95) -> tuple[float, float]:
    found = stats.binomtest(hits, total).proportion_ci(confidence_level=level, method="exact")
    return float(found.low), float(found.high)


def divided(a: float, b: float) -> float:
    """a / b, infinite for a positive a over zero (sparse's unchanged-object error can be exactly 0)."""
    if b == 0:
        if a == 0:
            raise PipelineError("a ratio of zero over zero")
        return float("inf") if a > 0 else float("-inf")
    return a / b


def bounds_band(bounds: list) -> tuple[float, float]:
    return printed(bounds[0])[0], printed(bounds[1])[1]


RATIOS = ("ratio", "ratio_at_end", "percent_of")  # quantities whose interval is taken on the log scale


def range_(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """Our value at every N within the paper's range ``bounds`` (as printed)."""
    q, log = parse(spec["quantity"], "range check"), spec["quantity"]["of"] in RATIOS
    return bounded(e, q, ns, spec, spec.get("direction"), spec.get("suffix", ""), log)


def bounded(
    e: Evidence, q, ns: list[int], spec: dict, reference: dict | None, suffix: str, log: bool = False
) -> Outcome:
    band = bounds_band(spec["bounds"])
    ests = [estimate(e, q, n, log) for n in ns]
    verdicts = [judged(est, band, reference) for est in ests]
    detail = {n: {"ours": est.value, "interval": est.interval() if est.known else None} for n, est in zip(ns, ests)}
    detail["bounds"] = list(band)
    return Outcome(worst(verdicts), at_each_n(ns, [est.text() + suffix for est in ests]), detail)


def ratio(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """num / den (of seed means) within ``bounds``; in direction only when every ratio's
    interval lies on the bounds' side of 1 (a factor above 1 claimed, one found)."""
    num, den = (parse(spec[k], f"ratio check ({k})") for k in ("num", "den"))
    q = lambda m, n: divided(scalar(num(m, n)), scalar(den(m, n)))  # noqa: E731
    lo, hi = spec["bounds"]
    reference = spec.get("direction", {"above": 1.0} if lo >= 1 else {"below": 1.0} if hi <= 1 else None)
    return bounded(e, q, ns, spec, reference, "\u00d7", log=True)


def close(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """a - b against the paper's two numbers (``paper``: [a, b], or one pair per N): our
    difference's interval meets the difference of the paper's numbers as printed (the claim
    that a "matches" or "is at" b, in the paper's own terms)."""
    a, b = (parse(spec[k], f"close check ({k})") for k in ("a", "b"))
    q = lambda m, n: scalar(a(m, n)) - scalar(b(m, n))  # noqa: E731
    verdicts, texts, detail = [], [], {}
    for n in ns:
        pa, pb = (printed(x) for x in of_paper(spec["paper"], n))
        band = (pa[0] - pb[1], pa[1] - pb[0])
        est = estimate(e, q, n)
        verdicts.append(judged(est, band, spec.get("direction")))
        x, y = scalar(a(e.m, n)), scalar(b(e.m, n))
        texts.append(f"{number(x)} vs {number(y)}, difference {est.text()}")
        detail[n] = {"a": x, "b": y, "difference": est.value, "paper": list(band)}
    return Outcome(worst(verdicts), at_each_n(ns, texts), detail)


def constant(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """The same count at every N (a layer the architecture does not size to N): exact."""
    if len(ns) < 2:
        raise PipelineError(f"a constant check needs at least two object counts, not N {', '.join(map(str, ns))}")
    q = parse(spec["quantity"], "constant check")
    xs = [scalar(q(e.m, n)) for n in ns]
    text = at_each_n(ns, [number(x) for x in xs])
    return Outcome(HOLDS if max(xs) == min(xs) else FAILS, text, {"ours": dict(zip(ns, xs))})


def ordered(est: Estimate) -> tuple[str, float]:
    """(verdict, one-sided p) of a difference claimed above 0 (see the policy)."""
    if not est.known:
        return INCONCLUSIVE, float("nan")
    right, reversed_ = est.p_above(), est.p_below()
    return (HOLDS if right < ALPHA else FAILS if reversed_ < ALPHA else INCONCLUSIVE), right


def p_text(p: float) -> str:
    """'p = 0.031'; at two digits, a p that rounds to alpha shows a third (0.0496)."""
    if not np.isfinite(p):
        return "no spread"
    text = f"{p:.2g}"
    return f"p = {p:.3g}" if float(text) == ALPHA else f"p = {text}"


def ordering(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """``lower`` below ``higher`` at every N, by a one-sided test over seeds of higher - lower;
    ``every: seed`` also at each seed."""
    if spec.get("every") == "horizon":
        return at_every_horizon(e, spec, ns, cfg)
    lower, higher = (parse(spec[k], f"ordering check ({k})") for k in ("lower", "higher"))
    gap = lambda m, n: scalar(higher(m, n)) - scalar(lower(m, n))  # noqa: E731
    verdicts, texts, detail = [], [], {}
    for n in ns:
        est = estimate(e, gap, n)
        verdict, p = ordered(est)
        lo, hi = scalar(lower(e.m, n)), scalar(higher(e.m, n))
        text = f"{number(lo)} vs {number(hi)}, {p_text(p)}"
        if spec.get("every") == "seed":
            pairs = list(zip(*np.broadcast_arrays(np.atleast_1d(lower(e.m, n)), np.atleast_1d(higher(e.m, n)))))
            below = sum(float(a) < float(b) for a, b in pairs)
            text += f", below at {below} of {len(pairs)} seeds"
            if verdict == HOLDS and below < len(pairs):
                verdict = DIRECTION
        verdicts.append(verdict)
        texts.append(text)
        detail[n] = {"lower": lo, "higher": hi, "p": p}
    return Outcome(worst(verdicts), at_each_n(ns, texts), detail)


def at_every_horizon(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """An ordering of two rollout curves (``of: at_end`` quantities) at every horizon they have."""
    verdicts, texts, detail = [], [], {}
    for n in ns:
        horizons = e.m.take("rollout", spec["lower"]["model"], n)[0].get("horizon", note=False)
        found = []
        for h in horizons:
            at = {k: {**spec[k], "of": "at_horizon", "horizon": h} for k in ("lower", "higher")}
            found.append(ordering(e, {"kind": "ordering", **at}, [n], cfg))
        held = sum(o.verdict == HOLDS for o in found)
        largest = max(o.detail[n]["p"] for o in found)
        verdicts.append(worst([o.verdict for o in found]))
        texts.append(f"significant at {held} of {len(found)} horizons ({p_text(largest).replace('p =', 'largest p')})")
        detail[n] = {int(h): o.detail[n] for h, o in zip(horizons, found)}
    return Outcome(worst(verdicts), at_each_n(ns, texts), detail)


def monotone(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """The sweep moves from its first point to its last the way ``direction`` says (increasing
    or decreasing), by a one-sided test over seeds of last - first (``every: step``: each step
    of it); ``flat``: last - first consistent with no change (its interval holds 0)."""
    sweep = SWEEPS[spec["sweep"]["of"]]
    sign = {"increasing": 1, "decreasing": -1, "flat": 1}[spec["direction"]]

    def step(i: int, j: int):
        def moved(m: Metrics, n: int) -> float:
            xs, ys = sweep(m, n, spec["sweep"], cfg)
            if len(ys) < 2:
                raise PipelineError(f"monotone check at N={n}: a sweep of {len(ys)} point(s)")
            return sign * (ys[j] - ys[i])

        return moved

    verdicts, texts, detail = [], [], {}
    for n in ns:
        xs, ys = sweep(e.m, n, spec["sweep"], cfg)
        steps = [(i, i + 1) for i in range(len(ys) - 1)] if spec.get("every") == "step" else [(0, -1)]
        if spec["direction"] == "flat":
            est = estimate(e, step(0, -1), n)
            verdict, p = judged(est, (0.0, 0.0), None), float("nan")
        else:
            found = [ordered(estimate(e, step(i, j), n)) for i, j in steps]
            verdict, p = worst([v for v, _ in found]), max(p for _, p in found)
        verdicts.append(verdict)
        moved = f"change {estimate(e, step(0, -1), n).text()}" if spec["direction"] == "flat" else p_text(p)
        points = " \u2192 ".join(number(y) for y in (ys if len(steps) > 1 else (ys[0], ys[-1])))
        texts.append(f"{points} over {number(xs[0])}--{number(xs[-1])}, {moved}")
        detail[n] = {"x": list(map(float, xs)), "y": list(map(float, ys)), "p": p}
    return Outcome(worst(verdicts), at_each_n(ns, texts), detail)


TESTS = ("fisher", "stratified", "binomial", "welch", "paired")


def significance(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """A one-sided (``alternative``, default greater: a above b) test at ``ALPHA``; ``expect``
    says whether the paper finds the difference significant."""
    m, test, alternative = e.m, spec["test"], spec.get("alternative", "greater")
    if test == "stratified" and e.exact:
        test = "fisher"  # the paper prints counts, not layouts
    texts, detail, verdicts = [], {}, []
    for n in ns:
        a = np.asarray(samples(m, n, spec["a"], cfg), float)
        if test == "binomial":
            hits, total = int(a.sum()), len(a)
            p = stats.binomtest(hits, total, spec["rate"], alternative=alternative).pvalue
            effect = hits / total - spec["rate"]
            texts.append(f"{hits}/{total} vs rate {number(spec['rate'])}, p = {p:.3g}")
        elif test == "stratified":
            hits, total, b_hits, b_total, p, per_seed = stratified(m, n, spec["a"], spec["b"], alternative)
            effect = hits / total - b_hits / b_total
            seeds = ", ".join(f"{p_seed:.2g}" for p_seed in per_seed.values())
            texts.append(f"{hits}/{total} vs {b_hits}/{b_total}, p = {p:.3g} within layouts (per seed {seeds})")
            detail[f"{n} per seed"] = per_seed
        else:
            b = np.asarray(samples(m, n, spec["b"], cfg), float)
            if test == "fisher":
                table = [[int(a.sum()), len(a) - int(a.sum())], [int(b.sum()), len(b) - int(b.sum())]]
                p = stats.fisher_exact(table, alternative=alternative).pvalue
                texts.append(f"{int(a.sum())}/{len(a)} vs {int(b.sum())}/{len(b)}, p = {p:.3g}")
            else:
                run_test = (
                    stats.ttest_rel
                    if test == "paired"
                    else lambda x, y, **k: stats.ttest_ind(x, y, equal_var=False, **k)
                )
                p = run_test(a, b, alternative=alternative).pvalue
                texts.append(f"{number(a.mean())} vs {number(b.mean())}, p = {p:.3g}")
            effect = a.mean() - b.mean()
        p = float(p)
        if not np.isfinite(p):  # identical constant groups: no evidence of a difference
            p = 1.0
        right_way = effect > 0 if alternative == "greater" else effect < 0 if alternative == "less" else effect != 0
        significant = p < ALPHA
        expected = spec["expect"] == "significant"
        verdicts.append(HOLDS if significant == expected else INCONCLUSIVE if expected and right_way else FAILS)
        detail[n] = {"test": test, "alternative": alternative, "alpha": ALPHA, "p": p, "effect": float(effect)}
    return Outcome(worst(verdicts), "; ".join(texts), detail)


def all_of(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """Every one of ``checks`` (a claim with two parts: the worst verdict of them); a part with
    ``at: all`` is one check over every object count (a sweep over N)."""
    found = [
        run_on(e, {k: v for k, v in part.items() if k != "at"}, [EVERY] if part.get("at") == "all" else ns, cfg)
        for part in spec["checks"]
    ]
    return Outcome(
        worst([o.verdict for o in found]),
        "; ".join(o.ours for o in found),
        {str(i): o.detail for i, o in enumerate(found)},
    )


def unchecked(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """A claim no metric of ours can check: not run, for the reason ``why``."""
    return Outcome(NOT_RUN, "--", {"why": spec["why"]})


CHECK_KINDS: dict[str, Callable[[Evidence, dict, list[int], dict], Outcome]] = {
    "value": value,
    "range": range_,
    "ratio": ratio,
    "close": close,
    "constant": constant,
    "ordering": ordering,
    "monotone": monotone,
    "significance": significance,
    "all": all_of,
    "none": unchecked,
}


# kind -> (required keys, optional keys); what the keys hold: ``schema``
CHECK_KEYS = {
    "value": (("quantity", "paper"), ("direction", "paper_sd", "paper_seeds", "episodes")),
    "range": (("quantity", "bounds"), ("direction", "suffix")),
    "ratio": (("num", "den", "bounds"), ("direction",)),
    "close": (("a", "b", "paper"), ("direction",)),
    "constant": (("quantity",), ()),
    "ordering": (("lower", "higher"), ("every",)),
    "monotone": (("sweep", "direction"), ("every",)),
    "significance": (("test", "a", "expect"), ("b", "rate", "alternative")),
    "all": (("checks",), ()),
    "none": (("why",), ()),
}
QUANTITY_KEYS = ("quantity", "num", "den", "a", "b", "lower", "higher")


@functools.cache
def schema() -> dict:
    """A check's schema: its kind's keys (``CHECK_KEYS``), a quantity of
    ``swm.render.quantities`` under each quantity key, and what the other keys may hold."""
    rules = {
        kind: swm.schema.exactly(
            required,
            optional,
            f"check '{kind}' takes {', '.join(required)} (optional {', '.join(optional) or 'none'})",
            also=("kind",),
        )
        for kind, (required, optional) in CHECK_KEYS.items()
    }
    for rule in rules.values():
        rule["properties"] |= {k: quantities.SCHEMA for k in QUANTITY_KEYS if k in rule["properties"]}
    counted = {"if": {"properties": {"of": {"const": "episodes"}}}, "else": quantities.SCHEMA}  # or episodes
    pair = {
        "type": "array",
        "minItems": 2,
        "maxItems": 2,
        "message": "a close check's paper is the paper's two numbers [a, b] (or one pair per N)",
    }
    rules["close"]["properties"]["paper"] = {
        "if": {"type": "object"},
        "then": {"additionalProperties": pair},
        "else": pair,
    }
    rules["monotone"]["properties"] |= {
        "sweep": {
            "type": "object",
            "required": ["of"],
            "properties": {"of": {"enum": list(SWEEPS)}},
            "message": f"a sweep is one of {', '.join(SWEEPS)}",
        },
        "direction": {
            "enum": ["increasing", "decreasing", "flat"],
            "message": "a monotone check's direction is increasing, decreasing or flat",
        },
    }
    rules["significance"]["properties"] |= {
        "a": counted,
        "b": counted,
        "test": {"enum": list(TESTS), "message": f"test {{value}} is not one of {', '.join(TESTS)}"},
        "expect": {
            "enum": ["significant", "not significant"],
            "message": "expect is 'significant' or 'not significant'",
        },
    }
    rules["significance"]["allOf"] = [
        {
            "if": {"properties": {"test": {"const": "binomial"}}},
            "then": {"required": ["rate"], "message": "test 'binomial' needs rate"},
            "else": {"required": ["b"], "message": "a test of two samples needs b"},
        }
    ]
    rules["all"]["properties"]["checks"] = {
        "type": "array",
        "items": {
            "type": "object",
            "properties": {"at": {"const": "all", "message": "a part's at is all (one check over every N) or absent"}},
        },
    }
    kind_is = f"a check's kind is one of {', '.join(CHECK_KINDS)} (got {{value}})"
    return {
        "type": "object",
        "required": ["kind"],
        "properties": {"kind": {"enum": list(CHECK_KINDS), "message": kind_is}},
        "message": kind_is,
        "allOf": swm.schema.by_kind("kind", rules),
    }


def validate(spec: dict, where: str) -> None:
    """A check's keys and the quantities it names, before any metric is read: a malformed
    ledger entry fails naming ``where``, while absent metrics later only mean "not run"."""
    swm.schema.check(spec, _checker(), where)
    for i, part in enumerate(spec["checks"] if spec["kind"] == "all" else ()):
        validate({k: v for k, v in part.items() if k != "at"}, f"{where}, part {i + 1}")
    if spec["kind"] == "value" and "episodes" in spec and not is_rate(spec["quantity"]):
        raise PipelineError(
            f"{where}: a value with episodes is a planning success rate (of mean, seed_min or seed_max)"
        )


@functools.cache
def _checker():
    return swm.schema.validator(schema())


def run_on(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    return CHECK_KINDS[spec["kind"]](e, spec, ns, cfg)


def run(m: Metrics, spec: dict, ns: list[int], cfg: dict, seeds: list[int] | None = None) -> Outcome:
    """The check on a build's metrics, on ``seeds`` (default every seed)."""
    return run_on(Evidence.of(m, seeds), spec, ns, cfg)


# ---------------------------------------------------------------- sweeps and samples


def sweep_ablation(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    """The lambda_s sweep at N: (lambda_s, seed mean of ``field``) in lambda order."""
    groups = {lam: model for (at, lam), model in ablation_groups(m, cfg.get("ablation", {})).items() if at == n}
    if not groups:
        raise PipelineError(f"no lambda_s sweep at N={n} among the inputs")
    lams = sorted(groups)
    return lams, [m.mean("onestep", groups[lam], n, spec["field"]) for lam in lams]


def sweep_deadband(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    """A model's deadband sweep: (tau, seed mean of ``field`` at tau), optionally only taus
    within ``taus: [lo, hi]``."""
    records = m.take("deadband", spec["model"], n)
    taus = np.asarray(records[0].get("taus"), float)
    ys = np.mean([r.get(spec["field"]) for r in records], axis=0)
    lo, hi = spec.get("taus", [-np.inf, np.inf])
    keep = (taus >= lo) & (taus <= hi)
    return list(taus[keep]), list(ys[keep])


def sweep_fractions(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    """F1 (or ``field``) of ``base`` trained on each configured fraction of the train
    episodes, then on all of them."""
    field_ = spec.get("field", "detection.f1")
    points = sorted(
        (fraction, name) for name, (base, fraction) in cfg.get("fractions", {}).items() if base == spec["base"]
    )
    if not points:
        raise PipelineError(f"no train-episode fractions of '{spec['base']}' in the config")
    xs = [f for f, _ in points] + [1.0]
    return xs, [m.mean("onestep", name, n, field_) for _, name in points] + [m.mean("onestep", spec["base"], n, field_)]


def sweep_horizon(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    """A rollout curve: (horizon, seed mean of ``field`` at it)."""
    records = m.take("rollout", spec["model"], n)
    horizons = records[0].get("horizon")
    return list(map(float, horizons)), list(np.mean([r.get(spec["field"]) for r in records], axis=0))


def sweep_ladder(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    """The capacity ladder's rungs in order (``models``), each rung's seed mean of ``field``."""
    return list(range(len(spec["models"]))), [m.mean("onestep", model, n, spec["field"]) for model in spec["models"]]


def sweep_counts(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    """A quantity (``quantity``) at every object count its metric kind has, in order (a claim
    over every N: ``at: all``)."""
    q = parse(spec["quantity"], "counts sweep")
    ns = m.required_ns(spec["quantity"].get("kind", "onestep"))
    return list(map(float, ns)), [scalar(q(m, k)) for k in ns]


SWEEPS = {
    "counts": sweep_counts,
    "ablation": sweep_ablation,
    "ladder": sweep_ladder,
    "deadband": sweep_deadband,
    "fractions": sweep_fractions,
    "horizon": sweep_horizon,
}


def by_layout(records) -> dict[int, list[float]]:
    """{layout seed: the outcomes of every episode played on it} of planning records."""
    found: dict[int, list[float]] = {}
    for r in records:
        for layout, won in zip(r.get("layout_seeds"), r.get("per_episode.success")):
            found.setdefault(int(layout), []).append(float(won))
    return found


def within_layouts(a: dict[int, list[float]], b: dict[int, list[float]], alternative: str) -> float:
    """The exact p-value of a's successes given each shared layout's total (see ``stratified``)."""
    shared = sorted(set(a) & set(b))
    if not shared:
        raise PipelineError("a stratified test needs conditions played on the same layouts")
    null, observed = np.array([1.0]), 0
    for layout in shared:
        na, nb, total = len(a[layout]), len(b[layout]), int(sum(a[layout]) + sum(b[layout]))
        null = np.convolve(null, stats.hypergeom.pmf(np.arange(na + 1), na + nb, total, na))
        observed += int(sum(a[layout]))
    if alternative == "greater":
        return float(min(1.0, null[observed:].sum()))
    if alternative == "less":
        return float(min(1.0, null[: observed + 1].sum()))
    return float(min(1.0, null[null <= null[observed] * (1 + 1e-7)].sum()))


def stratified(m: Metrics, n: int, a: dict, b: dict, alternative: str):
    """(a's successes, episodes, b's successes, episodes, the p-value within layouts, {seed: p}
    of each training seed of a against all of b)."""
    ra, rb = m.take("planning", a["model"], n), m.take("planning", b["model"], n)
    la, lb = by_layout(ra), by_layout(rb)
    per_seed = {r.seed: within_layouts(by_layout([r]), lb, alternative) for r in ra}
    return (*tally(la), *tally(lb), within_layouts(la, lb, alternative), per_seed)


def tally(found: dict[int, list[float]]) -> tuple[int, int]:
    """(successes, episodes) over every layout."""
    return int(sum(sum(v) for v in found.values())), sum(len(v) for v in found.values())


def samples(m: Metrics, n: int, spec: dict, cfg: dict) -> list[float]:
    """What a test compares: every episode of a planning condition pooled over its seeds
    (``{of: episodes, model: ..., field: success}``), or a quantity's per-seed values."""
    if spec.get("of") == "episodes":
        return [float(v) for r in m.take("planning", spec["model"], n) for v in r.get(f"per_episode.{spec['field']}")]
    found = parse(spec, "significance check")(m, n)
    return list(np.atleast_1d(found))
