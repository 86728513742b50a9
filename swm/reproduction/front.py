"""The reproduction report's page 1: the paper, its central claims with their verdicts, the counts
and the correction in the words replication studies use, and the build (commit, config, locked
environment, processor, seeds, episodes). Every value on it is a macro of the preamble, read from
the job's provenance, its config, the lock and the claims of this build."""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from swm import environment
from swm.reproduction import policy
from swm.reproduction.ledger import plain_tex
from swm.results.verdicts import KNOWN_AS, VERDICTS

TITLE = "Modeling What Changes: Sparse, Residual World Models for Object-Centric Manipulation"
CENTRAL = "Abstract"  # the section of the central claims (the ledger lists the conclusion's where first made)
HASH = hashlib.sha256  # of the config, named on the front page


def config_hash(study: dict) -> str:
    return HASH(json.dumps(study, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def verdict_macro(verdict: str) -> str:
    """'reproduced in direction only' -> 'ReproClaimsReproducedInDirectionOnly'."""
    return "ReproClaims" + "".join(word.capitalize() for word in verdict.split())


def _g(x) -> str:
    return f"{x:.3g}"


def _pair(at: dict, ours: str, paper: str) -> tuple[str | None, str | None]:
    """(ours, the paper's) as the check compares them at one N: a pair, a count or one number."""
    if "a" in at and "b" in at and isinstance(at.get(paper), list):
        return f"{_g(at['a'])} vs {_g(at['b'])}", " vs ".join(map(_g, at[paper]))
    if "ours_count" in at:
        return "{}/{}".format(*at["ours_count"]), "{}/{}".format(*at["paper_count"])
    found = at.get(paper, at.get("paper_gap"))
    return (_g(at[ours]) if isinstance(at.get(ours), (int, float)) else None), (
        _g(found) if isinstance(found, (int, float)) else None
    )


def numbers_line(claim: dict) -> str:
    """One line of a claim's numbers, ours and the paper's in parentheses per object count (a range's
    bounds where the paper prints no number at N); ours as the check says it where it has none."""
    detail = claim.get("detail") or {}
    per_n = sorted((int(k), v) for k, v in detail.items() if k.isdigit() and isinstance(v, dict))
    bounds = detail.get("bounds")
    found = []
    for n, at in per_n:
        ours, paper = _pair(at, "ours", "paper")
        if ours is None:
            continue
        if paper is None and isinstance(bounds, list):
            paper = "--".join(map(str, bounds))
        at_n = f"N={n}: " if len(per_n) > 1 else ""
        found.append(f"{at_n}{ours}" + (f" ({paper})" if paper else ""))
    return "; ".join(found) if found else str(claim["ours"])


def central_rows(claims: list[dict]) -> str:
    """The central claims' rows (id, claim, verdict, ours and the paper's), on one line: a macro's body."""
    return " ".join(
        f"{c['id']} & {plain_tex(c['claim'])} & {c['verdict']} & {plain_tex(numbers_line(c))} \\\\"
        for c in claims
        if c["section"] == CENTRAL
    )


def correction_macros(correction: dict | None) -> dict:
    """The front page's line on the correction: its numbers, or that the claims file has none."""
    if correction is None:
        return {"ReproCorrection": "not recorded (a claims file of a build from before the correction)"}
    return {
        "ReproDecided": str(correction["decisive"]),
        "ReproExpectedFalse": f"{correction['expected_false']:g}",
        "ReproCorrectionMethod": correction["method"],
        "ReproAlpha": f"{correction['alpha']:g}",
        "ReproSurviveBY": str(correction["survive_by"]),
    }


def macros(prov: dict, study: dict, claims_file: tuple, robust: dict, lock: str, tables, figures) -> dict:
    """Every number and identifier page 1 states, by macro name (a value, not yet escaped), but
    the central claims' rows, which are LaTeX already (``ReproCentral``)."""
    counts, claims, correction, _ = claims_file
    commit, dirty = prov["git"]["commit"], prov["git"]["dirty"]
    pins = environment.locked(Path(lock).read_text())
    central = [c for c in claims if c["section"] == CENTRAL]
    return {
        "ReproCommit": commit or "none (not a git checkout)",
        "ReproDirty": {True: "uncommitted changes", False: "as committed", None: "unknown"}[dirty],
        "ReproConfigHash": config_hash(study),
        "ReproHashFunction": HASH().name,
        "ReproEnvironment": ", ".join(f"{d} {pins.get(d, 'not locked')}" for d in environment.DISTRIBUTIONS),
        "ReproProcessor": f"{environment.processor()}, {os.cpu_count()} cores",
        "ReproSeeds": ", ".join(map(str, study["seeds"])),
        "ReproSeedCount": str(len(study["seeds"])),
        "ReproObjects": ", ".join(map(str, study["objects"])),
        "ReproEpisodes": str(study["data"]["prediction"]["episodes"]),
        "ReproHeldout": str(study["data"]["heldout"]["episodes"]),
        "ReproPlanningEpisodes": str(study["planning"]["episodes"]),
        **{verdict_macro(v): str(counts[v]) for v in VERDICTS},
        "ReproClaims": str(sum(counts.values())),
        "ReproCentralCount": str(len(central)),
        "ReproCentralReproduced": str(sum(c["verdict"] == VERDICTS[0] for c in central)),
        **correction_macros(correction),
        "ReproRobust": str(robust["robust"]),
        "ReproRobustOf": str(robust["ran"]),
        "ReproTables": str(len(tables)),
        "ReproFigures": str(len(figures)),
    }


def page(corrected: bool = True) -> str:
    """Page 1, every value a macro of the preamble."""
    counts = "\n".join(f"{v} & \\{verdict_macro(v)} & {plain_tex(KNOWN_AS[v])} \\\\" for v in VERDICTS)
    correction = policy.CORRECTION_ROW if corrected else r"correction & \ReproCorrection \\"
    return rf"""\thispagestyle{{empty}}
\begin{{center}}
{{\LARGE Reproduction report}}\\[4pt]
{{\large ``{TITLE}''}}
\end{{center}}
\noindent\small Every table, figure and number of the paper, rebuilt from its definitions (MuJoCo physics,
the models trained anew at every seed), and each of its \ReproClaims{{}} claims judged on our metrics by one
policy: within a margin of the paper's number, with our noise and the paper's (Section~\ref{{sec:glance}}).
\ReproCentralReproduced{{}} of the \ReproCentralCount{{}} claims of its abstract, its central claims, are reproduced:
\par\smallskip
{{\footnotesize\setlength{{\tabcolsep}}{{3pt}}
\noindent\begin{{tabular}}{{@{{}}>{{\raggedright\arraybackslash}}p{{0.04\linewidth}}>{{\raggedright\arraybackslash}}p{{0.42\linewidth}}>{{\raggedright\arraybackslash}}p{{0.13\linewidth}}>{{\raggedright\arraybackslash}}p{{0.37\linewidth}}@{{}}}}
\toprule
 & the abstract's claim & verdict & ours (the paper's) \\
\midrule
\ReproCentral
\bottomrule
\end{{tabular}}}}
\par\medskip
{{\footnotesize\setlength{{\tabcolsep}}{{3pt}}
\noindent\begin{{tabular}}{{@{{}}lr>{{\raggedright\arraybackslash}}p{{0.62\linewidth}}@{{}}}}
\toprule
verdict & claims & in the words of replication studies (ReScience C, ACM's badges) \\
\midrule
{counts}
\midrule
all & \ReproClaims & \ReproRobust{{}} of the \ReproRobustOf{{}} that ran are robust (every axis agrees) \\
\bottomrule
\end{{tabular}}
\par\smallskip\noindent\begin{{tabular}}{{@{{}}l>{{\raggedright\arraybackslash}}p{{0.8\linewidth}}@{{}}}}
{correction}
wall time & \ReproTimed{{}} (judged apart, on this build's timings: not in the counts) \\
git commit & \texttt{{\ReproCommit}} (\ReproDirty) \\
config & \ReproHashFunction{{}} \texttt{{\ReproConfigHash}} (the study config as the build parsed it, JSON, sorted keys) \\
environment & \ReproEnvironment{{}} (as the lock pins them; each job's rerun key holds those it imports) \\
processor & \ReproProcessor{{}} (this document's build) \\
seeds, $N$ & seeds \ReproSeeds{{}} (\ReproSeedCount{{}}); object counts \ReproObjects \\
episodes & \ReproEpisodes{{}} per $(N, \text{{seed}})$ to train and test, \ReproHeldout{{}} held out per $N$,
 \ReproPlanningEpisodes{{}} planning episodes per condition and seed \\
outputs & \ReproTables{{}} tables, \ReproFigures{{}} figures \\
\end{{tabular}}}}
\normalsize
\clearpage
\tableofcontents
\clearpage
"""
