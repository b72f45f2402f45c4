"""Readers of 2D keypoint files into one :class:`Keypoints` table.

- OpenPose / Pose2Sim JSON folders: one folder per camera, one file per frame (sorted by name),
  ``people[*].pose_keypoints_2d`` as u, v, confidence triples in the layout's order;
- a long CSV ``frame,camera,keypoint,u,v,confidence`` (optional ``person`` column), read with
  pandas;
- DeepLabCut tables, one file per camera (file stem = camera), as anipose reads them: the CSV's
  multi-row header (scorer / [individuals] / bodyparts / coords x, y, likelihood) through pandas,
  the HDF5 through ``pandas.read_hdf`` (needs the ``tables`` package).
A keypoint with confidence 0 (OpenPose's "not found") or a non-finite coordinate is missing.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gamodel.errors import InputError

LONG_COLUMNS = ("frame", "camera", "keypoint", "u", "v", "confidence")


@dataclass(frozen=True)
class Keypoints:
    """Keypoints of T frames, M cameras, up to P people, N keypoints (the layout's order).

    uv (T, M, P, N, 2) pixels, NaN where missing; conf (T, M, P, N) detector confidence in
    [0, 1], 0 where missing; cameras: the input's camera names; names: keypoint names."""

    cameras: tuple
    names: tuple
    uv: np.ndarray
    conf: np.ndarray

    @property
    def n_frames(self) -> int:
        return int(self.uv.shape[0])


def read_keypoints(path, names) -> Keypoints:
    """Read a JSON folder tree, a DeepLabCut folder or a long CSV (by what ``path`` holds)."""
    path = Path(path)
    if path.is_file():
        return read_long_csv(path, names)
    if not path.is_dir():
        raise InputError("not found: expected a folder of camera folders or a CSV file",
                         file=str(path))
    subdirs = sorted(p for p in path.iterdir() if p.is_dir() and any(p.glob("*.json")))
    if subdirs:
        return read_openpose(subdirs, names)
    tables = sorted(p for p in path.iterdir() if p.suffix.lower() in (".csv", ".h5"))
    if tables:
        return read_deeplabcut(tables, names)
    raise InputError("holds no camera folder of *.json files and no DeepLabCut .csv / .h5 "
                     "file", file=str(path))


def _missing(uv: np.ndarray, conf: np.ndarray):
    """uv NaN and conf 0 where a keypoint is missing (confidence <= 0 or not finite)."""
    bad = ~(np.isfinite(uv).all(axis=-1) & np.isfinite(conf) & (conf > 0))
    uv, conf = uv.copy(), np.clip(np.nan_to_num(conf), 0.0, 1.0)
    uv[bad], conf[bad] = np.nan, 0.0
    return uv, conf


# ---------------------------------------------------------------------------- OpenPose JSON


def _people(file: Path, n: int) -> np.ndarray:
    """(P, N, 3) u, v, confidence of one OpenPose JSON frame file."""
    try:
        people = json.loads(file.read_text())["people"]
        rows = [np.asarray(p["pose_keypoints_2d"], dtype=float) for p in people]
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise InputError(f"people[*].pose_keypoints_2d expected as numbers ({err})",
                         file=str(file)) from None
    for i, r in enumerate(rows):
        if r.size != 3 * n:
            raise InputError(f"expected {3 * n} numbers ({n} keypoints x u, v, confidence) for "
                             f"the layout (got {r.size})", file=str(file),
                             key=f"people[{i}].pose_keypoints_2d")
    return np.stack(rows).reshape(-1, n, 3) if rows else np.zeros((0, n, 3))


def read_openpose(folders, names) -> Keypoints:
    """OpenPose JSON: one folder per camera (sorted), one file per frame (sorted by name)."""
    n = len(names)
    cams = [[_people(f, n) for f in sorted(d.glob("*.json"))] for d in folders]
    _same_length([len(c) for c in cams], folders)
    T = len(cams[0])
    P = max(1, max(len(f) for c in cams for f in c[:T]))
    data = np.full((T, len(cams), P, n, 3), np.nan)
    for m, frames in enumerate(cams):
        for t, people in enumerate(frames[:T]):
            data[t, m, : len(people)] = people
    uv, conf = _missing(data[..., :2], data[..., 2])
    return Keypoints(tuple(_camera_name(d) for d in folders), tuple(names), uv, conf)


def _same_length(counts, paths) -> None:
    """Every camera must hold the same frames (synchronised videos): a camera with fewer frame
    files would shift or drop frames silently."""
    if len(set(counts)) > 1:
        i = int(np.argmin(counts))
        raise InputError(f"has {counts[i]} frames where {paths[int(np.argmax(counts))].name} has "
                         f"{max(counts)} (every camera needs the same frames)", file=str(paths[i]))


def _camera_name(folder: Path) -> str:
    name = folder.name
    return name[: -len("_json")] if name.lower().endswith("_json") else name


# ---------------------------------------------------------------------------- long CSV


def read_long_csv(path: Path, names) -> Keypoints:
    """The long CSV, one row per keypoint detection; frames 0.. by their number."""
    import pandas as pd

    try:
        df = pd.read_csv(path)
    except (OSError, ValueError) as err:
        raise InputError(f"could not be read as CSV ({err})", file=str(path)) from None
    missing = [c for c in LONG_COLUMNS if c not in df.columns]
    if missing:
        raise InputError(f"needs the columns {','.join(LONG_COLUMNS)} (missing "
                         f"{','.join(missing)})", file=str(path))
    return _long_table(df, path, names)


MAX_FRAME = 1_000_000  # as gamodel.io's detections: the arrays are sized by the last frame
MAX_PEOPLE = 100


def _row_people(df, path: Path) -> np.ndarray:
    """(R,) person index per row: the ``person`` column, or without one the order of the rows
    that share a frame, camera and keypoint (the k-th is person k, as OpenPose lists people), so
    a bystander's rows never silently replace the subject's."""
    keys = ["frame", "camera", "keypoint"]
    if "person" not in df.columns:
        return df.groupby(keys, sort=False).cumcount().to_numpy()
    person = np.asarray(df["person"])
    if not np.issubdtype(person.dtype, np.integer) or (person < 0).any() \
            or (person >= MAX_PEOPLE).any():
        raise InputError(f"person must be integers in 0..{MAX_PEOPLE - 1}", file=str(path))
    dup = df.duplicated(keys + ["person"]).to_numpy()
    if dup.any():
        row = int(np.flatnonzero(dup)[0])
        raise InputError("repeats the frame, camera, person and keypoint of an earlier row",
                         file=str(path), line=row + 2)
    return person


def _long_table(df, path: Path, names) -> Keypoints:
    index = {k: i for i, k in enumerate(names)}
    bad = ~df["keypoint"].astype(str).isin(index)
    frame = np.asarray(df["frame"])
    if bad.any():
        row = int(np.flatnonzero(bad.to_numpy())[0])
        raise InputError(f"keypoint {df['keypoint'].iloc[row]!r} is not in the layout",
                         file=str(path), line=row + 2)
    if not np.issubdtype(frame.dtype, np.integer) or (frame < 0).any() or (frame > MAX_FRAME).any():
        raise InputError(f"frame must be integers in 0..{MAX_FRAME}", file=str(path))
    try:
        values = df[["u", "v", "confidence"]].to_numpy(float)
    except ValueError:
        raise InputError("u, v and confidence must be numbers", file=str(path)) from None
    cams = tuple(dict.fromkeys(df["camera"].astype(str)))
    cam = df["camera"].astype(str).map({c: i for i, c in enumerate(cams)}).to_numpy()
    person = _row_people(df, path)
    kp = df["keypoint"].astype(str).map(index).to_numpy()
    data = np.full((int(frame.max()) + 1, len(cams), person.max() + 1, len(names), 3), np.nan)
    data[frame, cam, person, kp] = values
    uv, conf = _missing(data[..., :2], data[..., 2])
    return Keypoints(cams, tuple(names), uv, conf)


# ---------------------------------------------------------------------------- DeepLabCut


def _dlc_frame(path: Path):
    """One DeepLabCut table as a pandas DataFrame with the (scorer, [individuals,] bodyparts,
    coords) column levels."""
    import pandas as pd

    if path.suffix.lower() == ".h5":
        try:
            import tables  # noqa: F401  (pandas' HDF5 engine)
        except ImportError:
            raise InputError("reading DeepLabCut HDF5 needs the 'tables' package (pip install "
                             "tables), or export the CSV", file=str(path)) from None
        return pd.read_hdf(path)
    with open(path) as fh:
        head = [fh.readline().split(",")[0].strip().lower() for _ in range(4)]
    levels = 4 if head[1] == "individuals" else 3
    return pd.read_csv(path, header=list(range(levels)), index_col=0)


def _dlc_camera(path: Path, names) -> np.ndarray:
    """(T, P, N, 3) of one camera's DeepLabCut table."""
    try:
        df = _dlc_frame(path)
    except (OSError, ValueError, IndexError) as err:
        raise InputError(f"not a DeepLabCut table ({err})", file=str(path)) from None
    cols = df.columns
    if cols.nlevels not in (3, 4) or list(cols.levels[-1]) == []:
        raise InputError("expected the header rows scorer, bodyparts, coords", file=str(path))
    people = list(dict.fromkeys(cols.get_level_values(1))) if cols.nlevels == 4 else [None]
    parts = set(cols.get_level_values(-2))
    absent = [n for n in names if n not in parts]
    if len(absent) == len(names):
        raise InputError(f"bodyparts must be the layout's keypoints ({', '.join(names[:4])}, "
                         "...)", file=str(path))
    out = np.full((len(df), len(people), len(names), 3), np.nan)
    for i, who in enumerate(people):
        sub = df.xs(who, axis=1, level=1) if who is not None else df
        for j, n in enumerate(names):
            if n in parts:
                block = sub.xs(n, axis=1, level=-2)
                block.columns = block.columns.get_level_values(-1)  # the coords alone
                out[:, i, j] = block[["x", "y", "likelihood"]].to_numpy(float)
    return out


def read_deeplabcut(files, names) -> Keypoints:
    """DeepLabCut: one table per camera, the camera named by the file's stem."""
    cams = [_dlc_camera(f, names) for f in files]
    _same_length([len(c) for c in cams], files)
    T, P = len(cams[0]), max(c.shape[1] for c in cams)
    data = np.full((T, len(cams), P, len(names), 3), np.nan)
    for m, c in enumerate(cams):
        data[:, m, : c.shape[1]] = c[:T]
    uv, conf = _missing(data[..., :2], data[..., 2])
    return Keypoints(tuple(f.stem for f in files), tuple(names), uv, conf)
