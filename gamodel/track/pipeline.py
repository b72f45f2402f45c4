"""The per-frame tracking pipeline: predict -> gate/associate -> update, with loss handling.

Per frame k (M cameras, N markers):
1. predict the filter state; from it the predicted image positions uv (M, N, 2) and the 2x2
   innovation covariances S_mn = H_mn P H_mn^T + R (EKF; from the generated ``measure`` Jacobian)
   or the particles' spread plus R (particle filter);
2. the detection probabilities P_D (M, N) from self-occlusion on the predicted pose;
3. the associator's best joint hypotheses (assignment (M, N) of detection indices, -1 = missed);
4. the update with the variable-size y_k, H_k of the chosen (camera, marker) pairs.
Association, occlusion, filter and initialisation are constructor arguments (swappable). A track
is lost after ``loss_frames`` consecutive frames without any gated detection or with a mean
normalised innovation above ``loss_nis``; it is then re-initialised by the initialiser and the
frame recorded in ``reinit_frames``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from gamodel.errors import InputError
from gamodel.track import dynamics
from gamodel.track.outputs import LOST, REINIT, TRACKED, Recorder, TrackResult
from gamodel.track.pf import Hypothesis, ParticleFilter
from gamodel.track.ekf import EKF, blas_threads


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


# ---------------------------------------------------------------------------- shared helpers

def frame_pairs(assign: np.ndarray, dets: list):
    """Chosen pairs of an assignment (M, N) (detection index or -1) with detections (list of M
    (Q_m, 2) arrays): rows (2K,) into the camera-major all-pairs measurement vector, z (2K,)
    pixels, pairs (K, 2) (camera, marker)."""
    m, n = np.nonzero(assign >= 0)
    if m.size == 0:
        return np.zeros(0, dtype=np.intp), np.zeros(0), np.zeros((0, 2), dtype=np.intp)
    sizes = np.fromiter((len(d) for d in dets), dtype=np.intp, count=len(dets))
    offs = np.concatenate(([0], np.cumsum(sizes)[:-1]))
    z = np.concatenate(dets)[offs[m] + assign[m, n]]
    k = m * assign.shape[1] + n
    rows = np.stack([2 * k, 2 * k + 1], axis=1).ravel()
    return rows, z.ravel(), np.stack([m, n], axis=1)


def pair_nis(d: np.ndarray, S: np.ndarray) -> np.ndarray:
    """d^T S^-1 d for residuals d (K, 2) and 2x2 covariances S (K, 2, 2) -> (K,)."""
    a, b, c = S[:, 0, 0], S[:, 0, 1], S[:, 1, 1]
    det = a * c - b * b
    return (c * d[:, 0] ** 2 - 2 * b * d[:, 0] * d[:, 1] + a * d[:, 1] ** 2) / det


def mean_nis(z, pairs, uv, S) -> float:
    """Mean per-pair normalised innovation of chosen pairs (K, 2) with detections z (2K,)
    (expected 2), 0 if none."""
    if len(pairs) == 0:
        return 0.0
    m, n = pairs[:, 0], pairs[:, 1]
    return float(pair_nis(z.reshape(-1, 2) - uv[m, n], S[m, n]).mean())


class _Stage:
    """What both filters share: cameras, visibility of the predicted markers, noise."""

    margin_px = 20.0

    def __init__(self, module, be, pm, cams, sizes):
        self.module, self.be, self.pm, self.cams, self.sizes = module, be, pm, cams, sizes
        self.M, self.N, self.nq = len(cams), module.N_MARKER, pm.n_q
        self.r_var = float(module.MEASUREMENT_NOISE_PX) ** 2
        self._R = cams[:, 9:18].reshape(-1, 3, 3)
        self._t = cams[:, 18:21]
        self._log_area = np.log(sizes[:, 0] * sizes[:, 1])

    def visible(self, X: np.ndarray, uv: np.ndarray) -> np.ndarray:
        """(M, N) bool: marker in front of camera and predicted inside the image (+ margin)."""
        depth = np.einsum("mj,nj->mn", self._R[:, 2], X) + self._t[:, 2:3]
        lo, hi = -self.margin_px, self.sizes[:, None, :] + self.margin_px
        inside = ((uv > lo) & (uv < hi)).all(axis=-1)
        return (depth > 1e-3) & inside

    def _geometry(self, q, p):
        return self.be.markers(q, p), self.be.joints(q, p)


class EKFStage(_Stage):
    """EKF behind the pipeline: S_mn = H_mn P_qq H_mn^T + R from the generated Jacobian."""

    def reset(self, x, P, p) -> None:
        self.ekf = EKF(x, P, self.pm.F, self.pm.Q)
        self.x_pred, self.P_pred = self.ekf.x, self.ekf.P

    def predict(self) -> None:
        self.ekf.predict()
        self.x_pred, self.P_pred = self.ekf.x, self.ekf.P

    def predicted(self, p):
        """uv (M, N, 2), S (M, N, 2, 2), valid (M, N), markers (N, 3), joints (J, 3)."""
        q = self.ekf.x[: self.nq]
        self._y, self._H = self.be.measure(q, self.cams, None, p)
        Hr = self._H.reshape(-1, 2, self.nq)
        S = Hr @ self.ekf.P[: self.nq, : self.nq] @ Hr.transpose(0, 2, 1)
        S[:, 0, 0] += self.r_var
        S[:, 1, 1] += self.r_var
        uv = self._y.reshape(self.M, self.N, 2)
        X, J = self._geometry(q, p)
        return uv, S.reshape(self.M, self.N, 2, 2), self.visible(X, uv), X, J

    def update(self, hyps, dets, uv, S):
        """Update with the best hypothesis; returns (assign (M, N), mean pair NIS)."""
        assign = hyps[0].assign if hyps else np.full((self.M, self.N), -1)
        rows, z, pairs = frame_pairs(assign, dets)
        nis = mean_nis(z, pairs, uv, S)
        self.ekf.update(z, self._y[rows], self._H[rows], self.r_var)
        self._enforce_limits()
        return assign, nis

    def _enforce_limits(self) -> None:
        """Project the estimate onto the joint limits (clip q, zero the velocity pushing out)."""
        x, lim = self.ekf.x, self.module.LIMITS
        q = x[: self.nq]
        out = (q < lim[:, 0]) | (q > lim[:, 1])
        if out.any():
            x[: self.nq] = np.clip(q, lim[:, 0], lim[:, 1])
            v = self.pm.vel_index[out]
            x[v[v >= 0]] = 0.0

    x = property(lambda self: self.ekf.x)
    P = property(lambda self: self.ekf.P)
    std = property(lambda self: np.sqrt(np.diag(self.ekf.P)))


class PFStage(_Stage):
    """Particle filter behind the pipeline: S_mn from the particles' spread (+ R, + H G W G^T H^T
    for the linearised proposal); the likelihood mixes every returned hypothesis."""

    def __init__(self, module, be, pm, cams, sizes, n_particles=500, rng=None,
                 proposal="linearised", keep_samples=False, estimate="mean"):
        super().__init__(module, be, pm, cams, sizes)
        self.pf = ParticleFilter(pm, n_particles, limits=module.LIMITS, rng=rng,
                                 proposal=proposal, keep_samples=keep_samples)
        self.estimate = estimate

    def reset(self, x, P, p) -> None:
        self.pf.initialise(x, P)

    def predict(self) -> None:
        self.pf.predict()

    def predicted(self, p):
        """As EKFStage.predicted, from the particles."""
        self._Y = self.be.measure_batch(self.pf.X[:, : self.nq], self.cams, None, p)
        q = self.pf.x[: self.nq]
        self._H = None
        if self.pf.proposal == "linearised":
            _, self._H = self.be.measure(q, self.cams, None, p)
        mean, S = self.pf.measurement_moments(self._Y, self._H, self.r_var)
        uv = mean.reshape(self.M, self.N, 2)
        X, J = self._geometry(q, p)
        return uv, S.reshape(self.M, self.N, 2, 2), self.visible(X, uv), X, J

    def update(self, hyps, dets, uv, S):
        """Mixture update over every hypothesis; returns (best assign (M, N), mean pair NIS)."""
        fh, nis = [], 0.0
        for i, h in enumerate(hyps):
            rows, z, pairs = frame_pairs(h.assign, dets)
            fh.append(Hypothesis(rows, z, float(h.prob), float(self._log_area[pairs[:, 0]].sum())))
            nis = mean_nis(z, pairs, uv, S) if i == 0 else nis
        self.pf.update(self._Y, fh, self.r_var, self._H)
        assign = hyps[0].assign if hyps else np.full((self.M, self.N), -1)
        return assign, nis

    @property
    def x(self):
        return self.pf.x_map if self.estimate == "map" else self.pf.x

    P = property(lambda self: self.pf.P)
    std = property(lambda self: self.pf.std)
    samples = property(lambda self: self.pf.samples if self.pf.keep_samples else None)


def _default_associator():
    from gamodel.track.association import Associator

    return Associator()


def _default_occlusion():
    from gamodel.track.occlusion import detection_probability

    return detection_probability


def _default_initialiser():
    """gamodel.track.init.initialise, or None where that module is unavailable."""
    try:
        from gamodel.track.init import initialise
    except ImportError:
        return None
    return initialise


def _init_failed() -> tuple:
    """Exception types meaning "no initialisation from this window" (gamodel.track.init)."""
    try:
        from gamodel.track.init import InitFailed
    except ImportError:
        return (InitFailedHere,)
    return (InitFailed, InitFailedHere)


class InitFailedHere(Exception):
    """Raised by custom initialisers when a window does not allow a start-up."""


class Tracker:
    """Tracks one subject. module: generated model module (its ``c`` backend is used when
    present); cams: list of Camera; fps: frames per second; p: subject parameters or None
    (DEFAULT_PARAMS, or fitted by the initialiser when ``config.fit_lengths``)."""

    def __init__(self, module, cams, fps: float, config: TrackerConfig | None = None,
                 associator=None, occlusion=None, initialiser=None, backend=None, p=None):
        from gamodel.camera import pack_cameras

        self.module, self.cams, self.fps = module, list(cams), float(fps)
        self.cfg = config or TrackerConfig()
        self.be = backend if backend is not None else (getattr(module, "c", None) or module)
        self.cams_packed = pack_cameras(self.cams)
        self.sizes = np.array([c.size for c in self.cams], dtype=float)
        self.p = np.array(module.DEFAULT_PARAMS if p is None else p, dtype=float)
        self.associator = associator if associator is not None else _default_associator()
        self.occlusion = occlusion if occlusion is not None else _default_occlusion()
        self._initialiser = initialiser
        self.pm = dynamics.for_module(module, fps, self.cfg.origin, self.cfg.origin_accel)
        self.rng = np.random.default_rng(self.cfg.seed)
        self.stage = self._make_stage()
        self.timings = {"prediction": 0.0, "occlusion": 0.0, "association": 0.0, "update": 0.0}
        self._exclude, self._in_run = None, False

    def _make_stage(self):
        args = (self.module, self.be, self.pm, self.cams_packed, self.sizes)
        if self.cfg.filter == "ekf":
            return EKFStage(*args)
        if self.cfg.filter == "pf":
            return PFStage(*args, n_particles=self.cfg.n_particles, rng=self.rng,
                           proposal=self.cfg.proposal, keep_samples=self.cfg.keep_samples,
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
        return np.diag(sd**2)

    def start(self, q: np.ndarray, q_dot: np.ndarray | None = None) -> None:
        """Start (or restart) the filter from positions q (N_STATE,) and velocities (N_STATE,)."""
        self.stage.reset(self.pm.state(q, q_dot), self.initial_covariance(), self.p)
        self._skip_predict, self._bad = True, 0
        X = self.be.markers(np.asarray(q, float), self.p)
        J = self.be.joints(np.asarray(q, float), self.p)
        from gamodel.geometry import own_rods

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
        ends = self.module.SEGMENT_ENDS
        return self.occlusion(self._centres, X, J[ends[:, 0]], J[ends[:, 1]],
                              self.module.SEGMENT_RADII, self._exclude, self.cfg.pd0)

    def _account(self, t0, t1, t2, t3, t4) -> None:
        tm = self.timings
        tm["prediction"] += t1 - t0
        tm["occlusion"] += t2 - t1
        tm["association"] += t3 - t2
        tm["update"] += t4 - t3
        for key, val in (getattr(self.associator, "last_timings", None) or {}).items():
            if not key.startswith("n_"):
                tm["assoc." + key] = tm.get("assoc." + key, 0.0) + float(val)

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

    def run(self) -> None:
        k = 0
        while k < self.T:
            if self.lost:
                k = self._recover(k)
                continue
            assign, nis, bad = self.tr.step(self.get(k))
            self.rec.frame(k, self.tr, assign, nis)
            self.tr._bad = self.tr._bad + 1 if bad else 0
            if self.tr._bad >= self.tr.cfg.loss_frames:
                self._declare_lost(k)
            if self.progress:
                self.progress(k, self.T)
            k += 1

    def _declare_lost(self, k: int) -> None:
        """Blank the bad run that led here and start re-initialising at the next frame."""
        lo = k - self.tr._bad + 1
        self.rec.x[lo:k + 1] = np.nan
        self.rec.std[lo:k + 1] = np.nan
        self.rec.status[lo:k + 1] = LOST
        self.rec.assign[lo:k + 1] = -1
        self.lost, self.next_try = True, k + 1

    def _recover(self, k: int) -> int:
        """Try to (re-)initialise at frame k; return the next frame to process."""
        if k < self.next_try:
            return k + 1
        W = min(self.tr.cfg.init_window, self.T - k)
        window = [self.get(j) for j in range(k, k + W)]
        t0 = time.perf_counter()
        got = self.tr._try_initialise(window, refit=self.first)
        tm = self.tr.timings
        tm["initialisation"] = tm.get("initialisation", 0.0) + time.perf_counter() - t0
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
        return start


__all__ = ["Tracker", "TrackerConfig", "TrackResult", "frame_pairs", "TRACKED", "LOST", "REINIT"]
