"""TRC / C3D on constructed files: OpenSim layout variants, units, axes, and every error."""

from __future__ import annotations

import ezc3d
import numpy as np
import pytest
from error_checks import assert_rejects

from gamodel.errors import InputError
from gamodel.data.recording import Recording, convert_up, read_c3d, read_trc, write_c3d, write_trc

OPENSIM = (
    "PathFileType\t4\t(X/Y/Z)\tsubject01_walk1.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "60.00\t60.00\t3\t2\tmm\t60.00\t1\t3\n"
    "Frame#\tTime\tR.ASIS\t\t\tL.ASIS\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "1\t0.000000\t1000.5\t900.0\t-120.0\t1001.0\t905.0\t130.0\n"
    "2\t0.016667\t1010.5\t901.0\t-121.0\t\t\t\t\n"
    "3\t0.033333\t1020.5\t902.0\t-122.0\t1021.0\t907.0\t132.0\t\n"
)


def _file(tmp_path, text, name="t.trc"):
    path = tmp_path / name
    path.write_text(text)
    return path


def _rec(T=4, labels=("a", "b"), up="z", seed=0):
    pts = np.random.default_rng(seed).normal(0, 1, (T, len(labels), 3))
    pts[1, 0] = np.nan
    return Recording(labels, pts, 100.0, "m", 7, up, "mem")


def test_read_opensim_layout(tmp_path):
    rec = read_trc(_file(tmp_path, OPENSIM))
    assert rec.labels == ("R.ASIS", "L.ASIS") and rec.fps == 60.0 and rec.units == "mm"
    assert rec.up == "y" and rec.first_frame == 0 and rec.n_frames == 3  # OpenSim default: Y up
    np.testing.assert_allclose(rec.points[0, 0], [1.0005, 0.9, -0.12])
    np.testing.assert_allclose(rec.points[2, 1], [1.021, 0.907, 0.132])
    assert np.isnan(rec.points[1, 1]).all()  # empty cells are a gap
    np.testing.assert_allclose(rec.times, [0, 1 / 60, 2 / 60])


def test_trc_metres_and_no_blank_line(tmp_path):
    text = OPENSIM.replace("\tmm\t", "\tm\t").replace("\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n", "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n")
    rec = read_trc(_file(tmp_path, text))
    np.testing.assert_allclose(rec.points[0, 0], [1000.5, 900.0, -120.0])


def test_write_trc_layout(tmp_path):
    rec = _rec()
    write_trc(tmp_path / "o.trc", rec)
    lines = (tmp_path / "o.trc").read_text().split("\n")
    assert lines[0] == "PathFileType\t4\t(X/Y/Z)\to.trc\tup=z"
    assert lines[1].split("\t") == ["DataRate", "CameraRate", "NumFrames", "NumMarkers", "Units",
                                    "OrigDataRate", "OrigDataStartFrame", "OrigNumFrames"]
    assert lines[2].split("\t") == ["100.0", "100.0", "4", "2", "mm", "100.0", "8", "4"]
    assert lines[3] == "Frame#\tTime\ta\t\t\tb\t\t"
    assert lines[4] == "\t\tX1\tY1\tZ1\tX2\tY2\tZ2" and lines[5] == ""
    first = lines[6].split("\t")
    assert first[:2] == ["8", "0.070000"] and float(first[2]) == pytest.approx(rec.points[0, 0, 0] * 1000, abs=1e-6)
    assert lines[7].split("\t")[2:5] == ["NaN"] * 3  # the gap, as OpenSim reads it
    back = read_trc(tmp_path / "o.trc")
    assert back.first_frame == 7 and back.up == "z"
    np.testing.assert_allclose(back.points, rec.points, atol=1e-9)


def test_convert_up_is_a_proper_rotation():
    rec = _rec()
    y = convert_up(rec, "y")
    assert y.up == "y"
    # z-up (x fwd, y left, z up) -> y-up (x fwd, y up, z right)
    np.testing.assert_array_equal(y.points[0, 0], [rec.points[0, 0, 0], rec.points[0, 0, 2], -rec.points[0, 0, 1]])
    np.testing.assert_array_equal(convert_up(y, "z").points, rec.points)
    assert convert_up(rec, "z") is rec
    from gamodel.data.recording import Z_TO_Y
    assert np.linalg.det(Z_TO_Y) == pytest.approx(1.0)
    with pytest.raises(InputError, match="up axis must be 'z' or 'y'"):
        convert_up(rec, "x")


def test_read_with_up_rotates(tmp_path):
    rec = read_trc(_file(tmp_path, OPENSIM), up="z")
    assert rec.up == "z"
    np.testing.assert_allclose(rec.points[0, 0], [1.0005, 0.12, 0.9])


def test_select_and_frames():
    rec = _rec(T=10, labels=("x:A", "x:B", "C"))
    sub = rec.select(["C", "A"]).frames(2, 5)
    assert sub.labels == ("C", "A") and sub.n_frames == 3 and sub.first_frame == 9
    np.testing.assert_array_equal(sub.points[:, 1], rec.points[2:5, 0])
    with pytest.raises(InputError, match=r"mem: labels markers D, E are not in the recording \(have x:A, x:B, C\)"):
        rec.select(["A", "D", "E"])
    with pytest.raises(InputError, match="frame range"):
        rec.frames(5, 50)


def test_recording_validates_shapes():
    with pytest.raises(ValueError):
        Recording(("a",), np.zeros((3, 2, 3)), 60.0)
    with pytest.raises(ValueError):
        Recording(("a",), np.zeros((3, 1, 3)), 0.0)


def _cut_rows(n):
    lines = OPENSIM.splitlines(keepends=True)
    return "".join(lines[: 6 + n])


BAD_TRC = [
    ("empty", "", None, "truncated: a TRC header has 5 lines"),
    ("header only", "".join(OPENSIM.splitlines(True)[:3]), 3, "truncated"),
    ("fewer rows", _cut_rows(2), None, "truncated: NumFrames is 3 but 2 rows follow"),
    ("half row", OPENSIM[: OPENSIM.rindex("1021.0")], 9, "row has 6 fields (expected 8); truncated?"),
    ("units", OPENSIM.replace("\tmm\t", "\tinches\t"), 3, "Units unknown units (expected mm, cm or m; got 'inches')"),
    ("missing key", OPENSIM.replace("NumMarkers", "Markers"), 2, "header is missing 'NumMarkers'"),
    ("rate text", OPENSIM.replace("60.00\t60.00\t3", "fast\t60.00\t3"), 3, "must be numbers"),
    ("zero rate", OPENSIM.replace("60.00\t60.00\t3", "0\t60.00\t3"), 3, "DataRate > 0"),
    ("label count", OPENSIM.replace("\tL.ASIS", ""), 4, "names 1 markers (NumMarkers says 2)"),
    ("bad value", OPENSIM.replace("905.0", "9o5.0"), 7, "L.ASIS.Y must be a number or empty (got '9o5.0')"),
    ("extra data", OPENSIM.replace("132.0\t\n", "132.0\t5\n"), 9, "row has 9 fields"),
    ("bad up", OPENSIM.replace("walk1.trc", "walk1.trc\tup=x"), 1, "up= must be z or y"),
]


@pytest.mark.parametrize("label,text,line,message", BAD_TRC, ids=[b[0] for b in BAD_TRC])
def test_trc_rejections(tmp_path, label, text, line, message):
    path = _file(tmp_path, text)
    assert_rejects(read_trc, path, line, message)


def test_trc_missing_file(tmp_path):
    with pytest.raises(InputError, match="cannot read TRC"):
        read_trc(tmp_path / "none.trc")


def _c3d_with_units(path, units, scale_to_file=1000.0):
    c3d = ezc3d.c3d()
    pts = np.ones((4, 2, 5))
    pts[:3] = np.arange(30, dtype=float).reshape(3, 2, 5) + 1.0
    pts[:3, 1, 3] = 0.0  # all-zero coordinates: a gap by C3D convention
    c3d["parameters"]["POINT"]["RATE"]["value"] = [50.0]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = ["p", "q"]
    c3d["parameters"]["POINT"]["UNITS"]["value"] = [units]
    c3d["data"]["points"] = pts
    c3d.write(str(path))
    return pts[:3].transpose(2, 1, 0)


@pytest.mark.parametrize("units,scale", [("mm", 1e-3), ("m", 1.0), ("cm", 1e-2)])
def test_c3d_units_and_zero_gaps(tmp_path, units, scale):
    raw = _c3d_with_units(tmp_path / "u.c3d", units)
    rec = read_c3d(tmp_path / "u.c3d")
    assert rec.units == units and rec.labels == ("p", "q") and rec.fps == 50.0 and rec.up == "z"
    assert np.isnan(rec.points[3, 1]).all() and np.isfinite(rec.points[2, 1]).all()
    np.testing.assert_allclose(rec.points[0, 0], raw[0, 0] * scale, rtol=1e-6)


def test_c3d_unknown_units(tmp_path):
    _c3d_with_units(tmp_path / "u.c3d", "furlong")
    with pytest.raises(InputError, match="POINT:UNITS unknown units"):
        read_c3d(tmp_path / "u.c3d")


def test_c3d_round_trip_synthetic(tmp_path):
    rec = _rec(T=6, labels=("a", "long label with spaces", "c"), up="y")
    write_c3d(tmp_path / "s.c3d", rec)
    back = read_c3d(tmp_path / "s.c3d")
    assert back.labels == rec.labels and back.up == "y" and back.first_frame == 7 and back.fps == 100.0
    np.testing.assert_array_equal(np.isnan(back.points), np.isnan(rec.points))
    np.testing.assert_allclose(back.points, rec.points, atol=1e-6)


def test_not_a_c3d(tmp_path):
    path = _file(tmp_path, "hello" * 200, "x.c3d")
    with pytest.raises(InputError, match="truncated or not a C3D file"):
        read_c3d(path)
    with pytest.raises(InputError, match="cannot read C3D"):
        read_c3d(tmp_path / "missing.c3d")


def test_read_write_by_extension(tmp_path):
    from gamodel.data.recording import read_recording, write_recording

    rec = _rec()
    for name in ("r.trc", "r.c3d", "R.TRC"):
        write_recording(tmp_path / name, rec)
        back = read_recording(tmp_path / name)
        np.testing.assert_allclose(back.points, rec.points, atol=1e-6)
        assert back.up == "z"
    with pytest.raises(InputError, match="must be a .c3d or .trc recording"):
        read_recording(tmp_path / "r.csv")
    with pytest.raises(InputError, match="must end in .c3d or .trc"):
        write_recording(tmp_path / "r.txt", rec)


def _doc_block(start: str) -> str:
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "formats.md").read_text()
    i = text.index(start) + len(start)
    return text[i:text.index("```", i)]


def test_docs_examples_parse(tmp_path):
    from gamodel.vision.camera import read_calibration
    from gamodel.io import read_detections

    rec = read_trc(_file(tmp_path, _doc_block("Tab separated:\n\n```\n")))
    assert rec.labels == ("LASI", "RASI") and rec.up == "z" and rec.n_frames == 3
    assert np.isnan(rec.points[1, 1]).all()
    np.testing.assert_allclose(rec.points[2, 1], [1.021, -0.132, 0.907])
    cams, meta = read_calibration(_file(tmp_path, _doc_block("```toml\n"), "c.toml"))
    assert cams[0].name == "cam_1" and meta["adjusted"] is False
    det = read_detections(_file(tmp_path, _doc_block("```csv\n"), "d.csv"), ["cam_1", "cam_2"])
    assert det.frames.tolist() == [0, 2] and det.get(0, 0).shape == (2, 2) and det.get(1, 0).shape == (0, 2)


def test_partial_nan_blanks_the_whole_point():
    pts = np.ones((2, 1, 3))
    pts[1, 0, 1] = np.nan
    rec = Recording(("a",), pts, 60.0)
    assert np.isnan(rec.points[1, 0]).all() and np.isfinite(rec.points[0, 0]).all()
    assert np.isfinite(pts[1, 0, 0])  # the caller's array is not modified


def test_from_markers_to_trc(tmp_path):
    from gamodel.io import read_markers, write_markers
    from gamodel.data.recording import from_markers

    xyz = np.random.default_rng(5).normal(size=(4, 2, 3))
    write_markers(tmp_path / "markers.csv", [10, 11, 12, 13], ["hip", "knee"], xyz)
    t = read_markers(tmp_path / "markers.csv")
    rec = from_markers(t.frames, t.names, t.xyz, fps=60.0)
    write_trc(tmp_path / "markers.trc", rec)
    back = read_trc(tmp_path / "markers.trc")
    assert back.first_frame == 10 and back.labels == ("hip", "knee") and back.up == "z"
    np.testing.assert_allclose(back.points, xyz, atol=1e-9)
    with pytest.raises(InputError, match="consecutive"):
        from_markers([0, 2], ["a"], np.zeros((2, 1, 3)), 60.0)
