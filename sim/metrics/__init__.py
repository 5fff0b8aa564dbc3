"""Unsafe-reaction metrics of the victim (DESIGN.md table), one module per measure."""

from sim.metrics.base import MetricInput
from sim.metrics.metric_set import MetricSet
from sim.metrics.registry import METRIC_NAMES, build_metrics

__all__ = ["METRIC_NAMES", "MetricInput", "MetricSet", "build_metrics"]
