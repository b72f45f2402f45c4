"""Particle filter vectorised over particles, multi-modal over joint association hypotheses.

Particles X (P, n_x) follow the process model ``x_{k+1} = F x_k + G w_k`` (gamodel.track.filters.dynamics);
weights are kept as logs, ``logw`` (P,). The measurement likelihood is the paper's proposed
extension: a mixture over the n best joint association hypotheses h (each a set of measurement
rows r_h with detections z_h and probability pi_h):

    p(z | x) = sum_h pi_h A^(m_h / 2) N(z_h; y_h(x), sigma^2 I)

(``A^(m_h/2)`` = one over the false-alarm density for each detection a hypothesis explains, so
hypotheses explaining different numbers of detections compare fairly.)

Two proposals:
- ``"prior"`` (bootstrap): sample w ~ N(0, W), weight by p(z | x).
- ``"linearised"`` (default): the locally linearised optimal proposal. With one Jacobian
  H (m, n_q) at the predicted mean and ``H_w = H G_q`` (m, n_w), for each particle i and hypothesis h

      Sigma_w = (W^-1 + H_w^T H_w / sigma^2)^-1,   mu_ih = Sigma_w H_w^T e_ih / sigma^2,
      e_ih = z_h - y_h(F x_i),   w_i ~ N(mu_ih, Sigma_w),
      weight_i *= sum_h pi_h A^(m_h/2) N(e_ih; 0, H_w W H_w^T + sigma^2 I)   (Woodbury form)

  which pulls every particle towards the measurements, so 500 particles suffice for ~30 states.
Joint limits (LIMITS) are enforced after every move by reflecting the angle at the limit and
reversing its velocity.
Systematic resampling when the effective sample size drops below ``resample_threshold * P``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import cho_solve

from gamodel.track.filters.dynamics import ProcessModel
from gamodel.track.filters.stage import Stage, frame_pairs, mean_nis

PROPOSALS = ("linearised", "prior")
LOG_2PI = np.log(2.0 * np.pi)


def logsumexp(a: np.ndarray, axis=None):
    """log sum exp(a) along ``axis`` (numpy only; -inf when every entry is -inf)."""
    a = np.asarray(a, dtype=float)
    top = np.max(a, axis=axis, keepdims=True)
    top = np.where(np.isfinite(top), top, 0.0)
    out = np.log(np.sum(np.exp(a - top), axis=axis, keepdims=True)) + top
    return out.item() if axis is None else np.squeeze(out, axis=axis)


@dataclass
class Hypothesis:
    """One joint association hypothesis for the filter: rows (m,) int into the predicted
    measurement vector, z (m,) pixels, prob (mixture weight), log_area (sum over the
    detections it explains of log(image area), i.e. minus the log false-alarm density)."""

    rows: np.ndarray
    z: np.ndarray
    prob: float
    log_area: float = 0.0


def systematic_resample(weights: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Indices (P,) drawn by systematic resampling from normalised weights (P,)."""
    n = weights.size
    positions = (rng.random() + np.arange(n)) / n
    cum = np.cumsum(weights)
    cum[-1] = 1.0
    return np.searchsorted(cum, positions, side="right")


class ParticleFilter:
    """Particle filter over the process model ``process`` with ``n_particles`` particles.

    limits: (n_q, 2) radians (+-inf where free) or None; rng: numpy Generator;
    keep_samples: store (X, weights) of every frame in ``samples`` (histograms, Fig. 5b).
    """

    def __init__(self, process: ProcessModel, n_particles: int = 500, limits=None,
                 rng: np.random.Generator | None = None, proposal: str = "linearised",
                 resample_threshold: float = 0.5, keep_samples: bool = False,
                 kernel: float | None = None, min_prob: float = 1e-3):
        if proposal not in PROPOSALS:
            raise ValueError(f"proposal must be one of {', '.join(PROPOSALS)} (got {proposal!r})")
        self.pm, self.n, self.proposal = process, int(n_particles), proposal
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.limits = None if limits is None else np.asarray(limits, dtype=float)
        self.gauge = None  # (n_g, n_q) gauge rows over their std, or None (PFStage sets them)
        self.resample_threshold, self.keep_samples = resample_threshold, keep_samples
        # h^2 of the regularising kernel (linearised proposal). Near 1 on purpose: the
        # Gaussian-optimal bandwidth (4 / (P (n_x + 2)))^(2 / (n_x + 4)) shrinks a cloud of a few
        # hundred particles in ~30 states so hard that it can lose the track (docs/tracking.md)
        self.kernel = float(0.95 if kernel is None else kernel)
        self.min_prob = float(min_prob)  # hypotheses below min_prob * best are left out
        self.samples: list[tuple[np.ndarray, np.ndarray]] = []
        self.X = np.zeros((self.n, process.n_x))
        self.logw = np.full(self.n, -np.log(self.n))
        self.log_likelihood, self.resampled, self.ess_update = 0.0, False, float(self.n)

    # ---- state ---------------------------------------------------------------------------
    def initialise(self, x: np.ndarray, P: np.ndarray) -> None:
        """Draw particles from N(x (n_x,), P (n_x, n_x)), equal weights."""
        L = np.linalg.cholesky(0.5 * (P + P.T) + 1e-12 * np.eye(len(x)))
        self.X = x + self.rng.standard_normal((self.n, len(x))) @ L.T
        self.logw = np.full(self.n, -np.log(self.n))
        self._enforce_limits()

    @property
    def weights(self) -> np.ndarray:
        """Normalised weights (P,)."""
        return np.exp(self.logw - logsumexp(self.logw))

    @property
    def ess(self) -> float:
        """Effective sample size 1 / sum w_i^2."""
        w = self.weights
        return float(1.0 / np.dot(w, w))

    @property
    def x(self) -> np.ndarray:
        """Weighted mean estimate (n_x,)."""
        return self.weights @ self.X

    @property
    def P(self) -> np.ndarray:
        """Weighted covariance (n_x, n_x)."""
        d = self.X - self.x
        return (d * self.weights[:, None]).T @ d

    @property
    def std(self) -> np.ndarray:
        """Weighted standard deviation per state (n_x,)."""
        w = self.weights
        d = self.X - w @ self.X
        return np.sqrt(w @ (d * d))

    @property
    def x_map(self) -> np.ndarray:
        """Maximum a posteriori particle (the highest-weight one), (n_x,)."""
        return self.X[int(np.argmax(self.logw))].copy()

    # ---- filtering -----------------------------------------------------------------------
    def predict(self) -> None:
        """Deterministic part ``X F^T``; the bootstrap proposal adds the process noise here."""
        self.X = self.X @ self.pm.F.T
        if self.proposal == "prior":
            w = self.rng.standard_normal((self.n, self.pm.sigma_w.size)) * self.pm.sigma_w
            self.X += w @ self.pm.G.T
            self._enforce_limits()

    def measurement_moments(self, Y: np.ndarray, H: np.ndarray | None, r_var: float):
        """Predicted measurement mean (m,) and per-pair 2x2 covariances (m/2, 2, 2) from the
        particles' predictions Y (P, m), including R = r_var I and (linearised) H G W G^T H^T."""
        w = self.weights
        mean = w @ Y
        D = (Y - mean).reshape(self.n, -1, 2).transpose(1, 0, 2)  # (K, P, 2)
        S = (D * w[None, :, None]).transpose(0, 2, 1) @ D
        S += r_var * np.eye(2)
        if self.proposal == "linearised" and H is not None:
            Hw = (H @ self.pm.G[: self.pm.n_q]).reshape(-1, 2, self.pm.sigma_w.size)
            S += np.einsum("kaw,w,kbw->kab", Hw, self.pm.sigma_w**2, Hw)
        return mean, S

    def update(self, Y: np.ndarray, hyps: list[Hypothesis], r_var: float,
               H: np.ndarray | None = None) -> None:
        """Weight (and, linearised, move) the particles given their predicted measurements
        Y (P, m_all), hypotheses ``hyps`` (rows index Y's columns), R = r_var I (pixels^2) and the
        Jacobian H (m_all, n_q) at the predicted mean (required for the linearised proposal)."""
        top = max((h.prob for h in hyps), default=0.0)
        hyps = [h for h in hyps if h.prob > self.min_prob * top]
        if not hyps:
            self._finish(np.zeros(self.n))
            return
        if self.proposal == "prior":
            self._finish(self._mixture(np.stack([self._loglik_prior(Y, h, r_var)
                                                 for h in hyps]), hyps))
            return
        self._linearised(Y, hyps, r_var, H)

    def _loglik_prior(self, Y, h: Hypothesis, r_var: float) -> np.ndarray:
        E = h.z - Y[:, h.rows]
        m = h.rows.size
        return -0.5 * (np.einsum("pm,pm->p", E, E) / r_var + m * (LOG_2PI + np.log(r_var)))

    def _mixture(self, L: np.ndarray, hyps: list[Hypothesis]) -> np.ndarray:
        """log sum_h pi_h A^(m_h/2) L_h, from per-hypothesis log-likelihoods L (nH, P)."""
        self._alpha = L + np.array([np.log(h.prob) + h.log_area for h in hyps])[:, None]
        return logsumexp(self._alpha, axis=0)

    def _linearised(self, Y, hyps, r_var, H) -> None:
        w, nq = self.weights, self.pm.n_q
        xbar = w @ self.X
        D = self.X - xbar
        Sig = (D * w[:, None]).T @ D
        a = np.sqrt(1.0 - self.kernel)
        Xc = xbar + a * D  # Liu-West shrinkage keeps the mean and the covariance
        B = self.pm.Q + self.kernel * Sig  # kernel (n_x, n_x)
        Yc = Y + ((a - 1.0) * D[:, :nq]) @ H.T  # predictions at the shrunk particles
        L, terms = [], []
        for h in hyps:
            Hh = H[h.rows]
            E = h.z - Yc[:, h.rows]
            ll, W, BHt, cov = _gaussian_terms(E, Hh, B, r_var)
            L.append(ll), terms.append((W, BHt, cov))
        loglik = self._mixture(np.stack(L), hyps)
        choice = self._choose(self._alpha)
        eps = self.rng.standard_normal((self.n, self.pm.n_x))
        for j, (W, BHt, cov) in enumerate(terms):
            sel = choice == j
            if sel.any():  # x = x_c + K e + chol(B - K S K^T) eps, with K e = B H^T S^-1 e
                Xc[sel] += W[sel] @ BHt.T + eps[sel] @ _chol_psd(cov).T
        self.X = Xc
        self._enforce_limits()
        self._finish(loglik)

    def _gauge_loglik(self) -> np.ndarray:
        """(P,) log N(G q; 0, 1) per particle for ``gauge`` rows G (n_g, n_q) already divided by
        their std (module.GAUGE / GAUGE_SIGMA): the EKF's gauge pseudo-measurement as a
        weight, so particles drifting along the direction a root heading makes redundant (its
        and the hip rods' common yaw) are resampled away instead of spreading the cloud."""
        if self.gauge is None or not len(self.gauge):
            return np.zeros(self.n)
        g = self.X[:, : self.gauge.shape[1]] @ self.gauge.T
        return -0.5 * np.einsum("pg,pg->p", g, g)

    def _choose(self, alpha: np.ndarray) -> np.ndarray:
        """Per particle, a hypothesis index drawn with probabilities softmax(alpha[:, i])."""
        if alpha.shape[0] == 1:
            return np.zeros(self.n, dtype=int)
        p = np.exp(alpha - logsumexp(alpha, axis=0))
        u = self.rng.random(self.n)
        return np.minimum((np.cumsum(p, axis=0) < u).sum(axis=0), alpha.shape[0] - 1)

    def _finish(self, loglik: np.ndarray) -> None:
        """Apply log-likelihoods (P,) and the gauge's, record the evidence, resample if the ESS
        is low."""
        logw = self.logw + loglik + self._gauge_loglik()
        total = logsumexp(logw)
        if not np.isfinite(total):  # every particle impossible: keep the prior weights
            logw, total = self.logw.copy(), 0.0
        self.log_likelihood = float(total)
        self.logw = logw - total
        self.ess_update = self.ess  # before any resampling
        self.resampled = self.ess_update < self.resample_threshold * self.n
        if self.keep_samples:
            self.samples.append((self.X.copy(), self.weights))
        if self.resampled:
            idx = systematic_resample(self.weights, self.rng)
            self.X = self.X[idx]
            self.logw = np.full(self.n, -np.log(self.n))

    def _enforce_limits(self) -> None:
        """Keep angles within LIMITS by reflecting at the limit (the velocity reverses), which
        keeps the cloud spread (clipping piled particles on the limit and froze them there)."""
        if self.limits is None:
            return
        q = self.X[:, : self.pm.n_q]
        lo, hi = self.limits[:, 0], self.limits[:, 1]
        out = (q < lo) | (q > hi)
        if not out.any():
            return
        q[...] = np.where(q < lo, 2 * lo - q, np.where(q > hi, 2 * hi - q, q))
        np.clip(q, lo, hi, out=q)  # a reflection past the other limit
        has = self.pm.vel_index >= 0
        V = self.X[:, self.pm.vel_index[has]]
        V[out[:, has]] *= -1.0
        self.X[:, self.pm.vel_index[has]] = V


def _gaussian_terms(E: np.ndarray, H: np.ndarray, B: np.ndarray, r_var: float):
    """Linearised update of kernels N(x_i, B) by residuals E (P, m), H (m, n_q), R = r_var I:
    per-particle log N(e_i; 0, S) (P,) with S = H B_qq H^T + R; W = E S^-1 (P, m); B H^T
    (n_x, m); and the kernel posterior covariance B - B H^T S^-1 H B (n_x, n_x)."""
    nq, m = H.shape[1], H.shape[0]
    BHt = B[:, :nq] @ H.T  # (n_x, m)
    S = H @ BHt[:nq] + r_var * np.eye(m)
    L = np.linalg.cholesky(S)
    Sinv = cho_solve((L, True), np.eye(m), check_finite=False)
    W = E @ Sinv
    maha = np.einsum("pm,pm->p", E, W)
    logdet = 2.0 * np.log(np.diag(L)).sum()
    return -0.5 * (maha + logdet + m * LOG_2PI), W, BHt, B - BHt @ Sinv @ BHt.T


def _chol_psd(C: np.ndarray) -> np.ndarray:
    """Cholesky factor of a symmetric positive semi-definite C (tiny jitter added)."""
    C = 0.5 * (C + C.T)
    jitter = 1e-12 * max(float(np.trace(C)) / len(C), 1e-300)
    return np.linalg.cholesky(C + jitter * np.eye(len(C)))


# ---------------------------------------------------------------------------- pipeline stage

class PFStage(Stage):
    """Particle filter behind the pipeline: S_mn from the particles' spread (+ R, + H G W G^T H^T
    for the linearised proposal); the likelihood mixes every returned hypothesis."""

    def __init__(self, module, be, pm, cams, sizes, n_particles=500, rng=None,
                 proposal="linearised", keep_samples=False, estimate="mean"):
        super().__init__(module, be, pm, cams, sizes)
        self.pf = ParticleFilter(pm, n_particles, limits=module.LIMITS, rng=rng,
                                 proposal=proposal, keep_samples=keep_samples)
        G = np.asarray(getattr(module, "GAUGE", np.zeros((0, module.N_STATE))), float)
        self.pf.gauge = G / float(module.GAUGE_SIGMA) if len(G) else None
        self.estimate = estimate

    def reset(self, x, P, p) -> None:
        self.pf.initialise(x, P)

    def predict(self) -> None:
        self.pf.predict()

    def predicted(self, p):
        """As EKFStage.predicted, from the particles."""
        self._Y = self.be.measure_batch(self.pf.X[:, : self.nq], self.cams, None, p)
        q = self.pf.x[: self.nq]
        self._H = None
        if self.pf.proposal == "linearised":
            _, self._H = self.be.measure(q, self.cams, None, p)
        mean, S = self.pf.measurement_moments(self._Y, self._H, self.r_var)
        uv = mean.reshape(self.M, self.N, 2)
        X, J = self._geometry(q, p)
        return uv, S.reshape(self.M, self.N, 2, 2), self.visible(X, uv), X, J

    def update(self, hyps, dets, uv, S):
        """Mixture update over every hypothesis; returns (best assign (M, N), mean pair NIS)."""
        fh, nis = [], 0.0
        for i, h in enumerate(hyps):
            rows, z, pairs = frame_pairs(h.assign, dets)
            fh.append(Hypothesis(rows, z, float(h.prob), float(self._log_area[pairs[:, 0]].sum())))
            nis = mean_nis(z, pairs, uv, S) if i == 0 else nis
        self.pf.update(self._Y, fh, self.r_var, self._H)
        assign = hyps[0].assign if hyps else np.full((self.M, self.N), -1)
        return assign, nis

    @property
    def x(self):
        return self.pf.x_map if self.estimate == "map" else self.pf.x

    P = property(lambda self: self.pf.P)
    std = property(lambda self: self.pf.std)
    samples = property(lambda self: self.pf.samples if self.pf.keep_samples else None)
