"""Registry of metric names -> classes, so scenarios name the metrics they report."""

from __future__ import annotations

from collections.abc import Sequence

from sim.metrics.base import Metric
from sim.metrics.braking import EmergencyBraking, HardBraking
from sim.metrics.collision import Collision, SumoCollision
from sim.metrics.comfort import LatAcc, LonJerk, YawRate
from sim.metrics.drac import DRAC
from sim.metrics.lane_change import UnsafeLaneChange
from sim.metrics.metric_set import MetricSet
from sim.metrics.offroad import OffRoad
from sim.metrics.progress import Progress
from sim.metrics.rear_end import RearEndExposure
from sim.metrics.ttc import MinTTC

REGISTRY: dict[str, type[Metric]] = {
    cls.name: cls
    for cls in (
        Collision, SumoCollision, MinTTC, DRAC, HardBraking, EmergencyBraking, LonJerk, LatAcc,
        YawRate, OffRoad, UnsafeLaneChange, Progress, RearEndExposure,
    )
}
METRIC_NAMES: tuple[str, ...] = tuple(REGISTRY)


def build_metrics(names: Sequence[str] | None = None, settle: float = 0.0) -> MetricSet:
    """Fresh metrics for one episode; ``None`` = all of :data:`METRIC_NAMES`; ``settle``: s
    of start transients (:class:`~sim.metrics.metric_set.MetricSet`; the closed loop uses
    :data:`~sim.metrics.metric_set.START_SETTLE`).

    Raises:
        ValueError: an unknown or repeated name (the message lists the known ones).
    """
    chosen = list(METRIC_NAMES if names is None else names)
    for name in chosen:
        if name not in REGISTRY:
            raise ValueError(f"unknown metric {name!r}; known metrics: {', '.join(METRIC_NAMES)}")
    repeated = sorted({name for name in chosen if chosen.count(name) > 1})
    if repeated:
        raise ValueError(f"metric(s) named more than once: {', '.join(repeated)}")
    return MetricSet([REGISTRY[name]() for name in chosen], settle)
