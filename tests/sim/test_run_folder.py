"""``sim.run_folder``: one writer per run folder, whole folders moved into place."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from sim.run import main
from sim.run_folder import FolderBusyError, RunFolder, WriteFailedError, recording_complete
from tests.sim.conftest import SCENARIOS


def test_publish_replaces_the_folder_whole(tmp_path: Path) -> None:
    final = tmp_path / "x-seed1"
    final.mkdir()
    (final / "old.txt").write_text("earlier run")
    with RunFolder(final) as folder:
        (folder.staging / "new.txt").write_text("this run")
        assert (final / "old.txt").is_file()  # readers see the old run until publish
        folder.publish()
    assert sorted(p.name for p in final.iterdir()) == ["new.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x-seed1"]  # no lock, no staging


def test_leaving_without_publish_keeps_the_old_folder(tmp_path: Path) -> None:
    final = tmp_path / "x-seed1"
    final.mkdir()
    (final / "old.txt").write_text("earlier run")
    with pytest.raises(RuntimeError), RunFolder(final) as folder:
        (folder.staging / "half.txt").write_text("...")
        raise RuntimeError("the run failed")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x-seed1"]
    assert (final / "old.txt").read_text() == "earlier run"


def test_a_second_writer_is_refused_naming_the_first(tmp_path: Path) -> None:
    final = tmp_path / "x-seed1"
    with RunFolder(final):
        with pytest.raises(FolderBusyError, match=f"pid {os.getpid()}"), RunFolder(final):
            pass
        with RunFolder(tmp_path / "x-seed2"):  # another name is free
            pass
    with RunFolder(final):  # released
        pass


def test_leftovers_of_a_killed_writer_are_cleared(tmp_path: Path) -> None:
    final = tmp_path / "x-seed1"
    (tmp_path / ".x-seed1.partial-99999").mkdir()
    (tmp_path / ".x-seed1.partial-99999" / "steps.parquet").write_text("half")
    (tmp_path / ".x-seed1.lock").write_text("99999\n")  # its lock file, no longer held
    with RunFolder(final) as folder:
        folder.publish()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x-seed1"]


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("rec")
    assert main([str(SCENARIOS / "cut_in.yaml"), "--out", str(out), "--duration", "1"]) == 0
    return out / "cut_in-seed1" / "recording.rrd"


@pytest.mark.slow
def test_recording_complete_tells_a_cut_file(recording: Path, tmp_path: Path) -> None:
    assert recording_complete(recording)
    cut = tmp_path / "recording.rrd"
    cut.write_bytes(recording.read_bytes()[: recording.stat().st_size // 2])
    assert not recording_complete(cut)


@pytest.mark.slow
def test_a_cut_recording_is_not_published(recording: Path, tmp_path: Path) -> None:
    final = tmp_path / "x-seed1"
    with RunFolder(final) as folder:
        (folder.staging / "recording.rrd").write_bytes(recording.read_bytes()[:1000])
        with pytest.raises(WriteFailedError, match="truncated"):
            folder.publish()
    assert not final.exists()
    assert list(tmp_path.iterdir()) == []
