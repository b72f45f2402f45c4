"""A simulated markerless take: the built-in walking on a keypoint model, seen by a ring of
cameras through a detector-like error model (gamodel.data.sim.keypoint_noise: depth-growing
noise, confidence from the error, outliers, dropped joints, left/right flips, a second person).

The legs and pelvis follow gamodel.data.sim.motions.walking (computed on two_legs, whose joint
names the keypoint models share); the arms swing against the legs, the trunk and head stay
upright. The truth is the model's markers at that motion with the YAML lengths (the subject).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.data.sim import keypoint_noise
from gamodel.data.sim.motions import walking
from gamodel.data.sim.scene import default_rig
from gamodel.markerless.layouts import keypoint_names, symmetric_pairs
from gamodel.markerless.readers import Keypoints
from gamodel.runtime import loader
from gamodel.vision.camera import pack_cameras
from gamodel.vision.projection import depth, project


@dataclass
class SimulatedTake:
    """module, cams (list of Camera), fps, keypoints (Keypoints, the layout's order), truth
    (T, N, 3) metres (model marker order), Q (T, N_STATE) the true states, draws: what the
    error model did (keypoint_noise.NoisyKeypoints)."""

    module: object
    cams: list
    fps: float
    keypoints: Keypoints
    truth: np.ndarray
    Q: np.ndarray
    draws: object


def walking_states(module, fps: float, duration: float, seed: int) -> np.ndarray:
    """(T, N_STATE) walking for a keypoint model (module docstring)."""
    legs = loader.load("two_legs")
    Q2 = walking(legs, fps, duration, seed)
    Q = np.zeros((len(Q2), module.N_STATE))
    names = list(module.STATE_NAMES)
    for j, n in enumerate(legs.STATE_NAMES):
        if n in names:
            Q[:, names.index(n)] = Q2[:, j]
    thigh = {s: Q2[:, list(legs.STATE_NAMES).index(f"{s}_thigh_y")] for s in "lr"}
    for s, other in (("l", "r"), ("r", "l")):
        Q[:, names.index(f"{s}_upper_arm_y")] = -0.6 * thigh[other]  # arms swing against legs
        Q[:, names.index(f"{s}_forearm_angle")] = np.deg2rad(20.0)
    return Q


def project_all(X: np.ndarray, cams) -> tuple[np.ndarray, np.ndarray]:
    """uv (T, M, N, 2) and depth (T, M, N) of points X (T, N, 3); NaN uv behind a camera."""
    packed = pack_cameras(cams)
    uv = np.stack([project(X, c) for c in packed], axis=1)
    z = np.stack([depth(X, c) for c in packed], axis=1)
    uv[z <= 0] = np.nan
    return uv, z


def simulate(layout: str = "body_25b", cameras: int = 4, duration: float = 4.0,
             fps: float = 60.0, seed: int = 0, noise: keypoint_noise.KeypointNoise | None = None
             ) -> SimulatedTake:
    """Simulate a walking take's keypoints (module docstring)."""
    module = loader.load(layout.lower())
    names = list(keypoint_names(layout))
    Q = walking_states(module, fps, duration, seed)
    X = module.markers_batch(Q)
    cams, _ = default_rig("walking", cameras)
    order = [list(module.MARKER_NAMES).index(n) for n in names]
    uv, z = project_all(X[:, order], cams)
    rng = np.random.default_rng(seed)
    d = keypoint_noise.apply_detailed(uv, z, symmetric_pairs(names), rng, noise)
    return SimulatedTake(module, cams, fps, _keypoints(d, names, cams), X, Q, d)


def _keypoints(d, names, cams) -> Keypoints:
    """The subject and the extra people as a Keypoints table, the subject at its slot."""
    F, C, K = d.conf.shape
    P = 1 + d.extra.shape[2]
    uv, conf = np.full((F, C, P, K, 2), np.nan), np.zeros((F, C, P, K))
    for f in range(F):
        for c in range(C):
            people = [e for e in d.extra[f, c] if np.isfinite(e[:, 0]).any()]
            subject = np.concatenate([d.uv[f, c], d.conf[f, c, :, None]], axis=1)
            people.insert(min(int(d.subject_slot[f, c]), len(people)), subject)
            for i, p in enumerate(people):
                ok = np.isfinite(p).all(axis=1) & (p[:, 2] > 0)
                uv[f, c, i][ok], conf[f, c, i][ok] = p[ok, :2], p[ok, 2]
    return Keypoints(tuple(c.name for c in cams), tuple(names), uv, conf)


def triangulated(take: SimulatedTake, gate_px: float = 30.0) -> np.ndarray:
    """(T, N, 3) per-frame triangulation of the take's keypoints (the subject chosen per frame
    as the start-up chooses it, gamodel.markerless.startup): the model-free baseline."""
    from gamodel.markerless.frames import KeypointFrames, marker_index
    from gamodel.markerless.startup import choose_people

    kps, module = take.keypoints, take.module
    det = KeypointFrames(kps, marker_index(kps.names, module.MARKER_NAMES), range(len(take.cams)))
    cams = pack_cameras(take.cams)
    return np.stack([choose_people(det.per_camera(k), cams, module.N_MARKER, gate_px)[1]
                     for k in range(det.n_frames)])


def score(take: SimulatedTake, X: np.ndarray) -> dict:
    """RMSE (mm) of estimated markers X (T, N, 3) against the truth, overall and per keypoint,
    and the share of (frame, keypoint) estimated."""
    d2 = np.sum((np.asarray(X, float) - take.truth) ** 2, axis=2) * 1e6
    with np.errstate(invalid="ignore"):
        per = np.sqrt(np.nanmean(d2, axis=0))
    return {"rmse_mm": float(np.sqrt(np.nanmean(d2))), "complete": float(np.isfinite(d2).mean()),
            "per_keypoint_rmse_mm": dict(zip(take.module.MARKER_NAMES, np.round(per, 2).tolist()))}
