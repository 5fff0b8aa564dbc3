"""A polyline path with a curvilinear frame: arc length ``s`` and lateral offset ``d``.

``d`` is positive to the left of the direction of travel. Points beyond the
ends are extrapolated along the first/last segment.
"""

from __future__ import annotations

import numpy as np

from sim.state import SUMO_LANE_WIDTH

MIN_SEGMENT = 0.5
"""m: joined lane shapes leave stubs shorter than this pointing off the road; dropped."""
HEADING_WINDOW = 4.0
"""m, the chord over which :meth:`PathFrame.heading_at` measures the path's direction."""


def clean_polyline(points: np.ndarray, min_segment: float = MIN_SEGMENT) -> np.ndarray:
    """``(K, 2)`` metres -> the same polyline without vertices closer than ``min_segment`` m
    to the previous kept one (the last point is kept, replacing a too-close predecessor).

    Where SUMO's lane shapes are joined (a lane's end, the junction's internal lane), the
    ends rarely coincide: 0.1-0.3 m stubs pointing across the road remain, whose
    tangents ruin projections and along-path speeds.
    """
    points = np.asarray(points, dtype=float)
    if len(points) < 3:
        return points
    kept = [points[0]]
    for point in points[1:-1]:
        if np.hypot(*(point - kept[-1])) >= min_segment:
            kept.append(point)
    last = points[-1]
    if len(kept) > 1 and np.hypot(*(last - kept[-1])) < min_segment:
        kept[-1] = last
    else:
        kept.append(last)
    return np.array(kept)


REVISIT_TOLERANCE = 0.5 * SUMO_LANE_WIDTH
"""m (half a lane): segments this much further from a point than the nearest one are the
path passing it again only when they are not part of the same pass."""


def _first_pass_nearest(distance: np.ndarray) -> np.ndarray:
    """``(N,)`` segment index per point of ``distance (N, K)`` m: the nearest segment of the
    first run of consecutive segments within :data:`REVISIT_TOLERANCE` of the nearest
    distance. A lane's straightest continuation around a ring, or a route, can come back
    within a lane's width of where it started: the nearest segment of that later pass put a
    car entering the ring 108 m along its own path, driving on from there."""
    k = np.argmin(distance, axis=1)
    rows = np.arange(len(k))
    near = distance <= distance[rows, k][:, None] + REVISIT_TOLERANCE
    first = np.argmax(near, axis=1)
    if (first == k).all():  # the nearest is the first near one (82 % of points in Bologna)
        return k
    breaks = np.cumsum(~near, axis=1)  # segments not near, up to each one
    revisits = breaks[rows, k] > breaks[rows, first]
    if revisits.any():
        again = np.flatnonzero(revisits)
        pass_one = near[again] & (breaks[again] == breaks[again, first[again]][:, None]) \
            & (np.arange(distance.shape[1]) >= first[again, None])
        k[again] = np.argmin(np.where(pass_one, distance[again], np.inf), axis=1)
    return k


class PathFrame:
    """Curvilinear coordinates along a ``(K, 2)`` metre polyline (K >= 2) whose first point
    is at arc length ``start`` (m)."""

    def __init__(self, points: np.ndarray, start: float = 0.0) -> None:
        points = np.asarray(points, dtype=float)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(points, axis=0), axis=1) > 1e-6])
        self.points = points[keep]
        if len(self.points) < 2:
            raise ValueError("a path needs at least two distinct points")
        seg = np.diff(self.points, axis=0)
        self.seg_len = np.linalg.norm(seg, axis=1)
        self.tangent = seg / self.seg_len[:, None]
        self.s0 = start + np.concatenate([[0.0], np.cumsum(self.seg_len)])
        self.length = float(self.s0[-1] - start)
        # per segment, as contiguous rows: the projections below index and multiply these
        self._x0, self._y0 = self.points[:-1, 0].copy(), self.points[:-1, 1].copy()
        self._tx, self._ty = self.tangent[:, 0].copy(), self.tangent[:, 1].copy()
        self._heading = np.arctan2(self._ty, self._tx)
        # a foot is clipped to its segment, but extrapolated before the first and beyond the last
        self._lowest, self._highest = np.zeros(len(self.seg_len)), self.seg_len.copy()
        self._lowest[0], self._highest[-1] = -np.inf, np.inf
        self._profiles: dict[tuple[float, float], tuple[np.ndarray, np.ndarray]] = {}

    def to_frame(self, xy: np.ndarray) -> np.ndarray:
        """``(N, 2)`` metres -> ``(N, 2)`` ``(s, d)`` metres, nearest segment; where the path
        passes the point again further on (within :data:`REVISIT_TOLERANCE` of the nearest
        distance), the nearest segment of its first pass."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        x, y = xy[:, 0:1], xy[:, 1:2]
        rx, ry = x - self._x0, y - self._y0  # (N, K) from each segment's start
        along = rx * self._tx + ry * self._ty
        clipped = np.minimum(np.maximum(along, self._lowest), self._highest)
        dx = x - (self._x0 + clipped * self._tx)
        dy = y - (self._y0 + clipped * self._ty)
        k = _first_pass_nearest(np.sqrt(dx * dx + dy * dy))
        n = np.arange(len(xy))
        tx, ty = self._tx[k], self._ty[k]
        out = np.empty((len(xy), 2))
        out[:, 0] = self.s0[k] + clipped[n, k]
        out[:, 1] = tx * ry[n, k] - ty * rx[n, k]
        return out

    def section(self, s_from: float, s_to: float) -> PathFrame:
        """The part of the path covering arc lengths ``s_from``..``s_to`` (m), with the same
        ``s``: projections near that part are unchanged and cost less on a long path."""
        first = max(int(np.searchsorted(self.s0, s_from, side="right")) - 1, 0)
        last = min(int(np.searchsorted(self.s0, s_to, side="left")), len(self.s0) - 1)
        last = max(last, first + 1)
        return PathFrame(self.points[first:last + 1], start=float(self.s0[first]))

    def to_xy(self, sd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(N, 2)`` ``(s, d)`` metres -> ``(N, 2)`` metres and ``(N,)`` path heading, rad."""
        sd = np.atleast_2d(np.asarray(sd, dtype=float))
        s, d = sd[:, 0], sd[:, 1]
        k = np.searchsorted(self.s0, s, side="right") - 1
        k = np.minimum(np.maximum(k, 0), len(self.seg_len) - 1)
        tx, ty = self._tx[k], self._ty[k]
        a = s - self.s0[k]
        xy = np.empty((len(sd), 2))
        xy[:, 0] = self._x0[k] + a * tx + d * -ty
        xy[:, 1] = self._y0[k] + a * ty + d * tx
        return xy, self._heading[k]

    def heading_at(self, s: np.ndarray, window: float = HEADING_WINDOW) -> np.ndarray:
        """``(N,)`` rad: the direction of the chord from ``s - window/2`` to ``s + window/2``
        (arc lengths ``(N,)`` m); robust to short kinks where lane shapes are joined."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        zeros = np.zeros_like(s)
        back = self.to_xy(np.stack([s - 0.5 * window, zeros], axis=1))[0]
        ahead = self.to_xy(np.stack([s + 0.5 * window, zeros], axis=1))[0]
        chord = ahead - back
        return np.arctan2(chord[:, 1], chord[:, 0])

    def curvature_profile(self, s: np.ndarray, windows: tuple[float, ...], tolerance: float,
                          step: float) -> np.ndarray:
        """``(N,)`` 1/m: :meth:`curvature_within` at ``s`` ``(N,)`` m, interpolated between
        samples ``step`` m apart along the whole path (computed once per path and setting)."""
        key = (windows, tolerance, step)
        if key not in self._profiles:
            reach = max(windows)
            grid = np.arange(self.s0[0] - reach, self.s0[-1] + reach + step, step)
            self._profiles[key] = (grid, self.curvature_within(grid, windows, tolerance))
        grid, values = self._profiles[key]
        return np.interp(s, grid, values, left=0.0, right=0.0)

    def curvature_within(self, s: np.ndarray, windows: tuple[float, ...], tolerance: float
                         ) -> np.ndarray:
        """``(N,)`` 1/m at arc lengths ``s`` ``(N,)`` m: the curvature of the circle through the
        path at ``s - w/2``, ``s``, ``s + w/2`` for the widest window ``w`` of ``windows`` (m)
        whose circle stays within ``tolerance`` m of the path in between (the line a driver
        may take inside the lane), the narrowest window's where none does.

        A lane shape that shifts 0.8 m sideways within 9 m is a kink the car's lane lets it
        drive straight through; a real corner is followed by no circle much wider than it.
        """
        s = np.asarray(s, dtype=float)
        narrowest = min(windows)
        result = self.curvature(s, narrowest)
        open_ = np.ones(len(s), dtype=bool)
        for window in sorted(windows, reverse=True):
            if window == narrowest or not open_.any():
                break
            kappa, deviation = self._circle_fit(s[open_], window)
            fits = deviation <= tolerance
            rows = np.flatnonzero(open_)[fits]
            result[rows] = kappa[fits]
            open_[rows] = False
        return result

    def _circle_fit(self, s: np.ndarray, window: float, samples: int = 9
                    ) -> tuple[np.ndarray, np.ndarray]:
        """``(N,)`` curvature (1/m) of the circle through the path at ``s`` and ``s +- window/2``
        and ``(N,)`` the largest distance (m) of the path in between from that circle."""
        def xy(shift: np.ndarray | float) -> np.ndarray:
            at = s[:, None] + np.asarray(shift)
            points = self.to_xy(np.stack([at.ravel(), np.zeros(at.size)], axis=1))[0]
            return points.reshape(len(s), -1, 2)

        offsets = np.linspace(-0.5 * window, 0.5 * window, samples)
        points = xy(offsets)  # (N, samples, 2)
        middle = points[:, samples // 2]
        rel = points - middle[:, None]  # local coordinates: no loss of precision far out
        a, c = rel[:, 0], rel[:, -1]
        d = 2.0 * (a[:, 0] * c[:, 1] - a[:, 1] * c[:, 0])
        a2, c2 = (a**2).sum(-1), (c**2).sum(-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            centre = np.stack([(a2 * c[:, 1] - c2 * a[:, 1]) / d,
                               (c2 * a[:, 0] - a2 * c[:, 0]) / d], axis=1)
        radius = np.hypot(*centre.T)
        straight = ~np.isfinite(radius) | (radius > 1e4)
        centre[straight], radius[straight] = 0.0, 1.0  # measured from the chord below
        to_centre = np.hypot(*(rel - centre[:, None]).transpose(2, 0, 1))
        deviation = np.abs(to_centre - radius[:, None]).max(axis=1)
        chord = c - a
        length = np.maximum(np.hypot(*chord.T), 1e-9)
        across = np.abs(chord[:, None, 0] * (rel[..., 1] - a[:, None, 1])
                        - chord[:, None, 1] * (rel[..., 0] - a[:, None, 0])) / length[:, None]
        deviation = np.where(straight, across.max(axis=1), deviation)
        return np.where(straight, 0.0, 1.0 / radius), deviation

    def curvature(self, s: np.ndarray, window: float) -> np.ndarray:
        """``(N,)`` 1/m at arc lengths ``s`` ``(N,)`` m: the circle through the path points at
        ``s - window/2``, ``s`` and ``s + window/2`` (smooths the polyline's vertices over
        ``window`` m, about a car's length; 0 on straight parts and beyond the ends)."""
        s = np.asarray(s, dtype=float)
        a, b, c = (self.to_xy(np.stack([s + shift, np.zeros_like(s)], axis=1))[0]
                   for shift in (-0.5 * window, 0.0, 0.5 * window))
        ab, bc, ca = b - a, c - b, a - c
        cross = ab[:, 0] * bc[:, 1] - ab[:, 1] * bc[:, 0]
        sides = np.linalg.norm(ab, axis=1) * np.linalg.norm(bc, axis=1) * np.linalg.norm(ca, axis=1)
        return 2.0 * np.abs(cross) / np.maximum(sides, 1e-9)
