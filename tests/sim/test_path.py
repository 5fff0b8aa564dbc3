"""Curvilinear path frame: (s, d) round trips, side of the lateral offset, extrapolation."""

from __future__ import annotations

import numpy as np
import pytest

from sim.path import PathFrame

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
