"""The oracle baseline: triangulate every marker from the detections that truly belong to it.

The labels come from truth_assoc.csv (which the tracker never sees), so this is what a
labelled system achieves from the same detections: each marker in each frame is triangulated by
multi-view DLT (gamodel.vision.triangulate, iteratively re-weighted towards the reprojection error)
from its own detections; with fewer than two views it has no estimate (no model fills gaps).
Coverage is therefore the fraction of (frame, marker) with >= 2 views.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gamodel.vision.triangulate import triangulate_batch


@dataclass
class OracleResult:
    """xyz (T, N, 3) metres (NaN with < 2 views), views (T, N) cameras used,
    residual_px (T, N) RMS reprojection distance over the views used (NaN without estimate)."""

    xyz: np.ndarray
    views: np.ndarray
    residual_px: np.ndarray

    @property
    def coverage(self) -> float:
        return float((self.views >= 2).mean()) if self.views.size else 0.0


def labelled_views(frame, camera, uv, label, n_frames: int, n_marker: int, n_cam: int):
    """Scatter labelled detection rows into uv (T, N, M, 2) and a mask (T, N, M).
    Rows with label < 0 (false alarms, clutter) are ignored; a repeated (frame, marker,
    camera) keeps the last row."""
    frame, camera, label = (np.asarray(a, dtype=np.int64).reshape(-1) for a in (frame, camera, label))
    uv = np.asarray(uv, float).reshape(-1, 2)
    keep = label >= 0
    out = np.zeros((n_frames, n_marker, n_cam, 2))
    mask = np.zeros((n_frames, n_marker, n_cam), bool)
    out[frame[keep], label[keep], camera[keep]] = uv[keep]
    mask[frame[keep], label[keep], camera[keep]] = True
    return out, mask


def oracle_markers(cams, frame, camera, uv, label, n_frames: int, n_marker: int,
                   iterations: int = 2) -> OracleResult:
    """Triangulate each (frame, marker) from its labelled detections. cams: list of Camera or
    packed (M, 21); frame/camera/label (R,) ints (label = marker index, -1 unlabelled); uv (R, 2)."""
    from gamodel.runtime.backend import packed_cameras
    packed = packed_cameras(cams)
    U, mask = labelled_views(frame, camera, uv, label, n_frames, n_marker, len(packed))
    flat_uv, flat_mask = U.reshape(-1, len(packed), 2), mask.reshape(-1, len(packed))
    X = np.full((len(flat_uv), 3), np.nan)
    res = np.full(len(flat_uv), np.nan)
    ok = flat_mask.sum(axis=1) >= 2
    if ok.any():
        with np.errstate(invalid="ignore", divide="ignore"):
            Xo, r = triangulate_batch(flat_uv[ok], packed, flat_mask[ok], iterations=iterations)
            X[ok], res[ok] = Xo, np.sqrt(np.nanmean(r ** 2, axis=1))
    views = mask.sum(axis=2)
    return OracleResult(X.reshape(n_frames, n_marker, 3), views, res.reshape(n_frames, n_marker))


def oracle_from_folder(case_dir) -> tuple[OracleResult, tuple]:
    """The oracle of a simulate/render folder (calib.toml, detections.csv, truth_assoc.csv,
    truth.csv for the marker names and frame count). Returns (result, marker names)."""
    from gamodel import io
    from gamodel.vision.camera import load_calibration
    case_dir = Path(case_dir)
    cams = load_calibration(case_dir / "calib.toml")
    names = [c.name for c in cams]
    truth = io.read_markers(case_dir / "truth.csv")
    assoc = io.read_associations(case_dir / "truth_assoc.csv", cameras=names, markers=truth.names)
    det = io.read_detections(case_dir / "detections.csv", cameras=names, n_frames=len(truth.frames))
    lookup = {n: i for i, n in enumerate(names)}
    cam = np.array([lookup[c] for c in assoc.camera], dtype=np.int64)
    rows = _row_index(det, assoc.frame, cam, assoc.det_index)
    res = oracle_markers(cams, assoc.frame, cam, det.uv[rows], assoc.marker_index(truth.names),
                         len(truth.frames), len(truth.names))
    return res, truth.names


def _row_index(det, frame, cam, det_index) -> np.ndarray:
    """Row of detections.csv holding (frame, camera, det_index)."""
    key = det.frame * max(len(det.cameras), 1) + det.camera
    start = np.searchsorted(key, frame * max(len(det.cameras), 1) + cam, "left")
    return start + np.asarray(det_index, dtype=np.int64)


def write_oracle(case_dir, out, overwrite: bool = False) -> OracleResult:
    """Write the oracle's markers.csv and associations.csv (the true labels) into ``out``, so
    ``gamodel evaluate CASE OUT`` scores it like a tracking run."""
    import shutil
    from gamodel import io
    res, names = oracle_from_folder(case_dir)
    with io.output_dir(out, overwrite) as tmp:
        io.write_markers(tmp / "markers.csv", np.arange(len(res.xyz)), names, res.xyz)
        shutil.copyfile(Path(case_dir) / "truth_assoc.csv", tmp / "associations.csv")
        io.write_json(tmp / "report.json", {"method": "oracle (labelled DLT)",
                                            "coverage": res.coverage})
    return res
