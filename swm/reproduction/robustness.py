"""Verb `robustness`: each claim's verdict along every axis we can move (one seed out, all seeds, each
reference build of ``workflow/reference/builds/``, upright boxes), robust when all agree. A reference
is made by `python -m swm.reproduction.robustness OTHER/results/claims.json --made YYYY-MM-DD --how
TEXT --out FILE` (docs/environment.md gives the whole recipe)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml
from scipy import stats

from swm.errors import ArtifactError
from swm.io import read_json, write_json, write_text
from swm.provenance import latex_header
from swm.results import verb
from swm.results.verdicts import EARLIER, NOT_RUN, VERDICTS
from swm.reproduction.equivalence import ALPHA
from swm.results.latex import ragged_columns, row
from swm.reproduction.axes import agreement
from swm.reproduction.claims import longtable
from swm.reproduction.judging import PAPER_SEEDS
from swm.reproduction.ledger import plain_tex
from swm.verb import Contract

WIDTHS = {"id": 0.045, "verdict": 0.08, "axis": 0.085, "robust": 0.05}  # of the line; "moved by" takes the rest


def columns(axes: int) -> str:
    fixed = [WIDTHS["id"], WIDTHS["verdict"], *[WIDTHS["axis"]] * axes, WIDTHS["robust"]]
    return ragged_columns([*fixed, 0.84 - sum(fixed)])


UPRIGHT = "upright yaw"  # the axis scoring pose error on upright boxes only
# a verdict in a narrow column
SHORT = dict(zip(VERDICTS, ("reproduced", "direction", "undecided", "not repr.", "not run")))
# a reference's verdict of the earlier policy: shown, marked, compared with nothing (lest a change of
# policy count as a change of MuJoCo)
SHORT_EARLIER = dict(zip(EARLIER, ("holds*", "direction*", "inconcl.*", "fails*")))


def short(verdict: str | None) -> str:
    """A verdict in a narrow column: "--" for none, an earlier policy's marked with "*"."""
    if not verdict:
        return "--"
    return SHORT.get(verdict) or SHORT_EARLIER.get(verdict) or verdict


def reference_label(document: dict) -> str:
    """'MuJoCo 4.1.0' from a reference's record of the build it was made from."""
    return f"MuJoCo {document['build']['versions']['mujoco']}"


def read_reference(path: str) -> dict:
    """A reference build's verdicts: YAML, a source of this tree (the audit walks no further)."""
    try:
        document = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise ArtifactError(f"{path}: not a readable reference build ({err})") from None
    missing = [k for k in ("kind", "made", "how", "build", "claims") if k not in (document or {})]
    if missing or document["kind"] != "claims-reference":
        raise ArtifactError(
            f"{path}: not a reference build's verdicts (needs kind claims-reference, made, how, build, claims)"
        )
    return document


def earlier(reference: dict) -> bool:
    """Whether a reference build was judged under the earlier policy (its verdicts so named)."""
    return any(c.get("verdict") in EARLIER for c in reference["claims"].values())


def assess(row: dict, references: list[dict], seeds: int) -> dict:
    """One claim's verdict on every axis, whether it is robust and what moves it."""
    base = row["paper_seeds"] or row["verdict"]
    axes = {"one seed out": row["leave_one_out"]}
    if row["paper_seeds"] is not None:
        axes[f"{seeds} seeds"] = row["verdict"]
    for ref in references:
        axes[reference_label(ref)] = ref["claims"].get(row["id"], {}).get("verdict")
    axes[UPRIGHT] = row["upright"]
    moves = []
    for axis, found in axes.items():
        if axis == "one seed out":
            if found["of"] and found["agree"] < found["of"]:
                moves.append(f"one seed out: {found['agree']} of {found['of']} agree")
        elif found not in (None, NOT_RUN) and found not in EARLIER and found != base:
            moves.append(f"{axis}: {found}" + (" (rests on tilted boxes)" if axis == UPRIGHT else ""))
    return {"id": row["id"], "verdict": base, "axes": axes, "robust": base != NOT_RUN and not moves, "moves": moves}


def table_row(found: dict) -> list[str]:
    """A claim's row: its id, verdict, each axis's (one seed out as how many agree), whether it is robust, what moves it."""
    one_out, *others = found["axes"].values()
    robust = "--" if found["verdict"] == NOT_RUN else "yes" if found["robust"] else "no"
    return [
        found["id"],
        SHORT[found["verdict"]],
        agreement(one_out),
        *map(short, others),
        robust,
        plain_tex("; ".join(found["moves"])),
    ]


def rendered(args: dict, cfg: dict, prov: verb.Provenance) -> tuple[str, dict]:
    document = read_json(args["claims"], required=("kind", "claims", "provenance"))
    references = [read_reference(p) for p in args["references"]]
    seeds = len(document["provenance"]["config"]["seeds"])
    found = [assess(r, references, seeds) for r in document["claims"]]
    ran = [f for f in found if f["verdict"] != NOT_RUN]
    robust = sum(f["robust"] for f in found)
    heads = ["id", "verdict", *found[0]["axes"], "robust", "moved by"]  # one seed out is the first axis
    body = [row(table_row(f)) for f in found]
    refs = "; ".join(
        f"{reference_label(r)}: built {r['made']} at {r['build']['commit'][:7]}"
        + (", judged under the earlier policy" if earlier(r) else "")
        for r in references
    )
    marked = (
        " A verdict marked * is the earlier policy's (holds, holds in direction only, inconclusive, does not "
        "hold), judged otherwise than this build's: shown, not compared, until that reference is rebuilt."
        if any(earlier(r) for r in references)
        else ""
    )
    caption = (
        f"How sure each verdict is: {robust} of {len(ran)} verdicts that ran are robust (every axis agrees). "
        f"Verdict at the paper's seeds ({', '.join(map(str, PAPER_SEEDS))}); one seed out: of the verdicts on "
        "every seed of this build but one, in turn, how many agree with its verdict on all of them (at n seeds "
        f"it judges n-1: at three seeds, two, where t({1 - ALPHA:g}, 1) = {stats.t.ppf(1 - ALPHA, 1):.2f}, so only "
        f"a large effect decides there; below three it is not run; this build has {seeds}); then that "
        "verdict at every seed of this build (when it has more than the paper's), under each "
        "reference build" + (f" ({refs})" if refs else " (none given)") + ", and with pose error "
        "on upright boxes only (a tilted box's yaw is not its heading: a verdict that moves there rests on tilted "
        "boxes); -- where the axis does not apply." + marked
    )
    record = prov()
    text = latex_header(record) + longtable(
        columns(len(heads) - 4), plain_tex(caption), "tab:robustness", row(heads), body
    )
    return text, {"kind": "robustness", "robust": robust, "ran": len(ran), "claims": found, "provenance": record}


ARGUMENTS = verb.arguments(
    files=None,
    claims="results/claims.json of this build",
    references=("reference builds' verdicts (workflow/reference/builds/*.yaml)", "*"),
    json="JSON of every claim's axes",
    out="LaTeX file (a longtable) to write",
    config="JSON: {}",
)


def main(job) -> None:
    text, document = verb.run(job, rendered, "claims", "references")
    write_json(job.args.json, document)
    verb.report(job, f"{document['robust']} of {document['ran']} verdicts robust", verb.write_out(job, text))


CONTRACT = Contract(ARGUMENTS, main)  # no rebuild: its table records no lineage of its numbers


def reference(argv: list[str] | None = None) -> None:
    """A reference file from another build's claims (its verdicts and the build they came from)."""
    parser = argparse.ArgumentParser(prog="python -m swm.reproduction.robustness", description=reference.__doc__)
    parser.add_argument("claims", help="the other build's results/claims.json")
    parser.add_argument("--made", required=True, help="the date of that build, YYYY-MM-DD")
    parser.add_argument("--how", required=True, help="how that build differs and how it was made")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    document = read_json(args.claims, required=("kind", "claims", "provenance"))
    prov = document["provenance"]
    reference_document = {
        "kind": "claims-reference",
        "made": args.made,
        "how": args.how,
        "build": {"commit": prov["git"]["commit"], "versions": prov["versions"], "dirty": prov["git"].get("dirty")},
        "claims": {c["id"]: {"verdict": c["verdict"], "ours": c["ours"]} for c in document["claims"]},
    }
    write_text(args.out, yaml.safe_dump(reference_document, allow_unicode=True, sort_keys=True, width=120))


if __name__ == "__main__":
    sys.exit(reference())
