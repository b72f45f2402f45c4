"""Subject fitting: poses q_t per frame and shared subject parameters p by nonlinear least squares.

Two data kinds, one machinery: the generated closed-form Jacobians, joint limits as bounds, a
sparse block-arrow Jacobian when many frames share p, solved by a projected Levenberg-Marquardt on
the sparse normal equations (default) or ``scipy.optimize.least_squares`` (trf + lsmr):

- :func:`fit_3d` fits labelled 3D marker trajectories ``X (T, N_MARKER, 3)`` (metres, NaN gaps),
  using ``markers`` / ``markers_jacobian`` / ``params_jacobian``;
- :func:`fit_2d` fits labelled 2D detections through the generated ``measure``; the pixel
  Jacobian wrt p is ``H[:, a] @ params_jacobian``, because every marker moves rigidly with the
  origin a (``d marker / d a = I``), so the origin columns of H are exactly ``d uv / d X``.

Residuals are normalised by a noise scale (``sigma``: metres for 3D, pixels for 2D) so that a
robust loss (``loss="soft_l1"``, ``f_scale`` in sigmas) and a weak prior on p (``prior_sigma``,
metres) combine consistently. Results report the RMS residual per marker in mm (3D) or px (2D).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.errors import InputError
from gamodel.fitting.lsq import (
    Problem2D,
    Problem3D,
    joint_states,
    observability_states,
    solve_lm,
    state_bounds,
    union_directions,
    unobservable_directions,
)
from gamodel.runtime.backend import packed_cameras


@dataclass
class FitResult:
    """Outcome of a fit.

    Q: (T, N_STATE) poses; p: (N_PARAM,) subject parameters; per_marker: (N_MARKER,) RMS residual
    per marker in ``unit`` (NaN when never observed); rms: overall RMS in ``unit``;
    residuals: (T, N_MARKER) 3D distance (mm) or 2D image distance RMS over cameras (px), NaN
    where unobserved; unit: "mm" or "px"; cost: final least-squares cost (normalised units).
    """

    Q: np.ndarray
    p: np.ndarray
    per_marker: np.ndarray
    rms: float
    residuals: np.ndarray
    unit: str
    cost: float
    success: bool
    nfev: int
    message: str


# ----------------------------------------------------------------------------- backend


class FastBackend:
    """A generated module whose functions come from its compiled backend ``module.c`` (when it
    has one) and whose constants come from the module itself."""

    _FUNCS = ("markers", "markers_jacobian", "params_jacobian", "markers_batch",
              "markers_jacobian_batch", "measure", "measure_batch", "joints", "joints_batch")

    def __init__(self, module):
        self._module = getattr(module, "_module", module)
        self._fast = getattr(self._module, "c", None) or self._module

    def __getattr__(self, name):
        return getattr(self._fast if name in self._FUNCS else self._module, name)


def neutral_pose(module) -> np.ndarray:
    """A q (N_STATE,) with the origin at 0 and every angle at 0 (or the limit midpoint if 0 is
    outside the limits), radians."""
    lo, hi = state_bounds(module)
    q = np.zeros(module.N_STATE)
    out = (q < lo) | (q > hi)
    q[out] = 0.5 * (lo[out] + hi[out])
    return q


def wrap_turns(module, q: np.ndarray) -> np.ndarray:
    """q (..., N_STATE) with every angle whose limits allow a whole turn either way (a wide yaw,
    [-720, 720]) taken by whole turns into [-pi, pi): the same pose, away from the bounds.

    A wide yaw bound is there so a heading never stops at it, but an optimiser started at 700
    degrees stops at 720 when the pose wants 730 (= 10): on a turning take (CMU karate) such
    frames kept the pelvis 6 cm off its markers."""
    lo, hi = state_bounds(module)
    turn = np.isfinite(lo) & np.isfinite(hi) & (lo <= -2 * np.pi) & (hi >= 2 * np.pi)
    q = np.array(q, dtype=float)
    q[..., turn] = (q[..., turn] + np.pi) % (2 * np.pi) - np.pi
    return q


# ----------------------------------------------------------------------------- 3D, one frame


def half_ranges(module) -> np.ndarray:
    """(N_STATE,) half of each coordinate's limit range (pi where unlimited), radians."""
    lo, hi = state_bounds(module)
    return 0.5 * (np.where(np.isfinite(hi), hi, np.pi) - np.where(np.isfinite(lo), lo, -np.pi))


def fit_pose_3d(module, X: np.ndarray, q0: np.ndarray, p=None, loss: str = "linear",
                f_scale: float = 0.02, max_iter: int = 30, pose_scale: float | None = None):
    """Fit one pose to labelled 3D markers with p fixed.

    X: (N_MARKER, 3) metres, NaN rows unobserved; q0: (N_STATE,) start. Returns (q (N_STATE,),
    rms metres over the observed markers). Joint limits are bounds. pose_scale (metres; None:
    off) adds the residuals ``pose_scale * (q - neutral) / half_ranges`` on the angles: a weak
    pull toward the neutral pose that settles the directions the markers leave free.
    """
    p = np.asarray(module.DEFAULT_PARAMS if p is None else p, dtype=float)
    ok = np.all(np.isfinite(X), axis=1)
    if ok.sum() < 2:
        raise InputError(f"fit_pose_3d needs at least 2 observed markers (got {int(ok.sum())})")
    lo, hi = state_bounds(module)
    target, n_r = X[ok].ravel(), 3 * int(ok.sum())
    w = np.zeros(module.N_STATE)
    if pose_scale is not None:
        j = joint_states(module)  # not the origin nor its heading
        w[j] = pose_scale / half_ranges(module)[j]
    q_n = neutral_pose(module)
    rows = np.flatnonzero(w)

    def fun(q):
        return np.concatenate([module.markers(q, p)[ok].ravel() - target,
                               w[rows] * (q[rows] - q_n[rows])])

    def jac(q):
        J = module.markers_jacobian(q, p)[ok].reshape(-1, module.N_STATE)
        return np.vstack([J, np.eye(module.N_STATE)[rows] * w[rows, None]])

    q, r, _, _ = solve_lm(fun, jac, q0, lo, hi, loss, f_scale, max_iter)
    return q, float(np.sqrt(np.mean((r[:n_r] ** 2).reshape(-1, 3).sum(1))))


def align_origin(module, X: np.ndarray, q: np.ndarray, p=None) -> np.ndarray:
    """q (N_STATE,) with its origin shifted so the model's observed markers' centroid matches
    that of X (N_MARKER, 3) (NaN rows ignored)."""
    ok = np.all(np.isfinite(X), axis=1)
    q = np.array(q, dtype=float)
    q[:3] += X[ok].mean(0) - module.markers(q, p)[ok].mean(0)
    return q


def random_poses(module, n: int, rng: np.random.Generator) -> np.ndarray:
    """n poses (n, N_STATE) with angles uniform within the limits (+-pi where unlimited), origin 0."""
    lo, hi = state_bounds(module)
    lo = np.where(np.isfinite(lo), lo, -np.pi)
    hi = np.where(np.isfinite(hi), hi, np.pi)
    Q = rng.uniform(lo, hi, size=(n, module.N_STATE))
    Q[:, :3] = 0.0
    return Q


def multistart_pose_3d(module, X: np.ndarray, p=None, n_random: int = 24, seed: int = 0,
                       q_guess=None, loss: str = "linear", wrap: bool = False):
    """Best of several starts (neutral pose, optional guess, random poses within limits), each
    with its origin aligned to X. X: (N_MARKER, 3) metres. Returns (q (N_STATE,), rms metres).
    loss: of each pose fit (:func:`fit_pose_3d`); wrap: every start taken into [-pi, pi) by
    :func:`wrap_turns` (a fit of frames far apart, where no turn count is kept)."""
    rng = np.random.default_rng(seed)
    starts = [neutral_pose(module)] + ([] if q_guess is None else [np.asarray(q_guess)])
    starts += list(random_poses(module, n_random, rng))
    best = (None, np.inf, np.inf)
    for q0 in starts:
        q0 = wrap_turns(module, q0) if wrap else q0
        q, rms = fit_pose_3d(module, X, align_origin(module, X, q0, p), p, loss)
        if wrap:
            q, rms = _unstick(module, X, q, rms, p, loss)
        score = rms if loss == "linear" else _soft_l1_score(module, X, q, p)
        if score < best[2]:
            best = (q, rms, score)
    return best[:2]


def _unstick(module, X, q, rms, p, loss):
    """(q, rms) after one more fit from the other side of every full-circle angle ([-180, 180])
    that q left at a bound, when that fits better: the bound is the same orientation as the
    other one, and a pose that wants 190 degrees stopped at 180 (a shoulder overhead)."""
    lo, hi = state_bounds(module)
    full = np.isfinite(lo) & np.isfinite(hi) & (hi - lo >= 2 * np.pi - 1e-9)
    at_lo, at_hi = full & (q - lo < 1e-6), full & (hi - q < 1e-6)
    if not (at_lo | at_hi).any():
        return q, rms
    q2 = np.where(at_lo, q + 2 * np.pi - 1e-3, np.where(at_hi, q - 2 * np.pi + 1e-3, q))
    q2, rms2 = fit_pose_3d(module, X, q2, p, loss)
    return (q2, rms2) if rms2 < rms else (q, rms)


def _soft_l1_score(module, X, q, p, f_scale: float = 0.02) -> float:
    """The soft-L1 cost of pose q against X (N_MARKER, 3) (fit_pose_3d's default scale, metres):
    a robust fit's starts are ranked by it, since the RMS favours a pose bent toward a marker
    whose YAML offset is far off (a thigh marker 18 cm from the HDM05 subject's on CMU's)."""
    d = np.linalg.norm(module.markers(q, p) - X, axis=1)
    d = d[np.isfinite(d)] / f_scale
    return float(np.sum(2.0 * (np.sqrt(1.0 + d * d) - 1.0)))


def initial_poses_3d(module, X: np.ndarray, p=None, restart_rms: float = 0.03, seed: int = 0,
                     loss: str = "linear", wrap: bool = False):
    """Frame-by-frame pose estimates for X (T, N_MARKER, 3) metres with p fixed: a multi-start
    fit on the first frame, then warm starts, restarting when the RMS exceeds both ``restart_rms``
    m and 1.5 x the previous frame's.
    Frames with fewer than 2 observed markers copy the previous pose. Returns Q (T, N_STATE).
    loss, wrap: as in :func:`multistart_pose_3d` (wrap: the warm starts too)."""
    module = FastBackend(module)
    Q = np.zeros((len(X), module.N_STATE))
    prev, prev_rms = None, np.inf
    for t, Xt in enumerate(X):
        if np.all(np.isfinite(Xt), axis=1).sum() < 2:
            Q[t] = neutral_pose(module) if prev is None else prev
            continue
        if prev is not None and wrap:
            prev = wrap_turns(module, prev)
        q, rms = (np.inf, np.inf) if prev is None else fit_pose_3d(module, Xt, prev, p, loss)
        if prev is None or rms > max(restart_rms, 1.5 * prev_rms):  # lost, not just off-YAML
            q, rms = multistart_pose_3d(module, Xt, p, seed=seed + t, q_guess=prev, loss=loss,
                                        wrap=wrap)
        Q[t], prev, prev_rms = q, q, rms
    return Q


def repose_3d(module, X: np.ndarray, p, Q_guess, n_random: int = 40, seed: int = 0,
              loss: str = "linear", wrap: bool = False):
    """Poses (T, N_STATE) for X (T, N_MARKER, 3) m with p fixed, every frame from its own
    multi-start (:func:`multistart_pose_3d`, ``Q_guess[t]`` among the starts). The second pass
    of a subject fit: frames spread over a long take are far apart, so the warm starts of
    :func:`initial_poses_3d` (one frame's pose as the next one's start) can settle an arm in a
    wrong minimum, and with the subject's own p a fresh search finds the right one.
    loss, wrap: as in :func:`multistart_pose_3d`."""
    module = FastBackend(module)
    Q = np.array(Q_guess, float)
    for t, Xt in enumerate(X):
        if np.all(np.isfinite(Xt), axis=1).sum() >= 2:
            Q[t] = multistart_pose_3d(module, Xt, p, n_random, seed + t, Q_guess[t], loss,
                                      wrap)[0]
    return Q


# ----------------------------------------------------------------------------- observability


_HOLD_CACHE: dict = {}


def unobservable_params(module, n_poses: int = 12, seed: int = 0, rigid_rods: bool = False) -> np.ndarray:
    """Parameter directions (N_PARAM, k), orthonormal, that the markers never determine: the null
    space of the Schur complement on p (:func:`gamodel.fitting.lsq.unobservable_directions`) over
    ``n_poses`` poses sampled within the joint limits, every marker seen, every pose free.

    A property of the model, not of a recording (cached per model). Example: in ``two_arms`` and
    ``two_legs`` no marker sits on the origin a, so a can slide between the two shoulder (hip)
    markers while both rods from a change length: those two lengths are returned, and a fit
    holds them at their start values instead of letting them wander with the origin.
    ``rigid_rods``: the swings of the rods on the origin held at rest
    (:func:`gamodel.fitting.lsq.observability_states`): then only their split is returned.
    """
    key = (getattr(module, "MODEL_NAME", ""), getattr(module, "SOURCE_SHA256", ""),
           module.N_PARAM, tuple(np.round(module.DEFAULT_PARAMS, 9)), n_poses, seed, rigid_rods)
    if key not in _HOLD_CACHE:
        p = np.asarray(module.DEFAULT_PARAMS, float)
        Q = random_poses(module, n_poses, np.random.default_rng(seed))
        Q[:, 2] = 1.0
        n = module.N_STATE
        keep = observability_states(module) if rigid_rods else np.arange(n)
        Q[:, np.setdiff1d(np.arange(n), keep)] = 0.0  # those rods at rest (collinear)
        blocks_q = [module.markers_jacobian(q, p).reshape(-1, n)[:, keep] for q in Q]
        blocks_p = [module.params_jacobian(q, p).reshape(-1, module.N_PARAM) for q in Q]
        _HOLD_CACHE[key] = (unobservable_directions(blocks_q, blocks_p) if module.N_PARAM
                            else np.zeros((0, 0)))
    return _HOLD_CACHE[key]


def _apply_hold(module, prob, hold) -> None:
    """hold: "auto" (the model's :func:`unobservable_params` plus the directions this problem's
    data does not see at its start), "rigid" (the same with the rods on the origin rigid: only
    their split held, their sum fitted -- a subject whose hips or shoulders are far wider or
    narrower than the YAML's
    data does not see at its start), None/False (nothing held) or an (N_PARAM, k) basis."""
    if not prob.np or hold is None or hold is False:
        return
    if isinstance(hold, str):
        if hold not in ("auto", "rigid"):
            raise InputError(f"hold must be 'auto', 'rigid', None or an array (got {hold!r})")
        rigid = hold == "rigid"
        hold = union_directions(unobservable_params(module, rigid_rods=rigid),
                                prob.unobservable(rigid_rods=rigid))
    prob.hold(hold)


# ----------------------------------------------------------------------------- 3D, many frames


def fit_3d(module, X: np.ndarray, Q0=None, p0=None, fit_params: bool = True,
           loss: str = "linear", f_scale: float = 3.0, sigma: float = 0.005,
           prior_sigma: float | None = 0.1, max_nfev: int = 100,
           solver: str = "lm", hold="auto") -> FitResult:
    """Fit poses and shared subject parameters to labelled 3D markers.

    X: (T, N_MARKER, 3) metres, NaN where a marker is missing. Q0: (T, N_STATE) starting poses
    (None: :func:`initial_poses_3d`). p0: (N_PARAM,) start (None: DEFAULT_PARAMS).
    fit_params: estimate p (else keep p0). loss: "linear" or "soft_l1" etc. (scipy), with
    f_scale in units of ``sigma`` (metres, the expected residual). prior_sigma: std (metres; one,
    or one per parameter (N_PARAM,)) of
    a Gaussian prior pulling p toward the YAML values (None: no prior). solver: "lm"
    (:func:`solve_lm` on the sparse normal equations: less overhead per call) or "scipy"
    (``least_squares``, trf, sparse Jacobian with lsmr). hold: parameter directions kept at
    their YAML values ("auto": those the markers or this data cannot determine, see
    :func:`unobservable_params`; None: none; or an (N_PARAM, k) orthonormal basis).
    """
    module = FastBackend(module)
    X = _check_markers(module, X)
    if Q0 is None:
        Q0 = initial_poses_3d(module, X, p0)
    prob = Problem3D(module, X, np.asarray(Q0, float).reshape(len(X), -1), p0, fit_params,
                      prior_sigma, sigma)
    _apply_hold(module, prob, hold)
    res = prob.solve(solver, loss, f_scale, max_nfev)
    Q, p = prob.split(res.x)
    d = np.linalg.norm(module.markers_batch(Q, p) - X, axis=2) * 1e3  # (T, N) mm
    return _result(Q, p, d, "mm", res)


def _check_markers(module, X):
    X = np.asarray(X, dtype=float)
    if X.ndim != 3 or X.shape[1:] != (module.N_MARKER, 3):
        raise InputError(f"marker data must have shape (T, {module.N_MARKER}, 3) "
                         f"(got {X.shape})")
    if not np.all(np.isfinite(X), axis=2).any():
        raise InputError("marker data has no observed marker in any frame")
    return X


def _result(Q, p, d, unit, res) -> FitResult:
    """Summarise residual distances d (T, N_MARKER) (NaN unobserved) into a FitResult."""
    seen = np.isfinite(d)
    d2 = np.where(seen, d, 0.0) ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        per = np.sqrt(d2.sum(0) / seen.sum(0))
    rms = float(np.sqrt(d2.sum() / max(seen.sum(), 1)))
    return FitResult(Q=Q, p=np.array(p, float), per_marker=per, rms=rms, residuals=d, unit=unit,
                     cost=float(res.cost), success=bool(res.success), nfev=int(res.nfev),
                     message=str(res.message))


# ----------------------------------------------------------------------------- 2D, many frames


@dataclass
class Observations:
    """Labelled 2D detections of one frame: pairs (K, 2) int (camera index, marker index) and
    uv (K, 2) pixels, row k the detection of marker pairs[k, 1] in camera pairs[k, 0]."""

    pairs: np.ndarray
    uv: np.ndarray


def fit_2d(module, cams, observations, Q0, p0=None, fit_params: bool = True,
           loss: str = "linear", f_scale: float = 3.0, sigma: float | None = None,
           prior_sigma: float | None = 0.1, max_nfev: int = 100,
           solver: str = "lm", smooth_sigma: float | None = None, hold="auto",
           pose_sigma: float | None = None, p_prior=None) -> FitResult:
    """Fit poses (and shared p) to labelled 2D detections through the generated ``measure``.

    cams: list of Camera or packed (M, 21). observations: sequence of T :class:`Observations`.
    Q0: (T, N_STATE) starting poses; p0: (N_PARAM,) or None (DEFAULT_PARAMS). sigma: pixel noise
    scale (None: the model's MEASUREMENT_NOISE_PX); f_scale in sigmas; prior_sigma in metres.
    Residuals in the result are per-marker image distances in px (RMS over cameras).
    solver: "scipy" or "lm" as in :func:`fit_3d`. smooth_sigma: std of q_t - q_{t-1} (metres or
    radians per frame; None: off), a weak smoothness term that also fixes unobservable directions.
    hold: as in :func:`fit_3d`. pose_sigma: std (radians; None: off) of a weak prior pulling
    every angle toward the neutral pose, which picks the pose in directions the data leaves free.
    p_prior: (N_PARAM,) centre of the prior on p and of the held directions (None: the YAML
    values; a fitted subject's parameters when refining that subject).
    """
    module, cams = FastBackend(module), packed_cameras(cams)
    sigma = float(getattr(module, "MEASUREMENT_NOISE_PX", 1.0) if sigma is None else sigma)
    obs = [Observations(np.asarray(o.pairs, int).reshape(-1, 2), np.asarray(o.uv, float)
                        .reshape(-1, 2)) for o in observations]
    if sum(len(o.pairs) for o in obs) == 0:
        raise InputError("fit_2d got no labelled detections")
    Q0 = np.asarray(Q0, float).reshape(len(obs), module.N_STATE)
    prob = Problem2D(module, cams, obs, Q0, p0, fit_params, prior_sigma, sigma, smooth_sigma,
                     p_prior)
    _apply_hold(module, prob, hold)
    if pose_sigma:
        prob.pose_prior(neutral_pose(module), pose_sigma)
    res = prob.solve(solver, loss, f_scale, max_nfev)
    Q, p = prob.split(res.x)
    return _result(Q, p, _pixel_residuals(module, prob, Q, p), "px", res)


def _pixel_residuals(module, prob, Q, p) -> np.ndarray:
    """(T, N_MARKER) RMS image distance over the cameras observing each marker, px."""
    d2 = np.zeros((prob.T, module.N_MARKER))
    cnt = np.zeros_like(d2)
    for t, ((y, _), o) in enumerate(zip(prob._measure(Q, p), prob.obs)):
        e = ((y.reshape(-1, 2) - o.uv) ** 2).sum(1)
        np.add.at(d2[t], o.pairs[:, 1], e)
        np.add.at(cnt[t], o.pairs[:, 1], 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(cnt > 0, np.sqrt(d2 / np.maximum(cnt, 1)), np.nan)
