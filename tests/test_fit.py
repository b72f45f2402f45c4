"""Subject fitting (gamodel.fitting.fit): poses and shared lengths/offsets from labelled 3D and 2D data."""

import numpy as np
import pytest

import gamodel.runtime.loader as gm
from gamodel.errors import InputError
from gamodel.fitting import fit, lsq
from gamodel.vision.camera import pack_cameras, ring_rig
from gamodel.vision.projection import project


@pytest.fixture(scope="module")
def legs():
    return fit.FastBackend(gm.load("two_legs"))


def _poses(m, T, rng, spread=0.5, origin=(0.0, 0.0, 0.95)):
    """T poses (T, N_STATE) around the neutral pose within the limits."""
    Q = fit.neutral_pose(m) + spread * (fit.random_poses(m, T, rng) - fit.neutral_pose(m))
    Q[:, :3] = origin
    return Q


def _subject(m, rng, rel=0.06, off=0.01):
    """True subject parameters: YAML lengths scaled by up to +-rel, offsets moved up to +-off m."""
    p0 = m.DEFAULT_PARAMS
    is_len = np.array([n.endswith(".length") for n in m.PARAM_NAMES])
    return p0 + np.where(is_len, p0 * rng.uniform(-rel, rel, m.N_PARAM),
                         rng.uniform(-off, off, m.N_PARAM)), is_len


def _data(m, Q, p, rng, noise=0.002, gaps=0.1):
    X = m.markers_batch(Q, p) + rng.normal(0.0, noise, (len(Q), m.N_MARKER, 3))
    X[rng.random((len(Q), m.N_MARKER)) < gaps] = np.nan
    return X


def test_fit_3d_recovers_lengths_with_gaps(legs):
    rng = np.random.default_rng(1)
    Q = _poses(legs, 25, rng)
    p_true, _ = _subject(legs, rng)
    res = fit.fit_3d(legs, _data(legs, Q, p_true, rng))
    err = np.abs(res.p - p_true)
    names = legs.PARAM_NAMES
    limb = [i for i, n in enumerate(names) if "hip" not in n]
    # thigh, shank and foot lengths are pinned by their end markers; the hip rods only through
    # the unobserved origin (weakly), so they get a looser bound
    assert err[limb].max() < 0.003, dict(zip(names, err))
    assert err.max() < 0.02
    assert 1.0 < res.rms < 4.0  # mm: 2 mm per axis noise minus what the fit absorbs
    assert res.unit == "mm" and res.per_marker.shape == (legs.N_MARKER,)
    assert np.isnan(res.residuals).sum() > 0  # gaps stay gaps


def test_fit_3d_respects_joint_limits(legs):
    rng = np.random.default_rng(2)
    Q = _poses(legs, 4, rng, spread=1.0)
    res = fit.fit_3d(legs, _data(legs, Q, legs.DEFAULT_PARAMS, rng, gaps=0.0))
    lo, hi = lsq.state_bounds(legs)
    assert np.all(res.Q >= lo - 1e-9) and np.all(res.Q <= hi + 1e-9)


def test_fit_3d_offsets_hdm05():
    m = fit.FastBackend(gm.load("gamodel/models/hdm05_lower.yaml"))
    rng = np.random.default_rng(3)
    Q = _poses(m, 30, rng, spread=0.4)
    p_true, is_len = _subject(m, rng, rel=0.05, off=0.01)
    res = fit.fit_3d(m, _data(m, Q, p_true, rng, noise=0.001), sigma=0.001)
    err = np.abs(res.p - p_true)
    start = np.abs(m.DEFAULT_PARAMS - p_true)
    # offsets: from ~5 mm (uniform +-1 cm) to ~1 mm; a few (toe/foot markers' components along
    # poorly excited directions) stay near their start, hence the median
    assert np.median(err[~is_len]) < 0.0025
    assert np.median(err[~is_len]) < 0.5 * np.median(start[~is_len])
    assert np.median(err[is_len]) < 0.003
    assert res.rms < 2.0


def test_soft_l1_resists_outliers(legs):
    rng = np.random.default_rng(4)
    Q = _poses(legs, 20, rng)
    X = _data(legs, Q, legs.DEFAULT_PARAMS, rng, noise=0.001, gaps=0.0)
    bad = rng.random(X.shape[:2]) < 0.05
    X[bad] += rng.normal(0.0, 0.15, (bad.sum(), 3))  # swapped/ghost markers, ~15 cm off
    Q0 = fit.initial_poses_3d(legs, X)
    lin = fit.fit_3d(legs, X, Q0, loss="linear", sigma=0.001)
    rob = fit.fit_3d(legs, X, Q0, loss="soft_l1", f_scale=3.0, sigma=0.001)
    limb = [i for i, n in enumerate(legs.PARAM_NAMES) if "hip" not in n]
    e_lin = np.abs(lin.p - legs.DEFAULT_PARAMS)[limb].max()
    e_rob = np.abs(rob.p - legs.DEFAULT_PARAMS)[limb].max()
    assert e_rob < 0.004 and e_rob < 0.5 * e_lin


def test_scipy_and_lm_solvers_agree(legs):
    rng = np.random.default_rng(5)
    Q = _poses(legs, 6, rng)
    X = _data(legs, Q, legs.DEFAULT_PARAMS, rng)
    Q0 = fit.initial_poses_3d(legs, X)
    a = fit.fit_3d(legs, X, Q0, solver="lm")
    b = fit.fit_3d(legs, X, Q0, solver="scipy")
    assert abs(a.rms - b.rms) < 0.02
    assert np.abs(a.p - b.p).max() < 2e-3


def _observations(m, cams, Q, p, rng, noise=0.5):
    C = pack_cameras(cams)
    obs = []
    for q in Q:
        X = m.markers(q, p)
        pairs = np.array([(c, k) for c in range(len(C)) for k in range(m.N_MARKER)
                          if rng.random() > 0.1])
        uv = np.array([project(X[k], C[c]) for c, k in pairs]) + rng.normal(0, noise, (len(pairs), 2))
        obs.append(fit.Observations(pairs, uv))
    return obs


def test_fit_2d_recovers_lengths(legs):
    rng = np.random.default_rng(6)
    cams = ring_rig(3, 3.5, 2.2, (0.0, 0.0, 0.5))
    Q = _poses(legs, 12, rng, spread=0.4)
    p_true, _ = _subject(legs, rng)
    obs = _observations(legs, cams, Q, p_true, rng)
    Q0 = Q + rng.normal(0, 0.05, Q.shape)
    res = fit.fit_2d(legs, cams, obs, Q0, loss="soft_l1")
    limb = [i for i, n in enumerate(legs.PARAM_NAMES) if "hip" not in n]
    assert np.abs(res.p - p_true)[limb].max() < 0.005
    assert res.unit == "px" and 0.2 < res.rms < 1.0


def test_fit_2d_prior_pulls_toward_p_prior(legs):
    """A tight prior holds p at its centre: the YAML values by default, a given subject's
    parameters with p_prior (what a refit of a fitted subject uses)."""
    rng = np.random.default_rng(8)
    cams = ring_rig(3, 3.5, 2.2, (0.0, 0.0, 0.5))
    Q = _poses(legs, 6, rng, spread=0.4)
    p_true, _ = _subject(legs, rng)
    obs = _observations(legs, cams, Q, p_true, rng)
    kw = {"prior_sigma": 1e-5, "hold": None, "max_nfev": 20}
    yaml = fit.fit_2d(legs, cams, obs, Q, p_true, **kw)
    subject = fit.fit_2d(legs, cams, obs, Q, legs.DEFAULT_PARAMS, p_prior=p_true, **kw)
    assert np.abs(yaml.p - legs.DEFAULT_PARAMS).max() < 1e-3
    assert np.abs(subject.p - p_true).max() < 1e-3
    assert np.abs(p_true - legs.DEFAULT_PARAMS).max() > 0.01


def test_pixel_params_jacobian_matches_finite_differences(legs):
    rng = np.random.default_rng(7)
    cams = pack_cameras(ring_rig(3, 3.5, 2.2, (0.0, 0.0, 0.5)))
    Q = _poses(legs, 1, rng)
    obs = _observations(legs, cams, Q, legs.DEFAULT_PARAMS, rng)
    prob = lsq.Problem2D(legs, cams, obs, Q, None, True, None, 0.5, None)
    z = prob.z0.copy()
    J = prob.jac(z, dense=True)
    h = 1e-6
    for j in range(legs.N_STATE, len(z)):  # the parameter columns
        e = np.zeros_like(z)
        e[j] = h
        fd = (prob.fun(z + e) - prob.fun(z - e)) / (2 * h)
        assert np.allclose(J[:, j], fd, rtol=1e-5, atol=1e-4)


def test_bad_shapes_raise_input_error(legs):
    with pytest.raises(InputError, match="shape"):
        fit.fit_3d(legs, np.zeros((4, 3, 3)))
    with pytest.raises(InputError, match="no observed"):
        fit.fit_3d(legs, np.full((2, legs.N_MARKER, 3), np.nan))
    with pytest.raises(InputError, match="solver"):
        fit.fit_3d(legs, np.zeros((1, legs.N_MARKER, 3)), solver="magic")


def test_arrow_solve_matches_dense_solve():
    rng = np.random.default_rng(8)
    T, n, k = 5, 4, 3
    J = np.zeros((T * 6, T * n + k))
    for t in range(T):  # each frame's rows see its own pose block and the shared parameters
        J[t * 6:(t + 1) * 6, t * n:(t + 1) * n] = rng.normal(size=(6, n))
        J[t * 6:(t + 1) * 6, T * n:] = rng.normal(size=(6, k))
    A, b, damp = J.T @ J, rng.normal(size=T * n + k), rng.uniform(0.1, 1.0, T * n + k)
    x = lsq.arrow_solve(A, damp, b, T, n)
    assert np.allclose(x, np.linalg.solve(A + np.diag(damp), b), atol=1e-10)


def test_wrap_turns_takes_a_wide_yaw_into_one_turn_and_keeps_the_pose():
    m = fit.FastBackend(gm.load("gamodel/models/hdm05_lower.yaml"))
    rng = np.random.default_rng(5)
    q = _poses(m, 1, rng, spread=0.4)[0]
    yaw = list(m.STATE_NAMES).index("pelvis_z")
    q[yaw] = np.radians(700.0)
    w = fit.wrap_turns(m, q)
    assert np.isclose(np.degrees(w[yaw]), -20.0)
    assert np.array_equal(np.delete(w, yaw), np.delete(q, yaw))  # limited angles untouched
    assert np.allclose(m.markers(w), m.markers(q), atol=1e-12)


def test_a_full_circle_angle_stopped_at_its_bound_is_fitted_from_the_other_side():
    from gamodel.kinematics.spec import standard_model_path
    m = fit.FastBackend(gm.load(standard_model_path("hdm05_full")))
    s = list(m.STATE_NAMES)
    lo, hi = lsq.state_bounds(m)
    j = s.index("l_uarm_y")  # the shoulder: limits [-180, 180], one turn exactly
    assert np.isclose(hi[j] - lo[j], 2 * np.pi)
    q_true = fit.neutral_pose(m)
    q_true[j] = lo[j] + np.radians(10.0)   # 10 degrees past the upper bound, seen from it
    X = m.markers(q_true)
    q0 = q_true.copy()
    q0[j] = hi[j] - np.radians(5.0)
    q, rms = fit.fit_pose_3d(m, X, q0)
    assert q[j] > hi[j] - 1e-3 and rms > 1e-3, s[j]  # stuck at the bound it started beside
    q, rms = fit._unstick(m, X, q, rms, None, "linear")
    assert rms < 1e-6 and np.isclose(np.cos(q[j] - q_true[j]), 1.0)
