"""Extended Kalman filter (filterpy-style) and the Rauch-Tung-Striebel smoother.

Names as in the equations: x state (n,), P covariance (n, n), F transition (n, n), Q process noise
(n, n), z measurement (m,), h predicted measurement h(x) (m,), H Jacobian dh/dx (m, n) -- or only
its first columns, the rest being zero (the measurement depends on positions only) --, R
measurement covariance (m, m), (m,) diagonal or a scalar variance, y innovation, S innovation
covariance, K gain.

Also here: ``Stage``/``EKFStage``, the EKF as the per-frame pipeline drives it (predicted pixel
positions and 2x2 innovation covariances of every camera x marker pair, update with the chosen
pairs, joint-limit projection), and ``blas_threads`` (one OpenBLAS thread for small matrices).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import cho_factor, cho_solve
from scipy.linalg.lapack import dpotrf, dpotrs

from gamodel.vision.projection import project_jacobian


class EKF:
    """Extended Kalman filter with the Joseph-form update.

    predict:  x = F x,  P = F P F^T + Q
    update:   y = z - h,  S = H P H^T + R,  K = P H^T S^-1,  x = x + K y,
              P = (I - K H) P (I - K H)^T + K R K^T   (then symmetrised)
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


def rts_smooth(xs: np.ndarray, Ps: np.ndarray, x_preds: np.ndarray, P_preds: np.ndarray,
               F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rauch-Tung-Striebel smoother over one uninterrupted filter run.

    xs, Ps: filtered x_k|k (T, n), P_k|k (T, n, n); x_preds, P_preds: predictions x_k|k-1,
    P_k|k-1 (T, n), (T, n, n) (entry 0 unused); F (n, n). Returns smoothed (T, n), (T, n, n):
        C_k = P_k|k F^T P_k+1|k^-1
        x_k|T = x_k|k + C_k (x_k+1|T - x_k+1|k),  P_k|T = P_k|k + C_k (P_k+1|T - P_k+1|k) C_k^T
    """
    xs_s, Ps_s = np.array(xs, dtype=float), np.array(Ps, dtype=float)
    for k in range(len(xs) - 2, -1, -1):
        cho = cho_factor(P_preds[k + 1], lower=True, check_finite=False)
        C = cho_solve(cho, F @ Ps[k], check_finite=False).T  # P F^T Pp^-1 (Pp, P symmetric)
        xs_s[k] = xs[k] + C @ (xs_s[k + 1] - x_preds[k + 1])
        P = Ps[k] + C @ (Ps_s[k + 1] - P_preds[k + 1]) @ C.T
        Ps_s[k] = 0.5 * (P + P.T)
    return xs_s, Ps_s


# ---------------------------------------------------------------------------- pipeline stage
# What gamodel.track.tracker.Tracker drives each frame: predicted image positions and 2x2
# innovation covariances of every (camera, marker) pair, then the update with chosen pairs.

def frame_pairs(assign: np.ndarray, dets: list):
    """Chosen pairs of an assignment (M, N) (detection index or -1) with detections (list of M
    (Q_m, 2) arrays): rows (2K,) into the camera-major all-pairs measurement vector, z (2K,)
    pixels, pairs (K, 2) (camera, marker)."""
    k, z = chosen_pairs(assign, dets)
    if k.size == 0:
        return np.zeros(0, dtype=np.intp), np.zeros(0), np.zeros((0, 2), dtype=np.intp)
    N = assign.shape[1]
    rows = np.stack([2 * k, 2 * k + 1], axis=1).ravel()
    return rows, z, np.stack([k // N, k % N], axis=1)


def chosen_pairs(assign: np.ndarray, dets: list):
    """Chosen pairs of an assignment (M, N) as camera-major pair indices k = m N + n (K,) and
    their detections z (2K,) pixels (u, v interleaved)."""
    flat = assign.ravel()
    k = np.flatnonzero(flat >= 0)
    if k.size == 0:
        return k, np.zeros(0)
    offs = np.cumsum([0] + [len(d) for d in dets[:-1]])
    z = np.concatenate(dets)[offs[k // assign.shape[1]] + flat[k]]
    return k, z.ravel()


def pair_nis(d: np.ndarray, S: np.ndarray) -> np.ndarray:
    """d^T S^-1 d for residuals d (K, 2) and 2x2 covariances S (K, 2, 2) -> (K,)."""
    a, b, c = S[:, 0, 0], S[:, 0, 1], S[:, 1, 1]
    det = a * c - b * b
    return (c * d[:, 0] ** 2 - 2 * b * d[:, 0] * d[:, 1] + a * d[:, 1] ** 2) / det


def mean_nis(z, pairs, uv, S) -> float:
    """Mean per-pair normalised innovation of chosen pairs (K, 2) with detections z (2K,)
    (expected 2), 0 if none."""
    if len(pairs) == 0:
        return 0.0
    m, n = pairs[:, 0], pairs[:, 1]
    return float(pair_nis(z.reshape(-1, 2) - uv[m, n], S[m, n]).mean())


class Stage:
    """What both filters share: cameras, visibility of the predicted markers, noise."""

    margin_px = 20.0

    def __init__(self, module, be, pm, cams, sizes):
        self.module, self.be, self.pm, self.cams, self.sizes = module, be, pm, cams, sizes
        self.M, self.N, self.nq = len(cams), module.N_MARKER, pm.n_q
        self.r_var = float(module.MEASUREMENT_NOISE_PX) ** 2
        self._R = cams[:, 9:18].reshape(-1, 3, 3)
        self._t = cams[:, 18:21]
        self._log_area = np.log(sizes[:, 0] * sizes[:, 1])

    def visible(self, X: np.ndarray, uv: np.ndarray) -> np.ndarray:
        """(M, N) bool: marker in front of camera and predicted inside the image (+ margin)."""
        depth = np.einsum("mj,nj->mn", self._R[:, 2], X) + self._t[:, 2:3]
        lo, hi = -self.margin_px, self.sizes[:, None, :] + self.margin_px
        inside = ((uv > lo) & (uv < hi)).all(axis=-1)
        return (depth > 1e-3) & inside

    def _geometry(self, q, p):
        return self.be.markers(q, p), self.be.joints(q, p)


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
        self._enforce_limits()
        # y^T S^-1 y of the whole update per pair (2 expected), as mean_nis but with the
        # cross-pair correlations of S
        return assign, 2.0 * self.ekf.nis / len(z) if len(z) else 0.0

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


# ---------------------------------------------------------------------------- BLAS threads
_SET = ("scipy_openblas_set_num_threads64_", "scipy_openblas_set_num_threads", "openblas_set_num_threads")
_GET = ("scipy_openblas_get_num_threads64_", "scipy_openblas_get_num_threads", "openblas_get_num_threads")


_LIBS: dict = {}


def _openblas_libs() -> list:
    """(set, get) ctypes functions of every OpenBLAS loaded in this process (Linux; else []),
    looked up once (numpy's and scipy's are loaded by the time the filters run)."""
    import ctypes

    if "done" in _LIBS:
        return _LIBS["done"]
    try:
        with open("/proc/self/maps") as fh:
            paths = sorted({ln.split()[-1] for ln in fh if "openblas" in ln.lower() and "/" in ln})
    except OSError:
        return []
    out = _LIBS.setdefault("done", [])
    for path in paths:
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        s = next((getattr(lib, n) for n in _SET if hasattr(lib, n)), None)
        g = next((getattr(lib, n) for n in _GET if hasattr(lib, n)), None)
        if s is not None and g is not None:
            out.append((s, g))
    return out


class blas_threads:
    """Context manager running OpenBLAS with ``n`` threads (restored on exit).

    The filters work on small matrices (tens of rows), where OpenBLAS's threading costs far more
    than it saves (a 48 x 48 Cholesky solve took 0.8 ms with 2 threads, 45 us with one).
    """

    def __init__(self, n: int = 1):
        self.n, self._saved = int(n), []

    def __enter__(self):
        import ctypes

        for s, g in _openblas_libs():
            g.restype = ctypes.c_int
            self._saved.append((s, g()))
            s(ctypes.c_int(self.n))
        return self

    def __exit__(self, *exc):
        import ctypes

        for s, prev in self._saved:
            s(ctypes.c_int(prev))
        self._saved = []
