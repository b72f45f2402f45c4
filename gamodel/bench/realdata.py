"""Real-data benchmark: track real recordings rendered into cameras and compare with the real 3D.

For each trial of ../shared/data/mocap that a packaged real marker-set model fits:
1. subject parameters (lengths, marker offsets) are fitted to labelled 3D frames with
   gamodel.fitting.fit.fit_3d (what ``gamodel fit-model`` does: up to 60 frames spread evenly over the
   fit range among those with >= 60 % of the markers, soft_l1) on frames that are NOT evaluated
   (held out):
   - HDM05 (window 3240-3990, upright walking with a turn): the earlier upright walk of the same
     recording, frames 1880-2150 (the part before is marching in place and standing, the part
     after a crouched walk; a fit on those transfers badly: soft-tissue offsets depend on the
     motion);
   - BTS (360-600) and the upper limb (0-580) have no other part of the same motion and
     quality, so each window is split in two halves: the subject is fitted on one half and the
     other half is tracked and evaluated, both ways (two folds). The main table pools the two
     folds (errors over all frames, swaps and lost frames summed); a second table gives each
     fold;
   ``main(same_window=True)`` (``--same-window``) restores the old, optimistic fit on every n-th
   frame of the evaluated window itself, for comparison only;
2. the trial is rendered (gamodel.data.render) into a 3-camera ring fitted to the subject and into
   the shared real 4-camera Qualisys rig (the subject moved into that rig's volume by a rigid
   placement: rotation about Z to line the walk up with the rig's long axis, then a shift of the
   trajectory's centre to the point nearest every camera's optical axis, height unchanged), with
   0.7 px noise, P_D0 0.95, 1 false alarm per camera per frame, limb capsule occlusion, and the
   recording's other markers as unlabelled clutter; cameras and placement come from the whole
   window, so both folds see the same rig;
3. the tracker (gamodel.track.tracker.Tracker, EKF, the paper's multi-camera association) runs
   on the unlabelled detections, started (STARTS) by its own initialiser with the labelled
   subject parameters ("own"), from the pose fitted to the first frames' labelled 3D markers
   ("given"), or without any labelled data: the own initialiser fitting the lengths on its
   10-frame window ("own-fit", one pass) followed by the longer-span refit from the tracker's
   own 2D associations and a second pass ("own+refit", gamodel.track.post.refit.track_two_pass over
   the whole take);
4. estimates are compared with the real markers: the model's markers ("track", and
   "track+rts" after the RTS smoother), the detections the tracker assigned to each marker
   fused with the smoothed model marker ("refined": gamodel.track.post.refine, what
   ``gamodel track --smooth`` writes as markers_refined.csv), and the oracle (gamodel.data.oracle:
   triangulated from the truly associated detections, which the tracker never sees). Swaps
   count a merged detection (two markers' images within merge_px) given to any of its members
   as right (SimResult.members).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gamodel.fitting import fit
from gamodel.data import oracle, render
from gamodel.bench.realdata_metrics import (  # noqa: F401
    assigned_rows,
    error_stats,
    pooled,
    rows_for,
    swaps,
)
from gamodel.bench.realdata_trials import (  # noqa: F401
    BTS_LABELS,
    EXTRA_TRIALS,
    LEG_CAPSULES,
    TRIALS,
    Trial,
)
from gamodel.data.sim.detections import SimSettings

SHARED = Path(__file__).resolve().parents[2].parent / "shared" / "data"
RIG = "calib/pose2sim_demo_Calib_qualisys.toml"
SETTINGS = SimSettings(noise_px=0.7, p_detect=0.95, false_alarms=1.0, merge_px=2.0)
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
    part: str = ""            # "held-out", "fold 1/2", "fold 2/2" or "same" (subject fit scheme)
    p: np.ndarray | None = None  # subject parameters the estimates use
    refit: dict | None = None    # own+refit: the refit's summary (gamodel.track.post.refit)


# ----------------------------------------------------------------------------- data and subject

def load_trial(trial: Trial, root: Path = SHARED):
    """(labels, points (T, N, 3) m, fps, up, marker pairs) of a trial."""
    from gamodel.kinematics.parse import load_model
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


FIT_MAX_FRAMES = 60   # labelled frames per held-out subject fit, spread evenly (as fit-model)
FIT_MIN_PRESENT = 0.6  # ... among the frames with at least this fraction of the markers


def fit_frame_indices(X: np.ndarray, a: int, b: int, n: int = FIT_MAX_FRAMES) -> np.ndarray:
    """Up to n recording frames spread evenly over [a, b) among those with >= 60 % of the
    markers present (X (T, N, 3), NaN gaps)."""
    cand = np.arange(a, b)[np.isfinite(X[a:b]).all(axis=2).mean(axis=1) >= FIT_MIN_PRESENT]
    if len(cand) <= n:
        return cand
    return cand[np.unique(np.round(np.linspace(0, len(cand) - 1, n)).astype(int))]


def eval_parts(trial: Trial, X: np.ndarray, quick: bool = False, same_window: bool = False):
    """[(part, evaluated frames (a, b), labelled frame indices of its subject fit)]: the held-out
    schemes of the module docstring (a disjoint labelled range, or two folds of the window), or
    with ``same_window`` the old fit on every ``same_step``-th frame of the evaluated window."""
    a, b = trial.frames
    b = min(b, a + 240) if quick else b
    n = 20 if quick else FIT_MAX_FRAMES
    if same_window:
        return [("same", (a, b), np.arange(*trial.frames, trial.same_step * (3 if quick else 1)))]
    if trial.fit_frames:
        fa, fb = trial.fit_frames
        if fa < trial.frames[1] and trial.frames[0] < fb:
            raise ValueError(f"{trial.name}: fit frames {trial.fit_frames} overlap the window")
        return [("held-out", (a, b), fit_frame_indices(X, fa, fb, n))]
    m = (a + b) // 2
    return [("fold 1/2", (a, m), fit_frame_indices(X, m, b, n)),
            ("fold 2/2", (m, b), fit_frame_indices(X, a, m, n))]


def module_for(trial: Trial):
    from gamodel.runtime import loader as model
    from gamodel.kinematics.spec import standard_model_path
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


def render_trial(trial, data, rig: str, frames, seed: int = 0, place=None):
    """Render frames (a, b) of a trial into ``rig``. The cameras (ring3: aimed at, qualisys4: the
    subject placed by) come from the frames ``place`` (default: ``frames``), so the folds of a
    window see the same cameras and placement."""
    from gamodel.vision.camera import load_calibration
    labels, points, fps, up, pairs = data
    kw = {"clutter": "rest", "capsules": render.parse_capsules(trial.capsules),
          "settings": SETTINGS, "seed": seed, "frames": frames, "up": up, "source": trial.file}
    pa, pb = place or frames
    W = render.to_world(labelled(labels, points, pairs)[pa:pb], up)
    if rig == "ring3":
        return render.render(labels, points, fps, pairs, cams=render.auto_ring(W, 3)[0], **kw)
    cams = load_calibration(SHARED / RIG)
    return render.render(labels, points, fps, pairs, cams=cams,
                         placement=placement_for(cams, W), **kw)


# ----------------------------------------------------------------------------- tracking

def start_state(module, X: np.ndarray, p, fps: float):
    """(q, q_dot) fitted to the first two frames' labelled markers X (>= 2, N, 3)."""
    q0, _ = fit.multistart_pose_3d(module, X[0], p, seed=0)
    q0, _ = fit.fit_pose_3d(module, X[0], q0, p)
    q1, _ = fit.fit_pose_3d(module, X[1], q0, p)
    return q0, (q1 - q0) * fps


# own: the tracker's own initialiser with the labelled subject parameters; own+refit: the own
# initialiser fitting the lengths at start-up (TrackerConfig startup.fit_lengths), then the longer-span
# refit from the tracker's own 2D associations over the whole take and a second pass
# (gamodel.track.post.refit.track_two_pass); its first pass is reported as "own-fit" (the one-pass
# default of the tracker before the refit); given: the pose of the labelled first frames.
# own-fit and own+refit use no labelled data at all.
STARTS = ("own", "own+refit", "given")
REFIT = None  # gamodel.track.post.refit.RefitSettings of own+refit; None: the whole take (span 0)
SOFT_TISSUE_TAU = 1.0  # s, correlation time of the marker displacements (Trial.soft_tissue)


def track(module, case, p, start: str = "own", soft_tissue: float = 0.0):
    """Run the tracker on a rendered case (see STARTS). Returns [(result, RTS-smoothed result,
    how it was started, the subject parameters it used, the refit's summary or None)]: one
    entry, two for own+refit (its first pass as "own-fit", then the second pass). soft_tissue:
    marker-displacement std (m; 0: off)."""
    from gamodel.track.post.outputs import smooth
    from gamodel.track.tracker import Tracker, TrackerConfig
    cfg = TrackerConfig().replace({"startup.fit_lengths": start == "own+refit",
                                   "occlusion.pd0": 0.95, "outputs.keep_covariances": True,
                                   "motion.soft_tissue_sd": soft_tissue,
                                   "motion.soft_tissue_tau": SOFT_TISSUE_TAU})
    if start == "own+refit":
        from gamodel.track.post.refit import RefitSettings, track_two_pass
        res, p2, info = track_two_pass(module, case.cams, case.detections, case.fps, cfg,
                                       REFIT or RefitSettings(span=0))
        pm = info["tracker"].pm
        summary = {k: v for k, v in info.items() if k not in ("first", "tracker", "frames")}
        first = info["first"]
        sm = smooth(first, pm)
        out = [(first, sm, "own-fit", np.asarray(first.p, float), None)]
        # refit skipped (too few tracked frames): own+refit is the first pass itself
        out.append((res, sm if first is res else smooth(res, pm), start, p2, summary))
        return out
    tracker = Tracker(module, case.cams, case.fps, cfg, p=p)
    if start == "own":
        res = tracker.run(case.detections)
    else:
        res = tracker.run(case.detections, init_state=start_state(module, case.markers_true, p,
                                                                 case.fps))
    return [(res, smooth(res, tracker.pm), start, np.asarray(res.p, float), None)]


def estimates_for(module, case, tr, smoothed) -> dict:
    """The estimates of a run: model markers (filter, RTS smoother; with their displacements,
    NaN where lost), the refined markers (assigned detections fused with the smoothed model,
    gamodel.track.post.refine) and the oracle."""
    from gamodel.track.post.outputs import marker_positions
    from gamodel.track.post.refine import triangulated_markers
    X_model = marker_positions(module, tr, backend=module)
    X_rts = marker_positions(module, smoothed, backend=module)
    refined = triangulated_markers(case.cams, case.detections, tr.assign, X_rts,
                                   sigma_px=float(module.MEASUREMENT_NOISE_PX)).xyz
    res = case.result
    orc = oracle.oracle_markers(case.cams, res.frame, res.camera, res.uv, res.label,
                                case.n_frames, module.N_MARKER).xyz
    return {"track": X_model, "track+rts": X_rts, "refined": refined, "oracle": orc}


# ----------------------------------------------------------------------------- driver

def run_trial(trial: Trial, quick: bool = False, rigs=("ring3", "qualisys4"), log=print,
              starts=STARTS, same_window: bool = False):
    """Fit the subject (held out from the evaluated frames, see the module docstring), then
    render + track + compare in each rig and for each way of starting the tracker. Returns
    (runs, [(part, subject FitResult, fit frame indices)])."""
    module = module_for(trial)
    data = load_trial(trial)
    X_all = render.to_world(labelled(data[0], data[1], data[4]), data[3])
    runs, subs = [], []
    for part, frames, idx in eval_parts(trial, X_all, quick, same_window):
        sub = fit_subject(module, X_all[idx], max_nfev=30 if quick else 80)
        subs.append((part, sub, idx))
        log(f"{trial.name} {part}: subject fit on {len(idx)} frames {idx[0]}-{idx[-1]}, RMS "
            f"{sub.rms:.2f} mm; evaluated {frames[0]}-{frames[1]}")
        place = (trial.frames[0], min(trial.frames[1], trial.frames[0] + 240) if quick else
                 trial.frames[1])
        for rig in rigs:
            case = render_trial(trial, data, rig, frames, place=place)
            for start in starts:
                t0 = time.perf_counter()
                out = track(module, case, sub.p, start, trial.soft_tissue)
                wall = time.perf_counter() - t0
                for tr, smoothed, how, p, refit in out:
                    # own-fit: the first pass's own time; own+refit: both passes and the refit
                    sec = tr.timings.get("total", wall) if how == "own-fit" else wall
                    runs.append(Run(trial, rig, case, estimates_for(module, case, tr, smoothed),
                                    tr.assign, int((tr.status == 1).sum()),
                                    case.n_frames / sec, how, start == starts[-1], part, p,
                                    refit))
    return runs, subs


def setup_rows(trial: Trial, runs, subs) -> list[dict]:
    """What a trial's rows were measured on: each subject fit (``kind`` subject) and each rig's
    placement of the subject (``kind`` placement); the result rows have no ``kind``."""
    out = [{"kind": "subject", "trial": trial.name, "part": part, "fit frames": len(idx),
            "first": int(idx[0]), "last": int(idx[-1]), "RMS mm": float(sub.rms)}
           for part, sub, idx in subs]
    seen = {}
    for run in runs:
        seen.setdefault(run.rig, run.case.placement)
    out += [{"kind": "placement", "trial": trial.name, "rig": rig, "rotate_z deg": pl.rotate_z_deg,
             "shift m": [float(x) for x in pl.shift]} for rig, pl in seen.items()]
    return out


def rows(quick: bool = False) -> list[dict]:
    """Every table row (dicts) of every trial and rig, for ``gamodel bench``, then the setup rows
    (setup_rows); [] without data."""
    if not (SHARED / "mocap").is_dir():
        return []
    out, setup = [], []
    for trial in TRIALS:
        runs, subs = run_trial(trial, quick, log=lambda *_: None)
        module = module_for(trial)
        out += [row for group in pooled(runs) for row in rows_for(group, module)]
        setup += setup_rows(trial, runs, subs)
    return out + setup


def main(quick: bool = False, plots=None, extra: bool = False, same_window: bool = False) -> int:
    """Print the real-data table (folds pooled), the per-fold table, the summary against the
    targets and notes (subject fits, refits) for every trial (``extra``: also EXTRA_TRIALS;
    ``same_window``: the old subject fit on the evaluated window); with ``plots`` (a folder),
    also write the plots of the first trial's runs there."""
    if not (SHARED / "mocap").is_dir():
        print(f"real data not found at {SHARED}; nothing to do")
        return 0
    from gamodel.bench.realdata_report import format_table, format_targets, run_note
    table, folds, notes = [], [], []
    for trial in TRIALS + (EXTRA_TRIALS if extra else ()):
        runs, subs = run_trial(trial, quick, same_window=same_window)
        module = module_for(trial)
        for group in pooled(runs):
            table += rows_for(group, module)
            if len(group) > 1:
                folds += [r for run in group for r in rows_for(run, module)
                          if r["method"] in ("track", "refined", "oracle")]
        for run in runs:
            if plots is not None and trial is TRIALS[0] and run.init == "given":
                from gamodel.bench.realdata_report import plot_run
                plot_run(run, module, plots)
            notes.append(run_note(run))
        for part, sub, idx in subs:
            per = ", ".join(f"{n} {e:.1f}" for n, e in zip(module.MARKER_NAMES, sub.per_marker))
            notes.append(f"{trial.name} {part} subject fit on {len(idx)} frames ({idx[0]}-"
                         f"{idx[-1]}) RMS {sub.rms:.2f} mm; per marker (mm): {per}")
    print(format_table(table))
    if folds:
        print("\nPer fold (subject fitted on the other half of the window):")
        print(format_table(folds))
    print("\nAgainst the targets (refined RMSE@orc / oracle RMSE; coverage (oracle); "
          "sustained swaps):")
    print(format_targets(table))
    print()
    print("\n".join(notes))
    return 0


if __name__ == "__main__":
    import sys
    args = sys.argv[1:]
    raise SystemExit(main(quick="--quick" in args, extra="--extra" in args,
                          same_window="--same-window" in args,
                          plots=args[args.index("--plots") + 1] if "--plots" in args else None))
