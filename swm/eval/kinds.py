"""The metric kinds: what each evaluation module of ``swm.eval`` declares about itself.

A metric kind is one module here with a top-level literal ``METRIC = {...}`` (read by
``swm.declared``, without importing the module), whose fields ``METRIC_SCHEMA`` describes.
The CLI's verbs, the workflow's evaluation rules, the timed files, the fields a renderer
checks and the schema of each kind's --config are derived from these declarations; adding a
kind is its module, no list beside it.
The paper's kinds (``"evaluate"``) run at every (model, N) the study evaluates, so each has a
complete set; a kind of its own jobs runs where a table, figure or macro reads it, or, while
none does (a kind just added), at every (model, N) the study evaluates (evaluate.smk).
"""

from __future__ import annotations

from swm import declared
from swm.declared import DeclarationError

BUNDLE = "evaluate"  # the job of the paper's kinds
OWN_JOB = "own"
DEFAULTS = {"config": {}, "constants": {}, "timed": False, "job": OWN_JOB}  # what a METRIC leaves out means
METRIC_SCHEMA = {
    "type": "object",
    "required": ["kind", "help", "fields", "data"],
    "properties": {
        "kind": {
            "type": "string",
            "description": "the metric kind, its verb (`python -m swm KIND`) and its folder under results/metrics/",
        },
        "help": {"type": "string", "description": "the verb's one-line help"},
        "fields": {
            "type": "array",
            "items": {"type": "string"},
            "description": "the top-level fields every file of the kind carries (`swm.results.load` checks them)",
        },
        "data": {
            "type": "string",
            "description": "the data it reads per (N, seed), one of the sources the rules name"
            " (workflow/rules/common.smk `EVALUATION_DATA`); `planning_episodes` is per (planning condition,"
            " training seed) instead, and a kind of it is read as the planning metrics are (its files' `model`"
            " the condition, at the planning N)",
        },
        "config": {
            "type": "object",
            "additionalProperties": {"type": "string"},
            "default": DEFAULTS["config"],
            "description": "its --config slice, `{slice key: dotted key of the study config}`; each entry's"
            " schema is that key's (`swm.config.schema`)",
        },
        "constants": {
            "type": "object",
            "default": DEFAULTS["constants"],
            "description": "slice entries that are fixed, `{slice key: value}`",
        },
        "timed": {
            "type": "boolean",
            "default": DEFAULTS["timed"],
            "description": "its files hold wall times, which no rerun reproduces",
        },
        "job": {
            "type": "string",
            "default": DEFAULTS["job"],
            "description": f"`{BUNDLE}` joins the one job per (model, N) of the paper's kinds; `{OWN_JOB}` gets jobs"
            " of its own, one per (model, N), so adding it reruns no other evaluation; any other value names a rule"
            " written for it in workflow/rules/evaluate.smk (qualitative, nocontact)",
        },
    },
    "additionalProperties": False,
}


def metric_kinds() -> dict[str, dict]:
    """``{kind: declaration}`` with the defaults filled in and the declaring ``module``, in module order."""
    found = declared.declarations("swm.eval", "METRIC", "kind")
    return {kind: {**DEFAULTS, **metric, "module": module} for kind, (module, metric) in found.items()}


def check_declarations() -> None:
    """Every METRIC against ``METRIC_SCHEMA`` (``swm.declared.check``)."""
    declared.check("swm.eval", "METRIC", "kind", METRIC_SCHEMA, f"{__name__}.METRIC_SCHEMA")


def check_jobs(kinds: dict[str, dict], sources, rules) -> None:
    """Each kind's ``data`` is one of ``sources`` (the data the rules can give it) and its
    ``job`` the bundle, its own or one of ``rules``; else a clear error naming the module."""
    for metric in kinds.values():
        if metric["data"] not in sources:
            raise DeclarationError(
                f"{metric['module']}: METRIC data {metric['data']!r} is no data source;"
                f" choose one of {', '.join(sources)} (workflow/rules/common.smk)"
            )
        if metric["job"] not in (BUNDLE, OWN_JOB, *rules):
            raise DeclarationError(
                f"{metric['module']}: METRIC job {metric['job']!r} is no rule of evaluate.smk;"
                f" say {BUNDLE!r} or {OWN_JOB!r} ({__name__}.METRIC_SCHEMA)"
            )


def config_slice(metric: dict, config: dict) -> dict:
    """The kind's --config: its declared study config keys' values, and its constants."""
    return {**{key: lookup(config, dotted) for key, dotted in metric["config"].items()}, **metric["constants"]}


def lookup(config: dict, dotted: str):
    """The value of a dotted config key; a list's item by its index (``env.table.half_size.0``)."""
    value = config
    for part in dotted.split("."):
        value = value[int(part)] if isinstance(value, list) else value[part]
    return value
