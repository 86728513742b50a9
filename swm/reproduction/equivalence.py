"""Equivalence within a margin, with both sides' noise: the three-way decision, what would decide an undecided
comparison, and the ledger's false-discovery correction (docs/claims.md, "The policy"; ``policy`` words it)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import stats
from scipy.special import expit, logit

ALPHA = 0.05
LEVEL = 1 - 2 * ALPHA  # the two-sided interval of two one-sided tests at ALPHA
MARGIN = 0.2  # the margin of every rule; its verdicts are also given at SENSITIVITY
SENSITIVITY = (0.1, 0.3)
INSIDE, OUTSIDE, NEITHER = "inside", "outside", "neither"
LIMITED = "limited by the paper's precision"
MOST_UNITS = 10_000  # more seeds (or episodes) than this count as none


def band(rule: str, paper: float, margin: float = MARGIN, level: float | None = None) -> tuple[float, float]:
    """The values that count as ``paper`` under a rule; ``level``: the compared level of "about" or "near zero"."""
    if rule == "magnitude":
        lo, hi = paper * (1 - margin), paper / (1 - margin)
        return (min(lo, hi), max(lo, hi))
    if rule in ("about", "near zero"):
        half = margin * abs(level if level is not None else paper)
        return (paper - half, paper + half)
    raise ValueError(f"no margin rule '{rule}'")


def margin_percents(margin: float = MARGIN) -> tuple[int, int, int]:
    """The magnitude's band and the equality's share of the compared level, as percents."""
    lo, hi = band("magnitude", 100.0, margin)
    return round(lo), round(hi), round(band("about", 0.0, margin, 100.0)[1])


def widened(bounds: tuple[float, float], margin: float = MARGIN) -> tuple[float, float]:
    """A range the paper prints over N (2.5-4.6x), each end moved out by the magnitude margin."""
    return band("magnitude", bounds[0], margin)[0], band("magnitude", bounds[1], margin)[1]


# ---------------------------------------------------------------- scales


@dataclass(frozen=True)
class Scale:
    """The transform an interval is taken on, and the range the quantity can take."""

    name: str
    low: float = -math.inf
    high: float = math.inf

    def to(self, x):
        return {"identity": lambda v: v, "log": np.log, "logit": logit}[self.name](x)

    def back(self, y):
        with np.errstate(over="ignore"):  # an interval at a level near 1 is as wide as the scale
            return {"identity": lambda v: v, "log": np.exp, "logit": expit}[self.name](y)

    def slope(self, x: float) -> float:
        """d scale / dx at x (the delta method's factor for the paper's rounding)."""
        if self.name == "identity" or not x:
            return 1.0
        return 1 / x if self.name == "log" else 1 / (x * (1 - x))

    def clip(self, lo: float, hi: float) -> tuple[float, float]:
        return max(lo, self.low), min(hi, self.high)


IDENTITY = Scale("identity")


def scale_for(bounds: tuple[float, float], values: list[float]) -> Scale:
    """Log for a positive quantity, logit for one in (0, 1), identity (clipped) with no bound or a value on one."""
    lo, hi = bounds
    inner = all(lo < v < hi for v in values)
    if lo == 0 and hi == 1:
        return Scale("logit", 0, 1) if inner else Scale("identity", 0, 1)
    if lo == 0:
        return Scale("log", 0) if inner else Scale("identity", 0)
    return IDENTITY


# ---------------------------------------------------------------- comparisons


@dataclass(frozen=True)
class Comparison:
    """Our value against a band, by a t interval on ``scale``."""

    ours: float
    scale: Scale = IDENTITY
    sd: float | None = 0.0  # the spread of one of our ``units`` (seeds, or episodes)
    units: float = 1
    paper_var: float = 0.0  # the paper's noise, fixed
    paper_df: float | str | None = None  # its degrees of freedom (None: known; "ours": our spread's)
    unit: str = "seeds"

    @property
    def known(self) -> bool:
        return self.sd is not None and math.isfinite(self.ours) and (self.sd == 0 or self.units >= 2)

    @property
    def exact(self) -> bool:
        return self.sd == 0 and self.paper_var == 0

    def se(self, units: float | None = None) -> float:
        u = units or self.units
        return math.sqrt(self.sd**2 / u + self.paper_var)

    def df(self, units: float | None = None) -> float:
        u = units or self.units
        a, b = self.sd**2 / u, self.paper_var
        if self.paper_df == "ours" or b == 0 or self.paper_df is None:
            return max(u - 1, 1) if a > 0 else math.inf
        if a == 0:
            return float(self.paper_df)
        return (a + b) ** 2 / (a**2 / max(u - 1, 1) + b**2 / self.paper_df)  # Welch-Satterthwaite

    def interval(self, level: float = LEVEL, units: float | None = None) -> tuple[float, float]:
        if self.exact:
            return (self.ours, self.ours)
        half = float(stats.t.ppf(0.5 + level / 2, self.df(units))) * self.se(units)
        centre = float(self.scale.to(self.ours))
        lo, hi = (float(self.scale.back(centre + s * half)) for s in (-1, 1))
        return self.scale.clip(lo, hi)

    def at(self, units: float) -> Comparison:
        return replace(self, units=units)


@dataclass(frozen=True)
class RateComparison:
    """Our success rate against the paper's: Newcombe's interval of the two binomials' difference, on their rate."""

    hits: float
    episodes: float
    paper_hits: float
    paper_episodes: float
    unit: str = "episodes"
    both: bool = False  # two conditions of ours: more episodes means more of each

    known = True
    exact = False
    scale = Scale("identity", 0, 1)

    @property
    def ours(self) -> float:
        return self.hits / self.episodes

    @property
    def units(self) -> float:
        return self.episodes

    def interval(self, level: float = LEVEL, units: float | None = None) -> tuple[float, float]:
        p1, p2 = self.ours, self.paper_hits / self.paper_episodes
        l1, u1 = wilson(p1, units or self.episodes, level)
        l2, u2 = wilson(p2, self.paper_episodes, level)
        d = p1 - p2
        lo = d - math.sqrt((p1 - l1) ** 2 + (u2 - p2) ** 2)
        hi = d + math.sqrt((u1 - p1) ** 2 + (p2 - l2) ** 2)
        return self.scale.clip(p2 + lo, p2 + hi)

    def at(self, units: float) -> RateComparison:
        grown = units / self.episodes
        found = replace(self, hits=self.hits * grown, episodes=units)
        if self.both:
            found = replace(found, paper_hits=self.paper_hits * grown, paper_episodes=self.paper_episodes * grown)
        return found


def wilson(p: float, n: float, level: float) -> tuple[float, float]:
    """Wilson's score interval of a rate p over n trials (n need not be whole)."""
    z = float(stats.norm.ppf(0.5 + level / 2))
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


# ---------------------------------------------------------------- the decision


def side(c, target: tuple[float, float], level: float = LEVEL, units: float | None = None) -> str:
    """INSIDE, OUTSIDE or NEITHER: where the interval at ``level`` lies against ``target``."""
    lo, hi = c.interval(level, units)
    if target[0] <= lo and hi <= target[1]:
        return INSIDE
    if hi < target[0] or lo > target[1]:
        return OUTSIDE
    return NEITHER


def p_value(c, target: tuple[float, float], outcome: str) -> float:
    """Half of one minus the widest level whose interval lies ``outcome`` the target; 1 if not even the point does."""
    if side(c, target, 1e-12) != outcome:
        return 1.0
    if c.exact or side(c, target, 1 - 1e-12) == outcome:
        return 0.0
    lo, hi = 1e-12, 1 - 1e-12
    for _ in range(50):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if side(c, target, mid) == outcome else (lo, mid)
    return (1 - lo) / 2


def decide(c, target: tuple[float, float]) -> tuple[str, float]:
    """(INSIDE / OUTSIDE / NEITHER, the p-value of the decision; for NEITHER the smaller of the two)."""
    found = side(c, target)
    if found == NEITHER:
        return NEITHER, min(p_value(c, target, INSIDE), p_value(c, target, OUTSIDE))
    return found, p_value(c, target, found)


def units_to_decide(c, target: tuple[float, float]) -> float | None:
    """The fewest units of ours that would decide at the observed spread (inf: none can; None: decided or no spread)."""
    if not c.known or c.exact or side(c, target) != NEITHER:
        return None
    if side(c.at(1e9), target) == NEITHER:
        return math.inf
    lo, hi = c.units, 2 * c.units
    while side(c.at(hi), target) == NEITHER:
        lo, hi = hi, 2 * hi
        if hi > MOST_UNITS:
            return math.inf
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (mid, hi) if side(c.at(mid), target) == NEITHER else (lo, mid)
    return hi


def to_decide(needed: float | None, unit: str, paper_noise: bool = True) -> str | None:
    """What would decide, as the claims table says it; ``paper_noise``: the interval holds noise no count overcomes."""
    if needed is None:
        return None
    if math.isinf(needed):
        return LIMITED if paper_noise else f"no number of {unit}: the observed value sits on the margin's edge"
    return f"about {int(needed)} {unit}"


# ---------------------------------------------------------------- over the ledger


METHODS = {"bh": "Benjamini-Hochberg", "by": "Benjamini-Yekutieli"}  # the corrections of ``corrected``, by name


def corrected(ps: list[float | None], method: str = "bh") -> list[float | None]:
    """The ledger's deciding p-values adjusted for their number by ``METHODS[method]``; None stays."""
    given = [i for i, p in enumerate(ps) if p is not None]
    out: list[float | None] = [None] * len(ps)
    if given:
        adjusted = stats.false_discovery_control([ps[i] for i in given], method=method)
        for i, q in zip(given, adjusted):
            out[i] = float(q)
    return out
