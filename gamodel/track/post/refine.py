"""Marker positions from the detections the tracker assigned, fused with the model marker.

The rigid-rod model places a skin marker to within its soft-tissue motion (millimetres); the
detections the tracker assigned to that marker pin it to the camera noise where the views'
geometry is good, and poorly along a short baseline or with one view. Per frame and marker:

1. the views: the detections the tracker assigned (``TrackResult.assign``); where fewer than
   two cameras were assigned, the nearest detection assigned to no marker within
   ``gap_radius_px`` of the model marker's projection is added in each other camera;
2. the model's spread per marker, ``sigma_m`` (m, per axis): from the frames with three or
   more views, the model marker's distance d to the plain triangulation minus what the
   triangulation's own noise explains (its covariance trace at ``sigma_px``): ``SPREAD_FACTOR``
   times sqrt(median(d^2 - tr Sigma_tri) / 2.366) (2.366: the median of a 3-D Gaussian's squared
   norm in units of its per-axis variance), clipped to ``SIGMA_M_RANGE`` (``SIGMA_M_DEFAULT``
   with fewer than 10 such frames);
3. the MAP point of the views and the model marker as a prior (:func:`fuse`: reprojection
   errors over ``sigma_px``, distance to the model over ``sigma_m``), dropping the worst view
   while one is off by more than ``max_residual_px``; a point farther than 5 ``sigma_m`` from
   the model (every view from one nearby unmodelled marker) is not trusted;
4. where the track was lost (no model marker), the plain triangulation of >= 2 views.

``source``: 1 from detections (fused, or triangulated where lost), 2 the model marker alone,
0 nothing. Uses no truth; ``gamodel track`` writes it as markers_refined.csv.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.vision.projection import project, project_jacobian
from gamodel.vision.triangulate import triangulate_batch

TRIANGULATED, MODEL, NONE = 1, 2, 0  # source codes


@dataclass
class Refined:
    """xyz (T, N, 3) metres; views (T, N) cameras used; source (T, N) TRIANGULATED (from
    detections) / MODEL / NONE; residual_px (T, N) RMS residual of a plain triangulation (where
    the track was lost; NaN elsewhere); sigma_m (N,) the model's spread per marker (m)."""

    xyz: np.ndarray
    views: np.ndarray
    source: np.ndarray
    residual_px: np.ndarray
    sigma_m: np.ndarray | None = None


def assigned_views(detections, assign: np.ndarray):
    """uv (T, N, M, 2) px and mask (T, N, M) of the assigned detections; detections: list over
    frames of lists over cameras of (Q, 2) arrays; assign (T, M, N) index or -1."""
    T, M, N = assign.shape
    uv, mask = np.zeros((T, N, M, 2)), np.zeros((T, N, M), dtype=bool)
    for t, m, n in zip(*np.nonzero(assign >= 0)):
        uv[t, n, m] = detections[t][m][assign[t, m, n]]
        mask[t, n, m] = True
    return uv, mask


def fill_gaps(cams, detections, assign, X_model, uv, mask, radius: float) -> None:
    """Add, in place, the nearest unassigned detection within ``radius`` px of the projected
    model marker X_model (T, N, 3) in every camera without a view, for markers seen in fewer
    than two cameras."""
    need = (mask.sum(axis=2) < 2) & np.isfinite(X_model).all(axis=2)
    t_idx, n_idx = np.nonzero(need)
    for m, cam in enumerate(cams):
        if not t_idx.size:
            return
        pred = cam.project(X_model[t_idx, n_idx])
        for t, n, p in zip(t_idx.tolist(), n_idx.tolist(), pred):
            dets = np.asarray(detections[t][m], float).reshape(-1, 2)
            if mask[t, n, m] or not len(dets):
                continue
            d = np.linalg.norm(dets - p, axis=1)
            d[assign[t, m][assign[t, m] >= 0]] = np.inf
            k = int(np.argmin(d))
            if d[k] < radius:
                uv[t, n, m], mask[t, n, m] = dets[k], True
                assign[t, m, n] = k  # taken: not offered to another marker of this frame


def robust_triangulate(uv: np.ndarray, mask: np.ndarray, packed: np.ndarray, max_px: float):
    """DLT of sets uv (S, M, 2), mask (S, M), dropping the worst view of a >= 3-view set while a
    view is off by more than ``max_px``. Returns X (S, 3), mask used (S, M), RMS residual (S,)."""
    mask = mask.copy()
    with np.errstate(invalid="ignore", divide="ignore"):
        X, res = triangulate_batch(uv, packed, mask, iterations=2)
        for _ in range(packed.shape[0] - 2):
            worst = np.nanmax(np.where(mask, res, -np.inf), axis=1)
            redo = (mask.sum(axis=1) >= 3) & (worst > max_px)
            if not redo.any():
                break
            rows = np.flatnonzero(redo)
            mask[rows, np.nanargmax(np.where(mask[rows], res[rows], -np.inf), axis=1)] = False
            X[rows], res[rows] = triangulate_batch(uv[rows], packed, mask[rows], iterations=2)
        rms = np.sqrt(np.nanmean(np.where(mask, res, np.nan) ** 2, axis=1))
    return X, mask, rms


def fuse(uv: np.ndarray, mask: np.ndarray, packed: np.ndarray, X0: np.ndarray,
         sigma_px: float, sigma_m, iterations: int = 3) -> np.ndarray:
    """The point (S, 3) minimising ``sum_k |pi_k(X) - uv_k|^2 / sigma_px^2 + |X - X0|^2 /
    sigma_m^2`` over the views ``mask`` (S, M) of uv (S, M, 2): the detections where they pin
    the point, the model marker X0 (S, 3) along directions they do not (a poor baseline, one
    view); sigma_m scalar or (S,). Gauss-Newton from X0 (batched 3x3 normal equations)."""
    X = X0.copy()
    w = mask.astype(float) / sigma_px ** 2
    prior = np.broadcast_to(1.0 / np.asarray(sigma_m, dtype=float) ** 2, X.shape[:1])
    for _ in range(iterations):
        A = prior[:, None, None] * np.eye(3)
        b = (X0 - X) * prior[:, None]
        for m in range(packed.shape[0]):
            u, J = project_jacobian(X, packed[m])
            r = np.where(mask[:, m, None], uv[:, m] - u, 0.0)
            A += w[:, m, None, None] * np.einsum("sai,saj->sij", J, J)
            b += w[:, m, None] * np.einsum("sai,sa->si", J, r)
        X = X + np.linalg.solve(A, b[..., None])[..., 0]
    return X


def model_spread(uv, mask, packed, X_model, max_px: float, sigma_px: float = 1.0) -> np.ndarray:
    """sigma_m (N,) metres per axis: the model markers' spread about the detections (step 2)."""
    N = mask.shape[1]
    out = np.full(N, SIGMA_M_DEFAULT)
    for n in range(N):
        rows = np.flatnonzero((mask[:, n].sum(axis=1) >= 3) & np.isfinite(X_model[:, n]).all(axis=1))
        if rows.size >= 10:
            X, used, rms = robust_triangulate(uv[rows, n], mask[rows, n], packed, max_px)
            good = rms < max_px
            if good.sum() >= 10:
                d2 = np.sum((X[good] - X_model[rows[good], n]) ** 2, axis=1)
                excess = np.median(d2 - _triangulation_trace(X[good], used[good], packed, sigma_px))
                out[n] = SPREAD_FACTOR * np.sqrt(max(excess, 0.0) / 2.366)
    return np.clip(out, *SIGMA_M_RANGE)


def _triangulation_trace(X, used, packed, sigma_px: float) -> np.ndarray:
    """tr of the covariance (S,) m^2 of points X (S, 3) triangulated from the views ``used``
    (S, M) with pixel noise sigma_px: (sum_m J_m^T J_m / sigma_px^2)^-1, J = dpi_m/dX."""
    A = np.zeros((len(X), 3, 3))
    for m in range(packed.shape[0]):
        _, J = project_jacobian(X, packed[m])
        A += used[:, m, None, None] * np.einsum("sai,saj->sij", J, J) / sigma_px ** 2
    return np.trace(np.linalg.inv(A + 1e-12 * np.eye(3)), axis1=1, axis2=2)


SIGMA_M_RANGE = (0.001, 0.02)  # metres: the model's spread per axis is clipped to this
SIGMA_M_DEFAULT = 0.005  # metres, for a marker with fewer than 10 well-seen frames
# The filter's markers were fitted to these same detections, so their distance to the
# triangulations understates their error; the prior uses twice it (chosen on the real-data
# benchmark, gamodel.bench.realdata). The triangulation noise is taken out of d first: with it
# left in, a 3-camera ring's noisy triangulations made the prior wider than the model's error.
SPREAD_FACTOR = 2.0


def fused_points(uv, mask, packed, X0, sigma_m, sigma_px: float, max_px: float):
    """Step 3 on sets (S, ...): (X (S, 3), views used (S, M), trusted (S,) bool)."""
    mask = mask.copy()
    for _ in range(packed.shape[0] + 1):
        X = fuse(uv, mask, packed, X0, sigma_px, sigma_m)
        res = np.stack([np.linalg.norm(project(X, packed[m]) - uv[:, m], axis=1)
                        for m in range(packed.shape[0])], axis=1)
        res = np.where(mask, res, -1.0)
        bad = res.max(axis=1) > max_px
        if not bad.any():
            break
        rows = np.flatnonzero(bad)
        mask[rows, res[rows].argmax(axis=1)] = False
    near = np.linalg.norm(X - X0, axis=1) < 5.0 * sigma_m
    return X, mask, near & mask.any(axis=1)


def triangulated_markers(cams, detections, assign: np.ndarray, X_model: np.ndarray,
                         max_residual_px: float = 2.5, gap_radius_px: float = 10.0,
                         sigma_px: float = 1.0) -> Refined:
    """The refined markers of a run: cams list of Camera; detections list over frames of lists
    over cameras of (Q, 2) px; assign (T, M, N) from TrackResult; X_model (T, N, 3) metres
    model markers (NaN where lost); sigma_px: the detections' pixel noise (``gamodel track``
    passes the model's MEASUREMENT_NOISE_PX). See the module docstring."""
    from gamodel.vision.camera import pack_cameras
    packed = pack_cameras(cams)
    assign = np.array(assign, dtype=np.int64)
    T, M, N = assign.shape
    uv, mask = assigned_views(detections, assign)
    fill_gaps(cams, detections, assign, X_model, uv, mask, gap_radius_px)
    sigma_m = model_spread(uv, mask, packed, X_model, max_residual_px, sigma_px)
    xyz, used = X_model.copy(), np.zeros_like(mask)
    res = np.full((T, N), np.nan)
    source = np.where(np.isfinite(X_model).all(axis=2), MODEL, NONE).astype(np.int8)
    have = (source == MODEL) & mask.any(axis=2)
    if have.any():
        X, u, ok = fused_points(uv[have], mask[have], packed, X_model[have],
                                np.broadcast_to(sigma_m, (T, N))[have], sigma_px, max_residual_px)
        _put(xyz, used, source, have, X, u, ok)
    lost = (source == NONE) & (mask.sum(axis=2) >= 2)
    if lost.any():
        X, u, rms = robust_triangulate(uv[lost], mask[lost], packed, max_residual_px)
        _put(xyz, used, source, lost, X, u, np.isfinite(X).all(axis=1) & (rms < max_residual_px))
        res[lost] = rms
    return Refined(xyz, used.sum(axis=2), source, res, sigma_m)


def _put(xyz, used, source, where, X, views, ok) -> None:
    """Write the trusted points ``ok`` of the sets selected by ``where`` (T, N) in place."""
    t, n = np.nonzero(where)
    t, n = t[ok], n[ok]
    xyz[t, n], used[t, n], source[t, n] = X[ok], views[ok], TRIANGULATED
