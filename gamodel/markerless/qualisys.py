"""Qualisys ``.qca.txt`` calibrations (what Pose2Sim's users export from QTM) as Cameras.

The conversion is Pose2Sim's (Pose2Sim.calibration.calib_qca_fun), so that a session
calibrated that way reads the same here as in Pose2Sim: the intrinsics in QTM's sub-pixel units
divided by 64 (the distortion coefficients too, as Pose2Sim does), the principal point made
relative to the video field of view's corner, image size from ``fov_video``; the ``transform``
rows r_ij give the world -> QTM-camera rotation M and the camera position (mm), turned into
OpenCV's camera (x right, y down: a half turn about the camera's x axis), R = Rx(pi) M and
t = -R position. Only video cameras (``model`` "none" or containing "video") are kept, in
natural name order. tests/test_markerless_track.py checks the result against the TOML Pose2Sim
wrote from the same file.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from gamodel.errors import InputError
from gamodel.vision.camera import Camera, matrix_to_rodrigues

QTM_SUBPIXELS = 64.0
HALF_TURN_X = np.diag([1.0, -1.0, -1.0])


def is_qca(path) -> bool:
    return str(path).lower().endswith(".qca.txt")


def read_qca(path) -> list[Camera]:
    """The video cameras of a .qca.txt file (module docstring)."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as err:
        raise InputError(f"not a Qualisys calibration XML ({err})", file=str(path)) from None
    tags = root.findall("cameras/camera")
    cams = [_camera(path, i, t) for i, t in enumerate(tags) if _is_video(t)]
    if not cams:
        raise InputError("holds no video camera (cameras/camera with model none or video)",
                         file=str(path))
    return sorted(cams, key=lambda c: _natural(c.name))


def _is_video(tag) -> bool:
    model = tag.attrib.get("model", "").lower()
    return "video" in model or "none" in model


def _natural(name: str):
    import re
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name)]


def _numbers(path, i: int, tag, child: str, keys) -> list[float]:
    node = tag.find(child)
    try:
        return [float(node.attrib[k]) for k in keys]
    except (AttributeError, KeyError, ValueError):
        raise InputError(f"needs numbers {', '.join(keys)}", file=str(path),
                         key=f"cameras/camera[{i}]/{child}") from None


def _camera(path, i: int, tag) -> Camera:
    left, top, right, bottom = _numbers(path, i, tag, "fov_video",
                                        ("left", "top", "right", "bottom"))
    fu, fv, cu, cv, k1, k2, p1, p2 = (v / QTM_SUBPIXELS for v in _numbers(
        path, i, tag, "intrinsic", ("focalLengthU", "focalLengthV", "centerPointU",
                                    "centerPointV", "radialDistortion1", "radialDistortion2",
                                    "tangentalDistortion1", "tangentalDistortion2")))
    K = np.array([[fu, 0.0, cu - left], [0.0, fv, cv - top], [0.0, 0.0, 1.0]])
    t = _numbers(path, i, tag, "transform", ("x", "y", "z", *(f"r{a}{b}" for a in "123"
                                                             for b in "123")))
    M, position = np.array(t[3:]).reshape(3, 3), np.array(t[:3]) / 1000.0
    R = HALF_TURN_X @ M
    return Camera(tag.attrib.get("serial", f"cam{i + 1}"), (right - left + 1, bottom - top + 1),
                  K, [k1, k2, p1, p2], matrix_to_rodrigues(R), -R @ position)
