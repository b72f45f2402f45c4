"""Marker positions triangulated from the detections the tracker assigned, model-filled.

The rigid-rod model places a skin marker to within its soft-tissue motion (3-7 mm on real
recordings); the detections the tracker assigned to that marker pin it to the camera noise
(about 2 mm in a 4-camera rig). Per frame and marker:

1. the views: the detections the tracker assigned (``TrackResult.assign``); where fewer than
   two cameras were assigned, the nearest detection assigned to no marker within
   ``gap_radius_px`` of the model marker's projection is added in each other camera (a marker
   the association left out, e.g. for a low predicted P_D);
2. multi-view DLT (gamodel.triangulate, re-weighted towards the reprojection error); while a
   triangulation from three or more views has a view off by more than ``max_residual_px``, its
   worst view is dropped and the point re-triangulated (one wrong view would pull it);
3. the triangulation is kept where its RMS residual is below ``max_residual_px`` and it lies
   within ``max_model_m`` of the model marker (two views of two different points can meet
   along an epipolar line: a marker seen in one camera and a nearby unmodelled marker in
   another triangulate to a point far from both); elsewhere the model marker (``source`` 2),
   NaN where the track was lost.

Uses no truth; this is what ``gamodel track`` writes as markers_triangulated.csv.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.triangulate import triangulate_batch

TRIANGULATED, MODEL, NONE = 1, 2, 0


@dataclass
class Refined:
    """xyz (T, N, 3) metres; views (T, N) cameras used; source (T, N) TRIANGULATED / MODEL /
    NONE; residual_px (T, N) RMS reprojection residual of the triangulation (NaN if none)."""

    xyz: np.ndarray
    views: np.ndarray
    source: np.ndarray
    residual_px: np.ndarray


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


def triangulated_markers(cams, detections, assign: np.ndarray, X_model: np.ndarray,
                         max_residual_px: float = 2.5, gap_radius_px: float = 10.0,
                         max_model_m: float = 0.012) -> Refined:
    """The refined markers of a run: cams list of Camera; detections list over frames of lists
    over cameras of (Q, 2) px; assign (T, M, N) from TrackResult; X_model (T, N, 3) metres
    model markers (NaN where lost). See the module docstring."""
    from gamodel.camera import pack_cameras
    assign = np.array(assign, dtype=np.int64)
    T, M, N = assign.shape
    uv, mask = assigned_views(detections, assign)
    fill_gaps(cams, detections, assign, X_model, uv, mask, gap_radius_px)
    flat_uv, flat_mask = uv.reshape(-1, M, 2), mask.reshape(-1, M)
    X, res = np.full((T * N, 3), np.nan), np.full(T * N, np.nan)
    used = np.zeros_like(flat_mask)
    ok = flat_mask.sum(axis=1) >= 2
    if ok.any():
        X[ok], used[ok], res[ok] = robust_triangulate(flat_uv[ok], flat_mask[ok],
                                                      pack_cameras(cams), max_residual_px)
    X = X.reshape(T, N, 3)
    have_model = np.isfinite(X_model).all(axis=2)
    with np.errstate(invalid="ignore"):
        near = ~have_model | (np.linalg.norm(X - X_model, axis=2) < max_model_m)
    good = np.isfinite(X).all(axis=2) & (res < max_residual_px).reshape(T, N) & near
    xyz = np.where(good[..., None], X, X_model)
    source = np.where(good, TRIANGULATED, np.where(have_model, MODEL, NONE)).astype(np.int8)
    return Refined(xyz, used.reshape(T, N, M).sum(axis=2), source, res.reshape(T, N))
