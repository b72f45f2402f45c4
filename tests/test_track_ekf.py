"""EKF equals the Kalman closed form on a linear toy; Joseph form keeps P SPD; RTS lowers error."""

import numpy as np

from gamodel.track.filters import dynamics
from gamodel.track.filters.ekf import EKF
from gamodel.track.filters.rts import rts_smooth


def _kalman_closed_form(x, P, F, Q, z, H, R):
    x, P = F @ x, F @ P @ F.T + Q
    S = H @ P @ H.T + R
    K = P @ H.T @ np.linalg.inv(S)
    return x + K @ (z - H @ x), (np.eye(len(x)) - K @ H) @ P


def _toy(seed=0):
    rng = np.random.default_rng(seed)
    pm = dynamics.constant_velocity(np.array([0.3, 0.3, 0.3, 4.0, 6.0]), fps=25,
                                    origin="constant_velocity", origin_accel=1.0)
    H = rng.standard_normal((6, pm.n_q))
    return rng, pm, H


def test_linear_toy_equals_closed_form():
    rng, pm, H = _toy()
    R = np.diag(rng.uniform(0.1, 0.5, 6))
    x0, P0 = rng.standard_normal(pm.n_x), np.eye(pm.n_x) * 0.5
    f = EKF(x0, P0, pm.F, pm.Q)
    x, P = x0.copy(), P0.copy()
    Hx = np.hstack([H, np.zeros((6, pm.n_x - pm.n_q))])
    for _ in range(20):
        z = rng.standard_normal(6)
        f.predict()
        f.update(z, Hx @ f.x, H, R)  # H given for the positions only
        x, P = _kalman_closed_form(x, P, pm.F, pm.Q, z, Hx, R)
        np.testing.assert_allclose(f.x, x, rtol=1e-9, atol=1e-10)
        np.testing.assert_allclose(f.P, P, rtol=1e-8, atol=1e-11)
    assert f.nis > 0


def test_diagonal_and_scalar_R_forms_agree():
    rng, pm, H = _toy(1)
    outs = []
    for R in (0.2, np.full(6, 0.2), 0.2 * np.eye(6)):
        f = EKF(np.zeros(pm.n_x), np.eye(pm.n_x), pm.F, pm.Q)
        f.predict()
        f.update(np.ones(6), np.zeros(6), H, R)
        outs.append(f.x)
    np.testing.assert_allclose(outs[0], outs[1])
    np.testing.assert_allclose(outs[0], outs[2])


def test_empty_update_is_a_no_op():
    _, pm, _ = _toy()
    f = EKF(np.ones(pm.n_x), np.eye(pm.n_x), pm.F, pm.Q)
    f.update(np.zeros(0), np.zeros(0), np.zeros((0, pm.n_q)), 1.0)
    np.testing.assert_array_equal(f.x, np.ones(pm.n_x))


def _simulate(pm, H, T, rng, r=0.05):
    x = np.zeros(pm.n_x)
    xs, zs = [], []
    for _ in range(T):
        x = pm.F @ x + pm.G @ (rng.standard_normal(pm.G.shape[1]) * pm.sigma_w)
        xs.append(x)
        zs.append(H @ x[: pm.n_q] + rng.standard_normal(len(H)) * r)
    return np.array(xs), np.array(zs)


def test_rts_lowers_error_and_keeps_P_spd():
    rng, pm, H = _toy(2)
    truth, zs = _simulate(pm, H, 300, rng)
    f = EKF(np.zeros(pm.n_x), np.eye(pm.n_x), pm.F, pm.Q)
    xs, Ps, xp, Pp = [], [], [], []
    for z in zs:
        f.predict()
        xp.append(f.x), Pp.append(f.P)
        f.update(z, H @ f.x[: pm.n_q], H, 0.05**2)
        xs.append(f.x), Ps.append(f.P)
    xs, Ps = np.array(xs), np.array(Ps)
    xs_s, Ps_s = rts_smooth(xs, Ps, np.array(xp), np.array(Pp), pm.F)
    err_f = np.sqrt(np.mean((xs[50:] - truth[50:]) ** 2))
    err_s = np.sqrt(np.mean((xs_s[50:] - truth[50:]) ** 2))
    assert err_s < 0.9 * err_f
    assert np.all(np.trace(Ps_s, axis1=1, axis2=2) <= np.trace(Ps, axis1=1, axis2=2) + 1e-12)
    for P in Ps_s[::37]:
        np.testing.assert_allclose(P, P.T)
        assert np.linalg.eigvalsh(P).min() > 0


def test_long_run_P_stays_symmetric_positive_definite():
    rng, pm, H = _toy(3)
    truth, zs = _simulate(pm, H[:2], 10000, rng)  # weakly observed: P must not collapse or blow up
    f = EKF(np.zeros(pm.n_x), np.eye(pm.n_x), pm.F, pm.Q)
    for k, z in enumerate(zs):
        f.predict()
        f.update(z, H[:2] @ f.x[: pm.n_q], H[:2], 0.05**2)
        if k % 1000 == 999:
            assert np.array_equal(f.P, f.P.T)
            assert np.linalg.eigvalsh(f.P).min() > 0
    assert np.all(np.isfinite(f.x)) and np.all(np.isfinite(f.P))


def test_information_form_of_many_rows_equals_the_joseph_form():
    """A scalar-R update with more rows than INFORMATION_ROWS (a rig of 20+ cameras) takes the
    information form: the same x, P, K and NIS as the Joseph form of the closed form."""
    from gamodel.track.filters import ekf as ekf_mod
    rng, pm, _ = _toy(2)
    m = ekf_mod.INFORMATION_ROWS + 50
    H = rng.standard_normal((m, pm.n_q))
    Hx = np.hstack([H, np.zeros((m, pm.n_x - pm.n_q))])
    x0, P0 = rng.standard_normal(pm.n_x), np.eye(pm.n_x) * 0.3
    f = EKF(x0, P0, pm.F, pm.Q)
    x, P = x0.copy(), P0.copy()
    for _ in range(5):
        z = rng.standard_normal(m)
        f.predict()
        f.update(z, Hx @ f.x, H, 0.4)
        assert f.S is None  # the information form ran
        xp, Pp = pm.F @ x, pm.F @ P @ pm.F.T + pm.Q
        S = Hx @ Pp @ Hx.T + 0.4 * np.eye(m)
        y = z - Hx @ xp
        x, P = _kalman_closed_form(x, P, pm.F, pm.Q, z, Hx, 0.4 * np.eye(m))
        np.testing.assert_allclose(f.x, x, rtol=1e-8, atol=1e-10)
        np.testing.assert_allclose(f.P, P, rtol=1e-7, atol=1e-11)
        np.testing.assert_allclose(f.K, Pp @ Hx.T @ np.linalg.inv(S), rtol=1e-7, atol=1e-10)
        assert abs(f.nis - y @ np.linalg.solve(S, y)) < 1e-7 * max(1.0, f.nis)
    assert np.all(np.linalg.eigvalsh(f.P) > 0)
