"""Association of labelled keypoints (markerless input): the label is known, the person is not.

A pose estimator names every keypoint (LHip, LKnee, ...) but reports several people per image
(the subject, bystanders, spurious skeletons) and sometimes swaps a left/right pair. Each camera's
detections are a :class:`gamodel.markerless.frames.LabelledPoints` table (per row the marker index
``kp``, the ``person`` and the detector confidence ``conf``). Per camera:

1. every detection's Mahalanobis distance d^2 to its own marker's prediction, with the
   innovation covariance S_mn = H P H^T + sigma(conf)^2 I, sigma(conf)^2 = floor^2 + (s0 /
   max(conf, c_min))^2 (the detector noise model, :class:`ConfidenceNoise`), and to its mirror
   marker's (LHip <-> RHip);
2. for each symmetric pair of the person both labellings are scored (sum of d^2, each capped at
   the gate) and the swap kept when it is lower by the flip's prior odds (2 ln((1 - p) / p),
   p = ``flip_prior``): a left/right flip is relabelled, not dropped;
3. the person with the most keypoints inside the gate (ties: the lowest capped cost) is the
   subject in this camera -- the prediction comes from the one tracked body, so the choice is the
   same person across cameras and frames (the reprojection consistency of the track); a camera
   where no person has ``min_inliers`` gated keypoints gives nothing (the subject is not there);
4. that person's keypoints inside the gate are assigned; another detected skeleton joins only
   as a fragment of the same body (the detector split it: no keypoint in common with the
   subject's, nearly all inside the gate), so two people are never mixed;
5. the subject's keypoints left outside the gate are taken back where two or more cameras agree
   on them (:func:`recover`): a limb the prediction lost is found again, since the views of a
   real keypoint triangulate to one point while a detector's outliers, independent per camera,
   do not.
One hypothesis with probability 1 is returned (the labels leave no combinatorics worth Murty).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from gamodel.track.association.hypotheses import JointHypothesis
from gamodel.vision.triangulate import triangulate_batch

__all__ = ["ConfidenceNoise", "KeypointAssociator"]


@dataclass
class ConfidenceNoise:
    """Detector noise model, px per image axis: sigma(conf)^2 = floor^2 + (s0 / max(conf,
    c_min))^2 -- a part the confidence does not predict (the keypoint's own ambiguity, the
    model's) and one that grows as the confidence falls. ``floor`` and ``s0`` are fitted on the
    start-up's reprojection residuals (gamodel.markerless.startup); ``c_ref``: the confidence
    whose sigma the filter's predicted S carries (the median of the start-up's keypoints)."""

    s0: float = 4.0
    c_min: float = 0.1
    c_ref: float = 0.6
    floor: float = 0.0

    def var(self, conf: np.ndarray) -> np.ndarray:
        """sigma(conf)^2 (px^2) of confidences (K,)."""
        return self.floor ** 2 + (self.s0 / np.maximum(np.asarray(conf, float), self.c_min)) ** 2

    @property
    def ref_var(self) -> float:
        return float(self.var(np.array([self.c_ref]))[0])


def _d2(res: np.ndarray, S: np.ndarray) -> np.ndarray:
    """r^T S^-1 r for residuals (K, 2) and covariances (K, 2, 2)."""
    a, b, c = S[:, 0, 0], S[:, 0, 1], S[:, 1, 1]
    return (c * res[:, 0] ** 2 - 2 * b * res[:, 0] * res[:, 1] + a * res[:, 1] ** 2) / (a * c - b * b)


class KeypointAssociator:
    """Per-keypoint gating with person choice and left/right flip tests (module docstring).

    mirror (N,) int: the marker index of every marker's other side (itself when none);
    noise: the shared ConfidenceNoise; gate_prob: the chi^2 (2 dof) gate; min_inliers: gated
    keypoints a person needs to be the subject in a camera; flip_prior: the prior probability
    of a left/right flip of a pair; recover_px: the agreement (px) of the views :func:`recover`
    takes back. After each call ``last_people``
    (M,) holds the person chosen per camera (-1: none) and ``last_flips`` the pairs relabelled."""

    def __init__(self, mirror, noise: ConfidenceNoise, gate_prob: float = 0.999,
                 min_inliers: int = 3, flip_prior: float = 0.01, recover_px: float = 25.0):
        self.mirror = np.asarray(mirror, dtype=np.intp)
        self.noise, self.min_inliers = noise, int(min_inliers)
        self.gate = -2.0 * math.log(1.0 - gate_prob)  # chi^2 quantile, 2 dof (closed form)
        # swap a pair only when its likelihood ratio beats the prior odds against a flip: two
        # close keypoints (the eyes, a few pixels apart) otherwise swap on noise alone (a
        # simulated walk: 1051 correct views relabelled for 184 flips undone at no margin)
        self.flip_margin = 2.0 * math.log((1.0 - flip_prior) / flip_prior)
        self.last_timings: dict = {}
        self.last_people = np.zeros(0, dtype=np.intp)
        self.last_flips = self.last_fragments = self.last_recovered = 0
        self.recover_px, self._outside = float(recover_px), []

    def associate(self, uv_pred, S, pd, valid, detections, cams_packed, image_sizes):
        """See :class:`gamodel.track.interfaces.Associator`; ``pd``, ``cams_packed`` and
        ``image_sizes`` unused (the labels replace the search they serve)."""
        t0 = time.perf_counter()
        M, N = np.asarray(valid).shape
        assign = np.full((M, N), -1, dtype=int)
        self.last_people, self.last_flips, total = np.full(M, -1, dtype=np.intp), 0, 0.0
        self.last_fragments = 0
        S_det = np.asarray(S, float) - np.eye(2) * self.noise.ref_var  # H P H^T alone
        self._outside = []  # (camera, marker, row) of the subject's keypoints outside the gate
        for m, det in enumerate(detections):
            if len(det) and hasattr(det, "kp") and len(det.kp) == len(det):
                total += self._camera(m, det, uv_pred[m], S_det[m], np.asarray(valid[m]), assign)
        self.last_recovered = recover(self._outside, detections, cams_packed, assign,
                                      self.recover_px) if self._outside else 0
        dt = time.perf_counter() - t0
        self.last_timings = {"total": dt, "n_blocks": 0}
        return [JointHypothesis(assign, -0.5 * total, 1.0)]

    def _distances(self, det, uv, S_det, valid, labels):
        """d^2 (K,) of each row as marker ``labels`` (inf where that marker is not valid)."""
        var = self.noise.var(det.conf)
        S = S_det[labels] + var[:, None, None] * np.eye(2)
        d2 = _d2(np.asarray(det) - uv[labels], S)
        return np.where(valid[labels], d2, np.inf)

    def _camera(self, m, det, uv, S_det, valid, assign) -> float:
        """Assign camera m's subject keypoints; returns their summed d^2."""
        own = self._distances(det, uv, S_det, valid, det.kp)
        flip = self._distances(det, uv, S_det, valid, self.mirror[det.kp])
        people = []
        for p in np.unique(det.person):
            rows = np.flatnonzero(det.person == p)
            labels, d2 = self._labelling(det.kp[rows], own[rows], flip[rows])
            n_in, cost = int((d2 < self.gate).sum()), float(np.minimum(d2, self.gate).sum())
            people.append((-n_in, cost, int(p), rows, labels, d2))
        people.sort(key=lambda x: (x[0], x[1]))
        if not people or -people[0][0] < self.min_inliers:
            return 0.0
        self.last_people[m] = people[0][2]
        total, taken = 0.0, np.zeros(len(valid), dtype=bool)
        for i, (neg_in, _, _, rows, labels, d2) in enumerate(people):
            if i and not self._fragment(-neg_in, labels, d2, taken):
                continue
            keep = d2 < self.gate
            assign[m, labels[keep]] = rows[keep]
            taken[labels[keep]] = True
            self._outside += [(m, int(n), int(r)) for n, r in zip(labels[~keep], rows[~keep])]
            self.last_flips += int((labels != det.kp[rows]).sum())
            self.last_fragments += int(i > 0)
            total += float(d2[keep].sum())
        return total

    def _fragment(self, n_in, labels, d2, taken) -> bool:
        """A further skeleton of the subject's own body: the detector split one person into
        parts (seen on real OpenPose output: upper and lower body as two people). None of its
        keypoints in the gate is one the subject already has there, and most of its keypoints
        are in the gate; a bystander's fall outside it."""
        inside = d2 < self.gate
        return (n_in >= self.min_inliers and not taken[labels[inside]].any()
                and n_in >= 0.6 * len(labels))

    def _labelling(self, kp, own, flip):
        """(labels, d^2) of one person's rows: every symmetric pair (both or one side seen) as
        detected, or swapped when that costs less by ``flip_margin`` (the flip's prior odds)."""
        capped = lambda d: np.minimum(d, self.gate)
        labels, d2 = kp.copy(), own.copy()
        row_of = {int(k): i for i, k in enumerate(kp)}
        for i, k in enumerate(kp.tolist()):
            j_mark = int(self.mirror[k])
            if j_mark <= k and j_mark != k and j_mark in row_of:
                continue  # the pair is decided from its first side
            if j_mark == k:
                continue
            j = row_of.get(j_mark)
            straight = capped(own[i]) + (capped(own[j]) if j is not None else 0.0)
            swapped = capped(flip[i]) + (capped(flip[j]) if j is not None else 0.0)
            if swapped + self.flip_margin < straight and (j is not None or flip[i] < self.gate):
                labels[i], d2[i] = j_mark, flip[i]
                if j is not None:
                    labels[j], d2[j] = k, flip[j]
        return labels, d2


def recover(outside, detections, cams_packed, assign, agree_px: float) -> int:
    """Give ``assign`` (M, N) the subject's keypoints left outside the gate ``outside``
    [(camera, marker, row)] whose views, with that marker's assigned ones, triangulate within
    ``agree_px`` of one point in two or more cameras (gamodel.vision.triangulate; the views
    beyond it dropped and the rest triangulated again, once: conservative, a view pulled far
    by one outlier is left out rather than a wrong view taken; dropping one worst view at a
    time took more back and did worse on the C3D-based truth takes). Without it a limb the prediction lost (a fast arm) stayed lost: its
    true keypoints fell outside the gate frame after frame. Returns the views taken back."""
    M, N = assign.shape
    uv, have, row = np.zeros((N, M, 2)), np.zeros((N, M), bool), np.full((N, M), -1)
    for m, n, r in outside:
        if assign[m, n] < 0 and not have[n, m]:
            uv[n, m], have[n, m], row[n, m] = np.asarray(detections[m])[r], True, r
    todo = np.flatnonzero(have.any(axis=1))
    for n in todo:
        for m in np.flatnonzero(assign[:, n] >= 0):
            uv[n, m], have[n, m] = np.asarray(detections[m])[assign[m, n]], True
    todo = todo[have[todo].sum(axis=1) >= 2]
    if not len(todo):
        return 0
    todo = todo[have[todo].sum(axis=1) >= 2]
    if not len(todo):
        return 0
    keep = have[todo]
    for _ in range(2):  # triangulate, drop the views that disagree, triangulate again
        _, res = triangulate_batch(uv[todo], cams_packed, keep)
        keep = keep & (np.nan_to_num(res, nan=np.inf) < agree_px)
    keep &= (keep.sum(axis=1) >= 2)[:, None] & (row[todo] >= 0)
    i, m = np.nonzero(keep)
    assign[m, todo[i]] = row[todo[i], m]
    return len(i)
