"""The artifacts that hold wall times: the only ones a rerun does not reproduce byte for
byte. The byte-identity tests and CI's Slurm stage compare every other artifact.

    find data results tables figures -type f | python -m swm.audit.timed   # the reproducible ones

No job imports this module, so editing it reruns nothing."""

import fnmatch
import sys

from swm import config
from swm.eval.kinds import metric_kinds
from swm.results import outputs, reads
from swm.results.lineage import SUFFIX as LINEAGE


def patterns() -> list[str]:
    """Shell patterns of the timed artifacts: the files of a timed metric kind (its METRIC
    says so) and of plan time, and each table or macro file made from them (what it reads,
    swm.results.reads)."""
    kinds = {kind for kind, metric in metric_kinds().items() if metric["timed"]} | {"plantime"}
    study = config.load_study()
    shown = [
        name
        for kind in ("tables", "macros")
        for name in outputs.declared(kind)
        if any(metric in kinds for metric, _, _ in reads.reads(kind, name, study))
    ]
    return [
        *(f"results/metrics/{kind}/*" for kind in kinds),
        "results/plantime/*",
        *(f"tables/{name}.tex{side}" for name in shown for side in ("", LINEAGE)),
        *(f"tables/claims_timed.tex{side}" for side in ("", LINEAGE)),  # the claims of wall time
        "results/claims_timed.json",
    ]


def reproducible(paths: list[str]) -> list[str]:
    """``paths`` without the timed artifacts, sorted."""
    timed = patterns()
    return sorted(p for p in paths if not any(fnmatch.fnmatch(p, pattern) for pattern in timed))


if __name__ == "__main__":
    print("\n".join(reproducible(sys.stdin.read().split())))
