"""The claims ledger's check kinds (``KINDS``): each sets ours against the paper's number under
the policy of docs/claims.md ("The policy"), its statistics in ``swm.reproduction.equivalence``.
A check whose metrics are absent raises ``PipelineError``, which the claims verb reports as "not run".
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from decimal import Decimal
from typing import Callable

import numpy as np
from scipy import stats

import swm.schema
from swm.errors import PipelineError
from swm.plan.stats import FIELDS as PLAN_FIELDS
from swm.results.load import Metrics, ablation_groups
from swm.results import quantities
from swm.results.quantities import EVERY, parse
from swm.reproduction import equivalence as eq
from swm.reproduction.equivalence import ALPHA, INSIDE, MARGIN, OUTSIDE
from swm.results.verdicts import DECISIVE, DIRECTION, NOT_REPRODUCED, NOT_RUN, REPRODUCED, UNDECIDED, WORST

ABOVE = (math.ulp(0.0), math.inf)  # a gap claimed above 0: a gap of 0 is not
PAPER_EPISODES = 20  # the paper's episodes per planning condition and seed (Table IV, App. G)
NOT_THERE = (PipelineError, ZeroDivisionError, KeyError, TypeError, ValueError, IndexError)


@dataclass(frozen=True)
class Outcome:
    """The verdict of a check, or of one of its comparisons (at one N, one step, one part)."""

    verdict: str
    ours: str  # our numbers, as the claims table prints them
    detail: dict = field(default_factory=dict)
    p: float | None = None  # the deciding p-value of a decisive verdict (before the correction)
    decide: str | None = None  # what would decide an undecided one


@dataclass(frozen=True)
class Evidence:
    """What a check reads."""

    m: Metrics  # every seed of the build
    paper: Metrics | None = None  # the paper's numbers under the claim's protocol (None: none known)
    paper_seeds: int = 3  # the seeds behind the paper's number
    exact: bool = False  # m is the paper's own numbers, taken as printed
    margin: float = MARGIN  # the fraction of every margin rule
    printed: str = ""  # the claim's paper text: a number in it is as printed, with its digits' precision
    discrete: bool = False  # a count of episodes (planning): seeds that agree exactly may agree by chance


def combined(parts: list[Outcome], ours: str, detail: dict) -> Outcome:
    """The worst verdict: reproduced needs every part (the largest p), a miss any (the smallest, times their number)."""
    verdict = max((p.verdict for p in parts), key=WORST.index)
    deciding = [p.p for p in parts if p.verdict == verdict and p.p is not None]
    p = None
    if verdict == REPRODUCED:
        p = max(p.p if p.p is not None else 0.0 for p in parts)
    elif verdict in (DIRECTION, NOT_REPRODUCED) and deciding:
        p = min(1.0, min(deciding) * len(parts))
    needs = [p.decide for p in parts if p.verdict == UNDECIDED and p.decide]
    decide = max(needs, key=need_rank) if verdict == UNDECIDED and needs else None
    return Outcome(verdict, ours, detail, p, decide)


def need_rank(text: str) -> float:
    """'about 12 seeds' -> 12; the paper's precision, or no spread, counts as most."""
    first = text.split()[1] if text.startswith("about ") else ""
    return float(first) if first.isdigit() else math.inf


def at_each_n(ns: list[int], texts: list[str], labelled: bool = True) -> str:
    return "; ".join(f"N={n}: {t}" if labelled and len(ns) > 1 else t for n, t in zip(ns, texts))


def over_ns(ns: list[int], parts: list[Outcome], labelled: bool = True, **detail) -> Outcome:
    text = at_each_n(ns, [p.ours for p in parts], labelled)
    return combined(parts, text, {n: p.detail for n, p in zip(ns, parts)} | detail)


def each_n(judge_at: Callable[[Evidence, dict, int, dict], Outcome], labelled: bool = True):
    @functools.wraps(judge_at)
    def check(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
        return over_ns(ns, [judge_at(e, spec, n, cfg) for n in ns], labelled)

    return check


def number(x: float) -> str:
    """A value at three significant digits (0.0123, 4.56, 78.9); a count whole (1,234)."""
    if not math.isfinite(x):
        return str(x)
    if abs(x) >= 1000 or (abs(x) >= 10 and float(x).is_integer()):
        return f"{x:,.0f}"
    return f"{x:.3g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.1e}"


def p_text(p: float) -> str:
    """'p = 0.031'; at two digits, a p that rounds to alpha shows a third (0.0496)."""
    if p is None or not np.isfinite(p):
        return "no spread"
    text = f"{p:.2g}"
    return f"p = {p:.3g}" if float(text) == ALPHA else f"p = {text}"


def scalar(value) -> float:
    """A list of seeds' values gives their mean."""
    return float(np.mean(value)) if isinstance(value, (list, tuple, np.ndarray)) else float(value)


# ---------------------------------------------------------------- the paper's numbers as printed


def spelling(x) -> str:
    """A ledger number as the paper prints it: a string keeps trailing zeros the YAML float would drop ('1.00')."""
    return x if isinstance(x, str) else str(x) if isinstance(x, int) else repr(float(x))


def printed(x) -> tuple[float, float]:
    """The values a printed number rounds from: 0.23 is 0.225--0.235, 6916 is 6915.5--6916.5."""
    text = spelling(x)
    half = 0.5 * 10.0 ** Decimal(text).as_tuple().exponent
    return float(text) - half, float(text) + half


def precision(x, text: str) -> float:
    """Half a unit of the last digit of a number ``text`` prints; 0 for one it states in words ("halves": 2)."""
    spelled = spelling(x)
    if spelled.lstrip("-") not in text.replace(",", ""):
        return 0.0
    lo, hi = printed(spelled)
    return (hi - lo) / 2


def of_paper(paper, n: int):
    """The ledger's paper number at N: the one given, or the one given for N."""
    if isinstance(paper, dict) and n not in paper:
        raise PipelineError(f"the ledger gives the paper's number at N {', '.join(map(str, paper))}, not at N={n}")
    return paper[n] if isinstance(paper, dict) else paper


# ---------------------------------------------------------------- our values and their noise


def possible(spec: dict) -> tuple[float, float]:
    """The range a quantity can take, which sets the scale of its interval."""
    of, name = spec.get("of"), str(spec.get("field", ""))
    leaf = name.split(".")[-1]
    if of in ("ratio", "ratio_at_end", "percent_of", "retention"):  # positive by construction
        return (0.0, math.inf)
    if of in ("deadband_share", "transfer_mean", "best_deadband") or leaf in ("f1", "precision", "recall", "success"):
        return (0.0, 1.0)
    positive = ("final_distance", "steps", "steps_success", "params", "flops")
    if "l2" in name or leaf in positive or name.startswith("no_contact"):
        return (0.0, math.inf)
    return (-math.inf, math.inf)


def is_exact(spec: dict) -> bool:
    """A count the architecture or the code fixes: parameters, FLOPs, how many runs."""
    if spec.get("of") == "ratio" and "num" in spec and isinstance(spec["num"], dict):
        return is_exact(spec["num"]) and is_exact(spec["den"])
    return spec.get("kind") == "efficiency" or spec.get("of") in ("oc_param_mismatch", "transfer_runs")


def at_seed(m: Metrics, seed: int) -> Metrics:
    """One seed's records and those of every condition that runs once, cached: a ledger reads each seed many times."""
    if seed not in m.views:
        once = {key for key in m.records if key[0] == "planning" and not m.learned(key[1], key[2])}
        kept = m.of_seeds([seed], m.lineage)
        kept.records.update({key: m.records[key] for key in once})
        m.views[seed] = kept
    view = m.views[seed]
    view.used = []
    return view


def per_seed(e: Evidence, q: Callable, n: int) -> tuple[float, list[float]]:
    """The quantity over every seed, and each seed's own value (none from a condition that runs once)."""
    value = scalar(q(e.m, n))
    found = []
    for seed in [] if e.exact else e.m.seeds():
        alone = at_seed(e.m, seed)
        try:
            x = scalar(q(alone, n))
        except NOT_THERE:  # the quantity has no value at this seed
            continue
        if any(r.seed == seed for r in alone.used):
            found.append(x)
    return value, found


def on_paper(e: Evidence, q: Callable, n: int) -> float | None:
    if e.paper is None:
        return None
    try:
        found = scalar(q(e.paper.of_seeds(e.paper.seeds()), n))
    except NOT_THERE:
        return None
    return found if math.isfinite(found) else None


EPISODE_FIELDS = {name: planned.episodes for name, planned in PLAN_FIELDS.items()}  # field -> its per-episode list


def over_episodes(m: Metrics, q: dict, n: int) -> list[float] | None:
    """The episodes of a planning condition that runs once (steps_success: the solved ones); None for one per seed."""
    if q.get("of") != "mean" or q.get("kind") != "planning" or q.get("field") not in EPISODE_FIELDS:
        return None
    if m.learned(q["model"], n) or q["field"] == "success":  # per seed; a rate is two binomials
        return None
    return [
        float(v)
        for r in m.take("planning", q["model"], n)
        for v, won in zip(r.get(f"per_episode.{EPISODE_FIELDS[q['field']]}"), r.get("per_episode.success"))
        if won or q["field"] != "steps_success"
    ]


def seed_sd(found: list[float], discrete: bool) -> float | None:
    """None where no spread is known (under two values, or counts that agree by chance); 0 if deterministic."""
    if len(found) < 2 or (len(set(found)) == 1 and discrete):
        return None
    return 0.0 if len(set(found)) == 1 else float(np.std(found, ddof=1))


def measured(e: Evidence, spec: dict, q: Callable, n: int, paper: float | None, rounding=0.0, sd=None) -> eq.Comparison:
    """Our value at N; the paper's noise is its printed ``sd`` (±, seeds), else our spread, plus its ``rounding``."""
    value, found = per_seed(e, q, n)
    if e.exact or is_exact(spec):
        return eq.Comparison(value, sd=0.0)
    unit, k = "seeds", e.paper_seeds
    if len(found) < 2:
        played = over_episodes(e.m, spec, n)
        if played and len(played) > 1:
            found, unit, k = played, "episodes", PAPER_EPISODES
    known = seed_sd(found, e.discrete)
    if not known:  # no spread known, or none at all
        return eq.Comparison(value, sd=known, units=len(found), unit=unit)
    if unit == "seeds":
        scale = eq.scale_for(possible(spec), [value, *found, *([paper] if paper else [])])
    else:
        scale = eq.Scale("identity", *possible(spec))
    spread = float(np.std(scale.to(np.asarray(found)), ddof=1))
    slope = scale.slope(paper) if paper else 1.0
    if sd is not None and unit == "seeds":
        sd, k = sd
        paper_var, df = (sd * math.sqrt(k / (k - 1)) * slope) ** 2 / k, k - 1
    else:
        paper_var, df = spread**2 / k, "ours"
    paper_var += (slope * rounding) ** 2 / 3
    return eq.Comparison(value, scale, spread, len(found), paper_var, df, unit)


# ---------------------------------------------------------------- one comparison's verdict


def judged(c, target: tuple[float, float], text: str, reference: dict | None = None, **detail) -> Outcome:
    """Inside the band reproduced; wholly outside not, or in direction on the claimed side (``{above: 1}``)."""
    info = {"ours": c.ours, "target": list(target), **detail}
    if not c.known:
        why = f"a spread: its {c.units} {c.unit} give the same count" if c.units > 1 else "a spread: at least two seeds"
        return Outcome(UNDECIDED, text + ", no spread", info, None, why)
    lo, hi = c.interval()
    info |= {"interval": [lo, hi], "units": c.units, "unit": c.unit}
    where, p = eq.decide(c, target)
    if where == INSIDE:
        return Outcome(REPRODUCED, text, info, p)
    if where == OUTSIDE:
        side = reference or {}
        on_side = lo > side.get("above", math.inf) or hi < side.get("below", -math.inf)
        return Outcome(DIRECTION if on_side else NOT_REPRODUCED, text, info, p)
    noisy = not c.both if isinstance(c, eq.RateComparison) else c.paper_var > 0  # the paper's noise in the interval
    return Outcome(UNDECIDED, text, info, None, eq.to_decide(eq.units_to_decide(c, target), c.unit, noisy))


def shown(c, paper: float | None, target: tuple[float, float], suffix: str = "") -> str:
    """'4.86 [3.1, 7.2]× against 4.63 (3.70--5.79)': ours, its interval, the paper's number and its band."""
    lo, hi = c.interval() if c.known and not c.exact else (None, None)
    ours = number(c.ours) + (f" [{number(lo)}, {number(hi)}]" if lo is not None else "")
    against = f"{number(paper)} " if paper is not None else ""
    return f"{ours}{suffix} against {against}({number(target[0])}--{number(target[1])})"


def value_target(e: Evidence, spec: dict, n: int, spelled: str) -> tuple[float, float]:
    """A value's band: a count, or the paper's own table, to its digits; zero within the ``contrast``."""
    if e.exact or is_exact(spec["quantity"]):
        return printed(spelled)
    if float(spelled) == 0:
        return eq.band("near zero", 0.0, e.margin, contrast_level(e, spec, n))
    return eq.band("magnitude", float(spelled), e.margin)


def contrast_level(e: Evidence, spec: dict, n: int) -> float:
    """The named contrast's level: the paper's value of it where its tables print one, else ours."""
    q = parse(spec["contrast"], "contrast")
    found = on_paper(e, q, n)
    return found if found is not None else scalar(q(e.m, n))


# ---------------------------------------------------------------- the check kinds


@each_n
def value(e: Evidence, spec: dict, n: int, cfg: dict) -> Outcome:
    """Ours against the paper's number (one, or one per N), with its noise where it prints a ± (``paper_sd``)."""
    spelled = spelling(of_paper(spec["paper"], n))
    if "episodes" in spec:
        return rate(e, spec, n, spelled)
    q = parse(spec["quantity"], "value check")
    paper = float(spelled)
    sd = (spec["paper_sd"], spec.get("paper_seeds") or 3) if "paper_sd" in spec else None
    c = measured(e, spec["quantity"], q, n, paper, precision(spelled, e.printed), sd)
    target = value_target(e, spec, n, spelled)
    return judged(c, target, shown(c, paper, target), spec.get("direction"), paper=paper)


def rate(e: Evidence, spec: dict, n: int, spelled: str) -> Outcome:
    """A success rate against the paper's over ``episodes`` episodes, by Newcombe's interval of the difference."""
    hits, total = successes(e.m, spec["quantity"], n)
    theirs = round(float(spelled) * spec["episodes"])
    target = value_target(e, spec, n, spelled)
    if e.exact:  # the paper's table against its own text
        c = eq.Comparison(hits / total, sd=0.0)
    else:
        c = eq.RateComparison(hits, total, theirs, spec["episodes"])
    text = f"{hits}/{total} against {theirs}/{spec['episodes']}: {shown(c, None, target)}"
    return judged(c, target, text, ours_count=[hits, total], paper_count=[theirs, spec["episodes"]])


def is_rate(q: dict) -> bool:
    return q.get("kind") == "planning" and q.get("field") == "success" and q["of"] in ("mean", "seed_min", "seed_max")


def successes(m: Metrics, q: dict, n: int) -> tuple[int, int]:
    """(successes, episodes): every seed's pooled (``of: mean``), or the weakest or strongest seed's."""
    counts = [
        (int(sum(r.get("per_episode.success"))), len(r.get("per_episode.success")))
        for r in m.take("planning", q["model"], n)
    ]
    if q["of"] == "mean":
        return sum(h for h, _ in counts), sum(t for _, t in counts)
    return (min if q["of"] == "seed_min" else max)(counts, key=lambda c: c[0] / c[1])


def range_(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """Ours at each N against the paper's where its tables print it, else within ``bounds`` widened by the margin."""
    q = parse(spec["quantity"], "range check")
    return in_range(e, q, spec["quantity"], ns, spec, spec.get("direction"), spec.get("suffix", ""))


def ratio(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """num / den of seed means as a range check, in direction when it misses on the bounds' side of 1."""
    num, den = (parse(spec[k], f"ratio check ({k})") for k in ("num", "den"))

    def q(m: Metrics, n: int) -> float:  # infinite over zero: sparse's unchanged-object error can be exactly 0
        a, b = scalar(num(m, n)), scalar(den(m, n))
        if a == b == 0:
            raise PipelineError("a ratio of zero over zero")
        return a / b if b != 0 else math.copysign(math.inf, a)

    lo, hi = (float(b) for b in spec["bounds"])
    reference = spec.get("direction", {"above": 1.0} if lo >= 1 else {"below": 1.0} if hi <= 1 else None)
    quantity = {"of": "ratio", "num": spec["num"], "den": spec["den"]}
    return in_range(e, q, quantity, ns, spec, reference, "\u00d7")


def in_range(e: Evidence, q: Callable, quantity: dict, ns: list[int], spec: dict, reference, suffix: str) -> Outcome:
    parts = []
    lo, hi = (float(b) for b in spec["bounds"])
    for n in ns:
        paper = on_paper(e, q, n)
        c = measured(e, quantity, q, n, paper)
        if e.exact or is_exact(quantity):  # the paper's table against its own text; a count to its digits
            target = (printed(spec["bounds"][0])[0] if lo else 0.0, printed(spec["bounds"][1])[1])
        elif paper is not None:
            target = eq.band("magnitude", paper, e.margin)
        else:
            target = eq.widened((lo, hi), e.margin)
        parts.append(judged(c, target, shown(c, paper, target, suffix), reference, paper=paper))
    return over_ns(ns, parts, bounds=[lo, hi])


@each_n
def close(e: Evidence, spec: dict, n: int, cfg: dict) -> Outcome:
    """a - b against the paper's (``paper``: [a, b]), within the "about" margin of its b (or ``contrast``)."""
    a, b = (parse(spec[k], f"close check ({k})") for k in ("a", "b"))
    q = lambda m, n: scalar(a(m, n)) - scalar(b(m, n))  # noqa: E731
    pair = of_paper(spec["paper"], n)
    pa, pb = (float(x) for x in pair)
    rounding = math.hypot(*(precision(x, e.printed) for x in pair))
    level = contrast_level(e, spec, n) if "contrast" in spec else pb
    target = eq.band("about", pa - pb, e.margin, level)
    if e.exact:  # the paper's tables against its own text
        (a_lo, a_hi), (b_lo, b_hi) = (printed(x) for x in pair)
        target = (a_lo - b_hi, a_hi - b_lo)
    c = measured(e, {}, q, n, pa - pb, rounding=rounding)
    x, y = scalar(a(e.m, n)), scalar(b(e.m, n))
    text = f"{number(x)} vs {number(y)}, difference {shown(c, pa - pb, target)}"
    return judged(c, target, text, spec.get("direction"), a=x, b=y, paper=[pa, pb])


def constant(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """The same count at every N (a layer the architecture does not size to N): exact."""
    if len(ns) < 2:
        raise PipelineError(f"a constant check needs at least two object counts, not N {', '.join(map(str, ns))}")
    q = parse(spec["quantity"], "constant check")
    xs = [scalar(q(e.m, n)) for n in ns]
    text = at_each_n(ns, [number(x) for x in xs])
    return Outcome(REPRODUCED if max(xs) == min(xs) else NOT_REPRODUCED, text, {"ours": dict(zip(ns, xs))}, 0.0)


def ordered(e: Evidence, gap: Callable, n: int) -> Outcome:
    """A gap claimed above 0 (paired by seed): missed when the reverse is significant or below half the paper's gap."""
    paper_gap = on_paper(e, gap, n)
    value, found = per_seed(e, gap, n)
    sd, units = (0.0, 1) if e.exact else (seed_sd(found, e.discrete), len(found))
    c = eq.Comparison(value, sd=sd, units=units)
    part = judged(c, ABOVE, "", paper_gap=paper_gap)
    p_right = eq.p_value(c, ABOVE, INSIDE) if c.known else None
    part = replace(part, ours=f"gap {shown(c, paper_gap, ABOVE).split(' against')[0]}, one-sided {p_text(p_right)}")
    if part.verdict != UNDECIDED or not c.known or e.exact or paper_gap is None or paper_gap <= 0:
        return part
    half = replace(c, paper_var=c.sd**2 / (4 * e.paper_seeds), paper_df="ours")
    target = (paper_gap / 2, math.inf)
    where, p = eq.decide(half, target)
    if where == OUTSIDE:
        below = f", below half the paper's gap ({number(paper_gap)})"
        return replace(part, verdict=NOT_REPRODUCED, p=p, ours=part.ours + below)
    needs = [eq.units_to_decide(c, ABOVE), eq.units_to_decide(half, target)]
    needed = min((x for x in needs if x is not None), default=None)
    return replace(part, decide=eq.to_decide(needed, c.unit, needed == needs[1]))


@each_n
def ordering(e: Evidence, spec: dict, n: int, cfg: dict) -> Outcome:
    """``lower`` below ``higher``, with ``every: seed`` at each seed too, ``every: horizon`` at each horizon."""
    if spec.get("every") == "horizon":
        return at_every_horizon(e, spec, n, cfg)
    lower, higher = (parse(spec[k], f"ordering check ({k})") for k in ("lower", "higher"))
    gap = lambda m, n: scalar(higher(m, n)) - scalar(lower(m, n))  # noqa: E731
    part = ordered(e, gap, n)
    lo, hi = scalar(lower(e.m, n)), scalar(higher(e.m, n))
    text = f"{number(lo)} vs {number(hi)}, {part.ours}"
    if spec.get("every") == "seed":
        pairs = list(zip(*np.broadcast_arrays(np.atleast_1d(lower(e.m, n)), np.atleast_1d(higher(e.m, n)))))
        below = sum(float(a) < float(b) for a, b in pairs)
        text += f", below at {below} of {len(pairs)} seeds"
        if part.verdict == REPRODUCED and below < len(pairs):
            part = replace(part, verdict=DIRECTION)
    return replace(part, ours=text, detail={**part.detail, "lower": lo, "higher": hi})


def at_every_horizon(e: Evidence, spec: dict, n: int, cfg: dict) -> Outcome:
    horizons = e.m.take("rollout", spec["lower"]["model"], n)[0].get("horizon", note=False)
    found = []
    for h in horizons:
        at = {k: {**spec[k], "of": "at_horizon", "horizon": h} for k in ("lower", "higher")}
        found.append(ordering(e, {"kind": "ordering", **at}, [n], cfg))
    held = sum(o.verdict == REPRODUCED for o in found)
    text = f"significant at {held} of {len(found)} horizons"
    return combined(found, text, {int(h): o.detail for h, o in zip(horizons, found)})


SIGNS = {"increasing": 1, "decreasing": -1, "flat": 1}  # a monotone check's direction: the sign its change takes


@each_n
def monotone(e: Evidence, spec: dict, n: int, cfg: dict) -> Outcome:
    """The sweep's first to last point (``every: step``: each step) moves as ``direction`` says; flat: about equal."""
    sweep, sign = SWEEPS[spec["sweep"]["of"]], SIGNS[spec["direction"]]

    def step(i: int, j: int):
        def moved(m: Metrics, n: int) -> float:
            xs, ys = sweep(m, n, spec["sweep"], cfg)
            if len(ys) < 2:
                raise PipelineError(f"monotone check at N={n}: a sweep of {len(ys)} point(s)")
            return sign * (ys[j] - ys[i])

        return moved

    xs, ys = sweep(e.m, n, spec["sweep"], cfg)
    steps = [(i, i + 1) for i in range(len(ys) - 1)] if spec.get("every") == "step" else [(0, -1)]
    if spec["direction"] == "flat":
        change = on_paper(e, step(0, -1), n) or 0.0
        level = on_paper(e, lambda m, n: sweep(m, n, spec["sweep"], cfg)[1][0], n)
        c = measured(e, {}, step(0, -1), n, change)
        target = eq.band("about", change, e.margin, level if level is not None else ys[0])
        part = judged(c, target, f"change {shown(c, change, target)}")
    else:
        inner = [ordered(e, step(i, j), n) for i, j in steps]
        part = combined(inner, inner[0].ours.split(", ")[-1] if len(inner) == 1 else "", {})
    points = " \u2192 ".join(number(y) for y in (ys if len(steps) > 1 else (ys[0], ys[-1])))
    text = f"{points} over {number(xs[0])}--{number(xs[-1])}" + (f", {part.ours}" if part.ours else "")
    return replace(part, ours=text, detail={**part.detail, "x": list(map(float, xs)), "y": list(map(float, ys))})


TESTS = ("stratified", "fisher")
OTHER_SIDE = {"greater": "less", "less": "greater"}  # a one-sided test's alternative, and its reverse


def significant_at(e: Evidence, spec: dict, n: int, cfg: dict) -> Outcome:
    """A one-sided test the paper finds significant (a above b unless ``alternative``): missed when the reverse is."""
    m, test, alternative = e.m, spec["test"], spec.get("alternative", "greater")
    if test == "stratified" and e.exact:
        test = "fisher"  # the paper prints counts, not layouts
    reverse = OTHER_SIDE[alternative]
    detail: dict = {"test": test, "alternative": alternative}
    if test == "stratified":
        hits, total, b_hits, b_total, p, per_seed_p = stratified(m, n, spec["a"], spec["b"], alternative)
        p_reverse = stratified(m, n, spec["a"], spec["b"], reverse)[4]
        seeds = ", ".join(f"{x:.2g}" for x in per_seed_p.values())
        text = f"{hits}/{total} vs {b_hits}/{b_total}, {p_text(p)} within layouts (per seed {seeds})"
        detail["per seed"] = per_seed_p
    else:
        a, b = (np.asarray(samples(m, n, spec[k]), float) for k in ("a", "b"))
        hits, total, b_hits, b_total = int(a.sum()), len(a), int(b.sum()), len(b)
        table = [[hits, total - hits], [b_hits, b_total - b_hits]]
        p = float(stats.fisher_exact(table, alternative=alternative).pvalue)
        p_reverse = float(stats.fisher_exact(table, alternative=reverse).pvalue)
        text = f"{hits}/{total} vs {b_hits}/{b_total}, {p_text(p)}"
    detail |= {"p": p, "p_reverse": p_reverse, "effect": hits / total - b_hits / b_total}
    if p < ALPHA:
        return Outcome(REPRODUCED, text, detail, p)
    if p_reverse < ALPHA:
        return Outcome(NOT_REPRODUCED, text, detail, p_reverse)
    pb = b_hits / b_total
    c = eq.RateComparison(hits, total, b_hits, b_total, both=True)
    target = (pb + ABOVE[0], 1.0) if alternative == "greater" else (0.0, pb - ABOVE[0])
    needed = None if e.exact else eq.units_to_decide(c, target)
    return Outcome(UNDECIDED, text, detail, None, eq.to_decide(needed, "episodes", False))


significance = each_n(significant_at, labelled=False)  # its texts joined without their N, as the tables have them


def all_of(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    """The worst verdict of ``checks``; a part ``at: all`` is one check over every N (a sweep over N)."""
    found = [
        run_on(e, {k: v for k, v in part.items() if k != "at"}, [EVERY] if part.get("at") == "all" else ns, cfg)
        for part in spec["checks"]
    ]
    return combined(found, "; ".join(o.ours for o in found), {str(i): o.detail for i, o in enumerate(found)})


def not_run(why: str) -> Outcome:
    return Outcome(NOT_RUN, "--", {"why": why})


def unchecked(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    return not_run(spec["why"])


def discrete(spec) -> bool:
    """Whether a check counts planning episodes, on which seeds can agree by chance."""
    if isinstance(spec, dict):
        return spec.get("kind") == "planning" or spec.get("of") == "episodes" or any(map(discrete, spec.values()))
    return isinstance(spec, list) and any(map(discrete, spec))


def settled(outcomes: list[Outcome], method: str = "bh") -> list[Outcome]:
    """The outcomes with p-values corrected for their number: a decision that does not survive it is undecided."""
    adjusted = eq.corrected([o.p if o.verdict in DECISIVE else None for o in outcomes], method)
    decided = sum(q is not None for q in adjusted)
    found = []
    for o, q in zip(outcomes, adjusted):
        if q is not None and q >= ALPHA:
            why = f"decided at {p_text(o.p)} over its parts, not after the correction over {decided} decisions"
            why += f" (adjusted {q:.2g})"
            o = replace(o, verdict=UNDECIDED, decide=why)
        found.append(replace(o, detail={**o.detail, "p": o.p, "p_adjusted": q}))
    return found


def expected_false(verdicts: list[str]) -> float:
    """How many decisive verdicts may be false at the false discovery rate the correction controls (ALPHA)."""
    return round(ALPHA * sum(v in DECISIVE for v in verdicts), 2)


# ---------------------------------------------------------------- sweeps and samples


def sweep_ablation(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    groups = {lam: model for (at, lam), model in ablation_groups(m, cfg.get("ablation", {})).items() if at == n}
    if not groups:
        raise PipelineError(f"no lambda_s sweep at N={n} among the inputs")
    lams = sorted(groups)
    return lams, [m.mean("onestep", groups[lam], n, spec["field"]) for lam in lams]


def sweep_fractions(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    """F1 (or ``field``) of ``base`` trained on each configured fraction of the train episodes, then on all."""
    field_ = spec.get("field", "detection.f1")
    points = sorted(
        (fraction, name) for name, (base, fraction) in cfg.get("fractions", {}).items() if base == spec["base"]
    )
    if not points:
        raise PipelineError(f"no train-episode fractions of '{spec['base']}' in the config")
    xs = [f for f, _ in points] + [1.0]
    return xs, [m.mean("onestep", name, n, field_) for _, name in points] + [m.mean("onestep", spec["base"], n, field_)]


def curve(kind: str, axis: str):
    """A sweep of ``field`` along the ``axis`` of ``kind`` records, optionally within ``taus: [lo, hi]``."""

    def sweep(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
        records = m.take(kind, spec["model"], n)
        xs = np.asarray(records[0].get(axis), float)
        ys = np.mean([r.get(spec["field"]) for r in records], axis=0)
        lo, hi = spec.get("taus", [-np.inf, np.inf])
        keep = (xs >= lo) & (xs <= hi)
        return list(xs[keep]), list(ys[keep])

    return sweep


def sweep_ladder(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    return list(range(len(spec["models"]))), [m.mean("onestep", model, n, spec["field"]) for model in spec["models"]]


def sweep_counts(m: Metrics, n: int, spec: dict, cfg: dict) -> tuple[list[float], list[float]]:
    q = parse(spec["quantity"], "counts sweep")
    ns = m.required_ns(spec["quantity"].get("kind", "onestep"))
    return list(map(float, ns)), [scalar(q(m, k)) for k in ns]


SWEEPS = {
    "counts": sweep_counts,
    "ablation": sweep_ablation,
    "ladder": sweep_ladder,
    "deadband": curve("deadband", "taus"),
    "fractions": sweep_fractions,
    "horizon": curve("rollout", "horizon"),
}


def by_layout(records) -> dict[int, list[float]]:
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
    """(a's successes, episodes, b's, p within layouts, {seed: p of a's seed against b's, or all of b run once})."""
    ra, rb = m.take("planning", a["model"], n), m.take("planning", b["model"], n)
    la, lb = by_layout(ra), by_layout(rb)
    b_at = {r.seed: r for r in rb} if m.learned(b["model"], n) else {}
    per_seed = {
        r.seed: within_layouts(by_layout([r]), by_layout([b_at[r.seed]]) if r.seed in b_at else lb, alternative)
        for r in ra
    }
    return (*tally(la), *tally(lb), within_layouts(la, lb, alternative), per_seed)


def tally(found: dict[int, list[float]]) -> tuple[int, int]:
    return int(sum(sum(v) for v in found.values())), sum(len(v) for v in found.values())


def samples(m: Metrics, n: int, spec: dict) -> list[float]:
    """What a test compares: a planning condition's episodes pooled over seeds, or a quantity's per-seed values."""
    if spec.get("of") == "episodes":
        return [float(v) for r in m.take("planning", spec["model"], n) for v in r.get(f"per_episode.{spec['field']}")]
    return list(np.atleast_1d(parse(spec, "significance check")(m, n)))


# kind -> (its check, required keys, optional keys); what each key holds: ``HOLDS``
KINDS: dict[str, tuple[Callable[[Evidence, dict, list[int], dict], Outcome], tuple, tuple]] = {
    "value": (value, ("quantity", "paper"), ("direction", "paper_sd", "paper_seeds", "episodes", "contrast")),
    "range": (range_, ("quantity", "bounds"), ("direction", "suffix")),
    "ratio": (ratio, ("num", "den", "bounds"), ("direction",)),
    "close": (close, ("a", "b", "paper"), ("direction", "contrast")),
    "constant": (constant, ("quantity",), ()),
    "ordering": (ordering, ("lower", "higher"), ("every",)),
    "monotone": (monotone, ("sweep", "direction"), ("every",)),
    "significance": (significance, ("test", "a", "b", "expect"), ("alternative",)),
    "all": (all_of, ("checks",), ()),
    "none": (unchecked, ("why",), ()),
}


def one_of(values, message: str) -> dict:
    return {"enum": list(values), "message": message}


PAIR = {
    "type": "array",
    "minItems": 2,
    "maxItems": 2,
    "message": "a close check's paper is the paper's two numbers [a, b] (or one pair per N)",
}
COUNTED = {
    "if": {"properties": {"of": {"const": "episodes"}}},
    "else": quantities.QUANTITY_SCHEMA,
}  # or a condition's episodes
SIDE = one_of(("above", "below"), "a direction is {above: X} or {below: X}, not {value}")
# what a check's key holds, by (kind, key) where kinds differ, else by key; a key not named holds anything
HOLDS = {
    **dict.fromkeys(("quantity", "num", "den", "a", "b", "lower", "higher", "contrast"), quantities.QUANTITY_SCHEMA),
    ("close", "paper"): {"if": {"type": "object"}, "then": {"additionalProperties": PAIR}, "else": PAIR},
    "sweep": {
        "type": "object",
        "required": ["of"],
        "properties": {"of": {"enum": list(SWEEPS)}},
        "message": f"a sweep is one of {', '.join(SWEEPS)}",
    },
    ("monotone", "direction"): one_of(SIGNS, "a monotone check's direction is increasing, decreasing or flat"),
    ("significance", "a"): COUNTED,
    ("significance", "b"): COUNTED,
    "direction": {
        "type": "object",
        "minProperties": 1,
        "maxProperties": 1,
        "propertyNames": SIDE,
        "message": SIDE["message"],
    },
    "test": one_of(TESTS, f"test {{value}} is not one of {', '.join(TESTS)}"),
    "expect": {
        "const": "significant",
        "message": "expect is 'significant': a claim of no significant difference is a close check (equivalence)",
    },
    "checks": {
        "type": "array",
        "items": {
            "type": "object",
            "properties": {"at": {"const": "all", "message": "a part's at is all (one check over every N) or absent"}},
        },
    },
}


@functools.cache
def schema() -> dict:
    """A check's schema: its kind's keys (``KINDS``), each holding what ``HOLDS`` says."""
    rules = {}
    for kind, (_, required, optional) in KINDS.items():
        takes = f"check '{kind}' takes {', '.join(required)} (optional {', '.join(optional) or 'none'})"
        rules[kind] = swm.schema.exactly(required, optional, takes, also=("kind",))
        rules[kind]["properties"] = {k: HOLDS.get((kind, k), HOLDS.get(k, {})) for k in rules[kind]["properties"]}
    kind_is = f"a check's kind is one of {', '.join(KINDS)} (got {{value}})"
    return {
        "type": "object",
        "required": ["kind"],
        "properties": {"kind": one_of(KINDS, kind_is)},
        "message": kind_is,
        "allOf": swm.schema.by_kind("kind", rules),
    }


def validate(spec: dict, where: str) -> None:
    """Before any metric is read: a malformed entry fails naming ``where``, absent metrics later do not."""
    swm.schema.check(spec, _checker(), where)
    for i, part in enumerate(spec["checks"] if spec["kind"] == "all" else ()):
        validate({k: v for k, v in part.items() if k != "at"}, f"{where}, part {i + 1}")
    if spec["kind"] == "value" and "episodes" in spec and not is_rate(spec["quantity"]):
        raise PipelineError(f"{where}: a value with episodes is a planning success rate (of mean, seed_min, seed_max)")
    zero = spec["kind"] == "value" and any(float(x) == 0 for x in numbers_of(spec["paper"]))
    if zero and "contrast" not in spec and not is_exact(spec["quantity"]):
        raise PipelineError(f"{where}: a value of zero needs a contrast, the quantity its nearness to 0 is set against")
    for key in ("paper", "bounds"):
        for x in numbers_of(spec.get(key)):
            if "e" in spelling(x).lower() and not isinstance(x, float):
                raise PipelineError(f"{where}: {key} {x!r} has an exponent; write the number as the paper prints it")


def numbers_of(value) -> list:
    if isinstance(value, (dict, list)):
        return [x for v in (value.values() if isinstance(value, dict) else value) for x in numbers_of(v)]
    return [] if value is None else [value]


@functools.cache
def _checker():
    return swm.schema.validator(schema())


def run_on(e: Evidence, spec: dict, ns: list[int], cfg: dict) -> Outcome:
    return KINDS[spec["kind"]][0](e, spec, ns, cfg)
