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
import itertools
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

from swm import environment, provenance
from swm.cli import verb_parser
from swm.reproduction import compare, front
from swm.results import parts as paper_parts, verdicts
from swm.errors import ArtifactError
from swm.results import outputs
from swm.results.load import tex_escape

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
PARTS, PAPER = "workflow/reference/parts.yaml", "workflow/reference/paper.yaml"  # the repository's own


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
    timed = {"kind": "claims", "provenance": record["provenance"], "counts": dict.fromkeys(COUNTS, 0), "claims": []}
    (root / "results/claims_timed.json").write_text(json.dumps(timed))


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
        "--parts",
        PARTS,
        "--paper",
        PAPER,
        "--claims",
        claims,
        "--claims-timed",
        "results/claims_timed.json",
        "--forest",
        "figures/forest.pdf",
        "--heatmap",
        "figures/robustness.pdf",
        "--comparison",
        "tables/comparison.tex",
        "--robustness",
        "results/robustness.json",
        "--lock",
        "requirements.lock",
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
    for name in (PARTS, PAPER, "requirements.lock"):  # read at the paths the rule names
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(ROOT / name, root / name)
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
    forest = ["--claims", "results/claims.json", "--parts", PARTS, "--out", "figures/forest.pdf"]
    swm_cli(root, "forest", *forest, "--config", "{}")
    heatmap = ["--robustness", "results/robustness.json", "--parts", PARTS, "--out", "figures/robustness.pdf"]
    swm_cli(root, "heatmap", *heatmap, "--config", "{}")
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


def test_front_page_states_the_central_claims_the_counts_and_the_build(project):
    page = pdftotext(project / "reports/reproduction.pdf", 1)
    study_json = json.dumps(STUDY, sort_keys=True, separators=(",", ":"))
    assert hashlib.sha256(study_json.encode()).hexdigest() in page
    assert git_commit() in page
    assert re.search(words("seeds 0, 1, 2 (3); object counts 3, 5, 8"), page)
    assert re.search(r"250 per \(N, ?seed\) to train and test, 250 held out per N ?, 20 planning episodes", page)
    assert re.search(r"^\s*all\s+6\s", page, re.M)
    for verdict, count in COUNTS.items():  # "reproduced" alone at its line's start, not the next one's
        assert re.search(rf"^\s*{verdict}\s+{count}\s+\S", page, re.M), verdict
    assert re.search(words("[Re]: reproduced, in the sense of ACM's Results Reproduced".replace("'", "’")), page)
    assert "[¬Re]: not reproduced" in page
    assert re.search(words(CORRECTION_LINE), page), page
    assert re.search(words("10 tables, 2 figures"), page)
    pins = environment.locked((ROOT / "requirements.lock").read_text())
    assert f"mujoco {pins['mujoco']}" in page and f"torch {pins['torch']}" in page
    central = [c for c in CLAIMS if c["section"] == "Abstract"]
    reproduced = sum(c["verdict"] == "reproduced" for c in central)
    assert re.search(words(f"{reproduced} of the {len(central)} claims of its abstract"), page)
    for c in central:  # each abstract claim on page 1 with its verdict
        assert re.search(rf"^{c['id']}\s+{re.escape(c['claim'][:20])}.*\s{c['verdict']}\s", page, re.M), c["id"]


def test_the_first_three_pages_name_no_file(project):
    pages = pdftotext(project / "reports/reproduction.pdf", 1, 3)
    named = re.findall(
        r"\b[\w./-]+\.(?:tex|pdf|json|yaml|lock|md|png|py)\b|\b(?:tables|figures|results|docs)/\S+", pages
    )
    assert named == []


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
    assert {"ReproEnvironment", "ReproProcessor", "ReproEpisodes", "ReproCentral", "ReproTimed"} <= set(defined)
    assert {"ReproDecided", "ReproExpectedFalse", "ReproAlpha", "ReproSurviveBY"} <= set(defined)
    assert (defined["ReproDecided"], defined["ReproExpectedFalse"], defined["ReproSurviveBY"]) == ("4", "0.2", "3")
    assert {front.verdict_macro(v) for v in COUNTS} <= set(defined)
    assert defined["ReproCentral"].startswith("C01 & Sparse beats dense")
    page = body.split("\\tableofcontents")[0]
    used = set(re.findall(r"\\(Repro\w+)", page))
    assert used == set(defined)  # each macro defined is stated, and each stated is defined
    layout = re.sub(r"\d*\.?\d+(pt|\\linewidth)", "", page)  # lengths are layout, not numbers stated
    assert re.findall(r"[^\s]*\d[^\s]*", layout) == []  # no number typed into the page's text


def sections_of(tex: str) -> dict[str, str]:
    """{section label: its text up to the next section} of the generated document's body."""
    body = tex.split("\\begin{document}")[1]
    found = re.split(r"\\section\{[^}]*\}\\label\{sec:(\w+)\}", body)
    return dict(zip(found[1::2], found[2::2]))


ITEM = re.compile(
    r"\\swmshowcompared\{(\w+)\}|\\input\{(tables/\w+\.tex)\}|\\includegraphics\[[^]]*\]\{(figures/\w+\.pdf)\}"
)


def items(text: str) -> list[str]:
    """What a section sets, in order: 'compared:KEY', a table's or a figure's path."""
    return [f"compared:{key}" if key else table or figure for key, table, figure in ITEM.findall(text)]


def test_each_part_holds_its_claims_tables_and_figures_in_the_papers_order(project):
    """Each section of the document holds its part's claims table, our tables, the paper's numbers
    and the figures it shows, and starts a page of its own: so they are on consecutive pages."""
    tex = (project / "reports/reproduction.tex").read_text()
    found = sections_of(tex)
    parts = paper_parts.read(ROOT / PARTS)
    assert list(found) == ["glance", *(p["part"] for p in parts)]  # the paper's order, nothing beyond it
    assert items(found["glance"]) == ["figures/forest.pdf", "figures/robustness.pdf"]
    built = {("table", Path(p).stem) for p in TABLES} | {("figure", Path(p).stem) for p in FIGURES}
    for part in parts:
        text = found[part["part"]]
        assert f"\\clearpage\n\\section{{{tex_escape(part['title'])}}}\\label{{sec:{part['part']}}}" in tex
        assert re.findall(r"^(C\d+) & ", text, re.M) == [c["id"] for c in CLAIMS if c["id"] in part["claims"]]
        expected = []
        for item in part["show"]:
            kind, name = paper_parts.shown(item)
            if kind == "compared":
                expected.append(f"compared:{compare.key(name)}")
            elif (kind, name) in built:
                expected.append(f"tables/{name}.tex" if kind == "table" else f"figures/{name}.pdf")
        assert items(text) == expected, part["part"]
    contents = pdftotext(project / "reports/reproduction.pdf", 2)
    assert "Table I: prediction accuracy and efficiency" in contents and "tables/" not in contents
    assert "The paper’s numbers beside ours: Table III (rollout)" in contents
    assert "C01 & Sparse beats dense" in found["prediction"]  # the fixture's claims are all of Sec. V


def test_a_table_the_paper_numbers_is_captioned_by_its_number_and_ours_count_on(project):
    """Our Table I is 'Table I (ours)', the paper's numbers beside it bear only their own caption,
    and our own tables (the claims', the transfer table) are numbered 1, 2, ... without gaps."""
    text = pdftotext(project / "reports/reproduction.pdf")
    captions = re.findall(r"^ *((?:Table|Figure|Fig\.) [0-9IVX]+(?: \(ours\))?): ", text, re.M)
    assert "Table I (ours)" in captions and "Table III (ours)" in captions and "Fig. 2 (ours)" in captions
    ours = [int(c.split()[1]) for c in captions if c.startswith("Table ") and c.split()[1].isdigit()]
    assert ours == list(range(1, len(ours) + 1)) and len(ours) >= 2
    assert re.search(r"^ *Table III \(rollout\): the paper’s value beside ours", text, re.M)
    assert not re.search(r"^ *(Table|Figure) \d+: (Table|Fig\.) [IVX0-9]", text, re.M)  # no number of ours before its


def test_the_heat_map_says_the_claims_of_wall_time_are_judged_apart(project):
    timed = json.loads((project / "results/claims_timed.json").read_text())["claims"]
    said = "; ".join(f"{c['id']} {c['verdict']}" for c in timed) or "none"
    text = " ".join(pdftotext(project / "reports/reproduction.pdf", 4).split())
    assert f"not run here, are judged apart on this build’s timings: {said}." in text


def test_a_table_no_part_shows_is_set_in_a_closing_section(project):
    (project / "tables/extra.tex").write_text((project / "tables/ladder.tex").read_text())
    reproduce(project, "extra", documents=(*TABLES, "tables/extra.tex", *FIGURES))
    found = sections_of((project / "reports/extra.tex").read_text())
    assert list(found)[-1] == "beyond" and items(found["beyond"]) == ["tables/extra.tex"]
    assert "Beyond the paper" in pdftotext(project / "reports/extra.pdf", 2)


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
        PARTS,
        PAPER,
        "requirements.lock",
        "results/claims.json",
        "results/claims_timed.json",
        "figures/forest.pdf",
        "figures/robustness.pdf",
        "results/robustness.json",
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
    assert prov["verb"] == "reproduction" and list(prov["inputs"]) == [
        "results/claims.json",
        "results/robustness.json",
        PARTS,
    ]
    assert "<h3>1. One-step prediction <small>(Sec. V and App. C)</small></h3>" in page  # the claims by part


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
        assert re.search(rf"^\s*{verdict}\s+{count}\s+\S", page, re.M), verdict
    assert re.search(words("seeds 0 (1); object counts 3"), page)

    report = smoke_project / "report.html"
    done = snakemake(smoke_project, *SMOKE, "--report", str(report))
    said = done.stdout + done.stderr
    assert "(WARNING/" not in said and "(ERROR/" not in said, said[-3000:]  # docutils' messages on captions
    assert "system-message" not in report.read_text()  # ... and as they land in the page

    shown = chromium(report.as_uri(), "--dump-dom")
    assert shown.returncode == 0, shown.stderr[-2000:]
    dom = rendered(shown.stdout)
    parts = paper_parts.read(ROOT / PARTS)
    timed = {c["id"]: c for c in json.loads((smoke_project / "results/claims_timed.json").read_text())["claims"]}
    claims = [timed.get(c["id"], c) for c in record["claims"]]  # a claim of wall time as judged apart
    ids = [(c["id"], c["verdict"]) for _, these in paper_parts.grouped(parts, claims) for c in these]
    assert len(ids) == len(record["claims"])
    assert [(row[0], row[1]) for row in dom.rows] == ids and ids  # the landing page's claims by part, one line each
    assert {v for _, v in ids} <= set(record["counts"])
    menu = dom.text[dom.text.index("Results") + 1 :]
    numbered = [*parts, paper_parts.BEYOND]
    titles = ["0. Claims and reproduction", *(paper_parts.category(numbered, p) for p in numbered)]
    first = next(i for i, t in enumerate(menu) if t in titles)
    categories = list(itertools.takewhile(lambda t: t in titles, menu[first:]))  # the menu's run of them
    assert categories == sorted(categories) and categories[0] == titles[0], menu[
        :20
    ]  # the claims, then the paper's order
    assert "1. One-step prediction" in categories and "3. Rollouts" in categories

    # the landing page as the browser lays it out: its top (the counts) on screen, not centred above
    # it where no scrolling reaches
    printed = tmp_path / "report.pdf"
    done = chromium(report.as_uri(), f"--print-to-pdf={printed}", "--no-pdf-header-footer", "--window-size=1400,1000")
    assert done.returncode == 0, done.stderr[-2000:]
    assert f"{len(record['claims'])} claims:" in pdftotext(printed, 1)

    png = tmp_path / "report.png"
    shot = chromium(report.as_uri(), f"--screenshot={png}", "--window-size=1400,1000")
    assert shot.returncode == 0 and png.read_bytes().startswith(b"\x89PNG") and png.stat().st_size > 20_000


def test_the_forest_plot_has_a_row_per_claim_of_a_number_and_count_by_part():
    from swm.reproduction import forest

    parts = paper_parts.read(ROOT / PARTS)
    claims = [
        {"id": "C61", "check": "value", "verdict": "reproduced", "detail": {}},  # App. C: the first part
        {"id": "C37", "check": "ordering", "verdict": "undecided", "detail": {}},  # no number: no row
        {"id": "C12", "check": "value", "verdict": "not reproduced"},  # a success rate: solved of played
        {**CLAIMS[-1], "id": "C44"},
        {**CLAIMS[-1], "id": "C99"},  # in no part
    ]
    claims[0]["detail"] = {"3": {"ours": 2.0, "interval": [1.0, 4.0], "paper": 4.0, "target": [3.2, 5.0]}}
    claims[2]["detail"] = {"3": {"ours": 0.0, "interval": [0, 0.1], "paper_count": [3, 20], "target": [0.12, 0.19]}}
    rows = forest.rows(claims, parts)
    assert list(rows) == [
        "1. One-step prediction",
        "5. Sample efficiency",
        "6. Planning",
        "8. Beyond the paper's parts",
    ]
    assert rows["1. One-step prediction"] == [("C61", "reproduced", 0.5, [0.25, 1.0], [0.8, 1.25])]
    assert [label for label, *_ in rows["5. Sample efficiency"]] == ["C44 N=3", "C44 N=5"]
    assert rows["6. Planning"][0][2] == 0.0 and rows["6. Planning"][0][3][1] == pytest.approx(0.1 / 0.15)


def test_every_claim_table_and_figure_of_the_repository_is_in_one_part():
    parts = paper_parts.read(ROOT / PARTS)
    placed = paper_parts.part_of(parts)
    ledger = yaml.safe_load((ROOT / "workflow/reference/claims.yaml").read_text())
    assert [c["id"] for c in ledger if ("claim", c["id"]) not in placed] == []
    assert [k for k, _ in placed if k == "claim"].__len__() == len(ledger)  # and none the ledger lacks
    declared = [("table", n) for n in outputs.declared("tables")] + [("figure", n) for n in outputs.declared("figures")]
    assert [d for d in declared if d not in placed] == []
    groups = [g["table"] for g in compare.read_paper(ROOT / PAPER)]
    assert [g for g in groups if ("compared", g) not in placed] == []
    assert {name for kind, name in placed if kind == "compared"} <= set(groups)


def test_a_claim_in_two_parts_fails_naming_the_file_and_both(tmp_path):
    bad = tmp_path / "parts.yaml"
    parts = yaml.safe_load((ROOT / PARTS).read_text())
    parts[1]["claims"].append(parts[0]["claims"][0])
    bad.write_text(yaml.safe_dump(parts))
    with pytest.raises(ArtifactError, match=rf"{bad}: claim C01 is in part prediction and in part ladder"):
        paper_parts.read(bad)
    parts[0]["show"].append({"table": "headline"})
    bad.write_text(yaml.safe_dump(parts))
    with pytest.raises(ArtifactError, match="a shown item is|each shown item is"):
        paper_parts.read(bad)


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


def test_the_heat_map_heads_each_part_and_restates_one_a_panel_runs_into():
    from swm.reproduction import heatmap

    groups = [({"title": "One"}, [{"id": f"C{i}"} for i in range(4)]), ({"title": "Two"}, [{"id": "C9"}])]
    panels = heatmap.panels_of(groups, 2)
    heads = [[r for r in panel if isinstance(r, str)] for panel in panels]
    ids = [[r["id"] for r in panel if isinstance(r, dict)] for panel in panels]
    assert heads == [["One"], ["One (continued)", "Two"]]
    assert ids == [["C0", "C1", "C2"], ["C3", "C9"]]


def test_a_claim_the_axes_did_not_judge_shows_no_robustness_and_nothing_that_moves_it():
    from swm.reproduction import sections

    claim = {"id": "C9", "claim": "Timed.", "section": "Sec. V", "paper": "0.19/0.04", "ours": "0.3", "tags": []}
    claim |= {"verdict": "not reproduced", "cause": "slower here"}
    unjudged = {"verdict": "not run", "robust": False, "moves": []}  # a claim of wall time, judged apart
    lines = sections.claim_rows(claim, unjudged)
    assert lines[0].rstrip(" \\").endswith("& --") and "moved by" not in "".join(lines)
    assert "0.19/\\allowbreak{}0.04" in lines[0]  # a run of numbers may break at its slashes
    moved = sections.claim_rows(claim, {"verdict": "not reproduced", "robust": False, "moves": ["upright yaw"]})
    assert moved[0].rstrip(" \\").endswith("& no") and "moved by" in moved[-1]
