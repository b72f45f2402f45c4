"""The 3D-clutter arbitration (:mod:`~gamodel.track.association.clutter3d`) on the consensus
path's tuple lists.

The tables find a marker's candidate points as the maximal consistent tuples of its whole
table. Here the points are the two the consensus builds: the centre without its shared
detections (a detection two markers gate is more likely another marker's than unmodelled), and
the second point, triangulated from the candidates the centre leaves. Where both are points
(``o > 0``) and the marker has four or more candidates, every tuple t pays, as in
``clutter3d.point_terms``, ``sum_F [t meets F] (o(F) - o(F \\ t))`` minus the smaller ``o``,
never below 0; otherwise nothing (the paper's cost).
"""

from __future__ import annotations

import numpy as np

from gamodel.track.association import clutter3d
from gamodel.track.association.consensus_frame import best_options, gather, points, score

__all__ = ["second_point", "terms", "opportunity"]


def _shared_options(frame) -> np.ndarray:
    """(M, N, J) bool: the option names a detection two or more markers gate."""
    M = frame.det.shape[0]
    pad = np.concatenate([frame.shared, np.zeros((M, 1), dtype=bool)], axis=1)  # -1: no view
    return pad[np.arange(M)[:, None, None], frame.det]


def second_point(frame, mid: np.ndarray) -> np.ndarray:
    """Option tuples (N, M) of each marker's second point: among the candidates neither shared
    nor the centre's (mid (N, M) options), the first per camera triangulated, then per camera
    the option of least cost plus reprojection term (as the centre's second round)."""
    M, N, J = frame.det.shape
    free = (frame.det >= 0) & ~_shared_options(frame)
    free &= np.arange(J)[None, None, :] != mid.T[:, :, None]
    first = np.where(free.any(axis=2), np.argmax(free, axis=2), 0).T      # (N, M)
    if not ((first > 0).sum(axis=1) >= 2).any():   # the common frame: no second point anywhere
        return np.zeros((N, M), dtype=int)
    return best_options(frame, *points(frame, first), allowed=free)[0]


def opportunity(frame, opt: np.ndarray, rows: np.ndarray, cfg) -> np.ndarray:
    """o(t) (n, ...) nats of option tuples opt (n, ..., M) of the markers ``rows`` (n,): 0
    below two views."""
    log_pr, scale = score(frame, opt, rows)
    views = opt > 0
    two = views.sum(axis=-1) >= 2
    scale = np.where(two, scale, 1.0)            # below two views: no point, no log of 0
    gain = np.log(np.maximum(frame.pd[:, rows].T, 1e-300)) - frame.log_fa[None, :]   # (n, M)
    gain = gain.reshape((rows.size,) + (1,) * (opt.ndim - 2) + (opt.shape[-1],))
    o = clutter3d.opportunity(np.log(cfg.clutter_density), frame.sigma, log_pr, scale,
                              np.maximum(views.sum(axis=-1), 2),
                              np.where(views, gain, 0.0).sum(axis=-1))
    return np.where(two, o, 0.0)


def _candidates(frame) -> np.ndarray:
    """Gated detections (N,) per marker over all cameras."""
    return (frame.det[:, :, 1:] >= 0).sum(axis=(0, 2))


def terms(frame, opt: np.ndarray, second: np.ndarray, cfg) -> np.ndarray:
    """The term (N, T) of the option tuple lists opt (N, T, M) (the centre first), second
    (N, M) the second points' options, cfg the :class:`AssociationConfig` (clutter_density > 0)."""
    N, T, M = opt.shape
    out = np.zeros((N, T))
    rows = np.flatnonzero((_candidates(frame) >= 4) & ((second > 0).sum(axis=1) >= 2))
    if rows.size == 0:                           # the common frame: no marker has two points
        return out
    mid = opt[:, 0]
    pts = (np.where(gather(_shared_options(frame), mid).astype(bool), 0, mid), second)
    o = [opportunity(frame, F[rows][:, None], rows, cfg)[:, 0] for F in pts]
    two = (o[0] > 0) & (o[1] > 0)
    rows, o = rows[two], [x[two] for x in o]
    if rows.size:
        out[rows] = _pay(frame, opt[rows], rows, [F[rows] for F in pts], o, cfg)
    return out


def _pay(frame, opt, rows, pts, o, cfg) -> np.ndarray:
    """What option tuples opt (n, T, M) of markers rows (n,) owe the points pts [(n, M)] with
    opportunities o [(n,)]: the sum over the points they meet of o(F) - o(F \\ t), minus the
    smaller o, never below 0."""
    pay = np.zeros(opt.shape[:2])
    for F, oF in zip(pts, o):
        same = (opt == F[:, None, :]) & (F[:, None, :] > 0)                # (n, T, M)
        rest = np.where(same, 0, np.broadcast_to(F[:, None, :], opt.shape))
        pay += np.where(same.any(axis=2), oF[:, None] - opportunity(frame, rest, rows, cfg), 0.0)
    return np.maximum(pay - np.minimum(*o)[:, None], 0.0)
