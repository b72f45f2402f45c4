"""Real-data benchmark: track real recordings rendered into cameras and compare with the real 3D.

For each trial of ../shared/data/mocap that a packaged real marker-set model fits:
1. subject parameters (lengths, marker offsets) are fitted to labelled 3D frames with
   gamodel.fit.fit_3d (what ``gamodel fit-model`` does) and the per-marker residuals kept;
2. the trial is rendered (gamodel.render) into a 3-camera ring fitted to the subject and into
   the shared real 4-camera Qualisys rig (the subject moved into that rig's volume by a rigid
   placement: rotation about Z to line the walk up with the rig's long axis, then a shift of the
   trajectory's centre to the point nearest every camera's optical axis, height unchanged), with
   0.7 px noise, P_D0 0.95, 1 false alarm per camera per frame, limb capsule occlusion, and the
   recording's other markers as unlabelled clutter;
3. the tracker (gamodel.track.pipeline.Tracker, EKF, the paper's multi-camera association) runs
   on the unlabelled detections, started either by its own initialiser (when gamodel.track.init
   exists) or from the pose fitted to the first frame's labelled 3D markers;
4. estimates are compared with the real markers: the model's markers ("track"), the markers
   triangulated from the detections the tracker assigned to them, model-filled where fewer than
   two cameras were assigned ("track+dlt"), and the oracle (gamodel.oracle: triangulated from the
   truly associated detections, which the tracker never sees).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gamodel import fit, oracle, render
from gamodel.evaluate import swap_runs
from gamodel.sim.detections import SimSettings

SHARED = Path(__file__).resolve().parents[2].parent / "shared" / "data"
RIG = "calib/pose2sim_demo_Calib_qualisys.toml"
SETTINGS = SimSettings(noise_px=0.7, p_detect=0.95, false_alarms=1.0, merge_px=2.0)
LEG_CAPSULES = ("{s}FWT-{s}KNE:0.06,{s}KNE-{s}ANK:0.045,{s}HEE-{s}TOE:0.03")


@dataclass(frozen=True)
class Trial:
    """A recording and the model that tracks it. frames: evaluated window; fit_frames: labelled
    frames for the subject fit (start, stop, step)."""

    name: str
    file: str
    model: str
    frames: tuple
    fit_frames: tuple
    capsules: str
    up: str = "z"
    markers: tuple = ()  # (model name, recording label) pairs; () = model names are the labels
    notes: str = ""


BTS_LABELS = {"SACR": "sacrum", "RASI": "r asis", "LASI": "l asis",
              **{f"{S}{k}": v.format(s=s, S=S) for S, s in (("R", "r"), ("L", "l")) for k, v in (
                  ("KNE", "{s} knee 1"), ("KNB", "{s} bar 1"), ("TTU", "{S}ATT"), ("SC1", "SC{S}1"),
                  ("SC2", "SC{S}2"), ("SHB", "{s} bar 2"), ("HEE", "{s} heel"), ("MET", "{s} met"))}}

TRIALS = (
    Trial("hdm05_walk", "mocap/HDM05_mm_01-02_03_locomotion.c3d", "hdm05_lower", (3240, 3990),
          (3240, 3990, 15), ",".join(LEG_CAPSULES.format(s=s) for s in "LR"),
          notes="upright walking with a turn; subject fitted on every 15th frame of the window"),
    Trial("bts_walk", "mocap/BTS_gait_walk.c3d", "pig_lower", (360, 600), (360, 600, 8),
          "RASI-RKNE:0.06,RKNE-RSHB:0.045,RHEE-RMET:0.03,LASI-LKNE:0.06,LKNE-LSHB:0.045,"
          "LHEE-LMET:0.03", up="y", markers=tuple(BTS_LABELS.items()),
          notes="Y-up file; the window where the walkway's cameras saw the subject (gaps remain)"),
    Trial("vicon_upper_limb", "mocap/ezc3d_Vicon_upperlimb.c3d", "upper_limb", (0, 580),
          (0, 580, 20), "ACRO_tip-EPICl:0.045,EPICl-STYLr:0.035,STYLr-INDEX:0.025,T1-T10:0.06",
          notes="seated reaching; subject fitted on every 20th frame of the same trial"),
)

# Not in the default table: 26 markers in tight 4-marker clusters make the association slow
# (3-4 frames/s here) and fragile; run with main(extra=True) or bench/realdata.py --extra.
EXTRA_TRIALS = (
    Trial("c3dorg_walk", "mocap/c3dorg_Sample01_Eb015pi_walk.c3d", "cluster_lower", (0, 450),
          (0, 450, 15), "RTH1-RTH4:0.06,RSK1-RSK4:0.05,LTH1-LTH4:0.06,LSK1-LSK4:0.05",
          notes="c3d.org Sample01: 4-marker clusters per segment, 50 Hz"),
)


@dataclass
class Run:
    """One trial in one rig: the rendered case and every estimate (T, N, 3) metres."""

    trial: Trial
    rig: str
    case: object
    estimates: dict = field(default_factory=dict)
    assign: np.ndarray | None = None
    lost: int = 0
    fps: float = float("nan")
    init: str = ""
    show_oracle: bool = True  # the oracle does not depend on the start: one row per rig


# ----------------------------------------------------------------------------- data and subject

def load_trial(trial: Trial, root: Path = SHARED):
    """(labels, points (T, N, 3) m, fps, up, marker pairs) of a trial."""
    from gamodel.spec import load_model
    labels, points, fps, up = render.load_recording(root / trial.file, trial.up)
    names = load_model(trial.model).marker_names
    mapping = dict(trial.markers)
    pairs = [(n, mapping.get(n, n)) for n in names]
    return labels, points, fps, up, pairs


def labelled(labels, points, pairs) -> np.ndarray:
    """(T, N, 3) recording points of the model's markers, in model marker order."""
    return points[:, [render.resolve_label(labels, lab) for _, lab in pairs]]


def fit_subject(module, X: np.ndarray, max_nfev: int = 80):
    """Subject parameters from labelled 3D frames X (T, N, 3) (robust loss)."""
    return fit.fit_3d(module, X, loss="soft_l1", max_nfev=max_nfev)


def module_for(trial: Trial):
    from gamodel import model
    from gamodel.spec import standard_model_path
    return model.load(standard_model_path(trial.model))


# ----------------------------------------------------------------------------- rigs

def rig_centre(cams) -> np.ndarray:
    """The point nearest (least squares) to every camera's optical axis."""
    A, b = np.zeros((3, 3)), np.zeros(3)
    for c in cams:
        d = c.R[2]
        P = np.eye(3) - np.outer(d, d)
        A, b = A + P, b + P @ c.centre
    return np.linalg.solve(A, b)


def placement_for(cams, W: np.ndarray) -> render.Placement:
    """Rotation about Z lining the trajectory's main horizontal direction up with X, then the
    horizontal shift of its bounding-box centre onto the rig centre (height unchanged)."""
    P = W.reshape(-1, 3)
    P = P[np.isfinite(P).all(axis=1)]
    xy = P[:, :2] - P[:, :2].mean(axis=0)
    _, _, vt = np.linalg.svd(xy, full_matrices=False)
    angle = -np.degrees(np.arctan2(vt[0, 1], vt[0, 0]))
    rotated = render.Placement(angle).apply(P)
    mid = (rotated.min(axis=0) + rotated.max(axis=0)) / 2
    target = rig_centre(cams)
    return render.Placement(float(angle), (float(target[0] - mid[0]), float(target[1] - mid[1]), 0.0))


def render_trial(trial, data, rig: str, frames, seed: int = 0):
    from gamodel.camera import load_calibration
    labels, points, fps, up, pairs = data
    kw = dict(clutter="rest", capsules=render.parse_capsules(trial.capsules), settings=SETTINGS,
              seed=seed, frames=frames, up=up, source=trial.file)
    if rig == "ring3":
        return render.render(labels, points, fps, pairs, ring=3, **kw)
    cams = load_calibration(SHARED / RIG)
    W = render.to_world(labelled(labels, points, pairs)[frames[0]:frames[1]], up)
    return render.render(labels, points, fps, pairs, cams=cams,
                         placement=placement_for(cams, W), **kw)


# ----------------------------------------------------------------------------- tracking

def start_state(module, X: np.ndarray, p, fps: float):
    """(q, q_dot) fitted to the first two frames' labelled markers X (>= 2, N, 3)."""
    q0, _ = fit.multistart_pose_3d(module, X[0], p, seed=0)
    q0, _ = fit.fit_pose_3d(module, X[0], q0, p)
    q1, _ = fit.fit_pose_3d(module, X[1], q0, p)
    return q0, (q1 - q0) * fps


STARTS = ("own", "given")  # the tracker's own initialiser; the pose of the labelled first frame


def track(module, case, p, start: str = "own"):
    """Run the tracker on a rendered case, started by its own initialiser (``"own"``, when
    gamodel.track.init exists) or from the pose fitted to the first two frames' labelled
    markers (``"given"``). Returns (result, RTS-smoothed result, how it was started)."""
    from gamodel.track.outputs import smooth
    from gamodel.track.pipeline import Tracker, TrackerConfig
    cfg = TrackerConfig(fit_lengths=False, pd0=0.95, keep_covariances=True)
    tracker = Tracker(module, case.cams, case.fps, cfg, p=p)
    try:
        if start == "own":
            import gamodel.track.init  # noqa: F401
            return _finish(tracker, tracker.run(case.detections), "own", smooth)
    except ImportError:
        pass
    init = start_state(module, case.markers_true, p, case.fps)
    return _finish(tracker, tracker.run(case.detections, init_state=init), "given", smooth)


def _finish(tracker, res, how, smooth):
    return res, smooth(res, tracker.pm.F), how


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


def model_markers(module, tr, p) -> np.ndarray:
    """(T, N, 3) model markers of a tracking result, NaN where the track was lost."""
    from gamodel.track.outputs import LOST
    ok = (tr.status != LOST) & np.isfinite(tr.x[:, :module.N_STATE]).all(axis=1)
    X = np.full((len(tr.x), module.N_MARKER, 3), np.nan)
    if ok.any():
        X[ok] = module.markers_batch(tr.x[ok, :module.N_STATE], p)
    return X


def estimates_for(module, case, tr, smoothed, p) -> dict:
    """The estimates of a run: model markers (filter, RTS smoother), tracker labels + DLT
    (model-filled where fewer than two cameras were assigned), and the oracle."""
    X_model = model_markers(module, tr, p)
    X_rts = model_markers(module, smoothed, p)
    lab = gap_fill(case, X_rts, tr.assign)
    res = case.result
    dlt = oracle.oracle_markers(case.cams, res.frame, res.camera, res.uv, lab, case.n_frames,
                                module.N_MARKER)
    good = np.isfinite(dlt.xyz).all(axis=2) & (dlt.residual_px < MAX_DLT_RESIDUAL_PX)
    hybrid = np.where(good[..., None], dlt.xyz, X_rts)
    res = case.result
    orc = oracle.oracle_markers(case.cams, res.frame, res.camera, res.uv, res.label,
                                case.n_frames, module.N_MARKER).xyz
    return {"track": X_model, "track+rts": X_rts, "track+dlt": hybrid, "oracle": orc}


MAX_DLT_RESIDUAL_PX = 2.5  # RMS reprojection residual above which a triangulation is not trusted
GAP_RADIUS_PX = 10.0       # how far from a marker's model projection a gap-filling detection may be


def gap_fill(case, X_ref: np.ndarray, assign: np.ndarray, radius: float = GAP_RADIUS_PX):
    """Per detection row, the tracker's marker label, plus for every marker the tracker assigned
    in fewer than two cameras the nearest detection (not assigned to another marker) within
    ``radius`` px of its projected model position X_ref (T, N, 3) in each camera. Uses no truth."""
    _, _, _, lab = assigned_rows(case, assign)
    offsets, res = _row_offsets(case.result), case.result
    need = ((assign >= 0).sum(axis=1) < 2) & np.isfinite(X_ref).all(axis=2)  # (T, N)
    t_idx, n_idx = np.nonzero(need)
    for m, cam in enumerate(case.cams):
        if not len(t_idx):
            break
        uv = cam.project(X_ref[t_idx, n_idx])
        for t, n, pred in zip(t_idx.tolist(), n_idx.tolist(), uv):
            dets, lo = res.detections[t][m], offsets[t, m]
            free = lab[lo:lo + len(dets)] < 0
            if not free.any() or assign[t, m, n] >= 0:
                continue
            d = np.where(free, np.linalg.norm(dets - pred, axis=1), np.inf)
            k = int(np.argmin(d))
            if d[k] < radius:
                lab[lo + k] = n
    return lab


# ----------------------------------------------------------------------------- metrics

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
    runs = swap_runs(f, c, names[case.result.label], names[est])
    true = case.result.label >= 0
    right = float((est[true] == case.result.label[true]).mean()) if true.any() else np.nan
    return len(runs), int(sum(r > 2 for r in runs)), right


def rows_for(run: Run, module) -> list[dict]:
    truth = run.case.markers_true
    orc_ok = np.isfinite(run.estimates["oracle"]).all(axis=2)
    n_sw, n_long, right = swaps(run.case, run.assign, module.MARKER_NAMES)
    rows = []
    for method, E in run.estimates.items():
        if method == "oracle" and not run.show_oracle:
            continue
        row = {"trial": run.trial.name, "rig": run.rig, "start": "-" if method == "oracle" else
               run.init, "method": method,
               **error_stats(E, truth, orc_ok), "swaps": "-", "sustained": "-", "lost": "-",
               "fps": "-", "assoc": "-"}
        if method != "oracle":
            row.update(swaps=n_sw, sustained=n_long, lost=run.lost, fps=f"{run.fps:.0f}",
                       assoc=f"{right:.4f}")
        rows.append(row)
    return rows


# ----------------------------------------------------------------------------- driver

def run_trial(trial: Trial, quick: bool = False, rigs=("ring3", "qualisys4"), log=print,
              starts=STARTS):
    """Fit the subject, then render + track + compare in each rig and for each way of starting
    the tracker. Returns (runs, fit result)."""
    module = module_for(trial)
    data = load_trial(trial)
    X_all = labelled(data[0], data[1], data[4])
    a, b, s = trial.fit_frames
    sub = fit_subject(module, render.to_world(X_all[a:b:s * (3 if quick else 1)], data[3]),
                      max_nfev=30 if quick else 80)
    log(f"{trial.name}: subject fit on {len(range(a, b, s))} frames, RMS {sub.rms:.2f} mm")
    frames = (trial.frames[0], trial.frames[0] + 240) if quick else trial.frames
    runs = []
    for rig in rigs:
        case = render_trial(trial, data, rig, frames)
        for start in starts:
            t0 = time.perf_counter()
            tr, smoothed, how = track(module, case, sub.p, start)
            fps = case.n_frames / (time.perf_counter() - t0)
            runs.append(Run(trial, rig, case, estimates_for(module, case, tr, smoothed, sub.p),
                            tr.assign, int((tr.status == 1).sum()), fps, how,
                            start == starts[-1]))
    return runs, sub


def rows(quick: bool = False) -> list[dict]:
    """Every table row (dicts) of every trial and rig, for ``gamodel bench``; [] without data."""
    if not (SHARED / "mocap").is_dir():
        return []
    out = []
    for trial in TRIALS:
        runs, _ = run_trial(trial, quick, log=lambda *_: None)
        module = module_for(trial)
        out += [row for run in runs for row in rows_for(run, module)]
    return out


def main(quick: bool = False, plots=None, extra: bool = False) -> int:
    """Print the real-data table (and the subject-fit residuals per marker) for every trial
    (``extra``: also EXTRA_TRIALS); with ``plots`` (a folder), also write the plots of the first
    trial's runs there."""
    if not (SHARED / "mocap").is_dir():
        print(f"real data not found at {SHARED}; nothing to do")
        return 0
    rows, notes = [], []
    for trial in TRIALS + (EXTRA_TRIALS if extra else ()):
        runs, sub = run_trial(trial, quick)
        module = module_for(trial)
        for run in runs:
            rows += rows_for(run, module)
            if plots is not None and trial is TRIALS[0] and run.init == "given":
                from gamodel.bench.realdata_report import plot_run
                plot_run(run, module, plots)
            c = run.case.counts
            notes.append(f"{trial.name}/{run.rig}: {run.case.n_frames} frames, {len(run.case.cams)} "
                         f"cameras, {len(run.case.clutter)} clutter markers, started from "
                         f"{run.init}; detections {c['true']} true, {c['clutter']} clutter, "
                         f"{c['false_alarms']} false alarms, {c['occluded']} occluded, "
                         f"{c['outside']} outside the image; placement rotate_z "
                         f"{run.case.placement.rotate_z_deg:.1f} deg, shift "
                         f"{np.round(run.case.placement.shift, 3).tolist()} m")
        per = ", ".join(f"{n} {e:.1f}" for n, e in zip(module.MARKER_NAMES, sub.per_marker))
        notes.append(f"{trial.name} subject fit RMS {sub.rms:.2f} mm; per marker (mm): {per}")
    from gamodel.bench.realdata_report import format_table
    print(format_table(rows))
    print("\n".join(notes))
    return 0


if __name__ == "__main__":
    import sys
    args = sys.argv[1:]
    raise SystemExit(main(quick="--quick" in args, extra="--extra" in args,
                          plots=args[args.index("--plots") + 1] if "--plots" in args else None))
