"""Atomic output, run folders, and the CSV / JSON files of a run (documented in docs/formats.md).

Every writer goes through :func:`atomic_write`; a whole run folder through :func:`output_dir`.
Readers report problems as one-line :class:`InputError` naming the file, line, row and column.
"""

from __future__ import annotations

import csv
import ctypes
import json
import math
import os
import shutil
import tempfile
from contextlib import contextmanager, suppress
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gamodel.errors import InputError

DETECTION_COLUMNS = ("frame", "camera", "u", "v")
MARKER_COLUMNS = ("frame", "marker", "x", "y", "z")
ASSOC_COLUMNS = ("frame", "camera", "det_index", "marker")


# ----------------------------------------------------------------------------- atomic output

def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


@contextmanager
def atomic_write(path, mode: str = "w", encoding: str = "utf-8", newline: str | None = None):
    """Open a temporary file beside ``path`` for writing; on success fsync it and rename it onto
    ``path`` (atomic on POSIX), on any exception (KeyboardInterrupt included) remove it."""
    if mode not in ("w", "wt", "wb"):
        raise ValueError(f"atomic_write mode must be 'w' or 'wb' (got {mode!r})")
    path = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as err:
        raise InputError(f"cannot write here ({err.strerror or err})", file=str(path)) from None
    try:
        binary = "b" in mode
        with os.fdopen(fd, mode, encoding=None if binary else encoding,
                       newline=None if binary else newline) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        with suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextmanager
def atomic_path(path, suffix: str = ""):
    """Yield a temporary path beside ``path`` for libraries that write by file name (ezc3d);
    on success it is fsynced and renamed onto ``path``, on any exception removed."""
    path = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix or path.suffix, dir=path.parent)
    except OSError as err:
        raise InputError(f"cannot write here ({err.strerror or err})", file=str(path)) from None
    os.close(fd)
    try:
        yield Path(tmp)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        with suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths with Linux renameat2(RENAME_EXCHANGE); False if unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    return fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


def _install(tmp: Path, target: Path, overwrite: bool) -> None:
    """Move the finished folder ``tmp`` onto ``target``, replacing an old one only if allowed."""
    if not target.exists() or (target.is_dir() and not any(target.iterdir())):
        os.replace(tmp, target)  # replaces an empty folder; fails if one appeared meanwhile
        return
    if not overwrite:
        raise InputError(f"output folder {target} exists; use --overwrite")
    if _exchange(tmp, target):
        shutil.rmtree(tmp)  # tmp now holds the old run
        return
    old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
    os.replace(target, old / "run")
    os.replace(tmp, target)
    shutil.rmtree(old)


@contextmanager
def output_dir(path, overwrite: bool = False):
    """Build a run folder as a hidden temporary sibling of ``path`` and yield it (a Path).

    On success the folder is renamed into place (an existing run is replaced only with
    ``overwrite`` and only now); on any exception, KeyboardInterrupt included, the temporary
    folder is removed and ``path`` is left as it was.
    """
    target = Path(path)
    if target.exists() and not target.is_dir():
        raise InputError("output path exists and is not a folder", file=str(target))
    if target.is_dir() and any(target.iterdir()) and not overwrite:
        raise InputError(f"output folder {target} exists; use --overwrite")
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.tmp-", dir=target.parent))
    except OSError as err:
        raise InputError(f"cannot create output folder ({err.strerror or err})", file=str(target)) from None
    try:
        os.chmod(tmp, 0o777 & ~_umask())
        yield tmp
        _install(tmp, target, overwrite)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


# ----------------------------------------------------------------------------- CSV helpers

@dataclass
class _Table:
    path: str
    columns: dict  # column name -> list of str
    lines: object  # file line of each data row (list or range)
    n: int

    def where(self, i: int, column: str) -> dict:
        return {"file": self.path, "line": self.lines[i], "key": f"row {i + 1} column '{column}'"}


def _read_csv(path, required: tuple[str, ...]) -> _Table:
    """Read a CSV with a header naming at least ``required``; blank lines are skipped."""
    path = str(path)
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            reader = csv.reader(fh)
            header = next(reader, None)
            if header is None:
                raise InputError(f"is empty; expected the header '{','.join(required)}'", file=path, line=1)
            header = [h.strip() for h in header]
            _check_header(path, header, required)
            rows, lines = _rows(path, reader, len(header))
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise InputError(f"cannot read CSV ({type(err).__name__}: {err})", file=path) from None
    cols = list(zip(*rows)) if rows else [()] * len(header)
    return _Table(path, {h: list(c) for h, c in zip(header, cols)}, lines, len(rows))


def _check_header(path: str, header: list, required: tuple[str, ...]) -> None:
    if len(set(header)) != len(header):
        raise InputError(f"header has a repeated column (got {','.join(header)})", file=path, line=1)
    for name in required:
        if name not in header:
            raise InputError(f"header is missing the column '{name}' (expected {','.join(required)}; "
                             f"got {','.join(header)[:80]})", file=path, line=1)


def _rows(path: str, reader, width: int):
    """Data rows (blank lines dropped) and their file lines (one record per line assumed)."""
    rows = list(reader)
    lines = range(2, len(rows) + 2)
    if not all(rows) or any(len(r) == 1 and not r[0].strip() for r in rows):
        keep = [i for i, r in enumerate(rows) if r and (len(r) > 1 or r[0].strip())]
        rows, lines = [rows[i] for i in keep], [i + 2 for i in keep]
    if any(len(r) != width for r in rows):
        i = next(i for i, r in enumerate(rows) if len(r) != width)
        raise InputError(f"row {i + 1} has {len(rows[i])} fields (expected {width})",
                         file=path, line=lines[i])
    return rows, lines


def _ints(t: _Table, column: str) -> np.ndarray:
    """Column as int64 (R,); each value must be an integer >= 0."""
    col = t.columns[column]
    try:
        arr = np.fromiter(map(int, col), np.int64, len(col))
        bad = np.flatnonzero(arr < 0)
    except (ValueError, OverflowError):
        bad = [next(i for i, c in enumerate(col) if not _is_int(c))]
    if len(bad):
        i = int(bad[0])
        raise InputError(f"must be an integer >= 0 (got {col[i]!r})", **t.where(i, column))
    return arr


def _is_int(text: str) -> bool:
    try:
        return 0 <= int(text) < 2**62
    except (ValueError, OverflowError):
        return False


def _floats(t: _Table, column: str, allow_nan: bool = False) -> np.ndarray:
    """Column as float64 (R,); finite, or NaN (written 'nan' or empty) when ``allow_nan``."""
    col = t.columns[column]
    if allow_nan:
        col = [c if c.strip() else "nan" for c in col]
    try:
        arr = np.fromiter(map(float, col), float, len(col))
    except ValueError:
        arr = np.array([_to_float(c) for c in col]).reshape(len(col))
    bad = np.isinf(arr) if allow_nan else ~np.isfinite(arr)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        want = "a finite number or nan" if allow_nan else "a finite number"
        raise InputError(f"must be {want} (got {t.columns[column][i]!r})", **t.where(i, column))
    return arr


def _to_float(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.inf  # reported by the caller with its row


def _names(t: _Table, column: str, allowed=None) -> list:
    """Column of non-empty names (stripped); each must be in ``allowed`` when given."""
    col = [c.strip() for c in t.columns[column]]
    ok = set(allowed) if allowed is not None else None
    for i, name in enumerate(col):
        if not name or (ok is not None and name not in ok):
            want = f"one of {', '.join(list(allowed)[:8])}" if ok is not None else "a non-empty name"
            raise InputError(f"must be {want} (got {name!r})", **t.where(i, column))
    return col


def _fmt(x: float) -> str:
    return repr(float(x))


def _write_lines(path, header, lines) -> None:
    with atomic_write(path, newline="") as fh:
        fh.write(",".join(header) + "\n")
        fh.writelines(lines)


def _csv_name(name: str) -> str:
    if any(ch in name for ch in ',"\n\r') or name != name.strip():
        raise InputError(f"names written to CSV must not contain commas, quotes, newlines or "
                         f"surrounding spaces (got {name!r})")
    return name


# ----------------------------------------------------------------------------- detections.csv

@dataclass(frozen=True, eq=False)
class Detections:
    """Unlabelled 2D detections of a run.

    cameras: camera names (index = camera index); frame (R,) int64 and camera (R,) int64 per
    row, sorted by (frame, camera) keeping the original order within a frame and camera;
    uv (R, 2) pixels; n_frames: frames run 0 .. n_frames - 1 (frames without rows have no
    detections).
    """

    cameras: tuple
    frame: np.ndarray
    camera: np.ndarray
    uv: np.ndarray
    n_frames: int

    @classmethod
    def from_arrays(cls, frame, camera, uv, cameras, n_frames: int | None = None) -> "Detections":
        """frame (R,) ints >= 0, camera (R,) indices or names, uv (R, 2) pixels, in any order."""
        cameras = tuple(str(c) for c in cameras)
        frame = np.asarray(frame, dtype=np.int64).reshape(-1)
        camera = np.asarray(camera).reshape(-1)
        if camera.dtype.kind in "USO":
            lookup = {c: i for i, c in enumerate(cameras)}
            unknown = set(map(str, camera)) - set(lookup)
            if unknown:
                raise ValueError(f"cameras {sorted(unknown)[:5]} are not in {cameras}")
            camera = np.array([lookup[str(c)] for c in camera], dtype=np.int64)
        uv = np.asarray(uv, dtype=float).reshape(-1, 2)
        order = np.lexsort((camera, frame))  # stable
        last = int(frame.max()) + 1 if frame.size else 0
        n = last if n_frames is None else int(n_frames)
        if n < last or (frame.size and frame.min() < 0):
            raise ValueError(f"frames must be in 0..{n - 1} (got {frame.min()}..{last - 1})")
        arrays = [np.ascontiguousarray(a[order]) for a in (frame, camera.astype(np.int64), uv)]
        for a in arrays:
            a.flags.writeable = False
        return cls(cameras, arrays[0], arrays[1], arrays[2], n)

    @property
    def frames(self) -> np.ndarray:
        """Sorted unique frames that have at least one detection, (F,) int64."""
        return np.unique(self.frame)

    @property
    def _key(self) -> np.ndarray:
        return self.frame * max(len(self.cameras), 1) + self.camera

    def _span(self, frame: int, cam_index: int) -> tuple[int, int]:
        key = self.__dict__.get("_keys")
        if key is None:
            key = self._key
            object.__setattr__(self, "_keys", key)
        k = int(frame) * max(len(self.cameras), 1) + int(cam_index)
        return int(np.searchsorted(key, k, "left")), int(np.searchsorted(key, k, "right"))

    def get(self, frame: int, cam_index: int) -> np.ndarray:
        """(Q, 2) pixels of one frame and camera, row order = det_index (read-only view)."""
        lo, hi = self._span(frame, cam_index)
        return self.uv[lo:hi]

    def per_camera(self, frame: int) -> list:
        """[get(frame, m) for every camera m]."""
        return [self.get(frame, m) for m in range(len(self.cameras))]

    def __len__(self) -> int:
        return len(self.frame)


def read_detections(path, cameras=None, n_frames: int | None = None) -> Detections:
    """detections.csv -> Detections. ``cameras`` (names, e.g. from the calibration) fixes the
    camera indices and rejects other names; without it the names found are sorted naturally."""
    t = _read_csv(path, DETECTION_COLUMNS)
    frame = _ints(t, "frame")
    names = _names(t, "camera", cameras)
    uv = np.stack([_floats(t, "u"), _floats(t, "v")], axis=1)
    if cameras is None:
        from gamodel.camera import natural_key

        cameras = sorted(set(names), key=natural_key)
    if n_frames is not None and frame.size and frame.max() >= n_frames:
        i = int(np.argmax(frame))
        raise InputError(f"must be < {n_frames} frames (got {frame[i]})", **t.where(i, "frame"))
    return Detections.from_arrays(frame, np.array(names, dtype=object), uv, cameras, n_frames)


def write_detections(path, det: Detections) -> None:
    """Write detections.csv sorted by frame, then camera index, then det_index (exact floats)."""
    names = [_csv_name(c) for c in det.cameras]
    lines = [f"{f},{names[c]},{u!r},{v!r}\n"
             for f, c, (u, v) in zip(det.frame.tolist(), det.camera.tolist(), det.uv.tolist())]
    _write_lines(path, DETECTION_COLUMNS, lines)


# ----------------------------------------------------------------------------- truth.csv, markers.csv

@dataclass(frozen=True, eq=False)
class MarkerTable:
    """3D marker positions: frames (T,) int64, names (N,), xyz (T, N, 3) metres, NaN = missing."""

    frames: np.ndarray
    names: tuple
    xyz: np.ndarray


def write_markers(path, frames, names, xyz) -> None:
    """Write truth.csv / markers.csv: one row per frame and marker, frame-major; NaN as 'nan'."""
    xyz = np.asarray(xyz, dtype=float).reshape(len(frames), len(names), 3)
    names = [_csv_name(str(n)) for n in names]
    lines = [f"{f},{n},{x!r},{y!r},{z!r}\n" for f, row in zip(np.asarray(frames).tolist(), xyz.tolist())
             for n, (x, y, z) in zip(names, row)]
    _write_lines(path, MARKER_COLUMNS, lines)


def read_markers(path, markers=None) -> MarkerTable:
    """truth.csv / markers.csv -> MarkerTable. ``markers`` fixes the order and rejects others;
    otherwise the order of first appearance. Frames or markers without a row are NaN."""
    t = _read_csv(path, MARKER_COLUMNS)
    frame = _ints(t, "frame")
    names = _names(t, "marker", markers)
    xyz = np.stack([_floats(t, c, allow_nan=True) for c in "xyz"], axis=1)
    order = tuple(markers) if markers is not None else tuple(dict.fromkeys(names))
    lookup = {n: i for i, n in enumerate(order)}
    mi = np.array([lookup[n] for n in names], dtype=np.int64)
    frames, fi = np.unique(frame, return_inverse=True)
    flat = fi * max(len(order), 1) + mi
    uniq, first = np.unique(flat, return_index=True)
    if len(uniq) != len(flat):
        dup = np.setdiff1d(np.arange(len(flat)), first)[0]
        raise InputError(f"repeats frame {frame[dup]} marker {names[dup]!r}", **t.where(int(dup), "marker"))
    out = np.full((len(frames), len(order), 3), np.nan)
    out[fi, mi] = xyz
    return MarkerTable(frames, order, out)


# ----------------------------------------------------------------------------- truth_state.csv, state.csv

@dataclass(frozen=True, eq=False)
class StateTable:
    """frames (T,) int64, names (S,), values (T, S), std (T, S) or None."""

    frames: np.ndarray
    names: tuple
    values: np.ndarray
    std: np.ndarray | None = None


def write_states(path, frames, names, values, std=None) -> None:
    """truth_state.csv (frame, every state) or, with ``std``, state.csv (frame, every state,
    then every ``<name>_std``). Radians and metres as in the state vector."""
    names = [_csv_name(str(n)) for n in names]
    values = np.asarray(values, dtype=float).reshape(len(frames), len(names))
    header = ["frame", *names]
    if std is not None:
        header += [f"{n}_std" for n in names]
        values = np.hstack([values, np.asarray(std, dtype=float).reshape(values.shape)])
    lines = [f"{f}," + ",".join(map(repr, row)) + "\n"
             for f, row in zip(np.asarray(frames).tolist(), values.tolist())]
    _write_lines(path, header, lines)


def read_states(path, names=None) -> StateTable:
    """truth_state.csv / state.csv -> StateTable (NaN allowed). ``names`` = required states."""
    t = _read_csv(path, ("frame", *(names or ())))
    cols = [c for c in t.columns if c != "frame"]
    if names is None:
        names = [c for c in cols if not (c.endswith("_std") and c[:-4] in t.columns)]
    frame = _ints(t, "frame")
    values = np.array([_floats(t, n, allow_nan=True) for n in names]).T.reshape(t.n, len(names))
    std = None
    if all(f"{n}_std" in t.columns for n in names) and names:
        std = np.array([_floats(t, f"{n}_std", allow_nan=True) for n in names]).T.reshape(values.shape)
    order = np.argsort(frame, kind="stable")
    return StateTable(frame[order], tuple(names), values[order], None if std is None else std[order])


# ----------------------------------------------------------------------------- truth_assoc.csv, associations.csv

@dataclass(frozen=True, eq=False)
class Associations:
    """Per detection: frame (K,), camera (K,) names, det_index (K,), marker (K,) names;
    marker '' = false alarm / clutter."""

    frame: np.ndarray
    camera: tuple
    det_index: np.ndarray
    marker: tuple

    def marker_index(self, markers) -> np.ndarray:
        """(K,) int64 index into ``markers``, -1 for ''."""
        lookup = {m: i for i, m in enumerate(markers)}
        return np.array([lookup.get(m, -1) for m in self.marker], dtype=np.int64)


def write_associations(path, frame, camera, det_index, marker) -> None:
    """truth_assoc.csv / associations.csv, rows in the order given."""
    rows = zip(np.asarray(frame).tolist(), camera, np.asarray(det_index).tolist(), marker)
    lines = [f"{f},{_csv_name(str(c))},{d},{_csv_name(str(m)) if m else ''}\n" for f, c, d, m in rows]
    _write_lines(path, ASSOC_COLUMNS, lines)


def read_associations(path, cameras=None, markers=None) -> Associations:
    """truth_assoc.csv / associations.csv -> Associations (validated against names if given)."""
    t = _read_csv(path, ASSOC_COLUMNS)
    frame, det = _ints(t, "frame"), _ints(t, "det_index")
    cams = _names(t, "camera", cameras)
    marker = [m.strip() for m in t.columns["marker"]]
    if markers is not None:
        ok = set(markers)
        for i, m in enumerate(marker):
            if m and m not in ok:
                raise InputError(f"must be empty or a model marker (got {m!r})", **t.where(i, "marker"))
    return Associations(frame, tuple(cams), det, tuple(marker))


# ----------------------------------------------------------------------------- JSON

def _jsonable(obj, digits: int | None):
    if isinstance(obj, dict):
        return {str(k): _jsonable(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [_jsonable(v, digits) for v in (obj.tolist() if isinstance(obj, np.ndarray) else obj)]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        x = float(obj)
        if not math.isfinite(x):
            return None
        return float(f"{x:.{digits}g}") if digits else x
    if isinstance(obj, Path):
        return str(obj)
    if obj is None or isinstance(obj, str):
        return obj
    raise TypeError(f"cannot write {type(obj).__name__} to JSON")


def json_text(obj, digits: int | None = None) -> str:
    """Deterministic JSON: sorted keys, 2-space indent, ASCII, shortest round-trip floats
    (or ``digits`` significant digits), NaN/inf as null, numpy scalars and arrays as numbers."""
    return json.dumps(_jsonable(obj, digits), sort_keys=True, indent=2, ensure_ascii=True,
                      allow_nan=False) + "\n"


def write_json(path, obj, digits: int | None = None) -> None:
    """Write case.json / report.json / metrics.json atomically (see :func:`json_text`)."""
    text = json_text(obj, digits)
    with atomic_write(path) as fh:
        fh.write(text)


def read_json(path) -> dict:
    """Read a JSON object; syntax errors name the line."""
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except json.JSONDecodeError as err:
        raise InputError(f"is not valid JSON ({err.msg})", file=str(path), line=err.lineno) from None
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"cannot read JSON ({type(err).__name__}: {err})", file=str(path)) from None
    if not isinstance(data, dict):
        raise InputError(f"must hold a JSON object (got {type(data).__name__})", file=str(path), line=1)
    return data
