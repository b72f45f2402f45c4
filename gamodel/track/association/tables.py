"""Per-marker tuple tables: every detection tuple a marker can receive, with its per-camera cost.

A marker's options in camera m are "miss" (option 0) or one of its gated detections (options
1..); a tuple picks one option per camera. With J options per camera the tuples of a marker are
the J^M mixed-radix combinations, camera 0 most significant (the order of ``np.indices``), so a
tuple's column is ``sum_m j_m J^(M-1-m)``. Options a marker does not have (it gates fewer
detections than J - 1) cost inf and give detection -1.
"""

from __future__ import annotations

import numpy as np

__all__ = ["digits", "index_tuples", "grid", "option_table", "option_index", "columns"]

_DIGITS: dict = {}


def index_tuples(sizes) -> np.ndarray:
    """Every index tuple (C, len(sizes)) of a grid of ``sizes``, the last index fastest: what
    ``np.indices(sizes).reshape(len(sizes), -1).T`` gives, without its one array dimension per
    camera (numpy allows 64; a rig may have more cameras)."""
    out = np.zeros((1, 0), dtype=int)
    for n in sizes:
        out = np.concatenate([np.repeat(out, n, axis=0),
                              np.tile(np.arange(n), out.shape[0])[:, None]], axis=1)
    return out


def digits(J: int, M: int) -> np.ndarray:
    """Mixed-radix digits (M, J^M): column c lists the option index per camera of tuple c."""
    if (J, M) not in _DIGITS:
        _DIGITS[(J, M)] = index_tuples((J,) * M).T
    return _DIGITS[(J, M)]


def grid(cost: np.ndarray, det: np.ndarray):
    """All option combinations over cameras of cost (M, n, J) and det (M, n, J): per-camera cost
    sums (n, J^M) and detection tuples (n, J^M, M)."""
    M, n, J = cost.shape
    cam = np.arange(M)[:, None]
    dig = digits(J, M)                                                # (M, J^M)
    return cost[cam, :, dig].sum(axis=0).T, det[cam, :, dig].transpose(2, 1, 0)


def _option_rank(fp, counts):
    """Option index (P,) of every gated pair: 1 + its rank among its (camera, marker)'s pairs
    (the pairs are sorted by camera, marker, detection)."""
    flat = counts.ravel()
    group = fp.cam * counts.shape[1] + fp.rows
    return 1 + np.arange(group.size) - (np.cumsum(flat) - flat)[group]


def option_table(fp, pair, miss, counts, markers):
    """Options of the markers (n,): cost (M, n, J) and detection (M, n, J), option 0 = miss.

    fp the frame's gated pairs (:class:`gamodel.track.association.gating.FramePairs`), pair (P,)
    their costs, miss (M, N) the miss costs, counts (M, N) gated detections per camera and marker.
    """
    M, N = miss.shape
    local = np.full(N, -1)
    local[markers] = np.arange(markers.size)
    j = _option_rank(fp, counts)
    sel = local[fp.rows] >= 0
    J = 1 + int(counts[:, markers].max(initial=0))
    cost = np.full((M, markers.size, J), np.inf)
    det = np.full((M, markers.size, J), -1)
    cost[:, :, 0] = miss[:, markers]
    at = (fp.cam[sel], local[fp.rows[sel]], j[sel])
    cost[at] = pair[sel]
    det[at] = fp.cols[sel]
    return cost, det


def option_index(det: np.ndarray, n_det: int) -> np.ndarray:
    """The inverse of one marker's det (M, J): option index (M, n_det + 1) of every detection
    per camera (0 where the marker does not gate it; the last column stands for -1, no view)."""
    M, J = det.shape
    out = np.zeros((M, n_det + 1), dtype=int)
    cam, j = np.nonzero(det >= 0)
    out[cam, det[cam, j]] = j
    return out


def columns(opt: np.ndarray, tuples: np.ndarray, J: int) -> np.ndarray:
    """Table columns (U,) of detection tuples (U, M) of one marker (opt from :func:`option_index`;
    every detection must be one the marker gates)."""
    M = opt.shape[0]
    weights = J ** np.arange(M - 1, -1, -1)
    return (opt[np.arange(M), tuples] * weights).sum(axis=1)
