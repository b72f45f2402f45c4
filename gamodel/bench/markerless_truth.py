"""The markerless benchmark's truth takes: real recordings' joint centres seen by the real rig.

Per recording of :data:`TAKES` (shared C3D files; none without ../shared/data):

1. joint centres from the markers (gamodel.data.sim.keypoint_truth), every ``step``-th frame of
   the window (video-like rates: 50-60 Hz), turned Z up and about the vertical by the
   recording's seeded heading (gamodel.bench.generalisation_real.heading_deg);
2. cameras: the real 4-camera Qualisys calibration of ../shared (portrait 1088 x 1920 video
   cameras, 3-4.5 m away), the subject's bounding-box centre moved onto the rig centre as in
   gamodel.bench.generalisation_real;
3. a second person: the same recording :data:`OTHER_LAG_S` later, moved :data:`OTHER_SHIFT_M`
   sideways (a real other body, so it is consistent across cameras in 3D, as a bystander is);
4. detections: the joints projected (NaN behind a camera or outside its image), with
   gamodel.data.sim.keypoint_noise's errors (its defaults: the second person in half the
   cameras), written as OpenPose JSON (BODY_25B slots) with the calibration beside them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gamodel.bench.generalisation_real import heading_deg, placement
from gamodel.bench.realdata import RIG, SHARED
from gamodel.data import render
from gamodel.data.sim import keypoint_truth as kt
from gamodel.data.sim.keypoint_noise import (
    KeypointNoise,
    apply_detailed,
    write_openpose_json,
)

OTHER_LAG_S = 2.0
OTHER_SHIFT_M = (0.0, 1.5, 0.0)
QUICK_FRAMES = 60
FULL_FRAMES = 600


@dataclass(frozen=True)
class TruthTake:
    """A recording window: name, file (under ../shared/data), (first, stop) frames, step."""

    name: str
    file: str
    frames: tuple
    step: int


TAKES = (
    TruthTake("tennis_serve", "mocap/ktk_tennis_serve.c3d", (0, 1092), 1),
    TruthTake("cmu_karate", "mocap/CMU_135_02_karate.c3d", (400, 2400), 2),
    TruthTake("hdm05_arms", "mocap/HDM05_bd_05-01_01_standing_arms.c3d", (3200, 5600), 2),
)


@dataclass(eq=False)
class Rendered:
    """A truth take made: joints (T, J, 3) world metres (kt.JOINTS order); cams; fps; noisy
    (keypoint_noise.NoisyKeypoints); uv_true (T, C, J, 2)."""

    name: str
    joints: np.ndarray
    cams: list
    fps: float
    noisy: object
    uv_true: np.ndarray


def available() -> bool:
    return (SHARED / "mocap").is_dir() and (SHARED / RIG).is_file()


def _joints(take: TruthTake, n_frames: int):
    """(joints (T, J, 3) recording frame, other body (T, J, 3), fps, up) of the window."""
    labels, points, fps, up = render.load_recording(SHARED / take.file)
    X = kt.joint_centres(labels, points)
    a, b = take.frames
    lag = round(OTHER_LAG_S * fps)
    idx = np.arange(a, b, take.step)[:n_frames]
    other = X[np.minimum(idx + lag, len(X) - 1)]
    return X[idx], other, fps / take.step, up


def make(take: TruthTake, quick: bool = False, seed: int = 0,
         noise: KeypointNoise | None = None) -> Rendered:
    """Render one truth take (module docstring)."""
    from gamodel.vision.camera import load_calibration
    X, other, fps, up = _joints(take, QUICK_FRAMES if quick else FULL_FRAMES)
    heading = heading_deg(take.name, seed)
    W = render.to_world(X, up, render.Placement(heading))
    cams = load_calibration(SHARED / RIG)
    place = placement("qualisys4", cams, W, heading)
    joints = render.to_world(X, up, place)
    other_w = render.to_world(other, up, place) + np.asarray(OTHER_SHIFT_M)
    uv, depth = kt.project_joints(cams, joints)
    o_uv, o_depth = kt.project_joints(cams, other_w)
    rng = np.random.default_rng([seed, 0x19])
    noisy = apply_detailed(uv, depth, list(kt.PAIRS), rng, noise, o_uv, o_depth)
    return Rendered(take.name, joints, cams, fps, noisy, uv)


def write(r: Rendered, folder: Path) -> tuple[list[Path], Path]:
    """OpenPose JSON folders (one per camera, named after it) and calibration.toml in
    ``folder``; returns (JSON folders in the calibration's order, calibration path)."""
    from gamodel.vision.camera import save_calibration
    folder.mkdir(parents=True, exist_ok=True)
    calib = folder / "calibration.toml"
    save_calibration(calib, r.cams)
    slots = [kt.BODY_25B_INDEX[n] for n in kt.JOINTS]
    n = r.noisy
    dirs = write_openpose_json(folder / "json", n.uv, n.conf, [c.name for c in r.cams], slots,
                               kt.BODY_25B_SIZE, n.extra, n.subject_slot)
    return dirs, calib
