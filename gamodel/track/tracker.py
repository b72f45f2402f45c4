"""The per-frame tracking pipeline: predict -> gate/associate -> update, with loss handling.

Per frame k (M cameras, N markers):
1. predict the filter state; from it the predicted image positions uv (M, N, 2) and the 2x2
   innovation covariances S_mn = H_mn P H_mn^T + R (EKF; from the generated ``measure`` Jacobian)
   or the particles' spread plus R (particle filter);
2. the detection probabilities P_D (M, N) from self-occlusion on the predicted pose (the
   rods, and the marker balls in front of a marker);
3. the associator's best joint hypotheses (assignment (M, N) of detection indices, -1 = missed);
4. the update with the variable-size y_k, H_k of the chosen (camera, marker) pairs.
Association, occlusion, filter and initialisation are constructor arguments (swappable,
gamodel.track.interfaces). Loss, re-initialisation, probation and backfilling are the run state's
(gamodel.track.runstate); the settings are one TrackerConfig (gamodel.track.config).
"""

from __future__ import annotations

import time

import numpy as np
from threadpoolctl import threadpool_limits

from gamodel.track.config import TrackerConfig
from gamodel.track.filters import dynamics
from gamodel.track.filters.ekf import EKFStage
from gamodel.track.filters.pf import PFStage
from gamodel.track.occlusion import detection_probability, marker_occlusion
from gamodel.track.post.flags import NIS_MED, frame_features
from gamodel.track.post.outputs import BACKFILLED, LOST, REINIT, TRACKED, Recorder, TrackResult
from gamodel.track.runstate import FrameLoop, RunState
from gamodel.track.startup.init import InitFailed, initialise
from gamodel.vision.camera import pack_cameras
from gamodel.vision.geometry import own_rods
from gamodel.vision.triangulate import camera_centres


def default_associator(config: TrackerConfig, module):
    """The paper's multi-camera associator with the run's association settings, P_R's residual
    std resolved to the model's pixel noise (``gamodel track``'s)."""
    from gamodel.track.association.associator import Associator

    cfg = config.association.for_model(float(getattr(module, "MEASUREMENT_NOISE_PX", 1.0)))
    return Associator(cfg)


def process_model(module, fps: float, cfg: TrackerConfig):
    """The run's process model: gamodel.track.filters.dynamics, with marker displacements when
    ``cfg.motion.soft_tissue_sd`` > 0 (EKF only)."""
    mo = cfg.motion
    pm = dynamics.for_module(module, fps, mo.origin, mo.origin_accel)
    if not mo.soft_tissue_sd:
        return pm
    if cfg.filter.kind != "ekf":
        raise ValueError("soft-tissue displacement states need the EKF (filter.kind='ekf')")
    return dynamics.with_displacements(pm, module.N_MARKER, mo.soft_tissue_sd, mo.soft_tissue_tau)


class Tracker:
    """Tracks one subject. module: generated model module (its ``c`` backend is used when
    present); cams: list of Camera; fps: frames per second; config: TrackerConfig; p: subject
    parameters or None (DEFAULT_PARAMS, or fitted by the initialiser when
    ``config.startup.fit_lengths``).

    Public state: ``stage`` (the forward filter), ``p``, ``pm`` (process model), ``centres``
    (M, 3) camera centres, ``timings`` (seconds per stage, accumulated over runs)."""

    def __init__(self, module, cams, fps: float, config: TrackerConfig | None = None,
                 associator=None, occlusion=None, initialiser=None, backend=None, p=None):
        self.module, self.cams, self.fps = module, list(cams), float(fps)
        self.cfg = config or TrackerConfig()
        self.be = backend if backend is not None else (getattr(module, "c", None) or module)
        self.cams_packed = pack_cameras(self.cams)
        self.centres = camera_centres(self.cams_packed)
        self.sizes = np.array([c.size for c in self.cams], dtype=float)
        self.p = np.array(module.DEFAULT_PARAMS if p is None else p, dtype=float)
        self.associator = (associator if associator is not None
                           else default_associator(self.cfg, module))
        self.occlusion = occlusion if occlusion is not None else detection_probability
        self.initialiser = initialiser
        self.pm = process_model(module, fps, self.cfg)
        self.rng = np.random.default_rng(self.cfg.seed)
        self.stage = self.make_stage()
        self.timings = {"prediction": 0.0, "occlusion": 0.0, "association": 0.0, "update": 0.0}
        self._own_rods, self._fresh = None, False

    def make_stage(self, rng=None, samples: bool = True):
        """A new filter stage (the particle filter drawing from ``rng``, default the tracker's;
        ``samples``: keep particles when ``config.outputs.keep_samples``)."""
        f, args = self.cfg.filter, (self.module, self.be, self.pm, self.cams_packed, self.sizes)
        if f.kind == "ekf":
            return EKFStage(*args)
        if f.kind == "pf":
            return PFStage(*args, n_particles=f.n_particles,
                           rng=self.rng if rng is None else rng, proposal=f.proposal,
                           keep_samples=self.cfg.outputs.keep_samples and samples,
                           estimate=f.estimate)
        raise ValueError(f"filter.kind must be ekf or pf (got {f.kind!r})")

    def add_time(self, key: str, seconds: float) -> None:
        """Accumulate ``seconds`` under ``timings[key]``."""
        self.timings[key] = self.timings.get(key, 0.0) + float(seconds)

    # ---- start-up ------------------------------------------------------------------------
    def initial_covariance(self) -> np.ndarray:
        """Diagonal P0 (n_x, n_x) from ``config.filter.sd0``; the marker displacements start at
        ``motion.soft_tissue_start`` of their stationary std (the reason: MotionConfig)."""
        s_a, s_t, s_va, s_vt = self.cfg.filter.sd0
        sd = np.full(self.pm.n_x, s_vt)
        sd[: self.pm.n_q] = s_t
        sd[:3] = s_a
        v = self.pm.vel_index[:3]
        sd[v[v >= 0]] = s_va
        mo = self.cfg.motion
        sd[self.pm.disp_slice] = mo.soft_tissue_sd * mo.soft_tissue_start
        return np.diag(sd**2)

    def start(self, q: np.ndarray, q_dot: np.ndarray | None = None) -> None:
        """Start (or restart) the forward filter from positions q (N_STATE,) and velocities
        (N_STATE,) at the frame the next ``step`` processes (that step does not predict)."""
        self.stage.reset(self.pm.state(q, q_dot), self.initial_covariance(), self.p)
        self._fresh = True
        q = np.asarray(q, float)
        X, J = self.be.markers(q, self.p), self.be.joints(q, self.p)
        self._own_rods = own_rods(X, J, self.module.SEGMENT_ENDS, self.module.MARKER_SEGMENT)

    def try_start(self, frames_dets: list, first: bool):
        """Initialise on a window (list over frames of per-camera (Q, 2) arrays) and start
        there; ``first``: the run's first start-up (the only one that may fit the subject's
        lengths). Returns (frame offset in the window, info) or None when the window allows no
        start-up (InitFailed)."""
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            res = self._initialise(frames_dets, self.cfg.startup.fit_lengths and first)
        finally:
            self.add_time("initialisation", time.perf_counter() - t0)
            self.add_time("initialisation_cpu", time.process_time() - c0)
        if res is None:
            return None
        self.start(res.q, res.qdot)
        return int(res.frame_offset), {"residual_px": float(res.residual_px), "p": self.p}

    def _initialise(self, frames_dets: list, fit: bool):
        """The initialiser's result (p taken over when ``fit``), None on InitFailed. The
        default initialiser gets the current p (re-starts keep fitted lengths) and the
        ``startup.init`` settings."""
        init = self.initialiser or initialise
        extra = {} if self.initialiser else {"p": self.p, "settings": self.cfg.startup.init}
        try:
            res = init(self.module, self.cams, frames_dets, self.fps, fit_lengths=fit, **extra)
        except InitFailed:
            return None
        if fit:
            self.p = np.asarray(res.p, dtype=float)
        return res

    # ---- one frame -----------------------------------------------------------------------
    def step(self, dets: list) -> tuple[np.ndarray, float, bool]:
        """Process one frame's detections (list over cameras of (Q_m, 2) pixel arrays) on the
        forward filter, predicting first except on the frame a start put it on. Returns (assign
        (M, N) int, mean normalised innovation, frame was bad)."""
        predict, self._fresh = not self._fresh, False
        return self.process(self.stage, dets, predict)

    def process(self, stage, dets: list, predict: bool = True) -> tuple[np.ndarray, float, bool]:
        """``step`` on any filter stage (a backward pass's). ``run`` limits BLAS to one thread
        (the matrices are small: threads only cost); a direct caller may do the same
        (threadpoolctl.threadpool_limits)."""
        t0 = time.perf_counter()
        if predict:
            stage.predict()
        uv, S, valid, X, J = stage.predicted(self.p)
        t1 = time.perf_counter()
        pd = self.detection_probability(X, J)
        t2 = time.perf_counter()
        if any(len(d) for d in dets):
            hyps = self.associator.associate(uv, S, pd, valid, dets, self.cams_packed, self.sizes)
        else:  # nothing detected anywhere: every marker missed, nothing to associate
            hyps = []
        t3 = time.perf_counter()
        assign, nis = stage.update(hyps, dets, uv, S)
        # the health flags' evidence, kept on the stage: the Recorder reads it with the estimate
        stage.features = frame_features(stage, uv, S, valid, pd, dets, assign)
        self._account(t0, t1, t2, t3, time.perf_counter())
        # bad: nothing assigned, or the median per-pair NIS above loss.nis (the median, not the
        # mean: one outlier detection in the gate must not make a frame of a good track bad)
        bad = int((assign >= 0).sum()) == 0 or stage.features[NIS_MED] > self.cfg.loss.nis
        return assign, nis, bad

    def detection_probability(self, X: np.ndarray, J: np.ndarray) -> np.ndarray:
        """P_D (M, N) of markers X (N, 3) and joints J: the occlusion model on the rods, times
        the marker balls' factor."""
        ends, occ = self.module.SEGMENT_ENDS, self.cfg.occlusion
        pd = self.occlusion(self.centres, X, J[ends[:, 0]], J[ends[:, 1]],
                            self.module.SEGMENT_RADII, self._own_rods, occ.pd0)
        if occ.marker_radius > 0:
            pd = pd * marker_occlusion(self.centres, X, occ.marker_radius)
        return pd

    def _account(self, t0, t1, t2, t3, t4) -> None:
        for key, (a, b) in (("prediction", (t0, t1)), ("occlusion", (t1, t2)),
                            ("association", (t2, t3)), ("update", (t3, t4))):
            self.add_time(key, b - a)
        for key, val in (getattr(self.associator, "last_timings", None) or {}).items():
            if key[:2] != "n_":
                self.add_time("assoc." + key, val)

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
                       self.cfg.outputs.keep_covariances)
        state = RunState(T, self.cfg.loss, self.cfg.startup, need_init=init_state is None)
        t_start = time.perf_counter()
        with threadpool_limits(1, user_api="blas"):  # small matrices: threads only cost
            if init_state is not None:
                self.start(*init_state)
            FrameLoop(self, get, rec, state, progress).run()
            rec.add_gaps(self.module, self.be, self.p, self.pm, get, self.cams_packed)
        return rec.result(self, time.perf_counter() - t_start)


__all__ = ["BACKFILLED", "LOST", "REINIT", "TRACKED", "TrackResult", "Tracker", "TrackerConfig",
           "default_associator", "process_model"]
