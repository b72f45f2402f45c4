"""``gamodel render`` end to end: a TRC written here, and the real C3D trials when ../shared exists."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gamodel import io
from gamodel.cli import main
from gamodel.data.recording import Recording, write_trc

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
needs_shared = pytest.mark.skipif(not (SHARED / "mocap").is_dir(), reason="../shared/data absent")


@pytest.fixture
def trc(tmp_path):
    T = 25
    t = np.arange(T)[:, None] * 0.01
    hip = np.c_[t, np.zeros_like(t), np.full_like(t, 0.9)]
    pts = np.stack([hip, hip + [0, 0.1, -0.45], hip + [0, 0.1, -0.85], hip + [0.6, 0.6, -0.5]], 1)
    pts[5:9, 2] = np.nan
    path = tmp_path / "walk.trc"
    write_trc(path, Recording(("s:HIP", "s:KNE", "s:ANK", "s:BOX"), pts, 100.0, up="z"))
    return path, pts


def test_render_command_writes_a_case_from_a_trc(trc, tmp_path, capsys):
    path, pts = trc
    out = tmp_path / "case"
    rc = main(["render", str(path), "--markers", "HIP,KNE,ANK", "--ring", "3", "--out", str(out),
               "--clutter", "rest", "--capsules", "HIP-KNE:0.05", "--frames", "2:20",
               "--noise", "0", "--pd", "1", "--false-alarms", "0", "--merge-px", "0", "--seed", "4"])
    assert rc == 0 and "rendered walk.trc" in capsys.readouterr().err
    truth = io.read_markers(out / "truth.csv")
    assert truth.names == ("HIP", "KNE", "ANK") and np.allclose(truth.xyz, pts[2:20, :3], atol=1e-5,
                                                                   equal_nan=True)
    assoc = io.read_associations(out / "truth_assoc.csv", markers=truth.names)
    ank = np.array(assoc.marker) == "ANK"
    assert not np.isin(assoc.frame[ank], np.arange(3, 7)).any()  # recording frames 5..8: a gap
    doc = io.read_json(out / "case.json")
    assert doc["clutter"] == ["s:BOX"] and doc["first_frame"] == 2 and doc["kind"] == "render"
    assert sum(m == "" for m in assoc.marker) == doc["counts"]["clutter"] > 0


@pytest.mark.parametrize("extra, message", [
    (["--markers", "NOPE", "--ring", "2"], "not a label"),
    (["--markers", "HIP", "--ring", "2", "--capsules", "HIP"], "--capsules"),
    (["--markers", "HIP", "--ring", "2", "--frames", "30:40"], "--frames"),
    (["--markers", "HIP", "--ring", "2", "--shift", "1,2"], "--shift"),
    (["--markers", "HIP", "--ring", "2", "--pd", "2"], "--pd"),
    (["--markers", "HIP", "--ring", "2", "--marker-diameter", "-3"], "--marker-diameter"),
])
def test_render_command_rejects_bad_input_in_one_line(trc, tmp_path, capsys, extra, message):
    path, _ = trc
    rc = main(["render", str(path), "--out", str(tmp_path / "x"), *extra])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and message in err and "\n" not in err
    assert not (tmp_path / "x").exists()


@needs_shared
def test_render_real_c3d_into_the_real_rig(tmp_path):
    out = tmp_path / "vicon"
    rc = main(["render", str(SHARED / "mocap/ezc3d_Vicon_upperlimb.c3d"), "--markers", "vicon_upper_limb",
               "--calib", str(SHARED / "calib/pose2sim_demo_Calib_qualisys.toml"), "--out", str(out),
               "--clutter", "rest", "--frames", "0:50", "--shift=-1.2,0,0", "--quiet"])
    assert rc == 0
    doc = io.read_json(out / "case.json")
    assert doc["frames"] == 50 and len(doc["cameras"]) == 4 and doc["world"]["shift"] == [-1.2, 0, 0]
    assert doc["counts"]["true"] > 0.8 * 50 * 4 * len(doc["markers"])


@needs_shared
def test_render_with_a_model_and_a_label_map(tmp_path):
    from gamodel.bench.realdata import BTS_LABELS
    out = tmp_path / "bts"
    mapping = ",".join(f"{k}={v}" for k, v in BTS_LABELS.items())
    rc = main(["render", str(SHARED / "mocap/BTS_gait_walk.c3d"), "--markers", "bts_davis_lower",
               "--map", mapping, "--ring", "3", "--frames", "400:420", "--out", str(out), "--quiet"])
    assert rc == 0
    doc = io.read_json(out / "case.json")
    assert doc["recording_labels"]["RKNE"] == "r knee 1" and doc["world"]["y_up_to_z_up"] is True
    truth = io.read_markers(out / "truth.csv")
    assert np.nanmean(truth.xyz[:, truth.names.index("SACR"), 2]) > 0.8  # sacrum high once Z up

