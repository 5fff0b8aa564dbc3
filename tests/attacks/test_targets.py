import numpy as np

from attacks.objective import average_displacement
from attacks.targets import cut_in, heading, lateral_ramp_for_mean, lateral_shift, speed_scale, turn


def _straight(B=2, P=6, F=6, v=10.0):
    t = np.arange(P + F) * 0.5
    track = np.stack([v * t, np.zeros_like(t)], -1)
    return np.repeat(track[None, :P], B, 0), np.repeat(track[None, P:], B, 0)


def test_heading_is_unit_and_falls_back_for_standing_agents():
    history, _ = _straight()
    history[1] = 3.0  # standing
    assert np.allclose(heading(history), [[1.0, 0.0], [1.0, 0.0]])


def test_a_vehicle_stopping_at_the_last_frame_keeps_its_direction_of_travel():
    """A 7 mm last step (tracking noise) pointed 118 degrees off the path."""
    history = np.stack([np.linspace(0.0, 10.0, 6), np.zeros(6)], axis=1)[None].repeat(2, 0)
    history[:, -1] = history[:, -2] + 0.007 * np.array([np.cos(2.06), np.sin(2.06)])
    assert np.allclose(heading(history[:1]), [[1.0, 0.0]], atol=1e-3)
    history[1, -1] = history[1, -2] + [0.0, 0.6]  # a real last step: it is the heading
    assert np.allclose(heading(history[1:]), [[0.0, 1.0]])


def test_lateral_ramp_gives_exact_mean_distance():
    history, future = _straight(F=6)
    offsets = lateral_ramp_for_mean(6, 2.363)
    target = lateral_shift(future, history, offsets)
    assert np.allclose(average_displacement(future, target), 2.363)
    assert np.all(target[..., 1] > 0)  # left of +x is +y
    right = lateral_shift(future, history, -offsets)
    assert np.all(right[..., 1] < 0)


def test_turn_rotates_about_the_last_state():
    history, future = _straight()
    target = turn(future, history, np.pi / 2)
    pivot = history[:, -1:]
    assert np.allclose(np.linalg.norm(target - pivot, axis=-1), np.linalg.norm(future - pivot,
                                                                               axis=-1))
    assert np.allclose(target[..., 0], pivot[..., 0])


def test_speed_scale_changes_progress_along_the_path():
    history, future = _straight()
    fast = speed_scale(future, history, 1.5)
    progress = fast[..., 0] - history[:, -1:, 0]
    assert np.allclose(progress, 1.5 * (future[..., 0] - history[:, -1:, 0]))


def test_cut_in_ends_on_the_lane():
    history, future = _straight()
    lane = np.array([[0.0, 3.5], [100.0, 3.5]])
    target = cut_in(future, history, lane, steps=4)
    assert np.allclose(target[:, 3:, 1], 3.5)
    assert np.all(np.diff(target[..., 1], axis=1) >= 0)
    assert np.allclose(target[..., 0], future[..., 0])
