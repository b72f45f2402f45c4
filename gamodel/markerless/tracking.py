"""The tracker with keypoints: the usual frame loop, filters and outputs, with three parts swapped.

- association: :class:`gamodel.track.association.keypoints.KeypointAssociator` (labels known,
  person and left/right flips chosen against the prediction);
- start-up: :class:`gamodel.markerless.startup.KeypointStart` (triangulated keypoints, lengths
  fitted with gamodel.fitting);
- measurement noise: the detector's confidence sets each pair's variance in the EKF and the
  particle filter updates (sigma(conf)^2 = floor^2 + (s0 / conf)^2, :class:`ConfidenceNoise`);
  the predicted S (gating, health flags) carries the variance at the start-up's median
  confidence;
- joint limits: an EKF estimate whose ball-joint angles leave the limits is first moved to the
  equivalent Euler coordinates inside them (:func:`gamodel.markerless.charts.rechart`), and only
  clipped where none are;
- a second gauge (:data:`TWIST_GAUGE`): the clavicles' common turn about the trunk's axis is
  the trunk's own twist (for every keypoint but the face, and nearly for that), so their mean
  is held near 0 as the model's gauge holds the hips' (docs/models.md, ``gauge``).
"""

from __future__ import annotations

import numpy as np

from gamodel.markerless.charts import ball_triples, hinge_pairs, rechart, unwrap_history
from gamodel.markerless.layouts import mirror
from gamodel.markerless.startup import KeypointStart
from gamodel.track.association.keypoints import ConfidenceNoise, KeypointAssociator
from gamodel.track.filters.ekf import EKFStage
from gamodel.track.filters.pf import Hypothesis, PFStage
from gamodel.track.filters.stage import chosen_pairs, frame_pairs, mean_nis
from gamodel.track.tracker import Tracker

# Angles whose mean turns the shoulders' line as the trunk's twist does (both clavicles' z turn
# them the same way: +y and -y rods alike): left free they drift against trunk_z until a
# clavicle stops at its bound (measured on the C3D-based tennis_serve take: trunk_z -40,
# both clavicles' z +30, and the shoulders 20 mm off in still frames).
TWIST_GAUGE = ("l_clavicle_z", "r_clavicle_z")


def twist_gauge(module) -> np.ndarray:
    """The gauge row (1, N_STATE) holding the mean of :data:`TWIST_GAUGE`, or (0, N_STATE)."""
    names = list(module.STATE_NAMES)
    G = np.zeros((0, len(names)))
    if all(n in names for n in TWIST_GAUGE):
        G = np.zeros((1, len(names)))
        G[0, [names.index(n) for n in TWIST_GAUGE]] = 1.0 / len(TWIST_GAUGE)
    return G


class ConfidenceEKFStage(EKFStage):
    """EKFStage whose update weighs each chosen pair by its detector confidence."""

    noise: ConfidenceNoise
    triples: list = ()
    hinges: list = ()
    gauge2: np.ndarray = np.zeros((0, 0))

    def update_gauge(self) -> None:
        super().update_gauge()
        if len(self.gauge2):
            q = self.ekf.x[: self.nq]
            sigma = float(getattr(self.module, "GAUGE_SIGMA", np.radians(2.0)))
            self.ekf.update(np.zeros(len(self.gauge2)), self.gauge2 @ q, self.gauge2, sigma ** 2)

    def _enforce_limits(self) -> None:
        rechart(self.ekf.x, self.ekf.P, self.triples, self.module.LIMITS, self.pm.vel_index,
                self.hinges)
        super()._enforce_limits()

    def predicted(self, p):
        self.r_var = self.noise.ref_var
        return super().predicted(p)

    def update(self, hyps, dets, uv, S):
        assign = hyps[0].assign if hyps else np.full((self.M, self.N), -1)
        conf = _pair_confidence(assign, dets)
        if conf is None:
            return super().update(hyps, dets, uv, S)
        # EKF.update takes a diagonal R (2K,): the variance of each chosen pair, u and v alike
        self.r_var = np.repeat(self.noise.var(conf), 2)
        try:
            return super().update(hyps, dets, uv, S)
        finally:
            self.r_var = self.noise.ref_var


class ConfidencePFStage(PFStage):
    """PFStage whose update weighs each chosen pair by its detector confidence.

    The particle filter takes one variance R = r_var I; a diagonal R = diag(v) is the same
    likelihood (and linearised proposal) after each measurement row, of every particle's
    prediction, of the Jacobian and of the detection alike, is scaled by sqrt(r_var / v_i),
    up to log det R, which is the same for every particle. The keypoint associator gives one
    hypothesis, so no mixture weight depends on that constant."""

    noise: ConfidenceNoise

    def update(self, hyps, dets, uv, S):
        conf = _pair_confidence(hyps[0].assign, dets) if len(hyps) == 1 else None
        if conf is None:
            return super().update(hyps, dets, uv, S)
        h = hyps[0]
        rows, z, pairs = frame_pairs(h.assign, dets)
        w = np.repeat(np.sqrt(self.r_var / self.noise.var(conf)), 2)
        Y = self._Y.copy()
        Y[:, rows] *= w
        H = None if self._H is None else self._H.copy()
        if H is not None:
            H[rows] *= w[:, None]
        fh = [Hypothesis(rows, z * w, float(h.prob), float(self._log_area[pairs[:, 0]].sum()))]
        self.pf.update(Y, fh, self.r_var, H)
        return h.assign, mean_nis(z, pairs, uv, S)


def _pair_confidence(assign: np.ndarray, dets: list):
    """Confidence (K,) of the chosen pairs in chosen_pairs' order, None without labels."""
    if not all(hasattr(d, "conf") and len(d.conf) == len(d) for d in dets):
        return None
    k, _ = chosen_pairs(assign, dets)
    if k.size == 0:
        return None
    conf = np.concatenate([d.conf for d in dets])
    offs = np.cumsum([0] + [len(d) for d in dets[:-1]])
    return conf[offs[k // assign.shape[1]] + assign.ravel()[k]]


class KeypointTracker(Tracker):
    """Tracker with the keypoint associator, start-up and confidence-weighted EKF."""

    def __init__(self, module, cams, fps, config=None, noise: ConfidenceNoise | None = None,
                 min_inliers: int = 3):
        self.noise = noise or ConfidenceNoise(s0=float(module.MEASUREMENT_NOISE_PX))
        names = list(module.MARKER_NAMES)
        mir = [names.index(mirror(n)) if mirror(n) in names else i for i, n in enumerate(names)]
        gate = (config.association.gate_prob if config is not None else 0.999)
        assoc = KeypointAssociator(mir, self.noise, gate, min_inliers)
        super().__init__(module, cams, fps, config, associator=assoc,
                         initialiser=KeypointStart(self.noise))

    def run(self, detections, n_frames=None, init_state=None, progress=None):
        self.initialiser.take = detections if hasattr(detections, "per_camera") else None
        result = super().run(detections, n_frames, init_state, progress)
        if self.cfg.filter.kind == "ekf":  # the EKF's recharted angles, continuous for --smooth
            triples = ball_triples(self.module)
            unwrap_history(result, triples, hinge_pairs(self.module, triples), self.pm.vel_index)
        return result

    def start(self, q, q_dot=None) -> None:
        super().start(q, q_dot)
        self.stage.r_var = self.noise.ref_var  # the start-up may have fitted s0 (the PF's R)

    def make_stage(self, rng=None, samples: bool = True):
        if self.cfg.filter.kind == "ekf":
            stage = ConfidenceEKFStage(self.module, self.be, self.pm, self.cams_packed, self.sizes)
            stage.triples = ball_triples(self.module)
            stage.hinges = hinge_pairs(self.module, stage.triples)
            stage.gauge2 = twist_gauge(self.module)
        elif self.cfg.filter.kind == "pf":
            f = self.cfg.filter
            stage = ConfidencePFStage(
                self.module, self.be, self.pm, self.cams_packed, self.sizes,
                n_particles=f.n_particles, rng=self.rng if rng is None else rng,
                proposal=f.proposal, keep_samples=self.cfg.outputs.keep_samples and samples,
                estimate=f.estimate)
        else:
            return super().make_stage(rng, samples)  # the tracker's error for another kind
        stage.noise = self.noise
        stage.r_var = self.noise.ref_var
        return stage
