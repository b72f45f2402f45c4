"""Load generated measurement models, and the model-independent runtime they share.

``load(name_or_path)`` returns a generated module (docs/architecture.md, "Generated module API").
Generated modules hold the constants and straight-line kernels; the array handling, the
measurement function (projection through gamodel.projection) and the cffi C backend live here.
Nothing here imports sympy, symengine, jinja2 or codegen: a YAML path is generated into the cache
by running ``gamodel generate`` in a subprocess.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import math
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np

from gamodel import projection
from gamodel.errors import InputError, ModelError

_F64 = np.dtype(np.float64)
STANDARD_MODELS = ("leg", "two_legs", "two_arms", "full_body")


def cache_dir() -> Path:
    """``$GAMODEL_CACHE`` or ``~/.cache/gamodel`` (created on demand)."""
    root = Path(os.environ.get("GAMODEL_CACHE") or Path.home() / ".cache" / "gamodel")
    root.mkdir(parents=True, exist_ok=True)
    return root


def load(name_or_path):
    """Standard model name, path to a generated ``.py``, or a model ``.yaml`` -> generated module."""
    text = str(name_or_path)
    path = Path(text)
    if not path.exists():
        from gamodel.spec import available_models, standard_model_path
        if text in STANDARD_MODELS:
            return importlib.import_module(f"generated.{text}")
        if text in available_models():  # other packaged models: generated into the cache
            path = standard_model_path(text)
    if not path.is_file():
        raise ModelError(f"must be a packaged model name, a generated .py "
                         f"or a model .yaml (got {text!r})", file=text)
    if path.suffix in (".yaml", ".yml"):
        committed = _committed_for(path)
        if committed is not None:
            return committed
        path = _generate_cached(path)
    return _import_file(path)


def _committed_for(yaml_path: Path):
    """The committed generated module whose source has the same sha256 as ``yaml_path``, if any."""
    digest = hashlib.sha256(yaml_path.read_bytes()).hexdigest()
    for name in STANDARD_MODELS:
        if yaml_path.stem == name:
            module = importlib.import_module(f"generated.{name}")
            if module.SOURCE_SHA256 == digest:
                return module
    return None


def _import_file(path: Path):
    """Import a generated .py by path (once per resolved path)."""
    key = hashlib.sha256(str(path.resolve()).encode()).hexdigest()[:16]
    name = f"_gamodel_generated_{key}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def _generate_cached(yaml_path: Path) -> Path:
    """Generate a YAML model into ``cache_dir()/models/<sha256>/`` once; return the .py path."""
    digest = hashlib.sha256(yaml_path.read_bytes()).hexdigest()
    out = cache_dir() / "models" / digest
    found = sorted(out.glob("*.py")) if out.is_dir() else []
    if not found:
        cmd = [sys.executable, "-m", "gamodel.cli", "generate", str(yaml_path), "--out", str(out)]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if res.returncode:
            raise ModelError(" ".join((res.stderr or res.stdout).split()) or "generation failed",
                             file=str(yaml_path))
        found = sorted(out.glob("*.py"))
    return found[0]


# ---------------------------------------------------------------------------- shared helpers

def packed_cameras(cameras) -> np.ndarray:
    """List of Camera or a packed (M, 21) array -> contiguous float64 (M, 21)."""
    if isinstance(cameras, np.ndarray):
        cams = np.ascontiguousarray(cameras, dtype=np.float64)
    else:
        from gamodel.camera import pack_cameras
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


# ---------------------------------------------------------------------------- C backend (cffi)

C_CDEF = """
void gam_markers(const double *q, const double *p, double *out, int n);
void gam_markers_jacobian(const double *q, const double *p, double *out, int n);
void gam_params_jacobian(const double *q, const double *p, double *out, int n);
void gam_joints(const double *q, const double *p, double *out, int n);
void gam_measure(const double *q, const double *p, const double *cams, const int *pairs, int npairs,
                 double *y, double *H);
void gam_measure_all(const double *q, const double *p, const double *cams, int ncam, double *y, double *H);
void gam_measure_batch(const double *Q, const double *p, const double *cams, const int *pairs,
                       int npairs, double *Y, int n);
void gam_measure_jacobian_batch(const double *Q, const double *p, const double *cams, const int *pairs,
                                int npairs, double *Y, double *H, int n);
const char *gam_model_name(void);
void gam_sizes(int *out);
"""
C_FLAGS = ("-O2", "-std=c99", "-fno-strict-aliasing")
C_FLAGS_LARGE = ("-O1", "-std=c99", "-fno-strict-aliasing")  # gcc -O2 time grows fast with size
LARGE_SOURCE = 150_000  # characters of C above which C_FLAGS_LARGE is used
_WARNED: set = set()


class CompileUnavailable(RuntimeError):
    """No working C compiler (or cffi) on this machine."""


def build_c(source: str, folder: Path | None = None):
    """Compile C ``source`` with cffi (API mode) into ``folder`` (default: the cache), keyed by its hash.

    Returns the extension module (``.ffi``, ``.lib``). Raises CompileUnavailable without a compiler.
    """
    import importlib.machinery
    flags = C_FLAGS_LARGE if len(source) > LARGE_SOURCE else C_FLAGS
    key = hashlib.sha256("\0".join((source, C_CDEF, *flags, sys.version)).encode()).hexdigest()[:20]
    name = f"_gamodel_c_{key}"
    folder = Path(folder) if folder else cache_dir() / "c"
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / (name + importlib.machinery.EXTENSION_SUFFIXES[0])
    if not target.is_file():
        _compile(name, source, folder, target, flags)
    if name not in sys.modules:  # the same source (e.g. a cached copy of a model) loads once
        spec = importlib.util.spec_from_file_location(name, target)
        sys.modules[name] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules[name])
    return sys.modules[name]


def _compile(name: str, source: str, folder: Path, target: Path, flags) -> None:
    import tempfile
    try:
        import cffi
    except ImportError as err:
        raise CompileUnavailable(f"cffi is not installed ({err})") from None
    ffi = cffi.FFI()
    ffi.cdef(C_CDEF)
    ffi.set_source(name, source, extra_compile_args=list(flags), libraries=["m"])
    with tempfile.TemporaryDirectory(dir=folder, prefix=".build-") as tmp:
        try:
            built = ffi.compile(tmpdir=tmp, verbose=False)
        except Exception as err:  # distutils/setuptools raise various types when gcc is missing
            raise CompileUnavailable(" ".join(str(err).split())[:200]) from None
        os.replace(built, target)


def c_backend(info: dict, c_path: Path):
    """The compiled backend of a generated module, or its Python backend with a one-line warning."""
    try:
        if not Path(c_path).is_file():
            raise CompileUnavailable(f"{Path(c_path).name} was not generated (use --backend python,c)")
        module = build_c(Path(c_path).read_text(encoding="utf-8"))
        return CBackend(info, module.ffi, module.lib)
    except (CompileUnavailable, OSError) as err:  # no compiler, or an unwritable cache
        if str(c_path) not in _WARNED:
            _WARNED.add(str(c_path))
            warnings.warn(f"gamodel: C backend unavailable, using Python ({err})", RuntimeWarning, stacklevel=3)
        return PythonBackend(info)


class CBackend(Backend):
    """Calls the compiled functions; outputs are fresh numpy arrays, inputs are passed without copies."""

    name = "c"

    def __init__(self, info: dict, ffi, lib):
        super().__init__(info)
        self.ffi, self.lib = ffi, lib
        sizes = ffi.new("int[4]")
        lib.gam_sizes(sizes)
        if tuple(sizes) != (self.n, self.np_, self.m, self.s):
            raise CompileUnavailable(f"C source sizes {tuple(sizes)} do not match the Python module")
        self._fn = {"markers": lib.gam_markers, "markers_jacobian": lib.gam_markers_jacobian,
                    "params_jacobian": lib.gam_params_jacobian, "joints": lib.gam_joints}
        self._buf = ffi.from_buffer
        self._pd = self._ptr(self.default_p)
        self._cams = (None, None, 0, None)
        self._qshape = (self.n,)
        self._ysize = 2 * self.m  # rows of y per camera
        self._measure_all = lib.gam_measure_all

    def _ptr(self, arr, kind: str = "double[]"):
        return self._buf(kind, arr) if arr.size else self.ffi.NULL

    def _run(self, kind, q, p, size) -> np.ndarray:
        out = np.empty(size)
        self._fn[kind](self._ptr(q), self._ptr(p), self._ptr(out), 1)
        return out

    def _run_batch(self, kind, Q, p, size) -> np.ndarray:
        out = np.empty((len(Q), size))
        if len(Q):
            self._fn[kind](self._ptr(Q), self._ptr(p), self._ptr(out), len(Q))
        return out

    def _set_cameras(self, cameras) -> None:
        """Pack cameras once and keep their pointer while the same array object is passed again."""
        cams = packed_cameras(cameras)
        self._cams = (cameras if cams is cameras else None, self._ptr(cams), len(cams), cams)

    def _cam_ptr(self, cameras):
        if cameras is not self._cams[0]:
            self._set_cameras(cameras)
        return self._cams[3], self._cams[1]

    def measure(self, q, cameras, pairs=None, p=None):
        cams = self._cams
        if cameras is not cams[0]:
            self._set_cameras(cameras)
            cams = self._cams
        _, cptr, ncam, _ = cams
        if not (type(q) is np.ndarray and q.dtype is _F64 and q.shape == self._qshape):
            q = _state(q, self.n)
        pp = self._pd if p is None else self._ptr(self._params(p))
        if pairs is None:  # the lean path: every camera x every marker
            buf = self._buf
            y, H = np.empty(self._ysize * ncam), np.empty((self._ysize * ncam, self.n))
            try:
                qp = buf("double[]", q)
            except (ValueError, BufferError, TypeError):  # not contiguous: copy once
                qp = buf("double[]", _state(q, self.n).copy())
            self._measure_all(qp, pp, cptr, ncam, buf("double[]", y), buf("double[]", H))
            return y, H
        pairs = pair_array(ncam, self.m, pairs)
        y, H = np.empty(2 * len(pairs)), np.empty((2 * len(pairs), self.n))
        if len(pairs):
            self.lib.gam_measure(self._buf("double[]", q), pp, cptr, self._ptr(pairs, "int[]"), len(pairs),
                                 self._buf("double[]", y), self._buf("double[]", H))
        return y, H

    def measure_batch(self, Q, cameras, pairs=None, p=None) -> np.ndarray:
        cams, cptr = self._cam_ptr(cameras)
        Q = _states(Q, self.n)
        pairs = pair_array(len(cams), self.m, pairs)
        Y = np.empty((len(Q), 2 * len(pairs)))
        if len(Q) and len(pairs):
            self.lib.gam_measure_batch(self._ptr(Q), self._ptr(self._params(p)), cptr,
                                       self._ptr(pairs, "int[]"), len(pairs), self._ptr(Y), len(Q))
        return Y

    def measure_jacobian_batch(self, Q, cameras, pairs=None, p=None):
        """Y (P, 2K) pixels and H (P, 2K, N_STATE) for states Q (P, N_STATE)."""
        cams, cptr = self._cam_ptr(cameras)
        Q = _states(Q, self.n)
        pairs = pair_array(len(cams), self.m, pairs)
        Y, H = np.empty((len(Q), 2 * len(pairs))), np.empty((len(Q), 2 * len(pairs), self.n))
        if len(Q) and len(pairs):
            self.lib.gam_measure_jacobian_batch(self._ptr(Q), self._ptr(self._params(p)), cptr,
                                                self._ptr(pairs, "int[]"), len(pairs), self._ptr(Y),
                                                self._ptr(H), len(Q))
        return Y, H
