"""Off-road / lane departure: how far the victim's box leaves the drivable area.

The drivable area is the union of every lane polygon (centre line buffered by
half the lane width, flat ends), internal (junction) lanes included, and every
junction polygon (SUMO's junction polygon need not hold the lanes through it). The per-step
value is the largest distance (m) of a victim box corner from that area (0
when all corners are inside). Fires above 0.3 m (nuPlan
drivable_area_compliance max violation).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon

from sim.metrics.base import Metric, Threshold
from sim.metrics.context import StepContext
from sim.metrics.inputs import MetricInput
from sim.state import Lane, RoadMap


class DrivableArea:
    """Spatial index over the lane, internal lane and junction polygons of a road map."""

    def __init__(self, road_map: RoadMap) -> None:
        lanes = _lane_polygons(road_map.lanes)
        polygons = [polygon for _, polygon in lanes]
        polygons += [p for p in (Polygon(shape) for shape in road_map.junctions
                                 if len(shape) >= 3) if not p.is_empty]
        polygons += [polygon for _, polygon in _lane_polygons(road_map.internal_lanes)]
        if not polygons:
            raise ValueError("road map has no lane or junction polygons to drive on")
        shapely.prepare(polygons)
        self._polygons = polygons
        self._lane_ids = [lane_id for lane_id, _ in lanes]
        """Ids of the lanes whose polygons come first in :attr:`_polygons`."""
        self._tree = shapely.STRtree(polygons)
        self._last_hit = 0  # polygon that held the last query's points (vehicles stay put)

    def lanes_at(self, point: np.ndarray) -> list[str]:
        """Ids of the lanes whose polygon holds ``point (2,)`` m, in road-map order."""
        hits = self._tree.query(shapely.points(point), predicate="intersects")
        return [self._lane_ids[i] for i in sorted(hits.tolist()) if i < len(self._lane_ids)]

    def distance_outside(self, points: np.ndarray) -> np.ndarray:
        """``(K,)`` metres from each of ``points (K, 2)`` to the area (0 inside)."""
        if shapely.contains_xy(self._polygons[self._last_hit], points[:, 0], points[:, 1]).all():
            return np.zeros(len(points))
        hit, distance = self._tree.query_nearest(
            shapely.points(points), return_distance=True, all_matches=False
        )
        self._last_hit = int(hit[1][0])
        return distance


def _lane_polygons(lanes: tuple[Lane, ...]) -> list[tuple[str, Polygon]]:
    """``(lane id, polygon)`` of each lane with a shape: its centre line buffered by half its
    width, flat ends."""
    polygons = [(lane.id, LineString(lane.shape).buffer(0.5 * lane.width, cap_style="flat"))
                for lane in lanes if len(lane.shape) >= 2]
    return [(lane_id, polygon) for lane_id, polygon in polygons if not polygon.is_empty]


class OffRoad(Metric):
    """Largest corner distance outside the drivable area, m."""

    name = "offroad"
    unit = "m"
    threshold = Threshold(">", 0.3, "nuPlan drivable_area_compliance (0.3 m)")

    def __init__(self) -> None:
        self._area: DrivableArea | None = None
        self._road_map: RoadMap | None = None

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        if self._area is None or self._road_map is not inp.road_map:
            self._area, self._road_map = DrivableArea(inp.road_map), inp.road_map
        return float(self._area.distance_outside(ctx.victim_box).max()), True

    def event_text(self, value: float) -> str:
        return f"off-road by {value:.2f} m"

    def partner(self, inp: MetricInput) -> str:
        return "geometry"

    def because(self, inp: MetricInput) -> str:
        return inp.victim_command_partner
