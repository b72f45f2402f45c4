"""TRC and C3D exports read by the tools people open them with: the TRC by OpenSim's own reader
(skipped where the ``opensim`` package is not installed), the C3D by ezc3d, gaps included (the
last marker's too), Time matching Frame#, C3D gaps with residual -1."""

import struct

import numpy as np
import pytest

from gamodel.cli import main
from gamodel.data.recording import Recording, read_c3d, read_trc, write_c3d, write_trc

FPS, FIRST = 100.0, 10  # Frame# starts at 11


@pytest.fixture
def rec():
    """4 markers x 6 frames in metres from frame 10 on, with gaps: the last marker at frames 2
    and 5 (the end of a row and of the file), the first at frame 3."""
    rng = np.random.default_rng(3)
    pts = rng.uniform(-1.0, 1.0, (6, 4, 3))
    pts[[2, 5], 3] = np.nan
    pts[3, 0] = np.nan
    return Recording(("LASI", "RASI", "LKNE", "RKNE"), pts, FPS, "m", FIRST, "z")


def _gaps(points) -> np.ndarray:
    return np.isnan(points).any(axis=-1)


def test_trc_time_matches_frame_and_gaps_round_trip(rec, tmp_path):
    write_trc(tmp_path / "a.trc", rec)
    rows = (tmp_path / "a.trc").read_text().splitlines()[6:]
    frames = [int(r.split("\t")[0]) for r in rows]
    times = [float(r.split("\t")[1]) for r in rows]
    assert frames == list(range(FIRST + 1, FIRST + 7))
    np.testing.assert_allclose(times, (np.array(frames) - 1) / FPS)
    assert all(len(r.split("\t")) == 2 + 3 * 4 for r in rows)  # gaps keep their columns
    back = read_trc(tmp_path / "a.trc")
    assert back.first_frame == FIRST and back.up == "z"
    np.testing.assert_array_equal(_gaps(back.points), _gaps(rec.points))
    np.testing.assert_allclose(back.points, rec.points, atol=1e-8, equal_nan=True)


def _opensim_table(path):
    opensim = pytest.importorskip("opensim")
    return opensim.TimeSeriesTableVec3(str(path))


def _opensim_points(table) -> np.ndarray:
    """(T, N, 3) from an OpenSim TimeSeriesTableVec3."""
    return np.array([[[table.getRowAtIndex(t)[j][i] for i in range(3)]
                      for j in range(table.getNumColumns())] for t in range(table.getNumRows())])


def test_opensim_reads_the_trc_with_a_gap_in_the_last_marker(rec, tmp_path):
    write_trc(tmp_path / "a.trc", rec, up="y")
    table = _opensim_table(tmp_path / "a.trc")
    assert list(table.getColumnLabels()) == list(rec.labels)
    np.testing.assert_allclose(list(table.getIndependentColumn()), (FIRST + np.arange(6)) / FPS)
    got = _opensim_points(table)
    y_up = read_trc(tmp_path / "a.trc").points * 1000.0
    np.testing.assert_array_equal(_gaps(got), _gaps(rec.points))
    np.testing.assert_allclose(got, y_up, atol=1e-5, equal_nan=True)


def _raw_c3d_points(path) -> np.ndarray:
    """(T, N, 4) float32 x, y, z, residual words as written in the file's data section."""
    data = path.read_bytes()
    n_points, first, last = struct.unpack("<H2xHH", data[2:10])
    block = struct.unpack("<H", data[16:18])[0]
    count = (last - first + 1) * n_points * 4
    raw = np.frombuffer(data[(block - 1) * 512:], dtype="<f4", count=count)
    return raw.reshape(last - first + 1, n_points, 4)


def test_c3d_gaps_have_residual_minus_one_and_read_back(rec, tmp_path):
    import ezc3d

    write_c3d(tmp_path / "a.c3d", rec)
    raw = _raw_c3d_points(tmp_path / "a.c3d")
    gap = _gaps(rec.points)
    np.testing.assert_array_equal(raw[..., 3], np.where(gap, -1.0, 0.0))
    assert (raw[gap][:, :3] == 0).all() and np.isfinite(raw).all()
    c3d = ezc3d.c3d(str(tmp_path / "a.c3d"))
    residuals = np.asarray(c3d["data"]["meta_points"]["residuals"])[0].T
    np.testing.assert_array_equal(residuals < 0, gap)
    assert c3d["header"]["points"]["first_frame"] == FIRST
    back = read_c3d(tmp_path / "a.c3d")
    np.testing.assert_array_equal(_gaps(back.points), gap)
    np.testing.assert_allclose(back.points, rec.points, atol=1e-6, equal_nan=True)


def test_track_export_is_read_by_opensim_and_ezc3d(tmp_path):
    take, out = tmp_path / "take", tmp_path / "run"
    assert main(["simulate", "walking", "--duration", "0.4", "--seed", "1", "--out", str(take),
                 "--quiet"]) == 0
    assert main(["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60", "--init-state",
                 str(take / "truth_state.csv"), "--out", str(out), "--export", "trc,c3d",
                 "--export-up", "y", "--quiet"]) == 0
    c3d = read_c3d(out / "markers.c3d")
    assert c3d.n_frames == 24 and c3d.fps == 60.0
    table = _opensim_table(out / "markers.trc")
    assert table.getNumRows() == 24 and table.getNumColumns() == 8
    np.testing.assert_allclose(_opensim_points(table), c3d.points * 1000.0, atol=1e-3)
