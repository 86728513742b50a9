"""Object-centric capacity ladder (oc-abs / oc-res): one shared per-object MLP on global features."""

from __future__ import annotations

from torch import Tensor

from swm.models.base import UngatedModel, match_width, mlp, mlp_param_count
from swm.models.features import feature_width, object_features
from swm.state import POSE

FAMILY = {
    "kind": "oc",
    "trainable": True,
    "gated": False,
    "thresholds": True,
    "options": {
        "properties": {
            "hidden": {"type": "integer", "minimum": 1, "description": "a hidden width"},
            "match": {"type": "string", "description": "a model to match in parameters"},
            "residual": {"type": "boolean", "description": "a residual option"},
        },
        "oneOf": [{"required": ["hidden"]}, {"required": ["match"]}],
        "message": "an oc model takes exactly one of hidden and match",
    },
}


def oc_param_count(n: int, hidden: int) -> int:
    """Parameters of Linear(F, h)-ReLU-Linear(h, 3) on global features."""
    return mlp_param_count(feature_width("global", n), [hidden], POSE)


class ObjectCentricModel(UngatedModel):
    """Shared per-object MLP; absolute next pose (oc-abs) or an always-applied delta (oc-res).

    Exactly one of ``hidden`` and ``match_params`` (total parameters to match) is given.
    """

    kind = FAMILY["kind"]

    def __init__(
        self,
        n: int,
        *,
        eps_xy: float,
        eps_yaw: float,
        residual: bool = False,
        hidden: int | None = None,
        match_params: int | None = None,
    ) -> None:
        if (hidden is None) == (match_params is None):
            raise ValueError("oc model needs exactly one of hidden and match_params")
        super().__init__(
            n, {"hidden": hidden, "match_params": match_params}, residual=residual, eps_xy=eps_xy, eps_yaw=eps_yaw
        )
        if match_params is not None:
            hidden = match_width(lambda h: oc_param_count(n, h), match_params)
        self.width = hidden
        self.net = mlp(feature_width("global", n), [hidden], POSE)

    def regress(self, state: Tensor, action: Tensor) -> Tensor:
        self.count(state)
        phi = object_features(state, action, "global")
        b, n, f = phi.shape
        return self.net(phi.reshape(b * n, f)).reshape(b, n, POSE)


def build(n: int, **options) -> ObjectCentricModel:
    return ObjectCentricModel(n, **options)
