"""Extended Kalman filter (filterpy-style), and the EKF as the per-frame pipeline drives it.

Names as in the equations: x state (n,), P covariance (n, n), F transition (n, n), Q process noise
(n, n), z measurement (m,), h predicted measurement h(x) (m,), H Jacobian dh/dx (m, n) -- or only
its first columns, the rest being zero (the measurement depends on positions only) --, R
measurement covariance (m, m), (m,) diagonal or a scalar variance, y innovation, S innovation
covariance, K gain.

``EKFStage`` is the filter behind the tracker (the stage interface of :mod:`.stage`): predicted
pixel positions and 2x2 innovation covariances of every camera x marker pair, the update with the
chosen pairs, the joint-limit projection. The smoother is in :mod:`.rts`.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg.lapack import dpotrf, dpotri, dpotrs

from gamodel.track.filters.stage import Stage, chosen_pairs
from gamodel.vision.projection import project_jacobian


class EKF:
    """Extended Kalman filter with the Joseph-form update.

    predict:  x = F x,  P = F P F^T + Q
    update:   y = z - h,  S = H P H^T + R,  K = P H^T S^-1,  x = x + K y,
              P = (I - K H) P (I - K H)^T + K R K^T   (then symmetrised);
              with R = r I and m > max(INFORMATION_ROWS, 4 n) rows the same in information
              form, P = (P^-1 + H^T H / r)^-1 (:meth:`_update_information`)
    After update: ``y``, ``S``, ``K`` and ``nis = y^T S^-1 y`` (normalised innovation squared).
    """

    def __init__(self, x: np.ndarray, P: np.ndarray, F: np.ndarray, Q: np.ndarray):
        self.x = np.array(x, dtype=float)
        self.P = np.array(P, dtype=float)
        self.F = np.asarray(F, dtype=float)
        self.Q = np.asarray(Q, dtype=float)
        self._I = np.eye(self.x.size)
        self.y = self.S = self.K = None
        self.nis = 0.0

    def predict(self) -> None:
        """Propagate x and P one step (x (n,), P (n, n))."""
        self.x = self.F @ self.x
        self.P = self.F @ self.P @ self.F.T + self.Q

    def update(self, z: np.ndarray, h: np.ndarray, H: np.ndarray, R) -> None:
        """Correct with measurement z (m,) given h = h(x) (m,), H (m, n_h <= n), R; m may be 0."""
        if len(z) == 0:
            self.y, self.nis = np.zeros(0), 0.0
            return
        nh, m, n = H.shape[1], len(z), self.x.size
        y = np.asarray(z, dtype=float) - h
        if np.ndim(R) == 0 and m > INFORMATION_ROWS and m > 4 * n:
            self._update_information(y, H, float(R))
            return
        buf = np.empty((n + 1, m))  # rows: (P H^T)^T then y; buf.T is the Fortran RHS of potrs
        PHt = np.matmul(self.P[:, :nh], H.T, out=buf[:n])  # (n, m)
        scalar = np.ndim(R) == 0
        S = H @ PHt[:nh]
        if scalar:
            S.flat[:: m + 1] += float(R)
        else:
            S += _as_matrix(R, m)
        L, info = dpotrf(S, lower=1, clean=0)
        if info != 0:
            raise np.linalg.LinAlgError("innovation covariance S is not positive definite")
        buf[n] = y
        sol, _ = dpotrs(L, buf.T, lower=1, overwrite_b=1)
        K = sol[:, :n].T  # (n, m) = P H^T S^-1
        self.x = self.x + K @ y
        KRKt = float(R) * (K @ K.T) if scalar else K @ _as_matrix(R, m) @ K.T
        self.P = _joseph(self.P, K, H, KRKt, self._I)
        self.y, self.S, self.K = y, S, K
        self.nis = float(y @ sol[:, n])


    def _update_information(self, y: np.ndarray, H: np.ndarray, r: float) -> None:
        """The same update in information form, for R = r I and many more rows than states
        (a rig of 20+ cameras: m = 640 rows at 40 cameras, n = 36): P+ = (P^-1 + H^T H / r)^-1,
        K = P+ H^T / r, x+ = x + K y, costing O(m n^2) instead of the O(m^3) Cholesky of the
        m x m S; P+ is symmetric positive definite by construction (no Joseph form needed).
        y^T S^-1 y by the matrix inversion lemma: (y^T y - b^T P+_hh b / r) / r, b = H^T y.
        ``S`` is not formed (None)."""
        n, nh = self.x.size, H.shape[1]
        A = _spd_inverse(self.P)
        A[:nh, :nh] += (H.T @ H) / r
        P = _spd_inverse(A)
        b = H.T @ y
        K = (P[:, :nh] @ H.T) / r
        self.x = self.x + P[:, :nh] @ b / r
        self.P = 0.5 * (P + P.T)
        self.y, self.S, self.K = y, None, K
        self.nis = float((y @ y - b @ P[:nh, :nh] @ b / r) / r)


# rows above which (and above 4x the states) a scalar-R update takes the information form; below,
# the m x m Cholesky costs under a millisecond and the Joseph form is kept
INFORMATION_ROWS = 300


def _spd_inverse(A: np.ndarray) -> np.ndarray:
    """Inverse of a symmetric positive definite A (n, n) through its Cholesky factor (LAPACK)."""
    L, info = dpotrf(A, lower=1, clean=1)
    if info != 0:
        raise np.linalg.LinAlgError("covariance is not positive definite")
    inv, info = dpotri(L, lower=1)
    inv = np.tril(inv)
    return inv + np.tril(inv, -1).T


def _as_matrix(R, m: int) -> np.ndarray:
    """R given as a scalar variance, a diagonal (m,) or a matrix (m, m) -> (m, m)."""
    R = np.asarray(R, dtype=float)
    if R.ndim == 0:
        return np.eye(m) * R
    return np.diag(R) if R.ndim == 1 else R


def _joseph(P: np.ndarray, K: np.ndarray, H: np.ndarray, KRKt: np.ndarray,
            I: np.ndarray) -> np.ndarray:
    """Joseph form (I - K H) P (I - K H)^T + K R K^T (given as KRKt), symmetrised; H may cover
    only the first columns."""
    A = I.copy()
    A[:, : H.shape[1]] -= K @ H
    P = A @ P @ A.T + KRKt
    return 0.5 * (P + P.T)


class EKFStage(Stage):
    """EKF behind the pipeline: S_mn = H_mn P H_mn^T + R from the generated Jacobian.

    With marker-displacement states (``pm.n_disp``, gamodel.track.filters.dynamics.with_displacements)
    marker n is ``X_n(q) + d_n``: its pixels and dpi/dX come from gamodel.vision.projection at that
    point and its Jacobian rows are ``[dpi/dX dX_n/dq, 0, ..., dpi/dX, ...]`` (dX/dq from the
    generated code).
    """

    def reset(self, x, P, p) -> None:
        self.ekf = EKF(x, P, self.pm.F, self.pm.Q)
        self.x_pred, self.P_pred = self.ekf.x, self.ekf.P
        self._d0 = self.pm.n_x - getattr(self.pm, "n_disp", 0)

    def predict(self) -> None:
        self.ekf.predict()
        self.x_pred, self.P_pred = self.ekf.x, self.ekf.P

    def predicted(self, p):
        """uv (M, N, 2), S (M, N, 2, 2), valid (M, N), markers (N, 3), joints (J, 3)."""
        q, P = self.ekf.x[: self.nq], self.ekf.P
        if self._d0 < self.pm.n_x:
            X, JX = self._markers_and_jacobian(q, p)
            X, J = X + self.ekf.x[self._d0:].reshape(-1, 3), self.be.joints(q, p)
            S = self._displaced(X, JX, P)
        else:
            X, J = self._geometry(q, p)
            self._y, self._H = self.be.measure(q, self.cams, None, p)
            Hr = self._H.reshape(-1, 2, self.nq)
            S = Hr @ P[: self.nq, : self.nq] @ Hr.transpose(0, 2, 1)
        S[:, 0, 0] += self.r_var
        S[:, 1, 1] += self.r_var
        uv = self._y.reshape(self.M, self.N, 2)
        return uv, S.reshape(self.M, self.N, 2, 2), self.visible(X, uv), X, J

    def _markers_and_jacobian(self, q, p):
        """Markers (N, 3) and dX/dq (N, 3, nq) from one kernel run where the backend has one."""
        both = getattr(self.be, "markers_and_jacobian", None)
        return both(q, p) if both else (self.be.markers(q, p), self.be.markers_jacobian(q, p))

    def _displaced(self, X, JX, P):
        """Displaced markers X (N, 3), their dX/dq JX (N, 3, nq): set self._y (2MN,), self._H
        (2MN, nq) and self._D = dpi/dX (M, N, 2, 3); return H P H^T (MN, 2, 2)."""
        uv, D = zip(*(project_jacobian(X, cam) for cam in self.cams))
        self._y, self._D = np.stack(uv).ravel(), np.stack(D)
        N, d0, nq = self.N, self._d0, self.nq
        D = self._D.reshape(-1, 2, 3)
        n = np.tile(np.arange(N), self.M)
        Hr = D @ JX[n]                                                 # (MN, 2, nq)
        self._H = Hr.reshape(-1, nq)
        idx = d0 + np.arange(3 * N).reshape(N, 3)
        Pqd = P[:nq][:, idx].transpose(1, 0, 2)                        # (N, nq, 3)
        Pdd = P[idx[:, :, None], idx[:, None, :]]                      # (N, 3, 3)
        cross = Hr @ Pqd[n] @ D.transpose(0, 2, 1)                     # (MN, 2, 2)
        return (Hr @ P[:nq, :nq] @ Hr.transpose(0, 2, 1) + cross + cross.transpose(0, 2, 1)
                + D @ Pdd[n] @ D.transpose(0, 2, 1))

    def update(self, hyps, dets, uv, S):
        """Update with the best hypothesis; returns (assign (M, N), mean pair NIS)."""
        assign = hyps[0].assign if hyps else np.full((self.M, self.N), -1)
        k, z = chosen_pairs(assign, dets)
        H = self._H.reshape(-1, 2, self.nq)[k].reshape(-1, self.nq)
        if self._d0 < self.pm.n_x and k.size:
            H = self._full_rows(H, k)
        self.ekf.update(z, self._y.reshape(-1, 2)[k].ravel(), H, self.r_var)
        # y^T S^-1 y of the whole update per pair (2 expected), as mean_nis but with the
        # cross-pair correlations of S
        nis = 2.0 * self.ekf.nis / len(z) if len(z) else 0.0
        self.update_gauge()
        self._enforce_limits()
        return assign, nis

    def update_gauge(self) -> None:
        """The gauge pseudo-measurement ``0 = G q + w``, w ~ N(0, GAUGE_SIGMA^2) (module.GAUGE,
        docs/models.md): keeps the angles the root rotation makes redundant from drifting."""
        G = getattr(self.module, "GAUGE", None)
        if G is not None and len(G):
            q = self.ekf.x[: self.nq]
            self.ekf.update(np.zeros(len(G)), G @ q, G, self.module.GAUGE_SIGMA ** 2)

    def _full_rows(self, Hq, k):
        """Jacobian rows (2K, n_x) of the chosen pairs k (K,) with their displacement columns."""
        H = np.zeros((len(Hq), self.pm.n_x))
        H[:, : self.nq] = Hq
        rows = np.arange(2 * len(k)).reshape(-1, 2)
        cols = self._d0 + 3 * (k % self.N)[:, None] + np.arange(3)
        H[rows[:, :, None], cols[:, None, :]] = self._D.reshape(-1, 2, 3)[k]
        return H

    def _enforce_limits(self) -> None:
        """Project the estimate onto the joint limits (clip q, zero the velocity pushing out)."""
        x, lim = self.ekf.x, self.module.LIMITS
        q = x[: self.nq]
        out = (q < lim[:, 0]) | (q > lim[:, 1])
        if out.any():
            x[: self.nq] = np.clip(q, lim[:, 0], lim[:, 1])
            v = self.pm.vel_index[out]
            x[v[v >= 0]] = 0.0

    x = property(lambda self: self.ekf.x)
    P = property(lambda self: self.ekf.P)
    std = property(lambda self: np.sqrt(np.diag(self.ekf.P)))
