"""65 cameras through the CLI (issue 16: numpy's 64-dimension limit and the start-up's pairs of
cameras), and the start-up's camera pairs growing linearly with a large rig."""

import json

import numpy as np

from gamodel.cli import main
from gamodel.track.startup.init import camera_pairs
from gamodel.vision.camera import load_calibration


def test_65_cameras_track_and_evaluate(tmp_path):
    sim, run = tmp_path / "sim", tmp_path / "run"
    assert main(["simulate", "walking", "--cameras", "65", "--frames", "8", "--seed", "2",
                 "--out", str(sim), "--quiet"]) == 0
    assert main(["track", "--model", "two_legs", "--calib", str(sim / "calib.toml"),
                 "--detections", str(sim / "detections.csv"), "--fps", "100", "--out", str(run),
                 "--refit-span", "0", "--quiet"]) == 0
    assert main(["evaluate", "--truth", str(sim), "--est", str(run), "--quiet"]) == 0
    m = json.loads((run / "metrics.json").read_text())
    assert m["coverage"] == 1.0 and m["association_accuracy"] > 0.99 and m["rmse_mm"] < 3.0


def test_camera_pairs_all_in_small_rigs_linear_in_large(tmp_path):
    assert main(["simulate", "walking", "--cameras", "40", "--frames", "2", "--out",
                 str(tmp_path / "s"), "--quiet"]) == 0
    cams = np.array([c.packed() for c in load_calibration(tmp_path / "s" / "calib.toml")])
    assert camera_pairs(cams[:12]) == [(a, b) for a in range(12) for b in range(a + 1, 12)]
    pairs = camera_pairs(cams)
    assert 40 * 6 / 2 <= len(pairs) <= 40 * 6
    assert {c for p in pairs for c in p} == set(range(40))  # every camera seeds candidates
    axes = cams[:, 15:18]
    cos = [abs(axes[a] @ axes[b]) for a, b in pairs]
    assert np.median(cos) < 0.5  # the chosen pairs look across, not along, one another
