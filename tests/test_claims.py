"""The claims ledger: each check kind on hand-made metrics, with a case for every verdict it
can give; absent metrics make a claim "not run"; the ledger's own entries are well formed;
the verb writes the table, the JSON and a lineage the audit can recompute."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import swm_cli
from swm.errors import ArtifactError, PipelineError
from swm.reproduction import checks, claims
from swm.reproduction.checks import DIRECTION, FAILS, HOLDS, INCONCLUSIVE, NOT_RUN
from swm.render.lineage import Lineage
from swm.render.load import Metrics, Record

ROOT = Path(__file__).resolve().parent.parent
LEDGER = ROOT / "workflow" / "reference" / "claims.yaml"
PAPER = ROOT / "workflow" / "reference" / "paper.yaml"


def record(kind: str, model: str, n: int, seed: int, **fields) -> dict:
    return {"kind": kind, "model": model, "n": n, "seed": seed, **fields}


def onestep(model: str, n: int, seed: int, l2: float, f1: float = 0.5, **extra) -> dict:
    fields = {
        "l2": {"overall": l2, "changed": l2, "unchanged": l2 / 10},
        "detection": {"f1": f1, "precision": f1, "recall": f1},
        **extra,
    }
    return record("onestep", model, n, seed, split="test", subset="hard", **fields)


def planning(model: str, seed: int, wins: int, episodes: int = 20) -> dict:
    success = [True] * wins + [False] * (episodes - wins)
    condition = (
        {"type": "oracle"}
        if model == "oracle"
        else {"type": "policy", "policy": model}
        if model in ("random", "scripted")
        else {"type": "model", "model": model, "data": "planning"}
    )
    return record(
        "planning",
        model,
        3,
        seed,
        condition=condition,
        episodes=episodes,
        success=wins / episodes,
        per_episode={"success": success},
    )


def metrics(*data: dict) -> Metrics:
    """An in-memory index of hand-made records, as ``load`` builds from files."""
    lineage, records = Lineage(), {}
    for i, d in enumerate(data):
        records.setdefault((d["kind"], d["model"], d["n"]), []).append(Record(f"hand/{i}.json", d, lineage))
    return Metrics(records, "test", lineage=lineage)


def mean_of(model: str, field: str = "l2.overall", kind: str = "onestep") -> dict:
    return {"of": "mean", "model": model, "field": field, "kind": kind}


# a sparse and a dense model at N=3 and N=5, three seeds each: dense/sparse L2 = 3 and 4
TWO = metrics(
    *(onestep("sparse", n, s, l2) for n, l2 in ((3, 0.1), (5, 0.08)) for s in range(3)),
    *(onestep("dense", n, s, l2 + 0.01 * (s - 1)) for n, l2 in ((3, 0.3), (5, 0.32)) for s in range(3)),
)


def run(spec: dict, m: Metrics = TWO, ns=(3, 5), cfg=None, seeds=None) -> checks.Outcome:
    checks.validate(spec, "test")
    return checks.run(m, spec, list(ns), cfg or {}, seeds=seeds)


RATIO = {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"}


def test_a_printed_number_stands_for_what_it_rounds_from():
    assert checks.printed(0.23) == pytest.approx((0.225, 0.235))
    assert checks.printed("1.00") == pytest.approx((0.995, 1.005))  # a string keeps the trailing zeros
    assert checks.printed(6916) == pytest.approx((6915.5, 6916.5))
    assert checks.printed("9e1") == pytest.approx((85, 95))  # "about 90": one significant digit


def test_a_value_holds_when_our_interval_over_seeds_meets_the_papers_number():
    # dense / sparse per seed: 2.9, 3.0, 3.1 at N=3, 3.875, 4, 4.125 at N=5 (a ratio: its interval on the log scale)
    spec = {"kind": "value", "quantity": RATIO, "paper": {3: 3.1, 5: 3.9}}
    found = run(spec)
    assert found.verdict == HOLDS and found.ours == "N=3: 3 [2.76, 3.26]; N=5: 4 [3.7, 4.32]"
    assert run({**spec, "paper": 4.5}).verdict == FAILS  # outside N=3's interval, by more than its digits
    assert run({**spec, "paper": 4.5, "direction": {"above": 1.0}}).verdict == DIRECTION
    assert run({**spec, "paper": 3.26}, ns=[3]).verdict == HOLDS  # 3.255-3.265 meets 2.76-3.26


def test_a_value_with_the_papers_spread_is_judged_by_welchs_test_and_one_seed_decides_nothing():
    spec = {"kind": "value", "quantity": RATIO, "paper": 3.0, "paper_sd": 0.1, "paper_seeds": 3}
    found = run(spec, ns=[3])
    assert found.verdict == HOLDS and found.detail[3]["p"] == pytest.approx(1.0)
    assert run({**spec, "paper": 4.0}, ns=[3]).verdict == FAILS
    one = metrics(onestep("dense", 3, 0, 0.3), onestep("sparse", 3, 0, 0.1))
    assert run({"kind": "value", "quantity": RATIO, "paper": 3.0}, one, [3]).verdict == INCONCLUSIVE


def test_a_claims_own_seeds_give_its_value_every_seed_its_spread():
    spec = {"kind": "value", "quantity": mean_of("dense"), "paper": 0.29}
    on_zero = run(spec, ns=[3], seeds=[0])
    assert on_zero.detail[3]["ours"] == pytest.approx(0.29) and run(spec, ns=[3]).detail[3]["ours"] == pytest.approx(
        0.3
    )
    # one seed's value wanders by a seed's std (0.01), not the mean's: 0.29 ± 4.30 * 0.01
    assert on_zero.ours == "0.29 [0.247, 0.333]"


def test_a_range_and_a_ratio_hold_in_direction_only_when_the_interval_is_wholly_on_the_claimed_side():
    found = run({"kind": "range", "quantity": RATIO, "bounds": [2.5, 4.6], "suffix": "×"})
    assert found.verdict == HOLDS and found.ours == "N=3: 3 [2.76, 3.26]×; N=5: 4 [3.7, 4.32]×"
    assert run({"kind": "range", "quantity": RATIO, "bounds": [4.5, 6], "direction": {"above": 1}}).verdict == DIRECTION
    assert run({"kind": "range", "quantity": RATIO, "bounds": [4.5, 6]}).verdict == FAILS
    spec = {"kind": "ratio", "num": mean_of("dense"), "den": mean_of("sparse")}
    assert run({**spec, "bounds": [2.9, 4.1]}).verdict == HOLDS
    assert run({**spec, "bounds": [5, 6]}).verdict == DIRECTION
    assert run({**spec, "bounds": [0.1, 0.5]}).verdict == FAILS  # a factor below 1 claimed


def test_a_ratio_over_an_exact_zero_is_infinite_and_has_no_interval():
    m = metrics(
        *(onestep("dense", 3, s, 0.2) for s in range(2)),
        *(record("onestep", "sparse", 3, s, l2={"overall": 0.0}) for s in range(2)),
    )
    found = run({"kind": "ratio", "num": mean_of("dense"), "den": mean_of("sparse"), "bounds": [100, 1000]}, m, [3])
    assert found.verdict == INCONCLUSIVE and found.ours == "inf×"


def test_close_compares_our_difference_with_the_papers_and_constant_is_exact():
    same = {"kind": "close", "a": mean_of("sparse"), "b": mean_of("sparse", "l2.changed"), "paper": [0.1, 0.1]}
    assert run(same).verdict == HOLDS
    apart = {"kind": "close", "a": mean_of("sparse"), "b": mean_of("dense"), "paper": [0.1, 0.1]}
    assert run(apart).verdict == FAILS
    assert run({**apart, "paper": {3: [0.1, 0.3], 5: [0.08, 0.32]}}).verdict == HOLDS
    assert run({"kind": "constant", "quantity": mean_of("sparse")}).verdict == FAILS
    flat = metrics(*(onestep("sparse", n, 0, 0.1) for n in (3, 5)))
    assert run({"kind": "constant", "quantity": mean_of("sparse")}, flat).verdict == HOLDS
    with pytest.raises(PipelineError, match="two object counts"):  # one N says nothing of growth with N
        run({"kind": "constant", "quantity": mean_of("sparse")}, ns=[3])


def test_an_ordering_is_a_one_sided_test_over_seeds():
    sparse, dense = ({"of": "values", "model": m, "field": "l2.overall"} for m in ("sparse", "dense"))
    found = run({"kind": "ordering", "lower": sparse, "higher": dense, "every": "seed"})
    assert found.verdict == HOLDS and "below at 3 of 3 seeds" in found.ours
    assert run({"kind": "ordering", "lower": dense, "higher": sparse}).verdict == FAILS  # the opposite, significant
    # one seed of dense below sparse: gaps -0.05, 0.2, 0.2 (t = 1.4, 2 df): the data cannot decide
    m = metrics(
        *(onestep("sparse", 3, s, 0.1) for s in range(3)),
        *(onestep("dense", 3, s, l2) for s, l2 in enumerate((0.05, 0.3, 0.3))),
    )
    assert run({"kind": "ordering", "lower": sparse, "higher": dense}, m, ns=[3]).verdict == INCONCLUSIVE
    # at five seeds the mean gap is significant though one seed is reversed
    m = metrics(
        *(onestep("sparse", 3, s, 0.1) for s in range(5)),
        *(onestep("dense", 3, s, l2) for s, l2 in enumerate((0.09, 0.4, 0.4, 0.4, 0.4))),
    )
    found = run({"kind": "ordering", "lower": sparse, "higher": dense, "every": "seed"}, m, ns=[3])
    assert found.verdict == DIRECTION and "below at 4 of 5 seeds" in found.ours


def test_a_sweeps_trend_from_first_to_last_point_or_at_every_step():
    lams = {0.0: (0.94, 0.81), 0.2: (0.95, 0.78), 0.5: (0.945, 0.74), 1.0: (0.97, 0.71)}  # precision, recall
    m = metrics(
        *(
            onestep(
                f"sparse_ls{lam:g}",
                3,
                s,
                0.1,
                model_config={"lambda_s": lam},
                detection={"f1": 0.8, "precision": p + 0.001 * s, "recall": r - 0.002 * s},
            )
            for lam, (p, r) in lams.items()
            for s in range(3)
        )
    )
    rising = {
        "kind": "monotone",
        "sweep": {"of": "ablation", "field": "detection.precision"},
        "direction": "increasing",
    }
    sweep = {"ablation": {f"sparse_ls{lam:g}": lam for lam in lams}}  # the config's sweep, as the rule passes it
    assert run(rising, m, [3], sweep).verdict == HOLDS  # 0.941 -> 0.971 at every seed
    assert run({**rising, "every": "step"}, m, [3], sweep).verdict == FAILS  # 0.95 -> 0.945 goes back
    assert run({**rising, "direction": "decreasing"}, m, [3], sweep).verdict == FAILS
    assert run({**rising, "direction": "flat"}, m, [3], sweep).verdict == FAILS
    recall = {**rising, "sweep": {"of": "ablation", "field": "detection.recall"}, "direction": "decreasing"}
    assert run(recall, m, [3], sweep).verdict == HOLDS
    with pytest.raises(PipelineError, match="no onestep metrics of a model of the sparsity sweep"):
        run(rising, m, [3])  # no sweep configured: no model is of it (the claim is "not run")


def test_a_success_rate_is_compared_with_the_papers_count_and_a_single_run_over_its_episodes():
    m = metrics(
        planning("random", 0, 3),
        *(planning("dense_planning", s, 0) for s in range(3)),
        {
            **planning("oracle", 0, 20),
            "steps_success": 11.0,
            "per_episode": {"success": [True] * 20, "steps": [10, 12] * 10},
        },
    )
    rate = {"kind": "value", "quantity": mean_of("random", "success", "planning"), "paper": 0.15, "episodes": 20}
    found = run(rate, m, [3])
    assert found.verdict == HOLDS and found.ours.startswith("3/20 [0.0321, 0.379] vs 3/20, p = 1")
    dense = {**rate, "quantity": mean_of("dense_planning", "success", "planning")}
    assert run(dense, m, [3]).verdict == FAILS  # 0/60 against 3/20: Fisher p = 0.013
    strongest = {
        **dense,
        "quantity": {"of": "seed_max", "model": "dense_planning", "field": "success", "kind": "planning"},
    }
    assert run({**strongest, "paper": "0.00"}, m, [3]).ours == "0/20 [0, 0.168] vs 0/20, p = 1"
    steps = {"kind": "value", "quantity": mean_of("oracle", "steps_success", "planning"), "paper": 11}
    found = run(steps, m, [3])  # 11 ± 2.09 * 1.03 / sqrt 20 over its episodes
    assert found.verdict == HOLDS and found.ours == "11 [10.5, 11.5] over episodes"


def test_a_claim_of_several_parts_takes_the_worst_and_an_unchecked_claim_says_why():
    parts = {
        "kind": "all",
        "checks": [
            {"kind": "range", "quantity": RATIO, "bounds": [2.5, 4.6]},
            {"kind": "range", "quantity": RATIO, "bounds": [4.5, 6]},
        ],
    }
    assert run(parts).verdict == FAILS
    found = run({"kind": "none", "why": "the paper never defines it"})
    assert found.verdict == NOT_RUN and found.detail["why"] == "the paper never defines it"


def test_significance_fisher_binomial_welch_paired():
    m = metrics(
        *(planning("sparse_contact", s, w) for s, w in enumerate((5, 3, 6))),
        planning("random", 0, 3),
        *(planning("dense_planning", s, 0) for s in range(3)),
    )
    episodes = {
        m: {"of": "episodes", "model": m, "field": "success"} for m in ("sparse_contact", "random", "dense_planning")
    }
    not_better = {
        "kind": "significance",
        "test": "fisher",
        "expect": "not significant",
        "a": episodes["sparse_contact"],
        "b": episodes["random"],
    }
    found = run(not_better, m, [3])
    assert found.verdict == HOLDS and found.ours.startswith("14/60 vs 3/20, p = ")  # one-sided p about 0.4
    assert found.detail[3]["p"] > 0.05
    separated = {**not_better, "expect": "significant", "b": episodes["dense_planning"]}
    assert run(separated, m, [3]).verdict == HOLDS  # 14/60 vs 0/60
    assert run({**separated, "b": episodes["random"]}, m, [3]).verdict == INCONCLUSIVE  # right way, not significant
    assert run({**not_better, "b": episodes["dense_planning"]}, m, [3]).verdict == FAILS
    binomial = {
        "kind": "significance",
        "test": "binomial",
        "expect": "significant",
        "alternative": "less",
        "a": {"of": "episodes", "model": "dense_planning", "field": "success"},
        "rate": 0.15,
    }
    assert run(binomial, m, [3]).detail[3]["p"] == pytest.approx(0.85**60)
    sparse, dense = ({"of": "values", "model": k, "field": "l2.overall"} for k in ("sparse", "dense"))
    welch = {
        "kind": "significance",
        "test": "welch",
        "expect": "significant",
        "alternative": "less",
        "a": sparse,
        "b": dense,
    }
    assert run(welch, ns=[3]).verdict == HOLDS
    assert run({**welch, "test": "paired"}, ns=[3]).verdict == HOLDS


def test_a_claim_whose_metrics_are_absent_is_not_run_never_an_error_nor_holds():
    claim = {
        "id": "C1",
        "section": "s",
        "claim": "c",
        "paper": "p",
        "check": {"kind": "ordering", "lower": mean_of("sparse"), "higher": mean_of("oc_res")},
    }
    found = claims.judge(TWO, claim, {"objects": [3, 5]})
    assert found.verdict == NOT_RUN and found.ours == "--" and "oc_res" in found.detail["why"]
    at_eight = {
        **claim,
        "check": {"kind": "ordering", "lower": mean_of("sparse"), "higher": mean_of("dense")},
        "at": [8],
    }
    assert claims.judge(TWO, at_eight, {}).verdict == NOT_RUN
    assert claims.judge(TWO, {**at_eight, "at": "planning"}, {}).verdict == NOT_RUN  # no planning records at all


@pytest.mark.parametrize(
    "change, message",
    [
        ({"check": {"kind": "rank"}}, "check's kind is one of"),
        (
            {"check": {"kind": "value", "quantity": {"of": "mean", "model": "x"}, "paper": 1}},
            "'field' is a required property",
        ),
        (
            {"check": {"kind": "range", "quantity": {"of": "median", "model": "x", "field": "f"}, "bounds": [0, 1]}},
            "needs 'of'",
        ),
        (
            {"check": {"kind": "ordering", "lower": {"of": "mean", "model": "a", "field": "f"}}},
            "'higher' is a required property",
        ),
        ({"tags": ["wrong"]}, "unknown tag"),
        (
            {"check": {"kind": "value", "quantity": mean_of("sparse"), "paper": 1, "tolerance": 0.1}},
            "'tolerance' was unexpected",
        ),
        ({"check": {"kind": "close", "a": mean_of("a"), "b": mean_of("b"), "paper": 0.1}}, "the paper's two numbers"),
        ({"cause": "its error is 3 times no-op's"}, "types a number"),
        ({"extra": 1}, "needs keys"),
        ({"cause": "the variant sparse_all"}, "escape _"),
        ({"requires": [{"claim": "C7"}]}, "a requirement is"),
        ({"requires": [{"order": ["\\A", "==", "\\B"]}]}, "a requirement is"),
        ({"requires": [{"claim": "C99", "verdict": "holds"}]}, "requires C99, which the ledger lacks"),
    ],
)
def test_a_malformed_claim_fails_naming_the_ledger_and_the_claim(tmp_path, change, message):
    claim = {
        "id": "C7",
        "section": "s",
        "claim": "c",
        "paper": "p",
        "check": {"kind": "value", "quantity": mean_of("sparse"), "paper": 1},
        **change,
    }
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump([claim]))
    with pytest.raises(ArtifactError, match=message) as err:
        claims.read_ledger(str(path))
    assert str(path) in str(err.value) and "C7" in str(err.value)


def test_the_ledger_is_well_formed_and_its_causes_type_no_number():
    ledger = claims.read_ledger(str(LEDGER))  # validates every check and cause
    assert len(ledger) >= 50
    ids = [c["id"] for c in ledger]
    assert len(set(ids)) == len(ids) and all(re.fullmatch(r"C\d\d", i) for i in ids)
    assert "C28" not in ids  # retired (see the ledger's header): an id is never given to another claim
    tags = {t for c in ledger for t in c.get("tags", [])}
    assert {"qualified", "retracted", "no table"} <= tags
    sections = {c["section"].split(" (")[0] for c in ledger}
    for part in ("Abstract", "Sec. I", "Sec. V", "Sec. VI", "Sec. VII", "Sec. VIII", "Sec. IX", "App. D"):
        assert part in sections


def test_causes_state_numbers_through_macros_computed_from_the_same_files():
    m = metrics(*(onestep("sparse", 3, s, 0.1 + 0.01 * s) for s in range(3)))
    causes = claims.Causes(m, {"seeds": [0, 1, 2], "objects": [3]})
    assert (
        causes.text("its error is \\SparseLtwoNThree, \\emph{not} \\DenseLtwoNThree")
        == "its error is 0.110, \\emph{not} --"
    )  # skipped by numbers.tex: no dense records
    assert causes.text("at five objects \\SparseLtwoNFive") == "at five objects --"  # not a count studied here
    with pytest.raises(ArtifactError, match="NoSuchMacro"):  # a typo in the ledger
        causes.text("\\NoSuchMacro")


def write_metrics(folder: Path) -> list[str]:
    data = [
        *(onestep("sparse", n, s, l2) for n, l2 in ((3, 0.1), (5, 0.08)) for s in range(3)),
        *(onestep("dense", n, s, l2 + 0.01 * (s - 1)) for n, l2 in ((3, 0.3), (5, 0.32)) for s in range(3)),
    ]
    paths = []
    for d in data:
        path = folder / f"{d['model']}_N{d['n']}_seed{d['seed']}.json"
        path.write_text(json.dumps(d))
        paths.append(str(path))
    return paths


VERB_LEDGER = [
    {
        "id": "C01",
        "section": "Abstract",
        "claim": "Sparse beats dense 2.5-4.6x & more.",
        "paper": "2.5--4.6×",
        "check": {
            "kind": "range",
            "quantity": {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"},
            "bounds": [2.5, 4.6],
        },
    },
    {
        "id": "C02",
        "section": "Abstract",
        "claim": "Sparse matches dense.",
        "paper": "equal",
        "cause": "sparse's error is \\SparseLtwoNThree at N three",
        "check": {"kind": "close", "a": mean_of("sparse"), "b": mean_of("dense"), "paper": [0.1, 0.1]},
    },
    {
        "id": "C03",
        "section": "Sec. VI",
        "claim": "oc-res is worse.",
        "paper": "x",
        "tags": ["qualified"],
        "check": {"kind": "ordering", "lower": mean_of("sparse"), "higher": mean_of("oc_res")},
    },
]


@pytest.fixture(scope="module")
def judged(tmp_path_factory) -> tuple[Path, str]:
    """A folder where the claims verb judged VERB_LEDGER on hand-made metric files, and what it printed."""
    root = tmp_path_factory.mktemp("claims_verb")
    (root / "claims.yaml").write_text(yaml.safe_dump(VERB_LEDGER))
    (root / "tables").mkdir()
    (root / "results").mkdir()
    paths = write_metrics(root)
    cfg = json.dumps({"seeds": [0, 1, 2], "objects": [3, 5]})
    done = swm_cli(
        root,
        *("claims", "--ledger", "claims.yaml", "--paper", PAPER, "--json", "results/claims.json"),
        *("--out", "tables/claims.tex", "--config", cfg, *paths),
    )
    return root, done.stdout


def test_the_verb_writes_every_verdict_its_cause_and_how_it_reads_on_the_paper(judged):
    root, printed = judged
    assert "3 claims (1 holds, 0 holds in direction only, 0 inconclusive, 1 does not hold, 1 not run)" in printed
    document = json.loads((root / "results/claims.json").read_text())
    assert document["counts"] == {HOLDS: 1, DIRECTION: 0, INCONCLUSIVE: 0, FAILS: 1, NOT_RUN: 1}
    assert document["claims"][0]["on_paper"]["reading"] == "holds"  # Table I: 2.55, 3.16, 4.63
    assert [c["verdict"] for c in document["claims"]] == [HOLDS, FAILS, NOT_RUN]
    assert document["claims"][1]["cause"] == "sparse's error is 0.100 at N three"
    assert "oc_res" in document["claims"][2]["detail"]["why"]
    assert document["provenance"]["verb"] == "claims"


def test_the_claims_table_is_a_longtable_latex_compiles(judged):
    root, _ = judged
    tex = (root / "tables/claims.tex").read_text()
    assert "\\begin{longtable}" in tex and "C01 & Sparse beats dense 2.5-4.6x \\& more." in tex
    (root / "doc.tex").write_text(
        "\\documentclass{article}\\usepackage{booktabs,longtable,array,amssymb}"
        "\\begin{document}\\input{tables/claims.tex}\\end{document}\n"
    )
    latex = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "doc.tex"], cwd=root, capture_output=True, text=True
    )  # install.sh installs TeX Live
    assert latex.returncode == 0, latex.stdout[-2000:]


def test_the_audit_recomputes_a_verdict_from_its_lineage(judged):
    root, _ = judged
    audit = swm_cli(root, "audit", "tables/claims.tex", "--row", "C01", "--col", "ours", "--recompute", check=False)
    # hand-made metric files carry no provenance (the audit says so); the verdict's own chain is whole
    stale = [line for line in audit.stdout.splitlines() if line.strip().startswith("STALE")]
    assert stale and all(line.endswith("carries no swm provenance") for line in stale), audit.stdout
    assert "recomputed 'N=3: 3 [2.76, 3.26]; N=5: 4 [3.7, 4.32]': matches" in audit.stdout
    assert "dense_N3_seed0.json (seed 0): l2.overall=0.29" in audit.stdout


def test_every_symbol_of_the_ledger_has_a_latex_spelling():
    text = LEDGER.read_text()
    assert {c for c in text if ord(c) > 127} <= set(claims.SYMBOLS)
    assert claims.plain_tex("recall ≈ 1 → 0.2, 3× & $x$") == "recall $\\approx$ 1 $\\to$ 0.2, 3$\\times$ \\& $x$"


def test_a_cause_whose_requirement_no_longer_holds_stops_the_verb_naming_the_claim(tmp_path):
    paths = write_metrics(tmp_path)
    ratio = {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"}
    shown = {  # fails, so its cause is shown and its requirements checked
        "id": "C1",
        "section": "s",
        "claim": "dense is 10x sparse",
        "paper": "10x",
        "check": {"kind": "range", "quantity": ratio, "bounds": [9.0, 11.0]},
        "cause": "dense is only \\SparseDenseLtwoRatioNThree times sparse",
    }
    other = {
        "id": "C2",
        "section": "s",
        "claim": "dense is 2-5x sparse",
        "paper": "2--5x",
        "check": {"kind": "range", "quantity": ratio, "bounds": [2.0, 5.0]},
    }
    cfg = {"seeds": [0, 1, 2], "objects": [3, 5]}

    def judged(requires, bounds=(2.0, 5.0), unmet="fail"):
        ledger = tmp_path / "claims.yaml"
        second = {**other, "check": {**other["check"], "bounds": list(bounds)}}
        ledger.write_text(yaml.safe_dump([{**shown, "requires": requires}, second]))
        args = {"ledger": str(ledger), "paper": str(PAPER), "metrics": paths}
        document = claims.rendered(args, {**cfg, "unmet_requirement": unmet}, lambda: {"verb": "claims"})[2]
        return {r["id"]: (r["verdict"], r["cause"]) for r in document["claims"]}

    found = judged([{"claim": "C2", "verdict": "holds"}])
    assert (
        found["C1"] == ("does not hold", "dense is only 3.0\\ensuremath{\\times} times sparse")
        and found["C2"][0] == "holds"
    )
    with pytest.raises(ArtifactError) as err:
        judged([{"claim": "C2", "verdict": "holds"}], bounds=(6.0, 7.0))
    assert str(err.value).endswith(
        "claims.yaml: claim C1's cause requires C2 holds, but it does not hold; state the cause anew or drop the requirement"
    )
    assert judged([{"order": ["\\SparseLtwoNThree", "<", "\\DenseLtwoNThree"]}])["C1"][0] == "does not hold"
    order = [{"order": ["\\SparseLtwoNThree", ">", "\\DenseLtwoNThree"]}]
    with pytest.raises(
        ArtifactError, match=r"requires \\SparseLtwoNThree > \\DenseLtwoNThree, but they are 0.1 and 0.3"
    ):
        judged(order)
    assert judged(order, unmet="withhold")["C1"] == (
        "does not hold",
        "withheld: it requires SparseLtwoNThree $>$ DenseLtwoNThree, but they are 0.1 and 0.3",
    )


def test_the_stratified_test_is_fishers_on_one_layout_and_takes_no_evidence_from_a_layout_all_solve():
    from scipy import stats

    a, b = {1000: [1.0, 1.0, 0.0, 1.0]}, {1000: [0.0, 0.0]}
    fisher = stats.fisher_exact([[3, 1], [0, 2]], alternative="greater").pvalue
    assert checks.within_layouts(a, b, "greater") == pytest.approx(fisher)
    solved = {**a, 1001: [1.0] * 4}, {**b, 1001: [1.0] * 2}
    assert checks.within_layouts(*solved, "greater") == pytest.approx(fisher)  # pooled, Fisher would see 7/8 vs 2/4
    assert stats.fisher_exact([[7, 1], [2, 2]], alternative="greater").pvalue != pytest.approx(fisher)
    assert checks.within_layouts(a, b, "less") == pytest.approx(1.0)
    with pytest.raises(PipelineError, match="same layouts"):
        checks.within_layouts(a, {2000: [1.0]}, "greater")


def test_planning_significance_within_layouts_per_training_seed():
    def played(model, seed, wins):
        found = planning(model, seed, 0, episodes=4)
        found["layout_seeds"] = [1000, 1001, 1002, 1003]
        found["per_episode"]["success"] = wins
        return found

    m = metrics(
        *(played("sparse", s, w) for s, w in ((0, [True, True, False, False]), (1, [True, False, True, False]))),
        played("random", 0, [False] * 4),
    )
    spec = {
        "kind": "significance",
        "test": "stratified",
        "expect": "significant",
        "a": {"of": "episodes", "model": "sparse", "field": "success"},
        "b": {"of": "episodes", "model": "random", "field": "success"},
    }
    outcome = run(spec, m, ns=(3,))
    assert outcome.ours == "4/8 vs 0/4, p = 0.148 within layouts (per seed 0.25, 0.25)"  # 4/27: layouts 1000-1002
    assert set(outcome.detail["3 per seed"]) == {0, 1}


def test_every_claim_reads_the_papers_own_numbers_as_the_paper_does():
    """The ledger's test: each check, run on the paper's own tables (taken as printed), holds
    there, unless the paper prints nothing behind the claim (no table) or the ledger names the
    cell of the paper that contradicts its text (disagrees), and such a tag is never stale."""
    from swm.config import ablation_names
    from swm.reproduction.compare import read_paper

    cfg = {"ablation": ablation_names(yaml.safe_load((ROOT / "config.yaml").read_text()))}
    paper = read_paper(str(PAPER))
    ledger = claims.read_ledger(str(LEDGER))
    readings = {c["id"]: claims.on_paper(paper, c, cfg) for c in ledger}
    misread = {
        i: (r["reading"], r["ours"]) for i, r in readings.items() if r["reading"] not in claims.ON_PAPER.values()
    }
    assert not misread, misread
    stale = [c["id"] for c in ledger if ("disagrees" in c) != (readings[c["id"]]["reading"] == claims.ON_PAPER["self"])]
    assert not stale, f"claims tagged disagrees that hold on the paper's numbers: {stale}"
    assert readings["C27"]["verdict"] == FAILS  # Table II's N=5 gate step, 0.171 / 0.104 = 1.64
    # the gap-share reading of featurisation's 35-47 % fails on the paper's own ladder (51, 58, 61 %)
    gap = {
        **next(c for c in ledger if c["id"] == "C25"),
        "check": {
            "kind": "range",
            "quantity": {"of": "gap_share", "upper": "dense", "lower": "oc_abs"},
            "bounds": [35, 47],
        },
    }
    found = claims.on_paper(paper, gap, cfg)
    assert found["reading"] == "misread: does not hold" and found["ours"] == "N=3: 51; N=5: 57.9; N=8: 61.2"


def test_a_condition_that_runs_once_is_not_read_again_at_every_training_seed():
    from scipy import stats

    m = metrics(planning("random", 0, 3), *(planning("sparse_contact", s, w) for s, w in enumerate((5, 3, 6))))
    gaps = [0.25 - 0.15, 0.0, 0.3 - 0.15]  # each training seed against the one random run
    spec = {
        "kind": "ordering",
        "lower": mean_of("random", "success", "planning"),
        "higher": mean_of("sparse_contact", "success", "planning"),
    }
    t = sum(gaps) / 3 / (float(np.std(gaps, ddof=1)) / 3**0.5)
    assert run(spec, m, [3]).detail[3]["p"] == pytest.approx(stats.t.sf(t, 2))
    alone = run({"kind": "value", "quantity": mean_of("random", "success", "planning"), "paper": 0.15}, m, [3])
    assert alone.verdict == HOLDS and alone.ours.endswith("over episodes")  # its 20 episodes, not 3 copies of one value
