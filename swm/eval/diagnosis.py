"""Why a model's rollout goes where it goes: what the rollout metric pools, taken apart.

Three data files, in this order: the evaluation split (one-step part, config ``subset``),
the train split (the range of the training inputs, config ``train_subset``), and the
held-out episodes (closed loop, every transition, as ``swm.eval.rollout``).

- ``onestep``: on the evaluation split's changed slots, the translation (m) and wrapped yaw
  (rad) error of the model against no-op's, the median ratio of the predicted to the true
  step on slots the gate lets through, and that of the raw delta (the oracle gate);
  the gate's firing rate on changed and unchanged slots.
- ``train_squares``: on the train split's changed slots, the mean squares of the true step's
  xy (m²) and yaw (rad²) parts and of the model's errors there: how much of the
  squared-error delta loss each part carries; and how much of the yaw part the largest 5 %
  of the yaw steps carry.
- ``heldout_onestep``: the same, teacher-forced on the held-out transitions, apart for those
  in the hard subset (what the models train on) and the others (small or no motion), which
  the rollout feeds the model too.
- ``closed_loop``: the rollout of ``swm.eval.rollout`` with the model's own gate, per horizon:
  translation and yaw error (mean over all, mover and static objects; median and 95th
  percentile), the gate's firing rate on changed / unchanged slots in closed loop and,
  teacher-forced, on the same logged transitions (``onestep_gate``), the median distance of
  a gated object's fed-back pose to the pusher (closed loop and teacher-forced), the median
  predicted step (and its 99th percentile) and the true step, the share of fed-back yaws
  outside [-π, π) (predictions are fed back unwrapped, as the released code did), the
  movers' median ratio of predicted to true displacement from the start, and the share of predicted objects outside the table (|x| or |y| > ``table_half``).
- ``oracle_gate``: the same rollout with the step's true change mask as the gate (an ungated
  model's prediction applied only where the mask is set): gate errors against delta errors.
- ``first_off``: each (start, object) whose predicted pose first leaves the table, and the
  model's input at that step: per feature of the object's own global features, the share of
  those inputs outside the training inputs' [min, max], against that share on the
  teacher-forced held-out inputs, and the median |z| (train mean and std).
"""

from __future__ import annotations

import math

import torch
from torch import Tensor

from swm.batch import Batch
from swm.errors import PipelineError
from swm.eval.common import Evaluation, open_checkpoint, write
from swm.eval.metrics import pose_error
from swm.eval.rollout import Step, closed_loop
from swm.models.features import OWN_WIDTH, object_features
from swm.state import XY, Layout, changed_mask, pose_change, poses_of, wrap_angle
from swm.verb import Argument, Contract

METRIC = {
    "kind": "diagnosis",
    "help": "what a checkpoint's rollout error is made of: gate, delta, off-table inputs",
    "fields": [
        "model",
        "n",
        "seed",
        "data",
        "split",
        "subset",
        "horizon",
        "onestep",
        "closed_loop",
        "oracle_gate",
        "first_off",
    ],
    "data": "split_train_heldout",  # DATA, in this order
    "config": {
        "horizon": "evaluation.rollout.horizon",
        "eps_xy": "labels.eps_xy",
        "eps_yaw": "labels.eps_yaw",
        "split": "evaluation.split",
        "subset": "evaluation.subset",
        "table_half": "env.table.half_size.0",
        "train_subset": "data.prediction.subset",
        "upright_tilt_deg": "evaluation.upright_tilt_deg",
    },  # its own jobs (not the paper's): run where the rollout diagnosis reads it
}

__all__ = ["CONTRACT", "diagnose", "main"]
DATA = ("the evaluation split", "the train split", "the held-out episodes")
FEATURES = (
    "x",
    "y",
    "yaw",
    "w_x",
    "w_y",
    "w_z",
    "v_x",
    "v_y",
    "v_z",
    "goal-x",
    "goal-y",
    "pusher-x",
    "pusher-y",
    "a_x",
    "a_y",
)  # the object's own global features (swm.models.features), in order


ARGUMENTS = (
    Argument("--checkpoint", required=True, help="model checkpoint from `train`"),
    Argument("--data", required=True, nargs=len(DATA), metavar="PARQUET", help=", ".join(DATA)),
    Argument("--seed", type=int, required=True),
    Argument("--config", required=True, help="JSON: horizon, eps_xy, eps_yaw, table_half, split, subset, train_subset"),
    Argument("--out", required=True, help="metric JSON to write"),
)


# ---------------------------------------------------------------- small measures


def translation(pred: Tensor, truth: Tensor) -> Tensor:
    return torch.linalg.vector_norm(pred[..., :XY] - truth[..., :XY], dim=-1)


def yaw_error(pred: Tensor, truth: Tensor) -> Tensor:
    return wrap_angle(pred[..., XY] - truth[..., XY]).abs()


def mean(x: Tensor, mask: Tensor | None = None) -> float | None:
    x = x if mask is None else x[mask]
    return float(x.double().mean()) if x.numel() else None


def quantile(x: Tensor, q: float, mask: Tensor | None = None) -> float | None:
    x = (x if mask is None else x[mask]).double()
    return float(torch.quantile(x, q)) if x.numel() else None


def ratio_median(num: Tensor, den: Tensor, mask: Tensor) -> float | None:
    """Median of num / den over ``mask`` (where den > 0)."""
    keep = mask & (den > 0)
    return quantile(num[keep] / den[keep], 0.5)


def off_table(poses: Tensor, half: float) -> Tensor:
    return (poses[..., :XY].abs() > half).any(dim=-1)


def oracle(model, changed: Tensor):
    """A predictor for ``closed_loop`` that gates with the logged change mask of each step."""

    def predict(state: Tensor, action: Tensor, now: Tensor) -> tuple[Tensor, Tensor]:
        mask = changed[now]
        if model.gated:
            return model.predict(state, action, gate=mask)
        pred, _ = model.predict(state, action)
        return torch.where(mask[..., None], pred, poses_of(state)), mask

    return predict


def own_features(state: Tensor, action: Tensor) -> Tensor:
    """[B, N, 15]: each object's own global features, whatever the model's inputs are."""
    return object_features(state, action, "global")[..., :OWN_WIDTH]


# ---------------------------------------------------------------- the parts


def onestep(model, d: Batch) -> dict:
    pred, gate = model.predict(d.state, d.action)
    raw = oracle(model, d.changed)(d.state, d.action, torch.arange(len(d)))[0]  # the delta on every changed slot
    poses, ch = poses_of(d.state), d.changed
    true_step = translation(d.next_poses, poses)
    return {
        "changed_slots": int(ch.sum()),
        "translation": {"model": mean(translation(pred, d.next_poses), ch), "noop": mean(true_step, ch)},
        "yaw": {"model": mean(yaw_error(pred, d.next_poses), ch), "noop": mean(yaw_error(poses, d.next_poses), ch)},
        "step_ratio": ratio_median(translation(pred, poses), true_step, ch & gate),
        "raw_step_ratio": ratio_median(translation(raw, poses), true_step, ch),
        "gate": {"changed": mean(gate.double(), ch), "unchanged": mean(gate.double(), ~ch)},
    }


TAIL = 0.05  # the largest yaw steps whose share of the yaw target's mean square is reported


def squared_parts(model, d: Batch, upright_tilt: float) -> dict:
    """On the changed slots of ``d``: the mean squares of the target step, xy (m²) and yaw
    (rad²), and of the error of the model's step there (its raw delta, the oracle gate): what
    the squared-error delta loss weighs, part by part; the share of the yaw part carried by
    the largest ``TAIL`` of the yaw steps; and the share of changed slots whose box tilts
    past ``upright_tilt`` (rad) at either end of the step, with the share of the yaw part
    they carry (where the ZYX yaw is not the box's heading)."""
    pred = oracle(model, d.changed)(d.state, d.action, torch.arange(len(d)))[0]
    ch, true = d.changed, d.delta
    err_xy = (pred[..., :XY] - d.next_poses[..., :XY]).square().sum(dim=-1)
    err_yaw = wrap_angle(pred[..., XY] - d.next_poses[..., XY]).square()
    yaw2 = true[..., XY][ch].double().square().sort(descending=True).values
    tail = yaw2[: math.ceil(TAIL * len(yaw2))].sum() / yaw2.sum() if len(yaw2) else None
    tilted = d.tilt[ch] > upright_tilt
    yaw_sq = true[..., XY][ch].double().square()
    return {
        "target_xy": mean(true[..., :XY].square().sum(dim=-1), ch),
        "target_yaw": mean(true[..., XY].square(), ch),
        "error_xy": mean(err_xy, ch),
        "error_yaw": mean(err_yaw, ch),
        "target_yaw_tail_share": None if tail is None else float(tail),
        "tilted_share": float(tilted.double().mean()) if len(tilted) else None,
        "target_yaw_tilted_share": float(yaw_sq[tilted].sum() / yaw_sq.sum()) if yaw_sq.sum() > 0 else None,
    }


class Curves:
    """Per-horizon lists under dotted names, appended step by step."""

    def __init__(self) -> None:
        self.data: dict = {}

    def add(self, name: str, value) -> None:
        node = self.data
        *path, leaf = name.split(".")
        for part in path:
            node = node.setdefault(part, {})
        node.setdefault(leaf, []).append(value)


def errors(curves: Curves, step: Step, truth: Tensor, moved: Tensor) -> None:
    """Translation and yaw error over all, mover and static objects, and the pose L2."""
    subsets = {"overall": None, "mover": moved, "static": ~moved}
    for name, err in (
        ("translation", translation(step.predicted, truth)),
        ("yaw", yaw_error(step.predicted, truth)),
        ("l2", pose_error(step.predicted, truth)),
    ):
        for subset, mask in subsets.items():
            curves.add(f"{name}.{subset}", mean(err, mask))


def diagnose(ev: Evaluation, split: Batch, train: Batch, cfg: dict) -> dict:
    d, model, half = ev.data, ev.model, cfg["table_half"]
    start_poses, horizon = poses_of(d.state), cfg["horizon"]
    teacher_pred, teacher_gate = model.predict(d.state, d.action)
    pusher = Layout(d.n).split(d.state)[0]
    tr_feat = own_features(train.state, train.action).reshape(-1, OWN_WIDTH).double()
    lo, hi = tr_feat.min(dim=0).values, tr_feat.max(dim=0).values
    centre, scale = tr_feat.mean(dim=0), tr_feat.std(dim=0).clamp_min(1e-12)

    def outside(features: Tensor) -> Tensor:
        return (features < lo) | (features > hi)

    curves = Curves()
    gone = torch.zeros(len(d), d.n, dtype=torch.bool)  # (start, object) already off the table
    events = []  # the inputs [K, 15] at the step each (start, object) first goes off, and that step
    for step in closed_loop(ev, horizon):
        now, truth, ch = step.now, d.next_poses[step.now], d.changed[step.now]
        moved = changed_mask(pose_change(start_poses[step.starts], truth), cfg["eps_xy"], cfg["eps_yaw"])
        fed = poses_of(step.inputs)
        errors(curves, step, truth, moved)
        t_err = translation(step.predicted, truth)
        curves.add("translation.p50", quantile(t_err, 0.5))
        curves.add("translation.p95", quantile(t_err, 0.95))
        for name, gate in (("gate", step.gate), ("onestep_gate", teacher_gate[now])):
            curves.add(f"{name}.changed", mean(gate.double(), ch))
            curves.add(f"{name}.unchanged", mean(gate.double(), ~ch))
        to_pusher = torch.linalg.vector_norm(pusher[now][:, None, :] - fed[..., :XY], dim=-1)
        teacher_to_pusher = torch.linalg.vector_norm(pusher[now][:, None, :] - start_poses[now][..., :XY], dim=-1)
        curves.add("gated_pusher_distance.closed", quantile(to_pusher, 0.5, step.gate))
        curves.add("gated_pusher_distance.onestep", quantile(teacher_to_pusher, 0.5, teacher_gate[now]))
        pred_step, true_step = translation(step.predicted, fed), translation(truth, start_poses[now])
        curves.add("step.predicted_gated", quantile(pred_step, 0.5, step.gate))
        curves.add("step.predicted_gated_p99", quantile(pred_step, 0.99, step.gate))
        curves.add("step.true_changed", quantile(true_step, 0.5, ch))
        curves.add(
            "displacement_ratio",
            ratio_median(
                translation(step.predicted, start_poses[step.starts]),
                translation(truth, start_poses[step.starts]),
                moved,
            ),
        )
        curves.add("fed_yaw_outside", mean(((fed[..., XY] >= math.pi) | (fed[..., XY] < -math.pi)).double()))
        off = off_table(step.predicted, half)
        curves.add("off_table", mean(off.double()))
        first = off & ~gone[step.starts]
        gone[step.starts] |= off
        if first.any():
            rows, objects = first.nonzero(as_tuple=True)
            feats = own_features(step.inputs, d.action[now])[rows, objects].double()
            events.append((feats, torch.full((len(rows),), step.horizon), pred_step[rows, objects]))
    run = curves.data
    oracle_curves = Curves()
    for step in closed_loop(ev, horizon, oracle(model, d.changed)):
        truth = d.next_poses[step.now]
        moved = changed_mask(pose_change(start_poses[step.starts], truth), cfg["eps_xy"], cfg["eps_yaw"])
        errors(oracle_curves, step, truth, moved)
        oracle_curves.add("off_table", mean(off_table(step.predicted, half).double()))
    teacher = own_features(d.state, d.action).reshape(-1, OWN_WIDTH).double()
    return {
        "data": "heldout",
        "split": cfg["split"],
        "subset": cfg["subset"],
        "table_half": half,
        "transitions": len(d),
        "horizon": list(range(1, len(run["off_table"]) + 1)),
        "onestep": onestep(model, split),
        "train_squares": squared_parts(model, train, math.radians(cfg["upright_tilt_deg"])),
        "heldout_onestep": {"hard": onestep(model, d[d.hard]), "other": onestep(model, d[~d.hard])},
        "closed_loop": run,
        "oracle_gate": oracle_curves.data,
        "first_off": {
            "pairs": len(d) * d.n,
            "features": list(FEATURES),
            "train_min": lo.tolist(),
            "train_max": hi.tolist(),
            "outside_onestep": outside(teacher).double().mean(dim=0).tolist(),
            **first_off(events, outside, centre, scale),
        },
    }


def first_off(events: list[tuple[Tensor, Tensor, Tensor]], outside, centre: Tensor, scale: Tensor) -> dict:
    """The inputs (features, horizon, predicted step) at each first step off the table, against
    the training inputs: per feature the share outside their range and the median |z|."""
    if not events:
        return {
            "events": 0,
            **dict.fromkeys(("horizon_median", "step_median", "outside_any", "outside_events", "z_median")),
        }
    feats, horizons, steps = (torch.cat(parts).double() for parts in zip(*events))
    out = outside(feats)
    return {
        "events": len(feats),
        "horizon_median": float(horizons.median()),
        "step_median": float(steps.median()),
        "outside_any": float(out.any(dim=1).double().mean()),
        "outside_events": out.double().mean(dim=0).tolist(),
        "z_median": ((feats - centre) / scale).abs().median(dim=0).values.tolist(),
    }


def main(job) -> None:
    args, cfg = job.args, job.config
    split_path, train_path, heldout_path = args.data
    model, facts = open_checkpoint(args.checkpoint)
    loaded = [
        Batch.load(split_path, cfg["subset"]),
        Batch.load(train_path, cfg["train_subset"]),
        Batch.load(heldout_path, "all"),
    ]
    for path, data in zip(args.data, loaded):
        if not model.takes(data.n) or data.n != model.n:
            raise PipelineError(f"{path}: has N={data.n} objects, but {args.checkpoint} is a model of N={model.n}")
    split, train, heldout = loaded
    with torch.no_grad():
        metrics = diagnose(Evaluation(model, facts, heldout, heldout_path), split, train, cfg)
    write(job, model, facts, metrics, inputs=[args.checkpoint, *args.data])
    cl, h = metrics["closed_loop"], metrics["horizon"][-1]
    print(
        f"H{h}: translation {cl['translation']['overall'][-1]:.4f} m, yaw {cl['yaw']['overall'][-1]:.4f} rad, "
        f"off table {100 * cl['off_table'][-1]:.1f}%; oracle gate L2 {metrics['oracle_gate']['l2']['overall'][-1]:.4f}"
    )


CONTRACT = Contract(ARGUMENTS, main)
