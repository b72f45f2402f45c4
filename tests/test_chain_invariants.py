"""gamodel.kinematics.chain: the generic (block) chain equals the clifford rotor chain; geometric invariants."""

import numpy as np
import pytest

from gamodel.kinematics import algebra, chain
from gamodel.kinematics.spec import Joint, Marker, Model, Origin, Scalar, Segment
from gamodel.kinematics.parse import load_model

MODELS = ("leg", "two_legs", "two_arms", "full_body")
RNG = np.random.default_rng(11)


def random_state(model, rng=RNG):
    q = rng.uniform(-1.2, 1.2, len(model.state_names))
    q[:3] = rng.uniform(-1, 1, 3)
    return q


@pytest.mark.parametrize("name", MODELS)
def test_generic_chain_equals_rotor_chain(name):
    model = load_model(name)
    p = np.array([s.value for s in model.params]) * RNG.uniform(0.8, 1.2, len(model.params))
    for _ in range(30):
        q = random_state(model)
        joints, marks = chain.reference(model, q, p)
        gj, gm = chain.generic(model, list(q), list(p))
        assert np.abs(np.array(gj, dtype=float) - joints).max() < 1e-13
        assert np.abs(np.array(gm, dtype=float).reshape(-1, 3) - marks).max() < 1e-13


@pytest.mark.parametrize("name", MODELS)
def test_rod_lengths_are_kept(name):
    model = load_model(name)
    rows = chain.segment_rows(model)
    lengths = np.array([s.length.value for s in model.segments])
    for _ in range(20):
        joints, _ = chain.reference(model, random_state(model))
        got = [np.linalg.norm(joints[d] - joints[p]) for p, d in rows]
        assert np.allclose(got, lengths, atol=1e-13)


def test_leg_thigh_shank_foot_stay_coplanar():
    model = load_model("leg")
    names = [s.name for s in model.segments]
    kinds = [s.joint.type for s in model.segments]
    assert kinds[-2:] == ["hinge", "hinge"] and kinds[1] == "ball"
    for _ in range(50):
        j, _ = chain.reference(model, random_state(model))
        hip, knee, ankle, toe = j[len(names) - 3], j[len(names) - 2], j[len(names) - 1], j[len(names)]
        normal = np.cross(knee - hip, ankle - knee)
        assert abs(np.dot(normal / np.linalg.norm(normal), toe - ankle)) < 1e-13


def test_swing_joint_has_no_twist_about_its_rod():
    model = load_model("two_legs")
    seg = model.segments[0]
    assert seg.joint.type == "swing"
    d = np.asarray(seg.direction, dtype=float)
    for _ in range(50):
        angles = RNG.uniform(-1, 1, 2)
        block = np.array(chain.joint_block(seg, [(np.cos(a), np.sin(a)) for a in angles]), dtype=float)
        d2 = block @ d
        # a twist-free rotation fixes d x d' (its axis) and maps d to d'
        axis = np.cross(d, d2)
        assert np.allclose(block @ axis, axis, atol=1e-13)
        assert np.allclose(block, algebra.rotor_matrix(algebra.swing_rotor(d, d2)), atol=1e-13)
        # and it equals the rotor route of reference_joint_rotor
        assert np.allclose(block, algebra.rotor_matrix(chain.reference_joint_rotor(seg, angles)), atol=1e-13)


def hand_model():
    z = Scalar(0.0)
    segs = (
        Segment("upper", "o", Scalar(0.5, True, "upper.length"), (0.0, 0.0, -1.0),
                Joint("ball", "xyz", None, ("u_x", "u_y", "u_z")), 0.05),
        Segment("lower", "upper", Scalar(0.4), (1.0, 0.0, 0.0),
                Joint("hinge", "", (0.0, 0.0, 1.0), ("l_angle",)), 0.04),
    )
    marks = (Marker("tip", "lower"), Marker("root", "lower", at="proximal", offset=(Scalar(0.1), z, z)),
             Marker("side", "upper", offset=(z, Scalar(0.05, True, "side.offset_y"), z)))
    return Model("hand", Origin("o"), segs, marks)


def test_hand_built_chain_matches_direct_matrices():
    model = hand_model()
    q = np.array([0.1, 0.2, 0.3, 0.4, -0.5, 0.6, 0.7])
    joints, marks = chain.reference(model, q, [0.5, 0.05])
    from scipy.spatial.transform import Rotation as R
    r1 = R.from_euler("XYZ", q[3:6]).as_matrix()  # intrinsic x, then y, then z
    r2 = r1 @ R.from_rotvec([0, 0, q[6]]).as_matrix()
    elbow = q[:3] + r1 @ [0, 0, -0.5]
    assert np.allclose(joints[1], elbow, atol=1e-14)
    assert np.allclose(marks[0], elbow + r2 @ [0.4, 0, 0], atol=1e-14)
    assert np.allclose(marks[1], elbow + r2 @ [0.1, 0, 0], atol=1e-14)
    assert np.allclose(marks[2], elbow + r1 @ [0, 0.05, 0], atol=1e-14)
    assert chain.state_slices(model) == [slice(3, 6), slice(6, 7)]
