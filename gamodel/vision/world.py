"""The calibration's up axis and the tracker's Z-up frame.

The models stand along +Z (docs/models.md), but a lab's calibration may be Y-up (most animation
and OpenSim setups) or use any signed axis. :func:`detect_up` reads the up axis from the cameras
themselves: a camera is mounted upright, so its image "up" (-y of the camera frame, i.e. minus
the second row of R) points near the world's up; the signed world axis nearest their mean is the
up axis, refused as ambiguous when the cameras disagree. :func:`to_zup` rotates a rig into the
tracker's frame (``X_t = R_up X``); the outputs are rotated back with ``R_up^T``.

May import numpy and gamodel.vision.camera only.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from gamodel.errors import InputError
from gamodel.vision.camera import matrix_to_rodrigues, rodrigues_to_matrix

AXES = {"x": 0, "y": 1, "z": 2}
CHOICES = ("auto", "z", "y", "x", "-z", "-y", "-x")
MIN_AGREEMENT = 0.7  # cos of the largest angle (~45 deg) between the mean image-up and its axis


def axis_vector(axis: str) -> np.ndarray:
    """(3,) unit vector of a signed axis name such as "z" or "-y"."""
    v = np.zeros(3)
    v[AXES[axis[-1]]] = -1.0 if axis.startswith("-") else 1.0
    return v


def image_up(cams) -> np.ndarray:
    """(M, 3) world direction of each camera's image up (-y of the camera frame), unit."""
    return np.array([-rodrigues_to_matrix(c.rvec)[1] for c in cams])


def detect_up(cams) -> tuple[str, float]:
    """(signed axis name, agreement in [0, 1]) of the world's up from upright cameras; raises
    InputError naming --up when the cameras do not agree on one axis."""
    mean = image_up(cams).mean(axis=0)
    norm = float(np.linalg.norm(mean))
    k = int(np.argmax(np.abs(mean)))
    agreement = abs(mean[k]) / norm if norm > 0 else 0.0
    if norm < 0.5 or agreement < MIN_AGREEMENT:
        raise InputError("the cameras do not show which world axis is up (their image up "
                         f"directions average to {np.round(mean, 2).tolist()}); give it, e.g. "
                         "--up z or --up y", key="--up")
    return ("-" if mean[k] < 0 else "") + "xyz"[k], float(agreement)


def rotation_to_zup(axis: str) -> np.ndarray:
    """R_up (3, 3): the proper rotation taking the signed ``axis`` to +Z by the shortest arc
    (the identity for "z", a half turn about X for "-z")."""
    u, z = axis_vector(axis), np.array([0.0, 0.0, 1.0])
    c = float(u @ z)
    if c > 0.5:
        return np.eye(3)
    if c < -0.5:
        return np.diag([1.0, -1.0, -1.0])
    k = np.cross(u, z)  # unit: u is perpendicular to z here
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + K + K @ K  # Rodrigues for a quarter turn (sin 1, 1 - cos 1)


def to_zup(cams, R_up: np.ndarray) -> list:
    """The rig in the tracker's frame: world -> camera ``R_c R_up^T`` (the centres rotate by R_up)."""
    return [replace(c, rvec=matrix_to_rodrigues(rodrigues_to_matrix(c.rvec) @ R_up.T)) for c in cams]


def resolve_up(choice: str, cams) -> dict:
    """report.json's ``up``: the axis used, how it was chosen and R_up (row-major, 3x3).
    ``choice``: "auto" (detected from the cameras) or a signed axis name."""
    if choice not in CHOICES:
        raise InputError(f"must be one of {', '.join(CHOICES)} (got {choice!r})", key="--up")
    axis, how, agreement = choice, "given", None
    if choice == "auto":
        axis, agreement = detect_up(cams)
        how = "detected from the cameras' image up"
    out = {"axis": axis, "how": how, "R_up": rotation_to_zup(axis).tolist()}
    if agreement is not None:
        out["agreement"] = round(agreement, 3)
    return out


class WorldModule:
    """A generated model module seen from the calibration's world: markers_batch and
    joints_batch (also of its ``c`` backend) rotated back by R_up^T; everything else is the
    module's. What the run folder and gamodel.api read, so that markers.csv is in the user's
    frame while the tracker works in its Z-up frame."""

    def __init__(self, module, R_up: np.ndarray):
        self._inner, self._R = module, np.asarray(R_up, float)
        backend = getattr(module, "c", None)
        self.c = WorldModule(backend, R_up) if backend is not None else None

    def __getattr__(self, name):
        return getattr(self._inner, name)

    def markers_batch(self, Q, p=None) -> np.ndarray:
        return self._inner.markers_batch(Q, p) @ self._R

    def joints_batch(self, Q, p=None) -> np.ndarray:
        return self._inner.joints_batch(Q, p) @ self._R

    def markers(self, q, p=None) -> np.ndarray:
        return self._inner.markers(q, p) @ self._R

    def joints(self, q, p=None) -> np.ndarray:
        return self._inner.joints(q, p) @ self._R
