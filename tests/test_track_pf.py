"""Particle filter: agrees with the Kalman filter on a linear toy, respects joint limits,
mixes association hypotheses, resamples systematically and is deterministic for a seed."""

import numpy as np
import pytest

from gamodel.track.filters import dynamics
from gamodel.track.filters.ekf import EKF
from gamodel.track.filters.pf import Hypothesis, ParticleFilter, systematic_resample


def _toy(seed=0, m=6):
    rng = np.random.default_rng(seed)
    pm = dynamics.constant_velocity(np.array([0.3, 0.3, 0.3, 4.0, 6.0]), fps=25,
                                    origin="random_walk")
    H = rng.standard_normal((m, pm.n_q))
    return rng, pm, H


def _run(pm, H, zs, proposal, n=2000, seed=1, r=0.05):
    pf = ParticleFilter(pm, n, rng=np.random.default_rng(seed), proposal=proposal)
    pf.initialise(np.zeros(pm.n_x), np.eye(pm.n_x) * 0.01)
    kf = EKF(np.zeros(pm.n_x), np.eye(pm.n_x) * 0.01, pm.F, pm.Q)
    rows = np.arange(len(H))
    for z in zs:
        pf.predict()
        Y = pf.X[:, : pm.n_q] @ H.T
        pf.update(Y, [Hypothesis(rows, z, 1.0)], r * r, H)
        kf.predict()
        kf.update(z, H @ kf.x[: pm.n_q], H, r * r)
    return pf, kf


@pytest.mark.parametrize("proposal", ["linearised", "prior"])
def test_linear_toy_tracks_the_kalman_filter(proposal):
    rng, pm, H = _toy()
    x, zs = np.zeros(pm.n_x), []
    for _ in range(40):
        x = pm.F @ x + pm.G @ (rng.standard_normal(pm.G.shape[1]) * pm.sigma_w)
        zs.append(H @ x[: pm.n_q] + 0.05 * rng.standard_normal(len(H)))
    pf, kf = _run(pm, H, zs, proposal, n=8000 if proposal == "linearised" else 2000)
    sd = np.sqrt(np.diag(kf.P))
    tol = 0.25 if proposal == "linearised" else 1.0  # bootstrap: degenerate weights, looser
    assert np.all(np.abs(pf.x - kf.x) < tol * sd), (pf.x - kf.x) / sd
    if proposal == "linearised":  # exact optimal proposal for a linear model: good weights
        assert pf.ess_update > 0.3 * pf.n
        np.testing.assert_allclose(np.sqrt(np.diag(pf.P)), sd, rtol=0.25)


def test_limits_enforced_by_reflection():
    _, pm, H = _toy()
    limits = np.array([[-np.inf, np.inf]] * 3 + [[0.0, 2.0], [-0.5, 0.5]])
    pf = ParticleFilter(pm, 300, limits=limits, rng=np.random.default_rng(0), proposal="prior")
    pf.initialise(pm.state(np.array([0, 0, 0, 0.05, 0.4]), np.array([0, 0, 0, -3.0, 5.0])),
                  np.eye(pm.n_x) * 0.01)
    for _ in range(10):  # driving into the knee's stop
        pf.predict()
        q = pf.X[:, : pm.n_q]
        assert q[:, 3].min() >= 0.0 and q[:, 4].max() <= 0.5
    v = pf.X[:, pm.vel_index[3]]
    assert (v > 0).mean() > 0.9  # bounced off the stop: moving back into the range
    assert len(np.unique(pf.X[:, 3])) == pf.n  # spread kept, nothing piled on the limit


def test_mixture_prefers_the_hypothesis_that_fits():
    _, pm, H = _toy(m=2)
    pf = ParticleFilter(pm, 500, rng=np.random.default_rng(3), proposal="linearised")
    pf.initialise(np.zeros(pm.n_x), np.eye(pm.n_x) * 1e-4)
    pf.predict()
    Y = pf.X[:, : pm.n_q] @ H.T
    rows = np.arange(2)
    good, bad = Hypothesis(rows, Y.mean(0) + 0.01, 0.5), Hypothesis(rows, Y.mean(0) + 9.0, 0.5)
    pf.update(Y, [bad, good], 0.01, H)
    # every particle moved by the fitting hypothesis: predictions land near good.z
    assert np.abs(pf.x[: pm.n_q] @ H.T - good.z).max() < 0.1


def test_systematic_resample_counts():
    w = np.array([0.5, 0.25, 0.25, 0.0])
    idx = systematic_resample(w, np.random.default_rng(0))
    assert np.bincount(idx, minlength=4).tolist() == [2, 1, 1, 0]


def test_keep_samples_and_determinism():
    _, pm, H = _toy()
    zs = [np.full(len(H), 0.01 * k) for k in range(5)]
    a, _ = _run(pm, H, zs, "linearised", n=200, seed=7)
    b, _ = _run(pm, H, zs, "linearised", n=200, seed=7)
    assert np.array_equal(a.X, b.X) and np.array_equal(a.logw, b.logw)
    pf = ParticleFilter(pm, 50, keep_samples=True)
    pf.initialise(np.zeros(pm.n_x), np.eye(pm.n_x))
    pf.predict()
    pf.update(pf.X[:, : pm.n_q] @ H.T, [Hypothesis(np.arange(6), zs[1], 1.0)], 0.01, H)
    assert len(pf.samples) == 1 and pf.samples[0][0].shape == (50, pm.n_x)
    assert pf.samples[0][1].sum() == pytest.approx(1.0)
    np.testing.assert_allclose(pf.x_map, pf.X[np.argmax(pf.logw)])
