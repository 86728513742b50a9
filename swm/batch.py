"""A named batch of transitions as tensors: what training and evaluation pass around."""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

import torch
from torch import Tensor

from swm.data import transitions
from swm.errors import ArtifactError


def arrays(path: str | Path, subset: str) -> transitions.Arrays:
    """``subset`` (one of ``transitions.SUBSETS``) of a split file; fail naming the file if
    it is empty, as there is nothing to train or evaluate on."""
    found = transitions.load(path, subset)
    if len(found.episode) == 0:
        raise ArtifactError(f"{path}: no transitions in subset '{subset}'; more episodes (data.*.episodes) give some")
    return found


@dataclass(frozen=True)
class Batch:
    state: Tensor  # [B, D]
    action: Tensor  # [B, 2]
    next_poses: Tensor  # [B, N, 3]
    delta: Tensor  # [B, N, 3], yaw wrapped
    changed: Tensor  # [B, N] bool, the change mask m*
    tilt: Tensor  # [B, N] the larger of each box's tilts before and after the step (rad)
    hard: Tensor  # [B] bool, in the hard subset
    episode: Tensor  # [B] episode id
    step: Tensor  # [B] step within the episode

    @classmethod
    def from_arrays(cls, arrays: transitions.Arrays) -> "Batch":
        return cls(**{f.name: torch.from_numpy(getattr(arrays, f.name)) for f in fields(cls)})

    @classmethod
    def load(cls, path: str | Path, subset: str) -> "Batch":
        """``subset`` (one of ``transitions.SUBSETS``) of a split file."""
        return cls.from_arrays(arrays(path, subset))

    def __len__(self) -> int:
        return self.state.shape[0]

    def __getitem__(self, rows) -> "Batch":
        return Batch(**{f.name: getattr(self, f.name)[rows] for f in fields(self)})

    @property
    def n(self) -> int:
        return self.next_poses.shape[1]
