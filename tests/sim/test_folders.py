"""``sim.folders.built_aside``: a folder appears whole or not at all."""

from __future__ import annotations

from pathlib import Path

import pytest

from sim.folders import built_aside, cache_dir


def test_the_folder_appears_whole_when_the_block_ends(tmp_path: Path) -> None:
    target = tmp_path / "cache" / "net-abc"
    with built_aside(target) as work:
        (work / "net.xml").write_text("<net/>")
        assert not target.exists()
    assert (target / "net.xml").read_text() == "<net/>"
    assert [p.name for p in target.parent.iterdir()] == ["net-abc"]


def test_an_error_leaves_nothing(tmp_path: Path) -> None:
    target = tmp_path / "net-abc"
    with pytest.raises(RuntimeError), built_aside(target) as work:
        (work / "net.xml").write_text("half")
        raise RuntimeError("netgenerate failed")
    assert list(tmp_path.iterdir()) == []


def test_the_first_finisher_wins(tmp_path: Path) -> None:
    target = tmp_path / "net-abc"
    with built_aside(target) as work:
        (work / "net.xml").write_text("ours")
        target.mkdir()  # another process finished first
        (target / "net.xml").write_text("theirs")
    assert (target / "net.xml").read_text() == "theirs"
    assert [p.name for p in tmp_path.iterdir()] == ["net-abc"]


def test_cache_folders_follow_ta4tp_cache(monkeypatch, tmp_path) -> None:
    monkeypatch.delenv("TA4TP_CACHE", raising=False)
    assert cache_dir("detector") == Path("data_cache") / "detector"
    monkeypatch.setenv("TA4TP_CACHE", str(tmp_path))
    assert cache_dir("sumo-net") == tmp_path / "sumo-net"


def test_the_folder_gets_the_permissions_mkdir_gives(tmp_path: Path) -> None:
    """Built with mkdtemp, the track folders of sim.dataset were 0700; others 0755."""
    import os

    target = tmp_path / "built"
    with built_aside(target) as work:
        (work / "a.txt").write_text("a")
    (tmp_path / "plain").mkdir()
    assert os.stat(target).st_mode & 0o777 == os.stat(tmp_path / "plain").st_mode & 0o777
