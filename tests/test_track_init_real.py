"""Automatic start-up on a real recording: HDM05 walking (hdm05_lower, 18 markers whose offsets
are estimated, 60 parameters) rendered into 3 ring cameras with 23 real clutter markers.

Labelling with the fit-length bounds and a one-frame refit of pose + 60 parameters picked a wrong
labelling here (155 mm off); labelling with lengths fixed and a two-pass window fit gets ~1.4 mm.
Skipped when ../shared/data is absent.
"""

from pathlib import Path

import numpy as np
import pytest

from gamodel import cli, io
from gamodel.runtime import loader as gm
from gamodel.vision.camera import load_calibration
from gamodel.track.startup import init

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data"
C3D = SHARED / "mocap" / "HDM05_mm_01-02_03_locomotion.c3d"


@pytest.mark.skipif(not C3D.is_file(), reason="../shared/data absent")
def test_real_walking_start_up_labels_with_lengths_fixed(tmp_path):
    out = tmp_path / "hdm"
    assert cli.main(["render", str(C3D), "--markers", "hdm05_lower", "--ring", "3",
                     "--frames", "3240:3600", "--clutter", "rest", "--out", str(out)]) == 0
    m = gm.load("hdm05_lower")
    cams = load_calibration(out / "calib.toml")
    det = io.read_detections(out / "detections.csv", cameras=[c.name for c in cams])
    truth = io.read_markers(out / "truth.csv", markers=list(m.MARKER_NAMES)).xyz
    start = 25  # the first 10-frame window the tracker's retries can start from
    window = [[det.get(start + k, c) for c in range(len(cams))] for k in range(10)]
    res = init.initialise(m, cams, window, 120.0, fit_lengths=True)
    err = np.linalg.norm(m.markers(res.q, res.p) - truth[start + res.frame_offset], axis=1)
    assert np.sqrt(np.nanmean(err ** 2)) < 0.01, err  # metres; a wrong labelling: ~0.16
    assert res.residual_px < 1.5
