"""The smoke DAG end to end in a scratch copy: outputs, reruns, determinism."""

import ast
import hashlib
import json
import re
import shutil
import subprocess
from contextlib import contextmanager

import pyarrow.parquet as pq
import pytest
import yaml
from snakemake.settings.types import MaxJobsPerTimespan

from conftest import SMOKE, snakemake
from swm.audit import timed
from swm.results import outputs
from swm.results import verdicts

DATA_OUTPUTS = [
    "data/N3/seed0/episodes.parquet",
    "data/N3/seed0/train.parquet",
    "data/N3/seed0/val.parquet",
    "data/N3/seed0/test.parquet",
    "data/N3/seed0/split.json",
    "data/heldout/N3/episodes.parquet",
    "data/planning/train.parquet",
    "data/planning/split.json",
]


def planned(project, *targets) -> list[tuple[str, dict]]:
    """(rule, wildcards) of every job a dry run would execute."""
    out = snakemake(project, *SMOKE, "-n", *targets).stdout
    jobs = []
    for block in re.split(r"^\s*(?:localrule|rule) ", out, flags=re.M)[1:]:  # grouped jobs are indented
        rule = block.split(":", 1)[0]
        found = re.search(r"^\s+wildcards: (.*)$", block, re.M)
        wildcards = dict(kv.split("=", 1) for kv in found[1].split(", ")) if found else {}
        jobs.append((rule, wildcards))
    return jobs


def planned_jobs(project, *targets) -> dict[str, int]:
    """Job counts per rule of a dry run (empty when there is nothing to do)."""
    out = snakemake(project, *SMOKE, "-n", *targets).stdout
    table = out.split("Job stats:")[1].split("Reasons:")[0] if "Job stats:" in out else ""
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M) if m[1] != "total"}


@contextmanager
def edited(path, old=None, new="\n_EDITED = True\n"):
    """Replace ``old`` by ``new`` in the file (default: append a line of code), then restore it."""
    original = path.read_text()
    if old is not None:
        assert original.count(old) == 1, f"{old!r} is not unique in {path}"
    path.write_text(original + new if old is None else original.replace(old, new))
    try:
        yield
    finally:
        path.write_text(original)


def digests(project, paths):
    return {p: hashlib.sha256((project / p).read_bytes()).hexdigest() for p in paths}


def test_smoke_dag_builds_data_with_provenance(smoke_project):
    for path in DATA_OUTPUTS:
        assert (smoke_project / path).stat().st_size > 0, path
    meta = json.loads((smoke_project / "data/N3/seed0/split.json").read_text())
    assert meta["guard"] == "passed"
    assert sum(s["episodes"] for s in meta["splits"].values()) == 12
    assert all(s["hard_transitions"] <= s["transitions"] for s in meta["splits"].values())
    prov = json.loads(pq.read_schema(smoke_project / "data/N3/seed0/train.parquet").metadata[b"swm.provenance"])
    assert prov["verb"] == "split" and "data/N3/seed0/episodes.parquet" in prov["inputs"]
    assert "swm/data/split.py" in prov["code"] and "swm/state.py" in prov["code"]
    assert "swm/sim/env.py" not in prov["code"]  # splitting needs no simulator
    assert {"numpy", "mujoco", "pyarrow"} <= set(prov["versions"])
    log = (smoke_project / "logs/generate/N3/seed0.log").read_text()
    assert "12/12" in log and "success rate" in log


def test_complete_run_has_nothing_to_do(smoke_project):
    assert planned_jobs(smoke_project) == {}


def test_a_finished_run_does_not_wait_out_the_rate_limiters_timespan(smoke_project):
    """profiles/default/ gives Snakemake's job-rate limiter a timespan of minutes, and the
    limiter's last timer would keep a finished run's process alive that long; the workflow
    cancels it when the run ends (else: TimeoutExpired)."""
    profile = yaml.safe_load((smoke_project / "profiles/default/config.yaml").read_text())
    timespan = MaxJobsPerTimespan.parse_choice(profile["max-jobs-per-timespan"]).timespan
    assert timespan >= 120, "a short timespan would hide the wait in the run's own time"
    # the timing table and the report that reads it, so the tree stays complete for the next tests
    snakemake(smoke_project, *SMOKE, "--forcerun", "timing", timeout=timespan / 2)
    assert planned_jobs(smoke_project) == {}


def test_touching_a_source_file_reruns_nothing(smoke_project):
    (smoke_project / "swm/sim/policies.py").touch()
    (smoke_project / "swm/data/generate.py").touch()
    assert planned_jobs(smoke_project) == {}


@contextmanager
def body_edit(path, function: str):
    """A one-line edit to the body of top-level ``function`` (a def or a class) of ``path``, then
    restore it: the kind of edit a job's key sees when the job can call it."""
    original = path.read_text()
    lines = original.splitlines(keepends=True)
    first = next(n for n in ast.parse(original).body if getattr(n, "name", None) == function).body[0].lineno - 1
    indent = lines[first][: len(lines[first]) - len(lines[first].lstrip())]
    path.write_text("".join([*lines[:first], f"{indent}_edited = True\n", *lines[first:]]))
    try:
        yield
    finally:
        path.write_text(original)


def test_editing_the_scripted_policy_reruns_the_data_jobs(smoke_project):
    with body_edit(smoke_project / "swm/sim/policies.py", "scripted_action"):
        jobs = planned_jobs(smoke_project)
    assert jobs.get("generate") == 3 and jobs.get("split") == 2, jobs  # prediction, held-out, planning
    assert planned_jobs(smoke_project) == {}  # reverted: checksums match again


def test_editing_a_module_no_data_job_imports_reruns_nothing(smoke_project):
    with edited(smoke_project / "swm/models/dense.py"):
        assert planned_jobs(smoke_project, "all_data") == {}


def test_editing_the_split_module_reruns_splits_only(smoke_project):
    with body_edit(smoke_project / "swm/data/split.py", "assign_episodes"):
        jobs = planned_jobs(smoke_project, "all_data")
    assert jobs.get("split") == 2  # prediction and planning data
    assert "generate" not in jobs, jobs


def test_a_definition_no_job_can_call_reruns_nothing(smoke_project):
    with edited(smoke_project / "swm/config.py"):  # a new top-level name: in no job's reach
        assert planned_jobs(smoke_project) == {}
    with body_edit(smoke_project / "swm/config.py", "ablation_names"):
        assert planned_jobs(smoke_project) == {}  # ablation_names: the workflow's, no job's


def deterministic_outputs(project) -> list[str]:
    """Every output but timings (latency, plan time) and the files that show them."""
    roots = ("data", "results", "tables", "figures")
    paths = [str(p.relative_to(project)) for root in roots for p in (project / root).rglob("*") if p.is_file()]
    assert {"tables/efficiency.tex", "tables/timing.tex"} <= set(timed.patterns())
    return timed.reproducible(paths)


def test_rebuilding_everything_gives_identical_bytes(smoke_project):
    paths = deterministic_outputs(smoke_project)
    assert len(paths) > 40
    before = digests(smoke_project, paths)
    snakemake(smoke_project, *SMOKE, "--forceall")
    assert digests(smoke_project, paths) == before


TABLES = tuple(outputs.declared("tables"))  # every table the table verb builds


def test_smoke_dag_builds_every_table_and_figure(smoke_project):
    for name in TABLES:
        text = (smoke_project / f"tables/{name}.tex").read_text()
        assert text.startswith("% ") and "\\begin{tabular}" in text and "1 seed" in text, name
    for name in outputs.declared("figures"):
        for suffix in ("pdf", "png"):
            assert (smoke_project / f"figures/{name}.{suffix}").stat().st_size > 1000
    assert "\\newcommand" in (smoke_project / "tables/numbers.tex").read_text()
    comparison = (smoke_project / "tables/comparison.tex").read_text()
    assert "sparse F1 & 3 & 0.867 & $0." in comparison  # the paper beside our N=3 ...
    assert "sparse F1 & 5 & 0.802 & -- & -- & --" in comparison  # ... and N=5, which smoke does not run
    metric = json.loads((smoke_project / "results/metrics/onestep/sparse/N3/seed0.json").read_text())
    assert metric["split"] == "test" and metric["subset"] == "hard" and "oracle_gate" in metric


def test_smoke_dag_checks_every_claim_of_the_ledger(smoke_project):
    from swm.reproduction.ledger import read_ledger

    ledger = read_ledger(str(smoke_project / "workflow/reference/claims.yaml"))
    document = json.loads((smoke_project / "results/claims.json").read_text())
    assert [c["id"] for c in document["claims"]] == [c["id"] for c in ledger]
    assert all(c["verdict"] in verdicts.VERDICTS for c in document["claims"])
    assert sum(document["counts"].values()) == len(ledger)
    ran = [c for c in document["claims"] if c["verdict"] != verdicts.NOT_RUN]
    assert len(ran) >= 30, document["counts"]  # one N and one seed still check most claims
    absent = {c["id"]: c["detail"]["why"] for c in document["claims"] if c["verdict"] == verdicts.NOT_RUN}
    assert "C03" in absent and "N=5" in absent["C03"]  # smoke has no N=5
    tex = (smoke_project / "tables/claims.tex").read_text()
    assert all(f"{c['id']} & " in tex for c in ledger)


def test_generated_tables_compile_with_pdflatex(smoke_project, tmp_path):
    if shutil.which("pdflatex") is None:
        raise AssertionError("pdflatex not found: run ./install.sh")
    inputs = "\n".join(f"\\input{{{smoke_project}/tables/{name}.tex}}" for name in (*TABLES, "comparison", "claims"))
    (tmp_path / "doc.tex").write_text(
        "\\documentclass{article}\n\\usepackage{booktabs,longtable,array}\n\\usepackage{amsmath}\n"
        f"\\input{{{smoke_project}/tables/numbers.tex}}\n"
        f"\\begin{{document}}\n{inputs}\n\\end{{document}}\n"
    )
    done = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "doc.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stdout[-3000:]
    assert (tmp_path / "doc.pdf").stat().st_size > 0


def test_editing_the_sparse_module_reruns_sparse_jobs_only(smoke_project):
    with edited(smoke_project / "swm/models/sparse.py"):
        jobs = planned(smoke_project)
    trained = {w["model"] for rule, w in jobs if rule == "train"}
    sweep = {f"sparse_ls{lam}" for lam in ("0", "0.05", "0.2", "0.5", "1")}
    fractions = {f"sparse_frac{f}" for f in ("0.1", "0.25", "0.5")}
    variants = {"sparse_converged", "sparse_all"}  # the rollout diagnosis's
    assert trained == {"sparse", "sparse_invariant", "sparse_contact", *sweep, *fractions, *variants}
    assert not any(rule.startswith(("generate", "split")) for rule, _ in jobs)
    assert {w["condition"] for rule, w in jobs if rule == "plan"} == {
        "sparse_contact",
        "sparse_round1",
        "sparse_contact_authors",
        "sparse_contact_warm_best",
    }
    evaluated = {w["model"] for rule, w in jobs if rule.startswith("evaluate") and "model" in w}
    assert evaluated == trained - {"sparse_contact"}  # planning models are judged by planning only
    assert ("evaluate_qualitative", {"n": "3", "seed": "0"}) in jobs  # it shows sparse predictions
    assert {w.get("table") for rule, w in jobs if rule == "table"} == set(TABLES)  # every table shows sparse


SPARSE = "lambda_s: 0.2, epochs: 15, style: {label: sparse, colour: '#1f77b4'}}"  # config.yaml's sparse entry, its end


def test_changing_lambda_s_reruns_only_the_jobs_that_use_it(smoke_project):
    with edited(smoke_project / "config.yaml", SPARSE, SPARSE.replace("lambda_s: 0.2", "lambda_s: 0.3")):
        jobs = planned(smoke_project)
    uses_it = {"sparse", "sparse_frac0.1", "sparse_frac0.25", "sparse_frac0.5"}  # the series retrains sparse's entry
    assert {w["model"] for rule, w in jobs if rule == "train"} == uses_it
    assert {w["model"] for rule, w in jobs if rule.startswith("evaluate") and "model" in w} == uses_it
    assert not any(rule.startswith(("generate", "split")) for rule, _ in jobs)


def test_a_models_style_reruns_the_tables_and_figures_alone(smoke_project):
    with edited(smoke_project / "config.yaml", SPARSE, SPARSE.replace("#1f77b4", "#1f77b5")):
        jobs = planned_jobs(smoke_project)
    assert jobs.keys() - {"reproduction", "all"} <= {"table", "figure"} and jobs["table"] > 0, jobs


ENV = "swm/sim/env.py"


def test_comment_and_docstring_edits_plan_no_job(smoke_project):
    with edited(
        smoke_project / ENV,
        "        mujoco.mj_forward(self.model, self.data)\n        self.steps = 0",
        "        # boxes are placed; let MuJoCo compute the derived quantities\n"
        "        mujoco.mj_forward(self.model, self.data)\n        self.steps = 0",
    ):
        assert planned_jobs(smoke_project) == {}
    with edited(smoke_project / ENV, "N boxes on a walled table", "N cubes on a table with walls,"):
        assert planned_jobs(smoke_project) == {}


def job_set(jobs):
    return sorted((rule, tuple(sorted(w.items()))) for rule, w in jobs)


def test_a_one_token_code_edit_plans_what_the_module_feeds(smoke_project):
    everything = job_set(planned(smoke_project, "--forceall"))
    with edited(smoke_project / ENV, "math.cos(yaw / 2)", "math.cos(yaw / 2.0)"):
        jobs = job_set(planned(smoke_project))
    assert jobs == everything  # all data comes from the simulator, so every job depends on it


def test_editing_a_module_loaded_by_name_reruns_the_jobs_that_load_it(smoke_project):
    with edited(smoke_project / "swm/models/budget.py"):
        jobs = planned(smoke_project)
    trained = {w["model"] for rule, w in jobs if rule == "train"}
    assert trained == {"dense_matched", "oc_abs", "oc_res"}  # the models sized with `match`
    assert not any(rule in ("generate", "split") for rule, _ in jobs)
    with edited(smoke_project / "swm/models/noop.py"):
        jobs = planned(smoke_project)
    assert {w["model"] for rule, w in jobs if rule in ("train", "evaluate")} == {"noop"}


def conditions_planned(jobs, rule="plan"):
    return {w["condition"] for r, w in jobs if r == rule}


def test_planner_edits_rerun_the_episodes_of_the_conditions_that_run_them(smoke_project):
    with edited(smoke_project / "swm/plan/oracle.py"):
        jobs = planned(smoke_project)
    assert conditions_planned(jobs) == conditions_planned(jobs, "planstats") == {"oracle"}
    assert not any(rule in ("generate", "split", "train", "evaluate") for rule, _ in jobs)
    with body_edit(smoke_project / "swm/plan/cem.py", "CEM"):
        planners = conditions_planned(planned(smoke_project))
    assert planners == {
        "oracle",
        "sparse_contact",
        "dense_planning",
        "sparse_round1",
        "dense_round1",
        "sparse_contact_authors",
        "sparse_contact_warm_best",
    }
    with body_edit(smoke_project / "swm/plan/baseline.py", "Baseline"):
        assert conditions_planned(planned(smoke_project)) == {
            "scripted",
            "random",
            "scripted_authors",
            "random_authors",
        }


def test_recorded_code_is_the_code_the_rule_is_keyed_on(smoke_project, study):
    """Provenance records exactly the code whose key the rule carries."""
    from swm import codegraph, provenance
    from swm.verbs import VERBS
    from swm.config import model_spec
    from swm.models import family_module, training_modules
    from swm.results import outputs

    def family(name):
        return family_module(model_spec(study, name)["kind"])

    def trained(name):
        return training_modules(model_spec(study, name))

    expected = {
        "data/N3/seed0/episodes.parquet": ("generate",),
        "data/planning/test.parquet": ("split",),
        "results/models/dense_matched/N3/seed0/model.pt": ("train", *trained("dense_matched")),
        "results/models/sparse/N3/seed0/curve.json": ("train", *trained("sparse")),
        "results/metrics/onestep/dense_matched/N3/seed0.json": ("onestep", family("dense_matched")),
        "results/metrics/efficiency/oc_abs/N3/seed0.json": ("efficiency", family("oc_abs")),
        "results/metrics/onestep/noop/N3/seed0.json": ("onestep", family("noop")),
        "results/metrics/qualitative/N3/seed0.json": ("qualitative", family("sparse"), family("dense")),
        "tables/headline.tex": ("table", "swm.render.tables:headline"),  # its builder, loaded by name
        "tables/rollout_diagnosis.tex": ("table", outputs.loaded("tables", "rollout_diagnosis")),
        "tables/numbers.tex": ("numbers",),  # its macros are data: an input, not code loaded by name
        "tables/timing.tex": ("numbers",),  # plan time alone: no macro set's
        "figures/deadband.pdf": ("figure", "swm.render.figures:deadband"),
        "figures/qualitative.png": ("figure", "swm.render.figures:qualitative"),
        "results/planning/oracle/seed0/episodes0-1.parquet": ("plan", "swm.plan.oracle"),
        "results/plantime/scripted/seed0/episodes1-2.json": ("plan", "swm.plan.baseline"),
        "results/planning/sparse_contact/seed0/episodes0-1.parquet": (
            "plan",
            "swm.plan.learned",
            family("sparse_contact"),
        ),
        "results/metrics/planning/dense_round1/N3/seed0.json": ("planstats",),
    }
    for path, (verb, *loaded) in expected.items():
        record = provenance.read(smoke_project / path)
        assert record["verb"] == verb, path
        assert codegraph.key(record["code"], record["environment"]) == codegraph.job_key(
            [VERBS[verb].module], loaded
        ), path


def test_one_reader_gives_the_record_of_every_artifact_format(smoke_project, tmp_path):
    from swm import provenance
    from swm.errors import ArtifactError

    made_by = {
        "data/N3/seed0/train.parquet": "split",
        "data/N3/seed0/split.json": "split",
        "results/models/sparse/N3/seed0/model.pt": "train",
        "results/metrics/onestep/sparse/N3/seed0.json": "onestep",
        "tables/ladder.tex": "table",
        "figures/qualitative.pdf": "figure",
        "figures/qualitative.png": "figure",
    }
    for path, verb in made_by.items():
        record = provenance.read(smoke_project / path)
        assert record["verb"] == verb, path
        assert {"args", "config", "inputs", "code", "git", "versions"} <= set(record), path
        assert all(
            len(d) == 64 for d in [*record["inputs"].values(), *(c.split()[0] for c in record["code"].values())]
        ), path
    assert provenance.read(smoke_project / "tables/ladder.tex")["args"]["name"] == "ladder"
    foreign = tmp_path / "notes.json"
    foreign.write_text('{"a": 1}')
    for bad in (foreign, tmp_path / "missing.parquet", smoke_project / "config.yaml"):
        try:
            provenance.read(bad)
        except ArtifactError as err:
            assert str(bad) in str(err)
        else:
            raise AssertionError(f"{bad}: read without error")


@pytest.mark.parametrize("verb", ["deadband", "rollout"])
def test_an_evaluation_job_covers_every_kind_and_reruns_on_any_of_their_verbs(smoke_project, verb):
    """One job per (model, N) runs every metric kind of every seed; an edit to one kind's
    verb reruns those jobs and no training."""
    with body_edit(smoke_project / f"swm/eval/{verb}.py", verb):
        jobs = planned(smoke_project)
    evaluated = sorted(w["model"] for rule, w in jobs if rule == "evaluate")
    prediction_models = {
        w["model"] for rule, w in planned(smoke_project, "--forceall") if rule == "train" and w["data"] != "planning"
    }  # planning models are judged by planning
    assert len(evaluated) == len(set(evaluated)) and set(evaluated) == prediction_models
    assert not any(rule in ("generate", "split", "train", "evaluate_qualitative") for rule, _ in jobs)
    for kind in bundled_kinds():
        assert (smoke_project / f"results/metrics/{kind}/oc_res/N3/seed0.json").is_file(), kind


def bundled_kinds() -> list[str]:
    """The metric kinds that share the one evaluation job per (model, N), as they declare."""
    from swm.eval.kinds import BUNDLE, metric_kinds

    return [kind for kind, metric in metric_kinds().items() if metric["job"] == BUNDLE]


def test_an_invocation_of_a_grouped_job_run_alone_writes_the_same_bytes(smoke_project, tmp_path):
    import shlex

    from conftest import swm_cli

    log = smoke_project / "logs/evaluate/dense_N3.log"
    kinds = bundled_kinds()
    assert len(kinds) >= 6 and {"transfer", "rollout"} <= set(kinds)
    assert all((smoke_project / f"results/metrics/{kind}/dense/N3/seed0.json").is_file() for kind in kinds)
    assert log.read_text().count("swm work:") == len(kinds)  # every bundled metric kind of dense, in one process
    out = "results/metrics/deadband/dense/N3/seed0.json"
    config = json.dumps(
        {**json.loads((smoke_project / out).read_text())["provenance"]["config"]}, sort_keys=True, separators=(",", ":")
    )
    args = [
        "deadband",
        "--checkpoint",
        "results/models/dense/N3/seed0/model.pt",
        "--data",
        "data/N3/seed0/test.parquet",
        "--seed",
        "0",
        "--config",
        config,
        "--out",
        out,
    ]
    before = (smoke_project / out).read_bytes()
    swm_cli(smoke_project, *args)
    assert (smoke_project / out).read_bytes() == before, shlex.join(args)


def test_every_artifact_is_readable_by_the_group(smoke_project):
    """Under umask 022 (conftest runs Snakemake so) artifacts get 0644, not the 0600 of the
    atomic writer's temporary file."""
    import stat

    paths = [p for root in ("data", "results", "tables", "figures") for p in (smoke_project / root).rglob("*")]
    files = [p for p in paths if p.is_file()]
    assert len(files) > 60
    for path in files:
        mode = stat.S_IMODE(path.stat().st_mode)
        assert mode == 0o644, (path, oct(mode))


def test_a_jobs_log_starts_with_the_command_that_rebuilds_its_outputs(smoke_project, tmp_path):
    import shlex

    from conftest import swm_cli
    from swm.cli import COMMAND_MARK

    project = shutil.copytree(smoke_project, tmp_path / "project", symlinks=True)
    first = (project / "logs/train/dense_N3.log").read_text().splitlines()[0]
    assert first.startswith(f"{COMMAND_MARK} python -m swm train "), first
    words = shlex.split(first.removeprefix(COMMAND_MARK))[3:]  # after `python -m swm`
    out = project / words[words.index("--out") + 1]
    before = out.read_bytes()
    out.unlink()
    swm_cli(project, *words)
    assert out.read_bytes() == before


def test_adding_a_seed_plans_only_that_seeds_jobs_and_what_reads_them(smoke_project, tmp_path):
    """Training and evaluation jobs cover one block of seeds (swm.jobs.seed_blocks), so a seed
    of a new block reruns no job of the seeds already built; only the tables, figures and
    claims that read every seed run again."""
    from swm.jobs import seed_blocks

    project = shutil.copytree(smoke_project, tmp_path / "project", symlinks=True)
    assert seed_blocks([0, 1, 2, 3, 9, 10]) == {0: [0, 1, 2], 1: [3, 9], 2: [10]}
    study = project / "workflow/profiles/smoke/study.yaml"
    study.write_text(study.read_text().replace("seeds: [0]", "seeds: [0, 3]"))
    jobs = planned(project)
    seeds = {w["seed"] for _, w in jobs if "seed" in w} | {
        w.get("dataset", "").rsplit("seed", 1)[-1] for _, w in jobs if "dataset" in w
    }
    assert seeds <= {"3", ""}, sorted(seeds)  # no job of seed 0 (planning data is seed-free)
    rules = {rule for rule, _ in jobs}
    assert {"train_seeds1", "evaluate_seeds1", "generate", "split"} <= rules
    assert not rules & {"train", "evaluate"}  # block 0's rules: nothing of seed 0 reruns
