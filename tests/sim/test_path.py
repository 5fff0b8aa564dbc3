"""Curvilinear path frame: (s, d) round trips, side of the lateral offset, extrapolation."""

from __future__ import annotations

import numpy as np
import pytest

from sim.path import PathFrame, clean_polyline

L_SHAPE = PathFrame(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]))


def test_round_trip_and_left_is_positive() -> None:
    sd = np.array([[2.0, 1.0], [5.0, -0.5], [14.0, 1.0], [18.0, -2.0]])
    xy, heading = L_SHAPE.to_xy(sd)
    np.testing.assert_allclose(xy, [[2, 1], [5, -0.5], [9, 4], [12, 8]], atol=1e-12)
    np.testing.assert_allclose(heading, [0, 0, np.pi / 2, np.pi / 2])
    np.testing.assert_allclose(L_SHAPE.to_frame(xy), sd, atol=1e-12)


def test_points_beyond_the_ends_are_extrapolated() -> None:
    np.testing.assert_allclose(L_SHAPE.to_frame(np.array([[-3.0, 1.0], [10.0, 15.0]])),
                               [[-3.0, 1.0], [25.0, 0.0]], atol=1e-12)
    assert L_SHAPE.length == pytest.approx(20.0)


def test_duplicate_points_are_dropped_and_degenerate_paths_rejected() -> None:
    path = PathFrame(np.array([[0.0, 0.0], [0.0, 0.0], [5.0, 0.0]]))
    assert len(path.points) == 2
    with pytest.raises(ValueError, match="two distinct points"):
        PathFrame(np.array([[1.0, 1.0], [1.0, 1.0]]))


def test_a_section_keeps_the_arc_length_of_the_whole_path() -> None:
    angle = np.linspace(0.0, np.pi, 200)
    path = PathFrame(np.stack([50.0 * np.cos(angle), 50.0 * np.sin(angle)], axis=1))
    part = path.section(40.0, 90.0)
    assert part.s0[0] <= 40.0 and part.s0[-1] >= 90.0 and len(part.points) < len(path.points) / 2
    near = path.to_xy(np.array([[45.0, 1.0], [60.0, -2.0], [85.0, 0.5]]))[0]
    np.testing.assert_allclose(part.to_frame(near), path.to_frame(near), atol=1e-9)
    np.testing.assert_allclose(part.curvature(np.array([60.0]), 6.0), [1 / 50.0], rtol=0.02)


def test_curvature_of_a_circle_and_of_a_straight_line() -> None:
    angle = np.linspace(0.0, np.pi / 2, 50)
    arc = PathFrame(np.stack([20.0 * np.cos(angle), 20.0 * np.sin(angle)], axis=1))
    np.testing.assert_allclose(arc.curvature(np.array([5.0, 15.0, 25.0]), 6.0), 0.05, rtol=0.02)
    assert np.all(arc.curvature(np.array([-10.0, 100.0]), 6.0) < 1e-9)  # extrapolated: straight


# Where SUMO joins a lane's end to a junction's internal lane the two ends rarely meet:
# a 0.2 m stub pointing 95 degrees off the road remains (seen in a real research intersection).
JOINED = np.array([[0.0, 0.0], [20.0, 0.0], [20.02, -0.2], [20.3, 0.0], [40.0, 0.0]])


def test_stubs_of_joined_lane_shapes_are_cleaned_away() -> None:
    cleaned = clean_polyline(JOINED)
    np.testing.assert_allclose(cleaned, [[0, 0], [20, 0], [40, 0]])
    np.testing.assert_allclose(clean_polyline(JOINED[:2]), JOINED[:2])  # nothing to clean
    # the last point stays, replacing a too-close predecessor
    np.testing.assert_allclose(clean_polyline(np.array([[0, 0], [5, 0], [5.2, 0.0]])),
                               [[0, 0], [5.2, 0]])


def test_heading_at_follows_the_road_across_a_stub() -> None:
    raw = PathFrame(JOINED)
    s_stub = raw.to_frame(np.array([[20.01, -0.1]]))[0, 0]
    assert abs(raw.tangent[1, 1]) > 0.9  # the raw stub points across the road
    np.testing.assert_allclose(raw.heading_at(np.array([s_stub, 10.0, 30.0])), 0.0, atol=0.06)
    np.testing.assert_allclose(L_SHAPE.heading_at(np.array([5.0, 15.0])), [0.0, np.pi / 2])


def _arc_path(radius: float) -> PathFrame:
    angle = np.linspace(0.0, np.pi / 2, 60)
    arc = np.stack([radius * np.sin(angle), radius * (1.0 - np.cos(angle))], axis=1)
    return PathFrame(np.concatenate([[[-50.0, 0.0]], arc, [[radius, radius + 50.0]]]))


def test_curvature_within_the_lane_keeps_corners_and_drops_kinks() -> None:
    windows, tolerance = (6.0, 10.0, 14.0, 20.0), 0.5
    s = np.arange(0.0, 120.0, 0.5)
    for radius in (5.0, 10.0, 20.0):
        peak = _arc_path(radius).curvature_within(s, windows, tolerance).max()
        assert peak == pytest.approx(1.0 / radius, rel=0.1)
    kinked = PathFrame(np.array([[0.0, 0.0], [30.0, 0.0], [32.0, -0.4], [34.0, 0.0],
                                 [100.0, 0.0]]))
    assert kinked.curvature(s, 6.0).max() > 0.08  # a 3-point circle of 6 m sees a curve
    assert kinked.curvature_within(s, windows, tolerance).max() < 0.01
    far = PathFrame(np.array([[5.6e5, 5.6e6], [5.6e5 + 100.0, 5.6e6]]))  # UTM-like
    assert far.curvature_within(s, windows, tolerance).max() == 0.0


def test_a_path_that_comes_back_past_its_start_projects_onto_its_first_pass() -> None:
    """A lane's straightest continuation around a ring and back out past where it began: a
    car 1.6 m before the start (entering) is there, 0.9 m to the side of the first pass,
    not on the later pass 0.5 m beside it (s 108 m on, driving on from there)."""
    angles = np.linspace(-np.pi / 2, 1.5 * np.pi, 80)
    ring = np.column_stack([17.0 * np.cos(angles), 17.0 + 17.0 * np.sin(angles)])
    stub = np.array([[0.0, -1.0], [0.0, 0.0]])  # north onto the ring's bottom
    out = np.array([[-0.4, -1.0], [-0.4, -3.0], [-8.0, -3.0]])  # round, south past it, west
    frame = PathFrame(np.concatenate([stub, ring[1:], out]))
    car = np.array([[-0.9, -2.6]])
    line = frame.to_xy(np.column_stack([np.linspace(-5, frame.length, 4000), np.zeros(4000)]))
    assert np.argmin(np.hypot(*(line[0] - car).T)) > 3000  # the later pass is the nearer
    s, d = frame.to_frame(car)[0]
    assert s == pytest.approx(-1.6, abs=1e-9) and d == pytest.approx(0.9, abs=1e-9)
    s_later, _ = frame.to_frame(np.array([[-6.0, -3.2]]))[0]  # only the later pass is there
    assert s_later == pytest.approx(frame.length - 2.0, abs=1e-9)
