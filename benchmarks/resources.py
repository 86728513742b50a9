"""Each rule's `mem_mb` and `runtime` from what its jobs' benchmark files measured.

Reads every finished Snakemake run in `.snakemake/log/` (or the `--log` files given) for
the rule and benchmark file of each job, and prints per rule: the jobs measured, the
longest time and the largest peak RSS, and the resources to declare with headroom:
`mem_mb` = twice the peak, rounded up to 500 MB; `runtime` = three times the longest
time in whole minutes, at least 5 (starting Python and torch from a cold shared
filesystem can take a minute). Run it after a from-scratch build of the paper config
(`snakemake -c2 all`) and copy the numbers into the rules.

    python benchmarks/resources.py [--dir PROJECT] [--log FILE ...]
"""

from __future__ import annotations

import argparse
import csv
import math
from collections import defaultdict
from pathlib import Path

from dag import jobs_of

MEM_FACTOR, MEM_STEP = 2, 500  # MB
TIME_FACTOR, MIN_RUNTIME = 3, 5  # minutes


def measured(project: Path, logs: list[Path]) -> dict[str, list[tuple[float, float]]]:
    """rule -> (seconds, peak RSS in MB) of each job benchmarked in those runs."""
    found: dict[str, dict[str, tuple[float, float]]] = defaultdict(dict)
    for log in logs:
        for job in jobs_of(log)[0]:
            with open(project / job["benchmark"]) as f:
                row = next(csv.DictReader(f, delimiter="\t"))
            found[job["rule"]][job["benchmark"]] = (float(row["s"]), float(row["max_rss"]))
    return {rule: list(jobs.values()) for rule, jobs in sorted(found.items())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", type=Path, default=Path("."), help="project directory (default: here)")
    parser.add_argument("--log", type=Path, nargs="+", help="Snakemake logs (default: every finished run)")
    args = parser.parse_args()
    logs = args.log or [
        p for p in sorted((args.dir / ".snakemake/log").glob("*.snakemake.log")) if "Elapsed time:" in p.read_text()
    ]
    if not logs:
        raise SystemExit(f"{args.dir}/.snakemake/log: no finished Snakemake run; build something first")
    print(f"{'rule':22} {'jobs':>5} {'longest s':>10} {'peak MB':>8} {'mem_mb':>7} {'runtime':>8}")
    for rule, jobs in measured(args.dir, logs).items():
        seconds, rss = max(s for s, _ in jobs), max(m for _, m in jobs)
        mem_mb = MEM_STEP * math.ceil(MEM_FACTOR * rss / MEM_STEP)
        runtime = max(MIN_RUNTIME, math.ceil(TIME_FACTOR * seconds / 60))
        print(f"{rule:22} {len(jobs):5d} {seconds:10.1f} {rss:8.0f} {mem_mb:7d} {runtime:8d}")


if __name__ == "__main__":
    main()
