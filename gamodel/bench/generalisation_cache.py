"""Resumable takes for the generalisation benchmark: each take's rows are kept on disk under a key
made of the take's arguments and a fingerprint of every source file that can change its figures
(the simulator, renderer, models, generated code, tracker, fitting, vision and the benchmark's own
modules), so an interrupted run goes on where it stopped and a change to any of that code starts
afresh. A take that hours of a loaded two-core machine may cost must not be lost to a restart.

The folder is ``$GAMODEL_BENCH_CACHE``, else ``<gamodel cache>/bench/generalisation``; files are
pickles written atomically (this project's own rows: numpy arrays and plain values).
"""

from __future__ import annotations

import hashlib
import os
import pickle
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# what decides a take's figures; the CLI, batch, io writers and evaluation do not
SOURCES = ("gamodel/data", "gamodel/kinematics", "gamodel/vision", "gamodel/runtime",
           "gamodel/fitting", "gamodel/track", "gamodel/models", "generated",
           "gamodel/commands/track.py", "gamodel/bench/generalisation.py",
           "gamodel/bench/generalisation_real.py", "gamodel/bench/generalisation_metrics.py",
           "gamodel/bench/realdata_metrics.py", "gamodel/bench/realdata_trials.py")
_FINGERPRINT: list = []


def fingerprint() -> str:
    """sha256 (hex, 16 digits) over the SOURCES files' paths and bytes, computed once."""
    if not _FINGERPRINT:
        h = hashlib.sha256()
        for src in SOURCES:
            path = ROOT / src
            files = sorted(path.rglob("*")) if path.is_dir() else [path]
            for f in files:
                if f.is_file() and f.suffix in (".py", ".yaml", ".c", ".h"):
                    h.update(f.relative_to(ROOT).as_posix().encode() + b"\0" + f.read_bytes())
        _FINGERPRINT.append(h.hexdigest()[:16])
    return _FINGERPRINT[0]


def folder() -> Path:
    """The cache folder of this code's takes (created on demand)."""
    from gamodel.runtime.cache import cache_dir
    base = os.environ.get("GAMODEL_BENCH_CACHE")
    root = Path(base) if base else cache_dir() / "bench" / "generalisation"
    out = root / fingerprint()
    out.mkdir(parents=True, exist_ok=True)
    return out


def _path(store: Path, name: str, args: tuple) -> Path:
    key = hashlib.sha256(repr((name, args)).encode()).hexdigest()[:20]
    return Path(store) / f"{name}-{key}.pkl"


def is_kept(store, function, *args) -> bool:
    """Whether ``store`` holds the result of ``function(*args)``."""
    return _path(store, function.__name__, args).is_file()


def cached(store, function, *args):
    """``function(*args)``, or its kept result in ``store`` (:func:`folder`, made once by the
    process that starts the run, so every worker uses the same code's folder); store None:
    just the call."""
    if store is None:
        return function(*args)
    path = _path(store, function.__name__, args)
    if path.is_file():
        with open(path, "rb") as fh:
            return pickle.load(fh)
    out = function(*args)
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    with open(tmp, "wb") as fh:
        pickle.dump(out, fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(tmp, path)
    return out
