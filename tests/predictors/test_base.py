"""The shared checks of the Predictor interface."""

import pytest

import predictors
from predictors.base import check_horizon
from predictors.baselines import ConstantVelocity


def test_check_horizon_passes_equal_and_names_both_horizons_otherwise():
    model = ConstantVelocity(P=4, F=12, dt=0.5)
    check_horizon(model, 4, 12)  # equal: no error
    with pytest.raises(ValueError) as info:
        check_horizon(model, 6, 6)
    assert str(info.value) == "model has P=4, F=12 but the data has P=6, F=6"
    for P, F in ((4, 6), (6, 12)):  # either count alone differing is refused
        with pytest.raises(ValueError, match="--data sumo-6-6 has"):
            check_horizon(model, P, F, "--data sumo-6-6")


@pytest.mark.parametrize("name", ["cv-0-6", "cv-1-6", "cv-6-0"])
def test_constant_velocity_needs_two_observed_and_one_predicted_frame(name):
    with pytest.raises(ValueError, match="P must be an integer >= 2|F must be an integer >= 1"):
        predictors.load(name)


def test_horizon_check_includes_the_frame_interval():
    model = predictors.load("cv")
    check_horizon(model, 6, 6, dt=0.5)
    with pytest.raises(ValueError, match="model has frames dt=0.5 s apart but the data has "
                                         "dt=0.1 s"):
        check_horizon(model, 6, 6, dt=0.1)


def test_layout_accepts_numpy_numbers_and_refuses_bools_and_infinities():
    import numpy as np

    from predictors.base import check_layout

    assert check_layout(np.int64(6), 6, np.float32(0.5)) == (6, 6, 0.5)
    for P, F, dt in ((True, 6, 0.5), (6, 6, True), (float("inf"), 6, 0.5), (6, 6, float("nan"))):
        with pytest.raises(ValueError):
            check_layout(P, F, dt)
