"""gamodel.kinematics.algebra: numeric rotors against scipy, and the gmt-based generic route against clifford."""

import math

import numpy as np
import pytest
import symengine as se
from scipy.spatial.transform import Rotation

from gamodel.kinematics import algebra as A

RNG = np.random.default_rng(7)


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def test_rotor_is_right_handed_rotation():
    for _ in range(50):
        n, t = unit(RNG.normal(size=3)), RNG.uniform(-3, 3)
        ref = Rotation.from_rotvec(n * t).as_matrix()
        assert np.allclose(A.rotor_matrix(A.rotor(n, t)), ref, atol=1e-14)


def test_axis_rotors_match_textbook_matrices():
    t = 0.3
    c, s = math.cos(t), math.sin(t)
    rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    assert np.allclose(A.rotor_matrix(A.rotor([0, 0, 1], t)), rz, atol=1e-15)
    assert np.allclose(A.rotor_matrix(A.rotor([1, 0, 0], t)), rx, atol=1e-15)


def random_mv():
    return A.layout.MultiVector(value=RNG.normal(size=8))


def test_generic_product_equals_clifford():
    for _ in range(30):
        a, b = random_mv(), random_mv()
        assert np.allclose(A.gp(list(a.value), list(b.value)), (a * b).value, atol=1e-13)
        assert np.allclose(A.rev(list(a.value)), (~a).value)


def test_generic_product_on_symbols():
    xs = se.symbols("a0:8")
    ys = se.symbols("b0:8")
    prod = A.gp(list(xs), list(ys))
    a, b = random_mv(), random_mv()
    subs = {**dict(zip(xs, a.value)), **dict(zip(ys, b.value))}
    got = [float(se.sympify(e).subs(subs)) for e in prod]
    assert np.allclose(got, (a * b).value, atol=1e-12)


def test_axis_block_equals_rotor_matrix_and_is_trig_of_the_full_angle():
    c, s = se.symbols("c s")
    for _ in range(20):
        n, t = unit(RNG.normal(size=3)), RNG.uniform(-3, 3)
        num = np.array(A.axis_block(n, math.cos(t), math.sin(t)), dtype=float)
        assert np.allclose(num, A.rotor_matrix(A.rotor(n, t)), atol=1e-14)
        sym = A.axis_block(n, c, s)
        assert {str(x) for row in sym for e in row for x in se.sympify(e).free_symbols} <= {"c", "s"}


def test_rotor_block_of_unnormalised_rotor_scales_by_norm_squared():
    r = A.rotor(unit([1, 2, 3]), 0.8) * 2.5
    block = np.array(A.rotor_block(list(r.value)), dtype=float)
    assert np.allclose(block, 6.25 * A.rotor_matrix(A.rotor(unit([1, 2, 3]), 0.8)))


def test_swing_rotor_maps_d_to_d2_without_twist():
    for _ in range(30):
        d, d2 = unit(RNG.normal(size=3)), unit(RNG.normal(size=3))
        r = A.swing_rotor(d, d2)
        assert np.allclose(A.sandwich(r, d), d2, atol=1e-13)
        axis = np.cross(d, d2)
        assert np.allclose(A.sandwich(r, axis), axis, atol=1e-13)  # rotation about d x d' only
        assert abs(float((r * ~r).value[0]) - 1) < 1e-13


def test_rotor_rejects_zero_axis():
    with pytest.raises(ValueError, match="non-zero"):
        A.rotor([0, 0, 0], 0.5)
