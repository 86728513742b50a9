"""The claims ledger: each check kind on hand-made metrics, with a case for every verdict it
can give; absent metrics make a claim "not run"; the ledger's own entries are well formed;
the verb writes the table, the JSON and a lineage the audit can recompute."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest
import yaml

from conftest import MACROS_FILE, swm_cli
from swm.errors import ArtifactError, PipelineError
from fixtures.records import mean_of, metrics, onestep, planning, record, success_significance
from swm.reproduction import checks, claims, counterfactual
from swm.reproduction.causes import Causes
from swm.reproduction.judging import ON_PAPER, PaperNumbers, can_fail, judge, on_paper
from swm.reproduction.ledger import SYMBOLS, plain_tex, read_ledger
from swm.results.verdicts import DIRECTION, NOT_REPRODUCED, NOT_RUN, REPRODUCED, UNDECIDED
from swm.results.load import Metrics

ROOT = Path(__file__).resolve().parent.parent
LEDGER = ROOT / "workflow" / "reference" / "claims.yaml"
PAPER = ROOT / "workflow" / "reference" / "paper.yaml"


# a sparse and a dense model at N=3 and N=5, three seeds each: dense/sparse L2 = 3 and 4
TWO = metrics(
    *(onestep("sparse", n, s, l2) for n, l2 in ((3, 0.1), (5, 0.08)) for s in range(3)),
    *(onestep("dense", n, s, l2 + 0.01 * (s - 1)) for n, l2 in ((3, 0.3), (5, 0.32)) for s in range(3)),
)


def run(spec: dict, m: Metrics = TWO, ns=(3, 5), cfg=None) -> checks.Outcome:
    checks.validate(spec, "test")
    return checks.run_on(checks.Evidence(m), spec, list(ns), cfg or {})


RATIO = {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"}


def test_a_printed_number_stands_for_what_it_rounds_from():
    assert checks.printed(0.23) == pytest.approx((0.225, 0.235))
    assert checks.printed("1.00") == pytest.approx((0.995, 1.005))  # a string keeps the trailing zeros
    assert checks.printed(6916) == pytest.approx((6915.5, 6916.5))


def test_a_claim_whose_metrics_are_absent_is_not_run_never_an_error_nor_holds():
    claim = {
        "id": "C1",
        "section": "s",
        "claim": "c",
        "paper": "p",
        "check": {"kind": "ordering", "lower": mean_of("sparse"), "higher": mean_of("oc_res")},
    }
    found = judge(TWO, claim, {"objects": [3, 5]})
    assert found.verdict == NOT_RUN and found.ours == "--" and "oc_res" in found.detail["why"]
    at_eight = {
        **claim,
        "check": {"kind": "ordering", "lower": mean_of("sparse"), "higher": mean_of("dense")},
        "at": [8],
    }
    assert judge(TWO, at_eight, {}).verdict == NOT_RUN
    assert judge(TWO, {**at_eight, "at": "planning"}, {}).verdict == NOT_RUN  # no planning records at all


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
        ({"requires": [{"claim": "C99", "verdict": "reproduced"}]}, "requires C99, which the ledger lacks"),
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
        read_ledger(str(path))
    assert str(path) in str(err.value) and "C7" in str(err.value)


def test_the_ledger_is_well_formed_and_its_causes_type_no_number():
    ledger = read_ledger(str(LEDGER))  # validates every check and cause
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
    causes = Causes(m, {"seeds": [0, 1, 2], "objects": [3]}, MACROS_FILE)
    assert (
        causes.text("its error is \\SparseLtwoNThree, \\emph{not} \\DenseLtwoNThree")
        == "its error is 0.110, \\emph{not} --"
    )  # skipped by numbers.tex: no dense records
    assert causes.text("at five objects \\SparseLtwoNFive") == "at five objects --"  # not a count studied here
    with pytest.raises(ArtifactError, match="NoSuchMacro"):  # a typo in the ledger
        causes.text("\\NoSuchMacro")


def test_a_cause_quotes_every_seed_of_the_build_as_its_verdict_does():
    """A claim of the paper's seed-0 protocol is judged on the mean over every seed (the
    paper's noise at one seed), so its cause quotes that mean, not seed 0's value."""
    quiet = ({"pred_xy_mean": 0.1 + 0.02 * s} for s in range(3))
    motion = (record("nocontact", "dense_round1", 3, s, no_contact=q) for s, q in enumerate(quiet))
    m = metrics(*motion, *(onestep("sparse", 3, s, 0.1) for s in range(3)))
    causes = Causes(m, {"seeds": [0], "objects": [3]}, MACROS_FILE)
    assert causes.text("\\DenseRoundOneNoContactStepNThree m") == "0.120 m"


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
        *(
            "claims",
            "--ledger",
            "claims.yaml",
            "--paper",
            PAPER,
            "--macros",
            MACROS_FILE,
            "--json",
            "results/claims.json",
        ),
        *("--out", "tables/claims.tex", "--config", cfg, *paths),
    )
    return root, done.stdout


def test_the_verb_writes_every_verdict_its_cause_and_how_it_reads_on_the_paper(judged):
    root, printed = judged
    assert (
        "3 claims (0 reproduced, 0 reproduced in direction only, 1 undecided, 1 not reproduced, 1 not run)" in printed
    )
    document = json.loads((root / "results/claims.json").read_text())
    assert document["counts"] == {REPRODUCED: 0, DIRECTION: 0, UNDECIDED: 1, NOT_REPRODUCED: 1, NOT_RUN: 1}
    first = document["claims"][0]
    assert first["on_paper"]["reading"] == "reproduced"  # Table I: 2.55, 3.16, 4.63 within 2.5-4.6
    # ours at N=3, 3.0, against the table's 2.55 at that N: the paper's noise leaves it open at any seed count
    assert first["ours"].startswith("N=3: 3 [2.77, 3.25] against 2.55 (2.04--3.19)")
    assert first["decide"] == "limited by the paper's precision"
    assert first["margins"] == {"10 %": NOT_REPRODUCED, "30 %": REPRODUCED}
    assert first["counterfactual"] == NOT_REPRODUCED  # 3.0 against a moved range of 9.2-18.4
    assert [c["verdict"] for c in document["claims"]] == [UNDECIDED, NOT_REPRODUCED, NOT_RUN]
    assert document["correction"]["decisive"] == 1 and document["correction"]["expected_false"] == 0.05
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
    assert "recomputed 'N=3: 3 [2.77, 3.25] against 2.55 (2.04--3.19); N=5: 4 [3.71, 4.31]" in audit.stdout
    assert "': matches" in audit.stdout
    assert "dense_N3_seed0.json (seed 0): l2.overall=0.29" in audit.stdout


def test_every_symbol_of_the_ledger_has_a_latex_spelling():
    text = LEDGER.read_text()
    assert {c for c in text if ord(c) > 127} <= set(SYMBOLS)
    assert plain_tex("recall ≈ 1 → 0.2, 3× & $x$") == "recall $\\approx$ 1 $\\to$ 0.2, 3$\\times$ \\& $x$"


def test_a_cause_whose_requirement_no_longer_holds_stops_the_verb_naming_the_claim(tmp_path):
    paths = write_metrics(tmp_path)
    ratio = {"of": "ratio", "num": "dense", "den": "sparse", "field": "l2.overall"}
    shown = {  # fails, so its cause is shown and its requirements checked
        "id": "C1",
        "section": "s",
        "claim": "dense is 10x sparse",
        "paper": "10x",
        "check": {"kind": "value", "quantity": ratio, "paper": 10},
        "cause": "dense is only \\SparseDenseLtwoRatioNThree times sparse",
    }
    other = {
        "id": "C2",
        "section": "s",
        "claim": "dense is 2-5x sparse",
        "paper": "2--5x",
        "check": {"kind": "value", "quantity": ratio, "paper": {3: 3.0, 5: 4.0}},
    }
    cfg = {"seeds": [0, 1, 2], "objects": [3, 5]}

    def judged(requires, paper=(3.0, 4.0), unmet="fail"):
        ledger = tmp_path / "claims.yaml"
        second = {**other, "check": {**other["check"], "paper": dict(zip((3, 5), paper))}}
        ledger.write_text(yaml.safe_dump([{**shown, "requires": requires}, second]))
        args = {"ledger": str(ledger), "paper": str(PAPER), "macros": MACROS_FILE, "metrics": paths}
        document = claims.rendered(args, {**cfg, "unmet_requirement": unmet}, lambda: {"verb": "claims"})[2]
        return {r["id"]: (r["verdict"], r["cause"]) for r in document["claims"]}

    found = judged([{"claim": "C2", "verdict": "reproduced"}])
    assert (
        found["C1"] == (NOT_REPRODUCED, "dense is only 3.0\\ensuremath{\\times} times sparse")
        and found["C2"][0] == REPRODUCED
    )
    with pytest.raises(ArtifactError) as err:
        judged([{"claim": "C2", "verdict": "reproduced"}], paper=(6.5, 6.5))
    assert str(err.value).endswith(
        "claims.yaml: claim C1's cause requires C2 reproduced, but it is not reproduced; state the cause anew or drop "
        "the requirement"
    )
    assert judged([{"order": ["\\SparseLtwoNThree", "<", "\\DenseLtwoNThree"]}])["C1"][0] == NOT_REPRODUCED
    order = [{"order": ["\\SparseLtwoNThree", ">", "\\DenseLtwoNThree"]}]
    with pytest.raises(
        ArtifactError, match=r"requires \\SparseLtwoNThree > \\DenseLtwoNThree, but they are 0.1 and 0.3"
    ):
        judged(order)
    assert judged(order, unmet="withhold")["C1"] == (
        NOT_REPRODUCED,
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
    spec = success_significance("sparse", "random")
    outcome = run(spec, m, ns=(3,))
    assert outcome.ours == "4/8 vs 0/4, p = 0.15 within layouts (per seed 0.25, 0.25)"  # 4/27: layouts 1000-1002
    assert set(outcome.detail[3]["per seed"]) == {0, 1}


def test_every_claim_reads_the_papers_own_numbers_as_the_paper_does():
    """The ledger's test: each check, run on the paper's own tables (taken as printed), holds
    there, unless the paper prints nothing behind the claim (no table) or the ledger names the
    cell of the paper that contradicts its text (disagrees), and such a tag is never stale."""
    from swm.config import ablation_names
    from swm.reproduction.compare import read_paper

    cfg = {"ablation": ablation_names(yaml.safe_load((ROOT / "config.yaml").read_text()))}
    paper = read_paper(str(PAPER))
    ledger = read_ledger(str(LEDGER))
    readings = {c["id"]: on_paper(paper, c, cfg) for c in ledger}
    misread = {i: (r["reading"], r["ours"]) for i, r in readings.items() if r["reading"] not in ON_PAPER.values()}
    assert not misread, misread
    stale = [c["id"] for c in ledger if ("disagrees" in c) != (readings[c["id"]]["reading"] == ON_PAPER["self"])]
    assert not stale, f"claims tagged disagrees that hold on the paper's numbers: {stale}"
    assert readings["C27"]["verdict"] == NOT_REPRODUCED  # Table II's N=5 gate step, 0.171 / 0.104 = 1.64
    # the gap-share reading of featurisation's 35-47 % fails on the paper's own ladder (51, 58, 61 %)
    gap = {
        **next(c for c in ledger if c["id"] == "C25"),
        "check": {
            "kind": "range",
            "quantity": {"of": "gap_share", "upper": "dense", "lower": "oc_abs"},
            "bounds": [35, 47],
        },
    }
    found = on_paper(paper, gap, cfg)
    assert found["reading"] == "misread: not reproduced" and found["ours"].startswith(
        "N=3: 51 against 51 (34.5--47.5); N=5: 57.9"
    )


def test_a_condition_that_runs_once_is_not_read_again_at_every_training_seed():
    m = metrics(planning("scripted", 0, 3), *(planning("sparse_contact", s, w) for s, w in enumerate((5, 3, 6))))
    lower, higher = (checks.parse(mean_of(k, "success", "planning"), "test") for k in ("scripted", "sparse_contact"))
    gap = lambda m, n: higher(m, n) - lower(m, n)  # noqa: E731
    value, per_seed = checks.per_seed(checks.Evidence(m), gap, 3)
    # each training seed against the one scripted run, never three copies of it
    assert per_seed == pytest.approx([0.25 - 0.15, 0.0, 0.3 - 0.15]) and value == pytest.approx(0.25 / 3)
    rate = {"kind": "value", "quantity": mean_of("scripted", "success", "planning"), "paper": 0.15, "episodes": 20}
    assert run(rate, m, [3]).ours.startswith("3/20 against 3/20")  # its 20 episodes, not 3 copies of them


def test_every_claim_checked_on_the_papers_numbers_can_fail():
    """Each claim's counterfactual: the paper's numbers moved past the margin, or the compared
    models swapped, turns its verdict on the paper's own numbers from reproduced to not; the
    claims the paper prints nothing behind (or whose check has no counterfactual) are named."""
    from swm.config import ablation_names
    from swm.reproduction.compare import read_paper

    cfg = {"ablation": ablation_names(yaml.safe_load((ROOT / "config.yaml").read_text()))}
    paper = PaperNumbers(read_paper(str(PAPER)), cfg)
    held, cannot, untested = [], [], []
    for claim in read_ledger(str(LEDGER)):
        if on_paper(paper, claim, cfg)["reading"] != ON_PAPER["reproduced"]:
            untested.append(claim["id"])  # no table, timed, or the paper contradicts itself
            continue
        counter = counterfactual.moved(claim["check"])
        if counter is None:
            cannot.append(claim["id"])
            continue
        checks.validate(counter, claim["id"])
        found = on_paper(paper, {**claim, "check": counter}, cfg)
        if found["verdict"] not in (NOT_REPRODUCED, DIRECTION):
            held.append((claim["id"], found["verdict"], found["ours"]))
    assert not held, held
    assert cannot == [], cannot
    tagged = [
        c["id"] for c in read_ledger(str(LEDGER)) if {"no table", "timed"} & set(c.get("tags", [])) or "disagrees" in c
    ]
    assert set(untested) <= set(tagged), sorted(set(untested) - set(tagged))


def test_a_reproduced_verdict_that_holds_under_its_counterfactual_is_named():
    rows = [
        {"id": "C01", "verdict": REPRODUCED, "counterfactual": NOT_REPRODUCED},
        {"id": "C02", "verdict": REPRODUCED, "counterfactual": REPRODUCED},  # a check that cannot fail
        {"id": "C03", "verdict": REPRODUCED, "counterfactual": None},  # an architecture count
        {"id": "C04", "verdict": UNDECIDED, "counterfactual": UNDECIDED},  # undecided: not counted
    ]
    failing = can_fail(rows)
    assert failing == {"reproduced": 3, "turned": 1, "held": ["C02"], "none": ["C03"]}
    assert claims.failing_text(failing) == (
        "1 of the 3 reproduced verdicts turn under their counterfactual (C02 holds, C03 has none)"
    )
    none = can_fail(rows[3:])
    assert claims.failing_text(none) == "no reproduced verdict to turn under its counterfactual"


def test_a_counterfactual_stays_within_what_its_quantity_can_take():
    rate = {"kind": "value", "quantity": mean_of("scripted", "success", "planning"), "paper": 0.95, "episodes": 20}
    assert counterfactual.moved(rate)["paper"] == "0.475"  # twice 0.95 is no rate: half of it
    m = metrics(planning("scripted", 0, 19))
    assert (
        run(rate, m, [3]).verdict != NOT_REPRODUCED
        and run(counterfactual.moved(rate), m, [3]).verdict == NOT_REPRODUCED
    )
    f1 = {"kind": "range", "quantity": mean_of("sparse", "detection.f1"), "bounds": ["0.80", 0.87]}
    assert counterfactual.moved(f1)["bounds"] == [0.2, 0.4]  # below the range, as 1.74-3.48 is no F1
    share = {"of": "deadband_share", "model": "dense", "field": "recall", "taus": [1.0e-3, 1.0e-2]}
    assert counterfactual.moved({"kind": "range", "quantity": share, "bounds": [0, 0.5]})["bounds"] == [0.75, 1.0]
