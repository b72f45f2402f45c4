"""Start-up from labelled keypoints: the subject chosen across cameras, triangulated, fitted.

Per window frame, every combination of one person per camera (at most ``max_combos``, else the
cameras with the most people are fixed greedily) is triangulated keypoint by keypoint
(gamodel.vision.triangulate), the views farther than ``gate_px`` from the point dropped and the
rest re-triangulated; the combination whose keypoints gather the most agreeing views (ties: the
lowest residual) is the subject -- a bystander seen in one camera agrees with no other camera's
subject. The model is fitted to those 3D keypoints (gamodel.fitting.fit_3d: poses, and the
lengths and offsets on the first start-up), then to their pixels (fit_2d), and the detector
noise model sigma(conf)^2 = floor^2 + (s0 / conf)^2 is fitted on the 2D residuals by maximum
likelihood (:func:`fit_noise`).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from gamodel.fitting import fit
from gamodel.runtime.backend import packed_cameras
from gamodel.track.startup.init import InitFailed
from gamodel.vision.projection import project
from gamodel.vision.triangulate import triangulate_batch


@dataclass
class KeypointStartResult:
    """What the tracker needs from a start-up (gamodel.track.interfaces.StartResult), plus the
    persons chosen (F, M) (-1: none) and the fitted noise scale s0 (px, ConfidenceNoise)."""

    q: np.ndarray
    qdot: np.ndarray
    p: np.ndarray
    frame_offset: int
    residual_px: float
    people: np.ndarray
    s0: float


def frame_views(dets, choice, N: int):
    """uv (N, M, 2), conf (N, M) and the used mask (N, M) of one person per camera
    (``choice`` (M,), -1: none) from a frame's LabelledPoints."""
    M = len(dets)
    uv, conf = np.zeros((N, M, 2)), np.zeros((N, M))
    for m, (d, p) in enumerate(zip(dets, choice)):
        if p < 0 or not len(d):
            continue
        rows = np.flatnonzero(d.person == p)
        uv[d.kp[rows], m], conf[d.kp[rows], m] = np.asarray(d)[rows], d.conf[rows]
    return uv, conf, conf > 0


def robust_points(uv, mask, cams, gate_px: float):
    """Triangulate (N,) points, drop views beyond gate_px, re-triangulate: X (N, 3) (NaN with
    fewer than 2 agreeing views), residuals (N, M) px and the kept mask (N, M)."""
    X, res = triangulate_batch(uv, cams, mask)
    keep = mask & (np.nan_to_num(res, nan=np.inf) < gate_px)
    X, res = triangulate_batch(uv, cams, keep)
    keep &= np.nan_to_num(res, nan=np.inf) < gate_px
    X[keep.sum(axis=1) < 2] = np.nan
    return X, res, keep


def _combos(dets, max_combos: int):
    """Candidate person choices (tuples over cameras)."""
    options = [sorted(set(d.person.tolist())) or [-1] for d in dets]
    if np.prod([len(o) for o in options]) > max_combos:  # the biggest crowds: first person only
        while np.prod([len(o) for o in options]) > max_combos:
            big = int(np.argmax([len(o) for o in options]))
            options[big] = options[big][:1]
    return itertools.product(*options)


def choose_people(dets, cams, N: int, gate_px: float, max_combos: int = 256):
    """(choice (M,), X (N, 3), keep (N, M)) of the frame's most consistent subject."""
    best, best_key = None, (-1, np.inf)
    for choice in _combos(dets, max_combos):
        uv, _, mask = frame_views(dets, choice, N)
        X, res, keep = robust_points(uv, mask, cams, gate_px)
        good = keep & np.isfinite(X).all(axis=1)[:, None]
        key = (int(good.sum()), float(np.nanmean(np.where(good, res, np.nan)))
               if good.any() else np.inf)
        if key[0] > best_key[0] or (key[0] == best_key[0] and key[1] < best_key[1]):
            best, best_key = (np.array(choice), X, good), key
    return best


class KeypointStart:
    """The Initialiser (gamodel.track.interfaces) for labelled keypoints; ``noise`` (the run's
    ConfidenceNoise) gets the fitted s0 and median confidence on a length-fitting start.

    With ``take`` set (the run's KeypointFrames; KeypointTracker.run sets it) a length-fitting
    start fits the subject on up to ``subject_frames`` frames spread over the whole take, then
    the window's poses with those lengths: lengths from the first 10 frames alone follow one
    posture (measured on the real balancing session: the median per-keypoint reprojection error
    15.5 px with the window's 10 frames, 13.0 px with 30 spread frames, 13.2 px with 60, which
    cost three times the time)."""

    def __init__(self, noise, gate_px: float = 30.0, min_keypoints: int = 6,
                 subject_frames: int = 30):
        self.noise, self.gate_px, self.min_keypoints = noise, float(gate_px), int(min_keypoints)
        self.subject_frames, self.take = int(subject_frames), None
        self.last: KeypointStartResult | None = None

    def __call__(self, module, cams, frames_dets, fps, *, fit_lengths=True, p=None, **kwargs):
        cams = packed_cameras(cams)
        p = np.asarray(module.DEFAULT_PARAMS if p is None else p, float)
        if fit_lengths and self.take is not None and self.take.n_frames > len(frames_dets):
            p, fit_lengths = self.fit_subject(module, cams, p), False
        res, picks, enough = self._fit(module, cams, frames_dets, p, fit_lengths, 0.05)
        observed = np.any([keep.any(axis=1) for _, _, keep in picks], axis=0)
        unseen = unseen_states(module, observed, res.p)
        res.Q[:, unseen] = fit.neutral_pose(module)[unseen]
        self.last = self._result(module, res, fps, enough, picks)
        return self.last

    def fit_subject(self, module, cams, p0) -> np.ndarray:
        """Lengths and offsets (N_PARAM,) fitted on frames spread over the take (and s0)."""
        T = self.take.n_frames
        frames = np.unique(np.linspace(0, T - 1, min(T, self.subject_frames)).round().astype(int))
        dets = [self.take.per_camera(int(k)) for k in frames]
        res, _, _ = self._fit(module, cams, dets, p0, True, None)  # not consecutive: no smoothing
        return res.p

    def _fit(self, module, cams, frames_dets, p0, fit_lengths: bool, smooth):
        """(fit_2d result, person picks, frames with enough keypoints) on frames_dets: the
        subject triangulated, fitted in 3D, then in pixels (module docstring)."""
        picks = [choose_people(d, cams, module.N_MARKER, self.gate_px) for d in frames_dets]
        X = np.stack([x for _, x, _ in picks])
        enough = np.isfinite(X).all(axis=2).sum(axis=1) >= self.min_keypoints
        if enough.sum() < 2:
            raise InitFailed(f"fewer than {self.min_keypoints} keypoints triangulated in 2 frames")
        X[~enough] = np.nan
        # 30 evaluations each: on the real session and the simulated walk 100 gave the same
        # lengths and errors at twice the time (the 2D fit refines what the 3D fit leaves)
        res3 = fit.fit_3d(module, X, p0=p0, fit_params=fit_lengths, loss="soft_l1",
                          sigma=0.02, prior_sigma=0.1, hold="rigid", max_nfev=30)
        obs, conf = self._observations(frames_dets, picks)
        res2 = fit.fit_2d(module, cams, obs, res3.Q, res3.p, fit_params=fit_lengths,
                          loss="soft_l1", sigma=self.noise.s0, f_scale=3.0, prior_sigma=0.1,
                          hold="rigid", smooth_sigma=smooth, max_nfev=30)
        if fit_lengths:
            self._fit_noise(module, cams, res2, obs, conf)
        return res2, picks, enough

    def _observations(self, frames_dets, picks):
        """fit_2d's Observations of the agreeing views, and their confidences."""
        obs, conf = [], []
        for dets, (choice, _, keep) in zip(frames_dets, picks):
            uv, c, _ = frame_views(dets, choice, keep.shape[0])
            n, m = np.nonzero(keep)
            obs.append(fit.Observations(np.stack([m, n], axis=1), uv[n, m]))
            conf.append(c[n, m])
        return obs, conf

    def _fit_noise(self, module, cams, res, obs, conf) -> None:
        """The noise model's floor and s0 by maximum likelihood on the fitted pixels, and the
        median confidence (module docstring)."""
        r, c = [], []
        for q, o, cf in zip(res.Q, obs, conf):
            X = module.markers(q, res.p)
            for m in np.unique(o.pairs[:, 0]):
                sel = o.pairs[:, 0] == m
                r.append(np.linalg.norm(project(X[o.pairs[sel, 1]], cams[m]) - o.uv[sel], axis=1))
                c.append(cf[sel])
        r, c = np.concatenate(r), np.concatenate(c)
        ok = r < self.gate_px
        if ok.sum() >= 10:
            self.noise.floor, self.noise.s0 = fit_noise(r[ok], c[ok], self.noise.c_min)
            self.noise.c_ref = float(np.median(c[ok]))

    def _result(self, module, res, fps, enough, picks) -> KeypointStartResult:
        k = int(np.flatnonzero(enough)[0])
        return KeypointStartResult(res.Q[k], window_velocity(res.Q, enough, k, fps), res.p, k,
                                   float(res.rms), np.stack([c for c, _, _ in picks]),
                                   self.noise.s0)


def unseen_states(module, observed: np.ndarray, p) -> np.ndarray:
    """(N_STATE,) bool: the angles no marker of ``observed`` (N_MARKER,) bool moves (by the
    generated Jacobian's pattern at a pose off every axis). The start-up's fit leaves them
    where its first guess put them -- on the C3D-based cmu_karate take seen by 2 cameras, whose
    feet were outside one image, both knees folded to 148 degrees, 60 cm from the ankles that
    came into view later and fell outside the gate -- so they start at the neutral pose."""
    lo, hi = fit.state_bounds(module)
    q = np.clip(np.random.default_rng(0).uniform(-0.4, 0.4, module.N_STATE), lo + 1e-3, hi - 1e-3)
    moved = np.abs(module.markers_jacobian(q, p)).sum(axis=1) > 1e-9  # (N_MARKER, N_STATE)
    return ~moved[np.asarray(observed, bool)].any(axis=0)


def fit_noise(r: np.ndarray, conf: np.ndarray, c_min: float) -> tuple[float, float]:
    """(floor, s0) px of sigma(conf)^2 = floor^2 + (s0 / max(conf, c_min))^2 by maximum
    likelihood on pixel distances r (K,) of 2D isotropic Gaussian errors: minimise
    sum(log v + r^2 / (2 v)) over log floor, log s0 (scipy.optimize, Nelder-Mead)."""
    from scipy.optimize import minimize

    inv = 1.0 / np.maximum(conf, c_min) ** 2
    r2 = np.asarray(r, float) ** 2

    def nll(x):
        v = np.exp(2 * x[0]) + np.exp(2 * x[1]) * inv
        return float(np.sum(np.log(v) + r2 / (2 * v)))

    start = np.log(np.sqrt(np.mean(r2 / inv) / 2.0) + 1e-9)  # s0 alone, floor small
    x = minimize(nll, [start - 2.0, start], method="Nelder-Mead").x
    return float(np.exp(x[0])), float(np.exp(x[1]))


def window_velocity(Q: np.ndarray, enough: np.ndarray, k: int, fps: float) -> np.ndarray:
    """dq/dt (N_STATE,) at window frame k: the origin's (states 0-2) from a quadratic fitted
    over the frames with enough keypoints (numpy.polynomial), the angles' 0. The per-frame fits
    split a pose between redundant angles (the heading and the hips' yaw, a hip's swing and its
    thigh's abduction) differently from frame to frame, so their differences are no velocity:
    started with them the filter diverged on a simulated walk; from 0 it converges in a few
    frames (the initial velocity covariance allows it)."""
    t = np.flatnonzero(enough)
    qdot = np.zeros(Q.shape[1])
    if len(t) >= 3:
        qdot[:3] = np.polynomial.polynomial.polyfit((t - k) / fps, Q[t, :3], 2)[1]
    return qdot
