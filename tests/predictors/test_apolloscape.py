"""Apolloscape-format reader: the shipped excerpt and malformed input."""

import gzip
from pathlib import Path

import numpy as np
import pytest

from predictors.apolloscape import TrackFormatError, read_tracks

EXCERPT = Path(__file__).parent / "data" / "result_9055_4_frame.txt"
GOOD = "0 1 1 10.0 20.0 0.0 4.0 2.0 1.5 0.1\n"


def test_excerpt_rows_sorted_and_typed():
    tracks = read_tracks(EXCERPT)
    lines = [line for line in EXCERPT.read_text().splitlines() if line.strip()]
    assert len(tracks.frame) == len(lines)
    order = np.lexsort((tracks.object_id, tracks.frame))
    assert np.array_equal(order, np.arange(len(order)))
    assert tracks.xy.shape == (len(lines), 2) and tracks.xy.dtype == np.float64
    assert set(np.unique(tracks.object_type)) <= {1, 2, 3, 4, 5}
    first = lines[0].split()
    row = np.flatnonzero((tracks.frame == int(first[0])) & (tracks.object_id == int(first[1])))
    assert tracks.xy[row[0]].tolist() == [float(first[3]), float(first[4])]


def test_gzip_reads_the_same(tmp_path):
    packed = tmp_path / "x.txt.gz"
    packed.write_bytes(gzip.compress(EXCERPT.read_bytes()))
    a, b = read_tracks(EXCERPT), read_tracks(packed)
    assert np.array_equal(a.xy, b.xy) and np.array_equal(a.object_id, b.object_id)


@pytest.mark.parametrize(
    ("bad_line", "needle"),
    [
        ("0 2 1 10.0 20.0 0.0 4.0 2.0 1.5\n", "expected 10 fields"),
        ("0 2 1 ten 20.0 0.0 4.0 2.0 1.5 0.1\n", "field x is not a number"),
        ("0 2 1 nan 20.0 0.0 4.0 2.0 1.5 0.1\n", "field x is not finite"),
        ("0.5 2 1 1 20.0 0.0 4.0 2.0 1.5 0.1\n", "field frame_id must be an integer"),
        ("0 2 7 1 20.0 0.0 4.0 2.0 1.5 0.1\n", "object_type must be 1-5"),
        ("0 1 1 1 20.0 0.0 4.0 2.0 1.5 0.1\n", "appears twice in frame 0 (first on line 1)"),
    ],
)
def test_malformed_line_names_file_and_line(tmp_path, bad_line, needle):
    path = tmp_path / "bad.txt"
    path.write_text(GOOD + "\n" + bad_line)
    with pytest.raises(TrackFormatError) as info:
        read_tracks(path)
    assert f"{path}:3" in str(info.value) and needle in str(info.value)


def test_missing_and_empty_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.txt"):
        read_tracks(tmp_path / "nope.txt")
    empty = tmp_path / "empty.txt"
    empty.write_text("\n")
    with pytest.raises(TrackFormatError, match="no data lines"):
        read_tracks(empty)


def test_unreadable_bytes_name_the_file(tmp_path):
    latin = tmp_path / "latin.txt"
    latin.write_bytes(GOOD.encode() + "0 2 1 1 20.0 0.0 4.0 2.0 1.5 0.1 \xb0\n".encode("latin-1"))
    with pytest.raises(TrackFormatError, match=f"{latin}: not UTF-8 text"):
        read_tracks(latin)
    broken = tmp_path / "broken.txt.gz"
    broken.write_bytes(b"notgzip")
    with pytest.raises(TrackFormatError, match=f"{broken}: not a readable gzip file"):
        read_tracks(broken)
    truncated = tmp_path / "truncated.txt.gz"
    truncated.write_bytes(gzip.compress(EXCERPT.read_bytes())[:500])
    with pytest.raises(TrackFormatError, match=f"{truncated}: not a readable gzip file"):
        read_tracks(truncated)


def test_frame_ids_that_skip_frames_are_refused(tmp_path):
    stepped = tmp_path / "stepped.txt"
    lines = [line.split() for line in EXCERPT.read_text().splitlines() if line.strip()]
    stepped.write_text("".join(" ".join([str(2 * int(p[0]))] + p[1:]) + "\n" for p in lines))
    with pytest.raises(TrackFormatError, match="frame ids step by at least 2"):
        read_tracks(stepped)
