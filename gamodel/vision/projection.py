"""OpenCV pinhole + radial-tangential projection on packed camera rows (numpy).

A packed camera row (21,) is ``fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3)``;
``X_c = R X + t`` maps world to camera coordinates (metres). Pixel coordinates follow OpenCV:
origin at the centre of the top-left pixel, u right, v down. Skew is ignored, as
``cv2.projectPoints`` does. Not OpenCV because it is a test-only dependency here and the tracker
needs the derivative dp/dX, which cv2 only offers with respect to its own parameters.

The formula and its derivative are not written here: they are derived once in codegen.projection
and printed into :mod:`.projection_kernels` (and into every generated C module), so the Python and
C measurement functions compute the same thing.
"""

from __future__ import annotations

import numpy as np

from gamodel.vision import projection_kernels as _kernels

N_PACKED = _kernels.N_PACKED


def split(cam: np.ndarray):
    """Unpack a camera row into (fx, fy, cx, cy), (k1, k2, p1, p2, k3), R (3,3), t (3,)."""
    cam = np.asarray(cam, dtype=float)
    return cam[0:4], cam[4:9], cam[9:18].reshape(3, 3), cam[18:21]


def to_camera(X: np.ndarray, cam: np.ndarray) -> np.ndarray:
    """World points (..., 3) -> camera-frame points (..., 3), metres."""
    _, _, R, t = split(cam)
    return np.asarray(X, dtype=float) @ R.T + t


def _run(kernel, n_out: int, X, cam) -> np.ndarray:
    """One printed kernel on world points X (..., 3): its outputs stacked last, (..., n_out).
    cam: a packed row (21,), or a list of 21 parameters each a float or a column (K,) for
    points X (K, 3) seen by different cameras (:func:`undistort_rows`)."""
    X = np.asarray(X, dtype=float)
    out = np.empty(X.shape[:-1] + (n_out,))
    # Transposed views (cheap): X.T[j] is coordinate j and out.T[k] output k, both with the point
    # axes reversed alike, which an elementwise kernel does not mind.
    kernel(X.T, cam if isinstance(cam, list) else np.asarray(cam, dtype=float).tolist(), out.T)
    return out


def project(X: np.ndarray, cam: np.ndarray) -> np.ndarray:
    """Project world points X (..., 3) in metres to pixels (..., 2) through one packed camera."""
    return _run(_kernels.project, 2, X, cam)


def depth(X: np.ndarray, cam: np.ndarray) -> np.ndarray:
    """Camera-frame depth Z_c (...,) in metres; <= 0 means behind the camera."""
    return to_camera(X, cam)[..., 2]


def project_jacobian(X: np.ndarray, cam: np.ndarray):
    """Pixels and their derivative wrt the world point.

    X: (N, 3) metres. Returns uv (N, 2) pixels and dudX (N, 2, 3) pixels per metre.
    """
    out = _run(_kernels.project_jacobian, 8, X, cam)
    return out[..., :2], out[..., 2:].reshape(out.shape[:-1] + (2, 3))


def undistort(uv: np.ndarray, cam: np.ndarray, iterations: int = 20) -> np.ndarray:
    """Pixels (N, 2) -> ideal normalised image coordinates (N, 2) (x = X_c/Z_c, y = Y_c/Z_c).

    Newton iterations on the distortion map (more accurate than OpenCV's fixed-point scheme for
    strong distortion), up to ``iterations``, until no coordinate moves by more than 1e-15;
    exact for zero distortion.
    """
    (fx, fy, cx, cy), dist, _, _ = split(cam)
    uv = np.asarray(uv, dtype=float)
    target = np.stack([(uv[..., 0] - cx) / fx, (uv[..., 1] - cy) / fy], -1)
    xy = target.copy()
    if not np.any(dist):
        return xy
    unit = _unit_camera(dist)
    for _ in range(iterations):
        step = _newton_step(xy, target, unit)
        xy = xy - step
        if not np.any(np.abs(step) > 1e-15):  # converged (quadratically): more steps move nothing
            break
    return xy


def undistort_rows(uv: np.ndarray, cams: np.ndarray, iterations: int = 20) -> np.ndarray:
    """:func:`undistort` of points seen by different cameras in one Newton iteration: pixels
    uv (K, 2), each row through its own packed camera cams (K, 21) -> ideal normalised
    coordinates (K, 2). The printed kernels are elementwise, so each camera parameter may be a
    (K,) column: one pass over a frame's detections of every camera instead of one per camera
    (the kernels' cost on a handful of points is their ~130 numpy calls, not the points)."""
    uv, cams = np.asarray(uv, dtype=float), np.atleast_2d(np.asarray(cams, dtype=float))
    target = np.stack([(uv[:, 0] - cams[:, 2]) / cams[:, 0], (uv[:, 1] - cams[:, 3]) / cams[:, 1]], -1)
    xy = target.copy()
    distorted = np.any(cams[:, 4:9] != 0, axis=1)
    if not distorted.any():
        return xy
    unit = [np.asarray(c) for c in _unit_camera(np.zeros(5))]
    unit[4:9] = list(cams[distorted, 4:9].T)  # per-row distortion; fx = fy = 1, R = I, t = 0
    xy_d, t_d = xy[distorted], target[distorted]
    for _ in range(iterations):
        step = _newton_step(xy_d, t_d, unit)
        xy_d = xy_d - step
        if not np.any(np.abs(step) > 1e-15):
            break
    xy[distorted] = xy_d
    return xy


def _unit_camera(dist) -> np.ndarray:
    """fx = fy = 1, centre 0, R = I, t = 0, the given distortion: its pixels of the point (x, y, 1)
    are the distorted normalised coordinates of (x, y)."""
    return np.concatenate([[1.0, 1.0, 0.0, 0.0], dist, np.eye(3).ravel(), np.zeros(3)])


def _newton_step(xy, target, unit):
    """One Newton step on distort(xy) = target; at Z = 1 through the unit camera the first two
    columns of dp/dX are the derivative of the distortion wrt (x, y)."""
    uv, D = project_jacobian(np.concatenate([xy, np.ones(xy.shape[:-1] + (1,))], -1), unit)
    return np.linalg.solve(D[..., :2], (uv - target)[..., None])[..., 0]
