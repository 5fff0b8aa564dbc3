import numpy as np
import pytest

from sim.metrics.boxes import (
    box_corners,
    boxes_overlap,
    first_overlap_time,
    projected_time_to_collision,
)


def _box(x, y, yaw=0.0, length=5.0, width=2.0):
    return box_corners(np.array([x, y]), np.array(yaw), np.array(length), np.array(width))


def test_corners_of_an_axis_aligned_box() -> None:
    corners = _box(10.0, 0.0)
    assert corners.tolist() == [[12.5, 1.0], [7.5, 1.0], [7.5, -1.0], [12.5, -1.0]]


def test_corners_rotate_with_yaw() -> None:
    corners = _box(0.0, 0.0, yaw=np.pi / 2)
    np.testing.assert_allclose(corners[0], [-1.0, 2.5], atol=1e-12)


def test_sideswipe_across_adjacent_lanes_overlaps() -> None:
    assert boxes_overlap(_box(0.0, 0.0), _box(2.0, 1.9))


def test_boxes_a_tenth_of_a_metre_apart_do_not_overlap() -> None:
    assert not boxes_overlap(_box(0.0, 0.0), _box(0.0, 2.1))
    assert not boxes_overlap(_box(0.0, 0.0), _box(5.1, 0.0))


def test_rotated_boxes_use_their_true_footprint() -> None:
    # A 45-degree box whose bounding square would overlap but whose footprint does not.
    other = _box(3.9, 3.9, yaw=np.pi / 4, length=4.0, width=1.0)
    assert not boxes_overlap(_box(0.0, 0.0, length=4.0, width=4.0), other)
    assert boxes_overlap(_box(0.0, 0.0, length=4.0, width=4.0), _box(3.0, 3.0, np.pi / 4, 4.0, 1.0))


def test_overlap_broadcasts_over_batches() -> None:
    others = np.stack([_box(1.0, 0.0), _box(20.0, 0.0), _box(0.0, 1.5)])
    assert boxes_overlap(_box(0.0, 0.0)[None], others).tolist() == [True, False, True]


def test_ttc_to_a_stopped_car_ahead() -> None:
    # 10 m centre gap, 5 m cars: 5 m bumper gap at 10 m/s -> 0.5 s (first overlap after it).
    ego = (np.array([0.0, 0.0]), 0.0, 10.0, 5.0, 2.0)
    others = (np.array([[10.0, 0.0]]), np.zeros(1), np.zeros(1), np.full(1, 5.0), np.full(1, 2.0))
    assert projected_time_to_collision(ego, others)[0] == pytest.approx(0.6)


def test_ttc_is_infinite_without_a_conflict() -> None:
    ego = (np.array([0.0, 0.0]), 0.0, 10.0, 5.0, 2.0)
    others = (np.array([[10.0, 3.2]]), np.zeros(1), np.zeros(1), np.full(1, 5.0), np.full(1, 2.0))
    assert projected_time_to_collision(ego, others)[0] == np.inf


def test_prefiltered_ttc_matches_checking_every_pair() -> None:
    rng = np.random.default_rng(3)
    ego = (np.array([0.0, 0.0]), 0.3, 12.0, 4.5, 1.9)
    m = 300
    others = (rng.uniform(-40, 40, (m, 2)), rng.uniform(-np.pi, np.pi, m), rng.uniform(0, 20, m),
              rng.uniform(3, 12, m), rng.uniform(1.5, 2.6, m))
    times = np.arange(31) * 0.1
    expected = np.full(m, np.inf)
    for k in range(m):
        for t in times:
            ego_box = box_corners(ego[0] + t * ego[2] * np.array([np.cos(ego[1]), np.sin(ego[1])]),
                                  np.array(ego[1]), np.array(ego[3]), np.array(ego[4]))
            xy = others[0][k] + t * others[2][k] * np.array([np.cos(others[1][k]),
                                                             np.sin(others[1][k])])
            if boxes_overlap(ego_box, box_corners(xy, others[1][k], others[3][k], others[4][k])):
                expected[k] = t
                break
    got = projected_time_to_collision(ego, others)
    assert np.isfinite(expected).sum() > 10  # the sample has real conflicts
    np.testing.assert_array_equal(got, expected)


def test_first_overlap_time_of_turning_boxes_matches_checking_every_pair() -> None:
    """Poses that turn along the times (as lane-following motion gives): the close-pair
    prefilter finds the same first overlap as testing every time and pair."""
    rng = np.random.default_rng(7)
    times = np.arange(31) * 0.1
    ego_xy = np.stack([10.0 * times, 0.5 * times**2], axis=1)
    ego_yaw = 0.4 * times
    m = 200
    start = rng.uniform(-30, 40, (m, 2))
    heading = rng.uniform(-np.pi, np.pi, m)[None] + rng.uniform(-0.5, 0.5, m)[None] * times[:, None]
    speed = rng.uniform(0, 15, m)
    xy = start[None] + speed[None, :, None] * times[:, None, None] * np.stack(
        [np.cos(heading), np.sin(heading)], axis=-1)
    length, width = rng.uniform(3, 12, m), rng.uniform(1.5, 2.6, m)
    expected = np.full(m, np.inf)
    for k in range(m):
        for j, t in enumerate(times):
            if boxes_overlap(box_corners(ego_xy[j], ego_yaw[j], 4.5, 1.9),
                             box_corners(xy[j, k], heading[j, k], length[k], width[k])):
                expected[k] = t
                break
    got = first_overlap_time((ego_xy, ego_yaw, 4.5, 1.9), (xy, heading, length, width), times)
    assert np.isfinite(expected).sum() > 10  # the sample has real conflicts
    np.testing.assert_array_equal(got, expected)
