"""The verdict policy in the words of the claims table's caption, the report's claims HTML (both
naming ``EXPLAINED``) and the PDF's front page, their numbers from ``equivalence`` and a build's
results/claims.json; the caption words the correction its own way, as every build's tables have it."""

from __future__ import annotations

import html

from swm.reproduction import equivalence as eq

EXPLAINED = "docs/claims.md"
# The correction over the ledger as the HTML and the front page state it: what was decided
# (the HTML sets it in bold), then how it was corrected.
DECIDED = "of the {decisive} decided, at most {expected_false} expected false"
CORRECTED = "under {method} at {alpha}; {survive_by} survive " + eq.METHODS["by"]


def caption_correction(fdr: dict) -> str:
    """The claims caption's clause on the correction (results/claims.json's ``correction``)."""
    return (
        f"of the {fdr['decisive']} decided, at most {fdr['expected_false']:g} are expected false under the "
        f"{fdr['method']} correction at {fdr['alpha']:g}, {fdr['survive_by']} survive {eq.METHODS['by']}'s"
    )


def caption_verdicts() -> str:
    """The claims caption's sentences on what each verdict means and what ours is."""
    lo, hi, about = eq.margin_percents()
    return (
        "Reproduced: our interval, which carries our spread over seeds and the paper's own noise, lies within the "
        f"margin of the paper's number ({lo}-{hi}~\\% for a magnitude, {about}~\\% of the compared level for an "
        "equality), or an ordering is significant; not reproduced: it lies wholly outside, or the reverse order is "
        "significant; undecided: neither, with the seeds or episodes that would decide it below (the policy: "
        f"{EXPLAINED}). Ours: the mean over every seed, its {round(100 * eq.LEVEL)}~\\% interval, against the "
        "paper's number (the band that counts as it)."
    )


def margin_html(margin: dict | None) -> str:
    """The HTML's line on the margin (results/claims.json's ``margin``), or none for a file without one."""
    if margin is None:
        return ""
    lo, hi, about = eq.margin_percents(margin["m"])
    others = " and ".join(f"{round(100 * x)} %" for x in margin["sensitivity"])
    return (
        f"<p><strong>Reproduced: within the margin</strong> of the paper's number, with both sides' noise: "
        f"{lo}-{hi} % of a magnitude, {about} % of the compared level for an equality, an ordering significant the "
        f"claimed way (each claim gives its verdict at {others} too; the policy: {EXPLAINED}).</p>\n"
    )


def correction_html(correction: dict | None) -> str:
    """The HTML's line on the correction (results/claims.json's ``correction``)."""
    if correction is None:
        return "<p><strong>Correction over the ledger:</strong> not recorded (a claims file of a build from before it).</p>\n"
    c = correction
    decided = DECIDED.format(decisive=c["decisive"], expected_false=f"{c['expected_false']:g}")
    corrected = CORRECTED.format(method=html.escape(c["method"]), alpha=f"{c['alpha']:g}", survive_by=c["survive_by"])
    return (
        f"<p><strong>{decided[0].upper() + decided[1:]}</strong> {corrected} "
        "(valid however the claims' metrics depend on each other).</p>\n"
    )


# the front page's row on the correction, its numbers macros of the document's preamble
CORRECTION_ROW = (
    "correction & "
    + DECIDED.format(decisive=r"\ReproDecided{}", expected_false=r"\ReproExpectedFalse{}")
    + " "
    + CORRECTED.format(method=r"\ReproCorrectionMethod{}", alpha=r"\ReproAlpha{}", survive_by=r"\ReproSurviveBY{}")
    + r" \\"
)
