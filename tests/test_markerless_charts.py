"""The ball joints' equivalent Euler coordinates (gamodel.markerless.charts)."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from gamodel.markerless import charts
from gamodel.runtime.loader import load


@pytest.fixture(scope="module")
def body():
    return load("body_25b")


def test_twin_is_the_same_rotation_by_scipy():
    rng = np.random.default_rng(1)
    for t in rng.uniform(-3, 3, (20, 3)):
        a = Rotation.from_euler("YXZ", t).as_matrix()  # intrinsic y, x, z (the YAML's yxz)
        b = Rotation.from_euler("YXZ", charts.twin(t)).as_matrix()
        assert np.allclose(a, b, atol=1e-12)


def test_ball_triples_are_the_three_axis_balls(body):
    names = [body.STATE_NAMES[i] for i, _, _ in charts.ball_triples(body)]
    assert names == ["l_thigh_y", "r_thigh_y", "trunk_y", "head_y", "l_upper_arm_y",
                     "r_upper_arm_y"]


def _state(body, q, qd):
    """x = (q, q_dot), as the tracker's process model lays it out, and the velocity index."""
    n = body.N_STATE
    return np.concatenate([q, qd]), np.arange(n) + n


def test_rechart_moves_an_arm_past_its_flexion_bound_without_moving_it(body):
    n = body.N_STATE
    i = list(body.STATE_NAMES).index("l_upper_arm_y")
    q = np.zeros(n)
    q[i:i + 3] = np.radians([-190.0, 20.0, 30.0])     # past flexion -180, behind the head
    q[i + 3] = np.radians(40.0)                         # elbow bent: the twist shows
    x, vel = _state(body, q, np.linspace(0.1, 0.2, n))
    P = np.cov(np.random.default_rng(0).normal(size=(2 * n, 4 * n)))
    P0, x0 = P.copy(), x.copy()
    assert charts.rechart(x, P, charts.ball_triples(body), body.LIMITS, vel)
    lim = body.LIMITS[i:i + 3]
    assert np.all((x[i:i + 3] >= lim[:, 0]) & (x[i:i + 3] <= lim[:, 1]))
    assert np.allclose(body.joints(x[:n]), body.joints(x0[:n]), atol=1e-9)
    assert x[n + i + 1] == -x0[n + i + 1] and x[n + i] == x0[n + i]
    flip = np.ones(2 * n)
    flip[[i + 1, n + i + 1]] = -1
    assert np.allclose(P, flip[:, None] * P0 * flip[None, :])


def test_rechart_keeps_estimates_inside_the_limits(body):
    n = body.N_STATE
    q = np.clip(np.zeros(n), body.LIMITS[:, 0], body.LIMITS[:, 1])
    x, vel = _state(body, q, np.zeros(n))
    P = np.eye(2 * n)
    assert not charts.rechart(x, P, charts.ball_triples(body), body.LIMITS, vel)
    assert np.array_equal(x[:n], q) and np.array_equal(P, np.eye(2 * n))


def test_rechart_wraps_a_twist_past_a_turn(body):
    n = body.N_STATE
    i = list(body.STATE_NAMES).index("r_upper_arm_y")
    q = np.zeros(n)
    q[i + 2] = np.radians(200.0)
    x, vel = _state(body, q, np.zeros(n))
    assert charts.rechart(x, np.eye(2 * n), charts.ball_triples(body), body.LIMITS, vel)
    assert np.isclose(np.degrees(x[i + 2]), -160.0)


def test_hinge_twin_bends_a_straight_elbow_the_other_way_without_moving_the_wrist(body):
    n = body.N_STATE
    triples = charts.ball_triples(body)
    pairs = charts.hinge_pairs(body, triples)
    assert [body.STATE_NAMES[h] for _, h in pairs] == ["l_forearm_angle", "r_forearm_angle"]
    k, h = pairs[0]
    q = np.zeros(n)
    q[k - 2:k + 1] = np.radians([-40.0, 30.0, 100.0])
    q[h] = np.radians(-25.0)                            # bent past straight: below its bound
    x, vel = _state(body, q, np.full(n, 0.3))
    x0 = x.copy()
    assert charts.rechart(x, np.eye(2 * n), triples, body.LIMITS, vel, pairs)
    assert np.isclose(np.degrees(x[h]), 25.0) and np.isclose(np.degrees(x[k]), -80.0)
    assert np.allclose(body.markers(x[:n]), body.markers(x0[:n]), atol=1e-9)
    assert x[n + h] == -x0[n + h] and x[n + k] == x0[n + k]


def test_hinges_with_children_are_not_taken_for_twins(body):
    names = [body.STATE_NAMES[h] for _, h in charts.hinge_pairs(body, charts.ball_triples(body))]
    assert "l_shank_angle" not in names  # the foot below the knee turns with the twist


def test_start_up_knows_which_angles_no_seen_keypoint_moves(body):
    from gamodel.markerless.startup import unseen_states
    foot = {"LAnkle", "LHeel", "LBigToe", "LSmallToe"}
    observed = np.array([n not in foot for n in body.MARKER_NAMES])
    unseen = unseen_states(body, observed, body.DEFAULT_PARAMS)
    # the thigh's twist moves only what hangs below the knee
    assert [body.STATE_NAMES[i] for i in np.flatnonzero(unseen)] == [
        "l_thigh_z", "l_shank_angle", "l_foot_angle"]
    assert not unseen_states(body, np.ones(body.N_MARKER, bool), body.DEFAULT_PARAMS).any()


def test_unwrap_makes_a_recharted_history_continuous_for_the_smoother(body):
    """A right arm swept overhead past its abduction bound: the filter's history jumps to the
    twin where rechart moved it; unwrapped, the states are the continuous sweep again, and
    each frame's prediction is F times the frame before (what the RTS smoother relies on)."""
    from types import SimpleNamespace
    n, dt = body.N_STATE, 1 / 60
    triples = charts.ball_triples(body)
    hinges = charts.hinge_pairs(body, triples)
    i = list(body.STATE_NAMES).index("r_upper_arm_y")
    t = np.arange(12)
    true = np.zeros((12, 2 * n))
    true[:, i:i + 4] = np.radians(np.stack([40 + 0 * t, -170 - 2 * t, -80 + t, 70 + 0 * t], 1))
    true[:, n + i + 1], true[:, n + i + 2] = np.radians(-2 / dt), np.radians(1 / dt)
    F = np.eye(2 * n)
    F[np.arange(n), n + np.arange(n)] = dt
    vel = np.arange(n) + n
    x, x_pred = true.copy(), true.copy()
    for k in range(12):
        if k:
            x_pred[k] = F @ x[k - 1]
        charts.rechart(x[k], np.eye(2 * n), triples, body.LIMITS, vel, hinges)
    assert np.ptp(x[:, i]) > np.pi / 2  # the filter's history does jump
    cov = {"P": np.tile(np.eye(2 * n), (12, 1, 1)), "x_pred": x_pred,
           "P_pred": np.tile(np.eye(2 * n), (12, 1, 1))}
    res = SimpleNamespace(x=x, covariances=cov, run_status=lambda: np.zeros(12, int))
    charts.unwrap_history(res, triples, hinges, vel)
    np.testing.assert_allclose(res.x, true, atol=1e-9)
    for k in range(1, 12):
        np.testing.assert_allclose(cov["x_pred"][k], F @ res.x[k - 1], atol=1e-9)
