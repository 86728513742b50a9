"""The verdict policy (docs/claims.md): per check kind a synthetic case for every outcome, the
margin rules, both sides' noise, the correction, what would decide an undecided claim, and a
simulation of perfect and of wrong reproductions at growing seed counts."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fixtures.records import mean_of, metrics, onestep, planning, record, success_significance
from swm.reproduction import checks, equivalence as eq
from swm.results.verdicts import DIRECTION, NOT_REPRODUCED, NOT_RUN, REPRODUCED, UNDECIDED
from swm.results.load import Metrics


def seeds_of(model: str, values, n: int = 3, field: str = "l2") -> list[dict]:
    if field == "f1":
        return [onestep(model, n, s, 0.1, f1=v) for s, v in enumerate(values)]
    return [onestep(model, n, s, v) for s, v in enumerate(values)]


def judge(spec: dict, m: Metrics, ns=(3,), paper: Metrics | None = None, paper_seeds: int = 3, printed: str = ""):
    checks.validate(spec, "test")
    return checks.run_on(checks.Evidence(m, paper, paper_seeds, printed=printed), spec, list(ns), {})


TIGHT = [0.100, 0.101, 0.099, 0.1005, 0.0995, 0.1002, 0.0998, 0.1001, 0.0999, 0.1]  # a spread of 0.7 %
WIDE = [0.07, 0.13, 0.10]  # a spread of 30 %
JITTER = [0.0002, -0.0001, 0.0001, -0.0002, 0.0, 0.0001, -0.0001, 0.0002, -0.0002, 0.0]  # a gap's own spread


def shifted(by: float) -> list[float]:
    """TIGHT moved by ``by``, each seed's gap a little different (values that agree exactly give no spread)."""
    return [x + by + j for x, j in zip(TIGHT, JITTER)]


# ---------------------------------------------------------------- the statistics


def test_the_margin_rules():
    assert eq.band("magnitude", 4.0) == pytest.approx((3.2, 5.0))  # 80-125 %
    assert eq.band("magnitude", 4.0, 0.1) == pytest.approx((3.6, 4.0 / 0.9))
    assert eq.band("about", -0.003, level=0.107) == pytest.approx((-0.003 - 0.0214, -0.003 + 0.0214))
    assert eq.band("near zero", 0.0, level=0.5) == pytest.approx((-0.1, 0.1))
    assert eq.widened((2.5, 4.6)) == pytest.approx((2.0, 5.75))


def test_an_interval_stays_possible_on_its_scale():
    # F1 near 1 over three seeds: on the logit scale the interval stays below 1
    c = eq.Comparison(0.97, eq.scale_for((0, 1), [0.95, 0.97, 0.99]), sd=1.0, units=3)
    lo, hi = c.interval()
    assert 0 < lo < 0.97 < hi < 1
    # an error with an exact 0 among its seeds stays on its own scale, clipped at 0
    c = eq.Comparison(0.01, eq.scale_for((0, math.inf), [0.0, 0.01, 0.02]), sd=0.01, units=3)
    assert c.scale.name == "identity" and c.interval()[0] == 0.0
    # a rate's interval (Newcombe) is a rate
    r = eq.RateComparison(0, 60, 3, 20)
    assert 0 <= r.interval()[0] < r.interval()[1] <= 1


def test_the_decision_and_its_p_value_are_those_of_two_one_sided_tests():
    from scipy import stats

    c = eq.Comparison(1.0, sd=0.1, units=10)
    target = (0.8, 1.2)
    where, p = eq.decide(c, target)
    se = 0.1 / math.sqrt(10)
    assert where == eq.INSIDE and p == pytest.approx(stats.t.sf(0.2 / se, 9), rel=1e-6)
    where, p = eq.decide(c, (1.5, 2.0))
    assert where == eq.OUTSIDE and p == pytest.approx(stats.t.cdf((1.0 - 1.5) / se, 9), rel=1e-6)
    assert eq.decide(c, (0.99, 1.01))[0] == eq.NEITHER


def test_what_would_decide_it_grows_with_the_spread_and_stops_at_the_papers_precision():
    narrow = eq.Comparison(1.0, sd=0.2, units=3, paper_var=0.0)
    wide = eq.Comparison(1.0, sd=0.4, units=3, paper_var=0.0)
    target = (0.8, 1.25)
    needed = eq.units_to_decide(narrow, target)
    assert 3 < needed < eq.units_to_decide(wide, target)
    assert eq.side(narrow.at(needed), target) == eq.INSIDE and eq.side(narrow.at(needed - 1), target) == eq.NEITHER
    # the paper's own noise (our spread at its three seeds) wider than the band: no seed count decides
    limited = eq.Comparison(1.0, sd=0.4, units=3, paper_var=0.4**2 / 3, paper_df="ours")
    assert eq.units_to_decide(limited, target) == math.inf
    assert eq.to_decide(math.inf, "seeds") == eq.LIMITED and eq.to_decide(12, "seeds") == "about 12 seeds"


def test_the_correction_makes_a_marginal_decision_undecided():
    outcomes = [checks.Outcome(REPRODUCED, "", {}, 0.0)] * 10 + [checks.Outcome(NOT_REPRODUCED, "", {}, 0.04)]
    outcomes += [checks.Outcome(UNDECIDED, "", {})] * 10
    settled = checks.settled(outcomes)
    assert [o.verdict for o in settled[:10]] == [REPRODUCED] * 10  # exact decisions survive
    assert settled[10].verdict == NOT_REPRODUCED  # 0.04 * 11 / 11 = 0.04
    many = [checks.Outcome(NOT_REPRODUCED, "", {}, 0.04)] + [
        checks.Outcome(REPRODUCED, "", {}, 0.5 - i / 100) for i in range(10)
    ]
    # a p of 0.04 among larger ones: Benjamini-Hochberg adjusts it to 0.04 * 11 / 1
    found = checks.settled(many)[0]
    assert found.verdict == UNDECIDED and "not after the correction over 11 decisions" in found.decide
    assert checks.expected_false([o.verdict for o in settled]) == pytest.approx(0.05 * 11)


# ---------------------------------------------------------------- each kind, each outcome


def test_a_value_each_outcome():
    tight = metrics(*seeds_of("sparse", TIGHT))
    spec = {"kind": "value", "quantity": mean_of("sparse"), "paper": 0.1}
    assert judge(spec, tight, paper_seeds=10).verdict == REPRODUCED  # 0.1 with ±0.2 %: inside 0.08-0.125
    assert judge({**spec, "paper": 0.2}, tight, paper_seeds=10).verdict == NOT_REPRODUCED  # wholly below 0.16
    assert judge({**spec, "paper": 0.2, "direction": {"below": 0.15}}, tight, paper_seeds=10).verdict == DIRECTION
    wide = judge(spec, metrics(*seeds_of("sparse", WIDE)))
    assert wide.verdict == UNDECIDED and wide.decide == eq.LIMITED  # the paper's three seeds as noisy as ours
    one = judge(spec, metrics(*seeds_of("sparse", [0.1])))
    assert one.verdict == UNDECIDED and "at least two seeds" in one.decide


def test_a_value_with_the_papers_printed_spread_is_welch_and_grows_decidable():
    m = metrics(*seeds_of("sparse", [0.08, 0.12, 0.1]))
    spec = {"kind": "value", "quantity": mean_of("sparse"), "paper": 0.1, "paper_sd": 0.001, "paper_seeds": 3}
    found = judge(spec, m)
    assert found.verdict == UNDECIDED and found.decide.startswith("about ")  # our spread, not the paper's, decides
    assert judge({**spec, "paper": 0.3}, m).verdict == NOT_REPRODUCED


def test_a_zero_is_judged_near_zero_against_its_contrast():
    m = metrics(*seeds_of("sparse", [0.001, 0.0012, 0.0008] * 3), *seeds_of("dense", [0.3] * 9))
    spec = {"kind": "value", "quantity": mean_of("sparse"), "paper": 0, "contrast": mean_of("dense")}
    assert judge(spec, m).verdict == REPRODUCED  # within 0.2 * 0.3 of zero
    with pytest.raises(Exception, match="a value of zero needs a contrast"):
        checks.validate({"kind": "value", "quantity": mean_of("sparse"), "paper": 0}, "test")


def test_an_architecture_count_is_exact():
    m = metrics(*(record("efficiency", "sparse", 3, s, params=6916) for s in range(3)))
    spec = {"kind": "value", "quantity": mean_of("sparse", "params", "efficiency"), "paper": 6916}
    assert judge(spec, m).verdict == REPRODUCED
    assert judge({**spec, "paper": 6917}, m).verdict == NOT_REPRODUCED  # 80-125 % would have taken it


def test_a_range_each_outcome_and_per_n_against_the_papers_table():
    ratio = {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"}
    ten = metrics(*seeds_of("sparse", TIGHT), *seeds_of("dense", [3 * x for x in TIGHT]))
    spec = {"kind": "range", "quantity": ratio, "bounds": [2.5, 4.6]}
    assert judge(spec, ten).verdict == REPRODUCED  # 3.0 inside 2.0-5.75
    assert judge({**spec, "bounds": [5.0, 6.0]}, ten).verdict == NOT_REPRODUCED
    assert judge({**spec, "bounds": [5.0, 6.0], "direction": {"above": 1.0}}, ten).verdict == DIRECTION
    # the paper's table prints 4.63 at this N: ours is held against 3.7-5.79 there, not the range
    paper = metrics(onestep("sparse", 3, 0, 0.1), onestep("dense", 3, 0, 0.463))
    found = judge(spec, ten, paper=paper)
    assert found.verdict == NOT_REPRODUCED and found.detail[3]["paper"] == pytest.approx(4.63)
    wide = metrics(*seeds_of("sparse", WIDE), *seeds_of("dense", [0.3, 0.3, 0.3]))
    assert judge(spec, wide).verdict == UNDECIDED


def test_close_each_outcome():
    a, b = mean_of("sparse"), mean_of("noop")
    near = metrics(*seeds_of("sparse", TIGHT), *seeds_of("noop", shifted(0.002)))
    spec = {"kind": "close", "a": a, "b": b, "paper": [0.104, 0.107]}
    assert judge(spec, near).verdict == REPRODUCED  # -0.002 within -0.003 ± 0.0214
    apart = metrics(*seeds_of("sparse", TIGHT), *seeds_of("noop", shifted(0.05)))
    assert judge(spec, apart).verdict == NOT_REPRODUCED
    noisy = metrics(*seeds_of("sparse", WIDE), *seeds_of("noop", [0.1, 0.1, 0.1]))
    assert judge(spec, noisy).verdict == UNDECIDED


def test_an_ordering_each_outcome():
    lower, higher = mean_of("sparse"), mean_of("dense")
    spec = {"kind": "ordering", "lower": lower, "higher": higher}
    apart = metrics(*seeds_of("sparse", [0.1, 0.11, 0.09]), *seeds_of("dense", [0.3, 0.32, 0.29]))
    found = judge(spec, apart)
    assert found.verdict == REPRODUCED and found.p < 0.05
    assert judge({"kind": "ordering", "lower": higher, "higher": lower}, apart).verdict == NOT_REPRODUCED
    mixed = metrics(*seeds_of("sparse", [0.1, 0.1, 0.1]), *seeds_of("dense", [0.05, 0.3, 0.3]))
    found = judge(spec, mixed)
    assert found.verdict == UNDECIDED and found.decide.startswith("about ")
    # a small gap, shown below half of the paper's 0.2
    small = metrics(*seeds_of("sparse", TIGHT), *seeds_of("dense", shifted(0.001)))
    paper = metrics(onestep("sparse", 3, 0, 0.1), onestep("dense", 3, 0, 0.3))
    found = judge(spec, small, paper=paper)
    assert found.verdict == REPRODUCED  # still significant the right way: the order is what is claimed
    tied = metrics(*seeds_of("sparse", TIGHT), *seeds_of("dense", TIGHT[1:] + TIGHT[:1]))
    found = judge(spec, tied, paper=paper)
    assert found.verdict == NOT_REPRODUCED and "below half the paper's gap" in found.ours


def test_a_sweep_each_outcome():
    m = metrics(
        *(onestep("sparse_ls0", 3, s, 0.1, f1=0.8 + 0.001 * s) for s in range(3)),
        *(onestep("sparse_ls1", 3, s, 0.1, f1=0.5 - 0.002 * s) for s in range(3)),
    )
    for model, lam in (("sparse_ls0", 0.0), ("sparse_ls1", 1.0)):
        for r in m.records[("onestep", model, 3)]:
            r.data["model_config"] = {"lambda_s": lam}
    cfg = {"ablation": {"sparse_ls0": 0.0, "sparse_ls1": 1.0}}
    falling = {"kind": "monotone", "sweep": {"of": "ablation", "field": "detection.f1"}, "direction": "decreasing"}
    run = lambda spec: checks.run_on(checks.Evidence(m), spec, [3], cfg)  # noqa: E731
    assert run(falling).verdict == REPRODUCED
    assert run({**falling, "direction": "increasing"}).verdict == NOT_REPRODUCED
    assert run({**falling, "direction": "flat"}).verdict == NOT_REPRODUCED  # 0.8 -> 0.5 is not within 0.16 of 0


def test_a_rate_each_outcome_by_two_binomials():
    rate = lambda model, paper: {  # noqa: E731
        "kind": "value",
        "quantity": mean_of(model, "success", "planning"),
        "paper": paper,
        "episodes": 20,
    }
    m = metrics(
        *(planning("solver", s, 20) for s in range(10)),
        *(planning("half", s, 10) for s in range(3)),
        *(planning("never", s, 0) for s in range(10)),
    )
    assert judge(rate("solver", "1.00"), m).verdict == REPRODUCED  # 200/200 against 20/20: above 0.8 both
    assert judge(rate("never", "0.95"), m).verdict == NOT_REPRODUCED
    found = judge(rate("half", 0.15), m)
    assert found.verdict == NOT_REPRODUCED and found.ours.startswith("30/60 against 3/20")
    assert judge(rate("half", "0.50"), m).decide == eq.LIMITED  # no count of ours narrows the paper's 20


def test_significance_each_outcome():
    spec = success_significance("good", "bad")
    m = metrics(*(planning("good", s, 12) for s in range(3)), *(planning("bad", s, 1) for s in range(3)))
    assert judge(spec, m).verdict == REPRODUCED
    assert judge({**spec, "alternative": "less"}, m).verdict == NOT_REPRODUCED
    close = metrics(*(planning("good", s, 5) for s in range(3)), *(planning("bad", s, 4) for s in range(3)))
    found = judge(spec, close)
    assert found.verdict == UNDECIDED and found.decide.endswith("episodes")
    with pytest.raises(Exception, match="equivalence"):
        checks.validate({**spec, "expect": "not significant"}, "test")


def test_a_claim_of_several_parts_and_an_unchecked_claim():
    m = metrics(*seeds_of("sparse", TIGHT), *seeds_of("dense", [3 * x for x in TIGHT]))
    ratio = {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"}
    parts = {
        "kind": "all",
        "checks": [
            {"kind": "range", "quantity": ratio, "bounds": [2.5, 4.6]},
            {"kind": "range", "quantity": ratio, "bounds": [5.0, 6.0]},
        ],
    }
    assert judge(parts, m).verdict == NOT_REPRODUCED
    assert judge({"kind": "none", "why": "no such model"}, m).verdict == NOT_RUN


def test_no_number_widens_its_band_through_its_spelling():
    with pytest.raises(Exception, match="exponent"):
        checks.validate({"kind": "value", "quantity": mean_of("sparse"), "paper": "9e1"}, "test")
    assert checks.precision("0.23", "0.23 ± 0.06") == pytest.approx(0.005)
    assert checks.precision(2, "halves") == 0.0  # a number in words is exact
    assert checks.precision("0.15", "0.15") == pytest.approx(0.005)


# ---------------------------------------------------------------- simulated reproductions


def simulated(rng, mean: float, sd: float, seeds: int, paper_mean: float) -> str:
    """The verdict of a value claim on ``seeds`` seeds drawn at (mean, sd) against a paper whose
    three-seed mean is drawn at (paper_mean, sd)."""
    paper = float(np.mean(rng.normal(paper_mean, sd, 3)))
    m = metrics(*seeds_of("sparse", list(rng.normal(mean, sd, seeds))))
    spec = {
        "kind": "value",
        "quantity": {"of": "mean", "model": "sparse", "field": "l2.overall"},
        "paper": round(paper, 3),
    }
    return judge(spec, m, printed=str(round(paper, 3))).verdict


@pytest.mark.parametrize("seeds", [3, 10, 30])
def test_a_perfect_reproduction_is_reproduced_or_undecided_at_least_95_percent_of_the_time(seeds):
    rng = np.random.default_rng(seeds)
    found = [simulated(rng, 1.0, 0.1, seeds, 1.0) for _ in range(300)]
    kept = sum(v in (REPRODUCED, UNDECIDED) for v in found) / len(found)
    assert kept >= 0.95, kept


def test_a_reproduction_off_by_twice_the_margin_is_refuted_more_often_as_seeds_grow():
    rng = np.random.default_rng(0)
    refuted = []
    for seeds in (3, 10, 30):
        found = [simulated(rng, 1.0 / (1 - 2 * eq.MARGIN), 0.3, seeds, 1.0) for _ in range(200)]
        refuted.append(sum(v == NOT_REPRODUCED for v in found) / len(found))
    assert refuted[0] < refuted[1] < refuted[2], refuted


def test_seeds_that_agree_exactly_are_exact_for_a_measure_and_no_spread_for_a_count():
    recall_one = metrics(*(onestep("dense", 3, s, 0.3, f1=1.0) for s in range(3)))
    spec = {"kind": "value", "quantity": mean_of("dense", "detection.recall"), "paper": "1.0"}
    assert judge(spec, recall_one).verdict == REPRODUCED  # a degenerate recall of 1 at every seed is exact
    same_count = metrics(
        *(planning("dense_planning", s, 0) for s in range(3)), *(planning("sparse", s, 6) for s in range(3))
    )
    gap = {
        "kind": "ordering",
        "lower": mean_of("dense_planning", "success", "planning"),
        "higher": mean_of("sparse", "success", "planning"),
    }
    found = checks.run_on(checks.Evidence(same_count, discrete=checks.discrete(gap)), gap, [3], {})
    assert found.verdict == UNDECIDED and found.decide == "a spread: its 3 seeds give the same count"
