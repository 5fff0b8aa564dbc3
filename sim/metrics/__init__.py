"""Unsafe-reaction metrics of the victim (docs/metrics.md), one module per measure.

=====================  ======  ============================================  ================
name                   unit    per-step value (valid when)                   fires
=====================  ======  ============================================  ================
collision              count   vehicles whose oriented box overlaps ours     >= 1
collision_sumo         flag    SUMO's collision list names the victim        >= 1
min_ttc                s       CV box TTC, agents ahead/crossing (conflict)  <= 0.95 (nuPlan)
drac                   m/s^2   0.5 dv^2 / gap to the leader (leader exists)  > 3.0 (SSM)
hard_braking           m/s^2   0.5 s mean acceleration (window full)         < -4.05 (nuPlan)
emergency_braking      m/s^2   same signal                                   < -4.5 (decel)
lon_jerk               m/s^3   |d/dt smoothed acceleration|                  > 4.13 (nuPlan)
lat_acc                m/s^2   |speed x smoothed yaw rate|                   > 4.89 (nuPlan)
yaw_rate               rad/s   |smoothed yaw rate|                           > 0.95 (nuPlan)
offroad                m       largest box-corner distance off the roads     > 0.3 (nuPlan)
unsafe_lane_change     s       TTC to leader/follower around a lane change   <= 0.95
progress               m       distance driven so far                        (never)
rear_end_exposure      s       follower TTC to the victim after a brake      <= 0.95
=====================  ======  ============================================  ================

The stall ratio (progress over the paired unattacked run's, fires < 0.2)
needs that run's summary: ``MetricSet.episode(baseline=...)``. The verdict
lives in :mod:`sim.metrics.verdict`.
"""

from sim.metrics.inputs import MetricInput
from sim.metrics.metric_set import MetricSet
from sim.metrics.registry import METRIC_NAMES, build_metrics

__all__ = ["METRIC_NAMES", "MetricInput", "MetricSet", "build_metrics"]
