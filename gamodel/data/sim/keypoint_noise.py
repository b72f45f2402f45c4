"""Detector-like errors for projected 2D keypoints, and writers of the result (long CSV, OpenPose JSON).

A 2D pose estimator (OpenPose, RTMPose, ...) does not measure a joint the way a camera measures a
bright marker; its errors have a structure the tracker has to survive, and the model here imitates
that structure (all draws from the caller's ``rng``, in a fixed order, so a seed fixes the take):

- pixel noise: isotropic Gaussian, sigma growing linearly with the keypoint's depth from
  ``sigma_near_px`` at ``depth_near_m`` to ``sigma_far_px`` at ``depth_far_m`` (clipped outside);
- outliers: a fraction ``outlier_rate`` of the detections moved by a distance uniform in
  ``outlier_px`` in a uniform direction (a limb put on the wrong blob);
- confidence: ``exp(-error / conf_scale_px)`` plus Gaussian jitter ``conf_jitter``, clipped to
  [``conf_floor``, 1], where error is the pixel distance of the detection from the true keypoint
  before any flip, so confidence carries information about the error;
- dropped joints: runs of ``drop_frames`` frames (per camera and keypoint) in which the joint is
  missing (uv NaN, confidence 0); ``drop_rate`` is the expected fraction of detections dropped;
- left/right flips: runs of ``flip_frames`` frames (per camera and symmetric pair) in which the two
  keypoints of a pair swap places; the confidences stay those of the positions, high, as real
  detectors report them; ``flip_rate`` is the expected fraction of (frame, camera, pair) flipped;
- a second person: in a fraction ``extra_camera_rate`` of the cameras (at least one when > 0) a
  second body is detected in every frame, with the same noise; it is the caller's second body
  (``other_uv``, ``other_depth``: e.g. another take projected) or, without one, the subject's own
  keypoints ``extra_lag_frames`` later, shifted by ``extra_shift_px`` in a random direction.

Rates are expected fractions; runs may overlap, so a realised fraction is slightly below its
rate when rate x run length is not small.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np

from gamodel.errors import InputError
from gamodel.io.atomic import atomic_write


@dataclass(frozen=True)
class KeypointNoise:
    """Knobs of the error model (pixels, metres, fractions, frames)."""

    sigma_near_px: float = 3.0
    sigma_far_px: float = 10.0
    depth_near_m: float = 2.0
    depth_far_m: float = 8.0
    outlier_rate: float = 0.02
    outlier_px: tuple = (15.0, 50.0)
    conf_scale_px: float = 20.0
    conf_jitter: float = 0.05
    conf_floor: float = 0.05
    drop_rate: float = 0.03
    drop_frames: int = 5
    flip_rate: float = 0.01
    flip_frames: int = 4
    extra_camera_rate: float = 0.5
    extra_lag_frames: int = 30
    extra_shift_px: float = 150.0

    def check(self) -> None:
        """Raise InputError naming the first knob out of its range."""
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name.endswith("_rate") and not 0.0 <= v <= 1.0:
                raise InputError(f"must be in [0, 1] (got {v})", key=f"keypoint noise {f.name}")
            if f.name.endswith("_frames") and int(v) < 1:
                raise InputError(f"must be >= 1 (got {v})", key=f"keypoint noise {f.name}")
        if not 0 < self.depth_near_m < self.depth_far_m:
            raise InputError("depth_near_m must be > 0 and below depth_far_m "
                             f"(got {self.depth_near_m}, {self.depth_far_m})", key="keypoint noise")


@dataclass(frozen=True, eq=False)
class NoisyKeypoints:
    """What :func:`apply_detailed` returns (F frames, C cameras, K keypoints, P extra people).

    uv (F, C, K, 2) pixels, NaN where missing; conf (F, C, K) in [0, 1], 0 where missing;
    extra (F, C, P, K, 3) u, v, confidence of the other people, NaN where a camera has none;
    sigma_px (F, C, K) the noise level drawn from; error_px (F, C, K) the distance of each
    detection from its true keypoint before flips; flipped (F, C, K) True where the keypoint
    took its partner's place; dropped (F, C, K); outlier (F, C, K); subject_slot (F, C) the
    subject's index among the people a writer lists (the others are ``extra`` in order).
    """

    uv: np.ndarray
    conf: np.ndarray
    extra: np.ndarray
    sigma_px: np.ndarray
    error_px: np.ndarray
    flipped: np.ndarray
    dropped: np.ndarray
    outlier: np.ndarray
    subject_slot: np.ndarray


def apply(uv, depth, pairs, rng, settings: KeypointNoise | None = None, other_uv=None,
          other_depth=None):
    """Detector-like errors on true keypoint projections -> (uv_noisy, conf, extra_people).

    uv (F, C, K, 2) true pixel positions (NaN: not visible), depth (F, C, K) metres along each
    camera's optical axis, pairs [(left index, right index), ...] symmetric keypoints, rng a
    numpy Generator; other_uv / other_depth (F, C, K, ...) an optional second body. Returns
    uv_noisy (F, C, K, 2), conf (F, C, K) and extra_people (F, C, P, K, 3) as in
    :class:`NoisyKeypoints` (:func:`apply_detailed` also returns what was done to each detection).
    """
    r = apply_detailed(uv, depth, pairs, rng, settings, other_uv, other_depth)
    return r.uv, r.conf, r.extra


def apply_detailed(uv, depth, pairs, rng, settings=None, other_uv=None,
                   other_depth=None) -> NoisyKeypoints:
    """:func:`apply` with the draws exposed (see :class:`NoisyKeypoints`)."""
    s = settings or KeypointNoise()
    s.check()
    uv, depth = _checked(uv, depth, pairs)
    noisy, conf, sigma, err, outl = _detect(uv, depth, rng, s)
    noisy, conf, flipped = _flip(noisy, conf, pairs, rng, s)
    dropped = _runs(rng, conf.shape, s.drop_rate, s.drop_frames) & np.isfinite(noisy[..., 0])
    noisy[dropped], conf[dropped] = np.nan, 0.0
    extra = _extra_people(uv, depth, rng, s, other_uv, other_depth)
    slot = rng.integers(0, 2, size=uv.shape[:2]) * np.isfinite(extra[:, :, 0, :, 0]).any(-1)
    return NoisyKeypoints(noisy, conf, extra, sigma, err, flipped, dropped, outl, slot)


def _checked(uv, depth, pairs):
    uv, depth = np.asarray(uv, float), np.asarray(depth, float)
    if uv.ndim != 4 or uv.shape[-1] != 2 or depth.shape != uv.shape[:3]:
        raise InputError(f"uv must be (F, C, K, 2) and depth (F, C, K) (got {uv.shape}, "
                         f"{depth.shape})", key="keypoints")
    K = uv.shape[2]
    if any(not (0 <= a < K and 0 <= b < K and a != b) for a, b in pairs):
        raise InputError(f"must be pairs of distinct indices in 0..{K - 1} (got {pairs})",
                         key="keypoint pairs")
    return uv, depth


def sigma_for_depth(depth, s: KeypointNoise) -> np.ndarray:
    """Pixel noise sigma (px) for depths (m): linear from near to far, clipped outside."""
    t = np.clip((np.asarray(depth, float) - s.depth_near_m) / (s.depth_far_m - s.depth_near_m), 0, 1)
    return s.sigma_near_px + t * (s.sigma_far_px - s.sigma_near_px)


def _detect(uv, depth, rng, s: KeypointNoise):
    """Pixel noise, outliers and the confidence that follows from the error."""
    sigma = sigma_for_depth(np.nan_to_num(depth, nan=s.depth_far_m), s)
    offset = rng.normal(0.0, 1.0, uv.shape) * sigma[..., None]
    outl = rng.random(sigma.shape) < s.outlier_rate
    size = rng.uniform(*s.outlier_px, size=sigma.shape)
    ang = rng.uniform(0.0, 2 * np.pi, size=sigma.shape)
    jump = np.stack([np.cos(ang), np.sin(ang)], -1) * size[..., None]
    offset = np.where(outl[..., None], offset + jump, offset)
    err = np.linalg.norm(offset, axis=-1)
    conf = np.exp(-err / s.conf_scale_px) + rng.normal(0.0, s.conf_jitter, err.shape)
    conf = np.clip(conf, s.conf_floor, 1.0)
    seen = np.isfinite(uv).all(-1)
    conf[~seen] = 0.0
    return uv + offset, conf, sigma, np.where(seen, err, np.nan), outl & seen


def _runs(rng, shape, rate: float, length: int) -> np.ndarray:
    """Boolean mask over (F, ...): runs of ``length`` frames starting with probability
    rate / length, so that about ``rate`` of the entries are covered."""
    starts = rng.random(shape) < rate / length
    mask = starts.copy()
    for k in range(1, length):
        mask[k:] |= starts[:-k]
    return mask


def _flip(uv, conf, pairs, rng, s: KeypointNoise):
    """Swap the detections (and confidences) of symmetric pairs over runs of frames."""
    F, C = uv.shape[:2]
    flipped = np.zeros(conf.shape, bool)
    runs = _runs(rng, (F, C, max(len(pairs), 1)), s.flip_rate, s.flip_frames)
    out_uv, out_conf = uv.copy(), conf.copy()
    for p, (a, b) in enumerate(pairs):
        m = runs[:, :, p]
        out_uv[m, a], out_uv[m, b] = uv[m, b], uv[m, a]
        out_conf[m, a], out_conf[m, b] = conf[m, b], conf[m, a]
        flipped[m, a] = flipped[m, b] = True
    return out_uv, out_conf, flipped


def _extra_people(uv, depth, rng, s: KeypointNoise, other_uv, other_depth) -> np.ndarray:
    """(F, C, 1, K, 3) the second person's detections in the chosen cameras, NaN elsewhere."""
    C = depth.shape[1]
    n = round(s.extra_camera_rate * C) if s.extra_camera_rate > 0 else 0
    cams = rng.choice(C, size=max(n, 1 if s.extra_camera_rate > 0 else 0), replace=False)
    if other_uv is None:
        other_uv, other_depth = _lagged_copy(uv, depth, rng, s)
    o_uv, o_conf, *_ = _detect(np.asarray(other_uv, float), np.asarray(other_depth, float), rng, s)
    person = np.concatenate([o_uv, o_conf[..., None]], axis=-1)
    person[~np.isfinite(o_uv).all(-1)] = np.nan
    shown = np.isin(np.arange(C), cams)[None, :, None, None]
    return np.where(shown, person, np.nan)[:, :, None]


def _lagged_copy(uv, depth, rng, s: KeypointNoise):
    """The subject ``extra_lag_frames`` later (wrapping), shifted per camera in the image."""
    lag = np.roll(uv, -s.extra_lag_frames, axis=0)
    ang = rng.uniform(0.0, 2 * np.pi, size=uv.shape[1])
    shift = np.stack([np.cos(ang), np.sin(ang)], -1) * s.extra_shift_px
    return lag + shift[None, :, None, :], np.roll(depth, -s.extra_lag_frames, axis=0)


# ----------------------------------------------------------------------------- writers

def _people(uv, conf, extra, slot, f: int, c: int) -> list[np.ndarray]:
    """(K, 3) u, v, confidence of every person in frame f, camera c; the subject at its slot."""
    subject = np.concatenate([uv[f, c], conf[f, c, :, None]], axis=1)
    others = [] if extra is None else [e for e in extra[f, c] if np.isfinite(e[:, 0]).any()]
    people = list(others)
    people.insert(min(int(slot[f, c]) if slot is not None else 0, len(people)), subject)
    return people


def write_long_csv(path, uv, conf, names, cameras, extra=None, subject_slot=None) -> None:
    """The long CSV ``frame,camera,keypoint,u,v,confidence,person``: one row per detected
    keypoint and person (``person`` numbers the people of a frame and camera, as a JSON frame's
    list does; missing keypoints have no row)."""
    lines = ["frame,camera,keypoint,u,v,confidence,person"]
    F, C = np.shape(conf)[:2]
    for f in range(F):
        for c in range(C):
            for i, person in enumerate(_people(uv, conf, extra, subject_slot, f, c)):
                lines += [f"{f},{cameras[c]},{names[k]},{p[0]:.3f},{p[1]:.3f},{p[2]:.4f},{i}"
                          for k, p in enumerate(person) if np.isfinite(p).all() and p[2] > 0]
    with atomic_write(path) as fh:
        fh.write("\n".join(lines) + "\n")


def openpose_frame(people, layout_index, layout_size: int) -> dict:
    """One OpenPose JSON frame: each person's keypoints at their layout slots, 0, 0, 0 where
    missing (OpenPose's own convention)."""
    out = []
    for person in people:
        flat = np.zeros((layout_size, 3))
        ok = np.isfinite(person).all(1) & (person[:, 2] > 0)
        flat[np.asarray(layout_index)[ok]] = person[ok]
        out.append({"person_id": [-1], "pose_keypoints_2d": [round(float(x), 4) for x in flat.ravel()]})
    return {"version": 1.3, "people": out}


def write_openpose_json(folder, uv, conf, cameras, layout_index, layout_size: int, extra=None,
                        subject_slot=None) -> list[Path]:
    """OpenPose JSON folders, ``folder/<camera>_json/<camera>_<frame:012d>_keypoints.json``, one
    per camera (what OpenPose writes and Pose2Sim reads); layout_index (K,) the layout slot of
    each keypoint, layout_size the layout's keypoint count (25 for BODY_25B). Returns the folders."""
    dirs = []
    for c, cam in enumerate(cameras):
        d = Path(folder) / f"{cam}_json"
        d.mkdir(parents=True, exist_ok=True)
        for f in range(np.shape(conf)[0]):
            frame = openpose_frame(_people(uv, conf, extra, subject_slot, f, c), layout_index,
                                   layout_size)
            with atomic_write(d / f"{cam}_{f:012d}_keypoints.json") as fh:
                json.dump(frame, fh)
        dirs.append(d)
    return dirs
