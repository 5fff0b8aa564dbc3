"""Per-case seeds that cannot collide: derived from a key tuple by numpy's SeedSequence."""

from __future__ import annotations

import numpy as np


def derive_seed(*keys: int) -> int:
    """A seed in [0, 2**63) for the key tuple (e.g. run seed, case, restart).

    The tuple feeds ``numpy.random.SeedSequence``, unlike an arithmetic stride, where
    ``(s, r + 1)`` and ``(s + 1, r)`` meet. SeedSequence splits each key into 32-bit words
    and ignores trailing zero words, so ``(1,)`` and ``(1, 0)``, or ``(2**32,)`` and
    ``(0, 1)``, give the same seed: tuples of one fixed length with keys below 2**32 never
    meet, and every caller uses one length.

    Raises:
        ValueError: a key is negative.
    """
    if any(int(k) < 0 for k in keys):
        raise ValueError(f"seed keys must be >= 0, got {keys}")
    state = np.random.SeedSequence([int(k) for k in keys]).generate_state(1, np.uint64)[0]
    return int(state) >> 1
