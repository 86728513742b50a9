"""Which training seeds a planning condition is played for. The workflow's `plan` jobs
(``workflow/rules/plan.smk``) and the render stage's reading of its records
(``swm.results.load``, ``Metrics.learned``) both ask here, so they never disagree.

A condition is played once per training seed (config ``seeds``) when its type declares
``seeds: training`` (``swm.plan``) and it is none of those its type's module declares the
same at every training seed, in a literal ``SEED_FREE = [{KEY: VALUE, ...}, ...]`` beside its
``CONDITION_TYPE``: a condition that gives every key of one entry that value plays the same
episodes whatever the seed (a deterministic policy; an action stream no training seed
enters), so it runs once, at the first seed, as a type of ``seeds: once`` does. Every seed
plays the same layouts (``swm.plan.episodes``), so conditions stay paired within layouts.

Kept apart from ``swm/plan/__init__.py``, which every job imports (through ``swm.config``):
no `plan` or `planstats` job imports this module, so narrowing the seeds a condition is
played for adds or drops its jobs and reruns only what reads them.
"""

from __future__ import annotations

from swm import declared
from swm.declared import DeclarationError
from swm.plan import condition_type

EVERY_CONDITION = ("type", "streams")  # keys a SEED_FREE entry may name besides the type's own


def seed_free(condition: dict) -> list[dict]:
    """The ``SEED_FREE`` entries of ``condition``'s type (none if its module declares none)."""
    kind = condition_type(condition)
    found = declared.literal(kind.module, "SEED_FREE")
    if found is None:
        return []
    if not isinstance(found, list) or not all(isinstance(entry, dict) and entry for entry in found):
        raise DeclarationError(f"{kind.module}: SEED_FREE is a list of condition keys and values, not {found!r}")
    for entry in found:
        unknown = sorted(set(entry) - set(kind.keys) - set(EVERY_CONDITION))
        if unknown:
            raise DeclarationError(f"{kind.module}: SEED_FREE names {', '.join(unknown)}, not a key of its conditions")
    return found


def per_training_seed(condition: dict) -> bool:
    """Whether ``condition`` (a config entry, or one a metric file records) is played once per
    training seed."""
    if condition_type(condition).seeds != "training":
        return False
    return not any(all(condition.get(k) == v for k, v in entry.items()) for entry in seed_free(condition))


def seeds(study_seeds: list[int], condition: dict) -> list[int]:
    """The training seeds ``condition`` is played for: each, or only the first."""
    return list(study_seeds) if per_training_seed(condition) else list(study_seeds[:1])
