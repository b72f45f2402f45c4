"""One frame's inputs to the consensus path (:mod:`~gamodel.track.association.consensus`):
every marker's options per camera, the detections' ideal coordinates, and the geometry
(triangulating option tuples, reprojecting points against every option) its steps share.
"""

from __future__ import annotations

import numpy as np

from gamodel.track.association.costs import clip_pd, log_false_alarm, miss_costs, pair_costs
from gamodel.vision.projection import undistort_rows

_EYE3 = np.eye(3)

__all__ = ["Frame", "options", "ideal_points", "points", "dets", "reprojection", "option_scores",
           "best_options", "score", "gather"]


class Frame:
    """One frame's option tables and ideal points.

    det (M, N, J) detection of option j of marker n in camera m (option 0 = miss, -1 = none);
    cost (M, N, J) its per-camera cost (nats, inf where the option does not exist); cand
    (M, N, J, 2) the options' ideal normalised points (0 for none); gram (M, N, J, 4, 4) each
    option's DLT normal-equation terms ``sum_r a_r a_r^T`` (0 for none), so a tuple's system is
    the sum of its options' (:func:`score`); shared (M, Q) bool detections gated by two or more
    markers; pd (M, N) clipped P_D; log_fa (M,) ln lambda (px^-2); rig ``TupleScorer.rig``;
    sigma P_R's residual std (px).
    """

    def __init__(self, grid, pd, valid, rig, image_sizes, cfg):
        self.rig, self.sigma = rig, float(cfg.pr_sigma_px)
        self.pd = clip_pd(pd, valid)
        self.log_fa = log_false_alarm(cfg.false_alarm_rate, image_sizes)
        self.det, self.cost = options(grid, self.pd, self.log_fa)
        xy = ideal_points(grid.pad, rig)
        M, Q = xy.shape[:2]
        at = (np.arange(M) * Q)[:, None, None] + np.maximum(self.det, 0)     # flat (camera, det)
        self.cand = np.take(xy.reshape(-1, 2), at, axis=0)
        self.gram = _grams(self.cand, self.det >= 0, rig[1])
        self.shared = grid.inside.sum(axis=1) > 1


def _grams(cand, has, P) -> np.ndarray:
    """DLT normal-equation terms (M, N, J, 4, 4) of the options' points cand (M, N, J, 2) in
    cameras with normalised projections P (M, 3, 4); 0 where ``has`` is False."""
    m, n, j = np.nonzero(has)                        # most options do not exist: skip them
    a = cand[m, n, j, :, None] * P[m, 2:3, :] - P[m, 0:2, :]             # (K, 2, 4)
    out = np.zeros(has.shape + (4, 4))
    out[m, n, j] = (a[:, 0, :, None] * a[:, 0, None, :] + a[:, 1, :, None] * a[:, 1, None, :])
    return out


def options(grid, pd, log_fa):
    """(det, cost) (M, N, J) of every marker's options per camera, candidates sorted by d1^2
    (the grid's gated detections; pd (M, N) clipped P_D, log_fa (M,) ln lambda)."""
    ins = grid.inside
    M, N, Q = ins.shape
    cnt = ins.sum(axis=2)
    K = int(cnt.max(initial=0))
    order = np.argsort(np.where(ins, grid.d2, np.inf), axis=2, kind="stable")[:, :, :K]
    has = np.arange(K) < cnt[..., None]                                 # (M, N, K)
    d2 = np.take(grid.d2.reshape(-1), (np.arange(M * N) * Q).reshape(M, N, 1) + order)
    seen = cnt > 0
    with np.errstate(invalid="ignore"):                                  # NaN logdet: not valid
        pc = pair_costs(d2, np.where(seen, grid.logdet, 0.0)[..., None],
                        np.where(seen, pd, 1.0)[..., None], log_fa[:, None, None])
    det = np.concatenate([np.full((M, N, 1), -1), np.where(has, order, -1)], axis=2)
    cost = np.concatenate([miss_costs(pd)[..., None], np.where(has, pc, np.inf)], axis=2)
    return det, cost


def ideal_points(pad, rig) -> np.ndarray:
    """Ideal normalised coordinates (M, Q, 2) of the padded detections pad (M, Q, 2) px (0 for
    the NaN padding, which a tuple never names)."""
    cams, f = rig[0], rig[2]
    xy = (pad - cams[:, None, 2:4]) / f[:, None]
    sel = distorted(rig, len(cams))[:, None] & ~np.isnan(pad[..., 0])
    if sel.any():  # every distorted camera's detections in one Newton iteration
        xy[sel] = undistort_rows(pad[sel], cams[np.nonzero(sel)[0]], 4)
    return np.where(np.isnan(xy), 0.0, xy)


def distorted(rig, M: int) -> np.ndarray:
    """(M,) bool: the rig's cameras with lens distortion (rig[3] lists them)."""
    out = np.zeros(M, bool)
    out[list(rig[3])] = True
    return out


def _solve(G: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """Points X (..., 3) minimising ``[X; 1]^T G [X; 1]`` for normal equations G (..., 4, 4)
    (with the relative ridge of ``triangulate_lsq``); 0 where not ``ok`` (fewer than two
    views: a stand-in identity system keeps the batched solve regular)."""
    A = G[..., :3, :3] + (1e-12 * np.trace(G[..., :3, :3], axis1=-2, axis2=-1))[..., None, None] \
        * _EYE3
    A[~ok] = _EYE3
    X = -np.linalg.solve(A, G[..., :3, 3:4])[..., 0]
    X[~ok] = 0.0
    return X


def _camera_points(P: np.ndarray, X: np.ndarray) -> np.ndarray:
    """Camera coordinates (..., M, 3) of points X (..., 3) in cameras [R | t] P (M, 3, 4)."""
    M = P.shape[0]
    return (X @ P[:, :, :3].reshape(-1, 3).T).reshape(X.shape[:-1] + (M, 3)) + P[:, :, 3]


def option_index(shape, opt: np.ndarray, rows=None) -> np.ndarray:
    """Flat indices (n, ..., M) into per-option arrays of ``shape`` (M, N, J, ...) of option
    tuples opt (n, ..., M) of the markers ``rows`` (n,) (None: all N)."""
    M, N, J = shape[:3]
    rows = np.arange(N) if rows is None else np.asarray(rows)
    n = rows.reshape((rows.size,) + (1,) * (opt.ndim - 1))
    return (np.arange(M) * N + n) * J + opt


def take(arr: np.ndarray, flat: np.ndarray) -> np.ndarray:
    """Per-option values arr (M, N, J, ...) at :func:`option_index` indices: (n, ..., M, ...).
    One flat ``np.take`` (a few times faster than three broadcast fancy indices)."""
    return np.take(arr.reshape((-1,) + arr.shape[3:]), flat, axis=0)


def gather(arr: np.ndarray, opt: np.ndarray, rows=None) -> np.ndarray:
    """Per-option values arr (M, N, J, ...) of option tuples opt (n, ..., M) of the markers
    ``rows`` (n,) (None: all N): (n, ..., M, ...)."""
    return take(arr, option_index(arr.shape, opt, rows))


def points(frame: Frame, opt, rows=None, flat=None) -> tuple:
    """Triangulated points (n, ..., 3) of option tuples opt (n, ..., M) (markers ``rows`` as
    :func:`gather`; ``flat`` their :func:`option_index` if known) and which have two or more
    views (n, ...): the inhomogeneous DLT of ``triangulate_lsq``, from the options'
    normal-equation terms (an option that does not exist is no view)."""
    flat = option_index(frame.det.shape, opt, rows) if flat is None else flat
    ok = (take(frame.det, flat) >= 0).sum(axis=-1) >= 2
    return _solve(take(frame.gram, flat).sum(axis=-3), ok), ok


def score(frame: Frame, opt, rows=None) -> tuple:
    """(ln P_R, scale), each (n, T), of option tuples opt (n, T, M) (markers ``rows`` as
    :func:`gather`) with two or more views, as ``TupleScorer.consistency`` (residuals in ideal
    pixels after triangulating the views; scale the mean depth / focal length, metres per
    pixel); 0 for tuples without."""
    flat = option_index(frame.det.shape, opt, rows)
    X, ok = points(frame, opt, rows, flat)
    P, f = frame.rig[1], frame.rig[2]
    Xc = _camera_points(P, X)                                            # (n, T, M, 3)
    views = take(frame.det, flat) >= 0
    with np.errstate(divide="ignore", invalid="ignore"):
        e = (Xc[..., :2] / Xc[..., 2:3] - take(frame.cand, flat)) * f
    r2 = np.where(views, (e * e).sum(axis=-1), 0.0).sum(axis=-1)
    depth = np.where(views, np.abs(Xc[..., 2]) / f.mean(axis=1), 0.0).sum(axis=-1)
    k = np.maximum(views.sum(axis=-1), 1)
    log_pr = -0.5 * np.where(np.isnan(r2), 1e12, r2) / frame.sigma ** 2
    return np.where(ok, log_pr, 0.0), np.where(ok, depth / k, 0.0)


def dets(frame: Frame, opt) -> np.ndarray:
    """Detections (N, ..., M) of option tuples opt (N, ..., M)."""
    return gather(frame.det, opt)


def reprojection(frame: Frame, X, ok, rows=None) -> np.ndarray:
    """P_R's term r^2 / (2 sigma^2) (n, ..., M, J) of every option of the markers ``rows``
    (None: all) against their points X (n, ..., 3) (0 for the miss option and where there is
    no point, ``ok`` (n, ...) False; r the ideal-pixel reprojection distance)."""
    rows = slice(None) if rows is None else rows
    P, f = frame.rig[1], frame.rig[2]
    Xc = _camera_points(P, X)                                            # (n, ..., M, 3)
    with np.errstate(divide="ignore", invalid="ignore"):
        proj = Xc[..., :2] / Xc[..., 2:3]
    cand = frame.cand.transpose(1, 0, 2, 3)[rows]                        # (n, M, J, 2)
    cand = cand.reshape(cand.shape[:1] + (1,) * (X.ndim - 2) + cand.shape[1:])
    e = (proj[..., None, :] - cand) * f[:, None, :]
    r2 = (e * e).sum(axis=-1) / (2.0 * frame.sigma ** 2)
    has = frame.det.transpose(1, 0, 2)[rows] >= 0
    has = has.reshape(has.shape[:1] + (1,) * (X.ndim - 2) + has.shape[1:])
    r2 = np.where(has & ok[..., None, None], r2, 0.0)
    return np.where(np.isfinite(r2), r2, np.inf)


def option_scores(frame: Frame, X, ok, rows=None) -> np.ndarray:
    """Cost plus reprojection term (n, ..., M, J) of every option against the points X
    (arguments as :func:`reprojection`): what a view adds to a tuple built around X."""
    cost = frame.cost.transpose(1, 0, 2)[slice(None) if rows is None else rows]
    cost = cost.reshape(cost.shape[:1] + (1,) * (X.ndim - 2) + cost.shape[1:])
    return cost + reprojection(frame, X, ok, rows)


def best_options(frame: Frame, X, ok, allowed=None, rows=None):
    """(option tuples (n, M), their scores (n, M, J)): per camera the option of least cost plus
    reprojection term (:func:`option_scores`) against the points X (n, 3) of the markers
    ``rows`` (None: all; ``ok`` (n,) which points exist), among ``allowed`` (M, N, J) bool
    (None: all; the miss option is always allowed)."""
    score = option_scores(frame, X, ok, rows)
    if allowed is not None:
        score = np.where(allowed_options(allowed, rows), score, np.inf)
    return np.argmin(score, axis=-1), score


def allowed_options(allowed: np.ndarray, rows) -> np.ndarray:
    """``allowed`` (M, N, J) as (n, M, J) for the markers rows, the miss option always."""
    out = allowed.transpose(1, 0, 2)[slice(None) if rows is None else rows].copy()
    out[..., 0] = True
    return out
