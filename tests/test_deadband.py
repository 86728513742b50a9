"""The dense deadband sweep (docs/definitions.md#metrics): its log-spaced taus as configured, and the sweep on a real model."""

import math

import pytest
import torch

from swm.batch import Batch
from swm.errors import PipelineError
from swm.eval.common import Evaluation
from swm.eval.deadband import sweep, taus
from test_eval import configured


def test_configured_taus_are_log_spaced_from_the_papers_start_to_the_tables_half_size(study):
    cfg = study["evaluation"]["deadband"]
    grid = taus(cfg["tau_min"], cfg["tau_max"], cfg["per_decade"])
    assert grid[0] == cfg["tau_min"] == cfg["paper_range"][0] and grid[-1] == cfg["tau_max"]
    assert cfg["tau_max"] == study["env"]["table"]["half_size"][0]  # the sweep ends where no object can go
    step = 10 ** (1 / cfg["per_decade"])
    ratios = [b / a for a, b in zip(grid, grid[1:])]
    assert ratios[:-1] == pytest.approx([step] * (len(grid) - 2), rel=1e-9) and 1 < ratios[-1] <= step
    assert cfg["paper_range"][1] in grid  # both ends of the paper's span are points of the sweep
    assert len(grid) == math.floor(cfg["per_decade"] * math.log10(cfg["tau_max"] / cfg["tau_min"])) + 2


def test_taus_hit_every_decade_close_on_tau_max_and_refuse_an_empty_span():
    assert taus(1e-3, 1e-1, 2) == [0.001, 0.003162277660, 0.01, 0.031622776602, 0.1]  # tau_max on the grid: once
    assert taus(1e-3, 0.05, 1) == [0.001, 0.01, 0.05]
    with pytest.raises(PipelineError, match=r"evaluation\.deadband\.tau_max: 0\.001 is not above tau_min 0\.01"):
        taus(0.01, 0.001, 10)


def test_sweep_of_a_real_dense_model_trades_recall_for_threshold(study):
    n, rows = 3, 64
    g = torch.Generator().manual_seed(0)
    state = torch.rand(rows, 4 + 9 * n, generator=g) * 0.4 - 0.2
    poses = state[:, 2 : 2 + 3 * n].reshape(rows, n, 3)
    changed = torch.rand(rows, n, generator=g) < 0.4
    batch = Batch(
        state=state,
        action=torch.rand(rows, 2, generator=g) * 2 - 1,
        next_poses=poses,
        delta=poses * 0,
        changed=changed,
        tilt=torch.zeros(changed.shape),
        hard=torch.ones(rows, dtype=torch.bool),
        episode=torch.arange(rows),
        step=torch.zeros(rows, dtype=torch.long),
    )
    model = configured(study, "dense", n).eval()
    grid = [0.0, *taus(1e-3, 0.34, 10), 1e3]
    got = sweep(Evaluation(model, {}, batch, "hand-made"), grid)
    assert set(got) == {"precision", "recall", "f1"} and all(len(v) == len(grid) for v in got.values())
    share = float(changed.float().mean())
    assert got["recall"][0] == 1.0 and got["precision"][0] == pytest.approx(share)  # every output moves
    assert got["recall"][-1] == got["precision"][-1] == got["f1"][-1] == 0.0  # nothing moves a kilometre
    assert all(a >= b for a, b in zip(got["recall"], got["recall"][1:]))
    assert len(set(got["recall"])) > 2  # the untrained model's displacements fall inside the sweep
