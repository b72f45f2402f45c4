"""The calibration's up axis (issue 15): read from the cameras, given with --up, refused when
the cameras cannot tell; a Y-up take tracks like its Z-up twin and its files stay Y up."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gamodel.cli import main
from gamodel.data.sim.detections import simulate_case
from gamodel.errors import InputError
from gamodel.vision import world
from gamodel.vision.camera import load_calibration, look_at_camera


@pytest.fixture(scope="module")
def takes(tmp_path_factory):
    """The same walk simulated in a Z-up and a Y-up world (same images), tracked label-free."""
    out = {}
    for up in ("z", "y"):
        d = tmp_path_factory.mktemp(f"up_{up}")
        assert main(["simulate", "walking", "--duration", "1.5", "--seed", "4", "--up", up,
                     "--heading", "30", "--out", str(d / "take"), "--quiet"]) == 0
        assert main(["track", "--model", "two_legs", "--calib", str(d / "take" / "calib.toml"),
                     "--detections", str(d / "take" / "detections.csv"), "--fps", "60",
                     "--out", str(d / "run"), "--quiet"]) == 0
        assert main(["evaluate", "--truth", str(d / "take"), "--est", str(d / "run"),
                     "--quiet"]) == 0
        out[up] = d
    return out


def test_the_up_axis_is_read_from_the_cameras(takes):
    for up in ("z", "y"):
        rep = json.loads((takes[up] / "run" / "report.json").read_text())
        assert rep["up"]["axis"] == up and rep["up"]["agreement"] > 0.9


def test_a_y_up_take_tracks_like_its_z_up_twin(takes):
    m = {up: json.loads((takes[up] / "run" / "metrics.json").read_text()) for up in takes}
    assert m["z"]["rmse_mm"] < 8.0
    assert abs(m["y"]["rmse_mm"] - m["z"]["rmse_mm"]) <= 0.05 * m["z"]["rmse_mm"]


def test_markers_csv_is_in_the_calibration_world(takes):
    # the markers' heights (ground 0, hips near 0.9 m) sit on the Y column of a Y-up take
    from gamodel import io
    names = ("l_hip", "l_knee", "l_ankle", "l_toe", "r_hip", "r_knee", "r_ankle", "r_toe")
    X = io.read_markers(takes["y"] / "run" / "markers.csv", names).xyz
    assert 0.7 < np.nanmedian(X[:, [0, 4], 1]) < 1.1 and abs(np.nanmedian(X[:, :, 2])) < 3.0


def test_given_up_axis_and_ambiguous_cameras():
    cams = load_calibration_of(simulate_case("walking", frames=2, seed=1))
    assert world.resolve_up("y", cams)["how"] == "given"
    assert np.allclose(world.rotation_to_zup("y") @ [0, 1, 0], [0, 0, 1])
    assert np.allclose(world.rotation_to_zup("-z") @ [0, 0, -1], [0, 0, 1])
    # cameras lying on their sides, half one way, half the other: no up axis to read
    tilted = [look_at_camera(f"c{i}", (3.0 * np.cos(a), 3.0 * np.sin(a), 1.0), (0, 0, 1))
              for i, a in enumerate(np.linspace(0, 2 * np.pi, 4, endpoint=False))]
    tilted = [_rolled(c, 90 if i % 2 else -90) for i, c in enumerate(tilted)]
    with pytest.raises(InputError, match="--up"):
        world.detect_up(tilted)
    with pytest.raises(InputError, match="--up"):
        world.resolve_up("w", cams)


def load_calibration_of(case):
    return case.cams


def _rolled(cam, deg: float):
    """``cam`` turned by ``deg`` about its own optical axis (same centre, same view)."""
    from dataclasses import replace

    from gamodel.vision.camera import matrix_to_rodrigues, rodrigues_to_matrix
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    roll = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return replace(cam, rvec=matrix_to_rodrigues(roll @ rodrigues_to_matrix(cam.rvec)),
                   tvec=roll @ np.asarray(cam.tvec))


def test_the_shared_qualisys_calibration_is_z_up():
    from pathlib import Path
    path = Path(__file__).resolve().parents[2] / "shared" / "data" / "calib" / \
        "pose2sim_demo_Calib_qualisys.toml"
    if not path.is_file():
        pytest.skip("../shared is absent")
    axis, agreement = world.detect_up(load_calibration(path))
    assert axis == "z" and agreement > 0.95
