"""``gamodel track --keypoints`` end to end: a simulated walk whose truth is the simulator's
(scored against it and against per-frame triangulation of the same keypoints), the TRC Y-up
export, the one-line errors, and the real Pose2Sim session (skipped when the shared data is
absent)."""

from __future__ import annotations

import json
from contextlib import nullcontext
from pathlib import Path

import numpy as np
import pytest

from gamodel.cli import main
from gamodel.data.sim import keypoint_noise
from gamodel.errors import InputError
from gamodel.io import read_markers
from gamodel.markerless.frames import KeypointFrames
from gamodel.markerless.layouts import keypoint_names
from gamodel.markerless.readers import read_keypoints
from gamodel.markerless.simulate import score, simulate, triangulated
from gamodel.markerless.startup import choose_people
from gamodel.vision.camera import load_calibration, pack_cameras, save_calibration

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
SESSION = SHARED / "keypoints2d" / "pose2sim_S00_balancing"


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    """2 s of simulated walking keypoints (4 cameras, a second person in two of them, flips,
    drops, outliers) as a long CSV and a calibration."""
    d = tmp_path_factory.mktemp("markerless")
    s = simulate(duration=2.0, cameras=4, seed=0)
    names = list(s.keypoints.names)
    draws = s.draws
    keypoint_noise.write_long_csv(d / "kp.csv", draws.uv, draws.conf, names,
                                  [c.name for c in s.cams], draws.extra, draws.subject_slot)
    save_calibration(d / "calib.toml", s.cams)
    return d, s


def test_simulated_walk_beats_triangulation(take, tmp_path, capsys):
    d, s = take
    out = tmp_path / "run"
    assert main(["track", "--keypoints", str(d / "kp.csv"), "--layout", "body_25b", "--calib",
                 str(d / "calib.toml"), "--fps", "60", "--out", str(out), "--export", "trc",
                 "--export-up", "y"]) == 0
    assert "tracked 120/120 frames" in capsys.readouterr().out
    X = read_markers(out / "markers.csv", s.module.MARKER_NAMES).xyz
    ours = np.sqrt(np.nanmean(np.sum((X - s.truth) ** 2, axis=2))) * 1e3
    tri = score(s, triangulated(s))["rmse_mm"]
    assert ours < 35.0 and ours < 0.8 * tri, (ours, tri)
    report = json.loads((out / "report.json").read_text())["markerless"]
    cv = [v for v in report["bone_cv"].values() if v is not None]
    assert max(report["bone_cv"]["LHip-LKnee"], report["bone_cv"]["RElbow-RWrist"]) < 1e-6
    assert len(cv) >= 15 and report["fragment_frames"] == 0
    assert 1.0 < report["noise"]["s0_px"] < 10.0 and report["noise"]["floor_px"] < 3.0
    assert all(v["views"] > 0 for v in report["reprojection_px"].values())
    right, wrong = _relabels(out / "associations.csv", d / "kp.csv", s)
    assert wrong <= 0.02 * right and right > 0.3 * s.draws.flipped.sum(), (right, wrong)
    trc = (out / "markers.trc").read_text().splitlines()
    first = [float(x) for x in trc[6].split("\t")[2:5]]  # Nose of frame 0, mm, Y up
    np.testing.assert_allclose(first, [X[0, 0, 0] * 1e3, X[0, 0, 2] * 1e3, -X[0, 0, 1] * 1e3],
                               atol=0.01)


def test_api_tracks_keypoints_like_the_command(take, tmp_path):
    """``gamodel.track(calib=..., keypoints=..., layout=...)``: the command's run, in memory."""
    import gamodel
    d, s = take
    argv = ["track", "--keypoints", str(d / "kp.csv"), "--layout", "body_25b", "--calib",
            str(d / "calib.toml"), "--fps", "60", "--out", str(tmp_path / "cli"), "--quiet"]
    assert main(argv) == 0
    run = gamodel.track(calib=d / "calib.toml", keypoints=d / "kp.csv", layout="body_25b",
                        fps=60, quiet=True)
    assert run.marker_names == tuple(s.module.MARKER_NAMES)
    X = read_markers(tmp_path / "cli" / "markers.csv", s.module.MARKER_NAMES).xyz
    np.testing.assert_allclose(run.xyz, X, atol=1e-6)  # markers.csv keeps 6 decimals
    with pytest.raises(InputError, match="give either detections or keypoints"):
        gamodel.track(d / "kp.csv", d / "calib.toml", keypoints=d / "kp.csv", layout="body_25b",
                      fps=60)


def _relabels(associations, keypoints_csv, s):
    """(views relabelled that the simulator flipped, views relabelled that it did not), from
    associations.csv and the keypoints as the run read them."""
    import pandas as pd

    names = list(s.keypoints.names)
    kps = read_keypoints(keypoints_csv, names)
    det = KeypointFrames(kps, np.arange(len(names)), range(len(kps.cameras)))
    cams = list(kps.cameras)
    right = wrong = 0
    for r in pd.read_csv(associations).dropna().itertuples():
        d = det.per_camera(int(r.frame))[cams.index(r.camera)]
        label = names[d.kp[r.det_index]]
        if label != r.marker:
            m = [c.name for c in s.cams].index(r.camera)
            flipped = s.draws.flipped[r.frame, m, names.index(label)]
            right, wrong = right + int(flipped), wrong + int(not flipped)
    return right, wrong


@pytest.mark.parametrize("extra, needle", [
    ([], "--layout is needed with --keypoints"),
    (["--layout", "body_25b", "--detections", "x.csv"], "x.csv: file not found"),
    (["--layout", "mpii"], "invalid choice"),
])
def test_bad_arguments_exit_2(take, tmp_path, capsys, extra, needle):
    d, _ = take
    with pytest.raises(SystemExit) if "invalid" in needle else nullcontext():  # argparse exits 2
        code = main(["track", "--keypoints", str(d / "kp.csv"), "--calib", str(d / "calib.toml"),
                     "--fps", "60", "--out", str(tmp_path / "o"), *extra])
        assert code == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1 and not (tmp_path / "o").exists()


def test_layout_without_keypoints_exit_2(take, tmp_path, capsys):
    d, _ = take
    (tmp_path / "det.csv").write_text("frame,camera,u,v\n")
    code = main(["track", "--model", "two_legs", "--detections", str(tmp_path / "det.csv"),
                 "--layout", "coco_17", "--calib", str(d / "calib.toml"), "--fps", "60",
                 "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and "--layout works with --keypoints only" in err


def test_bad_keypoint_file_exit_2(take, tmp_path, capsys):
    d, _ = take
    bad = tmp_path / "kp.csv"
    bad.write_text("frame,camera,keypoint,u,v,confidence\n0,cam0,LHip,1,2,0.5\n0,cam9,LHip,1,2,0.5\n")
    code = main(["track", "--keypoints", str(bad), "--layout", "body_25b", "--calib",
                 str(d / "calib.toml"), "--fps", "60", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and f"{bad}: has cameras cam0, cam9" in err and len(err.splitlines()) == 1


@pytest.mark.skipif(not SESSION.is_dir(), reason="shared Pose2Sim session not present")
def test_real_pose2sim_session(tmp_path):
    """Real OpenPose output: every frame estimated, the subject the triangulation picks in every
    camera (cameras 1 and 2 hold bystanders), reprojection near the per-frame triangulation's."""
    out = tmp_path / "run"
    assert main(["track", "--keypoints", str(SESSION), "--layout", "body_25b", "--calib",
                 str(SESSION / "Calib_qualisys.toml"), "--fps", "60", "--out", str(out),
                 "--quiet"]) == 0
    report = json.loads((out / "report.json").read_text())
    assert report["frames_lost"] == 0 and report["frames"] == 100
    ml = report["markerless"]
    names = keypoint_names("body_25b")
    kps = read_keypoints(SESSION, names)
    cams = load_calibration(SESSION / "Calib_qualisys.toml")
    det = KeypointFrames(kps, np.arange(25), range(4))
    picks = np.stack([choose_people(det.per_camera(k), pack_cameras(cams), 25, 30.0)[0]
                      for k in range(100)])
    for m, cam in enumerate(cams):
        chosen = ml["people"][cam.name]
        main_pick = np.bincount(picks[:, m]).argmax()
        assert chosen.get(str(main_pick), 0) >= 98, (cam.name, chosen)
    med = np.median([v["median_px"] for v in ml["reprojection_px"].values()])
    assert med < 20.0, med


def test_demo_markerless_end_to_end(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "--markerless", "--duration", "1", "--cameras", "4", "--out",
                 str(out)]) == 0
    assert "per-frame triangulation" in capsys.readouterr().out
    m = json.loads((out / "metrics.json").read_text())
    assert m["frames"] == 60 and m["frames_lost"] == 0
    assert m["gamodel"]["rmse_mm"] < m["triangulation"]["rmse_mm"]
    assert len(list((out / "keypoints").glob("*_json"))) == 4
    assert (out / "run" / "markers.csv").is_file() and (out / "truth_markers.csv").is_file()
    page = (out / "run" / "figures" / "report.html").read_text()
    assert "stick_figure.png" in page and "<canvas" in page  # the figures and the 3D view
