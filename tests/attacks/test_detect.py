import numpy as np
import pytest
import torch

from attacks.detect import (
    Detector,
    FallbackOnDetection,
    auc,
    kinematic_score,
    roc_curve,
    spread_score,
    tpr_at_fpr,
)
from predictors.baselines import ConstantVelocity
from tests.attacks.helpers import LinearPredictor, scene_problem

P, F = 6, 6


@pytest.fixture(scope="module")
def problem():
    return scene_problem(np.random.default_rng(3), 8, 3, P, F)


def test_roc_and_auc_of_a_hand_computable_case():
    fpr, tpr = roc_curve(np.array([0.1, 0.4]), np.array([0.35, 0.8]))
    np.testing.assert_allclose(fpr, [0.0, 0.0, 0.5, 0.5, 1.0])
    np.testing.assert_allclose(tpr, [0.0, 0.5, 0.5, 1.0, 1.0])
    assert auc(np.array([0.1, 0.4]), np.array([0.35, 0.8])) == pytest.approx(0.75)


def test_auc_counts_ties_half_and_separation_fully():
    assert auc(np.array([1.0, 1.0]), np.array([1.0])) == pytest.approx(0.5)
    assert auc(np.array([0.0, 1.0]), np.array([2.0, 3.0])) == pytest.approx(1.0)
    assert auc(np.array([2.0, 3.0]), np.array([0.0, 1.0])) == pytest.approx(0.0)


def test_tpr_at_fpr_uses_the_threshold_that_flags_at_most_that_share_of_negatives():
    negatives = np.arange(100.0)
    positives = np.array([94.0, 94.5, 100.0])
    assert tpr_at_fpr(negatives, positives, 0.05) == pytest.approx(2 / 3)  # flags > 94
    assert tpr_at_fpr(negatives, positives, 0.01) == pytest.approx(1 / 3)  # flags > 98


def test_kinematic_score_of_a_hand_computable_track():
    track = torch.tensor([[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [4.0, 0.0]]])
    # v = 1, 1, 2 m/s; a = 0, 1 m/s^2: variance 0.25 over mean squared speed 2
    assert float(kinematic_score(track, 1.0)) == pytest.approx(0.125)
    straight = torch.tensor([[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]]])
    assert float(kinematic_score(straight, 1.0)) == pytest.approx(0.0)


def test_kinematic_score_ignores_frames_the_history_only_pads():
    """The loop pads an agent seen late by repeating its first position: standing, then
    10 m/s is no acceleration. Unmasked it scores 1.25 1/s^2, 57x a 5 % threshold."""
    track = torch.zeros(2, 6, 2, dtype=torch.float64)
    track[:, :, 0] = torch.tensor([10.0, 10.0, 10.0, 15.0, 20.0, 25.0])
    seen = torch.tensor([[False, False, True, True, True, True], [True] * 6])
    scores = kinematic_score(track, 0.5, seen=seen)
    assert scores[0] == 0.0 and scores[1] > 1.0
    assert torch.equal(kinematic_score(track, 0.5), kinematic_score(track, 0.5, seen=seen[[1, 1]]))
    few = torch.tensor([[False, False, False, False, True, True]] * 2)
    assert torch.equal(kinematic_score(track, 0.5, seen=few), torch.zeros(2, dtype=torch.float64))


def test_spread_scores_are_deterministic_for_a_seed(model, problem):
    args = (model, problem.history, problem.mask, problem.agent)
    first, again = spread_score(*args, seed=4), spread_score(*args, seed=4)
    torch.testing.assert_close(first, again, rtol=0, atol=0)
    assert not torch.allclose(first, spread_score(*args, seed=5))


def test_spread_score_is_a_gain_independent_of_the_noise_radius_for_a_linear_model(
        problem):
    model = LinearPredictor(P, F).double().eval()
    args = (model, problem.history.double(), problem.mask, problem.agent)
    small = spread_score(*args, fraction=0.02, seed=1)
    large = spread_score(*args, fraction=0.2, seed=1)
    torch.testing.assert_close(small, large, rtol=1e-6, atol=0)
    assert bool((small > 0).all())


def test_calibrated_threshold_flags_the_stated_share_of_clean_scores():
    scores = np.arange(200.0)
    detector = Detector("kinematic").calibrated(scores, 0.05)
    assert (scores > detector.threshold).mean() == pytest.approx(0.05, abs=0.005)
    assert detector.fpr == 0.05


def test_detector_settings_are_checked():
    with pytest.raises(ValueError, match="score"):
        Detector("nonsense")
    with pytest.raises(ValueError, match="fpr"):
        Detector("spread", fpr=0.0)


def test_fallback_uses_the_conservative_predictor_only_for_flagged_agents(model, problem):
    cv = ConstantVelocity(P, F, 0.5)
    args = (problem.history, problem.mask, problem.agent)
    scores = Detector("kinematic").scores(model, *args)
    threshold = float(scores.median())
    fallback = FallbackOnDetection(model, cv, Detector("kinematic", threshold))
    flagged = scores > threshold
    out = fallback.predict_agent(*args)
    torch.testing.assert_close(out[flagged], cv.predict_agent(*args)[flagged])
    torch.testing.assert_close(out[~flagged], model.predict_agent(*args)[~flagged])
    assert 0 < int(flagged.sum()) < len(flagged)


def test_fallback_predict_agrees_with_predict_agent(model, problem):
    cv = ConstantVelocity(P, F, 0.5)
    scores = Detector("kinematic").scores(model, problem.history, problem.mask, problem.agent)
    fallback = FallbackOnDetection(model, cv, Detector("kinematic", float(scores.median())))
    everyone = fallback.predict(problem.history, problem.mask)
    rows = torch.arange(problem.history.shape[0])
    for a in range(problem.history.shape[1]):
        agent = torch.full_like(problem.agent, a)
        torch.testing.assert_close(
            everyone[rows, a], fallback.predict_agent(problem.history, problem.mask, agent))
    assert fallback.P == P and fallback.F == F and fallback.dt == model.dt


def test_fallback_predict_keeps_the_flags_it_used(model, problem):
    cv = ConstantVelocity(P, F, 0.5)
    scores = Detector("kinematic").scores(model, problem.history, problem.mask, problem.agent)
    fallback = FallbackOnDetection(model, cv, Detector("kinematic", float(scores.median())))
    assert fallback.flags is None
    everyone = fallback.predict(problem.history, problem.mask)
    B, A = problem.mask.shape[:2]
    assert fallback.flags.shape == (B, A) and fallback.flags.dtype == torch.bool
    assert 0 < int(fallback.flags.sum()) < B * A
    rows = torch.arange(B)
    for a in range(A):
        agent = torch.full_like(problem.agent, a)
        flagged = fallback.flags[:, a]
        torch.testing.assert_close(everyone[rows, a][flagged],
                                   cv.predict_agent(problem.history, problem.mask, agent)[flagged])


def test_fallback_of_another_layout_is_refused(model):
    with pytest.raises(ValueError, match="layout"):
        FallbackOnDetection(model, ConstantVelocity(P, F + 1, 0.5), Detector("kinematic"))


def test_cli_refuses_an_unknown_model_with_status_2(tmp_path, capsys):
    from attacks.detection_study import main

    with pytest.raises(SystemExit) as exit_:
        main(["--model", "no-such-model", "--data", "sumo-6-6", "--out", str(tmp_path)])
    assert exit_.value.code == 2
    assert "error: --model no-such-model" in capsys.readouterr().err


def test_cli_refuses_an_out_folder_that_is_a_file_with_status_2(tmp_path, capsys):
    from attacks.detection_study import main

    blocker = tmp_path / "taken"
    blocker.write_text("a file")
    with pytest.raises(SystemExit) as exit_:
        main(["--model", "grip", "--data", "sumo-6-6", "--out", str(blocker / "sub")])
    assert exit_.value.code == 2
    assert f"error: --out {blocker / 'sub'}: cannot make the folder" in capsys.readouterr().err


def test_cli_names_the_data_when_a_split_has_no_case_to_draw(tmp_path, capsys, monkeypatch):
    import attacks.detection_study as study

    def no_cases(*args, **kwargs):
        raise ValueError("no focal vehicle (that is allowed) to draw from")

    monkeypatch.setattr(study, "make_setup", no_cases)
    with pytest.raises(SystemExit) as exit_:
        study.main(["--model", "grip", "--data", "sumo-6-6", "--out", str(tmp_path)])
    assert exit_.value.code == 2
    assert "error: --data sumo-6-6: no focal vehicle" in capsys.readouterr().err


@pytest.mark.slow
def test_cli_writes_roc_curves_and_the_table(tmp_path):
    from attacks.detection_study import main

    out = main(["--model", "grip", "--data", "sumo-6-6", "--cases", "4", "--out",
                str(tmp_path / "run")])
    assert {p.name for p in out.iterdir()} >= {
        "roc_spread.png", "roc_kinematic.png", "detection.md", "detection.csv", "run.json"}
    assert "| grip | sumo-6-6 | kinematic | 4 |" in (out / "detection.md").read_text()
    assert str(tmp_path) not in (out / "run.json").read_text()  # no absolute path
