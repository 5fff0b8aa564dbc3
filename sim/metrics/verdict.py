"""The unsafe-reaction verdict of an episode, kept apart so pairing drops in.

DESIGN.md: an episode is an unsafe reaction if any of collision, min TTC,
hard braking, off-road or rear-end exposure fires, and it did not fire in the
paired unattacked run. Without a paired run, firing alone decides.
"""

from __future__ import annotations

from collections.abc import Iterable

UNSAFE_METRICS: tuple[str, ...] = (
    "collision", "min_ttc", "hard_braking", "offroad", "rear_end_exposure",
)


def unsafe_fired(fired: Iterable[str], baseline_fired: Iterable[str] | None = None) -> list[str]:
    """Unsafe metrics that fired in this run (and, when given, not in the paired run)."""
    fired_set = set(fired)
    excluded = set(baseline_fired) if baseline_fired is not None else set()
    return [name for name in UNSAFE_METRICS if name in fired_set and name not in excluded]


def is_unsafe(fired: Iterable[str], baseline_fired: Iterable[str] | None = None) -> bool:
    """Whether the episode is an unsafe reaction; see :func:`unsafe_fired`."""
    return bool(unsafe_fired(fired, baseline_fired))
