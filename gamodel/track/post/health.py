"""How well a run's model explains its detections: per-frame health and the warnings of a poor
fit (the wrong model for the data still tracks every frame, so "tracked" alone says nothing).

On simulated takes tracked with the right model, more than 98 % of the tracked (frame, marker)
pairs get a detection and the median per-pair normalised innovation (NIS, about 1-2 for a
model that fits) stays below 2; with the wrong model (two_legs on a golf swing of two_arms)
44 % get one and the median NIS is 9. The thresholds below sit between. The per-frame flags
(tracked / uncertain / lost) are gamodel.track.post.flags'; this module counts them.
"""

from __future__ import annotations

import numpy as np

from gamodel.track.post.outputs import LOST, UNCERTAIN, health_words, true_runs

MIN_ASSIGNED = 0.75  # tracked (frame, marker) pairs with a detection in at least one camera
MAX_NIS = 6.0        # median per-pair normalised innovation over the tracked frames
MAX_LOST = 0.2       # fraction of frames without an estimate
MAX_UNCERTAIN = 0.1  # fraction of frames flagged uncertain (gamodel.track.post.flags)


def per_frame(result) -> dict:
    """Per-frame health (T,) arrays: ``status`` (outputs.TRACKED / LOST / REINIT / BACKFILLED /
    UNCERTAIN: the flags of gamodel.track.post.flags),
    ``nis`` (mean per-pair normalised innovation, NaN without an update), ``markers_seen``
    (markers with a detection assigned in some camera) and ``views`` (assigned detections)."""
    assigned = np.asarray(result.assign) >= 0  # (T, M, N)
    return {"frame": np.asarray(result.frames), "status": np.asarray(result.status),
            "nis": np.asarray(result.nis, dtype=float),
            "markers_seen": assigned.any(axis=1).sum(axis=1), "views": assigned.sum(axis=(1, 2))}


MIN_MARKER_ASSIGNED = 0.5  # a marker with a detection in fewer of the tracked frames rests on the model


def unassigned_markers(result, names) -> dict:
    """{marker name: share of the tracked frames in which it had a detection assigned} of the
    markers below MIN_MARKER_ASSIGNED: their positions come from the model alone (a marker
    whose offset or segment the model gets wrong finds no detection, and a frame-level flag
    judged against the take's baseline cannot see it: HDM05's RSHN, 5 cm off all take long)."""
    ok = np.asarray(result.status) != LOST
    if not ok.any() or names is None:
        return {}
    seen = (np.asarray(result.assign)[ok] >= 0).any(axis=1).mean(axis=0)  # (N,)
    return {str(n): round(float(f), 3) for n, f in zip(names, seen) if f < MIN_MARKER_ASSIGNED}


def summary(result, det=None, fps: float | None = None, names=None) -> dict:
    """report.json's ``health``: the fractions and the median NIS above, ``frames`` (counts of
    the flags tracked / uncertain / lost), ``uncertain_frames`` and ``lost_frames`` ([first,
    last] inclusive ranges), ``unassigned_markers`` (with the marker ``names``:
    :func:`unassigned_markers`), with the detections ``det`` and ``fps`` also ``cameras`` (dark
    cameras and false-alarm bursts, gamodel.track.post.cameras), and ``warnings`` (one sentence
    each, empty when the model fits and every camera behaved)."""
    h = per_frame(result)
    ok = h["status"] != LOST
    n_markers = np.asarray(result.assign).shape[2]
    out = {"lost_fraction": float(1.0 - ok.mean()) if len(ok) else 0.0,
           "assigned_fraction": _ratio(h["markers_seen"][ok].sum(), ok.sum() * n_markers),
           "views_per_marker": _ratio(h["views"][ok].sum(), ok.sum() * n_markers),
           "nis_median": _median(h["nis"][ok])}
    out.update(flag_counts(h["status"]))
    out["unassigned_markers"] = unassigned_markers(result, names)
    out["warnings"] = warnings(out)
    if det is not None and fps:
        from gamodel.track.post import cameras
        out["cameras"] = cameras.events(result, det, fps)
        out["warnings"] += cameras.warnings(out["cameras"])
    return out


def flag_counts(status: np.ndarray) -> dict:
    """The per-frame flags of a status history (T,) as report.json gives them."""
    words = health_words(status)
    return {"frames": {w: int((words == w).sum()) for w in ("tracked", "uncertain", "lost")},
            "uncertain_frames": [[lo, hi - 1] for lo, hi in true_runs(status == UNCERTAIN)],
            "lost_frames": [[lo, hi - 1] for lo, hi in true_runs(status == LOST)]}


def _ratio(a, b) -> float | None:
    return float(a) / float(b) if b else None


def _median(x: np.ndarray) -> float | None:
    x = x[np.isfinite(x)]
    return float(np.median(x)) if len(x) else None


def warnings(h: dict) -> list:
    """The poor-fit warnings of a health summary."""
    out, hint = [], ("the model may not match the data (another model, marker set or subject; "
                     "the calibration; --fps)")
    if h["assigned_fraction"] is not None and h["assigned_fraction"] < MIN_ASSIGNED:
        out.append(f"only {h['assigned_fraction']:.0%} of the tracked marker positions had a "
                   f"detection assigned (expected > {MIN_ASSIGNED:.0%}): {hint}")
    if h["nis_median"] is not None and h["nis_median"] > MAX_NIS:
        out.append(f"the detections sit far from the model's markers (median normalised "
                   f"innovation {h['nis_median']:.1f}, expected < {MAX_NIS:g}): {hint}")
    unc, n = (h.get("frames") or {}).get("uncertain", 0), sum((h.get("frames") or {}).values())
    if n and unc > MAX_UNCERTAIN * n:
        out.append(f"{unc} of {n} frames are flagged uncertain: the estimate does not explain "
                   f"the detections there (markers.csv's health column)")
    for name, share in (h.get("unassigned_markers") or {}).items():
        out.append(f"marker {name} had a detection in only {share:.0%} of the tracked frames: "
                   f"its position rests on the model alone there (its offset or segment may "
                   f"not fit this subject; markers_refined.csv has no detection to correct it)")
    if h["lost_fraction"] > MAX_LOST:
        out.append(f"{h['lost_fraction']:.0%} of the frames were lost (no estimate): {hint}")
    return out
