"""Metrics of the generalisation benchmark (gamodel.bench.generalisation): one run of a tracker
(or the labelled oracle) on one take, against the take's true 3D markers.

A frame's true error is the RMS over its markers of the distance between the estimate and the
true marker (only markers that have both). A frame is *bad* when that error exceeds BAD_MM. The
tracker *vouches* for a frame when it reports it (status TRACKED, REINIT or BACKFILLED, with an
estimate); a **silent failure** is a bad frame the tracker vouches for. A frame the tracker
flags (LOST, or UNCERTAIN: an estimate its health flags do not vouch for,
gamodel.track.post.flags) is not vouched for. A good frame (error <= BAD_MM, or, without an
estimate, one the oracle reconstructs within BAD_MM) that the tracker does not vouch for is
*flagged good*: the cost of a cautious health flag.

Every function takes plain arrays: estimates and truth (T, N, 3) metres with NaN gaps, the
tracker's per-frame status (T,) (gamodel.track.post.outputs: TRACKED, LOST, REINIT, BACKFILLED,
UNCERTAIN).
"""

from __future__ import annotations

import numpy as np

BAD_MM = 30.0  # a frame whose true 3D error (RMS over its markers) exceeds this is bad
LOST, UNCERTAIN = 1, 4  # gamodel.track.post.outputs.LOST, UNCERTAIN: flagged, not vouched
VOUCHED = (0, 2, 3)     # TRACKED, REINIT, BACKFILLED: any other status is flagged


def distances_mm(E: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """(T, N) distances in mm, NaN where the estimate or the truth is missing."""
    return np.linalg.norm(np.asarray(E, float) - np.asarray(truth, float), axis=2) * 1e3


def frame_error_mm(d: np.ndarray) -> np.ndarray:
    """(T,) RMS over each frame's finite distances d (T, N) mm; NaN for a frame without any."""
    ok = np.isfinite(d)
    n = ok.sum(axis=1)
    sq = np.where(ok, d, 0.0) ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n > 0, np.sqrt(sq.sum(axis=1) / np.maximum(n, 1)), np.nan)


def error_figures(d: np.ndarray, truth: np.ndarray) -> dict:
    """RMSE, p95 (mm) over every finite distance d (T, N) and coverage: the share of the true
    (frame, marker) positions (finite in ``truth`` (T, N, 3)) that have an estimate."""
    e = d[np.isfinite(d)]
    have = int(np.isfinite(truth).all(axis=2).sum())
    return {"RMSE mm": float(np.sqrt(np.mean(e ** 2))) if e.size else None,
            "p95 mm": float(np.percentile(e, 95)) if e.size else None,
            "coverage": float(e.size / have) if have else None}


def health_figures(d: np.ndarray, status: np.ndarray, d_oracle: np.ndarray) -> dict:
    """Bad, silent-failure and flagged-good frame counts (module docstring) of a run with
    distances d (T, N) mm and status (T,); d_oracle (T, N) the oracle's distances, which decide
    whether a frame without the tracker's estimate was a good one to report."""
    err, err_orc = frame_error_mm(d), frame_error_mm(d_oracle)
    vouched = np.isin(np.asarray(status), VOUCHED) & np.isfinite(err)
    bad = np.isfinite(err) & (err > BAD_MM)
    good = np.where(np.isfinite(err), err <= BAD_MM, np.isfinite(err_orc) & (err_orc <= BAD_MM))
    return {"bad frames": int(bad.sum()), "silent": int((bad & vouched).sum()),
            "flagged good": int((good & ~vouched).sum()), "good frames": int(good.sum()),
            "uncertain": int((np.asarray(status) == UNCERTAIN).sum()), "frames": int(len(err))}


def ratio(a, b):
    """a / b, None when either is missing or b is 0."""
    return None if a is None or b is None or not b else float(a) / float(b)


def pooled(errors: list, truths: list) -> dict:
    """error_figures over several runs at once (lists of (T, N) distances and (T, N, 3) truths)."""
    if not errors:
        return {"RMSE mm": None, "p95 mm": None, "coverage": None}
    d = np.concatenate([e.reshape(-1) for e in errors])[:, None]
    have = sum(int(np.isfinite(t).all(axis=2).sum()) for t in truths)
    out = error_figures(d, np.zeros((len(d), 1, 3)))
    out["coverage"] = float(np.isfinite(d).sum() / have) if have else None
    return out
