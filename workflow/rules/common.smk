# Shared helpers: config validation, wildcard constraints, config slices and code inputs.
import ast
import functools
import json
import os
import sys
from pathlib import Path

from snakemake.utils import validate

sys.path.insert(0, workflow.basedir)  # this tree's swm, not another checkout's
import swm.config as swm_config

validate(config, "../schemas/config.schema.yaml")


for _n in sorted(set(config["objects"]) | {config["data"]["planning"]["n"]}):
    swm_config.env_for(
        config, _n
    )  # fails naming env.layout.by_count if n has no layout


wildcard_constraints:
    n=r"\d+",
    seed=r"\d+",


ROOT = Path(workflow.basedir)
CONDA_ENV = (
    "../envs/swm.yaml"  # for --sdm conda; install.sh sets up the same without conda
)


# --- code as input ---------------------------------------------------------------------
# Snakemake cannot see what a `python -m swm VERB` imports, so each rule lists the swm
# source files reachable from its verb's module through the static import graph.
def _module_path(name):
    base = ROOT.joinpath(*name.split("."))
    for candidate in (base / "__init__.py", base.with_suffix(".py")):
        if candidate.is_file():
            return candidate
    return None


@functools.lru_cache(maxsize=None)
def _imported(name):
    path = _module_path(name)
    if path is None:
        raise ValueError(f"code(): no module {name} under {ROOT}")
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level else ""
            target = ".".join(p for p in (base, node.module) if p)
            found.add(target)
            found.update(f"{target}.{alias.name}" for alias in node.names)
    return frozenset(m for m in found if m.split(".")[0] == "swm" and _module_path(m))


def code(*modules):
    """Source files of ``modules``, everything they import from swm, and their packages."""
    seen, todo = set(), list(modules)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        parts = name.split(".")
        todo.extend(".".join(parts[:i]) for i in range(1, len(parts)))
        todo.extend(_imported(name))
    paths = {_module_path(name) for name in seen}
    return sorted(os.path.relpath(p) for p in paths)


def verb_code(verb_module):
    # swm.cli only routes to the verb's module; registering a new verb there must not
    # rerun the whole DAG, so the dispatcher is left out of the inputs.
    return code(verb_module)


# --- config slices ---------------------------------------------------------------------
def as_json(obj):
    return json.dumps(obj, sort_keys=True, separators=(",", ":"))


def generation_slice(n, streams):
    return as_json(swm_config.generation(config, n, streams))


def prediction_streams(wildcards):
    stream = {
        "policy": "scripted",
        "seed": int(wildcards.seed),
        **config["data"]["prediction"],
    }
    return generation_slice(int(wildcards.n), [stream])


def heldout_streams(wildcards):
    return generation_slice(
        int(wildcards.n), [{"policy": "scripted", **config["data"]["heldout"]}]
    )


def planning_streams(wildcards):
    planning = config["data"]["planning"]
    streams = [{"policy": name, **planning[name]} for name in ("scripted", "random")]
    return generation_slice(planning["n"], streams)


def split_slice():
    return as_json({"fractions": config["split"]["fractions"]})


def log_path(stage, name):
    return f"logs/{stage}/{name}.log"


def bench_path(stage, name):
    return f"logs/benchmark/{stage}/{name}.tsv"


# --- models ----------------------------------------------------------------------------
from swm.models import FAMILIES

MODEL_NAMES = sorted(set(config["models"]) | set(swm_config.ablation_names(config)))


wildcard_constraints:
    model="|".join(sorted(MODEL_NAMES, key=len, reverse=True)),


def spec(name):
    return swm_config.model_spec(config, name)


def match_spec(name):
    target = spec(name).get("match")
    return swm_config.architecture(spec(target)) if target else None


def family_modules(name):
    """The family module of a model, and the budget module if it is sized against another."""
    family = f"swm.models.{FAMILIES[spec(name)['kind']]}"
    return [family, "swm.models.budget"] if match_spec(name) else [family]


def model_code(verb_module):
    return lambda wildcards: code(verb_module, *family_modules(wildcards.model))


def train_slice(wildcards):
    return as_json(
        {
            "model": spec(wildcards.model),
            "match": match_spec(wildcards.model),
            "training": config["training"],
            "labels": config["labels"],
        }
    )


def checkpoint_path(model, n, seed):
    return f"results/models/{model}/N{n}/seed{seed}/model.pt"


def metric_path(kind, model, n, seed):
    return f"results/metrics/{kind}/{model}/N{n}/seed{seed}.json"


def metrics(kind, models, objects=None, seeds=None):
    return expand(
        metric_path(kind, "{model}", "{n}", "{seed}"),
        model=models,
        n=objects or config["objects"],
        seed=seeds or config["seeds"],
    )
