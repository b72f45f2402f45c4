"""Least-squares machinery shared by :mod:`gamodel.fitting.fit` and the start-up (gamodel.track.startup.init).

- :func:`solve_lm`: a projected Levenberg-Marquardt (dense or sparse normal equations, soft_l1 by
  IRLS, variables held at a bound frozen), with :func:`arrow_solve` for the block-arrow systems of
  many frames sharing subject parameters (Schur complement on the parameters);
- :class:`Problem` and its subclasses :class:`Problem3D` (labelled 3D markers) and
  :class:`Problem2D` (labelled 2D detections): the stacked unknowns ``z = (q_0 .. q_{T-1}, p)``,
  bounds, residuals normalised by a noise scale, the sparse Jacobian from the generated
  closed-form blocks, and the constant-Jacobian terms (prior on p, smoothness of q, held
  parameter directions);
- :func:`unobservable_directions`: the parameter directions the residuals cannot see once every
  pose is free (null space of the Schur complement on p), which :class:`Problem` holds at their
  YAML values.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.optimize import OptimizeResult, least_squares

from gamodel.errors import InputError

_INSIDE = 1e-6  # keep x0 this far inside the bounds (least_squares needs lb < x0 < ub)
HOLD_SIGMA = 1e-4  # metres: std of the constraint holding an unobservable parameter direction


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


def joint_states(module) -> np.ndarray:
    """Indices (k,) of the segments' joint angles in q: neither the origin's position nor its
    rotation (a heading has no neutral value: a subject faces any way)."""
    segs = getattr(module, "SEGMENTS", ())
    if segs and all("states" in seg for seg in segs):
        return np.array([i for seg in segs for i in range(*seg["states"])], int)
    return np.arange(3, module.N_STATE)  # a module generated before the root rotation


def gauge_rows(module) -> np.ndarray:
    """(n_g, N_STATE) the model's gauge rows divided by their std (GAUGE / GAUGE_SIGMA; none
    without a gauge): residuals ``G q`` of unit variance (docs/models.md)."""
    G = np.asarray(getattr(module, "GAUGE", np.zeros((0, module.N_STATE))), float)
    return G / float(module.GAUGE_SIGMA) if len(G) else G.reshape(0, module.N_STATE)


def prior_sigmas(module, sigma: float, length_rel: float = 0.0) -> np.ndarray:
    """(N_PARAM,) std of a prior on p toward the YAML values, metres: ``sigma`` for offsets,
    ``max(sigma, length_rel x the YAML length)`` for lengths -- an anthropometric spread, so
    that a subject 20 % taller than the YAML is not held at its values."""
    p0 = np.abs(np.asarray(module.DEFAULT_PARAMS, float))
    is_len = np.array([n.endswith(".length") for n in module.PARAM_NAMES], bool)
    return np.where(is_len, np.maximum(sigma, length_rel * p0), sigma)


def clip_inside(x: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """x clipped strictly inside [lo, hi] (same shapes, broadcastable)."""
    span = np.where(np.isfinite(hi - lo), hi - lo, 1.0)
    eps = np.minimum(_INSIDE, 0.25 * span)
    return np.clip(x, lo + eps, hi - eps)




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
    """Projected Levenberg-Marquardt, by hand: the problems here are small and solved many times
    a second, so scipy's per-call and per-iteration overhead dominates its least_squares.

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



# ----------------------------------------------------------------------------- problems


class Problem:
    """Stacked unknowns z = (q_0 .. q_{T-1}, p) and their bounds; subclasses give residuals."""

    def __init__(self, module, Q0, p0, fit_params, prior_sigma, smooth_sigma=None,
                 p_prior=None):
        self.m, self.T, self.n = module, len(Q0), module.N_STATE
        self.fit_params = bool(fit_params) and module.N_PARAM > 0
        self.p_fixed = np.array(module.DEFAULT_PARAMS if p0 is None else p0, dtype=float)
        # the prior's centre (and the held directions' values): the YAML values, or a subject's
        self.p_prior = np.asarray(module.DEFAULT_PARAMS if p_prior is None else p_prior, float)
        self.np = module.N_PARAM if self.fit_params else 0
        self.z0 = np.concatenate([np.asarray(Q0, float).ravel(), self.p_fixed[: self.np]])
        self.held = np.zeros((self.np, 0))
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
        """Constant-Jacobian residuals C z - d: the prior on p, the model's gauge rows and first
        differences of q."""
        N, blocks, d = len(self.z0), [], []
        self.smooth = bool(smooth_sigma and self.T > 1)
        if self.fit_params and prior_sigma is not None and np.all(np.asarray(prior_sigma) > 0):
            # prior_sigma: one std for every parameter, or one each (N_PARAM,)
            w = np.broadcast_to(1.0 / np.asarray(prior_sigma, float), (self.np,))
            cols = self.T * self.n + np.arange(self.np)
            blocks.append(sp.csr_matrix((w, (np.arange(self.np), cols)), shape=(self.np, N)))
            d.append(self.p_prior[: self.np] * w)
        G = gauge_rows(self.m)
        if len(G):  # every frame's gauge rows G q_t / GAUGE_SIGMA (docs/models.md), target 0
            g = sp.kron(sp.eye(self.T), sp.csr_matrix(G))
            blocks.append(sp.hstack([g, sp.csr_matrix((g.shape[0], self.np))]))
            d.append(np.zeros(g.shape[0]))
        if smooth_sigma and self.T > 1:
            k = (self.T - 1) * self.n
            D = sp.diags([-np.ones(k), np.ones(k)], [0, self.n], shape=(k, self.T * self.n))
            blocks.append(sp.hstack([D, sp.csr_matrix((k, self.np))]) / smooth_sigma)
            d.append(np.zeros(k))
        self.C = sp.vstack(blocks, format="csr") if blocks else sp.csr_matrix((0, N))
        self.d = np.concatenate(d) if d else np.zeros(0)

    def unobservable(self, rel_tol: float = 1e-6, rigid_rods: bool = False) -> np.ndarray:
        """Parameter directions (np, k) this problem's data does not determine at its start z0
        (:func:`unobservable_directions`; ``rigid_rods``: the swings of the rods on the origin
        held, :func:`observability_states`)."""
        if not self.np:
            return np.zeros((0, 0))
        A, B = self.blocks(*self.split(self.z0))
        keep = observability_states(self.m) if rigid_rods else np.arange(self.n)
        return unobservable_directions([a.reshape(len(a), self.n)[:, keep] for a in A], B, rel_tol)

    def hold(self, V) -> None:
        """Hold the parameter directions V (N_PARAM, k) (orthonormal columns) at their start
        values p0: rows ``V^T (p - p0) / HOLD_SIGMA`` join the constant-Jacobian terms."""
        V = np.asarray(V, float).reshape(self.m.N_PARAM, -1)[: self.np]
        if not self.np or not V.shape[1]:
            return
        rows = sp.hstack([sp.csr_matrix((V.shape[1], self.T * self.n)), sp.csr_matrix(V.T)])
        self.C = sp.vstack([self.C, rows / HOLD_SIGMA], format="csr")
        # at the start values: what the data cannot tell does not move (the YAML values unless
        # the start-up estimated that direction, e.g. the sum of two rods with "rigid")
        self.d = np.concatenate([self.d, V.T @ self.p_fixed[: self.np] / HOLD_SIGMA])
        self.held = V

    def pose_prior(self, q_ref, sigma: float) -> None:
        """A weak prior ``(q_t - q_ref) / sigma`` on every frame's joint angles (not the origin
        nor its rotation, :func:`joint_states`):
        it decides the directions of q the data leaves free (e.g. a hand's twist about a rod
        whose marker sits on its axis), choosing the pose closest to q_ref (N_STATE,)."""
        j = joint_states(self.m)
        idx = (np.arange(self.T)[:, None] * self.n + j).ravel()
        rows = sp.csr_matrix((np.full(len(idx), 1.0 / sigma), (np.arange(len(idx)), idx)),
                             shape=(len(idx), len(self.z0)))
        self.C = sp.vstack([self.C, rows], format="csr")
        self.d = np.concatenate([self.d, np.tile(np.asarray(q_ref, float)[j], self.T) / sigma])

    def fun(self, z):
        Q, p = self.split(z)
        return np.concatenate([self.residuals(Q, p), self.C @ z - self.d])

    def jac(self, z, dense=False):
        Q, p = self.split(z)
        J = block_jac(*self.blocks(Q, p), self.T, self.n, self.np, dense)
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


def block_jac(blocks_q, blocks_p, T, n, n_p, dense=False):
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



class Problem3D(Problem):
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



class Problem2D(Problem):
    def __init__(self, module, cams, obs, Q0, p0, fit_params, prior_sigma, sigma, smooth_sigma,
                 p_prior=None):
        super().__init__(module, Q0, p0, fit_params, prior_sigma, smooth_sigma, p_prior)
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




# ----------------------------------------------------------------------------- observability


def observability_states(module) -> np.ndarray:
    """Indices of the states :func:`gamodel.fitting.fit.unobservable_params` and :meth:`Problem.unobservable` let vary: all but the swing angles of
    the rods on the origin (the paper's hip and shoulder rods), which it holds at rest. Free,
    those swings trade
    against the sum of the two rods' lengths (both rods swinging forward bring their ends
    together), so that sum would be held at its YAML value and a subject with shoulders 20 %
    wider could not be fitted (4 cm off at each shoulder); the fit's pose prior keeps the rods
    near their rest directions unless the data moves them. The split of the sum between the two
    rods stays unobservable (the origin slides between their ends) and is held."""
    swing = {i for seg in getattr(module, "SEGMENTS", ()) if seg["proximal"] == 0
             and seg.get("joint") == "swing" for i in range(*seg["states"])}
    return np.array([i for i in range(module.N_STATE) if i not in swing], int)


def unobservable_directions(blocks_q, blocks_p, rel_tol: float = 1e-6) -> np.ndarray:
    """Orthonormal parameter directions (n_p, k) that the residuals do not determine when every
    frame's pose is free: the eigenvectors of the Schur complement on p,
    ``S = sum_t B_t^T (I - P_t) B_t`` (``P_t`` the projector onto the range of frame t's pose
    block ``blocks_q[t]`` (r_t, n), ``B_t = blocks_p[t]`` (r_t, n_p)), whose eigenvalue is below
    ``rel_tol`` x the largest. Frames without rows are skipped; no rows at all: every direction.
    """
    w, V = np.linalg.eigh(schur_information(blocks_q, blocks_p))
    return V[:, w <= rel_tol * max(w.max(initial=0.0), 1e-300)]


def schur_information(blocks_q, blocks_p) -> np.ndarray:
    """The information on p (n_p, n_p) with every frame's pose free: the Schur complement
    ``S = sum_t B_t^T (I - P_t) B_t`` of :func:`unobservable_directions` (in the blocks' units:
    divided by the noise scale, S is the inverse covariance of p from the data alone)."""
    n_p = blocks_p[0].shape[1] if len(blocks_p) else 0
    S = np.zeros((n_p, n_p))
    for A, B in zip(blocks_q, blocks_p):
        if not len(A):
            continue
        U, s, _ = np.linalg.svd(A, full_matrices=False)
        U = U[:, s > 1e-9 * max(s[0], 1e-300)]
        Bp = B - U @ (U.T @ B)
        S += Bp.T @ Bp
    return S


def union_directions(*bases: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """Orthonormal basis (n, k) of the span of the given bases (each (n, k_i))."""
    given = [np.asarray(b, float) for b in bases if b is not None]
    n = max((b.shape[0] for b in given), default=0)
    parts = [b.reshape(n, -1) for b in given if b.size]
    if not parts:  # every direction observable (e.g. a marker on the origin): nothing to hold
        return np.zeros((n, 0))
    M = np.hstack(parts)
    U, s, _ = np.linalg.svd(M, full_matrices=False)
    return U[:, s > tol]

