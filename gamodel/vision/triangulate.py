"""Multi-view linear (DLT) triangulation and epipolar geometry on packed camera rows.

Cameras are packed rows (21,) as in :mod:`gamodel.vision.projection`
(``fx, fy, cx, cy, k1, k2, p1, p2, k3, R (9), t (3)``, ``X_c = R X + t``). Pixels are first
undistorted to ideal normalised coordinates ``x = X_c / Z_c``, ``y = Y_c / Z_c``, so the
normalised projection matrix of a camera is simply ``[R | t]`` (3, 4). Each view contributes
the two DLT rows ``x P_3 - P_1`` and ``y P_3 - P_2``; the point is the right singular vector of
the stacked (2K, 4) system with the smallest singular value (batched ``numpy.linalg.svd``).
A view is dropped from a set by giving it weight 0 (its rows vanish), which lets one batched
call triangulate sets that use different cameras.

Optional ``iterations`` re-weight each view's rows by ``1 / (P_3 X)`` (the current depth), which
turns the algebraic error into the reprojection error in normalised units (iteratively
re-weighted DLT); 0 gives the plain DLT of ``cv2.triangulatePoints``.
"""

from __future__ import annotations

import numpy as np

from gamodel.vision.projection import project, split, undistort

__all__ = ["camera_centres", "normalised_projections", "triangulate_normalised", "triangulate_lsq",
           "TupleScorer",
           "triangulate", "triangulate_batch", "reprojection_residuals",
           "essential_matrix", "fundamental_matrix", "epipolar_distance",
           "epipolar_distance_ideal", "ideal_pixels"]


def camera_centres(cams: np.ndarray) -> np.ndarray:
    """Camera centres (M, 3) in metres (``C = -R^T t``) of packed rows (M, 21)."""
    cams = np.atleast_2d(np.asarray(cams, dtype=float))
    R = cams[:, 9:18].reshape(-1, 3, 3)
    return -np.einsum("mji,mj->mi", R, cams[:, 18:21])


def normalised_projections(cams: np.ndarray) -> np.ndarray:
    """Normalised projection matrices ``[R | t]`` (M, 3, 4) of packed rows (M, 21)."""
    cams = np.atleast_2d(np.asarray(cams, dtype=float))
    return np.concatenate([cams[:, 9:18].reshape(-1, 3, 3), cams[:, 18:21, None]], axis=2)


def _dlt_rows(xy: np.ndarray, P: np.ndarray) -> np.ndarray:
    """DLT rows (..., K, 2, 4) from normalised points xy (..., K, 2) and P (..., K, 3, 4)."""
    return xy[..., :, None] * P[..., 2:3, :] - P[..., 0:2, :]


def triangulate_normalised(xy: np.ndarray, P: np.ndarray, weights: np.ndarray | None = None,
                           iterations: int = 0) -> np.ndarray:
    """Triangulate point sets from ideal normalised coordinates.

    xy (..., K, 2); P (K, 3, 4) or (..., K, 3, 4) normalised projection matrices; weights
    (..., K) per-view weights (0 = view unused), default all 1. Returns X (..., 3) metres; a set
    with fewer than two usable views gives an arbitrary (but finite or NaN) point.
    """
    xy = np.asarray(xy, dtype=float)
    P = np.broadcast_to(np.asarray(P, dtype=float), xy.shape[:-1] + (3, 4))
    w = np.ones(xy.shape[:-1]) if weights is None else np.asarray(weights, dtype=float)
    rows = _dlt_rows(xy, P)
    X = _solve_rows(rows, w)
    for _ in range(iterations):
        z = np.einsum("...kj,...j->...k", P[..., 2, :], np.concatenate([X, np.ones_like(X[..., :1])], -1))
        safe = np.where(np.abs(z) > 1e-12, z, 1.0)
        X = _solve_rows(rows, w / np.abs(safe))
    return X


def triangulate_lsq(xy: np.ndarray, P: np.ndarray, weights: np.ndarray,
                    check: bool = True) -> np.ndarray:
    """Fast inhomogeneous DLT: the same rows with ``X_h = (X, 1)``, solved in closed form.

    xy (U, K, 2) normalised points, P (K, 3, 4), weights (U, K) (0 = view unused). Minimises
    ``sum w^2 |A [X; 1]|^2`` through the 3x3 normal equations (one batched solve, a relative
    ridge of 1e-12 keeps degenerate sets finite), for the association's many small sets.
    Sets with fewer than two views are NaN (``check=False``: the caller guarantees two views).
    Returns X (U, 3) metres.
    """
    w = np.asarray(weights, dtype=float)
    if w.shape[0] == 0:
        return np.zeros((0, 3))
    rows = _dlt_rows(np.asarray(xy, dtype=float), P[None]) * w[..., None, None]
    A = rows.reshape(rows.shape[0], -1, 4)
    At = A[..., :3].transpose(0, 2, 1)
    G = At @ A[..., :3]
    G.reshape(-1, 9)[:, ::4] += 1e-12 * np.einsum("uii->u", G)[:, None]  # relative ridge
    X = -np.linalg.solve(G, At @ A[..., 3:4])[..., 0]
    if check:
        X[(w > 0).sum(axis=1) < 2] = np.nan
    return X


def _solve_rows(rows: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Null vector of the weighted rows (..., K, 2, 4) -> inhomogeneous points (..., 3)."""
    A = (rows * w[..., None, None]).reshape(rows.shape[:-3] + (-1, 4))
    scale = np.linalg.norm(A, axis=-1, keepdims=True).max(axis=-2, keepdims=True)
    A = A / np.where(scale > 0, scale, 1.0)
    _, _, vt = np.linalg.svd(A, full_matrices=False)
    h = vt[..., -1, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        return h[..., :3] / h[..., 3:4]


def reprojection_residuals(X: np.ndarray, uv: np.ndarray, cams: np.ndarray) -> np.ndarray:
    """Pixel distances (T, K) between X (T, 3) reprojected into cams (K, 21) and uv (T, K, 2)."""
    X, uv = np.asarray(X, dtype=float), np.asarray(uv, dtype=float)
    out = np.empty(uv.shape[:2])
    for k, cam in enumerate(np.atleast_2d(cams)):
        out[:, k] = np.linalg.norm(project(X, cam) - uv[:, k], axis=-1)
    return out


def triangulate_batch(uv: np.ndarray, cams: np.ndarray, mask: np.ndarray | None = None,
                      iterations: int = 0):
    """Triangulate T candidate sets observed in the same K cameras.

    uv (T, K, 2) pixels; cams (K, 21) packed; mask (T, K) bool (views used by each set,
    default all). Returns X (T, 3) metres (NaN where a set has fewer than 2 views) and
    residuals_px (T, K) reprojection distances (NaN for unused views).
    """
    uv = np.asarray(uv, dtype=float)
    cams = np.atleast_2d(np.asarray(cams, dtype=float))
    mask = np.ones(uv.shape[:2], dtype=bool) if mask is None else np.asarray(mask, dtype=bool)
    xy = np.stack([undistort(uv[:, k], cams[k]) for k in range(cams.shape[0])], axis=1)
    xy = np.where(mask[..., None], xy, 0.0)
    X = triangulate_normalised(xy, normalised_projections(cams), mask.astype(float), iterations)
    X[mask.sum(axis=1) < 2] = np.nan
    res = reprojection_residuals(X, uv, cams)
    return X, np.where(mask, res, np.nan)


def triangulate(uv: np.ndarray, cams_packed: np.ndarray, iterations: int = 0):
    """Triangulate one point seen in K >= 2 cameras.

    uv (K, 2) pixels, cams_packed (K, 21). Returns X (3,) metres and residuals_px (K,).
    """
    uv = np.asarray(uv, dtype=float)
    if uv.ndim != 2 or uv.shape[0] < 2:
        raise ValueError(f"triangulate needs uv of shape (K >= 2, 2) (got {uv.shape})")
    X, res = triangulate_batch(uv[None], cams_packed, iterations=iterations)
    return X[0], res[0]


class TupleScorer:
    """Multi-view consistency of detection tuples: the association's P_R term.

    Holds one frame's detections (list of M (Q_m, 2) px), flattened, with their ideal
    normalised coordinates; ``rig`` is :meth:`rig` of the packed cameras; ``needed`` (cam, det)
    index arrays name the detections worth undistorting in distorted cameras (None = all).
    A tuple (K,) gives a detection index per camera (-1 = none); its score is
    ``-sum_k r_k^2 / (2 sigma^2)`` after triangulating its views (:func:`triangulate_lsq`).
    Residuals are measured in ideal (undistorted) pixels ``f * (x_reprojected - x_detected)``,
    which differ from distorted-pixel residuals only by the local distortion scale; that keeps
    the P_R evaluation one vectorised pass.
    """

    def __init__(self, detections, rig, needed=None, iterations: int = 4):
        self.cams, self.P, self.f, distorted = rig
        sizes = [len(d) for d in detections]
        self.offset = np.zeros(len(sizes), dtype=int)
        np.cumsum(sizes[:-1], out=self.offset[1:])
        uv = np.concatenate([np.asarray(d, dtype=float).reshape(-1, 2) for d in detections])
        cam_of = np.repeat(np.arange(len(sizes)), sizes)
        self.xy = (uv - self.cams[cam_of, 2:4]) / self.f[cam_of]     # exact without distortion
        for m in distorted:
            idx = np.arange(sizes[m]) if needed is None else np.unique(needed[1][needed[0] == m])
            idx = self.offset[m] + idx
            self.xy[idx] = undistort(uv[idx], self.cams[m], iterations)

    @classmethod
    def from_points(cls, xy: np.ndarray, rig) -> TupleScorer:
        """A scorer over given ideal normalised points xy (M, P, 2) (P per camera, finite), e.g.
        one candidate per (camera, marker): tuple entries then index the P points."""
        self = cls.__new__(cls)
        self.cams, self.P, self.f, _ = rig
        self.offset = np.arange(xy.shape[0]) * xy.shape[1]
        self.xy = xy.reshape(-1, 2)
        return self

    @staticmethod
    def rig(cams):
        """Per-rig constants: (cams (M, 21), P (M, 3, 4), f (M, 2), distorted camera list)."""
        cams = np.array(cams, dtype=float)
        return (cams, normalised_projections(cams), cams[:, 0:2],
                np.flatnonzero(np.any(cams[:, 4:9] != 0, axis=1)).tolist())

    def log_pr(self, tuples: np.ndarray, cams, sigma: float) -> np.ndarray:
        """ln P_R (U,) of detection tuples (U, K) (-1 = no view) seen by cameras ``cams`` (K,)."""
        views = tuples >= 0
        out = np.zeros(tuples.shape[0])
        multi = views.sum(axis=1) >= 2
        if multi.any():
            out[multi] = self.log_pr_multi(tuples[multi], views[multi], cams, sigma)
        return out

    def log_pr_multi(self, t: np.ndarray, v: np.ndarray, cams, sigma: float) -> np.ndarray:
        """ln P_R (U,) of tuples t (U, K) with views v (U, K) bool, at least two per tuple."""
        return self.consistency(t, v, cams, sigma)[0]

    def consistency(self, t: np.ndarray, v: np.ndarray, cams, sigma: float):
        """(ln P_R (U,), scale (U,)) of tuples t (U, K) with views v (U, K), at least two per
        tuple; scale is the mean over the views of depth / focal length (metres per pixel at
        the triangulated point)."""
        cams = list(cams)
        if cams == list(range(self.P.shape[0])):
            P, off, f = self.P, self.offset, self.f
        else:
            P, off, f = self.P[cams], self.offset[cams], self.f[cams]
        xy = self.xy[np.where(v, t + off, 0)]                            # (U, K, 2)
        X = triangulate_lsq(xy, P, v, check=False)
        Xc = (X @ P[:, :, :3].reshape(-1, 3).T).reshape(t.shape + (3,)) + P[:, :, 3]
        e = (Xc[..., :2] / Xc[..., 2:3] - xy) * f
        r2 = np.where(v, (e * e).sum(axis=2), 0.0).sum(axis=1)
        scale = np.where(v, np.abs(Xc[..., 2]) / f.mean(axis=1), 0.0).sum(axis=1) / v.sum(axis=1)
        return -0.5 * np.where(np.isnan(r2), 1e12, r2) / sigma ** 2, scale


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def essential_matrix(cam1: np.ndarray, cam2: np.ndarray) -> np.ndarray:
    """E (3, 3) with ``x2^T E x1 = 0`` for homogeneous ideal normalised points of one 3D point."""
    _, _, R1, t1 = split(cam1)
    _, _, R2, t2 = split(cam2)
    R = R2 @ R1.T
    return _skew(t2 - R @ t1) @ R


def _intrinsics(cam: np.ndarray) -> np.ndarray:
    (fx, fy, cx, cy), _, _, _ = split(cam)
    return np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])


def fundamental_matrix(cam1: np.ndarray, cam2: np.ndarray) -> np.ndarray:
    """F (3, 3) with ``u2^T F u1 = 0`` for homogeneous *undistorted* pixels (scaled so |F| = 1)."""
    F = np.linalg.inv(_intrinsics(cam2)).T @ essential_matrix(cam1, cam2) @ np.linalg.inv(_intrinsics(cam1))
    return F / np.linalg.norm(F)


def epipolar_distance(uv1: np.ndarray, uv2: np.ndarray, cam1: np.ndarray, cam2: np.ndarray) -> np.ndarray:
    """Symmetric epipolar distance (N1, N2) in pixels between detections of two cameras.

    uv1 (N1, 2) pixels in cam1, uv2 (N2, 2) pixels in cam2 (distorted, as detected). Each pair's
    value is the mean of the distance of point 2 to the epipolar line of point 1 and vice versa,
    measured on undistorted pixels (ideal pinhole with the same fx, fy, cx, cy). 0 for a true
    correspondence without noise.
    """
    return epipolar_distance_ideal(ideal_pixels(uv1, cam1), ideal_pixels(uv2, cam2), cam1, cam2)


def ideal_pixels(uv: np.ndarray, cam: np.ndarray) -> np.ndarray:
    """Homogeneous ideal (undistorted pinhole) pixels (N, 3) of detections uv (N, 2) in ``cam``."""
    return _homog(undistort(np.atleast_2d(uv), cam)) @ _intrinsics(cam).T


def epipolar_distance_ideal(h1: np.ndarray, h2: np.ndarray, cam1: np.ndarray,
                            cam2: np.ndarray) -> np.ndarray:
    """:func:`epipolar_distance` from :func:`ideal_pixels` h1 (N1, 3), h2 (N2, 3): a caller
    pairing every camera with every other undistorts each camera's detections once."""
    F = fundamental_matrix(cam1, cam2)
    l2 = h1 @ F.T                                  # lines in image 2 (N1, 3)
    l1 = h2 @ F                                    # lines in image 1 (N2, 3)
    num = np.abs(l2 @ h2.T)                        # (N1, N2) = |u2^T F u1|
    d2 = num / np.linalg.norm(l2[:, :2], axis=1)[:, None]
    d1 = num / np.linalg.norm(l1[:, :2], axis=1)[None, :]
    return 0.5 * (d1 + d2)


def _homog(xy: np.ndarray) -> np.ndarray:
    return np.concatenate([xy, np.ones((xy.shape[0], 1))], axis=1)
