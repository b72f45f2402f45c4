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
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.optimize import OptimizeResult, least_squares

from gamodel.errors import InputError

_INSIDE = 1e-6  # keep x0 this far inside the bounds (least_squares needs lb < x0 < ub)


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


# ----------------------------------------------------------------------------- bounds


def state_bounds(module) -> tuple[np.ndarray, np.ndarray]:
    """Joint limits (N_STATE,) lower and upper, radians (+-inf for the origin), never equal."""
    lim = np.asarray(module.LIMITS, dtype=float)
    lo, hi = lim[:, 0].copy(), lim[:, 1].copy()
    same = hi - lo < 1e-9
    lo[same] -= 1e-6
    hi[same] += 1e-6
    return lo, hi


def param_bounds(module) -> tuple[np.ndarray, np.ndarray]:
    """Plausible ranges (N_PARAM,) for subject parameters, metres.

    Lengths stay within [0.4, 2.5] x their YAML value (and > 1 mm); offsets within +-0.3 m of it.
    """
    p0 = np.asarray(module.DEFAULT_PARAMS, dtype=float)
    is_len = np.array([n.endswith(".length") for n in module.PARAM_NAMES], dtype=bool)
    lo = np.where(is_len, np.maximum(0.4 * p0, 1e-3), p0 - 0.3)
    hi = np.where(is_len, np.maximum(2.5 * p0, 2e-3), p0 + 0.3)
    return lo, hi


def clip_inside(x: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """x clipped strictly inside [lo, hi] (same shapes, broadcastable)."""
    span = np.where(np.isfinite(hi - lo), hi - lo, 1.0)
    eps = np.minimum(_INSIDE, 0.25 * span)
    return np.clip(x, lo + eps, hi - eps)


def neutral_pose(module) -> np.ndarray:
    """A q (N_STATE,) with the origin at 0 and every angle at 0 (or the limit midpoint if 0 is
    outside the limits), radians."""
    lo, hi = state_bounds(module)
    q = np.zeros(module.N_STATE)
    out = (q < lo) | (q > hi)
    q[out] = 0.5 * (lo[out] + hi[out])
    return q


# ----------------------------------------------------------------------------- LM solver


def _robust(r, loss, f_scale):
    """(cost, IRLS weights (len(r),)) for residuals r under 'linear' or 'soft_l1' (scale f_scale)."""
    if loss == "linear":
        return 0.5 * float(r @ r), np.ones_like(r)
    if loss != "soft_l1":
        raise InputError(f"loss must be linear or soft_l1 (got {loss!r})")
    z = (r / f_scale) ** 2
    return float(f_scale ** 2 * np.sum(np.sqrt(1.0 + z) - 1.0)), 1.0 / np.sqrt(1.0 + z)


def _normal(J, w, r):
    """Gauss-Newton normal equations (J^T W J, J^T W r) for dense or sparse J (K, n)."""
    if sp.issparse(J):
        WJ = sp.diags(w) @ J
        return (J.T @ WJ).tocsc(), J.T @ (w * r)
    return J.T @ (w[:, None] * J), J.T @ (w * r)


def _fix_active(A, g, x, lo, hi):
    """Freeze variables held at a bound by a gradient pushing outward (their step becomes 0):
    (A, g) -> (F A F + (I - F), F g) with F the diagonal of free variables."""
    span = 1e-9 * np.maximum(1.0, np.abs(x))
    held = ((x <= lo + span) & (g > 0)) | ((x >= hi - span) & (g < 0))
    if not held.any():
        return A, g
    f = (~held).astype(float)
    if sp.issparse(A):
        F = sp.diags(f)
        return (F @ A @ F + sp.diags(1.0 - f)).tocsc(), f * g
    return A * f[:, None] * f[None, :] + np.diag(1.0 - f), f * g


def _solve(A, damping, b):
    """Solve (A + diag(damping)) x = b, A dense or sparse (n, n)."""
    if sp.issparse(A):
        return spla.spsolve((A + sp.diags(damping)).tocsc(), b)
    return np.linalg.solve(A + np.diag(damping), b)


def arrow_solve(A, damping, b, T: int, n: int) -> np.ndarray:
    """Solve (A + diag(damping)) x = b for a block-arrow A (T diagonal n x n pose blocks, then
    the shared parameters) by the Schur complement on the parameters (as in bundle adjustment)."""
    A = (A.toarray() if sp.issparse(A) else np.array(A)) + np.diag(damping)
    k = T * n
    idx = np.arange(T)[:, None] * n + np.arange(n)
    B = A[idx[:, :, None], idx[:, None, :]]                     # (T, n, n)
    E = A[:k, k:].reshape(T, n, -1)                             # (T, n, np)
    rhs = np.concatenate([E, b[:k].reshape(T, n, 1)], axis=2)
    sol = np.linalg.solve(B, rhs)                               # B^-1 [E, b_q]
    S = A[k:, k:] - np.einsum("tij,tik->jk", E, sol[:, :, :-1])
    xp = np.linalg.solve(S, b[k:] - np.einsum("tij,ti->j", E, sol[:, :, -1]))
    return np.concatenate([(sol[:, :, -1] - sol[:, :, :-1] @ xp).ravel(), xp])


def solve_lm(fun, jac, x0, lo, hi, loss: str = "linear", f_scale: float = 1.0,
             max_iter: int = 30, tol: float = 1e-8, linsolve=None):
    """Projected Levenberg-Marquardt (no per-iteration scipy overhead: ~15x faster here).

    fun(x) -> r (K,); jac(x) -> J (K, n), dense or scipy.sparse (then the normal equations are
    solved sparsely: the block-arrow structure of many frames sharing p); x0, lo, hi: (n,), lo <
    hi (bounds by projection). soft_l1 by iteratively reweighted least squares. linsolve(A,
    damping, b) replaces the default damped normal-equation solve. Returns (x (n,), r (K,),
    cost, iterations).
    """
    x = clip_inside(np.asarray(x0, float), lo, hi)
    r = fun(x)
    cost, w = _robust(r, loss, f_scale)
    lam, it = 1e-3, 0
    for it in range(1, max_iter + 1):
        A, g = _fix_active(*_normal(jac(x), w, r), x, lo, hi)
        d = A.diagonal() + 1e-12
        for _ in range(8):
            xn = np.clip(x + (linsolve or _solve)(A, lam * d, -g), lo, hi)
            rn = fun(xn)
            cn, wn = _robust(rn, loss, f_scale)
            if cn <= cost:
                break
            lam *= 5.0
        else:
            break
        done = cost - cn <= tol * max(cost, 1e-30) or np.abs(xn - x).max() < 1e-10
        x, r, cost, w, lam = xn, rn, cn, wn, max(lam / 3.0, 1e-9)
        if done:
            break
    return x, r, cost, it


# ----------------------------------------------------------------------------- 3D, one frame


def fit_pose_3d(module, X: np.ndarray, q0: np.ndarray, p=None, loss: str = "linear",
                f_scale: float = 0.02, max_iter: int = 30):
    """Fit one pose to labelled 3D markers with p fixed.

    X: (N_MARKER, 3) metres, NaN rows unobserved; q0: (N_STATE,) start. Returns (q (N_STATE,),
    rms metres over the observed markers). Joint limits are bounds.
    """
    p = np.asarray(module.DEFAULT_PARAMS if p is None else p, dtype=float)
    ok = np.all(np.isfinite(X), axis=1)
    if ok.sum() < 2:
        raise InputError(f"fit_pose_3d needs at least 2 observed markers (got {int(ok.sum())})")
    lo, hi = state_bounds(module)
    target = X[ok].ravel()

    def fun(q):
        return module.markers(q, p)[ok].ravel() - target

    def jac(q):
        return module.markers_jacobian(q, p)[ok].reshape(-1, module.N_STATE)

    q, r, _, _ = solve_lm(fun, jac, q0, lo, hi, loss, f_scale, max_iter)
    return q, float(np.sqrt(np.mean((r ** 2).reshape(-1, 3).sum(1))))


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
                       q_guess=None):
    """Best of several starts (neutral pose, optional guess, random poses within limits), each
    with its origin aligned to X. X: (N_MARKER, 3) metres. Returns (q (N_STATE,), rms metres)."""
    rng = np.random.default_rng(seed)
    starts = [neutral_pose(module)] + ([] if q_guess is None else [np.asarray(q_guess)])
    starts += list(random_poses(module, n_random, rng))
    best = (None, np.inf)
    for q0 in starts:
        q, rms = fit_pose_3d(module, X, align_origin(module, X, q0, p), p)
        if rms < best[1]:
            best = (q, rms)
    return best


def initial_poses_3d(module, X: np.ndarray, p=None, restart_rms: float = 0.03, seed: int = 0):
    """Frame-by-frame pose estimates for X (T, N_MARKER, 3) metres with p fixed: a multi-start
    fit on the first frame, then warm starts, restarting when the RMS exceeds both ``restart_rms``
    m and 1.5 x the previous frame's.
    Frames with fewer than 2 observed markers copy the previous pose. Returns Q (T, N_STATE)."""
    module = FastBackend(module)
    Q = np.zeros((len(X), module.N_STATE))
    prev, prev_rms = None, np.inf
    for t, Xt in enumerate(X):
        if np.all(np.isfinite(Xt), axis=1).sum() < 2:
            Q[t] = neutral_pose(module) if prev is None else prev
            continue
        q, rms = (np.inf, np.inf) if prev is None else fit_pose_3d(module, Xt, prev, p)
        if prev is None or rms > max(restart_rms, 1.5 * prev_rms):  # lost, not just off-YAML
            q, rms = multistart_pose_3d(module, Xt, p, seed=seed + t, q_guess=prev)
        Q[t], prev, prev_rms = q, q, rms
    return Q


# ----------------------------------------------------------------------------- shared machinery


class _Problem:
    """Stacked unknowns z = (q_0 .. q_{T-1}, p) and their bounds; subclasses give residuals."""

    def __init__(self, module, Q0, p0, fit_params, prior_sigma, smooth_sigma=None):
        self.m, self.T, self.n = module, len(Q0), module.N_STATE
        self.fit_params = bool(fit_params) and module.N_PARAM > 0
        self.p_fixed = np.array(module.DEFAULT_PARAMS if p0 is None else p0, dtype=float)
        self.p_prior = np.asarray(module.DEFAULT_PARAMS, dtype=float)
        self.np = module.N_PARAM if self.fit_params else 0
        self.z0 = np.concatenate([np.asarray(Q0, float).ravel(), self.p_fixed[: self.np]])
        self._linear_terms(prior_sigma, smooth_sigma)

    def split(self, z):
        Q = z[: self.T * self.n].reshape(self.T, self.n)
        return Q, (z[self.T * self.n:] if self.fit_params else self.p_fixed)

    def bounds(self):
        lo, hi = state_bounds(self.m)
        plo, phi = param_bounds(self.m)
        lo = np.concatenate([np.tile(lo, self.T), plo[: self.np]])
        hi = np.concatenate([np.tile(hi, self.T), phi[: self.np]])
        return lo, hi

    def _linear_terms(self, prior_sigma, smooth_sigma):
        """Constant-Jacobian residuals C z - d: the prior on p and first differences of q."""
        N, blocks, d = len(self.z0), [], []
        self.smooth = bool(smooth_sigma and self.T > 1)
        if self.fit_params and prior_sigma:
            cols = self.T * self.n + np.arange(self.np)
            blocks.append(sp.csr_matrix((np.full(self.np, 1.0 / prior_sigma),
                                         (np.arange(self.np), cols)), shape=(self.np, N)))
            d.append(self.p_prior[: self.np] / prior_sigma)
        if smooth_sigma and self.T > 1:
            k = (self.T - 1) * self.n
            D = sp.diags([-np.ones(k), np.ones(k)], [0, self.n], shape=(k, self.T * self.n))
            blocks.append(sp.hstack([D, sp.csr_matrix((k, self.np))]) / smooth_sigma)
            d.append(np.zeros(k))
        self.C = sp.vstack(blocks, format="csr") if blocks else sp.csr_matrix((0, N))
        self.d = np.concatenate(d) if d else np.zeros(0)

    def fun(self, z):
        Q, p = self.split(z)
        return np.concatenate([self.residuals(Q, p), self.C @ z - self.d])

    def jac(self, z, dense=False):
        Q, p = self.split(z)
        J = _block_jac(*self.blocks(Q, p), self.T, self.n, self.np, dense)
        return np.vstack([J, self.C.toarray()]) if dense else sp.vstack([J, self.C], "csr")

    def solve(self, solver, loss, f_scale, max_nfev):
        """Run "lm" (:func:`solve_lm`) or "scipy" (least_squares); an OptimizeResult."""
        lo, hi = self.bounds()
        if solver == "scipy":
            return least_squares(self.fun, clip_inside(self.z0, lo, hi), jac=self.jac,
                                 bounds=(lo, hi), loss=loss, f_scale=f_scale, x_scale="jac",
                                 max_nfev=max_nfev, method="trf", tr_solver="lsmr",
                                 tr_options={"atol": 1e-12, "btol": 1e-12})
        if solver != "lm":
            raise InputError(f"solver must be lm or scipy (got {solver!r})")
        small, arrow = len(self.z0) <= 300, self.np and not self.smooth
        lin = (lambda A, d, b: arrow_solve(A, d, b, self.T, self.n)) if arrow and not small else None
        x, r, cost, it = solve_lm(self.fun, lambda z: self.jac(z, dense=small), self.z0, lo,
                                  hi, loss, f_scale, max_nfev, linsolve=lin)
        return OptimizeResult(x=x, cost=cost, nfev=it, success=True,
                              message="Levenberg-Marquardt (sparse normal equations)")


def _block_jac(blocks_q, blocks_p, T, n, n_p, dense=False):
    """Jacobian from per-frame blocks blocks_q[t] (r_t, n), blocks_p[t] (r_t, n_p): sparse CSR
    (or a dense array) of shape (sum r_t, T n + n_p)."""
    sizes = [J.shape[0] for J in blocks_q]
    shape = (sum(sizes), T * n + n_p)
    rows, cols, vals, r0 = [], [], [], 0
    for t, (Jq, Jp, r) in enumerate(zip(blocks_q, blocks_p, sizes)):
        J = np.hstack([Jq, Jp]) if n_p else Jq
        c = np.concatenate([t * n + np.arange(n), T * n + np.arange(n_p)])
        rows.append(np.repeat(r0 + np.arange(r), len(c))), cols.append(np.tile(c, r))
        vals.append(J.ravel())
        r0 += r
    J = sp.csr_matrix(shape) if not rows else sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=shape)
    return J.toarray() if dense else J


# ----------------------------------------------------------------------------- 3D, many frames


class _Problem3D(_Problem):
    def __init__(self, module, X, Q0, p0, fit_params, prior_sigma, sigma):
        super().__init__(module, Q0, p0, fit_params, prior_sigma)
        self.X, self.sigma = X, float(sigma)
        self.ok = np.all(np.isfinite(X), axis=2)  # (T, N_MARKER)

    def residuals(self, Q, p):
        return (self.m.markers_batch(Q, p) - self.X)[self.ok].ravel() / self.sigma

    def blocks(self, Q, p):
        JQ = self.m.markers_jacobian_batch(Q, p) / self.sigma  # (T, N_MARKER, 3, n)
        Jq = [J[ok].reshape(-1, self.n) for J, ok in zip(JQ, self.ok)]
        Jp = [self.m.params_jacobian(q, p)[ok].reshape(-1, self.m.N_PARAM)[:, : self.np]
              / self.sigma for q, ok in zip(Q, self.ok)]
        return Jq, Jp


def fit_3d(module, X: np.ndarray, Q0=None, p0=None, fit_params: bool = True,
           loss: str = "linear", f_scale: float = 3.0, sigma: float = 0.005,
           prior_sigma: float | None = 0.1, max_nfev: int = 100,
           solver: str = "lm") -> FitResult:
    """Fit poses and shared subject parameters to labelled 3D markers.

    X: (T, N_MARKER, 3) metres, NaN where a marker is missing. Q0: (T, N_STATE) starting poses
    (None: :func:`initial_poses_3d`). p0: (N_PARAM,) start (None: DEFAULT_PARAMS).
    fit_params: estimate p (else keep p0). loss: "linear" or "soft_l1" etc. (scipy), with
    f_scale in units of ``sigma`` (metres, the expected residual). prior_sigma: std (metres) of
    a Gaussian prior pulling p toward the YAML values (None: no prior). solver: "lm"
    (:func:`solve_lm` on the sparse normal equations; ~15x faster here) or "scipy"
    (``least_squares``, trf, sparse Jacobian with lsmr).
    """
    module = FastBackend(module)
    X = _check_markers(module, X)
    if Q0 is None:
        Q0 = initial_poses_3d(module, X, p0)
    prob = _Problem3D(module, X, np.asarray(Q0, float).reshape(len(X), -1), p0, fit_params,
                      prior_sigma, sigma)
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


class _Problem2D(_Problem):
    def __init__(self, module, cams, obs, Q0, p0, fit_params, prior_sigma, sigma, smooth_sigma):
        super().__init__(module, Q0, p0, fit_params, prior_sigma, smooth_sigma)
        self.cams, self.obs, self.sigma = cams, obs, float(sigma)

    def _measure(self, Q, p):
        return [self.m.measure(q, self.cams, o.pairs, p) if len(o.pairs) else
                (np.zeros(0), np.zeros((0, self.n))) for q, o in zip(Q, self.obs)]

    def residuals(self, Q, p):
        meas = self._measure(Q, p)
        return np.concatenate([(y - o.uv.ravel()) / self.sigma for (y, _), o in zip(meas, self.obs)])

    def blocks(self, Q, p):
        meas = self._measure(Q, p)
        Jq = [H / self.sigma for _, H in meas]
        Jp = [self._pixel_params_jac(q, p, o, H) / self.sigma
              for q, o, (_, H) in zip(Q, self.obs, meas)]
        return Jq, Jp

    def _pixel_params_jac(self, q, p, o, H):
        """d uv / d p (2K, np): origin columns of H (= d uv / d X) times d X / d p."""
        if not self.np or not len(o.pairs):
            return np.zeros((2 * len(o.pairs), self.np))
        dXdp = self.m.params_jacobian(q, p)[o.pairs[:, 1]][:, :, : self.np]  # (K, 3, np)
        dudX = H[:, :3].reshape(-1, 2, 3)  # (K, 2, 3)
        return np.einsum("kij,kjp->kip", dudX, dXdp).reshape(-1, self.np)


def fit_2d(module, cams, observations, Q0, p0=None, fit_params: bool = True,
           loss: str = "linear", f_scale: float = 3.0, sigma: float | None = None,
           prior_sigma: float | None = 0.1, max_nfev: int = 100,
           solver: str = "lm", smooth_sigma: float | None = None) -> FitResult:
    """Fit poses (and shared p) to labelled 2D detections through the generated ``measure``.

    cams: list of Camera or packed (M, 21). observations: sequence of T :class:`Observations`.
    Q0: (T, N_STATE) starting poses; p0: (N_PARAM,) or None (DEFAULT_PARAMS). sigma: pixel noise
    scale (None: the model's MEASUREMENT_NOISE_PX); f_scale in sigmas; prior_sigma in metres.
    Residuals in the result are per-marker image distances in px (RMS over cameras).
    solver: "scipy" or "lm" as in :func:`fit_3d`. smooth_sigma: std of q_t - q_{t-1} (metres or
    radians per frame; None: off), a weak smoothness term that also fixes unobservable directions.
    """
    module, cams = FastBackend(module), as_packed(cams)
    sigma = float(getattr(module, "MEASUREMENT_NOISE_PX", 1.0) if sigma is None else sigma)
    obs = [Observations(np.asarray(o.pairs, int).reshape(-1, 2), np.asarray(o.uv, float)
                        .reshape(-1, 2)) for o in observations]
    if sum(len(o.pairs) for o in obs) == 0:
        raise InputError("fit_2d got no labelled detections")
    Q0 = np.asarray(Q0, float).reshape(len(obs), module.N_STATE)
    prob = _Problem2D(module, cams, obs, Q0, p0, fit_params, prior_sigma, sigma, smooth_sigma)
    res = prob.solve(solver, loss, f_scale, max_nfev)
    Q, p = prob.split(res.x)
    return _result(Q, p, _pixel_residuals(module, prob, Q, p), "px", res)


def as_packed(cams) -> np.ndarray:
    """Packed camera rows (M, 21) from a list of Camera or an array."""
    if isinstance(cams, np.ndarray):
        return np.atleast_2d(cams).astype(float)
    from gamodel.camera import pack_cameras
    return pack_cameras(cams)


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
