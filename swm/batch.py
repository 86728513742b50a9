"""A named batch of transitions as tensors: what training and evaluation pass around."""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

import torch
from torch import Tensor

from swm.data import transitions


@dataclass(frozen=True)
class Batch:
    state: Tensor  # [B, D]
    action: Tensor  # [B, 2]
    next_poses: Tensor  # [B, N, 3]
    delta: Tensor  # [B, N, 3], yaw wrapped
    changed: Tensor  # [B, N] bool, the change mask m*
    hard: Tensor  # [B] bool, in the hard subset
    episode: Tensor  # [B] episode id
    step: Tensor  # [B] step within the episode

    @classmethod
    def from_arrays(cls, arrays: transitions.Arrays) -> "Batch":
        return cls(**{f.name: torch.from_numpy(getattr(arrays, f.name)) for f in fields(cls)})

    @classmethod
    def load(cls, path: str | Path, subset: str) -> "Batch":
        """``subset`` (one of ``transitions.SUBSETS``) of a split file."""
        return cls.from_arrays(transitions.load(path, subset))

    def __len__(self) -> int:
        return self.state.shape[0]

    def __getitem__(self, rows) -> "Batch":
        return Batch(**{f.name: getattr(self, f.name)[rows] for f in fields(self)})

    @property
    def n(self) -> int:
        return self.next_poses.shape[1]
