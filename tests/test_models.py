"""Unit tests for swm.models: sizes, FLOPs, features, gate, masks, losses, rebuilds."""

from __future__ import annotations

import ast
import math
import subprocess
import sys
from pathlib import Path

import pytest
import torch
from torch.utils.flop_counter import FlopCounterMode

import swm.models
from swm.batch import Batch
from swm import provenance
from swm.models import build_model, checkpoint
from swm.models.base import match_width
from swm.models.features import feature_width, object_features
from swm.models.sparse import straight_through_gate
from swm.state import changed_mask, poses_of

EPS = {"eps_xy": 1e-3, "eps_yaw": 1e-2}
CONTACT = {"step": 0.04, "limit": 0.26, "contact_offset": 0.045}
SPARSE_GLOBAL_PARAMS = {3: 6916, 5: 8452, 8: 10756}


def n_params(model: torch.nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())


def random_batch(b: int, n: int, seed: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    gen = torch.Generator().manual_seed(seed)
    return 0.1 * torch.randn(b, 4 + 9 * n, generator=gen), torch.randn(b, 2, generator=gen)


def make_state(pusher, poses, goal, vel=None) -> torch.Tensor:
    """[1, D] state from lists; velocities default to 0.01 * (0, 1, ..., 6N-1)."""
    n = len(poses)
    vel = [0.01 * k for k in range(6 * n)] if vel is None else vel
    flat = [*pusher, *[c for p in poses for c in p], *vel, *goal]
    return torch.tensor([flat], dtype=torch.float32)


# Hand-built scene (N=3): boxes at (0,0), (0.3,0), (0,0.4); pusher at (0.25,-0.2).
POSES = [[0.0, 0.0, 0.1], [0.3, 0.0, 0.2], [0.0, 0.4, -0.3]]
STATE = make_state([0.25, -0.2], POSES, [0.18, 0.18])
ACTION = torch.tensor([[2.0, -0.5]])


# ---------------------------------------------------------------- state helpers and masks


def test_match_width_prefers_the_smaller_width_on_ties():
    assert match_width(lambda h: 10 * h, 15) == 1  # 10 and 20 are equally far
    assert match_width(lambda h: 10 * h, 16) == 2
    assert match_width(lambda h: h * h, 1) == 1


def test_change_mask_from_delta_with_yaw_wrap():
    delta = torch.tensor(
        [
            [
                [0.0011, 0.0, 0.0],  # moved just over eps_xy
                [0.0006, 0.0006, 0.0],  # |dxy| = 0.00085 < eps_xy
                [0.0, 0.0, 2 * math.pi - 0.001],  # wraps to -0.001: unchanged
                [0.0, 0.0, -(2 * math.pi - 0.005)],  # wraps to 0.005: unchanged
                [0.0, 0.0, 0.02],  # turned
                [0.0, 0.0, math.pi],  # half a turn
            ]
        ]
    )
    mask = changed_mask(delta, **EPS)
    assert mask.dtype == torch.bool
    assert mask.tolist() == [[True, False, False, False, True, True]]


# ---------------------------------------------------------------- features


def test_feature_widths():
    for n in (3, 5, 8):
        state, action = random_batch(4, n)
        for mode, width in (("global", 15 + 3 * n), ("invariant", 20), ("contact", 19)):
            assert feature_width(mode, n) == width
            assert object_features(state, action, mode, **CONTACT).shape == (4, n, width)
    with pytest.raises(ValueError):
        feature_width("bogus", 3)


def test_global_features_by_hand():
    phi = object_features(STATE, ACTION, "global")[0]
    torch.testing.assert_close(phi[1, 0:3], torch.tensor(POSES[1]))
    torch.testing.assert_close(phi[1, 3:9], torch.tensor([0.01 * k for k in range(6, 12)]))
    torch.testing.assert_close(phi[1, 9:11], torch.tensor([0.18 - 0.3, 0.18]))  # goal - xy_1
    torch.testing.assert_close(phi[2, 11:13], torch.tensor([0.25, -0.6]))  # pusher - xy_2
    torch.testing.assert_close(phi[0, 13:15], torch.tensor([2.0, -0.5]))  # raw action
    for i in range(3):
        torch.testing.assert_close(phi[i, 15:], torch.tensor(POSES).flatten())


def test_invariant_features_by_hand():
    phi = object_features(STATE, ACTION, "invariant")[0]
    torch.testing.assert_close(phi[0, :15], object_features(STATE, ACTION, "global")[0, 0, :15])
    # object 0: others at (0.3, 0) and (0, 0.4)
    torch.testing.assert_close(phi[0, 15:], torch.tensor([0.15, 0.2, 0.3, 0.0, 0.3]))
    # object 1: others at (-0.3, 0) (dist 0.3) and (-0.3, 0.4) (dist 0.5)
    torch.testing.assert_close(phi[1, 15:], torch.tensor([-0.3, 0.2, -0.3, 0.0, 0.3]))
    # object 2: others at (0, -0.4) (dist 0.4) and (0.3, -0.4) (dist 0.5)
    torch.testing.assert_close(phi[2, 15:], torch.tensor([0.15, -0.4, 0.0, -0.4, 0.4]))


def test_invariant_neighbour_block_matches_loop_reference():
    state, action = random_batch(6, 5, seed=3)
    phi = object_features(state, action, "invariant")
    xy = poses_of(state)[..., :2]
    for b in range(6):
        for i in range(5):
            rel = [xy[b, j] - xy[b, i] for j in range(5) if j != i]
            dists = torch.stack([r.norm() for r in rel])
            k = int(dists.argmin())
            expected = torch.cat([torch.stack(rel).mean(0), rel[k], dists[k : k + 1]])
            torch.testing.assert_close(phi[b, i, 15:], expected)


def test_contact_features_by_hand():
    phi = object_features(STATE, ACTION, "contact", **CONTACT)[0]
    # pusher_next = clip((0.25, -0.2) + 0.04 * (1, -0.5), +-0.26) = (0.26, -0.22)
    torch.testing.assert_close(phi[0, 0:3], torch.tensor(POSES[0]))
    torch.testing.assert_close(phi[0, 3:5], torch.tensor([0.18, 0.18]))
    torch.testing.assert_close(phi[0, 5:7], torch.tensor([0.25, -0.2]))
    torch.testing.assert_close(phi[0, 7:9], torch.tensor([1.0, -0.5]))  # clipped action
    torch.testing.assert_close(phi[0, 9:11], torch.tensor([0.26, -0.22]))
    d0 = math.hypot(0.26, 0.22)
    torch.testing.assert_close(phi[0, 11], torch.tensor(d0 - 0.045))
    torch.testing.assert_close(phi[0, 12:14], torch.tensor([-0.26 / d0, 0.22 / d0]))
    d1 = math.hypot(0.04, 0.22)  # box 1 at (0.3, 0)
    torch.testing.assert_close(phi[1, 11], torch.tensor(d1 - 0.045))
    torch.testing.assert_close(phi[1, 12:14], torch.tensor([0.04 / d1, 0.22 / d1]))
    torch.testing.assert_close(phi[:, 14:], object_features(STATE, ACTION, "invariant")[0, :, 15:])


def test_contact_direction_zero_norm_guard():
    state = make_state([0.0, 0.0], [[0.04, 0.0, 0.0], [0.3, 0.0, 0.0]], [0.1, 0.1])
    phi = object_features(state, torch.tensor([[1.0, 0.0]]), "contact", **CONTACT)[0]
    assert bool(torch.isfinite(phi).all())
    torch.testing.assert_close(phi[0, 11:14], torch.tensor([-0.045, 0.0, 0.0]))
    with pytest.raises(ValueError):
        object_features(state, torch.zeros(1, 2), "contact")


# ---------------------------------------------------------------- sizes and FLOPs


def test_matched_widths():
    dense = build_model("dense", 3, {**EPS, "match_params": 6916})
    assert (dense.width, n_params(dense)) == (64, 6921)
    for residual in (False, True):
        oc = build_model("oc", 3, {**EPS, "residual": residual, "match_params": 6916})
        assert (oc.width, n_params(oc)) == (247, 6919)
    for n in (5, 8):  # matched counts are the closest integer widths
        oc = build_model("oc", n, {**EPS, "match_params": SPARSE_GLOBAL_PARAMS[n]})
        for h in (oc.width - 1, oc.width + 1):
            other = build_model("oc", n, {**EPS, "hidden": h})
            assert abs(n_params(other) - SPARSE_GLOBAL_PARAMS[n]) >= abs(n_params(oc) - SPARSE_GLOBAL_PARAMS[n])
    with pytest.raises(ValueError):
        build_model("oc", 3, EPS)


def predict_flops(model, n: int) -> int:
    """The FLOPs torch's own counter sees in one ``predict`` (the efficiency verb counts them
    with layer hooks: tests/test_eval.py checks the two agree)."""
    state, action = random_batch(1, n)
    with torch.no_grad(), FlopCounterMode(display=False) as counter:
        model.predict(state, action)
    return counter.get_total_flops()


@pytest.mark.parametrize("n", [3, 5, 8])
def test_feature_modes_add_no_counted_flops(n):
    for mode in ("invariant", "contact"):
        width = feature_width(mode, n)
        expected = 2 * n * (2 * width * 128 + 128 * 4)
        assert predict_flops(build_model("sparse", n, {"lambda_s": 0.2, "mode": mode, **CONTACT}), n) == expected


# ---------------------------------------------------------------- the gate


def test_straight_through_gradient():
    logits = torch.tensor([[-2.0, -0.3, 0.0, 0.4, 3.0], [0.1, -0.1, 1.0, -1.0, 0.0]], requires_grad=True)
    temperature = 0.7
    g = straight_through_gate(logits, torch.Generator().manual_seed(5), temperature)
    upstream = torch.arange(1.0, 11.0).reshape(2, 5)
    (g * upstream).sum().backward()

    u = torch.rand(logits.shape, generator=torch.Generator().manual_seed(5))
    y = torch.sigmoid((logits.detach() + torch.log(u) - torch.log(1 - u)) / temperature)
    assert torch.equal(g.detach(), (y >= 0.5).float())  # forward value exactly 0 or 1
    assert set(g.detach().unique().tolist()) <= {0.0, 1.0}
    torch.testing.assert_close(logits.grad, upstream * y * (1 - y) / temperature)


def test_training_forward_gate_is_hard_and_trains_the_gate_head():
    torch.manual_seed(0)
    model = build_model("sparse", 3, {"lambda_s": 0.2}).train()
    state, action = random_batch(16, 3)
    nxt, g = model(state, action, torch.Generator().manual_seed(1))
    assert set(g.detach().unique().tolist()) <= {0.0, 1.0}
    nxt.sum().backward()
    assert model.gate_head[2].weight.grad.abs().sum() > 0


def fix_heads(model, gate_bias: float, delta_bias: float) -> None:
    """Make logits depend only on pose x: logit_i = relu(x_i) + gate_bias; huge deltas."""
    with torch.no_grad():
        first, last = model.gate_head[0], model.gate_head[2]
        first.weight.zero_(), first.bias.zero_(), last.weight.zero_()
        first.weight[0, 0], last.weight[0, 0], last.bias[0] = 1.0, 1.0, gate_bias
        model.delta_head[2].bias.fill_(delta_bias)


def test_eval_gate_copies_ungated_objects_bit_exactly():
    torch.manual_seed(0)
    model = build_model("sparse", 3, {"lambda_s": 0.2}).eval()
    fix_heads(model, gate_bias=-0.5, delta_bias=1e6)
    state = make_state([0.1, 0.1], [[1.0, 0.013, 0.7], [0.0, -0.117, -2.9], [2.0, 0.031, 0.3]], [0.18, 0.18])
    action = torch.tensor([[0.3, -0.2]])
    poses = poses_of(state)
    with torch.no_grad():
        nxt, g = model.predict(state, action)
        logits, delta = model.heads(state, action)
    assert g.tolist() == [[True, False, True]]
    assert torch.equal(nxt[:, 1], poses[:, 1])
    assert torch.equal(nxt[:, [0, 2]], poses[:, [0, 2]] + delta[:, [0, 2]])
    assert bool((nxt[:, [0, 2]] > 1e5).all())

    oracle = torch.tensor([[False, True, False]])
    with torch.no_grad():
        nxt, g = model.predict(state, action, gate=oracle)
    assert torch.equal(g, oracle)
    assert torch.equal(nxt[:, [0, 2]], poses[:, [0, 2]])
    assert torch.equal(nxt[:, 1], poses[:, 1] + delta[:, 1])

    fix_heads(model, gate_bias=-0.5, delta_bias=float("inf"))  # p + 0 * inf would be nan
    with torch.no_grad():
        nxt, g = model.predict(state, action)
    assert torch.equal(nxt[:, 1], poses[:, 1]) and bool(torch.isinf(nxt[:, [0, 2]]).all())


def test_eval_gate_is_deterministic_without_noise():
    torch.manual_seed(0)
    model = build_model("sparse", 3, {"lambda_s": 0.2}).eval()
    state, action = random_batch(64, 3)
    with torch.no_grad():
        first, second = model.predict(state, action), model.predict(state, action)
        logits, _ = model.heads(state, action)
    assert torch.equal(first[0], second[0]) and torch.equal(first[1], second[1])
    assert torch.equal(first[1], torch.sigmoid(logits) >= 0.5)


# ---------------------------------------------------------------- losses


def batch(state, action, next_poses, delta, changed) -> Batch:
    rows = len(state)
    return Batch(
        state,
        action,
        next_poses,
        delta,
        changed,
        tilt=torch.zeros(changed.shape),
        hard=torch.ones(rows, dtype=torch.bool),
        episode=torch.zeros(rows, dtype=torch.int32),
        step=torch.arange(rows, dtype=torch.int32),
    )


def targets(state: torch.Tensor, seed: int = 1) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    poses = poses_of(state)
    gen = torch.Generator().manual_seed(seed)
    delta = (
        0.01 * torch.randn(poses.shape, generator=gen) * (torch.rand(poses.shape[:2], generator=gen) < 0.3)[..., None]
    )
    return poses + delta, delta, changed_mask(delta, **EPS)


def test_sparse_loss_by_hand():
    model = build_model("sparse", 3, {"lambda_s": 0.2})
    model.set_class_balance(0.25)  # pos_weight 3
    with torch.no_grad():  # logits 0 (sigmoid 0.5), predicted deltas 0
        for head in (model.gate_head, model.delta_head):
            head[2].weight.zero_(), head[2].bias.zero_()
    state, action = random_batch(1, 3)
    delta = torch.tensor([[[0.3, 0.0, 0.0], [0.5, 0.5, 0.5], [0.0, 0.0, 0.0]]])
    changed = torch.tensor([[True, False, False]])
    loss = model.loss(batch(state, action, poses_of(state) + delta, delta, changed), torch.Generator())
    expected = 5 * math.log(2) / 3 + 0.09 * 0.5 / (3 * 0.5) + 0.2 * 0.5
    assert loss.item() == pytest.approx(expected, rel=1e-6)
    # no changed slot: the delta term vanishes instead of dividing by zero
    loss = model.loss(batch(state, action, poses_of(state), delta, torch.zeros_like(changed)), torch.Generator())
    assert loss.item() == pytest.approx(math.log(2) + 0.1, rel=1e-6)


def test_sparse_loss_needs_class_balance():
    model = build_model("sparse", 3, {"lambda_s": 0.2})
    state, action = random_batch(4, 3)
    with pytest.raises(RuntimeError):
        model.loss(batch(state, action, *targets(state)), torch.Generator())
    with pytest.raises(ValueError):
        model.set_class_balance(0.0)


def test_ungated_losses_use_their_targets():
    state, action = random_batch(8, 3)
    nxt, delta, changed = targets(state)
    for kind, options in (("dense", {}), ("oc", {"hidden": 16})):
        for residual in (False, True):
            model = build_model(kind, 3, {**EPS, **options, "residual": residual})
            raw = model.regress(state, action)
            expected = torch.nn.functional.mse_loss(raw, delta if residual else nxt)
            torch.testing.assert_close(model.loss(batch(state, action, nxt, delta, changed), None), expected)
    noop = build_model("noop", 3, {})
    assert noop.trainable is False and n_params(noop) == 0
    with pytest.raises(NotImplementedError):
        noop.loss(batch(state, action, nxt, delta, changed), None)


@pytest.mark.parametrize(
    "kind,options",
    [
        ("sparse", {"lambda_s": 0.2}),
        ("sparse", {"lambda_s": 0.05, "mode": "contact", **CONTACT}),
        ("dense", {**EPS, "residual": True}),
        ("oc", {**EPS, "match_params": 6916}),
    ],
)
def test_loss_determinism(kind, options):
    state, action = random_batch(32, 3)
    losses = []
    for _ in range(2):
        torch.manual_seed(0)
        model = build_model(kind, 3, options).train()
        if kind == "sparse":
            model.set_class_balance(0.3)
        loss = model.loss(batch(state, action, *targets(state)), torch.Generator().manual_seed(7))
        loss.backward()
        losses.append((loss.detach(), [p.grad.clone() for p in model.parameters()]))
    assert torch.isfinite(losses[0][0])
    assert torch.equal(losses[0][0], losses[1][0])
    assert all(torch.equal(a, b) for a, b in zip(losses[0][1], losses[1][1]))


# ---------------------------------------------------------------- ungated change masks


def test_ungated_masks_threshold_the_predicted_delta():
    state, action = random_batch(2, 3)
    poses = poses_of(state)
    model = build_model("dense", 3, {**EPS, "residual": True})
    with torch.no_grad():
        model.net[-1].weight.zero_()
        model.net[-1].bias.copy_(torch.tensor([0.002, 0, 0, 0, 0, 2 * math.pi - 0.001, 0, 0, -0.05]))
        nxt, changed = model.predict(state, action)
    torch.testing.assert_close(nxt - poses, model.net[-1].bias.reshape(1, 3, 3).expand(2, 3, 3))
    assert changed.tolist() == [[True, False, True]] * 2

    absolute = build_model("dense", 3, EPS)
    with torch.no_grad():
        nxt, changed = absolute.predict(state, action)
    assert torch.equal(changed, changed_mask(nxt - poses, **EPS))

    with torch.no_grad():
        nxt, changed = build_model("noop", 3, {}).predict(state, action)
    assert torch.equal(nxt, poses) and not changed.any()


# ---------------------------------------------------------------- building and transfer

ROUND_TRIP = [
    ("noop", 3, {}),
    ("dense", 3, EPS),
    ("dense", 5, {**EPS, "residual": True, "match_params": 8452}),
    ("sparse", 3, {"lambda_s": 0.2}),
    ("sparse", 5, {"lambda_s": 0.2, "mode": "invariant"}),
    ("sparse", 3, {"lambda_s": 0.05, "mode": "contact", "temperature": 0.5, **CONTACT}),
    ("oc", 3, {**EPS, "match_params": 6916}),
    ("oc", 8, {**EPS, "residual": True, "hidden": 32}),
]


@pytest.mark.parametrize("kind,n,options", ROUND_TRIP)
def test_build_model_round_trip(kind, n, options, tmp_path):
    torch.manual_seed(1)
    model = build_model(kind, n, options).eval()
    if kind == "sparse":
        model.set_class_balance(0.27)
    assert model.n == n and model.config["kind"] == kind and model.config["n"] == n
    record = dict.fromkeys(provenance.FIELDS, {}) | {"verb": "test"}  # what a job records, in shape
    checkpoint.save(tmp_path / "model.pt", model, record, train_episodes=[1, 2])

    torch.manual_seed(2)  # a different init, overwritten by the checkpoint
    rebuilt, facts = checkpoint.load(tmp_path / "model.pt")
    assert facts["model_config"] == model.config and facts["train_episodes"] == [1, 2]
    assert provenance.read(tmp_path / "model.pt") == record
    assert not rebuilt.training
    state, action = random_batch(16, n)
    with torch.no_grad():
        a, b = model.predict(state, action), rebuilt.predict(state, action)
    assert torch.equal(a[0], b[0]) and torch.equal(a[1], b[1])
    if kind == "sparse":
        assert rebuilt.pos_fraction.item() == pytest.approx(0.27)
    with pytest.raises(ValueError):
        build_model("bogus", n, {})


def test_off_count_prediction():
    state, action = random_batch(4, 5)
    for kind, options in (("sparse", {"lambda_s": 0.2, "mode": "invariant"}), ("noop", {})):
        model = build_model(kind, 3, options)
        assert model.transferable
        with torch.no_grad():
            nxt, changed = model.predict(state, action)
        assert nxt.shape == (4, 5, 3) and changed.shape == (4, 5)
    for kind, options in (("sparse", {"lambda_s": 0.2}), ("dense", EPS), ("oc", {**EPS, "hidden": 8})):
        model = build_model(kind, 3, options)
        assert not model.transferable
        with pytest.raises(ValueError, match="N=3"):
            model.predict(state, action)


def test_families_are_imported_lazily_and_independently():
    code = "import sys, swm.models; print(sorted(m for m in sys.modules if m.startswith('swm.models.')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
    package = Path(swm.models.__file__).parent
    for kind in swm.models.families():
        name = swm.models.family_module(kind).rsplit(".", 1)[1]
        tree = ast.parse((package / f"{name}.py").read_text())
        imported = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)}
        imported |= {a.name for node in ast.walk(tree) if isinstance(node, ast.Import) for a in node.names}
        local = {m for m in imported if m and m.startswith("swm")}
        assert local <= {"swm.models.base", "swm.models.features", "swm.state"}, (name, local)


@pytest.mark.parametrize("n", [3, 5, 8])
@pytest.mark.parametrize("batch", [1, 7])
def test_our_flop_count_is_pytorchs(n, batch):
    """``swm.eval.efficiency`` counts linear layers itself (PyTorch's counter imports
    torch._dynamo on first use); both must agree on every family and mode."""
    from swm.eval.efficiency import count_flops

    models = [
        build_model("sparse", n, {"lambda_s": 0.2, "mode": mode, **CONTACT})
        for mode in ("global", "invariant", "contact")
    ]
    models += [build_model("dense", n, {**EPS, "residual": r}) for r in (False, True)]
    models += [build_model("oc", n, {**EPS, "hidden": 17, "residual": r}) for r in (False, True)]
    models.append(build_model("noop", n, {}))
    for model in models:
        state, action = random_batch(batch, n)
        with torch.no_grad(), FlopCounterMode(display=False) as counter:
            model.predict(state, action)
        assert count_flops(model.eval(), state, action) == counter.get_total_flops(), model.config
