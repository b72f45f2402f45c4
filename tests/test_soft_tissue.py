"""Marker-displacement (soft-tissue) states of the EKF: the process block, time reversal, the
measurement model against cv2.projectPoints and finite differences, and tracking with a subject
whose lengths are off."""

import cv2
import numpy as np
import pytest

from gamodel.data.sim.detections import simulate_case
from gamodel.track.filters import dynamics
from gamodel.track.startup.backfill import backward_transition, reversal_signs
from gamodel.track.post.outputs import marker_positions, smooth
from gamodel.track.tracker import Tracker, TrackerConfig


@pytest.fixture(scope="module")
def walk():
    return simulate_case("walking", duration=2.0, seed=5)


def _pm(module, sd=0.01, tau=0.5, fps=60.0):
    return dynamics.with_displacements(dynamics.for_module(module, fps), module.N_MARKER, sd, tau)


def test_displacement_block_is_stationary_with_the_given_std(walk):
    base = dynamics.for_module(walk.module, walk.fps)
    pm = _pm(walk.module, sd=0.01, tau=0.5)
    n = 3 * walk.module.N_MARKER
    assert pm.n_x == base.n_x + n and pm.n_disp == n
    sl = pm.disp_slice
    a = np.exp(-1.0 / walk.fps / 0.5)
    np.testing.assert_allclose(pm.F[sl, sl], a * np.eye(n))
    np.testing.assert_allclose(pm.F[: base.n_x, : base.n_x], base.F)
    assert not pm.F[sl, : base.n_x].any() and not pm.Q[sl, : base.n_x].any()
    # stationary variance of d = a d + w: q / (1 - a^2) = sd^2
    np.testing.assert_allclose(np.diag(pm.Q[sl, sl]) / (1 - a * a), 1e-4)
    with pytest.raises(ValueError):
        dynamics.with_displacements(pm, 8, 0.01, 0.5)
    with pytest.raises(ValueError):
        dynamics.with_displacements(base, 8, 0.0, 0.5)


def test_time_reversal_keeps_displacements_and_their_decay(walk):
    pm = _pm(walk.module)
    d = reversal_signs(pm)
    assert (d[pm.disp_slice] == 1).all() and (d[: pm.n_q] == 1).all()
    assert (d[pm.n_q: pm.n_x - pm.n_disp] == -1).all()
    Fb = backward_transition(pm)
    k = pm.n_x - pm.n_disp
    np.testing.assert_allclose(Fb[:k, :k], np.linalg.inv(pm.F[:k, :k]), atol=1e-12)
    np.testing.assert_allclose(Fb[k:, k:], pm.F[k:, k:])


def _stage_with_displacements(walk, rng):
    cfg = TrackerConfig().replace({"motion.soft_tissue_sd": 0.02, "motion.soft_tissue_tau": 0.5})
    tr = Tracker(walk.module, walk.cams, walk.fps, cfg)
    q = walk.Q_true[10]
    tr.start(q)
    st = tr.stage
    st.ekf.x[st.pm.disp_slice] = rng.normal(0.0, 0.02, st.pm.n_disp)
    A = rng.normal(size=(st.pm.n_x, st.pm.n_x)) * 0.01
    st.ekf.P = A @ A.T + 1e-6 * np.eye(st.pm.n_x)
    return tr, st


def _h(tr, x):
    """Every camera x marker pixel pair (M, N, 2) of state x, by cv2.projectPoints."""
    m = tr.module
    X = np.asarray(m.markers(x[: m.N_STATE], tr.p)) + x[tr.pm.disp_slice].reshape(-1, 3)
    out = []
    for cam in tr.cams:
        uv, _ = cv2.projectPoints(X.reshape(-1, 1, 3), np.asarray(cam.rvec, float),
                                  np.asarray(cam.tvec, float), np.asarray(cam.K, float),
                                  np.asarray(cam.dist, float))
        out.append(uv.reshape(-1, 2))
    return np.stack(out)


def test_prediction_projects_displaced_markers_and_S_matches_finite_differences(walk):
    rng = np.random.default_rng(0)
    tr, st = _stage_with_displacements(walk, rng)
    uv, S, valid, X, _ = st.predicted(tr.p)
    x0 = st.ekf.x.copy()
    np.testing.assert_allclose(uv, _h(tr, x0), atol=1e-6)
    # dh/dx by central differences over the whole state (positions, velocities, displacements)
    eps, M, N = 1e-6, len(tr.cams), tr.module.N_MARKER
    H = np.zeros((M * N * 2, st.pm.n_x))
    for j in range(st.pm.n_x):
        e = np.zeros(st.pm.n_x)
        e[j] = eps
        H[:, j] = ((_h(tr, x0 + e) - _h(tr, x0 - e)) / (2 * eps)).ravel()
    Hr = H.reshape(M * N, 2, -1)
    S_ref = Hr @ st.ekf.P @ Hr.transpose(0, 2, 1) + st.r_var * np.eye(2)
    np.testing.assert_allclose(S.reshape(-1, 2, 2), S_ref, rtol=1e-5, atol=1e-6)
    # the update's Jacobian rows for a few chosen pairs
    k = np.array([0, 5, N + 3, 2 * N + 7])
    Hq = st._H.reshape(-1, 2, st.nq)[k].reshape(-1, st.nq)
    np.testing.assert_allclose(st._full_rows(Hq, k), Hr[k].reshape(-1, st.pm.n_x), rtol=1e-5,
                               atol=1e-6 * np.abs(H).max())


def test_displacements_absorb_a_wrong_length_and_smooth(walk):
    p = np.array(walk.module.DEFAULT_PARAMS, float)
    p[2] += 0.03  # left shank 3 cm too long: the left ankle and toe markers sit 3 cm off
    start = (walk.Q_true[0], np.gradient(walk.Q_true, 1.0 / walk.fps, axis=0)[0])

    def rmse(cfg):
        tr = Tracker(walk.module, walk.cams, walk.fps, cfg, p=p)
        res = tr.run(walk.detections, init_state=start)
        err = np.linalg.norm(marker_positions(walk.module, res) - walk.markers_true, axis=-1)
        return tr, res, float(np.sqrt(np.mean(err ** 2)) * 1e3)

    _, _, off = rmse(TrackerConfig())
    tr, res, on = rmse(TrackerConfig().replace({"motion.soft_tissue_sd": 0.02, "outputs.keep_covariances": True}))
    assert on < 0.6 * off, (on, off)
    assert res.n_disp == 3 * walk.module.N_MARKER and res.displacements().shape[1:] == (8, 3)
    sm = smooth(res, tr.pm)
    err = np.linalg.norm(marker_positions(walk.module, sm) - walk.markers_true, axis=-1)
    assert np.sqrt(np.mean(err ** 2)) * 1e3 < on


def test_particle_filter_refuses_displacement_states(walk):
    with pytest.raises(ValueError, match="EKF"):
        Tracker(walk.module, walk.cams, walk.fps, TrackerConfig().replace({"filter.kind": "pf", "motion.soft_tissue_sd": 0.01}))
