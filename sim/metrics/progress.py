"""Progress of the victim (distance driven) and the stall ratio against a paired run.

The stall ratio is the victim's progress over its progress in the paired
unattacked run of the same seed; below 0.2 it counts as a stall /
over-reaction. Without the paired run it is not valid.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from sim.metrics.base import Metric, Threshold
from sim.metrics.context import StepContext
from sim.metrics.inputs import MetricInput

STALL = Threshold("<", 0.2, "progress over the paired unattacked run's (docs/metrics.md)")


class Progress(Metric):
    """Cumulative distance driven by the victim's centre, m (never fires)."""

    name = "progress"
    unit = "m"
    threshold = None

    def __init__(self) -> None:
        self._previous: np.ndarray | None = None
        self._distance = 0.0

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        xy = inp.world.xy[ctx.victim]
        if self._previous is not None:
            self._distance += float(np.hypot(*(xy - self._previous)))
        self._previous = np.array(xy)
        return self._distance, True

    def details(self) -> dict[str, object]:
        return {"distance_m": self._distance}


def stall_ratio(summary: Mapping, baseline: Mapping | None) -> dict[str, object]:
    """Stall entry of an episode summary from its own and the paired run's summaries.

    Args:
        summary: this episode's summary (needs ``metrics.progress``).
        baseline: the paired unattacked run's summary, or None.

    Returns:
        ``{"ratio": float | None, "valid": bool, "fired": bool, "threshold": ...}``;
        not valid without a baseline or when the baseline did not move.
    """
    entry: dict[str, object] = {
        "ratio": None, "valid": False, "fired": False,
        "threshold": {"op": STALL.op, "bound": STALL.bound, "source": STALL.source},
    }
    own = summary.get("metrics", {}).get("progress")
    if baseline is None or own is None:
        return entry
    try:
        reference = baseline["metrics"]["progress"]["distance_m"]
    except (KeyError, TypeError):
        raise ValueError("paired baseline summary has no metrics.progress.distance_m") from None
    if not reference or reference <= 0:
        return entry
    ratio = float(own["distance_m"]) / float(reference)
    entry.update(ratio=ratio, valid=True, fired=STALL.fires(ratio))
    return entry
