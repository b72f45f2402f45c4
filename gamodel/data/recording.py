"""Real marker recordings: C3D (via ezc3d) and OpenSim TRC in and out (docs/formats.md).

A :class:`Recording` always holds metres. By default a reader keeps the file's own world frame
(biomechanics C3D is usually Z-up, OpenSim TRC Y-up) and only converts units; ``up='z'|'y'``
or :func:`convert_up` rotates it explicitly. Every writer states the up axis (C3D:
POINT:X_SCREEN / Y_SCREEN; TRC: an ``up=`` token on the first line).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from gamodel.errors import InputError
from gamodel.io import atomic_path, atomic_write

UNIT_SCALE = {"mm": 1e-3, "millimeters": 1e-3, "millimetres": 1e-3, "cm": 1e-2, "m": 1.0,
              "meters": 1.0, "metres": 1.0}
# z-up (x forward, y left, z up) -> y-up (x forward, y up, z right): x' = x, y' = z, z' = -y
Z_TO_Y = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
RATE_RANGE = (1e-3, 1e6)  # Hz: outside it a frame rate is a corrupt number (inf, 1e-30), not a take
MAX_COORD = 1e5  # metres: a coordinate beyond 100 km is a corrupt number, not a marker
TRC_KEYS = ("DataRate", "CameraRate", "NumFrames", "NumMarkers", "Units", "OrigDataRate",
            "OrigDataStartFrame", "OrigNumFrames")


@dataclass(frozen=True, eq=False)
class Recording:
    """labels (N,); points (T, N, 3) metres, NaN = gap (a NaN coordinate blanks the point); fps Hz; units of the source file;
    first_frame: 0-based index of the first frame in the original take; up: 'z' or 'y'."""

    labels: tuple
    points: np.ndarray
    fps: float
    units: str = "m"
    first_frame: int = 0
    up: str = "z"
    source: str = ""

    def __post_init__(self):
        pts = np.array(self.points, dtype=float)
        object.__setattr__(self, "labels", tuple(str(x) for x in self.labels))
        if pts.ndim != 3 or pts.shape[2] != 3 or pts.shape[1] != len(self.labels):
            raise ValueError(f"points must be (T, {len(self.labels)}, 3) (got {pts.shape})")
        pts[np.isnan(pts).any(axis=-1)] = np.nan  # a gap is a whole point
        if not self.fps > 0 or self.up not in ("z", "y"):
            raise ValueError(f"fps must be > 0 and up 'z' or 'y' (got {self.fps}, {self.up!r})")
        object.__setattr__(self, "points", pts)

    @property
    def n_frames(self) -> int:
        return self.points.shape[0]

    @property
    def times(self) -> np.ndarray:
        """(T,) seconds from the first frame."""
        return np.arange(self.n_frames) / self.fps

    def index(self, label: str) -> int:
        """Index of ``label``: an exact match, else a unique match of the part after 'subject:'."""
        if label in self.labels:
            return self.labels.index(label)
        hits = [i for i, name in enumerate(self.labels) if name.rsplit(":", 1)[-1] == label]
        if len(hits) != 1:
            raise KeyError(label)
        return hits[0]

    def select(self, labels) -> "Recording":
        """Recording with only ``labels`` (in that order); InputError naming the missing ones."""
        found, missing = [], []
        for label in labels:
            try:
                found.append(self.index(label))
            except KeyError:
                missing.append(label)
        if missing:
            have = ", ".join(self.labels[:12]) + (" ..." if len(self.labels) > 12 else "")
            raise InputError(f"markers {', '.join(missing)} are not in the recording (have {have})",
                             file=self.source or None, key="labels")
        return replace(self, labels=tuple(labels), points=self.points[:, found])

    def frames(self, start: int = 0, stop: int | None = None) -> "Recording":
        """Frames start..stop-1 (indices into this recording)."""
        stop = self.n_frames if stop is None else stop
        if not 0 <= start < stop <= self.n_frames:
            raise InputError(f"frame range must lie in 0..{self.n_frames} (got {start}:{stop})",
                             file=self.source or None, key="frames")
        return replace(self, points=self.points[start:stop], first_frame=self.first_frame + start)


def convert_up(rec: Recording, up: str) -> Recording:
    """Rotate a recording to the ``up`` axis ('z' or 'y'), keeping x (forward) fixed."""
    if up not in ("z", "y"):
        raise InputError(f"up axis must be 'z' or 'y' (got {up!r})", key="--up")
    if up == rec.up:
        return rec
    M = Z_TO_Y if up == "y" else Z_TO_Y.T
    return replace(rec, points=rec.points @ M.T, up=up)


def _scale(units: str, path, line=None, key="units") -> float:
    try:
        return UNIT_SCALE[units.strip().lower()]
    except (KeyError, AttributeError):
        raise InputError(f"unknown units (expected mm, cm or m; got {units!r})", file=str(path),
                         line=line, key=key) from None


# ----------------------------------------------------------------------------- C3D

def _c3d_labels(names, n: int) -> list:
    labels = [str(s).strip() for s in names]
    labels = labels[:n] + [f"point_{i + 1}" for i in range(len(labels), n)]
    return [name or f"point_{i + 1}" for i, name in enumerate(labels)]


def _c3d_rate(raw: dict, path: Path) -> float:
    """POINT:RATE, else the header's rate; finite and plausible (a corrupt value is not a rate)."""
    rate = raw["rate"]
    fps, key = (float(rate[0]), "POINT:RATE") if rate.size and rate[0] > 0 else (float(raw["frame_rate"]), "header frame rate")
    check_rate(fps, path, key)
    return fps


def check_rate(fps: float, path, key: str, line: int | None = None) -> None:
    """InputError unless ``fps`` is a frame rate in RATE_RANGE Hz (inf, 1e-30 or NaN are not)."""
    lo, hi = RATE_RANGE
    if not lo <= fps <= hi:
        raise InputError(f"must be a frame rate in {lo:g}..{hi:g} Hz (got {fps:g})", file=str(path),
                         line=line, key=key)


def check_coordinates(points: np.ndarray, labels, path, scale: float) -> None:
    """InputError naming the first frame and marker whose coordinate is beyond MAX_COORD metres
    (a corrupt number, not a position: it would blow up every fit and projection)."""
    bad = np.abs(np.nan_to_num(points, nan=0.0)) > MAX_COORD
    if bad.any():
        t, j, k = (int(x) for x in np.argwhere(bad)[0])
        raise InputError(f"must be within {MAX_COORD:g} m (got {points[t, j, k] / scale:g} in the file's "
                         f"units at frame {t}); is the file corrupt?", file=str(path),
                         key=f"{labels[j]}.{'XYZ'[k]}")


def read_c3d(path, up: str | None = None) -> Recording:
    """C3D -> Recording in metres. Points with a negative residual or all-zero coordinates are
    gaps (NaN). POINT:UNITS mm/cm/m (mm when absent). Up axis from POINT:Y_SCREEN ('+Y' -> 'y',
    otherwise 'z'), or rotated to ``up``. The file is checked first (:mod:`.c3dcheck`) and read
    by ezc3d in a child process (:mod:`.c3dread`): a corrupt file is one InputError, never a
    crash of this process."""
    from gamodel.data import c3dcheck, c3dread

    path = Path(path)
    c3dcheck.check_c3d(path)
    raw = c3dread.read_raw(path)
    units = str(raw["units"][0]) if raw["units"].size else "mm"
    scale = _scale(units, path, key="POINT:UNITS")
    xyz = raw["points"][:3].transpose(2, 1, 0)  # (T, N, 3)
    gap = (raw["residuals"].T < 0) | (xyz == 0).all(axis=2) | ~np.isfinite(xyz).all(axis=2)
    points = np.where(gap[..., None], np.nan, xyz * scale)
    labels = _c3d_labels(raw["labels"], xyz.shape[1])
    check_coordinates(points, labels, path, scale)
    y_screen = str(raw["y_screen"][0]).strip().upper() if raw["y_screen"].size else "+Z"
    rec = Recording(tuple(labels), points, _c3d_rate(raw, path), units.strip(),
                    int(raw["first_frame"]), "y" if y_screen == "+Y" else "z", str(path))
    return convert_up(rec, up) if up else rec


def write_c3d(path, rec: Recording, up: str | None = None) -> None:
    """Recording -> C3D (float, mm, POINT:X_SCREEN '+X', Y_SCREEN '+Z' or '+Y' for the up axis).
    A gap has residual -1 and coordinates 0, as Vicon, BTS and the C3D.org samples write it
    (residual 0 would claim a valid point)."""
    import ezc3d

    rec = convert_up(rec, up) if up else rec
    c3d = ezc3d.c3d()
    point = c3d["parameters"]["POINT"]
    point["RATE"]["value"] = [float(rec.fps)]
    point["LABELS"]["value"] = list(rec.labels)
    point["UNITS"]["value"] = ["mm"]
    data = np.ones((4, len(rec.labels), rec.n_frames))
    data[:3] = (rec.points * 1000.0).transpose(2, 1, 0)
    c3d["data"]["points"] = data
    gap = np.isnan(rec.points).any(axis=2).T  # (N, T)
    c3d["data"]["meta_points"]["residuals"] = np.where(gap, -1.0, 0.0)[None]
    c3d["data"]["meta_points"]["camera_masks"] = np.zeros((7,) + gap.shape, dtype=bool)
    c3d.add_parameter("POINT", "X_SCREEN", ["+X"])
    c3d.add_parameter("POINT", "Y_SCREEN", ["+Z" if rec.up == "z" else "+Y"])
    c3d["header"]["points"]["first_frame"] = int(rec.first_frame)
    with atomic_path(path, ".c3d") as tmp:
        c3d.write(str(tmp))


# ----------------------------------------------------------------------------- TRC

def _trc_header(path: Path, lines: list) -> dict:
    if len(lines) < 5:
        raise InputError(f"is truncated: a TRC header has 5 lines (got {len(lines)})", file=str(path),
                         line=len(lines) or None)
    keys = [k.strip() for k in lines[1].split("\t")]
    vals = [v.strip() for v in lines[2].split("\t")]
    head = dict(zip(keys, vals))
    for key in ("DataRate", "NumFrames", "NumMarkers", "Units"):
        if key not in head:
            raise InputError(f"header is missing '{key}' (got {', '.join(keys)[:80]})", file=str(path),
                             line=2, key=key)
    try:
        head["fps"], head["T"], head["N"] = float(head["DataRate"]), int(head["NumFrames"]), int(head["NumMarkers"])
    except ValueError:
        raise InputError(f"DataRate, NumFrames, NumMarkers must be numbers (got {lines[2][:80]!r})",
                         file=str(path), line=3) from None
    if not (head["fps"] > 0 and head["T"] >= 0 and head["N"] >= 0):
        raise InputError(f"needs DataRate > 0, NumFrames >= 0, NumMarkers >= 0 (got {lines[2][:80]!r})",
                         file=str(path), line=3)
    check_rate(head["fps"], path, "DataRate", line=3)
    tokens = lines[0].split("\t")
    head["up"] = next((t.strip()[3:] for t in tokens if t.strip().startswith("up=")), "y")
    if head["up"] not in ("z", "y"):
        raise InputError(f"up= must be z or y (got {head['up']!r})", file=str(path), line=1, key="up")
    return head


def _trc_labels(path: Path, line: str, n: int) -> list:
    labels = [t.strip() for t in line.split("\t")[2:] if t.strip()]
    if len(labels) != n:
        raise InputError(f"names {len(labels)} markers (NumMarkers says {n})", file=str(path), line=4)
    return labels


def _trc_rows(path: Path, lines: list, head: dict, labels: list):
    width = 2 + 3 * head["N"]
    rows, numbers = [], []
    for i in range(5, len(lines)):
        fields = lines[i].split("\t")
        if not lines[i].strip():
            continue
        if len(fields) < width or any(f.strip() for f in fields[width:]):
            raise InputError(f"row has {len(fields)} fields (expected {width}); truncated?",
                             file=str(path), line=i + 1)
        numbers.append(fields[0])
        rows.append((i + 1, [f if f.strip() else "nan" for f in fields[2:width]]))
    if len(rows) < head["T"]:
        raise InputError(f"is truncated: NumFrames is {head['T']} but {len(rows)} rows follow",
                         file=str(path), line=len(lines))
    return rows, numbers


def _trc_values(path: Path, rows: list, labels: list) -> np.ndarray:
    try:
        return np.array([r for _, r in rows], dtype=float).reshape(len(rows), len(labels), 3)
    except ValueError:
        pass
    for line, row in rows:
        for j, text in enumerate(row):
            try:
                float(text)
            except ValueError:
                raise InputError(f"must be a number or empty (got {text!r})", file=str(path), line=line,
                                 key=f"{labels[j // 3]}.{'XYZ'[j % 3]}") from None
    raise AssertionError("unreachable")


def read_trc(path, up: str | None = None) -> Recording:
    """OpenSim TRC -> Recording in metres (Units mm, cm or m; empty cells are gaps). The up axis
    is the ``up=`` token of line 1 when present, else 'y' (OpenSim), or rotated to ``up``."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8", errors="strict").splitlines()
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"cannot read TRC ({type(err).__name__}: {err})", file=str(path)) from None
    head = _trc_header(path, lines)
    scale = _scale(head["Units"], path, line=3, key="Units")
    labels = _trc_labels(path, lines[3], head["N"])
    rows, numbers = _trc_rows(path, lines, head, labels)
    pts = _trc_values(path, rows[: head["T"]], labels) * scale
    pts[~np.isfinite(pts).all(axis=2)] = np.nan
    check_coordinates(pts, labels, path, scale)
    first = int(float(numbers[0])) - 1 if numbers and numbers[0].strip().lstrip("-").isdigit() else 0
    rec = Recording(tuple(labels), pts, head["fps"], head["Units"], max(first, 0), head["up"], str(path))
    return convert_up(rec, up) if up else rec


def write_trc(path, rec: Recording, up: str | None = None) -> None:
    """Recording -> OpenSim TRC in mm: Frame# from first_frame + 1, Time = (Frame# - 1) / rate
    (the same instant as the frame, also when the take does not start at frame 0), gaps as NaN
    (OpenSim's TRCFileAdapter drops trailing empty cells, so a row whose last marker is a gap
    would have too few columns for it)."""
    rec = convert_up(rec, up) if up else rec
    fps, T, N = repr(float(rec.fps)), rec.n_frames, len(rec.labels)
    head = [f"PathFileType\t4\t(X/Y/Z)\t{Path(path).name}\tup={rec.up}",
            "\t".join(TRC_KEYS), f"{fps}\t{fps}\t{T}\t{N}\tmm\t{fps}\t{rec.first_frame + 1}\t{T}",
            "Frame#\tTime\t" + "\t\t\t".join(rec.labels) + "\t\t",
            "\t\t" + "\t".join(f"X{i}\tY{i}\tZ{i}" for i in range(1, N + 1)), ""]
    mm = (rec.points * 1000.0).reshape(T, 3 * N).tolist()
    lines = [f"{k + 1}\t{k / rec.fps:.6f}\t" + "\t".join("NaN" if v != v else f"{v:.6f}" for v in row)
             for k, row in enumerate(mm, start=rec.first_frame)]
    with atomic_write(path, newline="") as fh:
        fh.write("\n".join(head + lines) + "\n")


# ----------------------------------------------------------------------------- markers.csv <-> Recording

def from_markers(frames, names, xyz, fps: float, up: str = "z", source: str = "") -> Recording:
    """markers.csv / truth.csv content (frames (T,) consecutive ints, names (N,), xyz (T, N, 3)
    metres) -> Recording, e.g. to write tracker output as TRC or C3D."""
    frames = np.asarray(frames, dtype=np.int64)
    if frames.size and np.any(np.diff(frames) != 1):
        raise InputError("frames must be consecutive to write a TRC/C3D recording", file=source or None)
    first = int(frames[0]) if frames.size else 0
    return Recording(tuple(names), np.asarray(xyz, dtype=float), float(fps), "m", first, up, source)


# ----------------------------------------------------------------------------- by extension

def read_recording(path, up: str | None = None) -> Recording:
    """Read a .c3d or .trc file by its extension (see :func:`read_c3d`, :func:`read_trc`)."""
    suffix = Path(path).suffix.lower()
    if suffix not in (".c3d", ".trc"):
        raise InputError(f"must be a .c3d or .trc recording (got {suffix or 'no extension'!r})", file=str(path))
    return read_c3d(path, up) if suffix == ".c3d" else read_trc(path, up)


def write_recording(path, rec: Recording, up: str | None = None) -> None:
    """Write a .c3d or .trc file by its extension (mm, up axis stated)."""
    suffix = Path(path).suffix.lower()
    if suffix not in (".c3d", ".trc"):
        raise InputError(f"must end in .c3d or .trc (got {suffix or 'no extension'!r})", file=str(path))
    (write_c3d if suffix == ".c3d" else write_trc)(path, rec, up)
