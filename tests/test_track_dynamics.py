"""Process model: F, G, Q of the paper's constant angular velocity model; stacking limbs."""

import numpy as np
import pytest

from gamodel.track.filters import dynamics


def test_random_walk_origin_layout_and_blocks():
    noise = np.array([1.0, 1.0, 1.0, 20.0, 30.0])
    pm = dynamics.constant_velocity(noise, fps=50, origin="random_walk")
    dt = 0.02
    assert pm.n_x == 2 * 5 - 3 and pm.n_q == 5
    assert list(pm.vel_index) == [-1, -1, -1, 5, 6]
    assert pm.F[3, 5] == pytest.approx(dt) and pm.F[0, 0] == 1 and pm.F[0].sum() == 1
    Q = pm.Q
    assert Q[0, 0] == pytest.approx(dt)  # sigma^2 dt, sigma 1 m/sqrt(s)
    s = 30.0**2
    np.testing.assert_allclose(Q[np.ix_([4, 6], [4, 6])],
                               s * np.array([[dt**4 / 4, dt**3 / 2], [dt**3 / 2, dt**2]]))
    assert Q[3, 4] == 0


def test_constant_velocity_origin_propagates_motion():
    pm = dynamics.constant_velocity(np.ones(4), fps=10, origin="constant_velocity",
                                    origin_accel=2.0)
    assert pm.n_x == 8
    x = pm.state(np.zeros(4), np.array([1.0, 0, 0, 0.5]))
    x1 = pm.F @ x
    np.testing.assert_allclose(x1[:4], [0.1, 0, 0, 0.05])
    np.testing.assert_allclose(pm.velocity(x1), [1.0, 0, 0, 0.5])
    assert pm.Q[4, 4] == pytest.approx(4.0 * 0.01)


def test_velocity_missing_for_random_walk():
    pm = dynamics.constant_velocity(np.ones(4), fps=10, origin="random_walk")
    x = pm.state(np.arange(4.0), np.array([9.0, 9, 9, 2.0]))
    np.testing.assert_allclose(pm.velocity(x), [0, 0, 0, 2.0])


def test_simulated_noise_matches_Q():
    pm = dynamics.constant_velocity(np.array([0.5, 0.5, 0.5, 10.0]), fps=30,
                                    origin="random_walk")
    rng = np.random.default_rng(0)
    w = rng.standard_normal((200000, pm.G.shape[1])) * pm.sigma_w
    dx = w @ pm.G.T
    d = np.sqrt(np.diag(pm.Q))
    np.testing.assert_allclose(np.cov(dx.T) / np.outer(d, d), pm.Q / np.outer(d, d), atol=0.02)


def test_stack_is_block_diagonal_with_positions_first():
    a = dynamics.constant_velocity(np.array([1.0, 1, 1, 5]), 60, origin="random_walk")
    b = dynamics.constant_velocity(np.array([1.0, 1, 1, 7, 8]), 60, origin="constant_velocity")
    s = dynamics.stack([a, b])
    assert s.n_q == 9 and s.n_x == a.n_x + b.n_x
    qa, qb = np.arange(4.0), 10 + np.arange(5.0)
    va, vb = np.array([0, 0, 0, 3.0]), np.array([1.0, 2, 3, 4, 5])
    x = s.state(np.r_[qa, qb], np.r_[va, vb])
    x1 = s.F @ x
    np.testing.assert_allclose(x1[:4], (a.F @ a.state(qa, va))[:4])
    np.testing.assert_allclose(x1[4:9], (b.F @ b.state(qb, vb))[:5])
    np.testing.assert_allclose(s.velocity(x1), np.r_[va, vb])
    assert np.trace(s.Q) == pytest.approx(np.trace(a.Q) + np.trace(b.Q))


def test_bad_origin_mode():
    with pytest.raises(ValueError):
        dynamics.constant_velocity(np.ones(4), 60, origin="teleport")
