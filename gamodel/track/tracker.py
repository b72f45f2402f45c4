"""The per-frame tracking pipeline: predict -> gate/associate -> update, with loss handling.

Per frame k (M cameras, N markers):
1. predict the filter state; from it the predicted image positions uv (M, N, 2) and the 2x2
   innovation covariances S_mn = H_mn P H_mn^T + R (EKF; from the generated ``measure`` Jacobian)
   or the particles' spread plus R (particle filter);
2. the detection probabilities P_D (M, N) from self-occlusion on the predicted pose (the
   rods, and the marker balls in front of a marker);
3. the associator's best joint hypotheses (assignment (M, N) of detection indices, -1 = missed);
4. the update with the variable-size y_k, H_k of the chosen (camera, marker) pairs.
Association, occlusion, filter and initialisation are constructor arguments (swappable). A track
is lost after ``loss_frames`` consecutive frames without any gated detection or with a mean
normalised innovation above ``loss_nis``; it is then re-initialised by the initialiser and the
frame recorded in ``reinit_frames``. After every start-up and re-initialisation at frame s the
frames before s that were lost are tracked backwards in time from the state at s
(gamodel.track.startup.backfill, ``backfill``) and recorded as BACKFILLED.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from gamodel.errors import InputError
from gamodel.track.startup import backfill
from gamodel.track.filters import dynamics
from gamodel.track.filters.ekf import EKFStage, blas_threads, frame_pairs
from gamodel.track.post.outputs import (
    BACKFILLED,
    LOST,
    REINIT,
    TRACKED,
    Recorder,
    TrackResult,
)
from gamodel.track.occlusion import marker_occlusion
from gamodel.track.filters.pf import PFStage


@dataclass
class TrackerConfig:
    """Settings of a run (units: metres, radians, seconds, pixels)."""

    filter: str = "ekf"  # ekf | pf
    n_particles: int = 500
    proposal: str = "linearised"  # particle filter proposal: linearised | prior
    estimate: str = "mean"  # particle filter estimate: mean | map
    origin: str = dynamics.DEFAULT_ORIGIN
    origin_accel: float = dynamics.DEFAULT_ORIGIN_ACCEL
    pd0: float = 0.95
    seed: int = 0
    init_window: int = 10  # frames handed to the initialiser
    fit_lengths: bool = True
    loss_frames: int = 10  # consecutive bad frames that declare a loss
    loss_nis: float = 12.0  # mean per-pair normalised innovation (expected 2) counted as bad
    retry_frames: int = 5  # frames between failed re-initialisation attempts
    sd0: tuple = (0.01, 0.02, 0.2, 1.0)  # initial std: origin m, angles rad, origin m/s, rad/s
    keep_samples: bool = False
    keep_covariances: bool = False  # needed by the smoother
    backfill: bool = True  # track the lost frames before each (re-)start backwards in time
    clutter_density: float = 50.0  # unmodelled 3D points per m^3 (gamodel.track.association.clutter3d); 0 = off
    # probability that a marker is absent from a frame (a recording's gap; Associator.p_absent)
    p_absent: float = 0.05
    # P_R's per-view residual std (px; Associator.pr_sigma_px); None: the model's pixel noise
    # (MEASUREMENT_NOISE_PX)
    pr_sigma_px: float | None = None
    # marker displacement states (EKF; gamodel.track.filters.dynamics.with_displacements): stationary std
    # (m, 0 = off) and correlation time (s) of each marker's soft-tissue displacement
    soft_tissue_sd: float = 0.0
    soft_tissue_tau: float = 1.0
    # radius (m) of the marker balls, which hide markers behind them (occlusion.marker_occlusion;
    # 0 = off: only the rods hide markers, the paper's model)
    marker_radius: float = 0.007


def default_associator(config: TrackerConfig, module):
    """The paper's multi-camera associator with the run's settings (``gamodel track``'s)."""
    from gamodel.track.association.associator import Associator

    pr = config.pr_sigma_px or float(getattr(module, "MEASUREMENT_NOISE_PX", 1.0))
    return Associator(clutter_density=config.clutter_density, p_absent=config.p_absent,
                      pr_sigma_px=pr)


def _default_occlusion():
    from gamodel.track.occlusion import detection_probability

    return detection_probability


def _default_initialiser():
    """gamodel.track.startup.init.initialise, or None where that module is unavailable."""
    try:
        from gamodel.track.startup.init import initialise
    except ImportError:
        return None
    return initialise


def _init_failed() -> tuple:
    """Exception types meaning "no initialisation from this window" (gamodel.track.startup.init)."""
    try:
        from gamodel.track.startup.init import InitFailed
    except ImportError:
        return (InitFailedHere,)
    return (InitFailed, InitFailedHere)


# a (re)start's displacement std, as a fraction of the stationary one (Tracker.initial_covariance).
# On the upper-limb trial in the real rig a start at the full 3 mm let STYLu take an untracked
# wrist marker 33 mm away within 10 frames (33 mm RMSE for that fold); 0.05: 7 mm, as rigid.
SOFT_TISSUE_START = 0.05


def _process_model(module, fps: float, cfg: TrackerConfig):
    """The run's process model: gamodel.track.filters.dynamics, with marker displacements when
    ``cfg.soft_tissue_sd`` > 0 (EKF only)."""
    pm = dynamics.for_module(module, fps, cfg.origin, cfg.origin_accel)
    if not cfg.soft_tissue_sd:
        return pm
    if cfg.filter != "ekf":
        raise ValueError("soft-tissue displacement states need the EKF (filter='ekf')")
    return dynamics.with_displacements(pm, module.N_MARKER, cfg.soft_tissue_sd,
                                       cfg.soft_tissue_tau)


class InitFailedHere(Exception):
    """Raised by custom initialisers when a window does not allow a start-up."""


class Tracker:
    """Tracks one subject. module: generated model module (its ``c`` backend is used when
    present); cams: list of Camera; fps: frames per second; p: subject parameters or None
    (DEFAULT_PARAMS, or fitted by the initialiser when ``config.fit_lengths``)."""

    def __init__(self, module, cams, fps: float, config: TrackerConfig | None = None,
                 associator=None, occlusion=None, initialiser=None, backend=None, p=None):
        from gamodel.vision.camera import pack_cameras

        self.module, self.cams, self.fps = module, list(cams), float(fps)
        self.cfg = config or TrackerConfig()
        self.be = backend if backend is not None else (getattr(module, "c", None) or module)
        self.cams_packed = pack_cameras(self.cams)
        self.sizes = np.array([c.size for c in self.cams], dtype=float)
        self.p = np.array(module.DEFAULT_PARAMS if p is None else p, dtype=float)
        self.associator = (associator if associator is not None
                           else default_associator(self.cfg, module))
        self.occlusion = occlusion if occlusion is not None else _default_occlusion()
        self._initialiser = initialiser
        self.pm = _process_model(module, fps, self.cfg)
        self.rng = np.random.default_rng(self.cfg.seed)
        self.stage = self._make_stage()
        self.timings = {"prediction": 0.0, "occlusion": 0.0, "association": 0.0, "update": 0.0}
        self._exclude, self._in_run = None, False

    def _make_stage(self, rng=None, samples: bool = True):
        """A new filter stage (the particle filter drawing from ``rng``, default the tracker's;
        ``samples``: keep particles when ``config.keep_samples``)."""
        args = (self.module, self.be, self.pm, self.cams_packed, self.sizes)
        if self.cfg.filter == "ekf":
            return EKFStage(*args)
        if self.cfg.filter == "pf":
            return PFStage(*args, n_particles=self.cfg.n_particles,
                           rng=self.rng if rng is None else rng, proposal=self.cfg.proposal,
                           keep_samples=self.cfg.keep_samples and samples,
                           estimate=self.cfg.estimate)
        raise ValueError(f"filter must be ekf or pf (got {self.cfg.filter!r})")

    # ---- start-up ------------------------------------------------------------------------
    def initial_covariance(self) -> np.ndarray:
        """Diagonal P0 (n_x, n_x) from ``config.sd0``."""
        s_a, s_t, s_va, s_vt = self.cfg.sd0
        sd = np.full(self.pm.n_x, s_vt)
        sd[: self.pm.n_q] = s_t
        sd[:3] = s_a
        v = self.pm.vel_index[:3]
        sd[v[v >= 0]] = s_va
        # displacements start near 0 (the start-up put the model on the detections) and spread
        # to their stationary std over ~tau: a wide start would let a marker slide onto a
        # neighbouring point while the pose is still uncertain
        sd[self.pm.disp_slice] = self.cfg.soft_tissue_sd * SOFT_TISSUE_START
        return np.diag(sd**2)

    def start(self, q: np.ndarray, q_dot: np.ndarray | None = None) -> None:
        """Start (or restart) the filter from positions q (N_STATE,) and velocities (N_STATE,)."""
        self.stage.reset(self.pm.state(q, q_dot), self.initial_covariance(), self.p)
        self._skip_predict, self._bad = True, 0
        X = self.be.markers(np.asarray(q, float), self.p)
        J = self.be.joints(np.asarray(q, float), self.p)
        from gamodel.vision.geometry import own_rods

        self._exclude = own_rods(X, J, self.module.SEGMENT_ENDS, self.module.MARKER_SEGMENT)

    def _try_initialise(self, frames_dets: list, refit: bool):
        """Call the initialiser on a window (list over frames of per-camera (Q, 2) arrays);
        return (frame offset, info) on success, None on InitFailed."""
        init = self._initialiser or _default_initialiser()
        if init is None and refit:
            raise InputError("automatic initialisation is not available here; give an initial "
                             "state (--init-state)")
        if init is None:  # re-initialisation impossible: stay lost
            return None
        fit = self.cfg.fit_lengths and refit
        extra = {} if self._initialiser else {"p": self.p}  # re-starts keep fitted lengths
        try:
            res = init(self.module, self.cams, frames_dets, self.fps, fit_lengths=fit, **extra)
        except _init_failed():
            return None
        if fit:
            self.p = np.asarray(res.p, dtype=float)
        self.start(res.q, res.qdot)
        return int(res.frame_offset), {"residual_px": float(res.residual_px), "p": self.p}

    # ---- one frame -----------------------------------------------------------------------
    def step(self, dets: list) -> tuple[np.ndarray, float, bool]:
        """Process one frame's detections (list over cameras of (Q_m, 2) pixel arrays).
        Returns (assign (M, N) int, mean normalised innovation, frame was bad)."""
        if self._in_run:
            return self._step(dets)
        with blas_threads(1):  # small matrices: threads only cost (see ekf.blas_threads)
            return self._step(dets)

    def _step(self, dets: list):
        t0 = time.perf_counter()
        if not self._skip_predict:
            self.stage.predict()
        self._skip_predict = False
        uv, S, valid, X, J = self.stage.predicted(self.p)
        t1 = time.perf_counter()
        pd = self._detection_probability(X, J)
        t2 = time.perf_counter()
        if any(len(d) for d in dets):
            hyps = self.associator.associate(uv, S, pd, valid, dets, self.cams_packed, self.sizes)
        else:  # nothing detected anywhere: every marker missed, nothing to associate
            hyps = []
        t3 = time.perf_counter()
        assign, nis = self.stage.update(hyps, dets, uv, S)
        t4 = time.perf_counter()
        self._account(t0, t1, t2, t3, t4)
        n_pairs = int((assign >= 0).sum())
        bad = n_pairs == 0 or nis > self.cfg.loss_nis
        return assign, nis, bad

    def _detection_probability(self, X: np.ndarray, J: np.ndarray) -> np.ndarray:
        """P_D (M, N): the occlusion model on the rods, times the marker balls' factor."""
        ends = self.module.SEGMENT_ENDS
        pd = self.occlusion(self._centres, X, J[ends[:, 0]], J[ends[:, 1]],
                            self.module.SEGMENT_RADII, self._exclude, self.cfg.pd0)
        if self.cfg.marker_radius > 0:
            pd = pd * marker_occlusion(self._centres, X, self.cfg.marker_radius)
        return pd

    def _account(self, t0, t1, t2, t3, t4) -> None:
        tm = self.timings
        tm["prediction"] += t1 - t0
        tm["occlusion"] += t2 - t1
        tm["association"] += t3 - t2
        tm["update"] += t4 - t3
        for key, val in (getattr(self.associator, "last_timings", None) or {}).items():
            if key[:2] != "n_":
                name = "assoc." + key
                tm[name] = tm.get(name, 0.0) + float(val)

    @property
    def _centres(self) -> np.ndarray:
        if not hasattr(self, "_cc"):
            R = self.cams_packed[:, 9:18].reshape(-1, 3, 3)
            self._cc = -np.einsum("mji,mj->mi", R, self.cams_packed[:, 18:21])
        return self._cc

    # ---- a whole run ---------------------------------------------------------------------
    def run(self, detections, n_frames: int | None = None, init_state=None,
            progress=None) -> TrackResult:
        """Track every frame. detections: gamodel.io.Detections or a list over frames of lists
        over cameras of (Q, 2) arrays; init_state: None (automatic initialisation) or
        (q, q_dot); progress: optional callable(frame, n_frames)."""
        get = detections.per_camera if hasattr(detections, "per_camera") else detections.__getitem__
        T = int(n_frames if n_frames is not None else
                getattr(detections, "n_frames", None) or len(detections))
        rec = Recorder(T, self.pm.n_x, len(self.cams), self.module.N_MARKER,
                        self.cfg.keep_covariances)
        t_start = time.perf_counter()
        with blas_threads(1):
            self._in_run = True
            try:
                if init_state is not None:
                    self.start(*init_state)
                _Loop(self, get, T, rec, init_state is None, progress).run()
            finally:
                self._in_run = False
        wall = time.perf_counter() - t_start
        return rec.result(self, wall)


class _Loop:
    """The frame loop with track-loss detection and (re-)initialisation."""

    def __init__(self, tracker: Tracker, get, T: int, rec: Recorder, need_init: bool, progress):
        self.tr, self.get, self.T, self.rec, self.progress = tracker, get, T, rec, progress
        self.lost, self.next_try, self.first = need_init, 0, need_init
        self.started = not need_init
        self.fill_from = -1  # the last start-up frame, whose state starts a backward pass
        self.fill = None  # (s, reversed state at s) of the backward pass waiting for its check
        self.on_trial = None  # the last start-up frame while that start is not yet proved

    def run(self) -> None:
        k = 0
        while k < self.T:
            if self.lost:
                k = self._recover(k)
                continue
            assign, nis, bad = self.tr.step(self.get(k))
            self.rec.frame(k, self.tr, assign, nis)
            if k == self.fill_from:
                self.fill = (k, backfill.reversed_start(self.tr.stage, self.tr.pm))
            self.tr._bad = self.tr._bad + 1 if bad else 0
            self._probation(k)
            if self.tr._bad >= self.tr.cfg.loss_frames:
                self._declare_lost(k)
            if self.fill is not None:
                self._backfill(k)
            if self.progress:
                self.progress(k, self.T)
            k += 1

    def _backfill(self, k: int) -> None:
        """Run the pending backward pass from its start-up frame s once the forward loop has
        proved s: at frame s + loss_frames - 1 (or the last frame) the track is not lost and
        that frame was good. A start lost sooner, or struggling then, gives no backfill (on the
        real upper-limb take a start-up 43 mm off, lost 12 frames later, backfilled 4 frames at
        40-190 mm)."""
        s, start = self.fill
        if not (self.lost or k >= s + self.tr.cfg.loss_frames - 1 or k == self.T - 1):
            return
        self.fill = None
        if not self.lost and self.tr._bad == 0:
            lo = backfill.previous_end(self.rec.status, s, LOST)
            backfill.fill_before(self.tr, self.get, self.rec, s, lo, start)

    def _probation(self, k: int) -> None:
        """A start-up is proved at its first good frame at least ``loss_frames - 1`` frames after
        it with the track not lost (backfilling asks for exactly that frame)."""
        s = self.on_trial
        if s is not None and k >= s + self.tr.cfg.loss_frames - 1 and self.tr._bad == 0:
            self.on_trial = None

    def _declare_lost(self, k: int) -> None:
        """Blank the bad run that led here and start re-initialising at the next frame. A start
        lost before it was proved is retracted: every frame since it is blanked, not just the bad
        run (on the real upper-limb take a start 43 mm off had bad frames, one frame under the
        loss threshold, then the bad run that declared the loss; its first frames stayed, at
        43-81 mm)."""
        lo = k - self.tr._bad + 1
        if self.on_trial is not None:
            lo = min(lo, self.on_trial)
            self.rec.init_info[-1]["retracted"] = True
            self.on_trial = None
        self.rec.blank(lo, k + 1)
        self.lost, self.next_try = True, k + 1

    def _recover(self, k: int) -> int:
        """Try to (re-)initialise at frame k; return the next frame to process."""
        if k < self.next_try:
            return k + 1
        W = min(self.tr.cfg.init_window, self.T - k)
        window = [self.get(j) for j in range(k, k + W)]
        t0, c0 = time.perf_counter(), time.process_time()
        got = self.tr._try_initialise(window, refit=self.first)
        tm = self.tr.timings
        tm["initialisation"] = tm.get("initialisation", 0.0) + time.perf_counter() - t0
        tm["initialisation_cpu"] = tm.get("initialisation_cpu", 0.0) + time.process_time() - c0
        if got is None:
            self.next_try = k + self.tr.cfg.retry_frames
            return k + 1
        offset, info = got
        start = k + offset
        self.rec.status[start] = REINIT
        if self.started:  # the first start-up is not a re-initialisation
            self.rec.reinit.append(start)
        self.rec.init_info.append({"frame": start, **info})
        self.lost, self.first, self.started = False, False, True
        self.fill_from = start if self.tr.cfg.backfill else -1
        self.on_trial = start
        return start


__all__ = [
    "BACKFILLED",
    "LOST",
    "REINIT",
    "TRACKED",
    "TrackResult",
    "Tracker",
    "TrackerConfig",
    "frame_pairs",
]
