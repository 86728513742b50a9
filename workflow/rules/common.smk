# Shared helpers: config validation, wildcard constraints, config slices and code keys.
import json
import os
import re
import sys
import threading
from pathlib import Path
from functools import lru_cache

from snakemake.io import regex_from_filepattern

sys.path.insert(0, workflow.basedir)  # this tree's swm, not another checkout's
import swm.config as swm_config
import swm.jobs as swm_jobs
import swm.plan as swm_plan
import swm.plan.perseed as swm_perseed
from swm import codegraph
from swm.verbs import VERBS
from swm.declared import DeclarationError, literal
from swm.errors import PipelineError
from swm.eval.kinds import BUNDLE, OWN_JOB, check_jobs, config_slice, metric_kinds
from swm.models import family_module, training_modules
from swm.results import outputs as swm_outputs
from swm.results import parts as swm_parts
from swm.results import reads as swm_reads

# parse only the modules that changed since the last run (swm.codegraph)
codegraph.use_cache(".snakemake/swm/codegraph.json")


# profiles/default/ gives Snakemake's job-rate limiter a timespan of minutes; its last
# timer would keep the finished process alive that long, so a run that ends, well or not,
# cancels it.
def cancel_rate_limiter_timers():
    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()


onsuccess:
    cancel_rate_limiter_timers()


onerror:
    cancel_rate_limiter_timers()


# A bad config or declaration stops here, before any job, with one line naming the key; the
# schema's defaults are filled in as it is checked.
try:
    swm_config.check(config)
    swm_outputs.check_declarations()
    PAPER_PARTS = swm_parts.read(f"{workflow.basedir}/{swm_parts.FILE}")
except PipelineError as err:
    sys.exit(f"error: {err}")

# The Snakemake report's categories: the claims first, then the paper's parts in its order
# (workflow/reference/parts.yaml), each table or figure under its part and its title there.
# The report's menu sorts categories by name (Snakemake 9.27's menu.js, localeCompare), so
# each is numbered.
PARTS = swm_parts.FILE
REPORT_CATEGORY = "0. Claims and reproduction"


def report_place(kind):
    """(category, subcategory) of the report for a table or figure rule: functions of its wildcard."""
    placed, titles = swm_parts.part_of(PAPER_PARTS), swm_parts.titles(PAPER_PARTS)

    def category(wildcards):
        return swm_parts.category(
            PAPER_PARTS, placed.get((kind, wildcards[kind]), swm_parts.BEYOND)
        )

    def title(wildcards):
        return titles.get((kind, wildcards[kind]), wildcards[kind])

    return {"category": category, "subcategory": title}


DATASETS = swm_config.datasets(config)
SPLIT_DATASETS = [name for name, d in DATASETS.items() if d["split_seed"] is not None]

# The planning study (plan.smk's rules; the evaluations and renders that read its episodes):
# Table IV's conditions, then those beside them (config planning.beside), each played at the
# training seeds it depends on (swm.plan.perseed), a slice of its episodes per job.
PLANNING = config["planning"]
CONDITIONS = swm_config.planning_conditions(config)
PLANNING_N = DATASETS["planning"]["n"]
PLANNING_SEEDS = {
    name: swm_perseed.seeds(config["seeds"], c) for name, c in CONDITIONS.items()
}
# the (first, stop) episodes of each of a condition's jobs
SLICES = {name: swm_plan.slices(PLANNING, c) for name, c in CONDITIONS.items()}
EPISODES = "results/planning/{condition}/seed{seed}/episodes{first}-{stop}.parquet"
QUALITATIVE = config["evaluation"]["qualitative"]


wildcard_constraints:
    n=r"\d+",
    seed=r"\d+",
    dataset="|".join(re.escape(name) for name in DATASETS),


CONDA_ENV = (
    "../envs/swm.yaml"  # for --sdm conda; install.sh sets up the same without conda
)

# Scheduling (`priority:`; Snakemake starts the ready jobs of highest priority first): the
# oracle's planning slices, the longest jobs of the DAG and ready from the start, first of
# all; then every stage before the stages that read it, so the long jobs of data and
# training (the planning models, the converged sparse) never run alone at the end while one
# core idles (`python benchmarks/dag.py` prints how close a run's wall time came to
# core-seconds / cores). By rule, `plan` by condition type; any other job 0.
PRIORITY = {"generate": 3, "split": 2, "train": 1, "plan": {"oracle": 4}}

# Training, evaluation and render jobs are short, not much longer than a cluster takes to
# start one job (benchmarks/README.md): on a cluster they share submissions, bundled by group (`group: "train"`,
# `group: "evaluate"`, `group: "render"`) as the slurm profile's group-components say.
# Local runs ignore groups.


# --- code as a param -------------------------------------------------------------------
# Snakemake cannot see what `python -m swm VERB` runs. Each rule carries, as a param, a key of
# the swm code its job can run (swm.codegraph: the definitions its verb reaches, and the
# modules it loads by name), fingerprinted without comments, docstrings or layout: a comment
# edit reruns nothing, a body edit to a function reruns exactly the jobs that can call it.
# With SWM_JOB_CODE set (`python -m swm.keytable`), every job's roots go to that file, a
# JSON line a job: Snakemake evaluates each job's params once as it builds the DAG.
JOB_CODE_LOG = os.environ.get("SWM_JOB_CODE")


@lru_cache(maxsize=None)
def _job_key(verb_modules, loaded_by_name):
    return codegraph.job_key(verb_modules, loaded_by_name)


def code_key(verbs, *loaded_by_name):
    """The key of the code one job runs: ``verbs`` (one name or a tuple) and what they load by name."""
    verbs = (verbs,) if isinstance(verbs, str) else verbs
    verb_modules = tuple(VERBS[v].module for v in verbs)
    if JOB_CODE_LOG:
        with open(JOB_CODE_LOG, "a") as log:
            log.write(json.dumps([verb_modules, loaded_by_name]) + "\n")
    return _job_key(verb_modules, loaded_by_name)


def code_param(verbs, *loaded_by_name):
    """A rule's code param, where it is the same for all of its jobs."""
    return lambda wildcards: code_key(verbs, *loaded_by_name)


# several invocations in one job: swm.jobs.invocations
invocations = swm_jobs.invocations


# --- config slices ---------------------------------------------------------------------
def as_json(obj):
    return json.dumps(obj, sort_keys=True, separators=(",", ":"))


def generation_slice(wildcards):
    d = DATASETS[wildcards.dataset]
    return as_json(swm_config.generation(config, d["n"], d["streams"]))


def split_slice():
    return as_json({"fractions": config["split"]["fractions"]})


# Each rule's resources (mem_mb, runtime in minutes) are what `python benchmarks/resources.py`
# derives from logs/benchmark/ of a from-scratch paper-config build (`snakemake -c2 all`):
# twice the largest peak RSS, rounded up to 500 MB, and three times the longest job in
# whole minutes, at least 5 (starting Python and torch from a cold shared filesystem is
# slow). Measure again when the study grows.
def log_path(stage, name):
    return f"logs/{stage}/{name}.log"


def bench_path(stage, name):
    return f"logs/benchmark/{stage}/{name}.tsv"


# --- models ----------------------------------------------------------------------------
MODEL_NAMES = swm_config.model_names(config)


wildcard_constraints:
    model="|".join(
        re.escape(name) for name in sorted(MODEL_NAMES, key=len, reverse=True)
    ),


def spec(name):
    return swm_config.model_spec(config, name)


def family(name):
    """The module of a model's family, which loading its checkpoint imports by name."""
    return family_module(spec(name)["kind"])


def training_count(data):
    """The object count of the `train` rule's ``data`` wildcard (N3 or planning)."""
    return swm_config.training_count(config, data)


def train_slice(wildcards):
    return as_json(swm_config.training_slice(config, wildcards.model, wildcards.data))


def training_files(split, seeds):
    return lambda wildcards: [
        f"data/{swm_config.training_set(config, wildcards.data, seed)}/{split}.parquet"
        for seed in seeds
    ]


def trained_path(model, data, seed, file="model.pt"):
    """A file that training writes, ``data`` its wildcard (N3 or planning)."""
    return f"results/models/{model}/{data}/seed{seed}/{file}"


def checkpoint_path(model, n, seed):
    return trained_path(model, f"N{n}", seed)


SEED_BLOCKS = swm_jobs.seed_blocks(config["seeds"])


def block_rule(stage, block):
    """A stage's rule name for one block of seeds (the stage's own name for block 0)."""
    return stage if block == 0 else f"{stage}_seeds{block}"


def block_log(name, block):
    """A job's log or benchmark name, its block's seeds appended past block 0."""
    seeds = SEED_BLOCKS[block]
    return name if block == 0 else f"{name}_seeds{seeds[0]}-{seeds[-1]}"


def per_seed(pattern, seeds=None):
    """``pattern`` (with {n} and {model} left as wildcards) for every seed of the study (or
    of ``seeds``, a block's)."""
    return expand(pattern, seed=seeds or config["seeds"], allow_missing=True)


def per_slice(pattern, slices):
    """Input function: ``pattern`` for each (first, stop) of ``slices[condition]`` (plan.smk
    SLICES), at the job's condition and seed."""
    return lambda wildcards: [
        pattern.format(
            condition=wildcards.condition, seed=wildcards.seed, first=first, stop=stop
        )
        for first, stop in slices[wildcards.condition]
    ]


def metric_path(kind, model, n, seed):
    return f"results/metrics/{kind}/{model}/N{n}/seed{seed}.json"


def metric_fields(path):
    """The kind, model, n and seed of a ``metric_path``; None for any other path."""
    found = re.match(
        regex_from_filepattern(metric_path("{kind}", "{model}", "{n}", "{seed}")), path
    )
    return found.groupdict() if found else None


def metric_model(path):
    """The model of a ``metric_path``; None for any other path."""
    fields = metric_fields(path)
    return fields and fields["model"]


def metrics(kind, models, objects=None, seeds=None):
    return expand(
        metric_path(kind, "{model}", "{n}", "{seed}"),
        model=models,
        n=objects or config["objects"],
        seed=seeds or config["seeds"],
    )


# --- metric kinds ----------------------------------------------------------------------
# Each module of swm/eval/ that declares a METRIC is a metric kind (swm.eval.kinds): its
# verb, its config slice, the data it reads and the job that runs it come from there.
METRICS = metric_kinds()


def metric_slice(kind):
    return config_slice(METRICS[kind], config)


def qualitative_path(n, seed):
    return f"results/metrics/qualitative/N{n}/seed{seed}.json"


def checkpoints_of(paths, kinds):
    """The (model, N) of every metric file of ``kinds`` among ``paths``, sorted."""
    found = (metric_fields(path) for path in paths)
    return sorted({(f["model"], f["n"]) for f in found if f and f["kind"] in kinds})


# --- evaluation data -------------------------------------------------------------------
# The data sources a metric kind names (its declaration's `data`): the files it reads for
# one (N, seed), in the order its verb takes them.
def split_data(n, seed):
    """The evaluation split."""
    return [f"data/N{n}/seed{seed}/{config['evaluation']['split']}.parquet"]


def every_count(n, seed):
    """The evaluation split of every object count."""
    return [path for m in config["objects"] for path in split_data(m, seed)]


def heldout_data(n, seed):
    """Whole held-out trajectories."""
    return [f"data/heldout/N{n}/episodes.parquet"]


def split_train_heldout(n, seed):
    """The evaluation split, the train split (its input range) and the held-out episodes."""
    return [
        *split_data(n, seed),
        f"data/N{n}/seed{seed}/train.parquet",
        *heldout_data(n, seed),
    ]


def planning_episodes(condition, seed):
    """The episodes a planning condition's `plan` jobs played at a training seed (plan.smk
    EPISODES, a file per job): what a kind of the planner's visited states replays. Its
    jobs are its own rule's (evaluate.smk), so it takes a condition, not an N."""
    return [
        EPISODES.format(condition=condition, seed=seed, first=first, stop=stop)
        for first, stop in SLICES[condition]
    ]


def nocontact_metrics():
    """The no-contact motion files (evaluate.smk NOCONTACT_CONDITIONS) of every model
    condition of Table IV, at each training seed it is played for (plan.smk PLANNING_SEEDS).
    """
    return [
        metric_path("nocontact", name, PLANNING_N, seed)
        for name in config["planning"]["conditions"]
        if name in NOCONTACT_CONDITIONS
        for seed in PLANNING_SEEDS[name]
    ]


EVALUATION_DATA = {
    "split": split_data,
    "every_count": every_count,
    "heldout": heldout_data,
    "split_train_heldout": split_train_heldout,
    "planning_episodes": planning_episodes,
}
# kinds whose files are per planning condition (their "model" is the condition), as planning's
PLANNING_DATA = "planning_episodes"


def evaluation_files(kind, n, seed):
    return EVALUATION_DATA[METRICS[kind]["data"]](n, seed)


# --- evaluation jobs: one per (model, N, block of seeds), one or several kinds -----------
def evaluation_data(kinds, seeds):
    """Input function: every data file the evaluations of a (model, N) job read."""
    return lambda wildcards: sorted(
        {
            path
            for kind in kinds
            for seed in seeds
            for path in evaluation_files(kind, wildcards.n, seed)
        }
    )


def evaluation_code(kinds):
    return lambda wildcards: code_key(tuple(kinds), family(wildcards.model))


def evaluation_runs(kinds, seeds):
    """Params function: the invocations of every kind for every checkpoint of ``seeds``."""
    return lambda wildcards: invocations(
        (
            kind,
            {
                "checkpoint": checkpoint_path(wildcards.model, wildcards.n, seed),
                "data": evaluation_files(kind, wildcards.n, seed),
                "seed": seed,
                "config": as_json(metric_slice(kind)),
                "out": metric_path(kind, wildcards.model, wildcards.n, seed),
            },
        )
        for kind in kinds
        for seed in seeds
    )


# ---------------------------------------------------------------- render outputs


def declared_inputs(reads):
    """The metric files of resolved reads (swm.results.reads), sorted."""
    found = set()
    for kind, models, objects in reads:
        if (
            kind in ("planning", "plantime")
            or METRICS.get(kind, {}).get("data") == PLANNING_DATA
        ):
            found |= {
                metric_path(kind, c, PLANNING_N, s)
                for c in models
                for s in PLANNING_SEEDS[c]
            }
        elif kind == "qualitative":
            found.add(qualitative_path(QUALITATIVE["n"], QUALITATIVE["seed"]))
        else:
            found |= set(metrics(kind, models, objects=objects))
    return sorted(found)


def outputs_of(kind):
    """{name: (its metric files, its --config as JSON, what building it loads by name)} of
    every output of ``kind``."""
    try:
        return {
            name: (
                declared_inputs(swm_reads.reads(kind, name, config)),
                as_json(swm_reads.config_of(kind, name, config)),
                swm_outputs.loaded(kind, name),
            )
            for name in swm_outputs.declared(kind)
        }
    except (PipelineError, DeclarationError) as err:
        sys.exit(f"error: {err}")
