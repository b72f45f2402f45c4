"""Automatic start-up (gamodel.track.startup.init) on simulated starts with false alarms and occlusion."""

import time

import numpy as np
import pytest

import gamodel.runtime.loader as gm
from gamodel.fitting import fit
from gamodel.vision.camera import pack_cameras
from gamodel.data.sim.detections import SimSettings, default_rig, simulate_case, simulate_detections
from gamodel.data.sim.motions import walking
from gamodel.track.startup import init, labelling

W = 8  # frames in the start-up window


def _label_accuracy(res, true_labels):
    """Fraction of true marker detections given their marker (false alarms excluded)."""
    got = np.concatenate(res.labels)
    truth = np.concatenate(true_labels)
    real = truth >= 0
    return float(np.mean(got[real] == truth[real]))


def _check_start(case, start, res, rmse_mm=8.0):
    t = start + res.frame_offset
    err = np.linalg.norm(case.module.markers(res.q, res.p) - case.markers_true[t], axis=1)
    assert np.sqrt(np.mean(err ** 2)) * 1e3 < rmse_mm, err
    assert _label_accuracy(res, case.labels[t]) >= 0.95
    assert res.residual_px < 1.0  # simulator noise 0.5 px
    assert res.q.shape == res.qdot.shape == (case.module.N_STATE,)
    assert res.p.shape == (case.module.N_PARAM,)


@pytest.mark.parametrize("motion,seed,start", [
    ("walking", 0, 0), ("walking", 1, 200), ("tap_dance", 0, 0), ("tap_dance", 2, 300),
    ("golf", 0, 0), ("golf", 1, 150)])
def test_initialise_recovers_pose_from_unlabeled_detections(motion, seed, start):
    case = simulate_case(motion, cameras=3, frames=start + W, seed=seed)  # default knobs:
    # 0.5 px noise, P_D 0.95, 1 false alarm per camera per frame, self-occlusion on
    assert sum(len(d) for f in case.detections[start:start + W] for d in f) > 0
    t0 = time.perf_counter()
    res = init.initialise(case.module, case.cams, case.detections[start:start + W], case.fps)
    elapsed = time.perf_counter() - t0
    _check_start(case, start, res)
    assert elapsed < 3.0  # typically 0.3-0.6 s; generous for a loaded CI machine


def test_initialise_with_many_false_alarms_and_velocity():
    case = simulate_case("walking", cameras=3, frames=W, seed=3, false_alarms=6.0)
    res = init.initialise(case.module, case.cams, case.detections, case.fps)
    _check_start(case, 0, res)
    t = res.frame_offset
    qdot_true = (case.Q_true[t + 1] - case.Q_true[max(t - 1, 0)]) * case.fps / (1 + (t > 0))
    X0, X1 = (case.module.markers(q, res.p) for q in (res.q, res.q + res.qdot / case.fps))
    v_est = (X1 - X0) * case.fps  # marker velocities from the estimated state velocity
    v_true = (case.markers_true[t + 1] - case.markers_true[t]) * case.fps
    assert np.median(np.linalg.norm(v_est - v_true, axis=1)) < 0.25  # m/s (walking ~1.3 m/s)
    assert np.abs(qdot_true[:3] - res.qdot[:3]).max() < 0.5


def test_initialise_fits_subject_lengths():
    m = gm.load("two_legs")
    cams, _ = default_rig("walking", 3)
    Q = walking(m, fps=60.0, duration=W / 60.0, seed=4)
    p_true = m.DEFAULT_PARAMS * np.array([1.0, 1.08, 0.93, 1.05, 1.0, 1.08, 0.93, 1.05])
    sim = simulate_detections(m, cams, Q, SimSettings(), seed=4, X=m.markers_batch(Q, p_true))
    res = init.initialise(m, cams, sim.detections, 60.0, fit_lengths=True)
    limb = [i for i, n in enumerate(m.PARAM_NAMES) if "hip" not in n]
    assert np.abs(res.p - p_true)[limb].max() < 0.01  # started 2-4 cm off
    fixed = init.initialise(m, cams, sim.detections, 60.0, fit_lengths=False)
    assert np.array_equal(fixed.p, m.DEFAULT_PARAMS)
    assert fixed.residual_px > res.residual_px


@pytest.mark.parametrize("n_noise", [3, 12, 40])
def test_pure_noise_raises_init_failed(n_noise):
    m = gm.load("two_legs")
    cams, _ = default_rig("walking", 3)
    rng = np.random.default_rng(n_noise)
    window = [[rng.uniform((0, 0), c.size, (n_noise, 2)) for c in cams] for _ in range(W)]
    with pytest.raises(init.InitFailed):
        init.initialise(m, cams, window, 60.0)


def test_empty_window_and_empty_frames_fail_cleanly():
    m = gm.load("two_legs")
    cams, _ = default_rig("walking", 3)
    with pytest.raises(init.InitFailed):
        init.initialise(m, cams, [], 60.0)
    with pytest.raises(init.InitFailed):
        init.initialise(m, cams, [[np.zeros((0, 2))] * 3] * 4, 60.0)


def test_candidate_points_lie_on_true_markers():
    case = simulate_case("tap_dance", cameras=3, frames=1, seed=5)
    X, views, rms = init.candidate_points(pack_cameras(case.cams), case.detections[0])
    d = np.linalg.norm(X[:, None] - case.markers_true[0][None], axis=2).min(1)
    assert len(X) >= 6 and np.mean(d < 0.01) >= 0.85
    used = [v[v >= 0] for v in views.T]
    assert all(len(u) == len(set(u)) for u in used)  # each detection used at most once
    assert np.all(rms < init.InitSettings().reproj_px)


def test_labelling_search_respects_kinematic_bounds():
    m = fit.FastBackend(gm.load("two_legs"))
    X = m.markers(fit.neutral_pose(m) + np.r_[0, 0, 0.95, np.zeros(m.N_STATE - 3)])
    perm = np.random.default_rng(0).permutation(m.N_MARKER)
    pts = np.vstack([X[perm], [[3.0, 3.0, 3.0]]])  # shuffled markers plus one far ghost
    b = labelling.pair_bounds(m, m.DEFAULT_PARAMS, 0.05, 0.02)
    S = labelling.labellings(labelling.compatibility(b, pts), labelling.excess_cost(b, pts), 5, keep=5)
    truth = np.argsort(perm)  # marker k is at point truth[k]
    # with a free heading the pair bounds cannot tell left from right (the mirror labelling
    # ties); the 3D fit of label_frame does (a mirrored body is no pose of the model)
    assert any(np.array_equal(a, truth) for a in S[:2])
    assert not np.any(S == m.N_MARKER)  # the ghost is never a marker
    _, _, assign, rms = init.label_frame(m, pts, np.asarray(m.DEFAULT_PARAMS), False,
                                         init.InitSettings())
    assert np.array_equal(assign, truth) and rms < 1e-3
