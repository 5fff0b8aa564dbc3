from pathlib import Path

import numpy as np
import pytest

from predictors.files import write_atomic, write_text_atomic


def test_the_temporary_file_is_beside_the_target_and_keeps_its_suffix(tmp_path: Path) -> None:
    seen: list[Path] = []

    def write(tmp: Path) -> None:
        seen.append(tmp)
        assert not (tmp_path / "cases.npz").exists()  # nothing at the target before the rename
        np.savez(tmp, a=np.arange(3))  # savez would append .npz to any other suffix

    write_atomic(tmp_path / "cases.npz", write)
    assert seen[0].parent == tmp_path and seen[0].suffix == ".npz"
    assert seen[0].name.startswith(".")
    with np.load(tmp_path / "cases.npz") as z:
        assert z["a"].tolist() == [0, 1, 2]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cases.npz"]


def test_the_old_file_is_replaced_whole(tmp_path: Path) -> None:
    path = tmp_path / "card.json"
    path.write_text("a much longer old content than the new one\n")
    write_text_atomic(path, "new\n")
    assert path.read_text() == "new\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["card.json"]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path: Path) -> None:
    path = tmp_path / "steps.parquet"
    path.write_text("old")

    def half_write(tmp: Path) -> None:
        tmp.write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        write_atomic(path, half_write)
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["steps.parquet"]


def test_a_missing_folder_raises_and_creates_nothing(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError):
        write_text_atomic(tmp_path / "absent" / "x.json", "{}")
    assert list(tmp_path.iterdir()) == []
