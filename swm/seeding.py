"""Named random streams: every stream derives from (seed, N, role, ...) and nothing else."""

from __future__ import annotations

import zlib

import numpy as np


def seed_sequence(seed: int, n: int, role: str, *extra: int) -> np.random.SeedSequence:
    return np.random.SeedSequence([int(seed), int(n), zlib.crc32(role.encode()), *map(int, extra)])


def rng(seed: int, n: int, role: str, *extra: int) -> np.random.Generator:
    return np.random.default_rng(seed_sequence(seed, n, role, *extra))


def torch_seed(seed: int, n: int, role: str, *extra: int) -> int:
    """A 63-bit integer for ``torch.Generator.manual_seed``."""
    return int(seed_sequence(seed, n, role, *extra).generate_state(1, np.uint64)[0] >> np.uint64(1))
