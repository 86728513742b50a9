"""Receding-horizon planning (SPEC §8): a CEM planner over any imagination of the world,
learned models or the true simulator, and the episodes it plays.

A planning condition (config `planning.conditions`) says what chooses the actions; its key
names the module that builds that controller, which the `plan` verb loads by name (so a
job's code is the module of its own condition, ``swm.codegraph``). This module imports
nothing heavy: the workflow asks it at parse time.
"""

from __future__ import annotations

CONTROLLERS = {"planner": "swm.plan.oracle", "model": "swm.plan.learned", "policy": "swm.plan.baseline"}


def controller_module(condition: dict) -> str:
    """The module whose ``controller`` builds the chooser of actions of ``condition``."""
    keys = [key for key in CONTROLLERS if key in condition]
    if len(keys) != 1:
        raise ValueError(f"a planning condition names one of {sorted(CONTROLLERS)}, not {condition}")
    return CONTROLLERS[keys[0]]
