"""The camera projection, derived once: OpenCV pinhole + radial-tangential distortion and dp/dX.

This is the only place the projection formula is written. Its kernels are printed into every
model's C (``project``, ``project_jacobian``) and into ``gamodel/vision/projection_kernels.py``,
which :mod:`gamodel.vision.projection` runs on numpy arrays; so the Python and C backends cannot drift.

Inputs are the packed camera row ``cam<k>`` (``fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9,
row-major), t (3)``) and the world point ``X<k>``. Outputs: ``u, v`` pixels, then (Jacobian kernel
only) ``d(u, v)/dX`` row-major (2, 3). Skew is ignored, as ``cv2.projectPoints`` does.

The Jacobian is the product of two forward-mode passes (:class:`codegen.derive.Dual`): world point
-> normalised image point ``(x, y)`` with three tangents, then ``(x, y)`` -> pixels with two.
Differentiating the distortion with respect to ``(x, y)`` rather than ``X`` keeps two tangents
through its polynomial instead of three, which is what a hand derivation would exploit too.
"""

from __future__ import annotations

from pathlib import Path

import symengine as se

from codegen.derive import Dual, Kernel, kernel

SOURCE = Path(__file__)
N_PACKED = 21
CAM = [se.Symbol(f"cam{k}") for k in range(N_PACKED)]
X = [se.Symbol(f"X{k}") for k in range(3)]


def pixels(x, y, cam):
    """Distortion and intrinsics: normalised ``(x, y)`` -> ``(u, v)`` (any scalar or Dual type)."""
    fx, fy, cx, cy, k1, k2, p1, p2, k3 = cam[:9]
    r2 = x * x + y * y
    radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    return fx * xd + cx, fy * yd + cy


def normalised(point, cam):
    """World point -> normalised image point ``(x, y) = (X_c / Z_c, Y_c / Z_c)``, ``X_c = R X + t``."""
    R, t = cam[9:18], cam[18:21]
    xc, yc, zc = (sum((R[3 * i + j] * point[j] for j in range(3)), t[i]) for i in range(3))
    return xc / zc, yc / zc


def _world_duals():
    """The world point as duals with one tangent per coordinate."""
    return [Dual(X[j], {j: se.Integer(1)}) for j in range(3)]


def _jacobian_rows(uv, xy) -> list:
    """Chain rule: d(u, v)/dX = d(u, v)/d(x, y) @ d(x, y)/dX, row-major (2, 3)."""
    return [sum((w.d.get(a, 0) * xy[a].d.get(j, 0) for a in range(2)), se.Integer(0))
            for w in uv for j in range(3)]


def kernels() -> dict:
    """{"project": (u, v), "project_jacobian": (u, v, dudX (3), dvdX (3))} after one cse each."""
    xy = normalised(_world_duals(), CAM)
    inner = [Dual(c.v, {a: se.Integer(1)}) for a, c in enumerate(xy)]
    uv = pixels(inner[0], inner[1], CAM)
    values = [w.v for w in uv]
    return {"project": kernel("project", list(enumerate(values))),
            "project_jacobian": kernel("project_jacobian", list(enumerate(values + _jacobian_rows(uv, xy))))}


def source_sha256() -> str:
    """sha256 of this file: the source named in the header of the Python projection kernels."""
    import hashlib
    return hashlib.sha256(SOURCE.read_bytes()).hexdigest()


__all__ = ["CAM", "Kernel", "N_PACKED", "X", "kernels", "normalised", "pixels", "source_sha256"]
