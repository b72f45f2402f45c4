"""Camera object, packing, ring rig geometry and visibility."""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np
import pytest

from gamodel.vision.camera import Camera, look_at_camera, pack_cameras, require_visible, ring_rig
from gamodel.errors import InputError


def test_ring_rig_sees_look_at_at_image_centre():
    target = np.array([0.3, -0.2, 0.9])
    cams = ring_rig(5, radius=4.0, height=2.2, look_at=target, size=(1280, 1024), fov_deg=60.0)
    assert [c.name for c in cams] == [f"cam_{i}" for i in range(1, 6)]
    for i, cam in enumerate(cams):
        np.testing.assert_allclose(cam.project(target[None])[0], [639.5, 511.5], atol=1e-9)
        phi = 2 * np.pi * i / 5
        np.testing.assert_allclose(cam.centre, [0.3 + 4 * np.cos(phi), -0.2 + 4 * np.sin(phi), 2.2], atol=1e-12)
        R = cam.R
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)


def test_ring_rig_has_no_roll_and_v_points_down():
    for cam in ring_rig(4, 3.0, 1.0, (0, 0, 1.0)):
        up = cam.project(np.array([[0, 0, 1.5]]))[0]
        centre = cam.project(np.array([[0, 0, 1.0]]))[0]
        assert up[1] < centre[1] - 10  # higher in the world = smaller v
        assert up[0] == pytest.approx(centre[0], abs=1e-9)  # world vertical stays vertical
        # image x axis is horizontal in the world
        assert cam.R[0, 2] == pytest.approx(0.0, abs=1e-12)


def test_ring_rig_field_of_view_and_cv2():
    cam = ring_rig(1, 5.0, 1.0, (0, 0, 1.0), size=(1000, 800), fov_deg=90.0)[0]
    assert cam.K[0, 0] == pytest.approx(500.0)  # horizontal fov: f = (w/2) / tan(45 deg)
    # a point at 45 degrees to the right lands on the right edge (x/z = 1)
    right = cam.centre + 3.0 * (cam.R[2] + cam.R[0])  # camera rows: R[0] = image x, R[2] = optical axis
    np.testing.assert_allclose(cam.project(right[None])[0], [499.5 + 500.0, 399.5], atol=1e-9)
    X = np.random.default_rng(0).normal([0, 0, 1], 0.5, (30, 3))
    ref, _ = cv2.projectPoints(X, cam.rvec, cam.tvec, cam.K, cam.dist)
    np.testing.assert_allclose(cam.project(X), ref[:, 0], atol=1e-9)


def test_ring_rig_rejections():
    with pytest.raises(InputError):
        ring_rig(0, 3.0, 1.0)
    with pytest.raises(InputError):
        ring_rig(3, -1.0, 1.0)
    with pytest.raises(InputError, match="distinct names"):
        ring_rig(2, 3.0, 1.0, names=["a", "a"])
    with pytest.raises(InputError, match="straight up or down"):
        look_at_camera("top", [0, 0, 5], [0, 0, 0])


def test_visible_front_back_bounds():
    cam = ring_rig(1, 4.0, 1.0, (0, 0, 1.0), size=(640, 480))[0]
    behind = 2 * cam.centre - np.array([0, 0, 1.0])  # mirror of the target through the camera
    beside = np.array([0.0, 40.0, 1.0])  # far outside the field of view
    edge_in = cam.centre + 4.0 * (np.tan(np.radians(29.9)) * cam.R[0] + cam.R[2])
    edge_out = cam.centre + 4.0 * (np.tan(np.radians(30.1)) * cam.R[0] + cam.R[2])
    vis = cam.visible(np.array([[0, 0, 1.0], behind, beside, edge_in, edge_out, cam.centre]))
    assert vis.tolist() == [True, False, False, True, False, False]


def test_visible_rejects_points_folded_back_by_distortion():
    base = ring_rig(1, 4.0, 1.0, (0, 0, 1.0), size=(640, 480))[0]
    cam = Camera("d", base.size, base.K, [-0.2, 0.0, 0.0, 0.0, 0.0], base.rvec, base.tvec)
    far = cam.centre + 1.0 * (2.3 * cam.R[0] + cam.R[2])  # x/z = 2.3: beyond the lens's fold
    uv = cam.project(far[None])[0]
    assert 0 <= uv[0] < 640 and 0 <= uv[1] < 480  # the raw model folds it into the image
    assert not cam.visible(far[None])[0]
    assert cam.visible(np.array([[0, 0, 1.0]]))[0]


def test_packed_layout_and_pack_cameras():
    cams = ring_rig(3, 4.0, 2.0, (0, 0, 1.0))
    packed = pack_cameras(cams)
    assert packed.shape == (3, 21) and packed.dtype == np.float64
    c = cams[1]
    np.testing.assert_array_equal(packed[1, :4], [c.K[0, 0], c.K[1, 1], c.K[0, 2], c.K[1, 2]])
    np.testing.assert_array_equal(packed[1, 9:18].reshape(3, 3), c.R)
    np.testing.assert_array_equal(packed[1, 18:], c.tvec)
    assert pack_cameras(packed) is not None and pack_cameras([]).shape == (0, 21)
    with pytest.raises(ValueError):
        pack_cameras(np.zeros((2, 20)))


def test_camera_is_frozen_equal_and_hashable():
    a = ring_rig(2, 4.0, 2.0)[0]
    b = Camera(a.name, a.size, a.K.copy(), a.dist.copy(), a.rvec.copy(), a.tvec.copy())
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1
    assert a != dataclasses.replace(a, name="other")
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.name = "x"
    with pytest.raises(ValueError):
        a.K[0, 0] = 1.0


def test_require_visible_names_the_blind_camera():
    cams = ring_rig(3, 4.0, 1.0, (0, 0, 1.0))
    away = look_at_camera("away", [0, -4.0, 1.0], [0, -8.0, 1.0])
    volume = np.random.default_rng(0).uniform([-0.5, -0.5, 0.0], [0.5, 0.5, 2.0], (100, 3))
    require_visible(cams, volume)
    with pytest.raises(InputError, match="camera away sees none"):
        require_visible(cams + [away], volume, file="calib.toml")
