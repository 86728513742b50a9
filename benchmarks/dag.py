"""Where a Snakemake run's time went: each job's own work against start-up and imports.

For every job of one run (a `.snakemake/log/*.snakemake.log`, by default the newest that
finished), the job time is the `s` column of its benchmark file and the work time is the
`swm work:` line its verb wrote to its log (the seconds spent after start-up and imports).
A job's core-seconds are its threads times its job time (a 2-thread job holds both cores).
Per stage (the benchmark file's folder: the rule, or for evaluations the metric kind; for
planning, the condition's type in the project's config.yaml) it prints jobs, job time,
core-seconds, CPU time (the benchmark's `cpu_time`: below the core-seconds where a job's
threads idle or other load on the machine took its cores), work time and the overhead
share (1 - work / job time); then the run's wall time against its core-seconds divided by
the cores it had: 1.0 means both cores were busy from the first job to the last.

    python benchmarks/dag.py [--log .snakemake/log/....snakemake.log] [--dir PROJECT]

Run it after a from-scratch build of the targets of interest: a rerun's log lists only
the jobs that ran again.
"""

from __future__ import annotations

import argparse
import csv
import re
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from swm.cli import WORK_MARK  # noqa: E402
from swm.config import load_study, planning_conditions  # noqa: E402

JOB = re.compile(r"^(?:local)?rule (\w+):$")
FIELD = re.compile(r"^\s+(log|benchmark|threads|wildcards|jobid): (.+)$")
FINISHED = re.compile(r"^Finished jobid: (\d+)")


def newest_log(project: Path) -> Path:
    logs = sorted((project / ".snakemake" / "log").glob("*.snakemake.log"))
    finished = [p for p in logs if "Elapsed time:" in p.read_text()]
    if not finished:
        raise SystemExit(f"{project}/.snakemake/log: no finished Snakemake run; build something first")
    return finished[-1]


def jobs_of(log: Path) -> tuple[list[dict], float, int]:
    """The run's finished jobs (rule, log, benchmark), its wall time in seconds and its cores: a
    run stopped part-way counts the jobs it finished."""
    jobs, current, finished = [], None, set()
    wall, cores = None, None
    for line in log.read_text().splitlines():
        if m := FINISHED.match(line):
            finished.add(m[1])
        elif m := JOB.match(line):
            current = {"rule": m[1]}
            jobs.append(current)
        elif current is not None and (m := FIELD.match(line)):
            current[m[1]] = m[2].strip()
        elif m := re.match(r"^Elapsed time: (\d+):(\d+):([\d.]+)", line):
            wall = 3600 * int(m[1]) + 60 * int(m[2]) + float(m[3])
        elif m := re.match(r"^Provided cores: (\d+)", line):
            cores = int(m[1])
    if wall is None:
        raise SystemExit(f"{log}: the run did not finish (no 'Elapsed time')")
    return [j for j in jobs if "benchmark" in j and j.get("jobid") in finished], wall, cores or 1


def job_seconds(project: Path, job: dict) -> tuple[float, float, float]:
    """The job's time, its CPU time (every thread's, as its benchmark file measured) and its work."""
    bench = project / job["benchmark"]
    with open(bench) as f:
        row = next(csv.DictReader(f, delimiter="\t"))
    total, cpu = float(row["s"]), float(row["cpu_time"])
    logs = job["log"].split(", ") if "log" in job else []  # a job may have several logs
    text = "".join((project / name).read_text() for name in logs)
    found = re.findall(rf"^{re.escape(WORK_MARK)} ([\d.]+) s$", text, re.M)
    if not found:
        raise SystemExit(f"{job.get('log')}: no '{WORK_MARK}' line; was it written by this version?")
    return total, cpu, sum(map(float, found))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dir", type=Path, default=Path("."), help="project directory (default: here)")
    parser.add_argument("--log", type=Path, help="Snakemake log of the run (default: the newest finished)")
    args = parser.parse_args()
    log = args.log or newest_log(args.dir)
    jobs, wall, cores = jobs_of(log)
    conditions = planning_conditions(load_study(args.dir / "config.yaml"))
    per_stage: dict[str, list[float]] = defaultdict(lambda: [0, 0.0, 0.0, 0.0, 0.0])
    for job in jobs:
        total, cpu, work = job_seconds(args.dir, job)
        stage = Path(job["benchmark"]).parts[2]  # logs/benchmark/<stage>/...
        if stage == "plan":  # planning by condition type: the oracle, learned models, policies
            condition = re.search(r"condition=(\w+)", job["wildcards"])[1]
            stage = f"plan:{conditions[condition]['type']}"
        row = per_stage[stage]
        row[0] += 1
        row[1] += total
        row[2] += int(job.get("threads", 1)) * total  # Snakemake logs `threads:` of every job
        row[3] += cpu
        row[4] += work
    print(f"run {log.name}: {len(jobs)} jobs on {cores} core(s)")
    print(f"{'stage':<14}{'jobs':>6}{'job s':>10}{'core s':>10}{'cpu s':>10}{'work s':>10}{'overhead':>10}")
    for stage, (count, total, core, cpu, work) in sorted(per_stage.items(), key=lambda kv: -kv[1][2]):
        print(f"{stage:<14}{count:>6}{total:>10.1f}{core:>10.1f}{cpu:>10.1f}{work:>10.1f}{1 - work / total:>10.0%}")
    count, total, core, cpu, work = (sum(r[i] for r in per_stage.values()) for i in range(5))
    print(f"{'all':<14}{count:>6}{total:>10.1f}{core:>10.1f}{cpu:>10.1f}{work:>10.1f}{1 - work / total:>10.0%}")
    print(f"wall {wall:.1f} s; core s / cores {core / cores:.1f} s; wall / (core s / cores) {wall * cores / core:.2f}")
    print(f"overhead {1 - work / total:.0%} of job time")


if __name__ == "__main__":
    main()
