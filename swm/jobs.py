"""How the workflow's rules cut the study into jobs, where a rule needs more than a path.

The Snakefile alone imports this module: no job's code imports it, so changing how jobs are
cut reruns no job (``swm.codegraph`` keys each job on the modules its verb imports).
"""

from __future__ import annotations

SEED_BLOCK = 3  # seeds per training or evaluation job


def seed_blocks(seeds: list[int]) -> dict[int, list[int]]:
    """The study's seeds in blocks of ``SEED_BLOCK`` by value, {block: its seeds}: seeds 0-2
    are block 0, 3-5 block 1, ... A training or evaluation job covers one block of one (model,
    N), so it amortises starting Python and torch over a few seeds, while adding a seed reruns
    only its own block's jobs (seeds 0-9 after seeds 0-2: blocks 1-3, never block 0)."""
    blocks: dict[int, list[int]] = {}
    for seed in sorted(seeds):
        blocks.setdefault(seed // SEED_BLOCK, []).append(seed)
    return blocks
