"""The released code's random streams for planning episodes, beside ours (docs/authors-definitions.md).

Ours derive every layout and action stream from (seed, N, role) (``swm.seeding``) and place
a box by drawing its x, y and yaw together on every try. The authors' planning script
seeded each episode's environment with the bare layout seed (``layout_seed + i``), drew a
box's x, y until it fitted and only then its yaw, and seeded the actions of episode i with
``i`` (their plan seed 0 plus i) whatever the model's training seed. A condition with
``streams: authors`` plays those layouts and action streams, so our random and scripted
baselines can be set beside the paper's episode for episode.
"""

from __future__ import annotations

import math

import numpy as np

from swm.sim.env import LayoutError, Tabletop


class AuthorsTabletop(Tabletop):
    """The same table, boxes placed in the released code's order of draws: per box, x and
    y until the spot is free (same rules and tries as ours), then its yaw once."""

    def sample_layout(self, rng: np.random.Generator, pusher_start: np.ndarray) -> list[tuple[float, float, float]]:
        bound, separation = self.layout["bound"], self.layout["separation"]
        clearance, tries = self.layout["clearance"], self.layout["max_tries"]
        placed: list[tuple[float, float, float]] = []
        for i in range(self.n):
            for _ in range(tries):
                x, y = rng.uniform(-bound, bound, size=2)
                if (
                    math.hypot(x - pusher_start[0], y - pusher_start[1]) >= clearance
                    and math.hypot(x - self.goal[0], y - self.goal[1]) >= clearance
                    and all(math.hypot(x - px, y - py) > separation for px, py, _ in placed)
                ):
                    break
            else:
                raise LayoutError(
                    f"could not place box {i} of {self.n} in {tries} tries in the authors' "
                    f"layout stream (bound {bound}, separation {separation})"
                )
            placed.append((float(x), float(y), float(rng.uniform(-math.pi, math.pi))))
        return placed


def layout_rng(layout_seed: int) -> np.random.Generator:
    """The authors' environment seed of an episode: the bare layout seed."""
    return np.random.default_rng(layout_seed)


def action_rng(episode: int) -> np.random.Generator:
    """The authors' action stream of episode ``episode``: plan seed 0 plus the episode index,
    the same for every training seed."""
    return np.random.default_rng(episode)
