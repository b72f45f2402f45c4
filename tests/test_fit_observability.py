"""Parameters the markers cannot determine (gamodel.fitting.fit.unobservable_params) are held at YAML."""

import numpy as np

import gamodel.runtime.loader as gm
from gamodel.fitting import fit, lsq


def _held_names(m):
    V = fit.unobservable_params(m)
    return {m.PARAM_NAMES[i] for i in np.flatnonzero(np.abs(V).max(1) > 0.5)}, V


def test_rods_from_an_unmarked_origin_are_unobservable():
    # no marker sits on the origin a: a slides between the shoulder (hip) markers while both rods
    # from a change length, so only those two are returned; every limb rod is observable
    arms, V = _held_names(fit.FastBackend(gm.load("two_arms")))
    assert arms == {"l_shoulder.length", "r_shoulder.length"} and V.shape[1] == 2
    legs, V = _held_names(fit.FastBackend(gm.load("two_legs")))
    assert legs == {"l_hip.length", "r_hip.length"} and V.shape[1] == 2
    assert np.allclose(V.T @ V, np.eye(2))


def test_fit_3d_holds_the_unobservable_split_at_yaml():
    m = fit.FastBackend(gm.load("two_arms"))
    rng = np.random.default_rng(0)
    Q = fit.random_poses(m, 8, rng) * 0.5
    Q[:, 2] = 1.4
    p_true = m.DEFAULT_PARAMS * np.array([1.0, 1.05, 0.95, 1.0, 1.0, 1.05, 0.95, 1.0])
    X = m.markers_batch(Q, p_true) + rng.normal(0, 0.001, (8, m.N_MARKER, 3))
    res = fit.fit_3d(m, X, sigma=0.001)
    sh = [m.PARAM_NAMES.index("l_shoulder.length"), m.PARAM_NAMES.index("r_shoulder.length")]
    assert np.abs(res.p[sh] - m.DEFAULT_PARAMS[sh]).max() < 1e-4
    limb = [i for i in range(m.N_PARAM) if i not in sh]
    assert np.abs(res.p - p_true)[limb].max() < 0.003
    assert res.rms < 2.0  # mm: holding costs no fit quality (the direction is unobservable)


def test_unobservable_directions_of_a_toy_problem():
    # two frames, r = q_t + p1 (p1 is absorbed by the free poses), plus r = p0
    Jq = [np.array([[1.0], [0.0]]), np.array([[1.0], [0.0]])]
    Jp = [np.array([[0.0, 1.0], [1.0, 0.0]]), np.array([[0.0, 1.0], [1.0, 0.0]])]
    V = lsq.unobservable_directions(Jq, Jp)
    assert V.shape == (2, 1) and np.allclose(np.abs(V[:, 0]), [0.0, 1.0])
