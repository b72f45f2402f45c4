"""Accuracy of a tracking run against simulated (or otherwise known) truth.

Inputs are run folders (docs/formats.md): the truth folder holds truth.csv and truth_assoc.csv
(gamodel simulate), the estimate folder markers.csv, associations.csv and report.json
(gamodel track). Metrics:

- marker error: Euclidean distance (mm) between estimated and true marker positions over every
  frame and marker both have: RMSE, median, 95th percentile, max;
- coverage: fraction of true (frame, marker) positions that have an estimate;
- association accuracy: over every true detection (truth marker not empty), the fraction the
  tracker gave the right marker; also the fraction it missed (no marker), and of the false
  alarms the fraction accepted as a marker;
- identity swaps: per camera and true marker, maximal runs of consecutive frames in which that
  marker's detection was given another marker's name; count and durations (frames);
- health flags (markers.csv's ``health`` column, gamodel.track.post.flags): a frame is *bad*
  when its error (RMS over its markers) exceeds BAD_MM; ``silent_frames`` are the bad frames
  flagged ``tracked``, ``flagged_good_frames`` the frames with an estimate within BAD_MM not
  flagged ``tracked`` (a lost frame has none to judge), ``frames_uncertain`` the frames
  flagged uncertain (absent for a markers.csv without the column);
- frames per second: from report.json.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gamodel import io
from gamodel.errors import InputError

BAD_MM = 30.0  # a frame whose error (RMS over its markers) exceeds this is bad (the benchmark's)


def marker_errors(truth: io.MarkerTable, est: io.MarkerTable) -> np.ndarray:
    """(T, N) distances in mm over the truth's frames and markers (NaN where either is missing)."""
    missing = [n for n in truth.names if n not in est.names]
    if missing:
        raise InputError(f"markers.csv lacks markers {missing[:5]} of truth.csv")
    cols = [est.names.index(n) for n in truth.names]
    E = np.full(truth.xyz.shape, np.nan)
    pos = np.searchsorted(est.frames, truth.frames)
    pos = np.minimum(pos, max(len(est.frames) - 1, 0))
    have = (len(est.frames) > 0) & (est.frames[pos] == truth.frames) if len(est.frames) else \
        np.zeros(len(truth.frames), dtype=bool)
    E[have] = est.xyz[pos[have]][:, cols]
    return 1000.0 * np.linalg.norm(E - truth.xyz, axis=-1)


def error_stats(err_mm: np.ndarray, truth_xyz: np.ndarray) -> dict:
    """RMSE / median / p95 / max (mm) of finite errors and coverage of the finite truth."""
    valid_truth = np.isfinite(truth_xyz).all(axis=-1)
    e = err_mm[np.isfinite(err_mm)]
    cov = float(e.size / max(int(valid_truth.sum()), 1))
    if e.size == 0:
        return {"rmse_mm": None, "median_mm": None, "p95_mm": None, "max_mm": None, "coverage": cov}
    return {"rmse_mm": float(np.sqrt(np.mean(e**2))), "median_mm": float(np.median(e)),
            "p95_mm": float(np.percentile(e, 95)), "max_mm": float(e.max()), "coverage": cov}


def _keys(a: io.Associations, cams: dict, width: int) -> np.ndarray:
    cam = np.array([cams.get(c, len(cams)) for c in a.camera], dtype=np.int64)
    return (a.frame.astype(np.int64) * (len(cams) + 1) + cam) * width + a.det_index


def match_associations(truth: io.Associations, est: io.Associations):
    """Per truth row: (true marker names, estimated marker names, '' where est has no row)."""
    cams = {c: i for i, c in enumerate(dict.fromkeys(truth.camera))}
    width = int(max(truth.det_index.max(initial=0), est.det_index.max(initial=0))) + 1
    kt, ke = _keys(truth, cams, width), _keys(est, cams, width)
    order = np.argsort(ke, kind="stable")
    pos = np.searchsorted(ke[order], kt)
    pos_c = np.minimum(pos, max(len(ke) - 1, 0))
    found = (pos < len(ke)) & (ke[order][pos_c] == kt) if len(ke) else np.zeros(len(kt), bool)
    est_marker = np.array([""] * len(kt), dtype=object)
    est_arr = np.array(est.marker, dtype=object)
    est_marker[found] = est_arr[order][pos_c[found]]
    return np.array(truth.marker, dtype=object), est_marker


def association_stats(true_m: np.ndarray, est_m: np.ndarray) -> dict:
    """Accuracy over true detections, miss rate, and false alarms accepted as markers."""
    real = true_m != ""
    n_real, n_fa = int(real.sum()), int((~real).sum())
    right = int((est_m[real] == true_m[real]).sum())
    missed = int((est_m[real] == "").sum())
    accepted = int((est_m[~real] != "").sum())
    return {"association_accuracy": right / n_real if n_real else None,
            "missed_fraction": missed / n_real if n_real else None,
            "wrong_marker_fraction": (n_real - right - missed) / n_real if n_real else None,
            "false_alarms": n_fa,
            "false_alarms_accepted": accepted / n_fa if n_fa else 0.0,
            "true_detections": n_real}


def swap_runs(frames: np.ndarray, cameras, true_m: np.ndarray, est_m: np.ndarray,
              also_right: np.ndarray | None = None) -> list:
    """Durations (frames) of identity swaps: per (camera, true marker), maximal runs of
    consecutive frames where its detection carried another marker's name. ``also_right``
    (rows,) bool: rows whose estimate is right although it is not the true label (a merged
    detection given to another of its members: it is that marker's image too)."""
    wrong = (true_m != "") & (est_m != "") & (est_m != true_m)
    if also_right is not None:
        wrong &= ~np.asarray(also_right, dtype=bool)
    if not wrong.any():
        return []
    groups: dict = {}
    for f, c, t in zip(frames[wrong].tolist(), np.asarray(cameras, dtype=object)[wrong], true_m[wrong]):
        groups.setdefault((c, t), set()).add(f)
    out = []
    for fs in groups.values():
        fs = np.array(sorted(fs))
        breaks = np.flatnonzero(np.diff(fs) > 1)
        starts = np.r_[0, breaks + 1]
        ends = np.r_[breaks, len(fs) - 1]
        out += (fs[ends] - fs[starts] + 1).tolist()
    return sorted(out, reverse=True)


def frame_health(path) -> dict:
    """{frame: tracked / uncertain / lost} from a markers.csv's ``health`` column ({} without
    one: a file written before the flags)."""
    import csv
    with open(path, newline="", encoding="utf-8") as fh:
        rows = csv.DictReader(fh)
        if io.HEALTH_COLUMN not in (rows.fieldnames or ()):
            return {}
        return {int(r["frame"]): r[io.HEALTH_COLUMN].strip() for r in rows}


def health_stats(err: np.ndarray, frames: np.ndarray, health: dict) -> dict:
    """Silent failures and flagged good frames (module docstring) of distances err (T, N) mm
    over the truth's frames (T,), given the flags ``health`` ({} gives nothing)."""
    if not health:
        return {}
    ok = np.isfinite(err)
    with np.errstate(invalid="ignore", divide="ignore"):
        e = np.sqrt((np.where(ok, err, 0.0) ** 2).sum(axis=1) / ok.sum(axis=1))
    words = np.array([health.get(int(f), "lost") for f in frames], dtype=object)
    bad, good = ok.any(axis=1) & (e > BAD_MM), ok.any(axis=1) & (e <= BAD_MM)
    return {"bad_frames": int(bad.sum()), "silent_frames": int((bad & (words == "tracked")).sum()),
            "flagged_good_frames": int((good & (words != "tracked")).sum()),
            "frames_uncertain": int((words == "uncertain").sum())}


def swap_stats(durations: list) -> dict:
    d = np.asarray(durations, dtype=int)
    return {"swaps": int(d.size), "swap_max_frames": int(d.max()) if d.size else 0,
            "swaps_over_2_frames": int((d > 2).sum()),
            "swap_mean_frames": float(d.mean()) if d.size else 0.0}


def _need(folder: Path, name: str) -> Path:
    path = folder / name
    if not path.is_file():
        raise InputError(f"missing {name}", file=str(folder))
    return path


def evaluate(truth_dir, est_dir) -> dict:
    """Every metric of an estimate folder against a truth folder (see the module docstring)."""
    truth_dir, est_dir = Path(truth_dir), Path(est_dir)
    truth = io.read_markers(_need(truth_dir, "truth.csv"))
    est = io.read_markers(_need(est_dir, "markers.csv"))
    err = marker_errors(truth, est)
    metrics = {"frames": int(len(truth.frames)), **error_stats(err, truth.xyz)}
    if (est_dir / "markers_refined.csv").is_file():  # gamodel track's fused markers
        refined = io.read_markers(est_dir / "markers_refined.csv")
        stats = error_stats(marker_errors(truth, refined), truth.xyz)
        metrics.update({f"refined_{k}": v for k, v in stats.items()})
    ta = io.read_associations(_need(truth_dir, "truth_assoc.csv"))
    ea = io.read_associations(_need(est_dir, "associations.csv"))
    true_m, est_m = match_associations(ta, ea)
    metrics.update(association_stats(true_m, est_m))
    metrics.update(swap_stats(swap_runs(ta.frame, ta.camera, true_m, est_m)))
    metrics.update(health_stats(err, truth.frames, frame_health(est_dir / "markers.csv")))
    report = est_dir / "report.json"
    rep = io.read_json(report) if report.is_file() else {}
    metrics["fps"] = rep.get("fps")
    metrics["reinitialised_frames"] = rep.get("reinitialised_frames", [])
    return metrics


ROWS = (("marker RMSE", "rmse_mm", "mm", 2), ("marker median", "median_mm", "mm", 2),
        ("marker p95", "p95_mm", "mm", 2), ("marker max", "max_mm", "mm", 1),
        ("refined RMSE", "refined_rmse_mm", "mm", 2), ("refined p95", "refined_p95_mm", "mm", 2),
        ("coverage", "coverage", "%", 2), ("association accuracy", "association_accuracy", "%", 3),
        ("missed detections", "missed_fraction", "%", 3),
        ("false alarms accepted", "false_alarms_accepted", "%", 3),
        ("identity swaps", "swaps", "", 0), ("longest swap", "swap_max_frames", "frames", 0),
        ("swaps > 2 frames", "swaps_over_2_frames", "", 0),
        ("frames > 30 mm", "bad_frames", "", 0), ("  flagged tracked", "silent_frames", "", 0),
        ("frames uncertain", "frames_uncertain", "", 0), ("frames per second", "fps", "", 0))


def format_table(metrics: dict) -> str:
    """Two-column text table of the main metrics."""
    lines = [f"{'metric':<24}{'value':>14}"]
    for label, key, unit, digits in ROWS:
        v = metrics.get(key)
        if v is None:
            text = "-"
        elif unit == "%":
            text = f"{100 * v:.{digits}f} %"
        else:
            text = f"{v:.{digits}f}" + (f" {unit}" if unit else "")
        lines.append(f"{label:<24}{text:>14}")
    return "\n".join(lines)
