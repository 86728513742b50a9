"""How the workflow's rules cut the study into jobs, where a rule needs more than a path.

The Snakefile alone imports this module: no job's code imports it, so changing how jobs are
cut reruns no job (``swm.codegraph`` keys each job on the code its verb can run).
"""

from __future__ import annotations

import shlex

from swm.verbs import THEN

PAPER_BLOCK = 3  # seeds 0-2, the paper's, are one block: adding seeds never reruns them
SEED_BLOCK = 7  # seeds per block after them: seeds 3-9 are one block, so ten seeds are two


def block_of(seed: int) -> int:
    return 0 if seed < PAPER_BLOCK else 1 + (seed - PAPER_BLOCK) // SEED_BLOCK


def seed_blocks(seeds: list[int]) -> dict[int, list[int]]:
    """The study's seeds in blocks by value, {block: its seeds}: seeds 0-2 are block 0, 3-9
    block 1, 10-16 block 2, ... A training or evaluation job covers one block of one (model,
    N): it pays for starting Python and torch once per block (benchmarks/README.md: the start-up share), while
    adding a seed reruns only its own block's jobs (seeds 0-9 after seeds 0-2: block 1 only).
    A block's seeds run one after another, so a cluster gets fewer, longer jobs."""
    blocks: dict[int, list[int]] = {}
    for seed in sorted(seeds):
        blocks.setdefault(block_of(seed), []).append(seed)
    return blocks


def invocations(runs: list[tuple[str, dict]]) -> str:
    """The shell words after `python -m swm` of a job that runs several invocations one after
    another in one process (``runs``: (verb, {option: value or list of values}) pairs): starting
    Python and torch costs more than the work of one checkpoint, and each runs exactly as it
    would alone."""

    def words(value) -> str:
        values = value if isinstance(value, list) else [value]
        return " ".join(shlex.quote(str(v)) for v in values)

    return f" {THEN} ".join(
        " ".join([verb, *(f"--{k} {words(v)}" for k, v in options.items())]) for verb, options in runs
    )
