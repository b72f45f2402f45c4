"""The compiled C backend (cffi, cached by source hash) equals the Python backend."""

import importlib

import numpy as np
import pytest

from gamodel.vision.camera import pack_cameras, ring_rig

MODELS = ("leg", "two_legs", "two_arms", "full_body")
RNG = np.random.default_rng(5)


@pytest.fixture(scope="module", params=MODELS)
def mod(request):
    g = importlib.import_module(f"generated.{request.param}")
    if g.c.name != "c":
        pytest.skip("no C compiler available")
    return g


def cams():
    packed = pack_cameras(ring_rig(3, 4.0, 1.2, look_at=(0.0, 0.0, 1.0)))
    packed[:, 4:9] = [-0.2, 0.07, 0.001, -0.0006, -0.01]
    return packed


def states(g, n):
    Q = RNG.uniform(-1.2, 1.2, (n, g.N_STATE))
    Q[:, :3] = RNG.uniform(-0.3, 0.3, (n, 3)) + [0, 0, 1]
    return Q


def close(a, b, scale=1.0):
    return a.shape == b.shape and np.abs(a - b).max(initial=0) <= 1e-12 * scale


def test_c_equals_python_single(mod):
    c = mod.c
    for q in states(mod, 20):
        p = mod.DEFAULT_PARAMS * RNG.uniform(0.9, 1.1, mod.N_PARAM)
        assert close(c.markers(q, p), mod.markers(q, p))
        assert close(c.markers_jacobian(q, p), mod.markers_jacobian(q, p))
        assert close(c.params_jacobian(q, p), mod.params_jacobian(q, p))
        assert close(c.joints(q, p), mod.joints(q, p))


def test_c_equals_python_measure(mod):
    c, packed = mod.c, cams()
    for q in states(mod, 10):
        y, H = mod.measure(q, packed)
        yc, Hc = c.measure(q, packed)
        assert close(yc, y, 1e3) and close(Hc, H, 1e3)  # pixels ~ 1e3: relative 1e-12
    pairs = np.array([[1, mod.N_MARKER - 1], [0, 0], [2, 1]])
    assert close(c.measure(q, packed, pairs)[1], mod.measure(q, packed, pairs)[1], 1e3)
    assert close(c.measure(q, list(ring_rig(3, 4.0, 1.2)))[0], mod.measure(q, list(ring_rig(3, 4.0, 1.2)))[0], 1e3)


def test_c_batched_equals_looped(mod):
    c, Q, packed = mod.c, states(mod, 9), cams()
    assert np.array_equal(c.markers_batch(Q), np.array([c.markers(q) for q in Q]))
    assert np.array_equal(c.markers_jacobian_batch(Q), np.array([c.markers_jacobian(q) for q in Q]))
    assert np.array_equal(c.joints_batch(Q), np.array([c.joints(q) for q in Q]))
    Y = c.measure_batch(Q, packed)
    assert np.array_equal(Y[3], c.measure_batch(Q[3:4], packed)[0])
    assert close(Y, np.array([c.measure(q, packed)[0] for q in Q]), 1e3)  # other kernel, other cse
    assert close(Y, mod.measure_batch(Q, packed), 1e3)
    assert c.measure_batch(Q[:0], packed).shape == (0, 2 * 3 * mod.N_MARKER)
    Yj, Hj = c.measure_jacobian_batch(Q, packed)
    assert np.array_equal(Hj[4], c.measure(Q[4], packed)[1]) and np.array_equal(Yj[4], c.measure(Q[4], packed)[0])
    Yp, Hp = mod.measure_jacobian_batch(Q, packed)
    assert close(Yj, Yp, 1e3) and close(Hj, Hp, 1e3)


def test_c_outputs_are_fresh_arrays(mod):
    q = states(mod, 2)
    packed = cams()
    y1, H1 = mod.c.measure(q[0], packed)
    keep = y1.copy(), H1.copy()
    mod.c.measure(q[1], packed)
    assert np.array_equal(y1, keep[0]) and np.array_equal(H1, keep[1])
    packed[0, 0] *= 2  # same array object, changed in place: the C side must see the change
    assert not np.array_equal(mod.c.measure(q[0], packed)[0], y1)


def test_without_a_compiler_c_is_the_python_backend_with_one_warning(tmp_path):
    import os
    import subprocess
    import sys
    from pathlib import Path
    code = ("import warnings, numpy as np; import generated.leg as g\n"
            "with warnings.catch_warnings(record=True) as w:\n"
            "    warnings.simplefilter('always'); c = g.c; c2 = g.c\n"
            "print(c.name, len(w), c is c2); print(w[0].message)\n"
            "print(np.array_equal(c.markers(np.zeros(g.N_STATE)), g.markers(np.zeros(g.N_STATE))))")
    env = {**os.environ, "GAMODEL_CACHE": str(tmp_path), "CC": str(tmp_path / "no-such-cc")}
    res = subprocess.run([sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1], env=env,
                         capture_output=True, text=True, check=True)
    lines = res.stdout.splitlines()
    assert lines[0] == "python 1 True" and lines[2] == "True"
    assert lines[1].startswith("gamodel: C backend unavailable, using Python (")


def test_c_measure_accepts_lists_and_strided_states(mod):
    q = states(mod, 1)[0]
    packed = cams()
    y, H = mod.c.measure(q, packed)
    strided = np.repeat(q, 2)[::2]
    assert not strided.flags.c_contiguous
    for other in (list(q), strided):
        yo, Ho = mod.c.measure(other, packed)
        assert np.array_equal(yo, y) and np.array_equal(Ho, H)
