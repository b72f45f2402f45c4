"""The markerless benchmark's measures, the same for every method (gamodel, Pose2Sim).

All take 3D keypoints X (T, K, 3) metres, NaN where a method gave none, in the names' order:

- ``bone_cv``: per bone (a pair of keypoint names) the coefficient of variation std / mean of
  its length over the frames where both ends exist, averaged over the bones (a rigid body: 0);
- ``complete``: the fraction of frames with every keypoint estimated;
- ``rmse_mm``: root mean square 3D distance to a truth, over the estimated (keypoint, frame)s;
- ``agreement_mm``: mean 3D distance between two runs (2 cameras vs 4), where both exist;
- ``reprojection_px``: per camera and frame, the detected person nearest the reprojected
  estimate (smallest median keypoint distance, so a method is not charged for a bystander it
  rightly ignored), then per keypoint of that person with confidence >= ``min_conf`` the pixel
  distance from the reprojected estimate; mean and median over those.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

MIN_CONF = 0.3  # Pose2Sim's own likelihood threshold for triangulation


def _index(names, wanted) -> list[int]:
    names = list(names)
    return [names.index(n) for n in wanted]


def bone_lengths(X, names, bones) -> np.ndarray:
    """(T, B) lengths in metres, NaN where an end is missing."""
    a, b = _index(names, [p for p, _ in bones]), _index(names, [q for _, q in bones])
    return np.linalg.norm(np.asarray(X)[:, a] - np.asarray(X)[:, b], axis=-1)


def bone_cv(X, names, bones) -> float:
    L = bone_lengths(X, names, bones)
    with np.errstate(invalid="ignore"):
        cv = np.nanstd(L, axis=0) / np.nanmean(L, axis=0)
    return float(np.nanmean(cv)) if np.isfinite(cv).any() else float("nan")


def complete(X) -> float:
    return float(np.mean(np.isfinite(np.asarray(X)).all(axis=(1, 2))))


def rmse_mm(X, truth) -> float:
    d2 = np.sum((np.asarray(X) - np.asarray(truth)) ** 2, axis=-1)
    return float(1e3 * np.sqrt(np.nanmean(d2))) if np.isfinite(d2).any() else float("nan")


def agreement_mm(A, B) -> float:
    d = np.linalg.norm(np.asarray(A) - np.asarray(B), axis=-1)
    return float(1e3 * np.nanmean(d)) if np.isfinite(d).any() else float("nan")


def reprojection_px(X, cams, uv, conf, min_conf: float = MIN_CONF) -> tuple[float, float]:
    """(mean, median) px; uv (T, C, P, K, 2) and conf (T, C, P, K) every person's detections."""
    X = np.asarray(X, float)
    errs = [_person_errors(X, cam, uv[:, c], conf[:, c], min_conf) for c, cam in enumerate(cams)]
    e = np.concatenate(errs) if errs else np.array([])
    return (float(e.mean()), float(np.median(e))) if e.size else (float("nan"), float("nan"))


def _person_errors(X, cam, uv, conf, min_conf: float) -> np.ndarray:
    """One camera's keypoint distances (flat, finite) to the person nearest the estimate."""
    import warnings
    flat = X.reshape(-1, 3)
    ok = np.isfinite(flat).all(axis=1)
    proj = np.full((len(flat), 2), np.nan)
    proj[ok] = cam.project(flat[ok])
    d = np.linalg.norm(uv - proj.reshape(X.shape[0], 1, X.shape[1], 2), axis=-1)  # (T, P, K)
    d = np.where(conf >= min_conf, d, np.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a person with no keypoint: NaN
        score = np.nanmedian(d, axis=2)
    nearest = np.argmin(np.where(np.isnan(score), np.inf, score), axis=1)
    best = d[np.arange(len(d)), nearest]
    return best[np.isfinite(best)]


def read_openpose_people(folders, layout_size: int) -> tuple[np.ndarray, np.ndarray]:
    """(uv (T, C, P, K, 2) NaN-padded, conf (T, C, P, K)) of OpenPose JSON folders (files in
    name order = frames); read here with json so the measure does not depend on the tracker's
    own reader."""
    cams = [[json.loads(p.read_text())["people"] for p in sorted(Path(f).glob("*.json"))]
            for f in folders]
    T, P = min(map(len, cams)), max(len(ps) for cam in cams for ps in cam) or 1
    data = np.zeros((T, len(cams), P, layout_size, 3))
    for c, frames in enumerate(cams):
        for t, people in enumerate(frames[:T]):
            for p, person in enumerate(people):
                data[t, c, p] = np.reshape(person["pose_keypoints_2d"], (layout_size, 3))
    conf = data[..., 2]
    uv = np.where((conf > 0)[..., None], data[..., :2], np.nan)
    return uv, conf
