"""Parameter budgets that other models are sized against (`match` in config).

Computed from the architecture alone, so a model matched to the sparse budget depends on
the shape of the gated heads and the feature width, not on the sparse module's training
code: editing the sparse loss does not retrain the matched dense model.
"""

from __future__ import annotations

from swm.errors import PipelineError
from swm.models.base import gated_param_count
from swm.models.features import feature_width


def parameter_budget(spec: dict, n: int) -> int:
    """Parameters of the model described by config entry ``spec`` at N objects."""
    if spec["kind"] != "sparse":
        raise PipelineError(f"models.*.match: only a sparse model can be a budget, not kind '{spec['kind']}'")
    missing = [k for k in ("mode", "hidden") if k not in spec]
    if missing:
        raise PipelineError(f"models.*.match: the sparse entry needs {', '.join(missing)} to size a budget")
    return gated_param_count(feature_width(spec["mode"], n), spec["hidden"])
