"""Checkpoint round trip, predictors.load of names and paths, shipped checkpoints."""

import json

import pytest
import torch

import predictors
from predictors.baselines import ConstantVelocity, LSTMPredictor
from predictors.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from predictors.registry import shipped

REQUIRED = {
    "grip-apolloscape": (6, 6), "trajectron-apolloscape": (6, 6), "grip-sumo-6-6": (6, 6),
    "trajectron-sumo-6-6": (6, 6), "grip-sumo-4-12": (4, 12), "trajectron-sumo-4-12": (4, 12),
    "lstm-apolloscape": (6, 6),
}


def _model():
    torch.manual_seed(3)
    model = LSTMPredictor(P=4, F=12, hidden=8)
    with torch.no_grad():
        for p in model.parameters():
            p.add_(0.05 * torch.randn_like(p))
    return model


def _inputs():
    history = torch.randn(2, 3, 4, 2, generator=torch.Generator().manual_seed(0)).cumsum(2)
    return history, torch.ones(2, 3, 4, dtype=torch.bool)


def test_round_trip_gives_identical_outputs(tmp_path):
    model = _model().eval()
    path = tmp_path / "lstm-x.pt"
    save_checkpoint(model, path, {"data": "x", "epochs": 1})
    assert json.loads((tmp_path / "lstm-x.json").read_text()) == {"data": "x", "epochs": 1}
    for again in (load_checkpoint(path), predictors.load(str(path)), predictors.load(path)):
        assert not again.training and isinstance(again, LSTMPredictor)
        assert (again.P, again.F, again.dt) == (4, 12, 0.5)
        assert torch.equal(again.predict(*_inputs()), model.predict(*_inputs()))


def test_the_same_model_gives_the_same_bytes_whatever_the_file_is_called(tmp_path):
    """The archive's entries were named after the temporary file (with the process id): two
    trainings of one seed gave equal weights but files that differed at byte 49."""
    model = _model().eval()
    save_checkpoint(model, tmp_path / "first.pt", {})
    (tmp_path / "other").mkdir()
    save_checkpoint(model, tmp_path / "other" / "second.pt", {})
    assert (tmp_path / "first.pt").read_bytes() == (tmp_path / "other" / "second.pt").read_bytes()


def test_bad_checkpoints_name_the_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.pt"):
        predictors.load(str(tmp_path / "nope.pt"))
    model = _model()
    foreign = tmp_path / "foreign.pt"
    torch.save({"class": "os:system", "config": {}, "state_dict": {}}, foreign)
    with pytest.raises(CheckpointError, match="not a predictors"):
        load_checkpoint(foreign)
    wrong = tmp_path / "wrong.pt"
    torch.save({"class": "predictors.baselines:LSTMPredictor", "config": {"hidden": 4},
                "state_dict": model.state_dict()}, wrong)
    with pytest.raises(CheckpointError, match="do not fit LSTMPredictor"):
        load_checkpoint(wrong)


def test_a_file_that_is_no_checkpoint_is_one_short_line_naming_it(tmp_path):
    junk = tmp_path / "junk.pt"
    junk.write_bytes(bytes(range(256)) * 4)  # random bytes
    text = tmp_path / "notes.txt"
    text.write_text("these are\nnot weights\n")
    empty = tmp_path / "empty.pt"
    empty.write_bytes(b"")
    truncated = tmp_path / "truncated.pt"
    save_checkpoint(_model(), truncated, {})
    truncated.write_bytes(truncated.read_bytes()[:300])  # a zip archive cut short
    for path, reason in ((junk, "UnpicklingError: Unsupported operand"), (text, "Error: "),
                         (empty, "EOFError"), (truncated, "RuntimeError: ")):
        with pytest.raises(CheckpointError) as info:
            predictors.load(path)
        message = str(info.value)
        assert message.startswith(f"{path}: not a predictor checkpoint (torch.load failed: ")
        assert reason in message and message.endswith(")")
        assert "\n" not in message and "weights_only" not in message
        assert len(message) - len(str(path)) < 150  # torch's advice is left out


def test_constant_velocity_names_and_unknown_name():
    assert isinstance(predictors.load("cv"), ConstantVelocity)
    cv = predictors.load("cv-4-12")
    assert (cv.P, cv.F, cv.dt) == (4, 12, 0.5)
    with pytest.raises(ValueError, match="unknown predictor 'gripp'.*cv-<P>-<F>"):
        predictors.load("gripp")


def test_every_required_checkpoint_is_shipped_and_loads():
    names = set(shipped())
    assert set(REQUIRED) <= names, f"missing {set(REQUIRED) - names}"
    history = torch.randn(1, 2, 6, 2).cumsum(2) + 50.0
    for name in sorted(names):
        model = predictors.load(name)
        card = json.loads((predictors.registry.CHECKPOINT_DIR / f"{name}.json").read_text())
        assert not model.training and (card["P"], card["F"]) == (model.P, model.F)
        if name in REQUIRED:
            assert REQUIRED[name] == (model.P, model.F)
        out = model.predict(history[:, :, -model.P :], torch.ones(1, 2, model.P, dtype=torch.bool))
        assert out.shape == (1, 2, model.F, 2) and torch.isfinite(out).all()
