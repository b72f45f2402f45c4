"""The CSV files of a run: detections, 3D markers, states and associations (docs/formats.md)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.errors import InputError
from gamodel.io.csvbase import _csv_name, _floats, _ints, _names, _read_csv, _write_lines, natural_key

DETECTION_COLUMNS = ("frame", "camera", "u", "v")
MARKER_COLUMNS = ("frame", "marker", "x", "y", "z")
ASSOC_COLUMNS = ("frame", "camera", "det_index", "marker")
HEALTH_COLUMN = "health"  # markers.csv / state.csv: the frame's flag, tracked / uncertain / lost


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
        cameras = sorted(set(names), key=natural_key)
    if n_frames is not None and frame.size and frame.max() >= n_frames:
        i = int(np.argmax(frame))
        raise InputError(f"must be < {n_frames} frames (got {frame[i]})", **t.where(i, "frame"))
    lookup = {c: i for i, c in enumerate(cameras)}
    index = np.fromiter(map(lookup.__getitem__, names), np.int64, len(names))
    return Detections.from_arrays(frame, index, uv, cameras, n_frames)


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


def write_markers(path, frames, names, xyz, health=None) -> None:
    """Write truth.csv / markers.csv: one row per frame and marker, frame-major; NaN as 'nan'.
    ``health`` (T,) words (tracked / uncertain / lost): a last column ``health``, each frame's
    flag on every row of that frame (the readers ignore it)."""
    xyz = np.asarray(xyz, dtype=float).reshape(len(frames), len(names), 3)
    names = [_csv_name(str(n)) for n in names]
    tail = [""] * len(frames) if health is None else [f",{_csv_name(str(h))}" for h in health]
    lines = [f"{f},{n},{x!r},{y!r},{z!r}{t}\n"
             for f, row, t in zip(np.asarray(frames).tolist(), xyz.tolist(), tail)
             for n, (x, y, z) in zip(names, row)]
    header = MARKER_COLUMNS if health is None else (*MARKER_COLUMNS, HEALTH_COLUMN)
    _write_lines(path, header, lines)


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


def write_states(path, frames, names, values, std=None, health=None) -> None:
    """truth_state.csv (frame, every state) or, with ``std``, state.csv (frame, every state,
    then every ``<name>_std``). Radians and metres as in the state vector. ``health`` (T,) words:
    a last column ``health`` (write_markers; read_states skips it)."""
    names = [_csv_name(str(n)) for n in names]
    values = np.asarray(values, dtype=float).reshape(len(frames), len(names))
    header = ["frame", *names]
    if std is not None:
        header += [f"{n}_std" for n in names]
        values = np.hstack([values, np.asarray(std, dtype=float).reshape(values.shape)])
    tail = [""] * len(frames) if health is None else [f",{_csv_name(str(h))}" for h in health]
    lines = [f"{f}," + ",".join(map(repr, row)) + t + "\n"
             for f, row, t in zip(np.asarray(frames).tolist(), values.tolist(), tail)]
    _write_lines(path, header if health is None else [*header, HEALTH_COLUMN], lines)


def read_states(path, names=None) -> StateTable:
    """truth_state.csv / state.csv -> StateTable (NaN allowed). ``names`` = required states."""
    t = _read_csv(path, ("frame", *(names or ())))
    cols = [c for c in t.columns if c not in ("frame", HEALTH_COLUMN)]  # health: words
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
