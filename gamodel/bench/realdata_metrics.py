"""Metrics of the real-data benchmark (gamodel.bench.realdata): the tracker's labels per
detection row, marker error statistics against the real markers, identity swaps (merge-aware),
and the table rows of a run or of the pooled folds of one trial, rig and start."""

from __future__ import annotations

import numpy as np

from gamodel.evaluation.evaluate import swap_runs


def assigned_rows(case, assign: np.ndarray):
    """Detection rows (frame, camera, uv, model marker or -1) as the tracker labelled them."""
    res = case.result
    est = np.full(len(res.frame), -1, dtype=np.int64)
    offsets = _row_offsets(res)
    t, m, n = np.nonzero(assign >= 0)
    est[offsets[t, m] + assign[t, m, n]] = n
    return res.frame, res.camera, res.uv, est


def _row_offsets(res) -> np.ndarray:
    """(T, M) first row of each frame and camera in the flat, (frame, camera)-sorted arrays."""
    T, M = len(res.detections), len(res.detections[0]) if res.detections else 0
    sizes = np.array([[len(d) for d in row] for row in res.detections], dtype=np.int64)
    return np.concatenate([[0], np.cumsum(sizes.ravel())[:-1]]).reshape(T, M)


def error_stats(E: np.ndarray, truth: np.ndarray, common: np.ndarray | None = None) -> dict:
    """RMSE / median / p95 (mm) and coverage of estimates E against truth (T, N, 3); ``common``
    (T, N) bool restricts an extra RMSE to where the oracle also has an estimate."""
    have_truth = np.isfinite(truth).all(axis=2)
    d = np.linalg.norm(E - truth, axis=2) * 1e3
    ok = np.isfinite(d)
    e = d[ok]
    out = {"coverage": float(ok.sum() / max(have_truth.sum(), 1)),
           "rmse": float(np.sqrt(np.mean(e ** 2))) if e.size else np.nan,
           "median": float(np.median(e)) if e.size else np.nan,
           "p95": float(np.percentile(e, 95)) if e.size else np.nan}
    sel = ok & common if common is not None else ok
    out["rmse_common"] = float(np.sqrt(np.mean(d[sel] ** 2))) if sel.any() else np.nan
    return out


def swaps(case, assign: np.ndarray, names) -> tuple[int, int, float]:
    """(identity swaps, swaps lasting > 2 frames, fraction of true detections given the right
    marker) of the tracker's labels vs the truth labels."""
    f, c, _, est = assigned_rows(case, assign)
    names = np.array(list(names) + [""], dtype=object)
    members = case.result.members  # a merged detection is each member's image
    also = None if members is None else (est >= 0) & ((members >> np.maximum(est, 0)) & 1 > 0)
    runs = swap_runs(f, c, names[case.result.label], names[est], also)
    true = case.result.label >= 0
    right = float((est[true] == case.result.label[true]).mean()) if true.any() else np.nan
    return len(runs), int(sum(r > 2 for r in runs)), right


def rows_for(runs, module) -> list[dict]:
    """Table rows of one trial, rig and start: a Run, or the Runs of its folds, pooled (errors
    over the concatenated frames, swaps and lost frames summed, assoc weighted by the true
    detections, fps over the total time)."""
    runs = list(runs) if isinstance(runs, (list, tuple)) else [runs]
    r0 = runs[0]
    truth = np.concatenate([r.case.markers_true for r in runs])
    est = {k: np.concatenate([r.estimates[k] for r in runs]) for k in r0.estimates}
    orc_ok = np.isfinite(est["oracle"]).all(axis=2)
    sw = [swaps(r.case, r.assign, module.MARKER_NAMES) for r in runs]
    n_true = np.array([(r.case.result.label >= 0).sum() for r in runs], float)
    right = float(np.dot([x[2] for x in sw], n_true) / max(n_true.sum(), 1))
    n_frames = sum(r.case.n_frames for r in runs)
    fps = n_frames / sum(r.case.n_frames / r.fps for r in runs)
    name = r0.trial.name if len(runs) > 1 or r0.part in ("held-out", "same") else \
        f"{r0.trial.name} {r0.part[5:]}"
    rows = []
    for method, E in est.items():
        if method == "oracle" and not r0.show_oracle:
            continue
        row = {"trial": name, "rig": r0.rig, "start": "-" if method == "oracle" else r0.init,
               "method": method, **error_stats(E, truth, orc_ok), "swaps": "-",
               "sustained": "-", "lost": "-", "fps": "-", "assoc": "-"}
        if method != "oracle":
            row.update(swaps=sum(x[0] for x in sw), sustained=sum(x[1] for x in sw),
                       lost=sum(r.lost for r in runs), fps=f"{fps:.0f}", assoc=f"{right:.4f}")
        rows.append(row)
    return rows


def pooled(runs: list) -> list[list]:
    """Runs grouped by (trial, rig, start), in order: the folds of one group pool into one row set."""
    groups: dict = {}
    for r in runs:
        groups.setdefault((r.trial.name, r.rig, r.init), []).append(r)
    return list(groups.values())
