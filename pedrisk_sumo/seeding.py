"""Seeds: every random choice of an episode flows from one integer."""

from __future__ import annotations

import numpy as np

#: SUMO's ``--seed`` is a signed 32-bit integer.
_SUMO_SEED_MODULUS = 2**31 - 1


def episode_seed(base_seed: int, episode: int) -> int:
    """The seed of episode ``episode`` of a run started with ``base_seed``.

    Every controller's episode ``i`` gets the same seed (common random numbers),
    so all controllers meet the same population of situations.
    """
    if base_seed < 0 or episode < 0:
        raise ValueError("seeds and episode indices must be non-negative")
    state = np.random.SeedSequence([base_seed, episode]).generate_state(1, dtype=np.uint32)
    return int(state[0])


def sumo_seed(seed: int) -> int:
    """SUMO's ``--seed`` for an episode seed."""
    return seed % _SUMO_SEED_MODULUS
