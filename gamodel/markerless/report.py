"""report.json's ``markerless`` section: what a keypoint run chose and how well it fits.

- ``noise``: the detector noise model sigma(conf)^2 = floor^2 + (s0 / max(conf, c_min))^2 px^2
  and its fitted floor and s0;
- ``people``: per camera, how many frames not lost took keypoints of each detected person (the
  detector's index in that frame), and ``fragment_frames``: (frame, camera) pairs whose
  assigned keypoints came from two detected skeletons -- the detector's split of one body, which
  the association admits only without a keypoint in common (counted from the output);
  ``relabelled_views``: (frame, camera, keypoint) views given the detection the detector
  labelled as the other side (a left/right flip undone);
- ``reprojection_px``: per keypoint, the median and RMS pixel distance between the estimate's
  projection and the keypoints assigned to it, and their count (frames not lost);
- ``bone_cv``: per bone (Pose2Sim's skeleton edges), the coefficient of variation std / mean of
  its length over the frames not lost, from the written markers.
"""

from __future__ import annotations

import numpy as np

from gamodel.markerless.layouts import bones
from gamodel.track.post.outputs import LOST
from gamodel.vision.projection import project


def markerless_report(module, tracker, result, det, up=None) -> dict:
    """The section (module docstring) of a finished run."""
    ok = result.status != LOST
    X = _markers(tracker, result)
    noise = tracker.noise
    return {"noise": {"model": "sigma^2 = floor^2 + (s0 / max(conf, c_min))^2, px per axis",
                      "floor_px": noise.floor, "s0_px": noise.s0, "c_min": noise.c_min,
                      "c_ref": noise.c_ref},
            **_people(result, det, ok, [c.name for c in tracker.cams]),
            "reprojection_px": reprojection(module, tracker, result, det, X, ok),
            "bone_cv": bone_cv(module.MARKER_NAMES, X[ok])}


def _markers(tracker, result) -> np.ndarray:
    """(T, N, 3) the estimate's markers in the tracker's (Z-up) frame, NaN where none."""
    q = result.x[:, : tracker.module.N_STATE]
    X = np.full((len(q), tracker.module.N_MARKER, 3), np.nan)
    fin = np.isfinite(q).all(axis=1)
    if fin.any():
        X[fin] = tracker.be.markers_batch(np.ascontiguousarray(q[fin]), result.p)
    return X


def _people(result, det, ok, cam_names) -> dict:
    counts: list[dict] = [{} for _ in cam_names]
    fragments = relabelled = 0
    for k in np.flatnonzero(ok):
        for m, d in enumerate(det.per_camera(int(k))):
            a = result.assign[k, m]
            n = np.flatnonzero(a >= 0)
            who = np.unique(d.person[a[n]])
            fragments += int(len(who) > 1)
            relabelled += int((d.kp[a[n]] != n).sum())
            for p in who.tolist():
                counts[m][str(p)] = counts[m].get(str(p), 0) + 1
    return {"people": dict(zip(cam_names, counts)), "fragment_frames": fragments,
            "relabelled_views": relabelled}


def reprojection(module, tracker, result, det, X, ok) -> dict:
    """Per keypoint {median_px, rms_px, views} over the frames not lost."""
    dist = [[] for _ in module.MARKER_NAMES]
    for k in np.flatnonzero(ok & np.isfinite(X).all(axis=(1, 2))):
        for m, d in enumerate(det.per_camera(int(k))):
            n = np.flatnonzero(result.assign[k, m] >= 0)
            if n.size:
                uv = project(X[k, n], tracker.cams_packed[m])
                r = np.linalg.norm(uv - np.asarray(d)[result.assign[k, m, n]], axis=1)
                for i, v in zip(n.tolist(), r.tolist()):
                    dist[i].append(v)
    return {name: _stats(np.array(v)) for name, v in zip(module.MARKER_NAMES, dist)}


def _stats(v: np.ndarray) -> dict:
    if not v.size:
        return {"median_px": None, "rms_px": None, "views": 0}
    return {"median_px": round(float(np.median(v)), 3),
            "rms_px": round(float(np.sqrt(np.mean(v ** 2))), 3), "views": int(v.size)}


def bone_cv(names, X: np.ndarray) -> dict:
    """{"A-B": std / mean of |X_A - X_B|} over frames X (T, N, 3) (NaN frames skipped)."""
    index = {n: i for i, n in enumerate(names)}
    out = {}
    for a, b in bones(names):
        L = np.linalg.norm(X[:, index[a]] - X[:, index[b]], axis=1)
        L = L[np.isfinite(L)]
        out[f"{a}-{b}"] = round(float(L.std() / L.mean()), 6) if len(L) > 1 else None
    return out
