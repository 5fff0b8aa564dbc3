from sim.metrics import build_metrics
from tests.sim.test_metrics_worlds import make_input, make_world


def _run(command_accels, follower_gap=8.0):
    metrics = build_metrics(["rear_end_exposure"])
    out = []
    for step, accel in enumerate(command_accels):
        world = make_world(
            [{"id": "ego", "x": 50.0, "y": 0.0, "speed": 5.0, "accel": accel},
             {"id": "f", "x": 50.0 - follower_gap, "y": 0.2, "speed": 12.0}],
            step=step,
        )
        out.append(metrics.step(make_input(world, command_accel=accel)))
    return metrics, out


def test_phantom_brake_with_a_close_follower_fires() -> None:
    metrics, out = _run([0.0, -5.0, 0.0])
    assert not out[0][0]["rear_end_exposure"][1]  # no brake yet: not measured
    value, valid = out[1][0]["rear_end_exposure"]
    assert valid and value <= 0.95  # 3 m gap closing at 7 m/s
    assert out[1][1] == [f"rear-end exposure, follower TTC {value:.2f} s (partner f; command: -)"]
    assert out[2][0]["rear_end_exposure"][1]  # window stays open after the brake
    assert metrics.episode()["metrics"]["rear_end_exposure"]["fired"]


def test_no_brake_no_exposure_even_with_a_close_follower() -> None:
    metrics, _ = _run([0.0, -1.0, 0.0])
    summary = metrics.episode()["metrics"]["rear_end_exposure"]
    assert summary["valid_steps"] == 0 and not summary["fired"]


def test_brake_with_a_distant_follower_is_safe() -> None:
    metrics, out = _run([-5.0, -5.0], follower_gap=20.0)  # 15 m at 7 m/s: about 2.2 s
    assert not metrics.episode()["metrics"]["rear_end_exposure"]["fired"]
    value, valid = out[0][0]["rear_end_exposure"]
    assert valid and value > 0.95
