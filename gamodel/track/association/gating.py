"""Chi-square gating of marker predictions against one camera's detections.

A detection z (pixels) is inside marker n's gate when its squared Mahalanobis distance
``d1^2 = (z - uv_n)^T S_n^-1 (z - uv_n)`` is at most ``gamma = chi2.ppf(gate_prob, 2)``; for
two degrees of freedom that quantile is exactly ``-2 ln(1 - gate_prob)``. ``S_n`` (2, 2) px^2 is
the innovation covariance (prediction uncertainty projected into the image plus measurement
noise).

Small frames are gated densely (all N x Q pairs in a few numpy operations). Large frames
(``Q > DENSE_LIMIT``, e.g. 10,000 detections of a noisy camera) use a spatial pre-filter: the
gate ellipse lies within ``|u - u_n| <= sqrt(gamma * S_n[0, 0])`` (its exact half-width), so
detections are sorted by u once and each marker scans only its strip (two binary searches),
then the exact d1^2 is evaluated on the strip.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["gate_threshold", "inverse_2x2", "Gated", "FramePairs", "gate", "gate_frame", "gate_pairs",
           "dense_grid", "DenseGrid", "DENSE_LIMIT"]

DENSE_LIMIT = 256  # detections per camera above which the sorted-strip pre-filter is used


def gate_threshold(gate_prob: float) -> float:
    """Chi-square (2 DOF) quantile ``gamma`` for ``gate_prob`` in (0, 1): ``-2 ln(1 - p)``."""
    if not 0.0 < gate_prob < 1.0:
        raise ValueError(f"gate_prob must be in (0, 1) (got {gate_prob})")
    return float(-2.0 * np.log1p(-gate_prob))


def inverse_2x2(S: np.ndarray):
    """Inverse and determinant of symmetric 2x2 matrices: S (..., 2, 2) -> (Sinv (..., 2, 2), det (...,))."""
    a, b, d = S[..., 0, 0], S[..., 0, 1], S[..., 1, 1]
    det = a * d - b * b
    inv = np.stack([np.stack([d, -b], -1), np.stack([-b, a], -1)], -2) / det[..., None, None]
    return inv, det


@dataclass
class Gated:
    """Gated (marker, detection) pairs of one camera.

    rows (P,) marker indices, cols (P,) detection indices, d2 (P,) squared Mahalanobis distances
    (dimensionless), logdet (N,) ``ln det S_n`` (ln px^4) for every marker (NaN if not gated).
    """
    rows: np.ndarray
    cols: np.ndarray
    d2: np.ndarray
    logdet: np.ndarray


def _mahalanobis(diff: np.ndarray, inv: np.ndarray) -> np.ndarray:
    """Squared Mahalanobis distances of diff (..., 2) under inverse covariances inv (..., 2, 2)."""
    u, v = diff[..., 0], diff[..., 1]
    return inv[..., 0, 0] * u * u + 2.0 * inv[..., 0, 1] * u * v + inv[..., 1, 1] * v * v


def _dense(uv, inv, dets, gamma):
    d2 = _mahalanobis(dets[None, :, :] - uv[:, None, :], inv[:, None])
    rows, cols = np.nonzero(d2 <= gamma)
    return rows, cols, d2[rows, cols]


def _strips(uv, S, inv, dets, gamma):
    order = np.argsort(dets[:, 0], kind="stable")
    us = dets[order, 0]
    half = np.sqrt(gamma * S[:, 0, 0])
    lo = np.searchsorted(us, uv[:, 0] - half, side="left")
    hi = np.searchsorted(us, uv[:, 0] + half, side="right")
    counts = hi - lo
    rows = np.repeat(np.arange(uv.shape[0]), counts)
    starts = np.repeat(lo - np.cumsum(counts) + counts, counts)
    cols = order[np.arange(rows.size) + starts]
    d2 = _mahalanobis(dets[cols] - uv[rows], inv[rows])
    keep = d2 <= gamma
    rows, cols, d2 = rows[keep], cols[keep], d2[keep]
    srt = np.lexsort((cols, rows))
    return rows[srt], cols[srt], d2[srt]


def gate(uv_pred: np.ndarray, S: np.ndarray, detections: np.ndarray, gate_prob: float = 0.9999,
         valid: np.ndarray | None = None) -> Gated:
    """Gate N predicted markers against Q detections of one camera.

    uv_pred (N, 2) px, S (N, 2, 2) px^2 innovation covariances, detections (Q, 2) px,
    valid (N,) bool (markers expected in this image; others get no pairs). Returns
    :class:`Gated` with pairs sorted by (marker, detection).
    """
    valid = None if valid is None else np.asarray(valid, dtype=bool)[None]
    return gate_frame(np.asarray(uv_pred, float)[None], np.asarray(S, float)[None],
                      [detections], gate_prob, valid)[0]


@dataclass
class FramePairs:
    """Gated pairs of a whole frame, flat and sorted by (camera, marker, detection).

    cam, rows, cols (P,) int: camera, marker and detection index; d2 (P,) squared Mahalanobis
    distance; logdet (M, N) ``ln det S`` (NaN where not valid).
    """
    cam: np.ndarray
    rows: np.ndarray
    cols: np.ndarray
    d2: np.ndarray
    logdet: np.ndarray

    def split(self) -> list[Gated]:
        """Per-camera :class:`Gated` views."""
        M = self.logdet.shape[0]
        b = np.searchsorted(self.cam, np.arange(M + 1)).tolist()
        return [Gated(self.rows[b[m]:b[m + 1]], self.cols[b[m]:b[m + 1]], self.d2[b[m]:b[m + 1]],
                      self.logdet[m]) for m in range(M)]


def gate_frame(uv_pred: np.ndarray, S: np.ndarray, detections: list, gate_prob: float = 0.9999,
               valid: np.ndarray | None = None) -> list[Gated]:
    """Gate every camera of a frame: list of M :class:`Gated` (see :func:`gate_pairs`)."""
    return gate_pairs(uv_pred, S, detections, gate_prob, valid).split()


def gate_pairs(uv_pred: np.ndarray, S: np.ndarray, detections: list, gate_prob: float = 0.9999,
               valid: np.ndarray | None = None) -> FramePairs:
    """Gate every camera of a frame at once.

    uv_pred (M, N, 2) px, S (M, N, 2, 2) px^2, detections: list of M arrays (Q_m, 2) px,
    valid (M, N) bool or None. When no camera has more than ``DENSE_LIMIT`` detections all
    cameras are gated together on one padded (M, N, Q_max) grid (:func:`dense_grid`);
    otherwise camera by camera, large ones by sorted strips. Returns :class:`FramePairs`.
    """
    grid = dense_grid(uv_pred, S, detections, gate_prob, valid)
    if grid is not None:
        return grid.pairs()
    M, N = uv_pred.shape[:2]
    valid = np.ones((M, N), dtype=bool) if valid is None else np.asarray(valid, dtype=bool)
    inv, logdet = _inverse_entries(S, valid)
    gamma = gate_threshold(gate_prob)
    parts = []
    for m in range(M):
        dets = np.asarray(detections[m], dtype=float).reshape(-1, 2)
        idx = np.flatnonzero(valid[m])
        inv_m = np.stack([np.stack([inv[0][m, idx], inv[1][m, idx]], -1),
                          np.stack([inv[1][m, idx], inv[2][m, idx]], -1)], -2)
        if len(dets) <= DENSE_LIMIT:
            r, c, d2 = _dense(uv_pred[m, idx], inv_m, dets, gamma)
        else:
            r, c, d2 = _strips(uv_pred[m, idx], S[m, idx], inv_m, dets, gamma)
        parts.append((np.full(r.size, m), idx[r], c, d2))
    cam, rows, cols, d2 = (np.concatenate(x) for x in zip(*parts))
    return FramePairs(cam, rows, cols, d2, logdet)


def _inverse_entries(S, valid):
    """S^-1 entries 00, 01, 11 (3 x (M, N)) and ln det S (M, N) (NaN where not valid)."""
    a, b, d = S[..., 0, 0], S[..., 0, 1], S[..., 1, 1]
    det = np.where(valid, a * d - b * b, 1.0)
    return (d / det, -b / det, a / det), np.where(valid, np.log(det), np.nan)


@dataclass
class DenseGrid:
    """Every (camera, marker, detection) of a frame on a padded grid (Q = Q_max detections).

    d2 (M, N, Q) squared Mahalanobis distances (NaN on padding), inside (M, N, Q) bool gated
    (and valid), logdet (M, N) ``ln det S`` (NaN where not valid), pad (M, Q, 2) px the
    detections (NaN padding).
    """
    d2: np.ndarray
    inside: np.ndarray
    logdet: np.ndarray
    pad: np.ndarray

    def pairs(self) -> FramePairs:
        """The gated pairs, flat and sorted by (camera, marker, detection)."""
        cam, rows, cols = np.nonzero(self.inside)
        return FramePairs(cam, rows, cols, self.d2[cam, rows, cols], self.logdet)


def dense_grid(uv_pred: np.ndarray, S: np.ndarray, detections: list, gate_prob: float = 0.9999,
               valid: np.ndarray | None = None) -> DenseGrid | None:
    """Gate a whole frame on one padded grid; None when a camera has more than ``DENSE_LIMIT``
    detections. Arguments as :func:`gate_pairs`."""
    M, N = uv_pred.shape[:2]
    qmax = max([len(x) for x in detections], default=0)
    if qmax > DENSE_LIMIT:
        return None
    valid = np.ones((M, N), dtype=bool) if valid is None else np.asarray(valid, dtype=bool)
    inv, logdet = _inverse_entries(S, valid)
    pad = np.full((M, qmax, 2), np.nan)
    for m, x in enumerate(detections):
        if len(x):
            pad[m, :len(x)] = x
    du = pad[:, None, :, 0] - uv_pred[:, :, None, 0]
    dv = pad[:, None, :, 1] - uv_pred[:, :, None, 1]
    d2 = (inv[0][..., None] * du + 2.0 * inv[1][..., None] * dv) * du + inv[2][..., None] * dv * dv
    inside = d2 <= gate_threshold(gate_prob)
    inside &= valid[:, :, None]
    return DenseGrid(d2, inside, logdet, pad)
