"""The array handling shared by the generated modules' backends, and the Python backend.

Generated modules hold the constants and straight-line kernels; :class:`Backend` checks shapes,
packs cameras and runs the measurement function (projection through gamodel.vision.projection)
on the kernels' outputs; :class:`PythonBackend` runs the Python kernels, the C backend
(gamodel.runtime.cbackend) the compiled ones.
"""

from __future__ import annotations

import math

import numpy as np

from gamodel.errors import InputError
from gamodel.vision import projection

_F64 = np.dtype(np.float64)


def packed_cameras(cameras) -> np.ndarray:
    """List of Camera or a packed (M, 21) array -> contiguous float64 (M, 21)."""
    if isinstance(cameras, np.ndarray):
        cams = np.ascontiguousarray(cameras, dtype=np.float64)
    else:
        from gamodel.vision.camera import pack_cameras
        cams = np.ascontiguousarray(pack_cameras(list(cameras)), dtype=np.float64)
    if cams.ndim != 2 or cams.shape[1] != projection.N_PACKED:
        raise InputError(f"must have shape (M, {projection.N_PACKED}) (got {cams.shape})", key="cameras")
    return cams


_ALL_PAIRS: dict = {}


def pair_array(n_cam: int, n_marker: int, pairs) -> np.ndarray:
    """(K, 2) int32 (camera, marker) pairs; None = every camera x every marker, camera-major."""
    if pairs is None:
        key = (n_cam, n_marker)
        if key not in _ALL_PAIRS:
            grid = np.indices((n_cam, n_marker)).reshape(2, -1).T
            _ALL_PAIRS[key] = np.ascontiguousarray(grid, dtype=np.int32)
        return _ALL_PAIRS[key]
    arr = np.asarray(pairs)
    if arr.size == 0:
        return np.zeros((0, 2), dtype=np.int32)
    if arr.ndim != 2 or arr.shape[1] != 2 or not np.issubdtype(arr.dtype, np.integer):
        raise InputError(f"must be an integer array of shape (K, 2) (got {arr.dtype} {arr.shape})", key="pairs")
    bad = (arr[:, 0] < 0) | (arr[:, 0] >= n_cam) | (arr[:, 1] < 0) | (arr[:, 1] >= n_marker)
    if bad.any():
        row = int(np.argmax(bad))
        raise InputError(f"row {row} must index a camera < {n_cam} and a marker < {n_marker} "
                         f"(got {arr[row].tolist()})", key="pairs")
    return np.ascontiguousarray(arr, dtype=np.int32)


def _state(q, n: int) -> np.ndarray:
    q = np.ascontiguousarray(q, dtype=np.float64)
    if q.shape != (n,):
        raise InputError(f"must have shape ({n},) (got {q.shape})", key="q")
    return q


def _states(Q, n: int) -> np.ndarray:
    Q = np.ascontiguousarray(Q, dtype=np.float64)
    if Q.ndim != 2 or Q.shape[1] != n:
        raise InputError(f"must have shape (P, {n}) (got {Q.shape})", key="Q")
    return Q


class Backend:
    """Array handling common to both backends; subclasses provide ``_run`` / ``_run_batch``.

    ``info`` is the generated module's namespace (N_STATE, N_MARKER, N_PARAM, N_SEGMENT, DEFAULT_PARAMS).
    """

    name = "python"

    def __init__(self, info: dict):
        self.n, self.m = info["N_STATE"], info["N_MARKER"]
        self.np_, self.s = info["N_PARAM"], info["N_SEGMENT"]
        self.default_p = np.ascontiguousarray(info["DEFAULT_PARAMS"], dtype=np.float64)

    def _params(self, p) -> np.ndarray:
        if p is None:
            return self.default_p
        p = np.ascontiguousarray(p, dtype=np.float64)
        if p.shape != (self.np_,):
            raise InputError(f"must have shape ({self.np_},) (got {p.shape})", key="p")
        return p

    def markers(self, q, p=None) -> np.ndarray:
        return self._run("markers", _state(q, self.n), self._params(p), 3 * self.m).reshape(self.m, 3)

    def markers_jacobian(self, q, p=None) -> np.ndarray:
        out = self._run("markers_jacobian", _state(q, self.n), self._params(p), 3 * self.m * (1 + self.n))
        return out[3 * self.m:].reshape(self.m, 3, self.n)

    def params_jacobian(self, q, p=None) -> np.ndarray:
        out = self._run("params_jacobian", _state(q, self.n), self._params(p), 3 * self.m * self.np_)
        return out.reshape(self.m, 3, self.np_)

    def joints(self, q, p=None) -> np.ndarray:
        return self._run("joints", _state(q, self.n), self._params(p), 3 * (self.s + 1)).reshape(-1, 3)

    def markers_batch(self, Q, p=None) -> np.ndarray:
        Q = _states(Q, self.n)
        return self._run_batch("markers", Q, self._params(p), 3 * self.m).reshape(len(Q), self.m, 3)

    def markers_jacobian_batch(self, Q, p=None) -> np.ndarray:
        Q = _states(Q, self.n)
        out = self._run_batch("markers_jacobian", Q, self._params(p), 3 * self.m * (1 + self.n))
        return out[:, 3 * self.m:].reshape(len(Q), self.m, 3, self.n)

    def joints_batch(self, Q, p=None) -> np.ndarray:
        Q = _states(Q, self.n)
        return self._run_batch("joints", Q, self._params(p), 3 * (self.s + 1)).reshape(len(Q), -1, 3)

    def markers_and_jacobian(self, q, p=None):
        """(N_MARKER, 3) positions and (N_MARKER, 3, N_STATE) Jacobian from one kernel run."""
        out = self._run("markers_jacobian", _state(q, self.n), self._params(p), 3 * self.m * (1 + self.n))
        return out[:3 * self.m].reshape(self.m, 3), out[3 * self.m:].reshape(self.m, 3, self.n)

    def measure(self, q, cameras, pairs=None, p=None):
        """y (2K,) pixels (u, v interleaved per pair) and H = dy/dq (2K, N_STATE)."""
        cams = packed_cameras(cameras)
        pairs = pair_array(len(cams), self.m, pairs)
        X, J = self.markers_and_jacobian(q, p)
        y, H = np.empty((len(pairs), 2)), np.empty((len(pairs), 2, self.n))
        for c in np.unique(pairs[:, 0]):
            sel = pairs[:, 0] == c
            idx = pairs[sel, 1]
            y[sel], D = projection.project_jacobian(X[idx], cams[c])
            H[sel] = D @ J[idx]
        return y.reshape(-1), H.reshape(-1, self.n)

    def measure_batch(self, Q, cameras, pairs=None, p=None) -> np.ndarray:
        """(P, 2K) pixels for states Q (P, N_STATE) (no Jacobian)."""
        cams = packed_cameras(cameras)
        pairs = pair_array(len(cams), self.m, pairs)
        X = self.markers_batch(Q, p)
        Y = np.empty((len(X), len(pairs), 2))
        for c in np.unique(pairs[:, 0]):
            rows = np.flatnonzero(pairs[:, 0] == c)
            idx = pairs[rows, 1]
            uv = projection.project(X if np.array_equal(idx, np.arange(self.m)) else X[:, idx], cams[c])
            if rows[-1] - rows[0] == len(rows) - 1:
                Y[:, rows[0]:rows[-1] + 1] = uv
            else:
                Y[:, rows] = uv
        return Y.reshape(len(X), -1)


    def measure_jacobian_batch(self, Q, cameras, pairs=None, p=None):
        """Y (P, 2K) pixels and H (P, 2K, N_STATE) for states Q (P, N_STATE) (vectorised numpy)."""
        cams = packed_cameras(cameras)
        pairs = pair_array(len(cams), self.m, pairs)
        Q = _states(Q, self.n)
        out = self._run_batch("markers_jacobian", Q, self._params(p), 3 * self.m * (1 + self.n))
        X = out[:, :3 * self.m].reshape(len(Q), self.m, 3)
        J = out[:, 3 * self.m:].reshape(len(Q), self.m, 3, self.n)
        Y, H = np.empty((len(Q), len(pairs), 2)), np.empty((len(Q), len(pairs), 2, self.n))
        for c in np.unique(pairs[:, 0]):
            rows = np.flatnonzero(pairs[:, 0] == c)
            idx = pairs[rows, 1]
            Xc, Jc = (X, J) if np.array_equal(idx, np.arange(self.m)) else (X[:, idx], J[:, idx])
            uv, D = projection.project_jacobian(Xc.reshape(-1, 3), cams[c])
            D = D.reshape(len(Q), -1, 2, 3)
            if rows[-1] - rows[0] == len(rows) - 1:  # contiguous rows (camera-major): write in place
                Y[:, rows[0]:rows[-1] + 1] = uv.reshape(len(Q), -1, 2)
                np.matmul(D, Jc, out=H[:, rows[0]:rows[-1] + 1])
            else:
                Y[:, rows], H[:, rows] = uv.reshape(len(Q), -1, 2), D @ Jc
        return Y.reshape(len(Q), -1), H.reshape(len(Q), -1, self.n)


class PythonBackend(Backend):
    """Runs the generated Python kernels: lists of floats for one state, numpy columns for a batch."""

    def __init__(self, info: dict):
        super().__init__(info)
        self.kernels = info["_KERNELS"]

    def _run(self, kind, q, p, size) -> np.ndarray:
        out = [0.0] * size
        qs, ps = q.tolist(), p.tolist()
        for k in self.kernels[kind]:
            k(qs, ps, out, math.cos, math.sin)
        return np.array(out)

    def _run_batch(self, kind, Q, p, size) -> np.ndarray:
        out = np.zeros((size, len(Q)))
        cols, ps = list(Q.T), p.tolist()
        for k in self.kernels[kind]:
            k(cols, ps, out, np.cos, np.sin)
        return np.ascontiguousarray(out.T)  # (P, size); later gathers on the strided view are slow


