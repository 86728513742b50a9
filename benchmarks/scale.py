"""How the whole DAG's wall time grows with seeds and with the object count, on smoke-sized data.

Each configuration is the smoke study (`workflow/profiles/smoke`) with `seeds` or
`objects` (and the ablation and qualitative N with it) changed, built from scratch in a
scratch copy of the project with `snakemake -c2`; `benchmarks/dag.py` then splits its time.

    python benchmarks/scale.py [--seeds 1 3 5] [--objects 3 5 8 12]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from dag import job_seconds, jobs_of, newest_log  # noqa: E402

LAYOUT_12 = {"n": 12, "bound": 0.24, "separation": 0.08}  # config.yaml stops at N = 8


def build(study_edit: dict) -> dict:
    """Build the smoke DAG with ``study_edit`` merged into the smoke study; its time split."""
    with tempfile.TemporaryDirectory(prefix="swm-scale-") as tmp:
        project = Path(tmp)
        for name in ("Snakefile", "config.yaml", "profiles", "workflow", "swm"):
            copy = shutil.copytree if (ROOT / name).is_dir() else shutil.copy2
            copy(ROOT / name, project / name)
        study_path = project / "workflow/profiles/smoke/study.yaml"
        study = {**yaml.safe_load(study_path.read_text()), **study_edit}
        study_path.write_text(yaml.safe_dump(study))
        start = time.perf_counter()
        done = subprocess.run(
            [sys.executable, "-m", "snakemake", "-c2", "--profile", "workflow/profiles/smoke"],
            cwd=project,
            capture_output=True,
            text=True,
        )
        seconds = time.perf_counter() - start
        if done.returncode != 0:
            raise SystemExit(f"{study_edit}: snakemake failed\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
        jobs, wall, cores = jobs_of(newest_log(project))
        totals = [job_seconds(project, job) for job in jobs]
        by_stage: dict[str, float] = {}
        for job, (total, _) in zip(jobs, totals):
            stage = Path(job["benchmark"]).parts[2]
            by_stage[stage] = by_stage.get(stage, 0.0) + total
        return {
            "jobs": len(jobs),
            "wall": wall,
            "call": seconds,
            "job": sum(t for t, _ in totals),
            "work": sum(w for _, w in totals),
            "cores": cores,
            "top": max(by_stage, key=by_stage.get),
            "stages": by_stage,
        }


def with_objects(n: int, base: dict) -> dict:
    layouts = base["env"]["layout"]["by_count"]
    extra = [LAYOUT_12] if n == LAYOUT_12["n"] and all(e["n"] != n for e in layouts) else []
    layout = {**base["env"]["layout"], "by_count": [*layouts, *extra]}
    evaluation = {**base["evaluation"], "qualitative": {**base["evaluation"]["qualitative"], "n": n}}
    return {
        "objects": [n],
        "ablation": {**base["ablation"], "objects": [n]},
        "evaluation": evaluation,
        "env": {**base["env"], "layout": layout},
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="*", default=[1, 3, 5], help="seed counts to build (at N=3)")
    parser.add_argument("--objects", type=int, nargs="*", default=[3, 5, 8, 12], help="object counts (1 seed)")
    args = parser.parse_args()
    base = yaml.safe_load((ROOT / "config.yaml").read_text())
    runs = [(f"seeds={k}, N=3", {"seeds": list(range(k))}) for k in args.seeds]
    runs += [(f"seeds=1, N={n}", {"seeds": [0], **with_objects(n, base)}) for n in args.objects]
    print(f"{'configuration':<18}{'jobs':>6}{'wall s':>9}{'job s':>9}{'work s':>9}{'overhead':>10}  largest stage")
    for label, edit in runs:
        r = build(edit)
        share = ", ".join(f"{k} {v:.0f}" for k, v in sorted(r["stages"].items(), key=lambda kv: -kv[1])[:3])
        print(
            f"{label:<18}{r['jobs']:>6}{r['wall']:>9.1f}{r['job']:>9.1f}{r['work']:>9.1f}"
            f"{1 - r['work'] / r['job']:>10.0%}  {share}",
            flush=True,
        )


if __name__ == "__main__":
    main()
