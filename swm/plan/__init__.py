"""Receding-horizon planning (docs/definitions.md#planning): a CEM planner over any imagination of the world,
learned models or the true simulator, and the episodes it plays.

A planning condition (config `planning.conditions`, `planning.beside`) names its type as a
value (``type: oracle``). Each type is one module of this package that declares itself in
a literal ``CONDITION_TYPE = {...}`` (``swm.declared``) and builds its chooser of actions
in ``controller(env, condition, cfg, rng, checkpoint)``; the `plan` verb loads it by name,
so a job's code holds the module of its own condition's type, not the others'
(``swm.codegraph``). ``TYPES``,
derived from those declarations, is what the workflow, the config check and the render
stage ask about a type. This module imports nothing heavy: the workflow asks it at parse
time. A declaration's fields are described by ``CONDITION_SCHEMA``.
"""

from __future__ import annotations

from types import SimpleNamespace

from swm import declared
from swm.errors import PipelineError

EVERY_EPISODE = ("max_steps", "layout_seed")  # the planning keys every `plan` slice holds
DEFAULTS = {"checkpoint": False}  # what a CONDITION_TYPE leaves out means
NAMES = {"type": "array", "items": {"type": "string"}}
CONDITION_SCHEMA = {
    "type": "object",
    "required": ["type", "keys", "required", "planning", "study", "threads", "seeds"],
    "properties": {
        "type": {"type": "string", "description": "the type's name, which a condition gives in `type`"},
        "keys": {
            "type": "object",
            "description": "the schema of the condition keys the type takes (besides `type` and `streams`,"
            " which every condition may give)",
        },
        "required": {**NAMES, "description": "the condition keys it must give"},
        "planning": {
            **NAMES,
            "description": "the keys of config `planning` its `plan` slice takes (besides "
            + " and ".join(f"`{key}`" for key in EVERY_EPISODE)
            + ", which every episode needs)",
        },
        "study": {**NAMES, "description": "the top-level config keys its `plan` slice takes"},
        "threads": {
            "type": ["integer", "string"],
            "description": "its thread count, or the key of config `planning` that holds it",
        },
        "seeds": {
            "enum": ["training", "once"],
            "description": "`training`: played once per training seed; `once`: at the first seed only. A module"
            " may also declare `SEED_FREE`, the conditions of a `training` type that play the same episodes at"
            " every seed and so run once (`swm.plan.perseed`, which the workflow and the render stage ask)",
        },
        "checkpoint": {
            "type": "boolean",
            "default": DEFAULTS["checkpoint"],
            "description": "it plans on the checkpoint of its `model` trained on its `data`",
        },
    },
    "additionalProperties": False,
}


def _declared_types() -> dict[str, SimpleNamespace]:
    found = declared.declarations(__name__, "CONDITION_TYPE", "type")
    return {
        name: SimpleNamespace(module=module, **{**DEFAULTS, **kind}) for name, (module, kind) in sorted(found.items())
    }


def check_declarations() -> None:
    """Every CONDITION_TYPE against ``CONDITION_SCHEMA`` (``swm.declared.check``)."""
    declared.check(__name__, "CONDITION_TYPE", "type", CONDITION_SCHEMA, f"{__name__}.CONDITION_SCHEMA")


TYPES = _declared_types()  # by type name, sorted


def condition_type(condition: dict) -> SimpleNamespace:
    """The declared type of ``condition`` (a config entry, or one a metric file records)."""
    found = TYPES.get(condition.get("type"))
    if found is None:
        raise PipelineError(
            f"unknown planning condition type {condition.get('type')!r} in {condition}; known: {', '.join(TYPES)}"
        )
    return found


def controller_module(condition: dict) -> str:
    """The module whose ``controller`` builds the chooser of actions of ``condition``."""
    return condition_type(condition).module


def threads(planning: dict, condition: dict) -> int:
    """The threads a `plan` job of ``condition`` runs on (config ``planning`` given)."""
    count = condition_type(condition).threads
    return planning[count] if isinstance(count, str) else count


def seeds(study_seeds: list[int], condition: dict) -> list[int]:
    """The training seeds ``condition``'s type is played for: each, or only the first (a
    condition's own, its type's ``SEED_FREE`` taken into account: ``swm.plan.perseed.seeds``)."""
    return study_seeds if condition_type(condition).seeds == "training" else study_seeds[:1]


def slices(planning: dict, condition: dict) -> list[tuple[int, int]]:
    """The (first, stop) episodes of each `plan` job of ``condition``: config
    ``planning.episodes_per_job`` of its type, over ``planning.episodes``."""
    total, per_job = planning["episodes"], planning["episodes_per_job"][condition["type"]]
    return [(first, min(first + per_job, total)) for first in range(0, total, per_job)]


def condition_schema() -> dict:
    """The config schema of a planning condition: a declared ``type``, then that type's keys
    (config.schema.yaml's ``$defs/condition``, filled in by ``swm.config``)."""
    known = ", ".join(TYPES)
    every = {"type": {}, "streams": {"$ref": "#/$defs/streams"}}
    return {
        "type": "object",
        "required": ["type"],
        "message": f"a planning condition names its type: one of {known} (e.g. {{type: policy, policy: random}})",
        "properties": {
            "type": {"enum": list(TYPES), "message": f"unknown condition type {{value}}; known: {known}"},
        },
        "allOf": [
            {
                "if": {"required": ["type"], "properties": {"type": {"const": name}}},
                "then": {
                    "properties": {**every, **kind.keys},
                    "required": kind.required,
                    "additionalProperties": False,
                },
            }
            for name, kind in TYPES.items()
        ],
    }
