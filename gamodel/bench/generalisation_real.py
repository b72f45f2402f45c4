"""Every shared real recording rendered into more rigs at a random heading, for label-free tracking.

The takes of issue 14 part 2 (gamodel.bench.generalisation runs the tracker, the NN baseline and
the labelled oracle on them and makes the table). Per recording of ../shared/data/mocap
(:data:`RECORDINGS`; a file that cannot be used is named with its reason in :data:`SKIPPED`):

1. the recording is turned Z up (a Y-up file by (x, y, z) -> (x, -z, y), gamodel.data.render),
   then rotated about the vertical by a seeded random heading in [0, 360) (one per recording
   and seed, the same in every rig), so the subject never faces the lab's +X by construction;
2. rigs: ``ring3``, ``ring4``, ``ring8``: ``render.auto_ring`` around the rotated trajectory of
   the take's frames (1.3-megapixel 1280 x 1024 sensors with a 60 deg horizontal field,
   f = 1109 px, 20 deg down, the whole trajectory within 80 % of the image: what optical
   motion-capture cameras of that class give); ``qualisys4``: the real 4-camera Qualisys
   calibration of ../shared, the rotated trajectory's bounding-box centre shifted horizontally
   onto the rig centre (realdata.rig_centre; height unchanged). Unlike the labelled rows
   (gamodel.bench.realdata) the walk is NOT lined up with the rig's long axis: that would choose
   the heading for the tracker;
3. detections: realdata's settings (0.7 px noise, P_D0 0.95, 1 false alarm per camera per frame,
   merge 2 px) with 14 mm marker balls hiding what lies behind them, limb capsules between marker
   pairs (legs; arms too for the full-body marker sets), and the recording's other markers as
   unlabelled clutter;
4. draw records how the take was made (heading, placement, rig, frames, fps) and how many frames
   each camera sees the subject (at least half of the model's markers detected).

The tracker gets the model's YAML values and its own start-up only: no subject file is fitted on
labelled frames of the same trial (the labelled-calibration rows stay in gamodel.bench.realdata).
"""

from __future__ import annotations

import json
import zlib
from dataclasses import asdict, dataclass, replace
from typing import Iterator

import numpy as np

from gamodel.bench.realdata import RIG, SETTINGS as REALDATA_SETTINGS, SHARED, rig_centre
from gamodel.bench.realdata_trials import (ARM_CAPSULES, BTS_LABELS, LEG_CAPSULES,
                                           PIG_LEG_CAPSULES, both_sides)
from gamodel.data import render

RIGS = ("ring3", "ring4", "ring8", "qualisys4")
SETTINGS = replace(REALDATA_SETTINGS, marker_diameter_mm=14.0)
RING_SIZE = (1280, 1024)  # pixels
RING_FOV_DEG = 60.0       # horizontal field of view
QUICK_FRAMES = 240
SEEN_FRACTION = 0.5       # a camera sees the subject in a frame: >= half the model's markers


@dataclass(frozen=True)
class Recording:
    """A shared recording and the packaged model that tracks it. frames: the evaluation window
    (first, stop) of the recording; capsules: ``A-B:R,...`` (render.parse_capsules, recording
    labels or model marker names); markers: (model marker, recording label) pairs where they
    differ; up: the file's up axis; notes: why this window (and what to know)."""

    name: str
    file: str
    model: str
    frames: tuple
    capsules: str
    up: str = "z"
    markers: tuple = ()
    notes: str = ""


HDM05_CAPSULES = both_sides(LEG_CAPSULES, ARM_CAPSULES)

RECORDINGS = (
    Recording("hdm05_walk", "mocap/HDM05_mm_01-02_03_locomotion.c3d", "hdm05_lower", (3240, 3990),
              HDM05_CAPSULES,
              notes="upright walking with a turn, 120 Hz; the window of the labelled rows "
                    "(gamodel.bench.realdata), so label-free and labelled compare"),
    Recording("cmu_karate", "mocap/CMU_135_02_karate.c3d", "hdm05_lower", (400, 2400),
              HDM05_CAPSULES,
              notes="CMU 135_02, 120 Hz: starts standing still (frames 400-520), then stepping, "
                    "punches (wrists up to 13 m/s) and four kicks (right at ~1120 and ~1360, left "
                    "at ~1720, right at ~2080; toes up to 8 m/s and 0.95 m high); the kicks "
                    "reach past hdm05_lower's walking joint limits (hip abduction, flexion)"),
    Recording("hdm05_arms", "mocap/HDM05_bd_05-01_01_standing_arms.c3d", "hdm05_lower",
              (3200, 5600), HDM05_CAPSULES,
              notes="HDM05 bd 05-01_01, 120 Hz: the fastest arm movements (overhead, wrists up "
                    "to 3.7 m/s, frames 3360-3840) as clutter beside a lower body that stands "
                    "still, then the only part where the legs move (steps, frames 4320-5600, "
                    "toes up to 2 m/s); the tracked legs move little in this recording"),
    Recording("tennis_serve", "mocap/ktk_tennis_serve.c3d", "plugin_gait_lower", (0, 1092),
              both_sides(PIG_LEG_CAPSULES, ARM_CAPSULES),
              notes="kineticstoolkit tennis serve, 50 Hz, Plug-in Gait full body: the whole "
                    "file, standing still then five serves (~150, 350, 550, 700, 900; wrists up "
                    "to 13 m/s, feet up to 5 m/s); tracked with plugin_gait_lower's literature "
                    "defaults"),
    Recording("bts_walk", "mocap/BTS_gait_walk.c3d", "bts_davis_lower", (360, 600),
              "RASI-RKNE:0.06,RKNE-RSHB:0.045,RHEE-RMET:0.03,LASI-LKNE:0.06,LKNE-LSHB:0.045,"
              "LHEE-LMET:0.03", up="y", markers=tuple(BTS_LABELS.items()),
              notes="Y-up file, 100 Hz; the part of the walkway the lab's cameras covered "
                    "(real gaps remain), as the labelled rows"),
    Recording("vicon_upper_limb", "mocap/ezc3d_Vicon_upperlimb.c3d", "vicon_upper_limb", (0, 580),
              "ACRO_tip-EPICl:0.045,EPICl-STYLr:0.035,STYLr-INDEX:0.025,T1-T10:0.06",
              notes="seated reaching, 100 Hz, the whole file; 37 untracked markers 1-3 cm from "
                    "tracked ones are the clutter"),
    Recording("c3dorg_walk", "mocap/c3dorg_Sample01_Eb015pi_walk.c3d", "cluster_lower", (0, 450),
              "RTH1-RTH4:0.06,RSK1-RSK4:0.05,LTH1-LTH4:0.06,LSK1-LSK4:0.05",
              notes="c3d.org Sample01, 50 Hz, the whole walk: 26 markers in tight 4-marker "
                    "clusters (the slow, fragile association of realdata's EXTRA_TRIALS)"),
)


def _skipped() -> dict:
    """{file: reason} for every shared recording with no entry in RECORDINGS (none today)."""
    folder = SHARED / "mocap"
    if not folder.is_dir():
        return {}
    used = {r.file for r in RECORDINGS}
    return {f"mocap/{p.name}": "no packaged model maps its marker set"
            for p in sorted(folder.iterdir())
            if p.suffix.lower() in (".c3d", ".trc") and f"mocap/{p.name}" not in used}


SKIPPED = _skipped()  # {recording file: why it has no takes}; the lead prints it


@dataclass
class RealTake:
    """One recording rendered into one rig. case: render.render's RenderCase (cams, detections,
    result with labels/members, markers_true (T, N, 3) m in the rig's world in the model's
    MARKER_NAMES order, fps); draw: how it was made (JSON-serialisable, see module docstring)."""

    name: str
    rig: str
    model: str
    case: render.RenderCase
    draw: dict


def recordings() -> tuple:
    """Every shared recording used (Recording: model, window, capsules, marker mapping, up axis)."""
    return RECORDINGS


def heading_deg(name: str, seed: int = 0) -> float:
    """The recording's seeded random heading in [0, 360) degrees (rotation about Z)."""
    rng = np.random.default_rng([int(seed), zlib.crc32(name.encode())])
    return round(float(rng.uniform(0.0, 360.0)), 1) % 360.0


def window(rec: Recording, quick: bool = False) -> tuple:
    """(first, stop) recording frames of a take: the window, or its first QUICK_FRAMES."""
    a, b = rec.frames
    return (a, min(b, a + QUICK_FRAMES)) if quick else (a, b)


def model_pairs(rec: Recording) -> list:
    """[(model marker name, recording label)] in the model's MARKER_NAMES order."""
    from gamodel.kinematics.parse import load_model
    mapping = dict(rec.markers)
    return [(n, mapping.get(n, n)) for n in load_model(rec.model).marker_names]


def load(rec: Recording):
    """(labels, points (T, N, 3) m with NaN gaps, fps, up axis) of a recording."""
    return render.load_recording(SHARED / rec.file, rec.up)


def tracked_world(data, pairs, frames, heading: float) -> np.ndarray:
    """(T, N, 3) model markers of frames (first, stop), Z up and turned by ``heading``."""
    labels, points, _, up = data
    idx = [render.resolve_label(labels, lab) for _, lab in pairs]
    a, b = frames
    return render.to_world(points[a:b, idx], up, render.Placement(heading))


def placement(rig: str, cams, W: np.ndarray, heading: float) -> render.Placement:
    """Rings: the heading alone (the ring is built around the subject); qualisys4: the heading,
    then the horizontal shift of the turned trajectory W's (T, N, 3) bounding-box centre onto
    the rig centre."""
    if rig != "qualisys4":
        return render.Placement(heading)
    P = W.reshape(-1, 3)
    P = P[np.isfinite(P).all(axis=1)]
    mid = (P.min(axis=0) + P.max(axis=0)) / 2
    c = rig_centre(cams)
    return render.Placement(heading, (float(c[0] - mid[0]), float(c[1] - mid[1]), 0.0))


def cameras(rig: str, W: np.ndarray):
    """(cameras, rig description) of ``rig`` for the turned trajectory W (T, N, 3)."""
    if rig == "qualisys4":
        from gamodel.vision.camera import load_calibration
        return load_calibration(SHARED / RIG), {"cameras": 4, "source": f"calibration {RIG}"}
    if rig not in RIGS:
        raise ValueError(f"unknown rig {rig!r} (one of {', '.join(RIGS)})")
    cams, desc = render.auto_ring(W, int(rig[4:]), fov_deg=RING_FOV_DEG, size=RING_SIZE)
    return cams, {**desc, "size": list(RING_SIZE), "focal_px": float(cams[0].K[0, 0])}


def seen_counts(case: render.RenderCase) -> dict:
    """How many frames each camera sees the subject (>= SEEN_FRACTION of the model's markers
    detected, labelled rows) or any of its markers, and how many frames >= 2 cameras see it."""
    res, T, M, N = case.result, case.n_frames, len(case.cams), len(case.names)
    hits = np.zeros((T, M, N), bool)
    ok = res.label >= 0
    hits[res.frame[ok], res.camera[ok], res.label[ok]] = True
    sees = hits.sum(axis=2) >= SEEN_FRACTION * N
    names = [c.name for c in case.cams]
    return {"seen_frames": dict(zip(names, map(int, sees.sum(axis=0)))),
            "any_marker_frames": dict(zip(names, map(int, hits.any(axis=2).sum(axis=0)))),
            "frames_seen_by_2": int((sees.sum(axis=1) >= 2).sum()), "n_frames": int(T)}


def render_take(rec: Recording, data, rig: str, quick: bool = False, seed: int = 0) -> RealTake:
    """Render one recording (data: :func:`load`) into one rig at its heading (module docstring)."""
    frames, heading, pairs = window(rec, quick), heading_deg(rec.name, seed), model_pairs(rec)
    W = tracked_world(data, pairs, frames, heading)
    cams, desc = cameras(rig, W)
    place = placement(rig, cams, W, heading)
    labels, points, fps, up = data
    case = render.render(labels, points, fps, pairs, cams=cams, clutter="rest",
                         capsules=render.parse_capsules(rec.capsules), settings=SETTINGS,
                         seed=seed, frames=frames, up=up, placement=place, source=rec.file)
    case.rig = desc
    return RealTake(rec.name, rig, rec.model, case, draw_for(rec, case, heading, quick, seed))


def draw_for(rec: Recording, case: render.RenderCase, heading: float, quick: bool,
             seed: int) -> dict:
    """The take's JSON-serialisable description (how it was drawn, what the cameras see)."""
    pl = case.placement
    return {"recording": rec.file, "model": rec.model, "heading_deg": heading,
            "placement": {"rotate_z_deg": float(pl.rotate_z_deg),
                          "shift": [float(x) for x in pl.shift]},
            "rig": case.rig, "frames": [int(case.first_frame), int(case.first_frame + case.n_frames)],
            "step": 1, "fps": float(case.fps), "up": rec.up, "quick": bool(quick), "seed": int(seed),
            "clutter": len(case.clutter), "capsules": rec.capsules,
            "settings": json.loads(json.dumps(asdict(case.settings))),  # tuples -> lists
            "notes": rec.notes + ("; quick: the window's first 240 frames" if quick else ""),
            **seen_counts(case)}


def real_takes(quick: bool = False, rigs=RIGS, seed: int = 0) -> Iterator[RealTake]:
    """Every recording x rig, lazily (one recording loaded at a time); nothing without ../shared."""
    if not (SHARED / "mocap").is_dir():
        return
    for rec in RECORDINGS:
        data = load(rec)
        for rig in rigs:
            yield render_take(rec, data, rig, quick, seed)
