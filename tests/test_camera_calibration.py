"""Calibration TOML: round trips, the shared real rig against cv2, and every rejection case."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
from error_checks import assert_rejects, assert_unreadable

from gamodel.vision.camera import (Camera, calibration_toml, load_calibration, matrix_to_rodrigues,
                            natural_key, read_calibration, rodrigues_to_matrix, save_calibration)
from gamodel.errors import InputError

SHARED = Path(__file__).resolve().parents[2] / "shared"
REAL = SHARED / "data" / "calib" / "pose2sim_demo_Calib_qualisys.toml"
needs_shared = pytest.mark.skipif(not REAL.exists(), reason="shared data absent")

VALID = """\
[cam_1]
name = "cam_1"
size = [1280, 1024]
matrix = [[1100.0, 0.0, 640.0], [0.0, 1105.0, 510.0], [0.0, 0.0, 1.0]]
distortions = [-0.1, 0.02, 0.001, -0.002]
rotation = [0.1, -0.2, 0.3]
translation = [0.5, -0.1, 4.0]
fisheye = false

[cam_2]
name = "cam_2"
size = [1280, 1024]
matrix = [[1000.0, 0.0, 630.0], [0.0, 1000.0, 500.0], [0.0, 0.0, 1.0]]
distortions = [0.0, 0.0, 0.0, 0.0, 0.0]
rotation = [1.2, 0.3, -0.4]
translation = [0.0, 0.2, 3.5]

[metadata]
adjusted = false
error = 0.0
"""


def _write(tmp_path, text, name="calib.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _random_camera(rng, name):
    K = [[rng.uniform(500, 2000), 0, rng.uniform(300, 700)], [0, rng.uniform(500, 2000), rng.uniform(200, 600)],
         [0, 0, 1]]
    return Camera(name, (int(rng.integers(100, 4000)), int(rng.integers(100, 4000))), K,
                  rng.normal(0, 0.05, 5), rng.normal(0, 1.0, 3), rng.normal(0, 2.0, 3))


def test_valid_file_loads(tmp_path):
    cams, meta = read_calibration(_write(tmp_path, VALID))
    assert [c.name for c in cams] == ["cam_1", "cam_2"]
    assert meta == {"adjusted": False, "error": 0.0}
    assert cams[0].size == (1280, 1024)
    np.testing.assert_array_equal(cams[0].dist, [-0.1, 0.02, 0.001, -0.002, 0.0])  # k3 padded
    np.testing.assert_allclose(cams[0].K[1, 1], 1105.0)


def test_round_trip_exact_and_natural_order(tmp_path):
    rng = np.random.default_rng(1)
    names = ["cam_10", "cam_2", "cam_1", "side"]
    cams = [_random_camera(rng, n) for n in names]
    path = tmp_path / "rig.toml"
    save_calibration(path, cams, {"note": "test", "error": 0.25})
    back, meta = read_calibration(path)
    assert [c.name for c in back] == ["cam_1", "cam_2", "cam_10", "side"]
    assert meta == {"note": "test", "error": 0.25}
    by_name = {c.name: c for c in cams}
    for cam in back:
        assert cam == by_name[cam.name]  # bit-exact floats
    assert not list(tmp_path.glob(".*tmp"))


def test_natural_key():
    names = ["cam_10", "cam_2", "a1b10", "a1b2", "cam_1", "10", "9"]
    assert sorted(names, key=natural_key) == ["9", "10", "a1b2", "a1b10", "cam_1", "cam_2", "cam_10"]


def test_unknown_keys_are_ignored(tmp_path):
    text = VALID.replace('fisheye = false', 'fisheye = false\nserial = "X1"\nexposure = 3.0')
    text += 'pose2sim_version = "0.9"\n'
    cams, meta = read_calibration(_write(tmp_path, text))
    assert len(cams) == 2 and meta["pose2sim_version"] == "0.9"


@needs_shared
def test_shared_real_rig_matches_cv2():
    cams = load_calibration(REAL)
    assert [c.name for c in cams] == ["cam_01", "cam_02", "cam_03", "cam_04"]
    rng = np.random.default_rng(0)
    X = rng.normal([0.0, 0.0, 1.0], 0.6, (200, 3))
    for cam in cams:
        assert cam.size == (1088, 1920)
        ref, _ = cv2.projectPoints(X, cam.rvec, cam.tvec, cam.K, cam.dist)
        np.testing.assert_allclose(cam.project(X), ref[:, 0], atol=1e-8)
        seen = cam.visible(X)
        assert 0 < seen.sum() < len(X)


@needs_shared
def test_shared_real_rig_round_trips(tmp_path):
    cams, meta = read_calibration(REAL)
    save_calibration(tmp_path / "c.toml", cams, meta)
    assert load_calibration(tmp_path / "c.toml") == cams


def test_project_jacobian_matches_finite_differences(tmp_path):
    cam = load_calibration(_write(tmp_path, VALID))[0]
    X = np.random.default_rng(2).normal([0, 0, 0], 0.5, (20, 3))
    uv, J = cam.project_jacobian(X)
    np.testing.assert_allclose(uv, cam.project(X))
    h = 1e-6
    for k in range(3):
        d = np.zeros(3)
        d[k] = h
        num = (cam.project(X + d) - cam.project(X - d)) / (2 * h)
        np.testing.assert_allclose(J[:, :, k], num, rtol=1e-6, atol=1e-4)


def test_rodrigues_matches_cv2():
    for r in np.random.default_rng(3).normal(0, 1.5, (20, 3)):
        ref, _ = cv2.Rodrigues(r)
        np.testing.assert_allclose(rodrigues_to_matrix(r), ref, atol=1e-12)
        np.testing.assert_allclose(rodrigues_to_matrix(matrix_to_rodrigues(ref)), ref, atol=1e-12)


def _replace(old, new, count=1):
    assert old in VALID
    return VALID.replace(old, new, count)


BAD = [
    ("syntax", _replace('size = [1280, 1024]', 'size = [1280, 1024'), 4, "not valid TOML"),
    ("missing key", _replace('translation = [0.5, -0.1, 4.0]\n', ''), 1, "missing the key 'translation'"),
    ("matrix ragged", _replace('[0.0, 0.0, 1.0]]', '[0.0, 1.0]]'), 4, "cam_1.matrix must be numbers of shape (3, 3)"),
    ("matrix 2x3", _replace(', [0.0, 0.0, 1.0]]', ']'), 4, "must have shape (3, 3) (got shape (2, 3))"),
    ("non-finite", _replace('[0.5, -0.1, 4.0]', '[0.5, nan, 4.0]'), 7, "cam_1.translation must be finite"),
    ("inf", _replace('1100.0, 0.0, 640.0', 'inf, 0.0, 640.0'), 4, "must be finite"),
    ("singular", _replace('1100.0, 0.0, 640.0', '0.0, 0.0, 640.0'), 4, "is singular"),
    ("negative focal", _replace('1100.0, 0.0, 640.0', '-1100.0, 0.0, 640.0'), 4, "focal lengths must be > 0"),
    ("bad last row", _replace('[0.0, 0.0, 1.0]]', '[0.0, 0.0, 2.0]]'), 4, "[0, 0, 1]"),
    ("rotation matrix", _replace('[0.1, -0.2, 0.3]', '[[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]'), 6,
     "cam_1.rotation must have shape (3,) (got shape (3, 3))"),
    ("rotation 2", _replace('[0.1, -0.2, 0.3]', '[0.1, -0.2]'), 6, "rotation must have shape (3,)"),
    ("rotation string", _replace('[0.1, -0.2, 0.3]', '"0.1 -0.2 0.3"'), 6, "rotation must be numbers"),
    ("bool in vector", _replace('[0.5, -0.1, 4.0]', '[0.5, true, 4.0]'), 7, "translation must be numbers"),
    ("distortions 6", _replace('[-0.1, 0.02, 0.001, -0.002]', '[-0.1, 0.02, 0.001, -0.002, 0, 0]'), 5,
     "distortions must have shape (4,) or (5,)"),
    ("size", _replace('size = [1280, 1024]', 'size = [1280, -1]'), 3, "two positive integers"),
    ("size fraction", _replace('size = [1280, 1024]', 'size = [1280.5, 1024]'), 3, "two positive integers"),
    ("fisheye", _replace('fisheye = false', 'fisheye = true'), 8, "fisheye cameras are not supported"),
    ("fisheye type", _replace('fisheye = false', 'fisheye = "no"'), 8, "must be true or false"),
    ("name type", _replace('name = "cam_1"', 'name = 3'), 2, "cam_1.name must be a non-empty string"),
    ("duplicate", _replace('name = "cam_2"', 'name = "cam_1"'), 11, "duplicate camera name 'cam_1'"),
    ("zero cameras", "[metadata]\nerror = 0.0\n", None, "at least one camera"),
    ("empty", "", None, "at least one camera"),
    ("not a table", "cam_1 = 3\n", None, "must be a camera table"),
    ("metadata scalar", 'metadata = 3\n' + VALID.split("[metadata]")[0], None, "metadata must be a table"),
]


@pytest.mark.parametrize("label,text,line,message", BAD, ids=[b[0] for b in BAD])
def test_rejections(tmp_path, label, text, line, message):
    path = _write(tmp_path, text)
    assert_rejects(read_calibration, path, line, message)


def test_unreadable_files(tmp_path):
    assert_unreadable(read_calibration, tmp_path, b"[cam_1]\nname = \"\xe9\"\n", "cannot read")


def test_save_rejects_bad_names(tmp_path):
    cam = load_calibration(_write(tmp_path, VALID))[0]
    with pytest.raises(InputError, match="unique"):
        calibration_toml([cam, cam])
    with pytest.raises(InputError, match="metadata"):
        save_calibration(tmp_path / "x.toml", [Camera("metadata", cam.size, cam.K, cam.dist, cam.rvec, cam.tvec)])
    assert not (tmp_path / "x.toml").exists()


def test_written_file_reads_with_the_toml_package_aniposelib_uses(tmp_path):
    toml = pytest.importorskip("toml")  # uiri/toml: what aniposelib and Pose2Sim load with
    cams = load_calibration(_write(tmp_path, VALID))
    doc = toml.loads(calibration_toml(cams, {"adjusted": False, "error": 0.0}))
    assert sorted(doc) == ["cam_1", "cam_2", "metadata"]
    for cam in cams:
        t = doc[cam.name]
        np.testing.assert_array_equal(t["matrix"], cam.K)
        np.testing.assert_array_equal(t["rotation"], cam.rvec)
        assert t["size"] == list(cam.size) and t["fisheye"] is False
