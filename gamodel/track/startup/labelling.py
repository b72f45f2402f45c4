"""Labelling search of the start-up: which 3D point is which marker, from the model's kinematics.

The model bounds every marker pair's distance and difference vector (:func:`pair_bounds`, sampled
over poses within the joint limits and widened by a tolerance covering unknown subject lengths);
:func:`labellings` is a branch and bound over assignments marker -> point (or "missing") whose
every assigned pair respects those bounds (:func:`compatibility`), ranked by the distance excess
beyond the sampled ranges (:func:`excess_cost`) plus a penalty per missing marker;
:func:`fit_labelling` fits one labelling's pose in 3D. Used by :mod:`gamodel.track.startup.init`.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass

import numpy as np

from gamodel.fitting import fit, lsq


# ----------------------------------------------------------------------------- kinematic bounds


@dataclass
class PairBounds:
    """Marker-pair bounds (N, N) on distance and (N, N, 3) on the difference X_j - X_i, metres
    (padded by the tolerance), and the raw sampled distance range rmin, rmax (N, N)."""

    dmin: np.ndarray
    dmax: np.ndarray
    cmin: np.ndarray
    cmax: np.ndarray
    rmin: np.ndarray
    rmax: np.ndarray


_BOUNDS_CACHE: dict = {}


def pair_bounds(module, p, rel: float, abs_tol: float, samples: int = 3000,
                seed: int = 0) -> PairBounds:
    """Bounds of every marker pair over poses sampled uniformly within the joint limits, with
    parameters p (N_PARAM,), widened by ``rel`` x the largest distance plus ``abs_tol`` metres."""
    key = (getattr(module, "MODEL_NAME", ""), getattr(module, "SOURCE_SHA256", ""),
           module.N_MARKER, tuple(np.round(p, 6)), rel, abs_tol, samples, seed)
    if key not in _BOUNDS_CACHE:
        n = max(200, min(samples, int(2e7 // (module.N_MARKER ** 2 * 3))))
        Q = fit.random_poses(module, n, np.random.default_rng(seed))
        X = module.markers_batch(Q, p)
        D = X[:, None, :, :] - X[:, :, None, :]  # (n, i, j, 3) = X_j - X_i
        d = np.linalg.norm(D, axis=3)
        pad = rel * d.max(0) + abs_tol
        _BOUNDS_CACHE[key] = PairBounds(d.min(0) * (1 - rel) - abs_tol, d.max(0) + pad,
                                        D.min(0) - pad[..., None], D.max(0) + pad[..., None],
                                        d.min(0), d.max(0))
    return _BOUNDS_CACHE[key]


def widened(b: PairBounds, rel: float) -> PairBounds:
    """``b`` with its raw distance ranges (what :func:`excess_cost` measures against) widened by
    ``rel`` each way: with the subject's lengths unknown, a pair 20 % longer than the YAML's
    range is no cue against a labelling (a tall subject), and ranking by the excess beyond
    the YAML ranges puts the true labelling of a tall subject behind hundreds of wrong ones."""
    return PairBounds(b.dmin, b.dmax, b.cmin, b.cmax, b.rmin * (1 - rel), b.rmax * (1 + rel))


def compatibility(b: PairBounds, X: np.ndarray) -> np.ndarray:
    """ok (N, N, P, P): marker i at point a and marker j at point b respect the bounds."""
    D = X[None, :, :] - X[:, None, :]  # (a, b, 3) = X_b - X_a
    d = np.linalg.norm(D, axis=2)
    ok = (d >= b.dmin[:, :, None, None]) & (d <= b.dmax[:, :, None, None])
    lo, hi = b.cmin[:, :, None, None, :], b.cmax[:, :, None, None, :]
    return ok & np.all((D >= lo) & (D <= hi), axis=4)


def excess_cost(b: PairBounds, X: np.ndarray, scale: float = 0.01) -> np.ndarray:
    """E (N, N, P, P): squared excess (in units of ``scale`` m) of the distance between points
    a and c beyond the raw sampled range of marker pair (i, k); 0 inside the range."""
    d = np.linalg.norm(X[:, None] - X[None], axis=2)[None, None]
    lo, hi = b.rmin[:, :, None, None], b.rmax[:, :, None, None]
    return (np.maximum(np.maximum(lo - d, d - hi), 0.0) / scale) ** 2


def labellings(ok: np.ndarray, E: np.ndarray, min_markers: int, keep: int,
               miss_cost: float = 4.0, max_nodes: int = 100000) -> np.ndarray:
    """Branch and bound over assignments marker -> point (or -1): the ``keep`` cheapest.

    ok (N, N, P, P) pairwise feasibility (:func:`compatibility`); E (N, N, P, P) pairwise cost
    (:func:`excess_cost`). The cost of an assignment is the sum of E over its assigned pairs
    plus ``miss_cost`` per missing marker; every pair must be feasible and at least min_markers
    assigned. Returns (S, N) int, cheapest first. Runs compiled (gamodel.track.startup.search_c,
    node for node the same search) where a C compiler is available, else :func:`labellings_py`.
    """
    from gamodel.track.startup import search_c
    order = _search_order_from_ok(ok)
    out = search_c.search(ok, E, order, min_markers, keep, miss_cost, max_nodes)
    if out is not None:
        return out
    return labellings_py(ok, E, min_markers, keep, miss_cost, max_nodes, order)


def labellings_py(ok: np.ndarray, E: np.ndarray, min_markers: int, keep: int,
                  miss_cost: float = 4.0, max_nodes: int = 100000, order=None) -> np.ndarray:
    """:func:`labellings` in Python: the reference the compiled search is checked against."""
    N, P = ok.shape[0], ok.shape[2]
    order = _search_order_from_ok(ok) if order is None else order
    heap, nodes = [], [0]  # max-heap by cost: (-cost, tiebreak, assignment)
    assign = np.full(N, -1)

    def dfs(depth_, cand, acc, cost, n_assigned):
        nodes[0] += 1
        full = len(heap) >= keep
        if nodes[0] > max_nodes or (full and cost >= -heap[0][0]) or \
                n_assigned + N - depth_ < min_markers:
            return
        if depth_ == N:
            heapq.heappush(heap, (-cost, nodes[0], assign.copy()))
            if len(heap) > keep:
                heapq.heappop(heap)
            return
        i = order[depth_]
        options = np.flatnonzero(cand[i])
        for a in options[np.argsort(acc[i, options], kind="stable")]:
            assign[i] = a
            nxt = cand & ok[i, :, a, :]
            nxt[:, a] = False
            dfs(depth_ + 1, nxt, acc + E[i, :, a, :], cost + acc[i, a], n_assigned + 1)
        assign[i] = -1
        dfs(depth_ + 1, cand, acc, cost + miss_cost, n_assigned)

    dfs(0, np.ones((N, P), bool), np.zeros((N, P)), 0.0, 0)
    out = [a for _, _, a in sorted(heap, key=lambda h: (-h[0], h[1]))]
    return np.array(out, int).reshape(-1, N)


def _search_order_from_ok(ok):
    """Most constrained marker first: fewest compatible point pairs with the others."""
    score = ok.reshape(ok.shape[0], ok.shape[1], -1).mean(2).sum(1)
    order = [int(np.argmin(score))]
    while len(order) < ok.shape[0]:
        rest = [i for i in range(ok.shape[0]) if i not in order]
        tight = {i: ok[i, order].reshape(len(order), -1).mean(1).min() for i in rest}
        order.append(min(rest, key=tight.get))
    return order


# ----------------------------------------------------------------------------- one labelling, 3D


def marker_array(module, X_points, assign) -> np.ndarray:
    """(N_MARKER, 3) metres: the labelled points, NaN for missing markers."""
    Xm = np.full((module.N_MARKER, 3), np.nan)
    Xm[assign >= 0] = X_points[assign[assign >= 0]]
    return Xm


def implausibility(module, X_points, assign, q, p, pose_scale: float = 0.005) -> float:
    """How far from neutral a labelling's pose must be: ``sum(((q' - neutral) / half range)^2)``
    over the joint angles (~1 per joint at its range's edge, 0 at neutral), q' = q refitted to
    the labelled points with that term weighted as a residual of ``pose_scale`` metres
    (:func:`gamodel.fitting.fit.fit_pose_3d`), so the directions the points leave free (a missing
    marker's joint) sit at neutral instead of wherever the fit left them. Breaks ties between
    labellings that fit the points equally well (a foot read backwards)."""
    Xm = marker_array(module, X_points, assign)
    q, _ = fit.fit_pose_3d(module, Xm, q, p, pose_scale=pose_scale, max_iter=15)
    j = lsq.joint_states(module)  # a heading has no neutral value
    return float(np.sum(((q - fit.neutral_pose(module)) / fit.half_ranges(module))[j] ** 2))


def fit_labelling(module, X_points, assign, p, s, rng):
    """Best pose for one labelling with p fixed: 3D fits from the neutral pose, then random
    starts within the limits until one fits well. Returns (q (N_STATE,), rms metres)."""
    Xm = marker_array(module, X_points, assign)
    starts = [fit.neutral_pose(module)] + list(fit.random_poses(module, s.n_starts - 1, rng))
    best = (None, np.inf)
    for q0 in starts:
        q, rms = fit.fit_pose_3d(module, Xm, fit.align_origin(module, Xm, q0, p), p)
        if rms < best[1]:
            best = (q, rms)
        if rms < 0.3 * s.fit3d_rms:
            break
    return best
