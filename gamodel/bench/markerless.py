"""``gamodel bench --only markerless``: gamodel's keypoint tracker beside Pose2Sim (issue 19).

Two kinds of data, the same JSON and calibration for both methods (gamodel.bench.markerless_runs):

- the real Pose2Sim session ../shared/data/keypoints2d/pose2sim_S00_balancing (OpenPose BODY_25B,
  4 cameras, bystanders in cameras 1 and 2, no 3D truth), at :data:`REAL_FPS`: reprojection
  error, bone-length CV, frames with every keypoint, and how far a 2-camera run
  (:data:`TWO_CAMERAS`) is from the 4-camera run of the same method;
- truth takes (gamodel.bench.markerless_truth: real recordings' joint centres in the real rig,
  detector-like errors, a second person): RMSE against the real 3D joint centres, bone-length
  CV, frames complete, with 4 cameras and with 2 (where triangulation has gaps).

Every measure is over the 15 body keypoints of gamodel.data.sim.keypoint_truth.JOINTS and its
BONES (gamodel.bench.markerless_metrics). A method that did not run has a row saying why, never
a number. ``main`` prints the issue's targets, met or not, under the table.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from gamodel.bench import markerless_metrics as mm
from gamodel.bench import markerless_runs as runs
from gamodel.bench import markerless_truth as truth
from gamodel.bench.markerless_targets import target_lines
from gamodel.bench.realdata import SHARED
from gamodel.data.sim import keypoint_truth as kt

REAL = SHARED / "keypoints2d" / "pose2sim_S00_balancing"
REAL_CALIB = "Calib_qualisys.toml"
REAL_FPS = 60.0  # the session's rate in Pose2Sim's demo configuration (frame_rate = 60)
TWO_CAMERAS = (0, 3)  # cam_01 (bystanders) and cam_04: optical axes 102 degrees apart
QUICK_TAKES = ("tennis_serve",)
NAMES = kt.JOINTS
LEG_JOINTS = ("Hip", "Knee", "Ankle", "Heel")  # the rest (shoulders, elbows, wrists, neck): upper


def _pct(x):
    return None if x is None else 100.0 * x


def _row(section: str, est: runs.Estimate, **figures) -> dict:
    row = {"section": section, "item": est.method}
    if est.X is None:
        return {**row, "note": est.note}
    return {**row, **figures, "s": est.seconds, "note": est.note}


def _methods(json_root: Path, json_dirs, calib: Path, fps: float, T: int) -> list:
    """[gamodel, gamodel --smooth, Pose2Sim, Pose2Sim unfiltered] estimates on one set of JSON
    folders."""
    filt, tri = runs.pose2sim(json_dirs, calib, fps, NAMES, T)
    print(f"bench markerless: Pose2Sim on {json_root} done", file=sys.stderr, flush=True)
    g = [runs.gamodel(json_root, calib, fps, NAMES, T, smooth=s) for s in (False, True)]
    print(f"bench markerless: gamodel on {json_root} done", file=sys.stderr, flush=True)
    return [*g, filt, tri]


def real_rows(quick: bool = False) -> list:
    """The real session's rows (none without ../shared)."""
    if not (REAL / REAL_CALIB).is_file():
        return []
    from gamodel.vision.camera import load_calibration
    dirs = sorted(REAL.glob("cam*_json"))
    uv, conf = mm.read_openpose_people(dirs, kt.BODY_25B_SIZE)
    slots = [kt.BODY_25B_INDEX[n] for n in NAMES]
    uv, conf = uv[..., slots, :], conf[..., slots]
    T, cams = uv.shape[0], load_calibration(REAL / REAL_CALIB)
    four = _methods(REAL, dirs, REAL / REAL_CALIB, REAL_FPS, T)
    with tempfile.TemporaryDirectory(prefix="markerless_2cam_") as tmp:
        d2, c2 = runs.subset_folder(dirs, REAL / REAL_CALIB, TWO_CAMERAS, Path(tmp))
        two = _methods(d2[0].parent, d2, c2, REAL_FPS, T)
    rows = []
    for e4, e2 in zip(four, two):
        figs = {}
        if e4.X is not None:
            mean, med = mm.reprojection_px(e4.X, cams, uv, conf)
            figs = {"reproj px": mean, "reproj med px": med,
                    "bone CV %": _pct(mm.bone_cv(e4.X, NAMES, kt.BONES)),
                    "complete %": _pct(mm.complete(e4.X))}
            if e2.X is not None:
                figs |= {"2-cam vs 4 mm": mm.agreement_mm(e2.X, e4.X),
                         "2-cam complete %": _pct(mm.complete(e2.X))}
        rows.append(_row("S00 balancing (real, 4 cams)", e4, **figs))
    return rows


def truth_rows(name: str, quick: bool = False) -> list:
    """One truth take's rows, with 4 cameras and with :data:`TWO_CAMERAS`."""
    take = next(t for t in truth.TAKES if t.name == name)
    r = truth.make(take, quick=quick)
    # the subject's own detections: here it is known which person is the subject
    uv, conf = r.noisy.uv[:, :, None], r.noisy.conf[:, :, None]
    rows = [_truth_row(f"{name} (4 cams)", runs.Estimate("truth joint centres", r.joints), r,
                       uv, conf, r.cams)]
    with tempfile.TemporaryDirectory(prefix="markerless_truth_") as tmp:
        dirs, calib = truth.write(r, Path(tmp))
        T = len(r.joints)
        sets = [("4 cams", dirs[0].parent, dirs, calib, list(range(len(r.cams))))]
        d2, c2 = runs.subset_folder(dirs, calib, TWO_CAMERAS, Path(tmp) / "two")
        sets.append(("2 cams", d2[0].parent, d2, c2, list(TWO_CAMERAS)))
        for label, root, ds, cal, keep in sets:
            for est in _methods(root, ds, cal, r.fps, T):
                rows.append(_truth_row(f"{name} ({label})", est, r, uv[:, keep], conf[:, keep],
                                       [r.cams[i] for i in keep]))
    return rows


def _truth_row(section: str, est: runs.Estimate, r, uv, conf, cams) -> dict:
    if est.X is None:
        return _row(section, est)
    mean, med = mm.reprojection_px(est.X, cams, uv, conf)
    legs = [i for i, n in enumerate(NAMES) if n[1:] in LEG_JOINTS]
    arms = [i for i in range(len(NAMES)) if i not in legs]
    return _row(section, est, **{"RMSE mm": mm.rmse_mm(est.X, r.joints),
                                 "RMSE legs mm": mm.rmse_mm(est.X[:, legs], r.joints[:, legs]),
                                 "RMSE upper mm": mm.rmse_mm(est.X[:, arms], r.joints[:, arms]),
                                 "bone CV %": _pct(mm.bone_cv(est.X, NAMES, kt.BONES)),
                                 "complete %": _pct(mm.complete(est.X)),
                                 "reproj px": mean, "reproj med px": med})


def all_rows(quick: bool = False) -> list:
    """Every row: the real session's, then each truth take's (quick: one short take)."""
    out = real_rows(quick)
    if truth.available():
        for take in truth.TAKES:
            if not quick or take.name in QUICK_TAKES:
                out += truth_rows(take.name, quick)
    return out


def main(quick: bool = False) -> list:
    """The rows, with the issue's targets printed under them (MET / NOT MET / NOT MEASURED)."""
    out = all_rows(quick)
    print("\n".join(target_lines(out)))
    return out
