"""The reproduction PDF and the claims HTML (`python -m swm reproduction`), and the Snakemake
report as a reader's browser shows it.

The verb runs on real tables, macros, comparison and figures rendered by their own verbs from
test_render's hand-made metric files, with a hand-made results/claims.json and
tables/claims.tex (one claim of each verdict, one cause with a numbers.tex macro, the
correction over the ledger). The
workflow tests read the reproduction rule's inputs from a dry run, and on the smoke DAG
compile the PDF and render report.html in headless Chromium.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import shlex
import shutil
import subprocess
import tempfile
from html.parser import HTMLParser
from pathlib import Path

import pytest
import yaml

from conftest import MACROS_FILE, ROOT, SMOKE, copy_project, numbers_args, snakemake, swm_cli
from fixtures.metrics import DEADBAND_CFG, FIXTURE_TABLES, QUAL_CFG, make_metrics, table_cfg
from test_workflow import planned

from swm import provenance
from swm.cli import verb_parser
from swm.reproduction import document
from swm.results import verdicts

CLAIMS = [
    {
        "id": "C01",
        "section": "Abstract",
        "tags": [],
        "claim": "Sparse beats dense by 2.5-4.6x in one-step L2",
        "paper": "2.5-4.6x",
        "ours": "2.6-3.2x",
        "verdict": "reproduced",
        "cause": None,
    },
    {
        "id": "C02",
        "section": "Introduction",
        "tags": [],
        "claim": "Sparse needs about ten times fewer parameters",
        "paper": "11.1x",
        "ours": "9.8-11.1x",
        "verdict": "reproduced",
        "cause": None,
    },
    {
        "id": "C03",
        "section": "Ladder",
        "tags": [],
        "claim": "The gate is the largest step <of the ladder> & more",
        "paper": "0.05",
        "ours": "0.02",
        "verdict": "reproduced in direction only",
        "cause": "the step is smaller",
    },
    {
        "id": "C04",
        "section": "Planning",
        "tags": ["qualified"],
        "claim": "Sparse is not better than random",
        "paper": "p=0.3",
        "ours": "p=0.01",
        "verdict": "not reproduced",
        "cause": "not yet diagnosed",
    },
    {
        "id": "C05",
        "section": "Appendix G",
        "tags": [],
        "claim": "Success at N=8 \u00b1 std",
        "paper": "0.2",
        "ours": "--",
        "verdict": "not run",
        "cause": None,
    },
    {
        "id": "C06",
        "section": "Rollouts",
        "tags": [],
        "claim": "Rollout error grows slower for sparse",
        "paper": "0.4",
        "ours": "0.31 (0.18--0.52)",
        "verdict": "undecided",
        "p": 0.04,
        "p_adjusted": 0.16,
        "decide": "about 12 seeds",
        "margins": {"10 %": "undecided", "30 %": "reproduced"},
        "cause": None,
        "check": "value",  # one of a number, so the forest plot has a row of it at each N
        "detail": {
            "3": {"ours": 0.31, "interval": [0.18, 0.52], "paper": 0.4, "target": [0.32, 0.5]},
            "5": {"ours": 0.45, "interval": [0.41, 0.49], "paper": 0.4, "target": [0.32, 0.5]},
        },
    },
]
STEADY = {"leave_one_out": {"agree": 3, "of": 3, "verdicts": {}}, "paper_seeds": None, "upright": None}
CLAIMS = [{**c, **STEADY} for c in CLAIMS]
CLAIMS[1]["upright"] = "not reproduced"  # C02 moves when pose error is scored on upright boxes only
COUNTS = {"reproduced": 2, "reproduced in direction only": 1, "undecided": 1, "not reproduced": 1, "not run": 1}
assert tuple(COUNTS) == verdicts.VERDICTS  # the fixture names every verdict of the policy, in its order
CORRECTION = {"method": "Benjamini-Hochberg", "alpha": 0.05, "decisive": 4, "expected_false": 0.2, "survive_by": 3}
CLAIMS_TEX = r"""% {"verb": "hand-made"}
\begin{longtable}{@{}lp{0.42\linewidth}p{0.12\linewidth}p{0.16\linewidth}l@{}}
\caption{The paper's claims and their verdicts.}\label{tab:claims}\\
\toprule
id & claim & paper & ours & verdict \\
\midrule
\endfirsthead
\toprule
id & claim & paper & ours & verdict \\
\midrule
\endhead
\bottomrule
\endfoot
C01 & Sparse beats dense by 2.5--4.6$\times$ in one-step $L_2$ & 2.5--4.6$\times$ & \SparseDenseLtwoRatioRange & reproduced \\
C02 & Sparse needs about ten times fewer parameters & 11.1$\times$ & \SparseDenseParamsRatioRange & reproduced \\
C03 & The gate is the largest step & 0.05 & 0.02 & reproduced in direction only \\
C04 & Sparse is not better than random & $p=0.3$ & $p=0.01$ & not reproduced \\
C05 & Success at $N=8$ & 0.2 & -- & not run \\
C06 & Rollout error grows slower for sparse & 0.4 & 0.31 (0.18--0.52) & undecided \\
\end{longtable}
"""
TABLES = [f"tables/{name}.tex" for name in FIXTURE_TABLES]
FIGURES = ["figures/qualitative.pdf", "figures/deadband.pdf"]
STUDY = yaml.safe_load((ROOT / "config.yaml").read_text())


def write_claims(root: Path, claims=CLAIMS, counts=COUNTS, name: str = "claims", correction=CORRECTION) -> None:
    """A claims file and its table; ``correction=None``: a file from before the correction."""
    (root / "results").mkdir(parents=True, exist_ok=True)
    (root / "tables").mkdir(parents=True, exist_ok=True)
    record = {
        "kind": "claims",
        "provenance": {"verb": "hand-made", "config": {"seeds": [0, 1, 2]}},
        "counts": counts,
        **({} if correction is None else {"correction": correction, "margin": {"m": 0.2, "sensitivity": [0.1, 0.3]}}),
        "claims": claims,
    }
    (root / f"results/{name}.json").write_text(json.dumps(record, indent=1))
    (root / f"tables/{name}.tex").write_text(CLAIMS_TEX)
    (root / "tables/claims_timed.tex").write_text(CLAIMS_TEX.replace("tab:claims", "tab:claims-timed"))


def reproduce(
    root: Path,
    stem: str = "reproduction",
    documents=(*TABLES, *FIGURES),
    claims="results/claims.json",
    check: bool = True,
) -> subprocess.CompletedProcess:
    """The verb as the rule runs it, writing reports/STEM.{pdf,tex} and reports/STEM.html."""
    return swm_cli(
        root,
        "reproduction",
        "--out",
        f"reports/{stem}.pdf",
        "--tex",
        f"reports/{stem}.tex",
        "--html",
        f"reports/{stem}.html",
        "--claims",
        claims,
        "--claims-table",
        "tables/claims.tex",
        "--claims-timed",
        "tables/claims_timed.tex",
        "--forest",
        "figures/forest.pdf",
        "--heatmap",
        "figures/robustness.pdf",
        "--comparison",
        "tables/comparison.tex",
        "--robustness",
        "results/robustness.json",
        "--robustness-table",
        "tables/robustness.tex",
        "--macros",
        "tables/numbers.tex",
        "tables/timing.tex",
        "--latex-log",
        f"logs/{stem}.latex.log",
        "--config",
        json.dumps({"study": STUDY}),
        *documents,
        check=check,
    )


@pytest.fixture(scope="module")
def project(tmp_path_factory) -> Path:
    """Every table, the macros, the comparison and two figures, each rendered by its verb (all in
    one process), the hand-made claims, and the reproduction built from them."""
    root = tmp_path_factory.mktemp("reproduction")
    metrics = [str(p) for p in make_metrics(root / "metrics")]
    plantime = [p for p in metrics if "/plantime/" in p]
    steady = [p for p in metrics if "/plantime/" not in p and "/latency/" not in p]
    runs = [
        ["table", name, "--out", f"tables/{name}.tex", "--config", table_cfg(name), *metrics] for name in FIXTURE_TABLES
    ]
    runs += [
        numbers_args("tables/numbers.tex", {"objects": [3, 5]}, *steady),
        numbers_args("tables/timing.tex", {}, *plantime),
        [
            "compare",
            "--paper",
            ROOT / "workflow/reference/paper.yaml",
            "--macros",
            MACROS_FILE,
            "--out",
            "tables/comparison.tex",
            "--config",
            json.dumps({"seeds": [0, 1, 2], "objects": [3, 5], "fractions": {}}),
            *metrics,
        ],
        ["figure", "qualitative", "--out", FIGURES[0], "--config", QUAL_CFG, *metrics],
        ["figure", "deadband", "--out", FIGURES[1], "--config", DEADBAND_CFG, *metrics],
    ]
    swm_cli(root, *[word for r in runs for word in (*r, "::")][:-1])
    write_claims(root)
    robustness = [
        "--claims",
        "results/claims.json",
        "--out",
        "tables/robustness.tex",
        "--json",
        "results/robustness.json",
    ]
    swm_cli(root, "robustness", *robustness, "--config", "{}")
    swm_cli(root, "forest", "--claims", "results/claims.json", "--out", "figures/forest.pdf", "--config", "{}")
    swm_cli(
        root, "heatmap", "--robustness", "results/robustness.json", "--out", "figures/robustness.pdf", "--config", "{}"
    )
    reproduce(root)
    return root


def pdftotext(pdf: Path, *pages: int) -> str:
    exe = shutil.which("pdftotext")
    if exe is None:
        pytest.fail("pdftotext not found: run ./install.sh (it installs poppler-utils)")
    span = ["-f", str(pages[0]), "-l", str(pages[-1])] if pages else []
    return subprocess.run([exe, "-layout", *span, str(pdf), "-"], capture_output=True, text=True, check=True).stdout


def git_commit() -> str:
    return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()


# ---------------------------------------------------------------- the document


def test_front_page_states_commit_config_hash_seeds_objects_and_verdict_counts(project):
    page = pdftotext(project / "reports/reproduction.pdf", 1)
    study_json = json.dumps(STUDY, sort_keys=True, separators=(",", ":"))
    assert hashlib.sha256(study_json.encode()).hexdigest() in page
    assert git_commit() in page
    assert re.search(r"seeds\s+0, 1, 2 \(3 in all\)", page) and re.search(r"object counts N\s+3, 5, 8", page)
    assert re.search(r"^\s*claims\s+6$", page, re.M)
    for verdict, count in COUNTS.items():  # "reproduced" alone on its line, not the "reproduced" of the next one
        assert re.search(rf"^\s*{verdict}\s+{count}$", page, re.M), verdict
    assert re.search(words(CORRECTION_LINE), page), page
    assert re.search(r"tables\s+10$", page, re.M) and re.search(r"figures\s+2$", page, re.M)


# the front page's line on the correction, from CORRECTION
CORRECTION_LINE = (
    "correction of the 4 decided, at most 0.2 expected false under Benjamini-Hochberg at 0.05; "
    "3 survive Benjamini-Yekutieli"
)


def words(line: str) -> str:
    """A regex of ``line`` as pdftotext may set it: any spacing or line break between its words."""
    return r"\s+".join(map(re.escape, line.split()))


def test_every_number_of_the_front_page_is_a_macro(project):
    tex = (project / "reports/reproduction.tex").read_text()
    preamble, body = tex.split("\\begin{document}")
    defined = dict(re.findall(r"^\\newcommand\{\\(Repro\w+)\}\{(.*)\}$", preamble, re.M))
    assert {"ReproCommit", "ReproConfigHash", "ReproSeeds", "ReproObjects", "ReproClaims", "ReproRobust"} <= set(
        defined
    )
    assert {"ReproDecided", "ReproExpectedFalse", "ReproAlpha", "ReproSurviveBY"} <= set(defined)
    assert (defined["ReproDecided"], defined["ReproExpectedFalse"], defined["ReproSurviveBY"]) == ("4", "0.2", "3")
    assert {document.verdict_macro(v) for v in COUNTS} <= set(defined)
    front = body.split("\\tableofcontents")[0]
    used = set(re.findall(r"\\(Repro\w+)", front))
    assert used == set(defined)  # each macro defined is stated, and each stated is defined
    layout = re.sub(r"\d*\.?\d+(pt|\\linewidth)", "", front)  # lengths are layout, not numbers stated
    assert re.findall(r"[^\s]*\d[^\s]*", layout) == []  # no number typed into the page's text


def test_document_inputs_every_table_and_figure_it_is_given_in_order(project):
    tex = (project / "reports/reproduction.tex").read_text()
    preamble, body = tex.split("\\begin{document}")
    assert re.findall(r"^\\input\{(.+)\}$", preamble, re.M) == ["tables/numbers.tex", "tables/timing.tex"]
    assert re.findall(r"^\\input\{(.+)\}$", body, re.M) == [
        "tables/claims.tex",
        "tables/claims_timed.tex",
        "tables/robustness.tex",
        *TABLES,
        "tables/comparison.tex",
    ]
    assert re.findall(r"\\includegraphics\[[^]]*\]\{(.+?)\}", body) == [
        "figures/forest.pdf",
        "figures/robustness.pdf",
        *FIGURES,
    ]
    text = pdftotext(project / "reports/reproduction.pdf")
    assert "The paper’s claims and their verdicts" in text and "2.6–3.2×" in text  # claims, the cause's macro
    contents = pdftotext(project / "reports/reproduction.pdf", 2)
    assert [line.split()[0] for line in contents.splitlines() if line.strip().startswith(("tables/", "figures/"))] == [
        *TABLES,
        "tables/comparison.tex",
        *FIGURES,
    ]


def test_pdf_is_byte_identical_on_a_rerun_dateless_with_its_provenance(project):
    pdf = project / "reports/reproduction.pdf"
    first = pdf.read_bytes()
    reproduce(project)
    assert pdf.read_bytes() == first
    assert b"/CreationDate" not in first and b"/ModDate" not in first and b"/ID" not in first
    assert b"PTEX.FileName" not in first  # no path of the scratch directory either
    prov = provenance.read(pdf)
    assert prov == provenance.read(project / "reports/reproduction.tex") and prov["verb"] == "reproduction"
    given = {
        "results/claims.json",
        "tables/claims.tex",
        "tables/claims_timed.tex",
        "figures/forest.pdf",
        "figures/robustness.pdf",
        "results/robustness.json",
        "tables/robustness.tex",
        "tables/comparison.tex",
        "tables/numbers.tex",
        "tables/timing.tex",
        *TABLES,
        *FIGURES,
    }
    assert set(prov["inputs"]) == given
    assert prov["inputs"]["tables/headline.tex"] == hashlib.sha256((project / TABLES[0]).read_bytes()).hexdigest()
    assert prov["config"] == {"study": STUDY}


def test_latex_error_is_one_line_naming_the_file_line_and_log(project):
    broken = project / "tables/broken.tex"
    broken.write_text((project / "tables/ladder.tex").read_text().replace("\\midrule", "\\midrule \\NoSuchMacro", 1))
    done = reproduce(project, "broken", documents=("tables/headline.tex", "tables/broken.tex"), check=False)
    line = broken.read_text().splitlines().index("\\midrule \\NoSuchMacro") + 1
    assert done.returncode == 1 and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert done.stderr.startswith(
        f"error: tables/broken.tex:{line}: Undefined control sequence. "
        f"at '\\midrule \\NoSuchMacro' (LaTeX log: logs/broken.latex.log)"
    ), done.stderr
    assert not (project / "reports/broken.pdf").exists() and not (project / "reports/broken.html").exists()
    assert "Undefined control sequence" in (project / "logs/broken.latex.log").read_text()


def test_a_bad_claims_file_fails_naming_it_and_writes_nothing(project):
    write_claims(project, counts={**COUNTS, "reproduced": 3}, name="miscounted")
    done = reproduce(project, "miscounted", claims="results/miscounted.json", check=False)
    assert done.returncode == 1
    assert done.stderr.strip() == "error: results/miscounted.json: counts say 3 claims 'reproduced', the claims have 2"
    write_claims(project, claims=[{**CLAIMS[0], "verdict": "mostly"}], name="unknown")
    done = reproduce(project, "unknown", claims="results/unknown.json", check=False)
    assert done.returncode == 1 and "claim C01 has verdict 'mostly'" in done.stderr
    earlier = {new: old for old, new in verdicts.EARLIER.items()}
    old_names = [{**c, "verdict": earlier.get(c["verdict"], c["verdict"])} for c in CLAIMS]
    write_claims(project, claims=old_names, name="earlier", correction=None)
    done = reproduce(project, "earlier", claims="results/earlier.json", check=False)
    assert done.returncode == 1
    assert "claim C01 has the earlier policy's verdict 'holds' (now 'reproduced', judged otherwise)" in done.stderr
    write_claims(project, name="uncorrected", correction={**CORRECTION, "decisive": 5})
    done = reproduce(project, "uncorrected", claims="results/uncorrected.json", check=False)
    assert done.returncode == 1
    assert done.stderr.strip() == "error: results/uncorrected.json: correction says 5 decided, the counts have 4"
    write_claims(project, name="bad-p", claims=[{**c, "p": "small"} for c in CLAIMS])
    done = reproduce(project, "bad-p", claims="results/bad-p.json", check=False)
    assert done.returncode == 1 and "claim C01's p is 'small', not a number" in done.stderr
    written = [p.name for p in (project / "reports").iterdir()]
    assert not [n for n in written if n.startswith(("miscounted", "unknown", "earlier", "uncorrected", "bad-p"))]


def test_a_claims_file_from_before_the_correction_renders_saying_it_is_not_recorded(project):
    write_claims(project, name="older", correction=None)
    reproduce(project, "older", claims="results/older.json")
    page = pdftotext(project / "reports/older.pdf", 1)
    assert re.search(words("correction not recorded (a claims file of a build from before the correction)"), page)
    assert "Benjamini" not in page
    html_page = (project / "reports/older.html").read_text()
    assert "<strong>Correction over the ledger:</strong> not recorded" in html_page


def test_claims_html_leads_with_the_counts_then_a_line_per_claim_and_its_details_on_demand(project):
    page = (project / "reports/reproduction.html").read_text()
    assert page.isascii() and "&lt;of the ladder&gt; &amp; more" in page and "&#177; std" in page
    lines = re.findall(r'<details class="verdict-([a-z-]+)"><summary><span>(C\d+)</span>', page)
    assert lines == [(c["verdict"].replace(" ", "-"), c["id"]) for c in CLAIMS]
    styled = set(re.findall(r"\.verdict-([a-z-]+) \.verdict \{", page))
    assert styled == {v.replace(" ", "-") for v in verdicts.VERDICTS}  # a colour for each verdict, and no other
    assert "<dt>cause</dt><dd>not yet diagnosed</dd>" in page
    counts = "".join(f"<span>{n} {v}</span>" for v, n in COUNTS.items())
    assert f"<strong>6 claims:</strong> {counts}</p>\n<p><strong>Reproduced: within the margin</strong>" in page
    assert "80-125 % of a magnitude, 20 % of the compared level for an equality" in page
    assert "verdict at 10 % and 30 % too" in page
    assert "</p>\n<p><strong>Of the 4 decided, at most 0.2 expected false" in page
    assert "under Benjamini-Hochberg at 0.05; 3 survive Benjamini-Yekutieli" in page
    assert "<strong>4 of the 5 verdicts that ran are robust</strong>" in page  # C02 moves, C05 did not run
    assert '<span class="not-robust">not robust</span><span>Sparse needs about ten times' in page
    assert "<dt>moved by</dt><dd>upright yaw: not reproduced (rests on tilted boxes)</dd>" in page
    undecided = page.split('<details class="verdict-undecided">')[1].split("</details>")[0]
    assert "<dt>to decide</dt><dd>about 12 seeds</dd>" in undecided
    assert "<dt>p</dt><dd>0.04 (0.16 after the correction)</dd>" in undecided
    assert "<dt>other margins</dt><dd>10 %: undecided; 30 %: reproduced</dd>" in undecided
    assert page.count("<dt>to decide</dt>") == 1  # only an undecided claim says what would decide it
    found = re.match(r"<!-- swm.provenance\n(.*?)\n-->\n", page, re.S)
    prov = json.loads(found[1])  # the HTML is made from the claims and robustness files alone
    assert prov["verb"] == "reproduction" and list(prov["inputs"]) == ["results/claims.json", "results/robustness.json"]


def test_the_robustness_table_names_what_moves_a_verdict(project):
    document = json.loads((project / "results/robustness.json").read_text())
    assert (document["robust"], document["ran"]) == (4, 5)
    moved = {c["id"]: c["moves"] for c in document["claims"] if c["moves"]}
    assert moved == {"C02": ["upright yaw: not reproduced (rests on tilted boxes)"]}
    tex = (project / "tables/robustness.tex").read_text()
    assert "C02 & reproduced & 3/3 & not repr. & no & upright yaw: not reproduced" in tex
    assert "C06 & undecided & 3/3 & -- & yes & " in tex
    assert "4 of 5 verdicts that ran are robust" in tex
    assert "(at n seeds it judges n-1: at three seeds, two, where t(0.95, 1) = 6.31," in tex  # its limit beside it


def test_a_reference_of_the_earlier_policy_is_shown_marked_and_moves_nothing(project):
    """A reference build judged under the earlier policy: its verdicts marked, compared with none."""
    earlier = {new: old for old, new in verdicts.EARLIER.items()}
    reference = {
        "kind": "claims-reference",
        "made": "2026-01-01",
        "how": "hand-made",
        "build": {"commit": "0" * 40, "versions": {"mujoco": "9.9.9"}, "dirty": False},
        "claims": {c["id"]: {"verdict": earlier.get(c["verdict"], c["verdict"]), "ours": ""} for c in CLAIMS},
    }
    reference["claims"]["C01"]["verdict"] = "does not hold"  # would move C01 if it were compared
    (project / "reference.yaml").write_text(yaml.safe_dump(reference))
    out = ["--out", "tables/robustness-earlier.tex", "--json", "results/robustness-earlier.json"]
    swm_cli(
        project,
        "robustness",
        "--claims",
        "results/claims.json",
        "--references",
        "reference.yaml",
        *out,
        "--config",
        "{}",
    )
    found = json.loads((project / "results/robustness-earlier.json").read_text())
    assert (found["robust"], found["ran"]) == (4, 5)  # as without it: C02 moves on upright boxes alone
    assert {c["id"]: c["axes"]["MuJoCo 9.9.9"] for c in found["claims"]}["C01"] == "does not hold"
    tex = (project / "tables/robustness-earlier.tex").read_text()
    assert "C01 & reproduced & 3/3 & fails* & -- & yes" in tex and "C06 & undecided & 3/3 & inconcl.* &" in tex
    assert "MuJoCo 9.9.9: built 2026-01-01 at 0000000, judged under the earlier policy" in tex
    assert "A verdict marked * is the earlier policy's" in tex


# ---------------------------------------------------------------- the workflow


def reproduction_args(dry_run: str) -> argparse.Namespace:
    """The reproduction job's arguments, parsed by the verb's own parser from a dry run's command."""
    command = next(
        line.split(": ", 1)[1]
        for line in dry_run.splitlines()
        if line.startswith("Shell command: python -m swm reproduction ")
    )
    return verb_parser("reproduction").parse_args(shlex.split(command.split(" > ")[0])[4:])


def test_the_rule_sets_every_table_and_figure_of_the_rules_dicts(tmp_path):
    """A table and a figure among the rules' outputs are set in the PDF with no other edit."""
    project = copy_project(tmp_path)
    write_claims(project)  # where no rule makes them, the claims are inputs like any other file
    rules = project / "workflow/rules/render.smk"
    text = rules.read_text()
    anchor = "TIMED_SETS = ["  # after the outputs and the planning tables are derived
    assert text.count(anchor) == 1, anchor
    extra = "".join(
        f'{outputs}["extra"] = {outputs}["{like}"]\n'
        for outputs, like in [
            ("TABLES", "headline"),
            ("TABLE_INPUTS", "headline"),
            ("FIGURES", "deadband"),
            ("FIGURE_INPUTS", "deadband"),
        ]
    )
    rules.write_text(text.replace(anchor, extra + anchor))
    out = snakemake(project, *SMOKE, "-n", "reports/reproduction.pdf").stdout
    args = reproduction_args(out)
    jobs = planned(project, "reports/reproduction.pdf")
    made = {rule: [w.get(rule) for r, w in jobs if r == rule] for rule in ("table", "figure")}
    shown = [Path(p) for p in args.documents]
    assert {p.stem for p in shown if p.suffix == ".tex"} == set(made["table"]) and "extra" in made["table"]
    assert {p.stem for p in shown if p.suffix == ".pdf"} == set(made["figure"]) and "extra" in made["figure"]
    suffixes = [p.suffix for p in shown]
    assert suffixes == sorted(suffixes, reverse=True)  # the tables, then the figures
    assert [p.stem for p in shown if p.suffix == ".tex"][-1] == "extra" == shown[-1].stem  # each in its dict's order
    assert args.comparison == "tables/comparison.tex" and args.macros == ["tables/numbers.tex", "tables/timing.tex"]
    assert json.loads(args.config)["study"]["seeds"] == [0]  # the smoke profile's config, as the job gets it


def chromium(url: str, *args: str) -> subprocess.CompletedProcess:
    exe = shutil.which("chromium")
    if exe is None:
        pytest.fail("chromium not found: run ./install.sh as root (it installs Debian's chromium)")
    with tempfile.TemporaryDirectory(prefix="swm-chromium.") as profile:
        return subprocess.run(
            [
                exe,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--no-first-run",
                "--disable-background-networking",
                f"--user-data-dir={profile}",
                "--virtual-time-budget=10000",
                *args,
                url,
            ],
            capture_output=True,
            text=True,
            timeout=180,
        )


class Rendered(HTMLParser):
    """What a rendered DOM shows: the claims lines (the texts of each claim's <summary> in
    div.swm-claims) and its text, outside every <script> (whose text holds the report's data
    whether or not the page rendered it) and <style>."""

    def __init__(self):
        super().__init__()
        self.rows, self.text, self._script, self._claims, self._row = [], [], 0, 0, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag in ("script", "style"):
            self._script += 1
        elif tag == "div" and "swm-claims" in (attrs.get("class") or "").split():
            self._claims += 1
        elif tag == "summary" and self._claims:
            self._row = []
        elif tag == "span" and self._row is not None:
            self._row.append("")

    def handle_endtag(self, tag):
        if tag in ("script", "style"):
            self._script -= 1
        elif tag == "div" and self._claims:
            self._claims -= 1
        elif tag == "summary" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        if self._script:
            return
        if data.strip():
            self.text.append(data.strip())
        if self._row:
            self._row[-1] += data


def rendered(dom: str) -> Rendered:
    parser = Rendered()
    parser.feed(dom)
    return parser


def test_smoke_dag_builds_the_pdf_and_the_report_shows_the_claims_first(smoke_project, tmp_path):
    record = json.loads((smoke_project / "results/claims.json").read_text())
    page = pdftotext(smoke_project / "reports/reproduction.pdf", 1)
    for verdict, count in record["counts"].items():
        assert re.search(rf"^\s*{verdict}\s+{count}$", page, re.M), verdict
    assert re.search(r"seeds\s+0 \(1 in all\)", page) and re.search(r"object counts N\s+3$", page, re.M)

    report = smoke_project / "report.html"
    done = snakemake(smoke_project, *SMOKE, "--report", str(report))
    said = done.stdout + done.stderr
    assert "(WARNING/" not in said and "(ERROR/" not in said, said[-3000:]  # docutils' messages on captions
    assert "system-message" not in report.read_text()  # ... and as they land in the page

    shown = chromium(report.as_uri(), "--dump-dom")
    assert shown.returncode == 0, shown.stderr[-2000:]
    dom = rendered(shown.stdout)
    ids = [(c["id"], c["verdict"]) for c in record["claims"]]
    assert [(row[0], row[1]) for row in dom.rows] == ids and ids  # the landing page's claims, one line each
    assert {v for _, v in ids} <= set(record["counts"])
    menu = dom.text[dom.text.index("Results") + 1 :]
    categories = [t for t in menu if t in ("Claims and reproduction", "Figures", "Tables")]
    assert categories[0] == "Claims and reproduction", menu[:20]

    png = tmp_path / "report.png"
    shot = chromium(report.as_uri(), f"--screenshot={png}", "--window-size=1400,1000")
    assert shot.returncode == 0 and png.read_bytes().startswith(b"\x89PNG") and png.stat().st_size > 20_000


def test_the_forest_plot_has_a_row_per_claim_of_a_number_and_count_by_section():
    from swm.reproduction import forest

    claims = [
        {"id": "C1", "check": "value", "section": "App. C (efficiency)", "verdict": "reproduced", "detail": {}},
        {"id": "C2", "check": "ordering", "section": "Abstract", "verdict": "undecided", "detail": {}},
        *CLAIMS,
        {**CLAIMS[-1], "id": "C9", "section": "Sec. IV (method)"},
    ]
    claims[0]["detail"] = {"3": {"ours": 2.0, "interval": [1.0, 4.0], "paper": 4.0, "target": [3.2, 5.0]}}
    rows = forest.rows(claims)
    assert list(rows) == ["Rollouts", "Sec. IV (method)", "App. C (efficiency)"]  # an unnumbered part leads
    assert rows["App. C (efficiency)"] == [("C1", "reproduced", 0.5, [0.25, 1.0], [0.8, 1.25])]
    assert [label for label, *_ in rows["Rollouts"]] == ["C06 N=3", "C06 N=5"]
    assert forest.section_order("Sec. IX (limitations)") > forest.section_order("Sec. VIII (planning)")


def test_the_heat_map_colours_each_axis_by_its_verdict_and_names_a_split_of_the_seeds():
    from swm.reproduction import heatmap

    claim = {
        "id": "C1",
        "verdict": "reproduced",
        "axes": {"one seed out": {"agree": 2, "of": 3}, "upright yaw": "not reproduced", "MuJoCo 4.1.0": None},
    }
    row = heatmap.cells(claim, ["one seed out", "upright yaw", "MuJoCo 4.1.0", "ten seeds"])
    colours = verdicts.COLOURS
    assert row == [
        (colours["reproduced"], ""),
        (heatmap.SPLIT, "2/3"),
        (colours["not reproduced"], ""),
        (heatmap.ABSENT, ""),
        (heatmap.ABSENT, ""),
    ]
    agreed = heatmap.cells({**claim, "axes": {"one seed out": {"agree": 3, "of": 3}}}, ["one seed out"])
    assert agreed[1] == (colours["reproduced"], "")
