"""The stage interface the tracker drives each frame, and the helpers both filters share.

A stage (:class:`Stage`; :class:`gamodel.track.filters.ekf.EKFStage`,
:class:`gamodel.track.filters.pf.PFStage`) gives the predicted image positions and 2x2
innovation covariances of every (camera, marker) pair, then updates with the pairs the chosen
association hypothesis gives (:func:`chosen_pairs`, :func:`frame_pairs`); :func:`mean_nis` is
the per-pair normalised innovation the tracker's loss test reads.
"""

from __future__ import annotations

import numpy as np


def frame_pairs(assign: np.ndarray, dets: list):
    """Chosen pairs of an assignment (M, N) (detection index or -1) with detections (list of M
    (Q_m, 2) arrays): rows (2K,) into the camera-major all-pairs measurement vector, z (2K,)
    pixels, pairs (K, 2) (camera, marker)."""
    k, z = chosen_pairs(assign, dets)
    if k.size == 0:
        return np.zeros(0, dtype=np.intp), np.zeros(0), np.zeros((0, 2), dtype=np.intp)
    N = assign.shape[1]
    rows = np.stack([2 * k, 2 * k + 1], axis=1).ravel()
    return rows, z, np.stack([k // N, k % N], axis=1)


def chosen_pairs(assign: np.ndarray, dets: list):
    """Chosen pairs of an assignment (M, N) as camera-major pair indices k = m N + n (K,) and
    their detections z (2K,) pixels (u, v interleaved)."""
    flat = assign.ravel()
    k = np.flatnonzero(flat >= 0)
    if k.size == 0:
        return k, np.zeros(0)
    offs = np.cumsum([0] + [len(d) for d in dets[:-1]])
    z = np.concatenate(dets)[offs[k // assign.shape[1]] + flat[k]]
    return k, z.ravel()


def pair_nis(d: np.ndarray, S: np.ndarray) -> np.ndarray:
    """d^T S^-1 d for residuals d (K, 2) and 2x2 covariances S (K, 2, 2) -> (K,)."""
    a, b, c = S[:, 0, 0], S[:, 0, 1], S[:, 1, 1]
    det = a * c - b * b
    return (c * d[:, 0] ** 2 - 2 * b * d[:, 0] * d[:, 1] + a * d[:, 1] ** 2) / det


def mean_nis(z, pairs, uv, S) -> float:
    """Mean per-pair normalised innovation of chosen pairs (K, 2) with detections z (2K,)
    (expected 2), 0 if none."""
    if len(pairs) == 0:
        return 0.0
    m, n = pairs[:, 0], pairs[:, 1]
    return float(pair_nis(z.reshape(-1, 2) - uv[m, n], S[m, n]).mean())


class Stage:
    """What both filters share: cameras, visibility of the predicted markers, noise."""

    margin_px = 20.0

    def __init__(self, module, be, pm, cams, sizes):
        self.module, self.be, self.pm, self.cams, self.sizes = module, be, pm, cams, sizes
        self.M, self.N, self.nq = len(cams), module.N_MARKER, pm.n_q
        self.r_var = float(module.MEASUREMENT_NOISE_PX) ** 2
        self._R = cams[:, 9:18].reshape(-1, 3, 3)
        self._t = cams[:, 18:21]
        self._log_area = np.log(sizes[:, 0] * sizes[:, 1])

    def visible(self, X: np.ndarray, uv: np.ndarray) -> np.ndarray:
        """(M, N) bool: marker in front of camera and predicted inside the image (+ margin)."""
        depth = np.einsum("mj,nj->mn", self._R[:, 2], X) + self._t[:, 2:3]
        lo, hi = -self.margin_px, self.sizes[:, None, :] + self.margin_px
        inside = ((uv > lo) & (uv < hi)).all(axis=-1)
        return (depth > 1e-3) & inside

    def _geometry(self, q, p):
        return self.be.markers(q, p), self.be.joints(q, p)
