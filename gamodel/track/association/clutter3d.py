"""Unmodelled 3D points ("real clutter") in the association's likelihood.

The paper scores every detection not given to a marker as an independent false alarm of
density ``lambda_m`` per camera (gamodel.track.association.costs). Real recordings also carry markers
the model does not track (clusters, extra anatomical markers, a second person): each is one 3D
point, seen consistently in several cameras. Against independent 2-D false alarms, a marker
that takes such a point's K views gains ``-K ln lambda`` (about 14 nats per view for a
1920 x 1088 image), so a marker whose own point is hidden in one camera swaps to a nearby
unmodelled point seen in all of them, and the filter follows it (a sustained swap).

Here the detections of a multi-view-consistent tuple t (K >= 2 views whose reprojection
residuals pass a chi-square test) have a second explanation: one unmodelled point of density
``rho`` (points per m^3) detected with probability P_D, whose likelihood relative to K false
alarms is (``C(t)``, nats)::

    ln rho + 1.5 ln 2 pi + ln |Sigma_X|^1/2 + ln P_R(t) - K ln(2 pi sigma^2)
        + sum_{k in t} (ln P_D,k - ln lambda_k)

(the point marginalised around its triangulation, ``Sigma_X`` the triangulation covariance
from the mean depth / focal length, ``sigma`` the per-view residual std of P_R; cameras without
a view carry no term: the point may be seen there outside this marker's gate). Its opportunity
cost is ``o(t) = max(0, C(t))``. The points of a marker are its maximal consistent tuples, kept
greedily (largest o first) so that no two share a detection. A marker that takes detections from
a point F leaves F without them: tuple t owes ``o(F) - o(F \\ t)`` for each F it touches (for
the whole point ``o(F)``: its P_D, lambda and P_R terms cancel, so between two points the
predicted positions decide, not the number of views; taking part of a point owes more than
taking all of it).

The term only arbitrates between competing points: it applies to markers with two or more
points among their candidates, and each tuple pays its debt minus the smallest ``o`` of the
marker's points (never less than 0). So the cheapest point keeps the paper's cost and the
paper's take-or-miss decision is unchanged; a point seen in more views than the cheapest one no
longer wins by its view count. (The per-camera P_C terms count the prediction's uncertainty once
per view, so the absolute comparison "marker or unmodelled point" would wrongly drop markers
whose prediction is wide, e.g. hands in a golf swing; the relative one is free of that.)
``rho = 0`` switches the term off (the paper's model).
Written here because no tracking library models unlabelled 3D clutter for
multi-view assignment (Stone Soup's clutter models are per-sensor and uniform, like the paper's).
"""

from __future__ import annotations

import numpy as np

_LN2PI = float(np.log(2.0 * np.pi))
MAX_POINTS = 8  # candidate points (maximal consistent tuples) kept per marker


def tuple_log_terms(ccost: np.ndarray, dig: np.ndarray) -> np.ndarray:
    """Per-tuple sums (n, T) of per-camera clutter option terms ccost (M, n, J) over the
    option digits dig (M, T) (option 0 = no view)."""
    cam = np.arange(ccost.shape[0])[:, None]
    return ccost[cam, :, dig].sum(axis=0).T


def option_terms(pd: np.ndarray, log_fa: np.ndarray, J: int) -> np.ndarray:
    """Clutter option terms (M, n, J) from P_D (M, n) (0 where not in view) and ln lambda (M,):
    option 0 (no view) 0, options >= 1 ``ln P_D - ln lambda``. A camera where the tuple has no
    view carries no evidence about the unmodelled point: it may be seen there outside this
    marker's gate (charging it ``ln(1 - P_D)`` would make any point seen through the gate in
    few cameras look cheap to take)."""
    out = np.empty(pd.shape + (J,))
    out[:, :, 0] = 0.0
    out[:, :, 1:] = (np.log(np.maximum(pd, 1e-300)) - log_fa[:, None])[:, :, None]
    return out


def opportunity(log_rho: float, sigma: float, log_pr, scale, views, log_terms) -> np.ndarray:
    """o(t) = max(0, C(t)) (nats) of tuples: log_pr, scale (metres per ideal pixel, the mean
    depth / focal length), views (K >= 2) and log_terms (P_D and lambda sums), all (U,).
    Only tuples whose residuals pass a chi-square test (2K - 3 degrees of freedom, probability
    CONSISTENT) are points; the view terms would otherwise make a mix of two nearby points look
    like one."""
    k = np.asarray(views, dtype=int)
    log_vol = 3.0 * np.log(sigma * scale) + 1.5 * np.log(1.5 / k)
    c = log_rho + 1.5 * _LN2PI + log_vol + log_pr - k * np.log(2.0 * np.pi * sigma ** 2) + log_terms
    c = np.where(-2.0 * log_pr <= _chi2_limit(k), c, 0.0)
    return np.maximum(np.where(np.isfinite(c), c, 0.0), 0.0)


CONSISTENT = 0.99
_CHI2: dict = {}


def _chi2_limit(k: np.ndarray) -> np.ndarray:
    """chi2.ppf(CONSISTENT, 2k - 3) per entry of k (views, >= 2)."""
    top = int(k.max(initial=2))
    if top not in _CHI2:
        from scipy.special import gammaincinv  # chi2.ppf(p, d) = 2 P^-1(d / 2, p)
        _CHI2[top] = 2.0 * gammaincinv(np.maximum(2 * np.arange(top + 1) - 3, 1) / 2.0, CONSISTENT)
    return _CHI2[top][k]


def table_terms(tup, pr, pd_fa, shared, dig, rho_sigma) -> np.ndarray:
    """The term (n, T) of per-marker tuple tables: tup (n, T, M) their detection tuples; pr =
    (ok, ln P_R, scale), each (n, T), the entries P_R scored and their scores; pd_fa = (P_D
    (M, n), ln lambda (M,)); shared (M, Q) bool detections two or more markers gate; dig (M, T)
    the option digits; rho_sigma = (ln rho, P_R's sigma px)."""
    ok, log_pr, scale = pr
    J = int(dig.max(initial=0)) + 1
    terms = tuple_log_terms(option_terms(*pd_fa, J), dig)
    o = np.zeros(ok.shape)
    o[ok] = opportunity(*rho_sigma, log_pr[ok], scale[ok], (tup >= 0).sum(axis=2)[ok], terms[ok])
    o[shared_tuples(tup, shared)] = 0.0
    return point_terms(o, dig, J)


def shared_tuples(tup: np.ndarray, shared: np.ndarray) -> np.ndarray:
    """(n, T) bool: the tuple tup (n, T, M) (detection index per camera, -1 none) uses a
    detection that two or more markers gate (shared (M, Q) bool). Such a point is more likely
    another marker's than unmodelled: it is no candidate."""
    M = shared.shape[0]
    pad = np.concatenate([shared, np.zeros((M, 1), dtype=bool)], axis=1)  # column -1: no view
    return pad[np.arange(M), tup].any(axis=-1)


def point_terms(o: np.ndarray, dig: np.ndarray, J: int) -> np.ndarray:
    """The cost (n, T) each tuple pays for breaking up candidate points.

    o (n, T) opportunity of every tuple of every marker (0 = not a point); dig (M, T) the
    option digits of the tuple columns, camera 0 most significant (as ``np.indices``), J the
    options per camera. Points F are tuples with o > 0 that no one-view-larger tuple with o > 0
    contains, kept greedily (largest o first, at most MAX_POINTS) so that no two share a
    detection. A tuple pays ``o(F) - o(F \\ t)`` for each point F it shares a detection with,
    minus the smallest o of the marker's points (never below 0); markers with fewer than two
    points pay nothing."""
    n, T = o.shape
    weights = J ** np.arange(dig.shape[0] - 1, -1, -1)
    maximal = (o > 0) & ~_has_superset(o, dig, weights, J)
    if n == 0 or not maximal.any():
        return np.zeros((n, T))
    k = min(MAX_POINTS, T)
    r = np.arange(n)[:, None]
    score = np.where(maximal, o, -1.0)
    top = np.argsort(-score, axis=1, kind="stable")[:, :k]             # best points first
    oF = o[r, top]                                                     # (n, k)
    dF = dig[:, top]                                                   # (M, n, k)
    okF = _disjoint(dF, maximal[r, top])
    okF &= okF.sum(axis=1, keepdims=True) >= 2  # only where points compete for the marker
    inter = (dig[:, None, :, None] == dF[:, :, None, :]) & (dF != 0)[:, :, None, :]  # (M, n, T, k)
    hit = inter.any(axis=0) & okF[:, None, :]
    col = np.tensordot(weights, np.where(inter, 0, dF[:, :, None, :]), axes=(0, 0))  # (n, T, k)
    o_rest = o[r[:, :, None], col]
    pay = np.where(hit, oF[:, None, :] - o_rest, 0.0).sum(axis=2)
    o_min = np.where(okF, oF, np.inf).min(axis=1, keepdims=True)
    return np.where(np.isfinite(o_min), np.maximum(pay - o_min, 0.0), 0.0)


def _disjoint(dF, ok) -> np.ndarray:
    """(n, k) bool: the points (sorted best first) kept greedily so that no two share a
    detection, i.e. a partition of the detections into unmodelled points."""
    nz = dF != 0
    overlap = ((dF[:, :, :, None] == dF[:, :, None, :]) & nz[:, :, :, None]).any(axis=0)
    keep = np.zeros(ok.shape, dtype=bool)
    for i in range(ok.shape[1]):
        keep[:, i] = ok[:, i] & ~(overlap[:, i, :i] & keep[:, :i]).any(axis=1)
    return keep


def _has_superset(o, dig, weights, J) -> np.ndarray:
    """(n, T) bool: some tuple with one more view (any option in a camera t leaves empty)
    has o > 0."""
    out = np.zeros(o.shape, dtype=bool)
    for m, w in enumerate(weights.tolist()):
        free = np.flatnonzero(dig[m] == 0)
        for j in range(1, J):
            out[:, free] |= o[:, free + j * w] > 0
    return out
