"""generated/<model>.py against independent references: clifford rotor chain, finite differences, cv2."""

import importlib

import numpy as np
import pytest

from gamodel.kinematics import chain
from gamodel.vision.camera import pack_cameras, ring_rig
from gamodel.kinematics.parse import load_model

MODELS = ("leg", "two_legs", "two_arms", "full_body")
RNG = np.random.default_rng(3)


def gen(name):
    return importlib.import_module(f"generated.{name}")


def states(g, n, rng=RNG):
    Q = rng.uniform(-1.2, 1.2, (n, g.N_STATE))
    Q[:, :3] = rng.uniform(-0.5, 0.5, (n, 3)) + [0, 0, 1]
    return Q


def params(g, rng=RNG):
    return g.DEFAULT_PARAMS * rng.uniform(0.8, 1.2, g.N_PARAM)


@pytest.mark.parametrize("name", MODELS)
def test_markers_equal_rotor_chain_at_1000_states(name):
    g, model = gen(name), load_model(name)
    Q, p = states(g, 1000), params(g)
    got = g.markers_batch(Q, p)
    ref = np.array([chain.reference(model, q, p)[1] for q in Q])
    assert np.abs(got - ref).max() <= 1e-12
    gj = g.joints_batch(Q[:50], p)
    assert np.abs(gj - np.array([chain.reference(model, q, p)[0] for q in Q[:50]])).max() <= 1e-12
    for q in Q[:20]:
        assert np.abs(g.markers(q, p) - chain.reference(model, q, p)[1]).max() <= 1e-12


@pytest.mark.parametrize("name", MODELS)
def test_jacobians_equal_central_differences(name):
    # central differences with h = 1e-6 on O(1 m) positions: truncation ~ h^2 |f'''| / 6 ~ 1e-13,
    # rounding ~ eps |f| / h ~ 2e-10; a tolerance of 1e-7 m/rad is far above both and far below
    # any real error (a wrong entry is O(0.1)).
    g, h = gen(name), 1e-6
    for q in states(g, 5):
        p = params(g)
        J = g.markers_jacobian(q, p)
        fd = np.stack([(g.markers(q + h * e, p) - g.markers(q - h * e, p)) / (2 * h)
                       for e in np.eye(g.N_STATE)], axis=-1)
        assert np.abs(J - fd).max() < 1e-7
        Jp = g.params_jacobian(q, p)
        fdp = np.stack([(g.markers(q, p + h * e) - g.markers(q, p - h * e)) / (2 * h)
                        for e in np.eye(g.N_PARAM)], axis=-1).reshape(Jp.shape)
        assert np.abs(Jp - fdp).max() < 1e-7


@pytest.mark.parametrize("name", MODELS)
def test_batched_equals_looped(name):
    g = gen(name)
    Q, p = states(g, 7), params(g)
    assert np.array_equal(g.markers_batch(Q, p), np.array([g.markers(q, p) for q in Q]))
    assert np.allclose(g.markers_jacobian_batch(Q, p), np.array([g.markers_jacobian(q, p) for q in Q]),
                       rtol=0, atol=1e-15)
    assert np.array_equal(g.joints_batch(Q), np.array([g.joints(q) for q in Q]))


@pytest.mark.parametrize("name", MODELS)
def test_segment_lengths_and_constants(name):
    g, model = gen(name), load_model(name)
    assert g.STATE_NAMES == model.state_names and g.PARAM_NAMES == model.param_names
    assert g.MARKER_NAMES == model.marker_names and g.N_SEGMENT == len(model.segments)
    assert g.SEGMENT_ENDS.shape == (g.N_SEGMENT, 2) and g.LIMITS.shape == (g.N_STATE, 2)
    assert g.SOURCE_SHA256 == model.source_sha256 and g.MODEL_NAME == model.name
    lengths = np.array([s.length.value for s in model.segments])
    for q in states(g, 10):
        j = g.joints(q)
        d = np.linalg.norm(j[g.SEGMENT_ENDS[:, 1]] - j[g.SEGMENT_ENDS[:, 0]], axis=1)
        assert np.allclose(d, lengths, atol=1e-13)


def distorted_rig(n=3):
    cams = ring_rig(n, 4.0, 1.2, look_at=(0.0, 0.0, 1.0))
    packed = pack_cameras(cams)
    packed[:, 4:9] = [[-0.21, 0.08, 0.0012, -0.0007, -0.01], [0.1, -0.05, -0.001, 0.002, 0.02],
                      [-0.3, 0.12, 0.0, 0.0005, 0.0]][:n]
    return packed


def test_measure_equals_cv2_project_points():
    cv2 = pytest.importorskip("cv2")
    g, cams = gen("two_legs"), distorted_rig()
    for q in states(g, 20):
        y, H = g.measure(q, cams)
        X = g.markers(q)
        ref = []
        for cam in cams:
            K = np.array([[cam[0], 0, cam[2]], [0, cam[1], cam[3]], [0, 0, 1]])
            rvec, _ = cv2.Rodrigues(cam[9:18].reshape(3, 3))
            uv, _ = cv2.projectPoints(X, rvec, cam[18:21], K, cam[4:9])
            ref.append(uv.reshape(-1, 2))
        assert np.abs(y - np.concatenate(ref).reshape(-1)).max() <= 1e-9
        assert H.shape == (2 * 3 * g.N_MARKER, g.N_STATE)


def test_measure_jacobian_and_pairs():
    g, cams = gen("two_legs"), distorted_rig()
    q, h = states(g, 1)[0], 1e-6
    y, H = g.measure(q, cams)
    fd = np.stack([(g.measure(q + h * e, cams)[0] - g.measure(q - h * e, cams)[0]) / (2 * h)
                   for e in np.eye(g.N_STATE)], axis=-1)
    assert np.abs(H - fd).max() < 1e-4  # pixels per unit: |y| ~ 1e3 px, rounding ~ 1e3 eps / h ~ 2e-7
    pairs = np.array([[2, 5], [0, 0], [1, 7], [2, 5]])
    ys, Hs = g.measure(q, cams, pairs)
    rows = np.ravel([[2 * (c * g.N_MARKER + m), 2 * (c * g.N_MARKER + m) + 1] for c, m in pairs])
    assert np.array_equal(ys, y[rows]) and np.allclose(Hs, H[rows], rtol=1e-13, atol=1e-12)
    Yb = g.measure_batch(np.array([q, q]), cams, pairs)
    assert np.allclose(Yb, [ys, ys], rtol=0, atol=1e-9)


def test_bad_inputs_raise_one_line_errors():
    from gamodel.errors import InputError
    g = gen("leg")
    with pytest.raises(InputError, match="q must have shape"):
        g.markers(np.zeros(3))
    with pytest.raises(InputError, match="pairs"):
        g.measure(np.zeros(g.N_STATE), distorted_rig(), pairs=[[5, 0]])


def test_measure_jacobian_batch_equals_looped_measure():
    g, cams = gen("two_legs"), distorted_rig()
    Q = states(g, 6)
    for pairs in (None, np.array([[2, 1], [0, 3], [2, 0], [1, 7]])):
        Y, H = g.measure_jacobian_batch(Q, cams, pairs)
        for i, q in enumerate(Q):
            y, h = g.measure(q, cams, pairs)
            assert np.allclose(Y[i], y, rtol=0, atol=1e-9) and np.allclose(H[i], h, rtol=1e-12, atol=1e-9)
