"""Detection simulator: projection round trips, occlusion, clutter statistics, merging, determinism."""

import time
from pathlib import Path

import numpy as np
import pytest

from gamodel.runtime import loader as model
from gamodel.vision.camera import look_at_camera
from gamodel.data.sim.detections import SimSettings, merge_close, simulate_case, simulate_detections

CLEAN = dict(noise_px=0.0, p_detect=1.0, false_alarms=0.0, merge_px=0.0, occlusion=False)


@pytest.fixture(scope="module")
def legs():
    return model.load("two_legs")


def standing(mod):
    q = np.zeros(mod.N_STATE)
    q[mod.STATE_NAMES.index("a_z")] = 0.98
    return q


def test_clean_detections_are_exact_projections_and_match_opencv():
    cv2 = pytest.importorskip("cv2")
    case = simulate_case("golf", duration=1.0, **CLEAN)
    T, N = case.markers_true.shape[:2]
    assert case.counts["true"] == T * N * len(case.cams) and case.counts["false"] == 0
    for m, cam in enumerate(case.cams):
        ref, _ = cv2.projectPoints(case.markers_true.reshape(-1, 3), cam.rvec, cam.tvec, cam.K, cam.dist)
        ref = ref.reshape(T, N, 2)
        for t in range(0, T, 7):
            uv, lab = case.detections[t][m], case.labels[t][m]
            assert sorted(lab.tolist()) == list(range(N))
            assert np.abs(uv - ref[t, lab]).max() < 1e-6


def test_noise_level(legs):
    case = simulate_case("walking", duration=4.0, **{**CLEAN, "noise_px": 0.5})
    clean = simulate_case("walking", duration=4.0, **CLEAN)
    res, ref = case.result, clean.result
    # same rows in both (no drops); compare by (frame, camera, label)
    key = lambda r: np.lexsort((r.label, r.camera, r.frame))
    err = res.uv[key(res)] - ref.uv[key(ref)]
    assert err.std() == pytest.approx(0.5, rel=0.05) and abs(err.mean()) < 0.02


def test_occlusion_by_the_near_leg(legs):
    """Seen from the subject's left at knee height, the right knee is exactly behind the left
    knee and the left leg's rods hide it; the left leg's own rods never hide its markers."""
    q = standing(legs)
    X = legs.markers(q)
    knee_z = X[legs.MARKER_NAMES.index("l_knee"), 2]
    side = look_at_camera("side", [0.0, 5.0, knee_z], [0.0, 0.0, knee_z])
    front = look_at_camera("front", [5.0, 0.0, knee_z], [0.0, 0.0, knee_z])
    res = simulate_detections(legs, [side, front], q[None], SimSettings(**{**CLEAN, "occlusion": True}))
    seen_side = {legs.MARKER_NAMES[k] for k in res.labels[0][0]}
    seen_front = {legs.MARKER_NAMES[k] for k in res.labels[0][1]}
    assert {"l_hip", "l_knee", "l_ankle", "l_toe"} <= seen_side
    assert "r_knee" not in seen_side and "r_ankle" not in seen_side
    assert seen_front == set(legs.MARKER_NAMES)
    assert res.counts["occluded"] == legs.N_MARKER - len(seen_side)


def test_occlusion_off_and_counts_add_up():
    a = simulate_case("tap_dance", duration=3.0, seed=4)
    b = simulate_case("tap_dance", duration=3.0, seed=4, occlusion=False)
    assert a.counts["occluded"] > 0 and b.counts["occluded"] == 0
    for c in (a, b):
        n = c.counts
        total = c.n_frames * len(c.cams) * c.module.N_MARKER
        assert n["true"] + n["merged_markers"] + n["occluded"] + n["dropped"] + n["outside"] == total


def test_false_alarm_statistics():
    """Poisson(1) per camera and frame, uniform over the image."""
    case = simulate_case("golf", duration=20.0, seed=2, p_detect=0.0, merge_px=0.0)
    n = np.array([[len(d) for d in frame] for frame in case.detections])      # (T, M)
    assert all(lab.max(initial=-1) < 0 for frame in case.labels for lab in frame)
    k = n.size
    assert abs(n.mean() - 1.0) < 4 * np.sqrt(1.0 / k)
    assert n.var() == pytest.approx(1.0, rel=0.1)                              # Poisson: var = mean
    assert np.mean(n == 0) == pytest.approx(np.exp(-1.0), abs=0.02)
    w, h = case.cams[0].size
    uv = case.result.uv
    assert uv[:, 0].mean() == pytest.approx((w - 1) / 2, rel=0.03)
    assert uv[:, 1].mean() == pytest.approx((h - 1) / 2, rel=0.03)
    assert uv.min() >= -0.5 and uv[:, 0].max() <= w - 0.5 and uv[:, 1].max() <= h - 0.5


def test_detection_probability():
    case = simulate_case("walking", duration=10.0, seed=3, false_alarms=0.0, merge_px=0.0,
                         occlusion=False, p_detect=0.8)
    n = case.counts
    rate = n["true"] / (n["true"] + n["dropped"])
    assert rate == pytest.approx(0.8, abs=0.015)


def test_reflections_are_persistent():
    case = simulate_case("golf", duration=2.0, p_detect=1.0, false_alarms=0.0, reflections=2,
                         merge_px=0.0, occlusion=False)
    res = case.result
    for m in range(len(case.cams)):
        pts = res.uv[(res.camera == m) & (res.label < 0)]
        assert len(pts) == 2 * case.n_frames
        # two fixed spots with 0.5 px jitter
        centres = np.unique(np.round(pts / 20.0), axis=0)
        assert len(centres) <= 4


def _slots(points, labels):
    uv = np.array(points, float)[None, None]
    return uv, np.ones(uv.shape[:3], bool), np.array(labels)[None, None]


def test_merge_rule_nearest_marker_keeps_label():
    # markers 0 and 3 are 1.5 px apart, false alarm 10 px away: one merge, mean position
    uv, valid, lab = _slots([[100, 100], [300, 300], [50, 50], [101.5, 100], [110, 100]],
                            [0, 1, 2, 3, -1])
    removed, marks = merge_close(uv, valid, lab, 2.0)
    assert (removed, marks) == (1, 1)
    assert valid[0, 0].tolist() == [True, True, True, False, True]
    assert uv[0, 0, 0].tolist() == [100.75, 100.0] and lab[0, 0, 0] == 0     # tie -> lower index


def test_merge_rule_marker_beats_false_alarm_and_chains():
    uv, valid, lab = _slots([[10, 10], [11.5, 10], [13.0, 10], [40, 40], [41, 40]],
                            [-1, 5, -1, -1, -1])
    removed, marks = merge_close(uv, valid, lab, 2.0)
    assert (removed, marks) == (3, 0)            # chain of 3 (single linkage) and a pair of FAs
    kept = valid[0, 0]
    assert kept.sum() == 2
    assert lab[0, 0][kept].tolist() == [5, -1]   # the chain keeps the marker's label
    assert uv[0, 0][kept].tolist() == [[11.5, 10.0], [40.5, 40.0]]


def test_merge_rule_nearest_to_centre():
    # three points: markers 2 (at 0) and 1 (at 1.9), false alarm at 1.8 -> centre 1.233: marker 1
    uv, valid, lab = _slots([[0.0, 0], [1.9, 0], [1.8, 0]], [2, 1, -1])
    merge_close(uv, valid, lab, 2.0)
    assert valid[0, 0].sum() == 1 and lab[0, 0][valid[0, 0]].tolist() == [1]


def test_no_merge_when_apart():
    uv, valid, lab = _slots([[0.0, 0], [2.5, 0]], [0, 1])
    assert merge_close(uv, valid, lab, 2.0) == (0, 0) and valid.all()


def test_merging_happens_in_a_take():
    case = simulate_case("golf", duration=4.0, seed=1, merge_px=20.0)   # hands on the club merge
    assert case.counts["merged"] > 0
    assert 0 < case.counts["merged_markers"] <= case.counts["merged"]
    for labs in case.labels:
        for lab in labs:
            assert len(set(lab[lab >= 0].tolist())) == int((lab >= 0).sum())   # a marker once
    n = case.counts
    total = case.n_frames * len(case.cams) * case.module.N_MARKER
    assert n["true"] + n["merged_markers"] + n["occluded"] + n["dropped"] + n["outside"] == total


def test_determinism_and_shuffling():
    a = simulate_case("walking", duration=2.0, seed=11)
    b = simulate_case("walking", duration=2.0, seed=11)
    c = simulate_case("walking", duration=2.0, seed=12)
    assert np.array_equal(a.result.uv, b.result.uv) and np.array_equal(a.result.label, b.result.label)
    assert a.counts == b.counts
    assert not np.array_equal(a.result.uv[:50], c.result.uv[:50])
    # the order within a frame is shuffled, not marker order
    orders = [tuple(l.tolist()) for f in a.labels for l in f if len(l) == 8]
    assert len(set(orders)) > 10


def test_flat_arrays_match_per_frame_lists():
    case = simulate_case("tap_dance", duration=1.0, seed=5)
    r = case.result
    for t in (0, 17, 59):
        for m in range(len(case.cams)):
            sel = (r.frame == t) & (r.camera == m)
            assert np.array_equal(r.uv[sel], case.detections[t][m])
            assert np.array_equal(r.label[sel], case.labels[t][m])
            assert r.det_index[sel].tolist() == list(range(sel.sum()))


def test_bad_settings():
    from gamodel.errors import InputError
    with pytest.raises(InputError, match="--pd"):
        simulate_case("golf", duration=0.5, p_detect=1.5)
    with pytest.raises(InputError, match="motion"):
        simulate_case("juggling")


def test_speed_10s_walking_3_cameras():
    simulate_case("walking", duration=1.0)
    start = time.perf_counter()
    case = simulate_case("walking", duration=10.0)
    dt = time.perf_counter() - start
    print(f"\nsimulate walking 10 s @ 60 fps, 3 cameras: {dt:.3f} s  counts {case.counts}")
    assert case.n_frames == 600


REAL_CALIB = str(Path(__file__).resolve().parents[2] / "shared" / "data" / "calib"
                 / "pose2sim_demo_Calib_qualisys.toml")


def test_real_calibration_detections_match_opencv():
    """A real (distorted) calibration: clean detections equal cv2.projectPoints of the truth."""
    import os
    cv2 = pytest.importorskip("cv2")
    if not os.path.exists(REAL_CALIB):
        pytest.skip("shared calibration not available")
    from gamodel.vision.camera import load_calibration
    cams = load_calibration(REAL_CALIB)
    case = simulate_case("golf", cameras=cams, duration=0.5, **CLEAN)
    assert case.counts["true"] > 0.8 * case.n_frames * len(cams) * case.module.N_MARKER
    for m, cam in enumerate(cams):
        assert np.abs(cam.dist).max() > 0
        ref, _ = cv2.projectPoints(case.markers_true.reshape(-1, 3), cam.rvec, cam.tvec, cam.K, cam.dist)
        ref = ref.reshape(case.n_frames, -1, 2)
        w, h = cam.size
        for t in range(case.n_frames):
            uv, lab = case.detections[t][m], case.labels[t][m]
            assert np.abs(uv - ref[t, lab]).max(initial=0) < 1e-6
            # every marker left out is really outside that image
            missing = np.setdiff1d(np.arange(case.module.N_MARKER), lab)
            r = ref[t, missing]
            assert ((r[:, 0] < -0.5) | (r[:, 0] > w - 0.5) | (r[:, 1] < -0.5) | (r[:, 1] > h - 0.5)
                    | ~cam.visible(case.markers_true[t, missing])).all()


def test_merged_rows_carry_every_member_bit():
    from gamodel.data.sim.detections import member_bits
    uv = np.array([[[[10.0, 10.0], [11.0, 10.5], [400.0, 300.0], [10.5, 11.0]]]])
    valid = np.ones((1, 1, 4), bool)
    lab = np.array([[[0, 3, 5, -1]]])
    bits = member_bits(lab)
    merge_close(uv, valid, lab, 2.0, bits)
    kept = np.flatnonzero(valid[0, 0])
    assert len(kept) == 2
    merged = kept[lab[0, 0, kept] != 5][0]
    assert bits[0, 0, merged] == (1 << 0) | (1 << 3)      # the false alarm adds no bit
    assert bits[0, 0, kept[lab[0, 0, kept] == 5][0]] == 1 << 5


def test_simulated_members_match_labels_outside_merges():
    case = simulate_case("walking", duration=1.0, seed=2, merge_px=20.0)
    lab, bits = case.result.label, case.result.members
    marks = lab >= 0
    assert ((bits[marks] >> lab[marks]) & 1).all()
    assert (bits[~marks] == 0).all()  # a merge with a marker keeps the marker's label
    assert (np.array([bin(b).count("1") for b in bits[marks]]) > 1).any()   # some merges
