"""Generate-time C builds.

The cffi build itself (API mode, cached in ``$GAMODEL_CACHE``/``~/.cache/gamodel`` by the hash of
the C source, flags and Python version; ``-O2``, or ``-O1`` for very large sources; a one-line
warning and the Python backend when no compiler works) lives in :mod:`gamodel.runtime.cbackend`, because
generated modules compile their C lazily at run time and the runtime must not import ``codegen``.
This module adds what generation and the benchmark need on top of it.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from gamodel.runtime.cbackend import CompileUnavailable, build_c

__all__ = ["CompileUnavailable", "build_c", "prebuild", "compile_seconds"]


def prebuild(c_path) -> float:
    """Compile a generated ``.c`` into the cache now (so first use is instant); returns seconds (0 if cached)."""
    start = time.perf_counter()
    build_c(Path(c_path).read_text(encoding="utf-8"))
    return time.perf_counter() - start


def compile_seconds(source: str) -> float:
    """Wall time of a fresh compile of C ``source`` (in a throw-away folder, bypassing the cache)."""
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        build_c(source, tmp)
        return time.perf_counter() - start
