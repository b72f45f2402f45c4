"""The full-body marker-set models (plugin_gait_full, hdm05_full): their conventions, their
generated Jacobians, and the label matching that picks them (and the others) for the shared
recordings. Their fit residuals are the markersets benchmark (docs/models.md)."""

from pathlib import Path

import numpy as np
import pytest

from gamodel.kinematics import labels as lab
from gamodel.kinematics.parse import load_model
from gamodel.kinematics.spec import standard_model_path
from gamodel.runtime import loader

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "mocap"
needs_shared = pytest.mark.skipif(not SHARED.is_dir(), reason="../shared/data absent")
FULL = ("plugin_gait_full", "hdm05_full")
UPPER = ["C7", "T10", "CLAV", "STRN", "LFHD", "RFHD", "LBHD", "RBHD"] + [
    f"{s}{m}" for s in "LR" for m in ("SHO", "UPA", "ELB", "FRM", "WRA", "WRB", "FIN")]


@pytest.mark.parametrize("name,lower,back", [("plugin_gait_full", "plugin_gait_lower", "RBAK"),
                                             ("hdm05_full", "hdm05_lower", "RBAC")])
def test_full_body_is_its_lower_body_plus_the_upper_set(name, lower, back):
    spec, low = load_model(name), load_model(lower)
    assert set(spec.marker_names) == set(low.marker_names) | set(UPPER) | {back}
    assert all(c.estimate for m in spec.markers for c in m.offset)
    same = {s.name: s for s in low.segments}
    for s in (s for s in spec.segments if s.name in same):  # copied (hdm05_full's hips: AAOS)
        assert (s.parent, s.length, s.direction, s.joint.type) == (
            same[s.name].parent, same[s.name].length, same[s.name].direction, same[s.name].joint.type)
    root = spec.segments[0]
    assert root.parent == spec.origin.name and root.joint.axes == "zyx"  # the root heading
    assert root.joint.limits[0][1] - root.joint.limits[0][0] > 2 * np.pi


@pytest.mark.parametrize("name", FULL)
def test_right_offsets_mirror_the_left_ones_in_y(name):
    spec = load_model(name)
    marks = {m.name: m for m in spec.markers}
    pairs = [(n, "R" + n[1:]) for n in marks if n.startswith("L") and "R" + n[1:] in marks]
    assert len(pairs) >= 16
    for left, right in pairs:
        lo, ro = ([c.value for c in marks[k].offset] for k in (left, right))
        assert np.allclose(ro, [lo[0], -lo[1], lo[2]]), (left, lo, ro)
        seg = marks[left].segment
        assert marks[right].segment == ("r" + seg[1:] if seg.startswith("l_") else seg)


@pytest.mark.parametrize("name", FULL)
def test_generated_params_jacobian_matches_finite_differences(name):
    mod = loader.load(standard_model_path(name))
    rng = np.random.default_rng(3)
    lim = np.asarray(mod.LIMITS)
    q = np.clip(rng.normal(0, 0.4, mod.N_STATE), lim[:, 0], lim[:, 1])
    p = np.asarray(mod.DEFAULT_PARAMS, float)
    J = mod.params_jacobian(q, p)
    for j in rng.choice(mod.N_PARAM, 6, replace=False):
        dp = np.zeros_like(p)
        dp[j] = 1e-6
        assert np.allclose(J[:, :, j], (mod.markers(q, p + dp) - mod.markers(q, p - dp)) / 2e-6,
                           atol=1e-6)


@needs_shared
@pytest.mark.parametrize("recording,want", [
    ("ktk_tennis_serve.c3d", "plugin_gait_full"), ("CMU_135_02_karate.c3d", "hdm05_full"),
    ("HDM05_bd_05-01_01_standing_arms.c3d", "hdm05_full"),
    ("HDM05_mm_01-02_03_locomotion.c3d", "hdm05_full"), ("BTS_gait_walk.c3d", "bts_davis_lower"),
    ("c3dorg_Sample01_Eb015pi_walk.c3d", "cluster_lower"),
    ("ezc3d_Vicon_upperlimb.c3d", "vicon_upper_limb")])
def test_label_matching_picks_the_model_of_each_shared_recording(recording, want):
    from gamodel.data.render import load_recording
    name, match, _ = lab.best_model(load_recording(SHARED / recording)[0])
    assert name == want and not match.missing


@pytest.mark.parametrize("name", ["hdm05_full"])
def test_the_toe_marker_turns_about_the_mtp_hinge(name):
    """Against Rodrigues about the hinge point (joints()) and the foot frame's Y axis: the toe
    angle moves TOE alone."""
    mod = loader.load(standard_model_path(name))
    spec = load_model(name)
    s, k = list(mod.STATE_NAMES), list(mod.MARKER_NAMES)
    q = np.zeros(mod.N_STATE)
    q[s.index("l_foot_y")], q[s.index("pelvis_z")] = 0.3, 0.7
    q2 = q.copy()
    q2[s.index("l_toe_angle")] = np.radians(-50.0)
    hinge = mod.joints(q)[1 + spec.segment_index("l_mtp")]
    axis = _rot_z(0.7) @ _rot_y(0.3) @ np.array([0.0, 1.0, 0.0])  # the foot frame's Y
    x, x2 = mod.markers(q), mod.markers(q2)
    r = x[k.index("LTOE")] - hinge
    t = np.radians(-50.0)  # Rodrigues, right-handed about +axis
    want = (r * np.cos(t) + np.cross(axis, r) * np.sin(t) + axis * (axis @ r) * (1 - np.cos(t)))
    assert np.allclose(x2[k.index("LTOE")], hinge + want, atol=1e-12)
    others = [i for i, n in enumerate(k) if n != "LTOE"]
    assert np.allclose(x2[others], x[others], atol=1e-12)


def _rot_z(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _rot_y(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def test_the_guides_arms_example_hangs_everything_from_one_root():
    from gamodel.bench.markersets import guide_yaml
    from gamodel.kinematics.parse import parse_model
    spec = parse_model(guide_yaml("trunk_arms").encode(), "trunk_arms.yaml")
    on_origin = [s for s in spec.segments if s.parent == spec.origin.name]
    assert [s.name for s in on_origin] == ["thorax"] and on_origin[0].joint.axes == "zyx"
    assert on_origin[0].joint.limits[0][1] - on_origin[0].joint.limits[0][0] > 2 * np.pi
    assert {s.parent for s in spec.segments if "clav" in s.name or s.name == "head"} == {"thorax"}
    marks = {m.name: m for m in spec.markers}
    for left in (n for n in marks if n.startswith("L") and "R" + n[1:] in marks):
        lo, ro = ([c.value for c in marks[n].offset] for n in (left, "R" + left[1:]))
        assert np.allclose(ro, [lo[0], -lo[1], lo[2]]), left
