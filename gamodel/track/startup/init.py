"""Automatic start-up from unlabeled detections: which bright point is which marker, and the pose.

:func:`initialise` takes a short window of frames (per camera, unlabeled pixel detections with
false alarms and misses) and returns the pose, velocity and subject parameters to start a filter:

1. **3D candidates** (one frame): detections of every camera pair are matched by symmetric
   epipolar distance, each match is triangulated, extended with the nearest detection in every
   other camera, re-triangulated and kept when its reprojection residual is small; then a greedy
   pass (most views first, then lowest residual) uses each detection at most once.
2. **Labelling**: the model's kinematic structure bounds every marker pair's distance and
   difference vector (sampled over poses within the joint limits with p at its YAML values,
   widened by ``fixed_tol`` + ``abs_tol``; lengths are fixed here even with ``fit_lengths``,
   docs/fitting.md). A depth-first search over labellings (a point per marker, or
   "missing") keeps only those whose every assigned pair respects those bounds -- the rods' lengths
   decide which points can be neighbours, and the difference vectors give the up/down and left/right
   cues the limits imply (:mod:`gamodel.track.startup.labelling`). The best labellings are fitted by least squares (3D, joint limits as
   bounds); most markers and the smallest residual win, ties (within noise) go to the pose
   nearest neutral.
3. **Window refinement**: the pose is propagated through the window frame by frame (2D association
   by gated assignment of predicted marker images, per-frame 2D fits), then all frames are fitted
   together on the 2D detections with shared subject parameters (``fit_lengths``: two passes,
   associations at ``first_gate_px`` then ``gate_px``) and a robust loss
   (:mod:`gamodel.track.startup.window`, :func:`gamodel.fitting.fit.fit_2d`). Velocities come from a polynomial
   fit over the window.

Raises :class:`InitFailed` when the window holds no consistent body (the pipeline retries later).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from threadpoolctl import threadpool_limits

from gamodel.fitting import fit, lsq
from gamodel.runtime.backend import packed_cameras
from gamodel.vision.projection import depth, project
from gamodel.track.startup import labelling
from gamodel.track.startup.config import InitSettings
from gamodel.track.startup.window import associate, inlier_rms, param_prior, start_frame, window_fit
from gamodel.vision.triangulate import epipolar_distance_ideal, ideal_pixels, triangulate_batch


class InitFailed(RuntimeError):
    """No consistent body in the window (too few 3D points, no labelling, or a poor fit)."""


@dataclass
class InitResult:
    """Start-up estimate. q, qdot: (N_STATE,) at window frame ``frame_offset`` (metres, radians,
    per second); p: (N_PARAM,); residual_px: RMS reprojection residual over the window's
    associated detections; labels: per camera (n_det,) marker index or -1 at ``frame_offset``;
    Q: (F, N_STATE) fitted pose of every window frame; per_marker_px: (N_MARKER,)."""

    q: np.ndarray
    qdot: np.ndarray
    p: np.ndarray
    frame_offset: int
    residual_px: float
    labels: list
    Q: np.ndarray = field(repr=False)
    per_marker_px: np.ndarray = field(repr=False)
    markers_seen: int = 0  # (frame, marker) pairs of the window its fit associated
    cost: float = 0.0      # the window fit's final objective (residuals, priors, smoothness)


# ----------------------------------------------------------------------------- 3D candidates


def camera_pairs(cams, all_up_to: int = 12, partners: int = 6) -> list[tuple[int, int]]:
    """The camera pairs whose epipolar matches seed the 3D candidates: every pair of a rig of up
    to ``all_up_to`` cameras; in a larger rig each camera with its ``partners`` best-placed
    others (optical axes closest to 90 degrees apart: the best-conditioned rays), so the pairs
    grow linearly with the cameras instead of quadratically (65 cameras: 2,080 pairs -> < 390);
    the other views of a point join it afterwards (:func:`_extend`)."""
    M = len(cams)
    if M <= all_up_to:
        return [(a, b) for a in range(M) for b in range(a + 1, M)]
    axes = np.asarray(cams)[:, 15:18]  # the third row of R: each optical axis in the world
    sin = np.sqrt(np.clip(1.0 - (axes @ axes.T) ** 2, 0.0, 1.0))
    np.fill_diagonal(sin, -1.0)
    best = np.argsort(-sin, axis=1, kind="stable")[:, :partners]
    return sorted({(min(a, b), max(a, b)) for a in range(M) for b in best[a]})


def _pair_rows(cams, dets, epi_px) -> np.ndarray:
    """Detection index rows (R, M) (-1 = view unused) of every epipolar-consistent camera pair
    of :func:`camera_pairs`."""
    M, rows = len(cams), []
    ideal = [ideal_pixels(d, c) if len(d) else None for d, c in zip(dets, cams)]
    for a, b in camera_pairs(cams):
        if len(dets[a]) and len(dets[b]):
            d = epipolar_distance_ideal(ideal[a], ideal[b], cams[a], cams[b])
            ia, ib = np.nonzero(d < epi_px)
            r = np.full((len(ia), M), -1)
            r[:, a], r[:, b] = ia, ib
            rows.append(r)
    return np.concatenate(rows) if rows else np.zeros((0, M), int)


def _triangulate_rows(cams, dets, rows):
    """Triangulate rows (R, M) of detection indices. Returns X (R, 3) m and residuals (R, M) px."""
    uv = np.zeros(rows.shape + (2,))
    for m in range(rows.shape[1]):
        used = rows[:, m] >= 0
        uv[used, m] = dets[m][rows[used, m]]
    return triangulate_batch(uv, cams, rows >= 0)


def _extend(cams, dets, rows, X, gate_px) -> np.ndarray:
    """Add to each row, in every camera it lacks, the nearest detection within gate_px of X's image."""
    rows = rows.copy()
    for m in range(rows.shape[1]):
        todo = (rows[:, m] < 0) & np.isfinite(X).all(1)
        if not len(dets[m]) or not todo.any():
            continue
        d = np.linalg.norm(project(X[todo], cams[m])[:, None] - dets[m][None], axis=2)
        near = d.argmin(1)
        ok = (d[np.arange(len(near)), near] < gate_px) & (depth(X[todo], cams[m]) > 0)
        rows[np.flatnonzero(todo)[ok], m] = near[ok]
    return rows


def candidate_points(cams, dets, s: InitSettings | None = None):
    """3D points from one frame of unlabeled detections.

    cams: packed (M, 21); dets: M arrays (n_m, 2) pixels. Returns X (P, 3) metres, views (P, M)
    detection index per camera (-1 none) and rms (P,) reprojection residual in px; each detection
    is used by at most one point, points with more views first.
    """
    s = s or InitSettings()
    rows = _pair_rows(cams, dets, s.epipolar_px)
    if not len(rows):
        return np.zeros((0, 3)), np.zeros((0, len(cams)), int), np.zeros(0)
    X, _ = _triangulate_rows(cams, dets, rows)
    rows = np.unique(np.vstack([rows, _extend(cams, dets, rows, X, s.extend_px)]), axis=0)
    X, res = _triangulate_rows(cams, dets, rows)
    front = np.all([(depth(X, c) > 0) | (rows[:, m] < 0) for m, c in enumerate(cams)], axis=0)
    worst = np.nanmax(np.where(rows >= 0, res, 0.0), axis=1)
    keep = front & np.isfinite(X).all(1) & (worst < s.reproj_px)
    rows, X, res = rows[keep], X[keep], res[keep]
    rms = np.sqrt(np.nanmean(np.where(rows >= 0, res, np.nan) ** 2, axis=1))
    return _greedy(rows, X, rms)


def _greedy(rows, X, rms):
    """Accept rows by (views desc, rms asc) while none of their detections is taken."""
    order = np.lexsort((rms, -(rows >= 0).sum(1)))
    taken = [set() for _ in range(rows.shape[1])]
    keep = []
    for i in order:
        views = [(m, d) for m, d in enumerate(rows[i]) if d >= 0]
        if all(d not in taken[m] for m, d in views):
            keep.append(i)
            for m, d in views:
                taken[m].add(d)
    keep = np.array(keep, int)
    return X[keep], rows[keep], rms[keep]


# ----------------------------------------------------------------------------- one frame, 3D


def label_frame(module, X_points, p, fit_lengths, s: InitSettings, keep: int = 1):
    """Label one frame's 3D points (P, 3) and fit its pose.

    Labellings allowed by the kinematic bounds are ranked by branch and bound on the summed
    distance excess beyond the sampled ranges plus a penalty per missing marker
    (:func:`labellings`); the best ``n_labellings`` are fitted in 3D and scored by
    ``sum(residual^2) / sigma^2 + 9 * missing`` (sigma 5 mm; a missing marker costs a 3-sigma
    residual). With ``fit_lengths`` the bounds allow any subject within ``length_tol`` of
    the YAML lengths and each labelling's fit estimates them (the prior of
    :func:`gamodel.track.startup.window.param_prior`). Returns (q (N_STATE,), p (N_PARAM,),
    assign (N_MARKER,) point or -1, rms m), or with ``keep`` > 1 a list of up to ``keep`` of
    them, best first. Raises InitFailed when no labelling with enough markers fits within
    ``fit3d_rms``.
    """
    need = _min_markers(module, s)
    if len(X_points) < need:
        raise InitFailed(f"only {len(X_points)} 3D points (need {need})")
    rel = s.length_tol if fit_lengths else s.fixed_tol
    b = labelling.pair_bounds(module, p, rel, s.abs_tol, s.samples, s.seed)
    if fit_lengths:
        b = labelling.widened(b, rel)
    S = labelling.labellings(labelling.compatibility(b, X_points),
                               labelling.excess_cost(b, X_points), need,
                               s.n_free_labellings if fit_lengths else s.n_labellings,
                               max_nodes=s.max_nodes)
    if not len(S):
        raise InitFailed("no labelling of the 3D points fits the model's kinematics")
    ranked = _ranked_labellings(module, X_points, S, p, fit_lengths, s, keep)
    if not ranked:
        raise InitFailed(f"no labelled 3D fit within {s.fit3d_rms * 1e3:.0f} mm")
    return ranked if keep > 1 else ranked[0]


def _ranked_labellings(module, X_points, S, p, fit_lengths, s, keep):
    """Fit each assignment of S (in order); the ``keep`` best (q, p, assign, rms), best first."""
    rng, found = np.random.default_rng(s.seed), []
    for a in S:
        n_miss = int((a < 0).sum())
        bound = found[min(keep, len(found)) - 1][0] if len(found) >= keep else np.inf
        if (len(a) - n_miss) * (s.noise_floor / 0.005) ** 2 + 9.0 * n_miss >= bound:
            continue  # the least this labelling can cost
        q, rms = labelling.fit_labelling(module, X_points, a, p, s, rng)
        p_a = p
        if fit_lengths and module.N_PARAM:
            q, p_a, rms = _fit_subject(module, X_points, a, q, p, s)
        if rms >= s.fit3d_rms:
            continue
        cost = _labelling_cost(module, X_points, a, q, p_a, rms, s, bound)
        found = sorted(found + [(cost, len(found), (q, p_a, a, rms))], key=lambda f: f[:2])[:keep]
    return [f[2] for f in found]


def _fit_subject(module, X_points, a, q, p, s):
    """One labelling's pose and subject parameters in 3D (the anthropometric prior)."""
    Xm = labelling.marker_array(module, X_points, a)[None]
    r = fit.fit_3d(module, Xm, q[None], p, True, sigma=0.002, prior_sigma=param_prior(module, s),
                   solver="lm", max_nfev=30, hold="rigid")
    return r.Q[0], r.p, r.rms * 1e-3


def _labelling_cost(module, X_points, a, q, p, rms, s: InitSettings, bound=np.inf) -> float:
    """Score of one fitted labelling a: ``n_seen * max(rms, noise_floor)^2 / (5 mm)^2 +
    9 * n_miss + plausibility * labelling.implausibility``. Residuals below the 3D points'
    noise do not tell labellings apart, so among those the pose nearer neutral (relative to the
    joint ranges) wins; a misfit of a few cm still outweighs any pose. The pose term (a refit)
    is skipped when the rest already reaches ``bound``."""
    n_miss = int((a < 0).sum())
    cost = (len(a) - n_miss) * (max(rms, s.noise_floor) / 0.005) ** 2 + 9.0 * n_miss
    if s.plausibility and cost < bound:
        cost += s.plausibility * labelling.implausibility(module, X_points, a, q, p, s.pose_scale)
    return cost


def _min_markers(module, s: InitSettings) -> int:
    return s.min_markers or max(3, math.ceil(0.6 * module.N_MARKER))


# ----------------------------------------------------------------------------- 2D, window


def _fit_frame(module, cams, q0, p, dets, s: InitSettings):
    """Associate (wide gate), fit, re-associate (tight gate), fit: one frame, p fixed."""
    q, lo, hi = q0, *lsq.state_bounds(module)
    sigma = float(getattr(module, "MEASUREMENT_NOISE_PX", 1.0))
    for gate in (s.wide_gate_px, s.gate_px):
        obs, _ = associate(module, cams, q, p, dets, gate)
        if len(obs.pairs) < 3:
            return q0
        target = obs.uv.ravel()
        G = lsq.gauge_rows(module) * sigma  # in pixels of the measurement noise
        q = lsq.solve_lm(lambda x: np.r_[module.measure(x, cams, obs.pairs, p)[0] - target, G @ x],
                         lambda x: np.vstack([module.measure(x, cams, obs.pairs, p)[1], G]), q,
                         lo, hi, "soft_l1", 3.0 * sigma, max_iter=15)[0]
    return q


def _propagate(module, cams, window, r, q_r, p, s: InitSettings) -> np.ndarray:
    """Poses (F, N_STATE) of every window frame, fitted outward from reference frame r."""
    Q = np.zeros((len(window), module.N_STATE))
    Q[r] = _fit_frame(module, cams, q_r, p, window[r], s)
    for step in (1, -1):
        prev, prev2 = Q[r], None
        for t in range(r + step, len(window) if step > 0 else -1, step):
            guess = prev if prev2 is None else prev + (prev - prev2)
            Q[t] = _fit_frame(module, cams, guess, p, window[t], s)
            prev, prev2 = Q[t], prev
    return Q


def _velocity(Q: np.ndarray, fps: float, t0: int) -> np.ndarray:
    """d q / d t (N_STATE,) at frame t0 from a polynomial fit (degree <= 2) over Q (F, N_STATE)."""
    F = len(Q)
    if F < 2:
        return np.zeros(Q.shape[1])
    t = (np.arange(F) - t0) / fps
    coef = np.polyfit(t, Q, min(2, F - 2) if F > 3 else 1)
    return coef[-2]


# ----------------------------------------------------------------------------- entry point


def _reference_frames(cams, window, s: InitSettings):
    """Window frames ordered by how many 3D points they give (most first), with those points."""
    pts = [candidate_points(cams, [np.asarray(d, float).reshape(-1, 2) for d in f], s)
           for f in window]
    order = sorted(range(len(window)), key=lambda t: (-len(pts[t][0]), t))
    return order, pts


def initialise(module, cams, detections_window, fps: float, fit_lengths: bool = True,
               p=None, settings: InitSettings | None = None, tries: int = 3) -> InitResult:
    """Start-up without user input from a window of unlabeled detections.

    module: generated model; cams: list of Camera or packed (M, 21); detections_window: F frames,
    each M arrays (n_m, 2) pixels; fps: frames per second; fit_lengths: fit the subject
    parameters (else keep p / DEFAULT_PARAMS). Tries the ``tries`` richest frames as reference.
    Raises InitFailed when no consistent body is found.
    """
    s = settings or InitSettings()
    cams, module = packed_cameras(cams), fit.FastBackend(module)
    window = [[np.asarray(d, float).reshape(-1, 2) for d in f] for f in detections_window]
    if not window:
        raise InitFailed("empty window")
    p0 = np.asarray(module.DEFAULT_PARAMS if p is None else p, float)
    with threadpool_limits(1, user_api="blas"):  # small matrices: threads only cost
        order, pts = _reference_frames(cams, window, s)
        errors = []
        for r in order[:tries]:
            try:
                return _from_reference(module, cams, window, fps, r, pts, p0, fit_lengths, s)
            except InitFailed as err:
                errors.append(f"frame {r}: {err}")
    raise InitFailed("; ".join(errors))


def _from_reference(module, cams, window, fps, r, pts, p0, fit_lengths, s):
    # The YAML lengths first, fixed while labelling even with fit_lengths (tight bounds tell
    # labellings apart best; the window fit then estimates the parameters). Unless that
    # explains nearly every marker of the window, also the population search: loose bounds,
    # lengths fitted per labelling (a subject far from the YAML values, whom the YAML lengths
    # label wrongly yet within the residual threshold: a few markers fitted, the rest left out);
    # since a wrong labelling can then fit its own frame as well, its best few are each
    # checked on the whole window, and the result seeing most markers wins.
    found, first, search = [], None, fit_lengths and _lengths_only(module)
    try:
        found.append(label_frame(module, pts[r][0], p0, False, s))
        fast = _window_result(module, cams, window, fps, r, pts, *found[0][:2], fit_lengths, s)
        if not search or _complete(module, window, fast, s):
            return fast
    except InitFailed as err:
        if not search:
            raise
        first, fast = str(err), None
    try:
        found = label_frame(module, pts[r][0], p0, True, s, keep=s.n_window_checks)
    except InitFailed as err:
        if fast is not None:
            return fast
        raise InitFailed(f"{first}; with the lengths free: {err}") from None
    return _best_on_window(module, cams, window, fps, r, pts, found, s, fast)


def _lengths_only(module) -> bool:
    """Whether the population search may run: the model estimates lengths and no marker
    offsets. With offsets free too (a skin-marker set: hdm05_lower's 60 parameters) free
    lengths let a wrong labelling fit the whole window (HDM05 walking, 3 cameras: thighs fitted
    at 0.22 m, every marker 0.8 m off, within the residual threshold), so those models keep the
    YAML-length labelling alone and wait for a window it labels (docs/fitting.md)."""
    names = list(module.PARAM_NAMES)
    return bool(names) and all(n.endswith(".length") for n in names)


def _complete(module, window, res, s) -> bool:
    """The window fit associated at least ``complete_frac`` of its (frame, marker) pairs."""
    return res.markers_seen >= s.complete_frac * len(window) * module.N_MARKER


def _best_on_window(module, cams, window, fps, r, pts, found, s, best=None):
    """The labelling of ``found`` whose window fit sees the most markers, then has the lowest
    objective (its residuals and the anthropometric prior: of two labellings that fit as well,
    the one needing the less unusual subject), or ``best``, an InitResult already made, if
    none beats it."""
    key, errors = None if best is None else (-best.markers_seen, best.cost), []
    for q_r, p, _, _ in found:
        try:
            res = _window_result(module, cams, window, fps, r, pts, q_r, p, True, s, "rigid")
        except InitFailed as err:
            errors.append(str(err))
            continue
        k = (-res.markers_seen, res.cost)
        if key is None or k < key:
            best, key = res, k
    if best is None:
        raise InitFailed("with the lengths free: " + "; ".join(errors))
    return best


def _window_result(module, cams, window, fps, r, pts, q_r, p, fit_lengths, s, hold="auto"):
    """The labelling of frame r (pose q_r, parameters p) propagated and fitted over the window
    (``hold``: "rigid" for the population search, gamodel.fitting.fit.fit_3d)."""
    Q = _propagate(module, cams, window, r, q_r, p, s)
    res, obs = window_fit(module, cams, window, Q, p, fit_lengths, s, [v for _, v, _ in pts], hold)
    counts = [len(np.unique(o.pairs[:, 1])) if len(o.pairs) else 0 for o in obs]
    rms = inlier_rms(res, s.gate_px)
    need = _min_markers(module, s)
    if rms > s.max_residual_px or max(counts) < need:
        raise InitFailed(f"window fit residual {rms:.2f} px with {max(counts)} markers seen")
    t0 = start_frame(module, res.Q, res.p, np.array(counts) >= need)
    _, labels = associate(module, cams, res.Q[t0], res.p, window[t0], s.gate_px)
    return InitResult(q=res.Q[t0], qdot=_velocity(res.Q, fps, t0), p=res.p, frame_offset=t0,
                      residual_px=rms, labels=labels, Q=res.Q, per_marker_px=res.per_marker,
                      markers_seen=int(np.sum(counts)), cost=float(res.cost))
