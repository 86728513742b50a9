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
time.

A declaration holds, beside its ``type``:
- ``keys``: the schema of the condition keys the type takes (besides ``type`` and
  ``streams``, which every condition may give), ``required``: those it must give;
- ``planning``: the keys of config ``planning`` its `plan` slice takes (besides
  ``max_steps`` and ``layout_seed``, which every episode needs), ``study``: the top-level
  config keys it takes;
- ``threads``: its thread count, or the key of config ``planning`` that holds it;
- ``seeds``: ``training`` (played once per training seed) or ``once`` (the first seed); a
  module may also declare ``SEED_FREE``, the conditions of a ``training`` type that play the
  same episodes at every seed and so run once (``swm.plan.perseed``, which the workflow and
  the render stage ask);
- ``checkpoint`` (default false): it plans on the checkpoint of its ``model`` trained on its
  ``data``.
"""

from __future__ import annotations

from typing import NamedTuple

from swm.declared import DeclarationError, declarations
from swm.errors import PipelineError

SEEDS = ("training", "once")
EVERY_EPISODE = ("max_steps", "layout_seed")  # the planning keys every `plan` slice holds


class ConditionType(NamedTuple):
    module: str
    keys: dict
    required: list
    planning: list
    study: list
    threads: int | str
    seeds: str
    checkpoint: bool = False


def _declared_type(module: str, declared: dict) -> ConditionType:
    fields = {k: v for k, v in declared.items() if k != "type"}
    missing = [f for f in ConditionType._fields if f not in (*fields, "module", "checkpoint")]
    unknown = [f for f in fields if f not in ConditionType._fields or f == "module"]
    if missing or unknown:
        wrong = ", ".join([*(f"no {f!r}" for f in missing), *(f"unknown {f!r}" for f in unknown)])
        raise DeclarationError(f"{module}: CONDITION_TYPE has {wrong} (what it gives: swm/plan/__init__.py)")
    if fields["seeds"] not in SEEDS:
        raise DeclarationError(f"{module}: CONDITION_TYPE seeds is one of {', '.join(SEEDS)}, not {fields['seeds']!r}")
    return ConditionType(module=module, **fields)


TYPES = {  # by type name, sorted
    name: _declared_type(module, declared)
    for name, (module, declared) in sorted(declarations(__name__, "CONDITION_TYPE", "type").items())
}


def condition_type(condition: dict) -> ConditionType:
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
