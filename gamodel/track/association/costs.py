"""The association's likelihood: the one scoring model every search path of a frame uses.

Costs are negative log-likelihood ratios (nats, lower is better), the frame likelihood divided
by ``lambda^Q`` (every detection a false alarm), so only assigned pairs and misses carry terms.
In camera m:

* gated pair (marker n, detection q): ``-[ln P_D + ln N(z_q; uv_n, S_n) - ln lambda_m]``,
  ``lambda_m = false_alarm_rate / (w h)`` the false-alarm density (px^-2);
* marker n missed: ``-ln(1 - P_D)``; markers not ``valid`` in the camera have P_D = 0 (cost 0).

Per marker, the detection tuple t (one detection or none per camera) it receives adds
``-ln P_R(t)`` (multi-view consistency, :class:`gamodel.vision.triangulate.TupleScorer`), the
3D-clutter term (:mod:`gamodel.track.association.clutter3d`) and the absence term
(:func:`with_absence`). A joint hypothesis costs the sum over markers of these tuple costs, so
the tables path, the fast path and the Murty path, which search the same joint space
differently, give a hypothesis the same cost.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.track.association import clutter3d
from gamodel.track.association.tables import digits

__all__ = ["DEFAULT_PD", "DEFAULT_PR_SIGMA_PX", "clip_pd", "log_false_alarm", "pair_costs",
           "miss_costs", "with_absence", "absence_terms", "FrameTerms", "shared_detections",
           "score_tables", "clutter_table"]

DEFAULT_PD = 0.95  # P_D where the caller gives none (the occlusion model's unoccluded value)
DEFAULT_PR_SIGMA_PX = 1.0  # P_R's residual std when the configuration leaves it unresolved
PD_RANGE = (1e-4, 1.0 - 1e-6)  # keeps ln P_D and ln(1 - P_D) finite
_LOG2PI = float(np.log(2.0 * np.pi))


def clip_pd(pd, valid: np.ndarray) -> np.ndarray:
    """P_D (M, N) clipped to PD_RANGE, 0 where not ``valid``; pd None = DEFAULT_PD."""
    pd = np.full(valid.shape, DEFAULT_PD) if pd is None else np.asarray(pd, dtype=float)
    return np.where(valid, np.minimum(np.maximum(pd, PD_RANGE[0]), PD_RANGE[1]), 0.0)


def log_false_alarm(rate: float, image_sizes) -> np.ndarray:
    """ln lambda_m (M,): the false-alarm density per camera (px^-2), uniform over the image."""
    area = np.prod(np.asarray(image_sizes, dtype=float), axis=1)
    return np.log(max(rate, 1e-12) / area)


def pair_costs(d2, logdet, pd, log_fa):
    """Pair costs from the squared Mahalanobis distances, ln det S, P_D and ln lambda
    (elementwise, any matching shapes)."""
    ll = -0.5 * d2 - _LOG2PI - 0.5 * logdet
    return -(np.log(pd) + ll - log_fa)


def miss_costs(pd: np.ndarray) -> np.ndarray:
    """Miss costs ``-ln(1 - P_D)`` (elementwise)."""
    return -np.log1p(-pd)


def _absent(miss_total, p_absent: float):
    """Cost of "missed everywhere or absent": ``-ln((1 - p) exp(-miss_total) + p)``."""
    return -np.logaddexp(np.log1p(-p_absent) - miss_total, np.log(p_absent))


def with_absence(tot: np.ndarray, none: np.ndarray, p_absent: float) -> None:
    """A marker is absent from the whole frame with probability p_absent (a recording's gap:
    the marker fell off, or no camera saw it). In place on tuple costs tot: the "missed
    everywhere" tuples (``none``, tot's shape) cost ``-ln((1 - p) prod_m (1 - P_D) + p)``,
    every other tuple ``-ln(1 - p)`` more. Infeasible (inf) entries stay inf."""
    none = none & np.isfinite(tot)
    tot[none] = _absent(tot[none], p_absent)
    tot[~none] -= np.log1p(-p_absent)


def absence_terms(miss_total: np.ndarray, none: np.ndarray, p_absent: float) -> np.ndarray:
    """What :func:`with_absence` adds to tuples (U,) of markers whose miss costs sum to
    miss_total (U,), for search paths that sum the per-camera costs themselves."""
    if p_absent <= 0:
        return np.zeros(none.shape)
    return np.where(none, _absent(miss_total, p_absent) - miss_total, -np.log1p(-p_absent))


@dataclass
class FrameTerms:
    """Per-frame inputs of the tuple terms: pd (M, N) clipped P_D; log_fa (M,) ln lambda;
    shared (M, Q) bool detections two or more markers gate; n_cand (N,) gated detections per
    marker over all cameras."""
    pd: np.ndarray
    log_fa: np.ndarray
    shared: np.ndarray
    n_cand: np.ndarray


def shared_detections(cam: np.ndarray, cols: np.ndarray, M: int) -> np.ndarray:
    """(M, Q) bool: detections gated by two or more markers, from a frame's distinct gated
    pairs (cam, cols)."""
    Q = int(cols.max(initial=-1)) + 1
    return np.bincount(cam * Q + cols, minlength=M * Q).reshape(M, Q) > 1


def _pr(tot, tup, scorer, keys, model):
    """Subtract ln P_R from every finite tuple with >= 2 views (in place); returns (ok (n, T),
    ln P_R (n, T), scale (n, T)) with zeros where not ok, or None without P_R."""
    M = tup.shape[2]
    if not model.use_pr or M < 2:
        return None
    views = tup >= 0
    ok = (tot < np.inf) & (views.sum(axis=2) >= 2)
    log_pr, scale = np.zeros(tot.shape), np.zeros(tot.shape)
    log_pr[ok], scale[ok] = scorer.consistency(keys[ok], views[ok], range(M), model.pr_sigma_px)
    tot[ok] -= log_pr[ok]
    return ok, log_pr, scale


def _clutter(tup, pr, J, rows, frame: FrameTerms, model) -> np.ndarray:
    """The 3D-clutter term (len(rows), T) of the table rows ``rows`` (markers ``frame`` index)."""
    sub = tuple(x[rows[0]] for x in pr)
    return clutter3d.table_terms(tup[rows[0]], sub, (frame.pd[:, rows[1]], frame.log_fa),
                                 frame.shared, digits(J, tup.shape[2]),
                                 (np.log(model.clutter_density), model.pr_sigma_px))


def _clutter_rows(markers, frame: FrameTerms, model):
    """(table rows, their markers) that may hold two competing points: two disjoint points of
    >= 2 views each need >= 4 candidates."""
    if model.clutter_density <= 0:
        return None
    sel = np.flatnonzero(frame.n_cand[markers] >= 4)
    return (sel, markers[sel]) if sel.size else None


def score_tables(tot, tup, J, scorer, keys, markers, frame: FrameTerms, model) -> None:
    """Add the tuple terms to per-marker tables in place: tot (n, T) per-camera cost sums of the
    detection tuples tup (n, T, M) (J options per camera) of ``markers`` (n,); scorer a
    :class:`TupleScorer` whose entries ``keys`` (n, T, M) name those detections; model the
    :class:`AssociationConfig` (use_pr, pr_sigma_px, clutter_density, p_absent)."""
    pr = _pr(tot, tup, scorer, keys, model)
    rows = _clutter_rows(markers, frame, model) if pr is not None else None
    if rows is not None:
        tot[rows[0]] += _clutter(tup, pr, J, rows, frame, model)
    if model.p_absent > 0:
        with_absence(tot, (tup < 0).all(axis=2), model.p_absent)


def clutter_table(tot, tup, J, scorer, marker: int, frame: FrameTerms, model):
    """The 3D-clutter term (T,) of one marker's table (tot (1, T), tup (1, T, M) as in
    :func:`score_tables`), or None where it is 0 (for the Murty path, which sums the other
    terms itself)."""
    markers = np.array([marker])
    rows = _clutter_rows(markers, frame, model)
    if rows is None or not model.use_pr or tup.shape[2] < 2:
        return None
    pr = _pr(tot.copy(), tup, scorer, tup, model)
    return _clutter(tup, pr, J, rows, frame, model)[0]
