"""Joint-centre truth from real markers: the rules against independent constructions."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gamodel.data.sim import keypoint_truth as kt
from gamodel.errors import InputError

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"


def _pose(seed=0):
    return Rotation.random(random_state=seed).as_matrix(), np.array([0.3, -1.2, 0.9])


def test_harrington_in_the_pelvis_frame():
    # a pelvis built in Harrington's own frame (x anterior, y up, z right), then moved rigidly:
    # the centres must be the regression's numbers in that frame, moved the same way
    R, t = _pose(1)
    pw, pd = 0.24, 0.15
    lasi, rasi = np.array([0, 0, -pw / 2]), np.array([0, 0, pw / 2])
    lpsi, rpsi = np.array([-pd, 0, -0.05]), np.array([-pd, 0, 0.05])  # PSIS in the x-z plane
    world = [(R @ p + t)[None] for p in (lasi, rasi, lpsi, rpsi)]
    left, right = kt.harrington_hips(*world)
    x = -0.24 * pd * 1000 - 9.9
    y = -0.30 * pw * 1000 - 10.9
    z = 0.33 * pw * 1000 + 7.3
    assert np.allclose(left[0], R @ (np.array([x, y, -z]) / 1000) + t, atol=1e-9)
    assert np.allclose(right[0], R @ (np.array([x, y, z]) / 1000) + t, atol=1e-9)


def test_chord_rule_constraints():
    rng = np.random.default_rng(3)
    J = rng.normal(size=(50, 3))
    M = J + rng.normal(size=(50, 3)) * 0.4
    W = (J + M) / 2 + rng.normal(size=(50, 3)) * 0.1
    d = 0.057
    C = kt.chord(J, W, M, d)
    assert np.allclose(np.linalg.norm(C - M, axis=1), d)
    assert np.allclose(np.sum((C - J) * (C - M), axis=1), 0, atol=1e-12)
    n = np.cross(J - M, W - M)
    assert np.allclose(np.sum((C - M) * n, axis=1), 0, atol=1e-12)  # in the plane J, W, M
    # on the far side of the line JM from the wand
    side_c = np.sum(np.cross(J - M, C - M) * n, axis=1)
    assert (side_c < 0).all()


def test_layout_slots_are_the_detector_orders():
    layouts = pytest.importorskip("gamodel.markerless.layouts")
    for name, slot in kt.BODY_25B_INDEX.items():
        assert layouts.BODY_25B[slot] == name
    for name, slot in kt.COCO_17_INDEX.items():
        assert layouts.COCO_17[slot] == name
    assert len(layouts.BODY_25B) == kt.BODY_25B_SIZE
    assert set(kt.JOINTS) == set(kt.BODY_25B_INDEX)


def test_pairs_are_left_right():
    for a, b in kt.PAIRS:
        assert kt.JOINTS[a][0] == "L" and kt.JOINTS[b] == "R" + kt.JOINTS[a][1:]


def test_unknown_marker_set_is_an_input_error():
    with pytest.raises(InputError, match="recording"):
        kt.marker_set(["A", "B", "C"])


def test_projection_marks_unseen_joints():
    from gamodel.vision.camera import look_at_camera
    cam = look_at_camera("c", (4.0, 0.0, 1.0), (0.0, 0.0, 1.0))
    X = np.array([[[0.0, 0.0, 1.0], [8.0, 0.0, 1.0], [np.nan, 0, 0]]])  # ahead, behind, missing
    uv, depth = kt.project_joints([cam], X)
    assert np.allclose(uv[0, 0, 0], cam.project(X[0, :1])[0]) and np.isclose(depth[0, 0, 0], 4.0)
    assert np.isnan(uv[0, 0, 1:]).all() and np.isnan(depth[0, 0, 1:]).all()


@pytest.mark.skipif(not (SHARED / "mocap").is_dir(), reason="../shared/data absent")
@pytest.mark.parametrize("file", ["CMU_135_02_karate.c3d", "ktk_tennis_serve.c3d"])
def test_real_joint_centres_are_anatomical(file):
    from gamodel.data.render import load_recording
    labels, points, _, _ = load_recording(SHARED / "mocap" / file)
    points = points[:400]
    X = kt.joint_centres(labels, points)
    j = {n: X[:, i] for i, n in enumerate(kt.JOINTS)}
    get = {lab.split(":")[-1]: points[:, i] for i, lab in enumerate(labels)}
    hips = np.linalg.norm(j["LHip"] - j["RHip"], axis=1)
    assert 0.12 < hips.mean() < 0.26  # adult inter-hip-centre distances
    for s in "LR":
        thigh = np.linalg.norm(j[s + "Hip"] - j[s + "Knee"], axis=1)
        assert 0.33 < thigh.mean() < 0.50 and thigh.std() / thigh.mean() < 0.05
        # the knee centre lies medial of the lateral knee marker: nearer the body's midline
        mid = (j["LHip"] + j["RHip"]) / 2
        inner = np.linalg.norm((j[s + "Knee"] - mid)[:, :2], axis=1)
        outer = np.linalg.norm((get[s + "KNE"] - mid)[:, :2], axis=1)
        assert np.mean(inner < outer) > 0.9
        wrist = (get[s + "WRA"] + get[s + "WRB"]) / 2
        assert np.allclose(j[s + "Wrist"], wrist)
        assert np.allclose(j[s + "Elbow"], get[s + "ELB"])  # the lateral marker (docstring)
