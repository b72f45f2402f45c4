"""Rauch-Tung-Striebel smoother over one uninterrupted filter run (filterpy's ``rts_smoother``)."""

from __future__ import annotations

import numpy as np
from scipy.linalg import cho_factor, cho_solve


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
