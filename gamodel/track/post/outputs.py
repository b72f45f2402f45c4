"""Run results: the per-frame histories of a tracking run and the run folder files.

``Recorder`` preallocates the histories; ``TrackResult`` is what ``Tracker.run`` returns;
``write_run`` writes markers.csv, state.csv, associations.csv and report.json (docs/formats.md)
through gamodel.io (atomic files inside an atomic run folder).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gamodel.track.post.flags import N_FEATURES

# Per-frame status. BACKFILLED: estimated by the backward pass before a start-up or
# re-initialisation (gamodel.track.startup.backfill); it counts as tracked everywhere (markers.csv,
# state.csv, evaluate, plots, report.json "frames_tracked") except as part of a forward segment.
# UNCERTAIN: an estimate the health flags (gamodel.track.post.health) do not vouch for; it keeps
# its values (and its place in a forward or backfilled run: TrackResult.origin).
TRACKED, LOST, REINIT, BACKFILLED, UNCERTAIN = 0, 1, 2, 3, 4
STATUS_NAMES = ("tracked", "lost", "reinit", "backfilled", "uncertain")  # indexed by status
HEALTH_NAMES = ("tracked", "lost", "tracked", "tracked", "uncertain")    # the health column


def health_words(status: np.ndarray) -> np.ndarray:
    """(T,) object array of tracked / uncertain / lost for a status history (T,)."""
    return np.array(HEALTH_NAMES, dtype=object)[np.asarray(status, dtype=np.int64)]


@dataclass
class TrackResult:
    """frames (T,), x (T, n_x) and std (T, n_x) (NaN when lost), assign (T, M, N) detection
    index or -1, status (T,) TRACKED / LOST / REINIT / BACKFILLED, nis (T,) mean per-pair
    normalised innovation, p (N_PARAM,) subject parameters, reinit_frames, timings (seconds per
    stage). ``covariances`` of a BACKFILLED frame k are the backward pass's, in forward
    coordinates: x_pred, P_pred predicted from frame k + 1 (not k - 1)."""

    frames: np.ndarray
    x: np.ndarray
    std: np.ndarray
    assign: np.ndarray
    status: np.ndarray
    nis: np.ndarray
    p: np.ndarray
    reinit_frames: list = field(default_factory=list)
    timings: dict = field(default_factory=dict)
    init_info: list = field(default_factory=list)
    covariances: dict | None = None  # {"P": (T,n,n), "x_pred": (T,n), "P_pred": (T,n,n)}
    samples: list | None = None
    n_disp: int = 0
    features: np.ndarray | None = None  # (T, flags.N_FEATURES) the health flags' evidence
    origin: np.ndarray | None = None  # (T,) status before the health flags (no UNCERTAIN)

    def run_status(self) -> np.ndarray:
        """(T,) how each estimate was made (TRACKED / LOST / REINIT / BACKFILLED): ``origin``,
        or ``status`` for a result without health flags."""
        return self.status if self.origin is None else self.origin

    def displacements(self) -> np.ndarray | None:
        """(T, N_MARKER, 3) estimated marker displacements (metres), None without them."""
        if not self.n_disp:
            return None
        return self.x[:, self.x.shape[1] - self.n_disp:].reshape(len(self.x), -1, 3)



class Recorder:
    """Preallocated per-frame histories of a run."""

    def __init__(self, T: int, n_x: int, M: int, N: int, keep_cov: bool):
        self.x = np.full((T, n_x), np.nan)
        self.std = np.full((T, n_x), np.nan)
        self.assign = np.full((T, M, N), -1, dtype=np.int32)
        self.status = np.full(T, LOST, dtype=np.int8)
        self.nis = np.full(T, np.nan)
        self.features = np.full((T, N_FEATURES), np.nan)
        self.reinit, self.init_info = [], []
        self.unproven = None  # start-up frame still on probation when the run ended (runstate)
        self.cov = ({"P": np.full((T, n_x, n_x), np.nan), "x_pred": np.full((T, n_x), np.nan),
                     "P_pred": np.full((T, n_x, n_x), np.nan)} if keep_cov else None)

    def frame(self, k: int, stage, assign, nis) -> None:
        """Frame k tracked forward by ``stage`` (its estimate after the update)."""
        self.x[k], self.std[k] = stage.x, stage.std
        self.assign[k], self.nis[k] = assign, nis
        self.features[k] = getattr(stage, "features", np.nan)
        if self.status[k] != REINIT:
            self.status[k] = TRACKED
        if self.cov is not None:
            self.cov["P"][k] = stage.P
            self.cov["x_pred"][k], self.cov["P_pred"][k] = stage.x_pred, stage.P_pred

    def started(self, s: int, info: dict, reinit: bool) -> None:
        """A start-up at frame s (``reinit``: a re-initialisation after a loss); info: the
        initialiser's summary (residual_px, p)."""
        self.status[s] = REINIT
        if reinit:
            self.reinit.append(s)
        self.init_info.append({"frame": s, **info})

    def retract_start(self) -> None:
        """Mark the last start-up as retracted (lost before it was proved, gamodel.track.runstate)."""
        self.init_info[-1]["retracted"] = True

    def backfilled(self, k: int, stage, d: np.ndarray, assign, nis) -> None:
        """Frame k estimated by a backward pass (gamodel.track.startup.backfill) whose stage holds the
        reversed state D x; d (n_x,) the signs D. Stored in forward coordinates."""
        self.x[k], self.std[k] = stage.x * d, stage.std
        self.assign[k], self.nis[k] = assign, nis
        self.features[k] = getattr(stage, "features", np.nan)
        self.status[k] = BACKFILLED
        if self.cov is not None:
            dd = np.outer(d, d)
            self.cov["P"][k] = stage.P * dd
            if hasattr(stage, "x_pred"):  # EKF (the particle filter keeps no predictions)
                self.cov["x_pred"][k], self.cov["P_pred"][k] = stage.x_pred * d, stage.P_pred * dd

    def blank(self, lo: int, hi: int) -> None:
        """Declare frames [lo, hi) lost: no estimate, no assignment."""
        self.x[lo:hi] = np.nan
        self.std[lo:hi] = np.nan
        self.status[lo:hi] = LOST
        self.assign[lo:hi] = -1

    def result(self, tracker, wall: float) -> TrackResult:
        """The TrackResult of a run by ``tracker`` (its p, timings, particles, process model)
        that took ``wall`` seconds."""
        tm = dict(tracker.timings)
        tm["total"] = wall
        T = len(self.x)
        tm["frames_per_second"] = T / wall if wall > 0 else float("inf")
        samples = getattr(tracker.stage, "samples", None)
        status, origin = self.flag()
        return TrackResult(np.arange(T), self.x, self.std, self.assign, status, self.nis,
                           tracker.p.copy(), self.reinit, tm, self.init_info, self.cov, samples,
                           tracker.pm.n_disp, self.features, origin)

    def add_gaps(self, module, be, p, pm, get, cams) -> None:
        """Fill the features' GAP_MM of every estimated frame (gamodel.track.post.flags.
        model_gaps_mm) once the run is done; be: the model's backend, pm the process model,
        get(k) frame k's detections, cams (M, 21) packed."""
        from gamodel.track.post.flags import GAP_MM, model_gaps_mm

        q = self.x[:, : module.N_STATE]
        ok = np.isfinite(q).all(axis=1)
        X = np.full((len(q), module.N_MARKER, 3), np.nan)
        if ok.any():
            X[ok] = be.markers_batch(np.ascontiguousarray(q[ok]), p)
        if getattr(pm, "n_disp", 0):  # the soft-tissue displacement states
            X = X + self.x[:, pm.n_x - pm.n_disp:].reshape(len(q), -1, 3)
        self.features[:, GAP_MM] = model_gaps_mm(X, self.assign, get, cams)

    def flag(self) -> tuple[np.ndarray, np.ndarray]:
        """Apply the health flags (gamodel.track.post.flags.frame_levels) once the run is done:
        frames judged lost are blanked (LOST: a lost body is never reported with an estimate),
        frames judged uncertain, and those of a start-up still on probation when the run ended,
        keep their estimate as UNCERTAIN. Returns (status, origin) (T,):
        the reported status and how each frame was estimated (LOST where blanked)."""
        from gamodel.track.post.flags import frame_levels

        kept = self.status != LOST
        # a lost frame's evidence is not its neighbours': windows pool the kept frames only
        level = frame_levels(np.where(kept[:, None], self.features, np.nan))
        if self.unproven is not None:  # a start the take ended too soon to prove: not vouched
            level[self.unproven:] = np.maximum(level[self.unproven:], 1)
        for lo, hi in true_runs(kept & (level == 2)):
            self.blank(lo, hi)
        origin = self.status.copy()
        status = np.where((self.status != LOST) & (level == 1), UNCERTAIN, self.status)
        return status.astype(np.int8), origin


def true_runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs [lo, hi) of True in mask (T,)."""
    m = np.concatenate([[False], np.asarray(mask, bool), [False]])
    edges = np.flatnonzero(m[1:] != m[:-1])
    return list(zip(edges[::2].tolist(), edges[1::2].tolist()))



# ---------------------------------------------------------------------------- smoothing

def segments(status: np.ndarray) -> list[tuple[int, int]]:
    """Uninterrupted forward filter runs [lo, hi) of a status history (T,): a LOST or BACKFILLED
    frame ends one and a REINIT frame starts a new one."""
    out, lo = [], None
    for k, s in enumerate(status.tolist()):
        gap = s in (LOST, BACKFILLED)
        if gap or (s == REINIT and lo is not None):
            if lo is not None:
                out.append((lo, k))
            lo = None if gap else k
        elif lo is None:
            lo = k
    if lo is not None:
        out.append((lo, len(status)))
    return out


def backfilled_runs(status: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs [lo, hi) of BACKFILLED frames of a status history (T,). One backward pass
    gives one run (a REINIT frame always follows it)."""
    return true_runs(np.asarray(status) == BACKFILLED)


def smooth(result: TrackResult, model) -> TrackResult:
    """RTS-smoothed copy of an EKF result (needs ``keep_covariances``), run per segment; model:
    the run's process model (``tracker.pm``) or just its F (n_x, n_x) when it has no
    displacement states.

    Forward segments are smoothed forwards with F. A backfilled run is a filter run in reversed
    time (its predictions come from the next frame), so it is smoothed on its own, in its own
    time order, with its transition in forward coordinates D F D (gamodel.track.startup.backfill).
    It is not joined to the forward segment after it: the backward pass started from that
    segment's filtered state, so one smoother over both would count those measurements twice."""
    from threadpoolctl import threadpool_limits

    cov = result.covariances
    if cov is None:
        raise ValueError("smoothing needs a run with keep_covariances=True")
    x, std = result.x.copy(), result.std.copy()
    F = getattr(model, "F", model)
    if hasattr(model, "F"):
        from gamodel.track.startup.backfill import backward_transition
        F_back = backward_transition(model)
    else:
        F_back = np.linalg.inv(F)
    origin = result.run_status()  # an UNCERTAIN frame stays in its forward or backward run
    runs = [(slice(lo, hi), F) for lo, hi in segments(origin)]
    runs += [(slice(hi - 1, lo - 1 if lo else None, -1), F_back)
             for lo, hi in backfilled_runs(origin)]
    with threadpool_limits(1, user_api="blas"):  # small matrices: threads only cost
        for sl, F_run in runs:
            _smooth_run(result.x, cov, x, std, sl, F_run)
    return TrackResult(result.frames, x, std, result.assign, result.status, result.nis,
                       result.p, result.reinit_frames, result.timings, result.init_info,
                       None, result.samples, result.n_disp, result.features, result.origin)


def _smooth_run(x_in, cov, x, std, sl: slice, F: np.ndarray) -> None:
    """RTS over the frames ``sl`` (in filter time order) of x_in (T, n_x); writes x, std."""
    from gamodel.track.filters.rts import rts_smooth

    if not np.isfinite(cov["P_pred"][sl][1:]).all():  # no predictions kept (particle filter)
        return
    xs, Ps = rts_smooth(x_in[sl], cov["P"][sl], cov["x_pred"][sl], cov["P_pred"][sl], F)
    x[sl] = xs
    std[sl] = np.sqrt(np.maximum(np.diagonal(Ps, axis1=1, axis2=2), 0.0))


# ---------------------------------------------------------------------------- run folder

def marker_positions(module, result: TrackResult, backend=None) -> np.ndarray:
    """(T, N_MARKER, 3) metres from the estimated states (the model's markers plus the estimated
    displacements where the run has them), NaN where nothing was estimated."""
    be = backend or getattr(module, "c", None) or module
    q = result.x[:, : module.N_STATE]
    ok = np.isfinite(q).all(axis=1)
    out = np.full((len(q), module.N_MARKER, 3), np.nan)
    if ok.any():
        out[ok] = be.markers_batch(np.ascontiguousarray(q[ok]), result.p)
    d = result.displacements() if hasattr(result, "displacements") else None
    return out if d is None else out + d


def state_columns(module, pm) -> tuple[list[str], np.ndarray]:
    """state.csv names (positions, then ``<name>_dot`` velocities) and their x indices."""
    names = list(module.STATE_NAMES)
    has = np.flatnonzero(pm.vel_index >= 0)
    names += [f"{module.STATE_NAMES[j]}_dot" for j in has]
    return names, np.concatenate([np.arange(pm.n_q), pm.vel_index[has]])


def association_rows(result: TrackResult, detections, cam_names, marker_names):
    """Every detection of every frame with the marker the chosen hypothesis gave it ('' = false
    alarm): (frame (K,), camera names, det_index (K,), marker names). ``detections`` is a
    gamodel.io.Detections (vectorised) or a list over frames of lists over cameras of arrays."""
    if hasattr(detections, "frame") and hasattr(detections, "camera"):
        return _rows_vectorised(result, detections, cam_names, marker_names)
    frames, cams, dets, marks = [], [], [], []
    T, M, _ = result.assign.shape
    for k in range(T):
        per = detections[k]
        for m in range(M):
            label = [""] * len(per[m])
            for n, d in enumerate(result.assign[k, m].tolist()):
                if d >= 0:
                    label[d] = marker_names[n]
            frames += [k] * len(label)
            cams += [cam_names[m]] * len(label)
            dets += range(len(label))
            marks += label
    return np.array(frames, dtype=np.int64), cams, np.array(dets, dtype=np.int64), marks


def _rows_vectorised(result, det, cam_names, marker_names):
    """association_rows for a Detections table (rows sorted by frame, then camera)."""
    T, M, N = result.assign.shape
    frame, cam = np.asarray(det.frame), np.asarray(det.camera)
    keep = frame < T
    frame, cam = frame[keep], cam[keep]
    key = frame * M + cam
    first = np.searchsorted(key, np.arange(T * M))  # first row of every (frame, camera)
    det_index = np.arange(len(key)) - first[key]
    label = np.full(len(key), N, dtype=np.int64)
    k, m, n = np.nonzero(result.assign >= 0)
    label[first[k * M + m] + result.assign[k, m, n]] = n
    names = np.array(list(marker_names) + [""], dtype=object)
    cams = np.array(list(cam_names), dtype=object)[cam]
    return frame.astype(np.int64), cams.tolist(), det_index, names[label].tolist()


def refined_markers(module, result: TrackResult, detections, cams, X=None):
    """markers_refined (gamodel.track.post.refine.triangulated_markers: the detections assigned
    to each marker fused with the model's marker ``X``, default the run's)."""
    from gamodel.track.post.refine import triangulated_markers

    X = marker_positions(module, result) if X is None else X
    per_frame = [detections.per_camera(k) for k in range(len(result.frames))]
    return triangulated_markers(cams, per_frame, result.assign, X,
                                sigma_px=float(getattr(module, "MEASUREMENT_NOISE_PX", 1.0)))


def refined_summary(module, R) -> dict:
    """report.json's ``refined``: the fraction taken from detections, the model spread in mm."""
    return {"from_detections": float((R.source == 1).mean()),
            "model_spread_mm": dict(zip(module.MARKER_NAMES, np.round(R.sigma_m * 1e3, 2).tolist()))}


def write_run(folder, module, pm, result: TrackResult, detections, cam_names,
              report: dict, cams=None, exports=(), fps: float | None = None,
              up: str = "z") -> None:
    """Write markers.csv, state.csv, associations.csv and report.json into ``folder`` (the
    temporary folder of gamodel.io.output_dir); with ``cams`` (list of Camera) also
    markers_refined.csv (gamodel.track.post.refine: the assigned detections fused with the model);
    ``exports`` ("trc", "c3d"): the same markers as markers[_refined].trc / .c3d (mm, at ``fps``,
    the world's Z up written as ``up``: "z" keeps it, "y" turns it to OpenSim's Y up)."""
    from pathlib import Path

    from gamodel import io

    folder = Path(folder)
    X = marker_positions(module, result)
    words = health_words(result.status)
    io.write_markers(folder / "markers.csv", result.frames, module.MARKER_NAMES, X, words)
    tables = {"markers": X}
    if cams is not None:
        R = refined_markers(module, result, detections, cams, X)
        io.write_markers(folder / "markers_refined.csv", result.frames, module.MARKER_NAMES, R.xyz,
                         words)
        tables["markers_refined"] = R.xyz
        report = {**report, "refined": refined_summary(module, R)}
    names, idx = state_columns(module, pm)
    io.write_states(folder / "state.csv", result.frames, names, result.x[:, idx],
                    result.std[:, idx], words)
    io.write_associations(folder / "associations.csv",
                          *association_rows(result, detections, cam_names, module.MARKER_NAMES))
    io.write_json(folder / "report.json", report)
    for fmt in exports:
        from gamodel.data.recording import from_markers, write_recording
        for stem, xyz in tables.items():
            rec = from_markers(result.frames, module.MARKER_NAMES, xyz, fps, "z", str(folder))
            write_recording(folder / f"{stem}.{fmt}", rec, up)


def run_report(module, result: TrackResult, settings: dict) -> dict:
    """report.json content: settings, fitted parameters, re-initialisations, timings."""
    T = len(result.frames)
    tm = {k: v for k, v in result.timings.items() if not k.startswith("assoc.n_")}
    per_frame = {k: v / max(T, 1) * 1e6 for k, v in tm.items()
                 if k != "frames_per_second" and not k.startswith("initialisation")}
    return {
        "model": module.MODEL_NAME, "settings": settings, "frames": T,
        "params": dict(zip(module.PARAM_NAMES, result.p.tolist())),
        "reinitialised_frames": list(result.reinit_frames), "initialisations": result.init_info,
        "frames_tracked": int((result.status != LOST).sum()),
        "frames_lost": int((result.status == LOST).sum()),
        "frames_uncertain": int((result.status == UNCERTAIN).sum()),
        "frames_backfilled": int((result.run_status() == BACKFILLED).sum()),
        "backfilled_frames": [[lo, hi - 1] for lo, hi in backfilled_runs(result.run_status())],
        "timings_s": tm, "timings_us_per_frame": per_frame,
        "fps": tm.get("frames_per_second"),
    }
