import math

import pytest
import torch

from swm.config import model_spec
from swm.eval.efficiency import count_flops
from swm.eval.metrics import detection, l2_summary, pose_error
from swm.models import build_model
from swm.train import model_options
from test_models import predict_flops

PARAMS = {"dense": {3: 76809, 5: 82959, 8: 92184}, "sparse": {3: 6916, 5: 8452, 8: 10756}}
FLOPS = {"dense": {3: 152576, 5: 164864, 8: 183296}, "sparse": {3: 39936, 5: 81920, 8: 167936}}


def configured(study, name, n):
    spec = model_spec(study, name)
    target = model_spec(study, spec["match"]) if "match" in spec else None
    return build_model(spec["kind"], n, model_options(spec, study["labels"], n, target))


@pytest.mark.parametrize("n", [3, 5, 8])
@pytest.mark.parametrize("name, paper", [("dense", "dense"), ("dense_residual", "dense"), ("sparse", "sparse")])
def test_configured_models_have_the_papers_parameters_and_flops(study, name, paper, n):
    """As configured, and counted as the efficiency verb counts (its FLOPs also as torch's own
    counter sees them); the residual adds neither parameters nor counted FLOPs."""
    model = configured(study, name, n)
    assert sum(p.numel() for p in model.parameters()) == PARAMS[paper][n]
    state, action = torch.zeros(1, 4 + 9 * n), torch.zeros(1, 2)
    assert count_flops(model, state, action) == predict_flops(model, n) == FLOPS[paper][n]


def test_matched_widths_follow_the_sparse_budget(study):
    assert configured(study, "dense_matched", 3).width == 64
    assert configured(study, "oc_abs", 3).width == 247
    assert configured(study, "oc_res", 5).width == configured(study, "oc_abs", 5).width
    for name in ("oc_abs", "dense_matched"):
        for n in (3, 5, 8):
            got = sum(p.numel() for p in configured(study, name, n).parameters())
            assert abs(got - PARAMS["sparse"][n]) / PARAMS["sparse"][n] < 0.06


def test_pose_error_wraps_yaw():
    pred = torch.tensor([[[0.0, 0.0, math.pi - 0.01], [0.03, 0.04, 0.0]]])
    truth = torch.tensor([[[0.0, 0.0, -math.pi + 0.01], [0.0, 0.0, 0.0]]])
    assert torch.allclose(pose_error(pred, truth), torch.tensor([[0.02, 0.05]]), atol=1e-5)
    unwrapped = pose_error(pred, truth, wrap=False)
    assert unwrapped[0, 0].item() == pytest.approx(2 * math.pi - 0.02, abs=1e-5)
    assert unwrapped[0, 1].item() == pytest.approx(0.05, abs=1e-6)


def test_l2_summary_and_detection_on_hand_made_cases():
    error = torch.tensor([[1.0, 2.0], [3.0, 6.0]])
    changed = torch.tensor([[True, False], [False, True]])
    assert l2_summary(error, changed) == {"overall": 3.0, "changed": 3.5, "unchanged": 2.5}
    assert l2_summary(error, torch.zeros_like(changed))["changed"] is None
    predicted = torch.tensor([[True, True], [False, False]])
    d = detection(predicted, changed)
    assert (d["tp"], d["fp"], d["fn"]) == (1, 1, 1)
    assert d["precision"] == d["recall"] == d["f1"] == 0.5
    none = detection(torch.zeros_like(changed), changed)
    assert none["precision"] == none["f1"] == 0.0 and none["recall"] == 0.0


@pytest.mark.parametrize("n", [3, 5, 8])
def test_budget_is_the_sparse_models_own_parameter_count(study, n):
    from swm.models.budget import parameter_budget

    assert parameter_budget(model_spec(study, "sparse"), n) == PARAMS["sparse"][n]
    assert parameter_budget(model_spec(study, "sparse"), n) == sum(
        p.numel() for p in configured(study, "sparse", n).parameters()
    )
