"""Keypoint truth from real marker recordings: joint centres from skin markers, seen by cameras.

A markerless benchmark needs a 3D truth that no tracker assumed. Here it comes from the shared
C3D recordings (the CMU/HDM05 41-marker set and Plug-in Gait): joint centres computed from the
markers with the clinical-gait rules below, projected into a rig, given the detector-like errors
of gamodel.data.sim.keypoint_noise, and kept in 3D to score the trackers against.

Joint centres (markers in metres; the rules are the ones gait labs use on these marker sets):

- hip: Harrington et al. 2007 (J Biomech 40:595) regression in the pelvis frame (origin mid-ASIS,
  z from LASI to RASI, x anterior from mid-PSIS to mid-ASIS made orthogonal to z, y = z x x):
  x = -0.24 PD - 9.9 mm, y = -0.30 PW - 10.9 mm, z = +-(0.33 PW + 7.3 mm), PW the inter-ASIS and
  PD the mid-ASIS-mid-PSIS distance; chosen because it needs no leg length and was the most
  accurate of the regressions Harrington compared against MRI. The CMU/HDM05 "waist" markers
  (FWT, BWT) stand in for ASIS and PSIS (they sit on the pelvis, a little above the spines).
- knee, ankle: the Plug-in Gait chord rule: the centre C lies in the plane of the proximal
  joint centre J, the segment's lateral wand marker W and the lateral marker M, on the far side
  of the line JM from W, with |C - M| = width / 2 + marker radius and (C - J) perpendicular to
  (C - M). Widths: knee 100 mm, ankle 70 mm (adult means; no subject measurements ship with
  these files); marker radius 7 mm (14 mm balls).
- elbow: the lateral elbow marker itself. The chord rule with the upper-arm marker (UPA, not a
  Plug-in Gait wand in the CMU/HDM05 set) doubled the forearm's length variation on these files
  (CV 4-5 % -> 7-15 %): a made-up elbow wobble a rigid tracker would be charged for.
- shoulder: Rab et al. 2002 (Gait Posture 15:113): 17 % of the acromion-acromion distance below
  the acromion marker along the thorax's up axis (mid T10/STRN -> mid C7/CLAV).
- wrist: midpoint of the radial and ulnar styloid markers (WRA, WRB).
- heel: the heel marker itself (detectors also mark the heel's surface).
- neck: midpoint of the two shoulder centres (OpenPose's Neck sits between the shoulders).

Face, head-top and toe keypoints have no marker rule here and are left out (missing in the
JSON, as a detector's undetected joint). Names are BODY_25B's; :data:`BODY_25B_INDEX` and
:data:`COCO_17_INDEX` give each joint's slot in those layouts.
"""

from __future__ import annotations

import numpy as np

from gamodel.errors import InputError

JOINTS = ("LHip", "RHip", "LKnee", "RKnee", "LAnkle", "RAnkle", "LHeel", "RHeel",
          "LShoulder", "RShoulder", "LElbow", "RElbow", "LWrist", "RWrist", "Neck")
BODY_25B_INDEX = {"LShoulder": 5, "RShoulder": 6, "LElbow": 7, "RElbow": 8, "LWrist": 9,
                  "RWrist": 10, "LHip": 11, "RHip": 12, "LKnee": 13, "RKnee": 14, "LAnkle": 15,
                  "RAnkle": 16, "Neck": 17, "LHeel": 21, "RHeel": 24}
COCO_17_INDEX = {k: v for k, v in BODY_25B_INDEX.items() if v < 17}  # BODY_25B's first 17 = COCO's
BODY_25B_SIZE = 25
PAIRS = tuple((JOINTS.index(n), JOINTS.index("R" + n[1:])) for n in JOINTS if n.startswith("L"))
BONES = (("LHip", "LKnee"), ("LKnee", "LAnkle"), ("RHip", "RKnee"), ("RKnee", "RAnkle"),
         ("LAnkle", "LHeel"), ("RAnkle", "RHeel"), ("LShoulder", "LElbow"), ("LElbow", "LWrist"),
         ("RShoulder", "RElbow"), ("RElbow", "RWrist"), ("LHip", "RHip"),
         ("LShoulder", "RShoulder"))

MARKER_RADIUS = 0.007  # m
WIDTH = {"knee": 0.100, "ankle": 0.070}  # m
# marker roles -> label per marker set (the side letter is prefixed)
MARKER_SETS = {
    "cmu41": {"asis": "FWT", "psis": "BWT", "thigh": "THI", "knee": "KNE", "shank": "SHN",
              "ankle": "ANK", "heel": "HEE", "shoulder": "SHO", "elbow": "ELB",
              "wrist_a": "WRA", "wrist_b": "WRB"},
    "plugin_gait": {"asis": "ASI", "psis": "PSI", "thigh": "THI", "knee": "KNE", "shank": "TIB",
                    "ankle": "ANK", "heel": "HEE", "shoulder": "SHO", "elbow": "ELB",
                    "wrist_a": "WRA", "wrist_b": "WRB"},
}
THORAX = ("C7", "CLAV", "T10", "STRN")


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def marker_set(labels) -> str:
    """'cmu41' or 'plugin_gait' from a recording's labels (subject prefixes ignored)."""
    bare = {str(lab).split(":")[-1] for lab in labels}
    for name, roles in MARKER_SETS.items():
        if {s + m for s in "LR" for m in roles.values()} | set(THORAX) <= bare:
            return name
    raise InputError("has neither the CMU/HDM05 41-marker set nor Plug-in Gait's (needs the "
                     "pelvis, thigh, knee, shank, ankle, heel, arm and thorax markers)",
                     key="recording")


def _getter(labels, points):
    index = {str(lab).split(":")[-1]: i for i, lab in enumerate(labels)}
    return lambda name: np.asarray(points[:, index[name]], float)


def harrington_hips(lasi, rasi, lpsi, rpsi) -> tuple[np.ndarray, np.ndarray]:
    """(left, right) hip joint centres (T, 3) m from ASIS/PSIS markers (T, 3) m (module docstring)."""
    origin, back = (lasi + rasi) / 2, (lpsi + rpsi) / 2
    z = _unit(rasi - lasi)
    fwd = origin - back
    x = _unit(fwd - np.sum(fwd * z, -1, keepdims=True) * z)
    y = np.cross(z, x)
    pw = np.linalg.norm(rasi - lasi, axis=-1, keepdims=True) * 1000.0  # mm, as the regression
    pd = np.linalg.norm(fwd, axis=-1, keepdims=True) * 1000.0
    ax, ay, az = -0.24 * pd - 9.9, -0.30 * pw - 10.9, 0.33 * pw + 7.3
    base = origin + (ax * x + ay * y) / 1000.0
    return base - az * z / 1000.0, base + az * z / 1000.0


def chord(J, W, M, d: float) -> np.ndarray:
    """Plug-in Gait chord rule (module docstring): the centre C (T, 3) from the proximal joint
    centre J, the wand W and the lateral marker M (T, 3), |C - M| = d metres."""
    MJ = J - M
    L = np.linalg.norm(MJ, axis=-1, keepdims=True)
    u = MJ / L
    w = W - M
    away = _unit(-(w - np.sum(w * u, -1, keepdims=True) * u))
    cos = d / L
    return M + d * (cos * u + np.sqrt(np.clip(1 - cos**2, 0, 1)) * away)


def joint_centres(labels, points) -> np.ndarray:
    """(T, len(JOINTS), 3) metres, in the recording's frame, NaN where a marker is missing."""
    roles, get = MARKER_SETS[marker_set(labels)], _getter(labels, points)
    m = {side + role: get(side + lab) for role, lab in roles.items() for side in "LR"}
    out = {}
    out["LHip"], out["RHip"] = harrington_hips(m["Lasis"], m["Rasis"], m["Lpsis"], m["Rpsis"])
    up = _unit((get("C7") + get("CLAV")) / 2 - (get("T10") + get("STRN")) / 2)
    span = np.linalg.norm(m["Lshoulder"] - m["Rshoulder"], axis=-1, keepdims=True)
    for s in "LR":
        out[s + "Knee"] = chord(out[s + "Hip"], m[s + "thigh"], m[s + "knee"], _d("knee"))
        out[s + "Ankle"] = chord(out[s + "Knee"], m[s + "shank"], m[s + "ankle"], _d("ankle"))
        out[s + "Heel"] = m[s + "heel"]
        out[s + "Shoulder"] = m[s + "shoulder"] - 0.17 * span * up
        out[s + "Elbow"] = m[s + "elbow"]
        out[s + "Wrist"] = (m[s + "wrist_a"] + m[s + "wrist_b"]) / 2
    out["Neck"] = (out["LShoulder"] + out["RShoulder"]) / 2
    return np.stack([out[n] for n in JOINTS], axis=1)


def _d(joint: str) -> float:
    return WIDTH[joint] / 2 + MARKER_RADIUS


def project_joints(cams, X) -> tuple[np.ndarray, np.ndarray]:
    """Joints X (T, J, 3) world metres -> (uv (T, C, J, 2) pixels, depth (T, C, J) metres along
    each optical axis); NaN where a joint is missing, behind a camera or outside its image."""
    from gamodel.vision.projection import depth as depth_of
    X = np.asarray(X, float)
    T, J = X.shape[:2]
    flat = X.reshape(-1, 3)
    ok = np.isfinite(flat).all(axis=1)
    uv = np.full((T, len(cams), J, 2), np.nan)
    dep = np.full((T, len(cams), J), np.nan)
    for c, cam in enumerate(cams):
        seen = np.zeros(len(flat), bool)
        seen[ok] = cam.visible(flat[ok])
        p = np.full((len(flat), 2), np.nan)
        p[seen] = cam.project(flat[seen])
        uv[:, c] = p.reshape(T, J, 2)
        dep[:, c] = np.where(seen, depth_of(np.nan_to_num(flat), cam.packed()), np.nan).reshape(T, J)
    return uv, dep
