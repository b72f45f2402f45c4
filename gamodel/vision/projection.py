"""OpenCV pinhole + radial-tangential projection on packed camera rows (numpy).

A packed camera row (21,) is ``fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9, row-major), t (3)``;
``X_c = R X + t`` maps world to camera coordinates (metres). Pixel coordinates follow OpenCV:
origin at the centre of the top-left pixel, u right, v down. Skew is ignored, as
``cv2.projectPoints`` does. Hand-written because OpenCV is a test-only dependency here and the
tracker needs the derivative dp/dX, which cv2 only offers with respect to its own parameters.
"""

from __future__ import annotations

import numpy as np

N_PACKED = 21


def split(cam: np.ndarray):
    """Unpack a camera row into (fx, fy, cx, cy), (k1, k2, p1, p2, k3), R (3,3), t (3,)."""
    cam = np.asarray(cam, dtype=float)
    return cam[0:4], cam[4:9], cam[9:18].reshape(3, 3), cam[18:21]


def to_camera(X: np.ndarray, cam: np.ndarray) -> np.ndarray:
    """World points (..., 3) -> camera-frame points (..., 3), metres."""
    _, _, R, t = split(cam)
    return np.asarray(X, dtype=float) @ R.T + t


def _distort(x, y, dist):
    k1, k2, p1, p2, k3 = dist
    r2 = x * x + y * y
    radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
    return xd, yd


def project(X: np.ndarray, cam: np.ndarray) -> np.ndarray:
    """Project world points X (..., 3) in metres to pixels (..., 2) through one packed camera."""
    (fx, fy, cx, cy), dist, _, _ = split(cam)
    Xc = to_camera(X, cam)
    xd, yd = _distort(Xc[..., 0] / Xc[..., 2], Xc[..., 1] / Xc[..., 2], dist)
    return np.stack([fx * xd + cx, fy * yd + cy], axis=-1)


def depth(X: np.ndarray, cam: np.ndarray) -> np.ndarray:
    """Camera-frame depth Z_c (...,) in metres; <= 0 means behind the camera."""
    return to_camera(X, cam)[..., 2]


def project_jacobian(X: np.ndarray, cam: np.ndarray):
    """Pixels and their derivative wrt the world point.

    X: (N, 3) metres. Returns uv (N, 2) pixels and dudX (N, 2, 3) pixels per metre.
    """
    (fx, fy, cx, cy), (k1, k2, p1, p2, k3), R, _ = split(cam)
    Xc = to_camera(X, cam)
    iz = 1.0 / Xc[..., 2]
    x, y = Xc[..., 0] * iz, Xc[..., 1] * iz
    r2 = x * x + y * y
    radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
    drad = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2)  # d radial / d r2
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
    # d(xd, yd)/d(x, y)
    a = radial + 2.0 * x * x * drad + 2.0 * p1 * y + 6.0 * p2 * x
    b = 2.0 * x * y * drad + 2.0 * p1 * x + 2.0 * p2 * y
    d = radial + 2.0 * y * y * drad + 6.0 * p1 * y + 2.0 * p2 * x
    D = np.stack([np.stack([fx * a, fx * b], -1), np.stack([fy * b, fy * d], -1)], -2)
    # d(x, y)/d Xc
    zeros = np.zeros_like(x)
    P = np.stack([np.stack([iz, zeros, -x * iz], -1), np.stack([zeros, iz, -y * iz], -1)], -2)
    uv = np.stack([fx * xd + cx, fy * yd + cy], axis=-1)
    return uv, D @ P @ R


def undistort(uv: np.ndarray, cam: np.ndarray, iterations: int = 20) -> np.ndarray:
    """Pixels (N, 2) -> ideal normalised image coordinates (N, 2) (x = X_c/Z_c, y = Y_c/Z_c).

    Newton iterations on the distortion map (more accurate than OpenCV's fixed-point scheme for
    strong distortion); exact for zero distortion.
    """
    (fx, fy, cx, cy), dist, _, _ = split(cam)
    uv = np.asarray(uv, dtype=float)
    target = np.stack([(uv[..., 0] - cx) / fx, (uv[..., 1] - cy) / fy], -1)
    xy = target.copy()
    if not np.any(dist):
        return xy
    for _ in range(iterations):
        xy = xy - _newton_step(xy, target, dist)
    return xy


def _newton_step(xy, target, dist):
    eps = 1e-7
    x, y = xy[..., 0], xy[..., 1]
    fxd, fyd = _distort(x, y, dist)
    r = np.stack([fxd, fyd], -1) - target
    ax, ay = _distort(x + eps, y, dist)
    bx, by = _distort(x, y + eps, dist)
    J = np.stack([np.stack([(ax - fxd) / eps, (bx - fxd) / eps], -1),
                  np.stack([(ay - fyd) / eps, (by - fyd) / eps], -1)], -2)
    return np.linalg.solve(J, r[..., None])[..., 0]
