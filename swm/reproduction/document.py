"""Verb `reproduction`: the whole reproduction as one PDF (pdflatex, no dates, trailer ID or file
names, so the same inputs give the same bytes; the provenance is its Subject), and the claims as HTML
for the report's landing page (`workflow/report/`)."""

from __future__ import annotations

import html
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from swm.errors import ArtifactError, PipelineError
from swm.io import atomic_path, read_json, write_text
from swm.provenance import Job, html_comment, latex_header, one_line
from swm.results import parts as paper_parts, verb
from swm.verb import Contract
from swm.results.verdicts import COLOURS, DECISIVE, EARLIER, NOT_RUN, UNDECIDED, VERDICTS
from swm.reproduction import front, policy, sections
from swm.reproduction.compare import read_paper
from swm.results.load import tex_escape

MAX_PASSES = 4  # pdflatex runs: twice (the contents), then while LaTeX asks for a rerun (longtable widths)
SOURCE_DATE = {"SOURCE_DATE_EPOCH": "0", "FORCE_SOURCE_DATE": "1"}  # for anything that reads the date
PDFLATEX_OPTIONS = ("-interaction=nonstopmode", "-halt-on-error", "-file-line-error")  # one line per error


ARGUMENTS = verb.arguments(
    files=("documents", "the tables (.tex) and figures (.pdf) to set, each where its part shows it"),
    parts="workflow/reference/parts.yaml (the report's sections in the paper's order, what each shows)",
    paper="workflow/reference/paper.yaml (the names of the paper's tables the comparison sets)",
    claims="results/claims.json (the verdicts, their counts and the correction)",
    claims_timed="results/claims_timed.json (the claims of wall time, judged on this build's timings)",
    forest="figures/forest.pdf (the forest plot of the claims of a number)",
    heatmap="figures/robustness.pdf (every claim's verdict along each robustness axis)",
    comparison="tables/comparison.tex (the paper's numbers beside ours, a table per paper table)",
    robustness="results/robustness.json (how sure each verdict is)",
    lock="requirements.lock (the environment page 1 names)",
    macros=("macro files to input in the preamble", "+"),
    tex="the generated LaTeX document to write",
    html="the claims as HTML to write",
    latex_log="where to keep pdflatex's log",
    out="the PDF to write",
    config='JSON {"study": the whole study config}',
)


NUMBER = (int, float)
CORRECTION = {"method": (str,), "alpha": NUMBER, "decisive": (int,), "expected_false": NUMBER, "survive_by": (int,)}


def read_claims(path: str) -> tuple[dict[str, int], list[dict], dict | None, dict | None]:
    """A claims file's verdict counts (in VERDICTS order), claims, correction and margin, checked to agree."""
    record = read_json(path, required=("kind", "counts", "claims"))
    if record["kind"] != "claims":
        raise ArtifactError(f"{path}: expected an swm 'claims' file, found kind '{record['kind']}'")
    counts = record["counts"]
    if not isinstance(counts, dict) or set(counts) != set(VERDICTS):
        raise ArtifactError(f"{path}: counts must have exactly the verdicts {', '.join(VERDICTS)}")
    claims = record["claims"]
    for i, claim in enumerate(claims):
        missing = [k for k in ("id", "claim", "verdict") if k not in claim]
        if missing:
            raise ArtifactError(f"{path}: claim {i} has no {', '.join(missing)}")
        if claim["verdict"] in EARLIER:
            raise ArtifactError(
                f"{path}: claim {claim['id']} has the earlier policy's verdict '{claim['verdict']}' (now "
                f"'{EARLIER[claim['verdict']]}', judged otherwise): a claims file of an older build; rebuild it"
            )
        if claim["verdict"] not in VERDICTS:
            raise ArtifactError(
                f"{path}: claim {claim['id']} has verdict '{claim['verdict']}', not one of {', '.join(VERDICTS)}"
            )
        check_optional(path, claim)
    for v in VERDICTS:
        tally = sum(c["verdict"] == v for c in claims)
        if counts[v] != tally:
            raise ArtifactError(f"{path}: counts say {counts[v]} claims '{v}', the claims have {tally}")
    margin = record.get("margin")
    if margin is not None and not (isinstance(margin, dict) and set(margin) == {"m", "sensitivity"}):
        raise ArtifactError(f"{path}: margin must have exactly m and sensitivity")
    return {v: counts[v] for v in VERDICTS}, claims, read_correction(path, record.get("correction"), counts), margin


def check_optional(path: str, claim: dict) -> None:
    """A claim's optional fields of the equivalence policy, checked for their types."""
    for key in ("p", "p_adjusted"):
        value = claim.get(key)
        if value is not None and (isinstance(value, bool) or not isinstance(value, NUMBER)):
            raise ArtifactError(f"{path}: claim {claim['id']}'s {key} is {value!r}, not a number")
    if claim.get("decide") is not None and not isinstance(claim["decide"], str):
        raise ArtifactError(f"{path}: claim {claim['id']}'s decide is {claim['decide']!r}, not text")
    margins = claim.get("margins") or {}
    if not isinstance(margins, dict) or any(v not in VERDICTS for v in margins.values()):
        raise ArtifactError(f"{path}: claim {claim['id']}'s margins must map each margin to a verdict")


def read_correction(path: str, found, counts: dict[str, int]) -> dict | None:
    """A claims file's correction, checked against its counts; None in a file of an older build."""
    if found is None:
        return None
    if not isinstance(found, dict) or set(found) != set(CORRECTION):
        raise ArtifactError(f"{path}: correction must have exactly {', '.join(CORRECTION)}")
    for key, kind in CORRECTION.items():
        if isinstance(found[key], bool) or not isinstance(found[key], kind):
            raise ArtifactError(f"{path}: correction's {key} is {found[key]!r}, not a {kind[0].__name__}")
    decided = sum(counts[v] for v in DECISIVE)
    if found["decisive"] != decided:
        raise ArtifactError(f"{path}: correction says {found['decisive']} decided, the counts have {decided}")
    if not 0 <= found["survive_by"] <= decided:
        raise ArtifactError(f"{path}: correction says {found['survive_by']} survive of {decided} decided")
    return found


def check_documents(paths: list[str]) -> tuple[list[str], list[str]]:
    """The tables (.tex) and figures (.pdf) of the positional arguments, in their order."""
    other = [p for p in paths if Path(p).suffix not in (".tex", ".pdf")]
    if other:
        raise PipelineError(f"{other[0]}: neither a table (.tex) nor a figure (.pdf)")
    return [p for p in paths if p.endswith(".tex")], [p for p in paths if p.endswith(".pdf")]


def pdf_string(text: str) -> str:
    r"""A PDF literal string, hex-encoded for \pdfunescapehex so that TeX reads none of it."""
    escaped = text.replace("\\", "\\\\").replace("(", "\\(").replace(")", "\\)")
    return f"\\pdfunescapehex{{{escaped.encode().hex()}}}"


# Tables set where they are input, not floated: each `table`/`table*` of the generated files
# becomes a minipage the width of the text, its caption numbered as a table; the first one
# after a title is set carries that title in the contents, and the paper's number as its label
# where one is set (\swmlabel), without stepping ours. The comparison's tables are kept by
# name (\swmcompared) and set where a part shows them (\swmshowcompared), their captions, which
# open with the paper's table, bare of any label.
PREAMBLE = r"""\pdfinfoomitdate=1
\pdftrailerid{}
\pdfsuppressptexinfo=-1
\documentclass[10pt,a4paper]{article}
\usepackage[margin=18mm]{geometry}
\usepackage{amsmath,amssymb,booktabs,longtable,array,graphicx}
\makeatletter
\let\swmtitle\@empty
\let\swmlabel\@empty
\newif\ifswmbare
\newenvironment{swmset}[1]{\par\bigskip\noindent\begin{minipage}{\linewidth}\def\@captype{#1}%
  \ifx\swmtitle\@empty\else\addcontentsline{toc}{subsection}{\swmtitle}\global\let\swmtitle\@empty\fi
  \ifx\swmlabel\@empty\else\addtocounter{#1}{-1}%
    \expandafter\let\csname fnum@#1\endcsname\swmlabel\global\let\swmlabel\@empty\fi
  \ifswmbare\addtocounter{#1}{-1}\fi
  \centering}{\end{minipage}\par\bigskip}
\renewenvironment{table}[1][]{\begin{swmset}{table}}{\end{swmset}}
\renewenvironment{table*}[1][]{\begin{swmset}{table}}{\end{swmset}}
\def\swm@caption#1#2{\ifswmbare#2\else#1: #2\fi}
\long\def\@makecaption#1#2{\vskip\abovecaptionskip\sbox\@tempboxa{\swm@caption{#1}{#2}}%
  \ifdim\wd\@tempboxa>\hsize\swm@caption{#1}{#2}\par\else\global\@minipagefalse
  \hb@xt@\hsize{\hfil\box\@tempboxa\hfil}\fi\vskip\belowcaptionskip}
\newcommand{\swmcompared}[2]{\expandafter\gdef\csname swmcompared@#1\endcsname{#2}}
\newcommand{\swmshowcompared}[1]{{\swmbaretrue\csname swmcompared@#1\endcsname}}
\makeatother
"""


def newcommand(name: str, value: str) -> str:
    return f"\\newcommand{{\\{name}}}{{{value}}}"


def document(prov: dict, values: dict, central: str, args, body: str) -> str:
    info = f"\\pdfinfo{{/Title ({pdf_string('Reproduction report: ' + front.TITLE)}) /Subject ({pdf_string(one_line(prov))})}}"
    parts = [
        latex_header(prov),
        PREAMBLE,
        *(f"\\input{{{path}}}\n" for path in args.macros),
        *(newcommand(name, tex_escape(value)) + "\n" for name, value in values.items()),
        newcommand("ReproCentral", central) + "\n",
        info + "\n",
        f"\\input{{{args.comparison}}}\n",
        "\\begin{document}\n",
        front.page("ReproCorrection" not in values),
        body,
        "\\end{document}\n",
    ]
    return "".join(parts)


def latex_error(log: str, latex_log: str) -> str:
    """The first error of a pdflatex log as one line: file, line, message, input, where the log is."""
    found = re.search(r"^(?:\./)?(?P<file>[^\s:][^:\n]*):(?P<line>\d+): (?P<msg>.*)$", log, re.M)
    if found is None:
        found = re.search(r"^! (?P<msg>.*)$", log, re.M)
        where = "LaTeX"
    else:
        where = f"{found['file']}:{found['line']}"
    if found is None:
        return f"pdflatex failed (see its log {latex_log})"
    context = re.search(r"^l\.\d+ (.*)$", log[found.end() :], re.M)
    at = f" at '{context[1].strip()}'" if context else ""
    return f"{where}: {found['msg'].strip()}{at} (LaTeX log: {latex_log})"


def compile_pdf(tex: str, out: str, latex_log: str) -> int:
    """Compile ``tex`` (inputs relative to the working directory) into ``out``; the passes it took."""
    pdflatex = shutil.which("pdflatex")
    if pdflatex is None:
        raise PipelineError("pdflatex not found: install TeX Live (./install.sh does, as root on Debian)")
    env = {**os.environ, **SOURCE_DATE, "max_print_line": "100000"}  # one log line per message
    with tempfile.TemporaryDirectory(prefix="swm-reproduction.") as scratch:
        log_path = Path(scratch) / "reproduction.log"
        for passes in range(1, MAX_PASSES + 1):
            command = [pdflatex, *PDFLATEX_OPTIONS, f"-output-directory={scratch}", "-jobname=reproduction", tex]
            done = subprocess.run(
                command, env=env, stdin=subprocess.DEVNULL, capture_output=True, text=True, errors="replace"
            )
            log = log_path.read_text(errors="replace") if log_path.exists() else done.stdout
            write_text(latex_log, log)
            if done.returncode != 0:
                raise PipelineError(latex_error(log, latex_log))
            if passes >= 2 and not re.search(r"\bRerun (LaTeX|to get)", log):
                break
        with atomic_path(out) as tmp:
            shutil.copyfile(Path(scratch) / "reproduction.pdf", tmp)
    return passes


# The report's landing page sets its description in a narrow column (Tailwind's max-w-lg),
# centred in a screen-high box: the column holding the claims is widened, and it is centred
# only while it fits ("safe"), since a centred column taller than the screen starts above the
# top, where no scrolling reaches it. Each verdict has a colour.
HTML_STYLE = (
    """<style>
.prose:has(div.swm-claims) { max-width: 72rem; }
.h-screen.overflow-auto:has(div.swm-claims) { align-items: safe center; justify-content: safe center; }
div.swm-claims p.counts span { margin-right: 1.2em; white-space: nowrap; }
div.swm-claims details { border-bottom: 1px solid #e5e7eb; padding: 0.25em 0; }
div.swm-claims summary { display: grid; grid-template-columns: 3.2em 11em 5.5em 1fr; gap: 0.6em; cursor: pointer; }
div.swm-claims .verdict { font-weight: 600; }
"""
    + "".join(
        f"div.swm-claims .verdict-{verdict.replace(' ', '-')} .verdict {{ color: {colour}; }}\n"
        for verdict, colour in COLOURS.items()
    )
    + """div.swm-claims .not-robust { color: #b91c1c; }
div.swm-claims dl { display: grid; grid-template-columns: 9em 1fr; gap: 0.2em 0.8em; margin: 0.4em 0 0.6em 3.8em; }
div.swm-claims dt { color: #6b7280; }
div.swm-claims dd { margin: 0; overflow-wrap: anywhere; }
</style>
"""
)
# shown on demand, in this order ("to decide": an undecided claim's "decide"; "p": its p-values)
DETAILS = ("section", "paper", "ours", "to decide", "p", "other margins", "on_paper", "cause", "moved by")


def p_text(c: dict) -> str | None:
    """'0.012 (0.036 after the correction)' of a claim's p and p_adjusted, None without a p."""
    p, adjusted = c.get("p"), c.get("p_adjusted")
    if p is None:
        return None
    return f"{p:.3g}" + (f" ({adjusted:.3g} after the correction)" if adjusted is not None else "")


def claims_html(
    prov: dict,
    claims_file: tuple,
    robust: dict,
    parts: list[dict],
) -> str:
    """The claims as HTML, ASCII only: the counts first, then a line per claim under its part of the
    paper, its details on demand."""
    counts, claims, correction, margin = claims_file
    assessed = {c["id"]: c for c in robust["claims"]}

    def text(value) -> str:
        if isinstance(value, dict):  # on_paper: how the check reads on the paper's own numbers
            value = value.get("reading")
        return html.escape("" if value is None else str(value))

    def line(c: dict) -> str:
        found = assessed.get(c["id"], {"robust": None, "moves": []})
        sure = "--" if c["verdict"] == NOT_RUN else {True: "robust", False: "not robust", None: "--"}[found["robust"]]
        margins = c.get("margins") or {}
        values = {
            **c,
            "to decide": c.get("decide") if c["verdict"] == UNDECIDED else None,
            "p": p_text(c),
            "other margins": "; ".join(f"{k}: {v}" for k, v in margins.items()) or None,
            "moved by": "; ".join(found["moves"]) or None,
        }
        details = "".join(
            f"<dt>{k.replace('_', ' ')}</dt><dd>{text(values.get(k))}</dd>" for k in DETAILS if values.get(k)
        )
        return (
            f'<details class="verdict-{c["verdict"].replace(" ", "-")}"><summary><span>{c["id"]}</span>'
            f'<span class="verdict">{text(c["verdict"])}</span>'
            f'<span class="{sure.replace(" ", "-")}">{sure}</span><span>{text(c["claim"])}</span></summary>'
            f"<dl>{details}</dl></details>"
        )

    body = "".join(
        f"<h3>{text(paper_parts.category(parts, part))} <small>({text(part['paper'])})</small></h3>\n"
        + "".join(line(c) + "\n" for c in these)
        for part, these in paper_parts.grouped(parts, claims)
    )
    tally = "".join(f"<span>{counts[v]} {text(v)}</span>" for v in VERDICTS)
    page = (
        f"{html_comment(prov)}{HTML_STYLE}"
        f'<div class="swm-claims">\n<p class="counts"><strong>{len(claims)} claims:</strong> {tally}</p>\n'
        + policy.margin_html(margin)
        + policy.correction_html(correction)
        + f"<p><strong>{robust['robust']} of the {robust['ran']} verdicts that ran are robust</strong> (every axis "
        "agrees: one seed left out, all seeds, another MuJoCo, upright boxes; its heat map is robustness.pdf, "
        "beside the PDF). "
        "The claims follow the paper's parts; click one for its numbers, what would decide it and its cause.</p>\n"
        + body
        + "</div>\n"
    )
    return page.encode("ascii", "xmlcharrefreplace").decode()


def with_timed(claims: list[dict], timed: list[dict]) -> list[dict]:
    """The claims, each claim of wall time as judged apart on this build's timings."""
    judged = {c["id"]: c for c in timed}
    return [judged.get(c["id"], c) for c in claims]


def main(job: Job) -> None:
    args = job.args
    tables, figures = check_documents(list(args.documents))
    read = ("parts", "paper", "claims", "claims_timed", "forest", "heatmap", "comparison", "robustness", "lock")
    prov = job.provenance(inputs=[*(getattr(args, k) for k in read), *args.macros, *tables, *figures])
    parts = paper_parts.read(args.parts)
    paper = [group["table"] for group in read_paper(args.paper)]
    counts, claims, correction, margin = read_claims(args.claims)
    timed = read_claims(args.claims_timed)[1]
    claims = with_timed(claims, timed)
    claims_file = (counts, claims, correction, margin)
    robust = read_json(args.robustness, required=("kind", "robust", "ran", "claims"))
    sure = {c["id"]: c for c in robust["claims"]}
    study = job.config["study"]
    values = {
        **front.macros(prov, study, claims_file, robust, args.lock, tables, figures),
        "ReproTimed": "; ".join(f"{c['id']} {c['verdict']}" for c in timed) or "none",
    }
    body = sections.glance(args.forest, args.heatmap, correction)
    body += sections.Body(parts, claims, sure, [*tables, *figures], paper).text()
    text = document(prov, values, front.central_rows(claims), args, body)
    write_text(args.tex, text)  # kept on a LaTeX error: the line it names
    passes = compile_pdf(args.tex, args.out, args.latex_log)
    html_prov = job.provenance(inputs=[args.claims, args.robustness, args.parts])
    page = claims_html(html_prov, claims_file, robust, parts)
    write_text(args.html, page)  # made from these alone
    verb.report(
        job,
        f"{len(tables)} tables, {len(figures)} figures, {len(claims)} claims, {passes} pdflatex passes",
        written=f"{args.out}, {args.tex}, {args.html}",
    )


CONTRACT = Contract(ARGUMENTS, main)
