"""Training: the loss goes down, runs are deterministic, the CLI writes checkpoint + card."""

import importlib.util
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch

import predictors
from predictors.data import load_windows
from predictors.evaluate import batches
from predictors.stats import KinematicStats
from predictors.train import augment, build_model, fit, main

EXCERPT_DIR = Path(__file__).parent / "data"
LEARNED = ["lstm"] + [
    name for name in ("grip", "trajectron")
    if importlib.util.find_spec(f"predictors.{name}") is not None
]
TINY = {
    "lstm": {"hidden": 16},
    "grip": {"hidden": 16, "channels": 8},
    "trajectron": {"hidden": 8, "decoder_hidden": 16, "latent": 5},
}


@pytest.fixture(scope="module")
def windows():
    return load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=None)


def _loss(model, windows):
    batch = next(batches(windows, np.arange(len(windows)), len(windows)))
    model.eval()
    with torch.no_grad():
        loss, _ = model.training_loss(batch["history"], batch["mask"], batch["future"],
                                      batch["future_mask"], batch["focal"], epoch=0)
    return float(loss)


@pytest.mark.parametrize("name", LEARNED)
def test_a_few_epochs_reduce_the_loss(name, windows):
    torch.manual_seed(0)
    windows = windows.subset(np.arange(8))
    model = build_model(name, 6, 6, 0.5, TINY[name])
    before = _loss(model, windows)
    model, log = fit(model, windows, windows, epochs=3, seed=0, batch_size=4, lr=3e-3)
    assert len(log) == 3 and not model.training
    assert _loss(model, windows) < before
    assert min(row["val_ADE"] for row in log) == pytest.approx(
        predictors.evaluate.accuracy(model, windows)["ADE"], rel=1e-5
    )  # the best epoch's weights are kept


def test_same_seed_same_weights(windows):
    states = []
    for seed in (5, 5, 6):
        torch.manual_seed(seed)
        model = build_model("lstm", 6, 6, 0.5, {"hidden": 8})
        fit(model, windows, windows, epochs=1, seed=seed, batch_size=4)
        states.append(model.state_dict())
    assert all(torch.equal(states[0][k], states[1][k]) for k in states[0])
    assert not all(torch.equal(states[0][k], states[2][k]) for k in states[0])


def test_augment_rotates_and_shifts_rigidly(windows):
    batch = next(batches(windows, np.arange(3), 3))
    history, future = augment(batch, torch.Generator().manual_seed(0))
    mask, fmask = batch["mask"], batch["future_mask"]
    assert (history[~mask] == 0).all() and (future[~fmask] == 0).all()
    full = mask.all(-1) & fmask.all(-1)
    before = torch.cat((batch["history"], batch["future"]), 2)[full]
    after = torch.cat((history, future), 2)[full]
    torch.testing.assert_close(
        torch.linalg.norm(after.diff(dim=1), dim=-1), torch.linalg.norm(before.diff(dim=1), dim=-1),
        atol=1e-3, rtol=1e-4,
    )
    assert not torch.allclose(after, before)


def test_unknown_model_and_bad_hparams():
    with pytest.raises(ValueError, match="unknown model 'gru'"):
        build_model("gru", 6, 6, 0.5, {})
    with pytest.raises(ValueError, match="width"):
        build_model("lstm", 6, 6, 0.5, {"width": 3})


def test_cli_writes_checkpoint_and_card(tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    for i in range(5):  # five copies: the split rule gives 3 train, 1 val, 1 test files
        shutil.copy(EXCERPT_DIR / "result_9055_4_frame.txt", data / f"copy_{i}.txt")
    main(["--model", "lstm", "--data", "apolloscape", "--data-dir", str(data), "--epochs", "2",
          "--out", str(tmp_path / "out"), "--hparams", '{"hidden": 8}', "--seed", "1",
          "--windows-per-epoch", "5", "--val-windows", "3"])
    card = json.loads((tmp_path / "out" / "lstm-apolloscape.json").read_text())
    assert card["split"]["test"] == ["copy_4.txt"] and card["split"]["val"] == ["copy_3.txt"]
    assert card["epochs"] == 2 and card["seed"] == 1 and card["parameters"] > 0
    assert card["windows_per_epoch"] == 5 and card["val_windows"] == 3
    assert card["test"]["cases"] == card["cv_test"]["cases"] > 0
    assert card["test"]["ADE"] > 0 and card["training_seconds"] >= 0
    # the training split's kinematics: the closed-loop attack's bands for this checkpoint
    stats = KinematicStats.from_json(card["kinematic_stats"])
    assert stats.count["speed"] > 0 and stats.std["speed"] > 0
    model = predictors.load(str(tmp_path / "out" / "lstm-apolloscape.pt"))
    assert model.config()["hidden"] == 8
    with pytest.raises(SystemExit):
        main(["--model", "lstm", "--data", "apolloscape", "--hparams", "[1]"])
    with pytest.raises(SystemExit):
        main(["--model", "lstm", "--data", "apolloscape", "--windows-per-epoch", "0"])
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "lstm", "--data", "apolloscape", "--data-dir", str(tmp_path / "nowhere")])
    assert exit_info.value.code == 2
    for bad in ('{"width": 3}', '{"hidden": -1}'):  # unknown / out-of-range hyper-parameter
        with pytest.raises(SystemExit) as exit_info:
            main(["--model", "lstm", "--data", "apolloscape", "--data-dir", str(data),
                  "--hparams", bad])
        assert exit_info.value.code == 2


def test_cli_malformed_track_file_is_an_error_line_naming_file_and_line(tmp_path, capsys):
    data = tmp_path / "data"
    data.mkdir()
    for i in range(5):
        shutil.copy(EXCERPT_DIR / "result_9055_4_frame.txt", data / f"copy_{i}.txt")
    bad = data / "copy_0.txt"
    lines = bad.read_text().splitlines()
    lines[9] = lines[9].replace(lines[9].split()[3], "12,5", 1)  # x is not a number on line 10
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "lstm", "--data", "apolloscape", "--data-dir", str(data),
              "--out", str(tmp_path / "out"), "--epochs", "1"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: --data apolloscape: {bad}:10: field x is not a number")
    assert err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "out").exists()  # stopped before any training


def _five_copies(tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    for i in range(5):
        shutil.copy(EXCERPT_DIR / "result_9055_4_frame.txt", data / f"copy_{i}.txt")
    return data


def test_a_run_that_never_gets_a_finite_validation_score_saves_nothing(tmp_path, capsys):
    """With an infinite step every epoch was NaN; the untrained weights were saved as
    "best epoch 0" with exit 0."""
    data = _five_copies(tmp_path)
    args = ["--model", "lstm", "--data", "apolloscape", "--data-dir", str(data), "--epochs", "1",
            "--hparams", '{"hidden": 8}', "--out", str(tmp_path / "out")]
    with pytest.raises(SystemExit) as exit_info:
        main([*args, "--lr", "1e30"])
    assert exit_info.value.code == 1
    assert "validation ADE was not finite" in capsys.readouterr().err
    assert not (tmp_path / "out" / "lstm-apolloscape.pt").exists()


@pytest.mark.parametrize(("option", "value", "message"), [
    ("--seed", "-1", "--seed must be in [0, 2^32)"),
    ("--lr", "nan", "--lr must be a finite number > 0"),
    ("--lr", "-1", "--lr must be a finite number > 0"),
])
def test_bad_options_stop_before_the_data_is_read(tmp_path, capsys, option, value, message):
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "lstm", "--data", "apolloscape", "--data-dir", str(tmp_path / "nowhere"),
              option, value])
    assert exit_info.value.code == 2 and message in capsys.readouterr().err


def test_an_existing_checkpoint_is_replaced_only_with_force(tmp_path, capsys):
    data = _five_copies(tmp_path)
    out = tmp_path / "out"
    args = ["--model", "lstm", "--data", "apolloscape", "--data-dir", str(data), "--epochs", "1",
            "--hparams", '{"hidden": 8}', "--out", str(out), "--windows-per-epoch", "100000"]
    main(args)
    card = json.loads((out / "lstm-apolloscape.json").read_text())
    assert card["windows_per_epoch"] == card["train_windows"]  # not the 100000 asked for
    assert card["data_folder"] == data.name  # outside the repository: its name only
    with pytest.raises(SystemExit) as exit_info:
        main(args)
    assert exit_info.value.code == 2 and "pass --force" in capsys.readouterr().err
    (out / "lstm-apolloscape.pt").write_bytes(b"stale")
    main([*args, "--force"])
    assert predictors.load(str(out / "lstm-apolloscape.pt")).config()["hidden"] == 8  # replaced
    (tmp_path / "a_file").write_text("")
    with pytest.raises(SystemExit) as exit_info:
        main([*args[:-4], "--out", str(tmp_path / "a_file")])
    assert exit_info.value.code == 2 and "is a file, not a folder" in capsys.readouterr().err
