"""Subjects (gamodel.data.sim.subject): the numeric chain against the clifford reference and the
generated kernels, random subjects that really differ from the model, bodies the motions run
on with their own legs on the floor, and other models driven by a motion or a CSV."""

import dataclasses

import numpy as np
import pytest
import yaml

from gamodel import io
from gamodel.cli import main
from gamodel.data.sim.base import floor_clearance
from gamodel.data.sim.detections import simulate_case
from gamodel.data.sim.motions import tap_dance, walking
from gamodel.data.sim.subject import (
    ASYMMETRY,
    LENGTH_SCALE,
    OFFSET_MOVE,
    RADIUS_SCALE,
    Subject,
    SubjectBody,
    pose,
    side_pairs,
)
from gamodel.kinematics.chain import reference
from gamodel.kinematics.parse import load_model
from gamodel.kinematics.spec import STANDARD_MODELS, Scalar, to_dict
from gamodel.runtime.loader import load


def _with_subject(model, subject):
    """The model with the subject's lengths and offsets baked in (for the clifford reference)."""
    segs = tuple(dataclasses.replace(s, length=Scalar(L)) for s, L in zip(model.segments, subject.lengths))
    marks = tuple(dataclasses.replace(m, offset=tuple(Scalar(c) for c in o))
                  for m, o in zip(model.markers, subject.offsets))
    return dataclasses.replace(model, segments=segs, markers=marks)


@pytest.mark.parametrize("name", STANDARD_MODELS)
def test_chain_matches_the_generated_module_at_the_defaults(name):
    model, module = load_model(name), load(name)
    Q = np.random.default_rng(1).uniform(-1.5, 1.5, (40, len(model.state_names)))
    J, X = pose(model, Subject.default(model), Q)
    assert np.abs(X - module.markers_batch(Q)).max() < 1e-12
    assert np.abs(J - module.joints_batch(Q)).max() < 1e-12


@pytest.mark.parametrize("name", STANDARD_MODELS)
def test_chain_matches_clifford_rotors_with_random_lengths_and_offsets(name):
    model = load_model(name)
    rng = np.random.default_rng(2)
    subject = Subject.random(model, rng)
    baked = _with_subject(model, subject)
    Q = rng.uniform(-1.5, 1.5, (6, len(model.state_names)))
    J, X = pose(model, subject, Q)
    for k, q in enumerate(Q):
        J_ref, X_ref = reference(baked, q)
        assert np.abs(X[k] - X_ref).max() < 1e-12 and np.abs(J[k] - J_ref).max() < 1e-12


def test_body_has_the_module_attributes_with_the_subjects_radii():
    model, module = load_model("two_legs"), load("two_legs")
    subject = Subject.random(model, np.random.default_rng(3))
    body = SubjectBody(model, subject)
    assert body.STATE_NAMES == module.STATE_NAMES and body.MARKER_NAMES == module.MARKER_NAMES
    assert body.MARKER_SEGMENT == tuple(module.MARKER_SEGMENT)
    assert np.array_equal(body.SEGMENT_ENDS, module.SEGMENT_ENDS)
    assert np.array_equal(body.LIMITS, module.LIMITS)
    assert np.array_equal(body.SEGMENT_RADII, subject.radii)
    with pytest.raises(ValueError):
        body.markers_batch(np.zeros((1, body.N_STATE)), p=module.DEFAULT_PARAMS)


@pytest.mark.parametrize("seed", range(5))
def test_random_subject_differs_from_the_model(seed):
    model = load_model("two_legs")
    base, subject = Subject.default(model), Subject.random(model, np.random.default_rng(seed))
    scale = np.array(subject.lengths) / base.lengths
    assert ((scale < 0.95) | (scale > 1.05)).any()
    assert (scale >= LENGTH_SCALE[0]).all() and (scale <= LENGTH_SCALE[1]).all()
    moves = np.linalg.norm(np.array(subject.offsets) - base.offsets, axis=1)
    assert (moves > 0).all() and (moves <= OFFSET_MOVE + 1e-12).all()
    radius = np.array(subject.radii) / base.radii
    assert not np.allclose(radius, 1.0)
    assert (radius >= RADIUS_SCALE[0]).all() and (radius <= RADIUS_SCALE[1]).all()
    pairs = side_pairs(model)
    right = np.flatnonzero(pairs != np.arange(len(pairs)))
    assert len(right) == 4                                  # r_hip .. r_foot pair with l_*
    ratio = scale[right] / scale[pairs[right]]
    assert (ratio != 1.0).all() and (np.abs(ratio - 1) <= 2 * ASYMMETRY / (1 - ASYMMETRY)).all()


def test_random_subjects_reproduce_by_seed():
    model = load_model("full_body")
    a, b = (Subject.random(model, np.random.default_rng(7)) for _ in range(2))
    assert a == b and a != Subject.random(model, np.random.default_rng(8))


def test_random_subjects_truth_is_not_the_models():
    case = simulate_case("walking", frames=60, seed=1, subject="random")
    model_truth = case.module.markers_batch(case.Q_true)
    gap = np.linalg.norm(case.markers_true - model_truth, axis=-1)
    assert np.median(gap) > 0.01
    default = simulate_case("walking", frames=60, seed=1, subject="default")
    assert np.array_equal(default.markers_true, default.module.markers_batch(default.Q_true))
    assert case.draw["subject"]["kind"] == "random" and default.draw["subject"]["kind"] == "default"


@pytest.mark.parametrize("motion", [walking, tap_dance])
@pytest.mark.parametrize("seed", [0, 1])
def test_random_subject_stands_on_the_floor_with_its_own_legs(motion, seed):
    model = load_model("two_legs")
    body = SubjectBody(model, Subject.random(model, np.random.default_rng(seed)))
    Q = motion(body, fps=60.0, duration=2.0, seed=seed)
    clearance = floor_clearance(body, Q)
    assert clearance.min() > -0.003                          # never through the floor
    assert clearance.min(axis=1).max() < 0.03                # and never hovering


def _user_model(tmp_path, keep, rename=None, name="my_legs"):
    """two_legs as a user's YAML: only the segments (and their markers) in ``keep``, renamed."""
    data = to_dict(load_model("two_legs"))
    data["name"] = name
    data["segments"] = [s for s in data["segments"] if s["name"] in keep]
    data["markers"] = [m for m in data["markers"] if m["segment"] in keep]
    rename = rename or (lambda n: n)
    kept = {n for seg in data["segments"] for n in seg["joint"]["names"]}
    rot = data["origin"]["rotation"]
    rot["gauge"] = [rename(g) for g in rot["gauge"] if g in kept]
    for item in data["segments"] + data["markers"]:
        item.update({k: rename(item[k]) for k in ("name", "segment", "parent") if k in item})
        if "joint" in item:
            item["joint"]["names"] = [rename(n) for n in item["joint"]["names"]]
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_a_users_model_gets_the_motions_angles_by_state_name(tmp_path):
    left = ("l_hip", "l_thigh", "l_shank", "l_foot")
    path = _user_model(tmp_path, left)
    case = simulate_case("walking", frames=45, seed=2, model=str(path))
    own = walking(load("two_legs"), fps=60.0, duration=45 / 60.0, seed=2)
    names = load("two_legs").STATE_NAMES
    assert case.module.STATE_NAMES == tuple(n for n in names if not n.startswith("r_"))
    for j, n in enumerate(case.module.STATE_NAMES):
        assert np.array_equal(case.Q_true[:, j], own[:, names.index(n)])
    assert case.draw["driven_by"].startswith("motion mapped") and len(case.draw["mapped_states"]) == 11


def test_a_model_without_the_motions_states_exits_2_naming_it(tmp_path, capsys):
    path = _user_model(tmp_path, ("l_hip", "l_thigh"), rename=lambda n: n.replace("l_", "left_"),
                       name="other")
    code = main(["simulate", "walking", "--frames", "5", "--model", str(path), "--out",
                 str(tmp_path / "x")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1 and str(path) in err and "--model" in err
    assert not (tmp_path / "x").exists()


def test_a_joint_angle_csv_drives_the_model(tmp_path):
    case = simulate_case("golf", frames=30, seed=4)
    csv = tmp_path / "angles.csv"
    io.write_states(csv, np.arange(30), case.module.STATE_NAMES, case.Q_true)
    again = simulate_case("golf", frames=20, seed=4, states=str(csv))
    assert np.array_equal(again.Q_true, case.Q_true[:20])
    assert np.allclose(again.markers_true, case.markers_true[:20], atol=1e-12)
    assert again.draw["driven_by"] == "states"
