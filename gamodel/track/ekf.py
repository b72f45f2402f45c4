"""Extended Kalman filter (filterpy-style) and the Rauch-Tung-Striebel smoother.

Names as in the equations: x state (n,), P covariance (n, n), F transition (n, n), Q process noise
(n, n), z measurement (m,), h predicted measurement h(x) (m,), H Jacobian dh/dx (m, n) -- or only
its first columns, the rest being zero (the measurement depends on positions only) --, R
measurement covariance (m, m), (m,) diagonal or a scalar variance, y innovation, S innovation
covariance, K gain.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import cho_factor, cho_solve
from scipy.linalg.lapack import dpotrf, dpotrs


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
        nh, m = H.shape[1], len(z)
        y = np.asarray(z, dtype=float) - h
        PHt = self.P[:, :nh] @ H.T  # (n, m)
        scalar = np.ndim(R) == 0
        S = H @ PHt[:nh]
        if scalar:
            S[np.diag_indices(m)] += float(R)
        else:
            S += _as_matrix(R, m)
        L, info = dpotrf(S, lower=1, clean=0)
        if info != 0:
            raise np.linalg.LinAlgError("innovation covariance S is not positive definite")
        sol, _ = dpotrs(L, np.column_stack([PHt.T, y]), lower=1)
        K = sol[:, :-1].T  # (n, m) = P H^T S^-1
        self.x = self.x + K @ y
        KRKt = float(R) * (K @ K.T) if scalar else K @ _as_matrix(R, m) @ K.T
        self.P = _joseph(self.P, K, H, KRKt, self._I)
        self.y, self.S, self.K = y, S, K
        self.nis = float(y @ sol[:, -1])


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
