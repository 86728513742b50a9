"""The reproduction report's body in the paper's order: the verdicts at a glance, then a section per
part of the paper (workflow/reference/parts.yaml), each with its claims (the verdict, how sure it
is, the cause of each not reproduced), our tables beside the paper's numbers and its figures;
then whatever no part shows."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from swm.errors import ArtifactError
from swm.reproduction import policy
from swm.reproduction.axes import agreement
from swm.reproduction.claims import absent, longtable, under
from swm.reproduction.compare import key
from swm.reproduction.ledger import plain_tex
from swm.results import parts as paper_parts
from swm.results.latex import ragged_columns, row
from swm.results.load import tex_escape
from swm.results.verdicts import DIRECTION, NOT_REPRODUCED, NOT_RUN, UNDECIDED, VERDICTS

COLUMNS = ragged_columns([0.04, 0.22, 0.09, 0.25, 0.075, 0.07, 0.05, 0.045])
HEAD = row(["id", "claim", "paper", "ours", "verdict", "on paper", "one seed out", "robust"])


def breakable(tex: str) -> str:
    """A cell's text that may break after a slash, as in 6916/8452/10756, not run into the next cell."""
    return tex.replace("/", "/\\allowbreak{}")


def claim_rows(c: dict, sure: dict | None) -> list[str]:
    """A claim's row and the lines under it: its cause, what it lacks or what would decide it, what moves it."""
    sure = sure or {"robust": None, "moves": []}
    tags = "".join(f" \\emph{{({t})}}" for t in c.get("tags", []))
    reading = (c.get("on_paper") or {}).get("reading") or "--"
    judged = NOT_RUN not in (c["verdict"], sure.get("verdict"))  # a claim of wall time is not judged on the axes
    robust = {True: "yes", False: "no", None: "--"}[sure["robust"]] if judged else "--"
    claim = f"{plain_tex(c['claim'])}{tags} {{\\scriptsize ({plain_tex(c['section'])})}}"
    loo = agreement(c["leave_one_out"]) if c.get("leave_one_out") else "--"
    numbers = [breakable(plain_tex(str(c[k]))) for k in ("paper", "ours")]
    cells = [c["id"], claim, *numbers, c["verdict"], plain_tex(reading)]
    lines = [row([*cells, loo, robust])]
    below = []
    if c["verdict"] in (NOT_REPRODUCED, DIRECTION):
        below.append(("cause", c.get("cause") or "not recorded"))
    elif c["verdict"] == NOT_RUN and "why" in (c.get("detail") or {}):
        below.append(("not run", plain_tex(absent(c["detail"]))))
    elif c["verdict"] == UNDECIDED and c.get("decide"):
        below.append(("to decide", plain_tex(c["decide"])))
    if sure["moves"]:
        below.append(("moved by", plain_tex("; ".join(sure["moves"]))))
    return lines + [row(["", under(what, text, span=7, width=0.88)]) for what, text in below]


def tally(claims: list[dict]) -> str:
    found = Counter(c["verdict"] for c in claims)
    return ", ".join(f"{found[v]} {v}" for v in VERDICTS if found[v])


def claims_table(part: dict, claims: list[dict], sure: dict[str, dict]) -> str:
    if not claims:
        return "\\noindent No claim of the paper is judged here.\n"
    body = [line for c in claims for line in claim_rows(c, sure.get(c["id"]))]
    caption = (
        f"{tex_escape(part['title'])}: the paper's claims, each judged on our metrics ({tally(claims)}), in the "
        "words of Section~\\ref{sec:glance}. Robust: every axis agrees (one seed out, another build, upright boxes; "
        "the heat map of Section~\\ref{sec:glance})."
    )
    return longtable(COLUMNS, caption, f"tab:claims-{part['part']}", HEAD, body, first_head=True)


def titled(item: dict) -> str:
    """The contents' entry of the next table or figure set and, if the paper numbers it, its caption's label."""
    label = f"\\renewcommand{{\\swmlabel}}{{{tex_escape(item['number'])} (ours)}}\n" if "number" in item else ""
    return f"\\renewcommand{{\\swmtitle}}{{{tex_escape(paper_parts.title(item))}}}\n{label}"


def set_table(path: str, item: dict) -> str:
    return f"{titled(item)}\\input{{{path}}}\n"


def set_figure(path: str, item: dict) -> str:
    return (
        f"{titled(item)}\\begin{{swmset}}{{figure}}\n"
        f"\\includegraphics[width=\\linewidth,height=0.42\\textheight,keepaspectratio]{{{path}}}\n"
        f"\\caption{{{tex_escape(item['title'])} (\\texttt{{{tex_escape(path)}}}).}}\n\\end{{swmset}}\n"
    )


SET = {"table": set_table, "figure": set_figure}  # a shown item by its kind


def set_compared(table: str) -> str:
    """The paper's numbers beside ours, whose caption opens with the paper's table: no number of ours."""
    return titled({"title": f"The paper's numbers beside ours: {table}"}) + f"\\swmshowcompared{{{key(table)}}}\n"


class Body:
    """The sections, from the parts, the claims (with their robustness), the documents given and
    the paper's tables (the names of paper.yaml)."""

    def __init__(self, parts: list[dict], claims: list[dict], sure: dict[str, dict], documents: list[str], paper):
        self.parts, self.claims, self.sure, self.paper = parts, claims, sure, list(paper)
        self.documents = {(("table" if p.endswith(".tex") else "figure"), Path(p).stem): p for p in documents}
        placed = paper_parts.part_of(parts)
        unknown = [t for kind, t in placed if kind == "compared" and t not in self.paper]
        if unknown:
            raise ArtifactError(f"{paper_parts.FILE}: shows '{unknown[0]}', which is no table of the paper's numbers")
        self.left = {
            "claims": [c for c in claims if ("claim", c["id"]) not in placed],
            "documents": [k for k in self.documents if k not in placed],
            "compared": [t for t in self.paper if ("compared", t) not in placed],
        }

    def shown(self, item: dict) -> str:
        kind, name = paper_parts.shown(item)
        if kind == "compared":
            return set_compared(name)
        path = self.documents.get((kind, name))
        if path is None:  # a table or figure this config does not build
            return ""
        return SET[kind](path, item)

    def section(self, part: dict, claims: list[dict], items: list[str]) -> str:
        head = f"\\clearpage\n\\section{{{tex_escape(part['title'])}}}\\label{{sec:{part['part']}}}\n"
        where = f"\\noindent Of the paper: {tex_escape(part['paper'])}.\n\n"
        return head + where + claims_table(part, claims, self.sure) + "".join(items)

    def text(self) -> str:
        out = []
        for part in self.parts:
            claims = [c for c in self.claims if c["id"] in part["claims"]]
            out.append(self.section(part, claims, [self.shown(item) for item in part["show"]]))
        left = self.left
        if any(left.values()):
            items = [
                *(SET[kind](self.documents[kind, name], {"title": name}) for kind, name in left["documents"]),
                *map(set_compared, left["compared"]),
            ]
            out.append(self.section(paper_parts.BEYOND, left["claims"], items))
        return "".join(out)


GLANCE = r"""\section{{The verdicts at a glance}}\label{{sec:glance}}
\renewcommand{{\swmtitle}}{{The forest plot: every claim of a number against the paper's}}
\begin{{swmset}}{{figure}}
\includegraphics[width=\linewidth,height=0.82\textheight,keepaspectratio]{{{forest}}}
\caption{{Every claim of a number (a value, a range or a ratio), per object count: our estimate (dot) and
its interval (line), the paper's number (the line at 1) and the band the margin allows around it (grey), each as
a fraction of the paper's number, one panel per part of the paper; the colour is the verdict. A triangle at the
axis's edge lies beyond it; a claim of zero, or of a range the paper prints no number for, is not drawn.}}\label{{fig:forest}}
\end{{swmset}}
\clearpage
\noindent {verdicts} The correction over the ledger: {correction}.
\renewcommand{{\swmtitle}}{{The heat map: every verdict along each robustness axis}}
\begin{{swmset}}{{figure}}
\includegraphics[width=\linewidth,height=0.78\textheight,keepaspectratio]{{{heatmap}}}
\caption{{Every claim's verdict as built and along each robustness axis (a seed left out, another build, upright
boxes), coloured by the verdict; a cell of the seeds left out is grey, with the share that agrees, when they do not
all agree with the verdict as built. The claims of wall time, not run here, are judged apart on this build's
timings: \ReproTimed.}}\label{{fig:heatmap}}
\end{{swmset}}
"""


def glance(forest: str, heatmap: str, correction: dict | None) -> str:
    """The section of the forest plot and the heat map, after the policy in a paragraph."""
    said = policy.caption_correction(correction) if correction else "not recorded (a claims file of an older build)"
    return GLANCE.format(verdicts=policy.caption_verdicts(), correction=said, forest=forest, heatmap=heatmap)
