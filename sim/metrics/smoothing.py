"""Causal moving average over a fixed time window of a per-step signal."""

from __future__ import annotations

from collections import deque

SMOOTHING_WINDOW = 0.5  # s


class MovingAverage:
    """Mean of the last ``round(window / dt)`` samples; ready once the window is full."""

    def __init__(self, dt: float, window: float = SMOOTHING_WINDOW) -> None:
        self._samples: deque[float] = deque(maxlen=max(1, round(window / dt)))

    def push(self, value: float) -> float:
        """Add a sample and return the current mean."""
        self._samples.append(value)
        return sum(self._samples) / len(self._samples)

    @property
    def ready(self) -> bool:
        return len(self._samples) == self._samples.maxlen
