"""Every shared real C3D: read, write TRC and C3D, read back, equal within 1e-6 m."""

from __future__ import annotations

from pathlib import Path

import ezc3d
import numpy as np
import pytest

from gamodel.errors import InputError
from gamodel.data.recording import convert_up, read_c3d, read_trc, write_c3d, write_trc

MOCAP = Path(__file__).resolve().parents[2] / "shared" / "data" / "mocap"
FILES = sorted(MOCAP.glob("*.c3d")) if MOCAP.exists() else []
pytestmark = pytest.mark.skipif(not FILES, reason="shared data absent")


def _same(a, b, tol=1e-6):
    assert a.labels == b.labels and a.fps == b.fps and a.up == b.up and a.first_frame == b.first_frame
    gap_a, gap_b = np.isnan(a.points), np.isnan(b.points)
    np.testing.assert_array_equal(gap_a, gap_b)
    assert np.abs(a.points[~gap_a] - b.points[~gap_b]).max(initial=0.0) <= tol


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_read_and_round_trip(tmp_path, path):
    rec = read_c3d(path)
    raw = ezc3d.c3d(str(path))
    assert rec.points.shape[1] == raw["data"]["points"].shape[1] and rec.n_frames == raw["data"]["points"].shape[2]
    units = raw["parameters"]["POINT"]["UNITS"]["value"][0].strip()  # most files mm; the tennis serve m
    assert rec.units == units and rec.fps == float(raw["parameters"]["POINT"]["RATE"]["value"][0])
    # metres, and a person-sized volume
    finite = rec.points[np.isfinite(rec.points)]
    assert finite.size and 0.3 < np.ptp(finite) < 20.0
    # gaps: exactly the points ezc3d marks invalid (NaN or residual < 0)
    res = raw["data"]["meta_points"]["residuals"][0].T
    xyz = raw["data"]["points"][:3].transpose(2, 1, 0)
    expect_gap = (res < 0) | np.isnan(xyz).any(axis=2) | (xyz == 0).all(axis=2)
    np.testing.assert_array_equal(np.isnan(rec.points).any(axis=2), expect_gap)
    np.testing.assert_allclose(rec.points[~expect_gap], xyz[~expect_gap] / {"mm": 1000.0, "m": 1.0}[units])
    write_trc(tmp_path / "r.trc", rec)
    write_c3d(tmp_path / "r.c3d", rec)
    _same(rec, read_trc(tmp_path / "r.trc"))
    _same(rec, read_c3d(tmp_path / "r.c3d"))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.c3d", "r.trc"]


@pytest.mark.parametrize("path", FILES[:1], ids=[p.stem for p in FILES[:1]])
def test_up_axis_conversion_survives_files(tmp_path, path):
    rec = read_c3d(path)
    other = "y" if rec.up == "z" else "z"
    write_trc(tmp_path / "r.trc", rec, up=other)
    back = read_trc(tmp_path / "r.trc")
    assert back.up == other
    _same(convert_up(rec, other), back)
    _same(rec, convert_up(back, rec.up))
    write_c3d(tmp_path / "r.c3d", rec, up=other)
    assert read_c3d(tmp_path / "r.c3d").up == other


def test_known_up_axes():
    ups = {p.stem: read_c3d(p).up for p in FILES}
    for stem, up in ups.items():
        if "BTS" in stem:
            assert up == "y"  # POINT:Y_SCREEN = +Y
        else:
            assert up == "z"


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_truncated_copies_are_rejected(tmp_path, path):
    data = path.read_bytes()
    for cut in (0, 100, 2000, len(data) // 2, len(data) - 1024):
        bad = tmp_path / "cut.c3d"
        bad.write_bytes(data[:cut])
        with pytest.raises(InputError, match="truncated"):
            read_c3d(bad)


def test_select_labels_with_subject_prefix():
    # the HDM05 locomotion trial (subject "meinard"; the arms trial's subject is another)
    recs = [read_c3d(p) for p in FILES if "HDM05" in p.stem]
    recs = [r for r in recs if "meinard:LKNE" in r.labels]
    if not recs:
        pytest.skip("HDM05 locomotion trial absent")
    rec = recs[0]
    sel = rec.select(["LKNE", "meinard:RKNE"])
    assert sel.labels == ("LKNE", "meinard:RKNE")
    np.testing.assert_array_equal(sel.points[:, 0], rec.points[:, rec.labels.index("meinard:LKNE")])
    with pytest.raises(InputError, match="markers NOPE are not in the recording"):
        rec.select(["LKNE", "NOPE"])
