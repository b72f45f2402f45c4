"""The compiled (cffi, API mode) backend of generated modules: build, cache, call.

A generated module's C source is compiled once per (source, cdef, flags, Python) into
``gamodel.runtime.cache.cache_dir()``; without a working compiler the module falls back to its Python
backend with a one-line warning. Nothing here builds a shell command: cffi gets argument lists.
"""

from __future__ import annotations

import hashlib
import os
import sys
import warnings
from pathlib import Path

import numpy as np

from gamodel.runtime.backend import (_F64, Backend, PythonBackend, _state, _states, packed_cameras,
                                     pair_array)
from gamodel.io import progress
from gamodel.runtime.cache import cache_dir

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


def build_c(source: str, folder: Path | None = None, label: str = "", cdef: str = C_CDEF):
    """Compile C ``source`` with cffi (API mode) into ``folder`` (default: the cache), keyed by its hash.

    Returns the extension module (``.ffi``, ``.lib``). Raises CompileUnavailable without a compiler.
    ``cdef``: the declarations cffi exposes (default: a generated module's functions).
    ``label`` (e.g. the model's name) names the compilation in its progress bar.
    """
    import importlib.machinery
    flags = C_FLAGS_LARGE if len(source) > LARGE_SOURCE else C_FLAGS
    key = hashlib.sha256("\0".join((source, cdef, *flags, sys.version)).encode()).hexdigest()[:20]
    name = f"_gamodel_c_{key}"
    folder = Path(folder) if folder else cache_dir() / "c"
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / (name + importlib.machinery.EXTENSION_SUFFIXES[0])
    if not target.is_file():
        seconds = 1.5 + len(source) / 45_000  # gcc on this code: ~3 s for 60 kB, ~6 s for 200 kB
        with progress.step(f"compiling {label or name} (about {seconds:.0f} s, once)", seconds):
            _compile(name, source, folder, target, flags, cdef)
    if name not in sys.modules:  # the same source (e.g. a cached copy of a model) loads once
        spec = importlib.util.spec_from_file_location(name, target)
        sys.modules[name] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules[name])
    return sys.modules[name]


def _compile(name: str, source: str, folder: Path, target: Path, flags, cdef: str) -> None:
    import tempfile
    try:
        import cffi
    except ImportError as err:
        raise CompileUnavailable(f"cffi is not installed ({err})") from None
    ffi = cffi.FFI()
    ffi.cdef(cdef)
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
        module = build_c(Path(c_path).read_text(encoding="utf-8"), label=Path(c_path).stem)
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
