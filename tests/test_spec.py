"""Model YAML loading: standard models, every rejection with its message, round trips."""

import dataclasses
import math

import pytest
import yaml
from hypothesis import given, settings, strategies as st

from gamodel.errors import ModelError
from gamodel.kinematics.spec import STANDARD_MODELS, dump_model, standard_model_path, with_params
from gamodel.kinematics.parse import load_model, parse_model

LEG = standard_model_path("leg").read_text()


def test_standard_models_load():
    sizes = {name: load_model(name) for name in STANDARD_MODELS}
    assert len(sizes["two_legs"].state_names) == 18  # the paper's 17 plus the root heading
    assert sizes["two_legs"].marker_names == ("l_hip", "l_knee", "l_ankle", "l_toe",
                                              "r_hip", "r_knee", "r_ankle", "r_toe")
    assert len(sizes["full_body"].segments) >= 15 and len(sizes["full_body"].markers) >= 20
    assert sizes["leg"].state_names[:3] == ("a_x", "a_y", "a_z")


def test_leg_matches_the_paper():
    leg = load_model("leg")
    assert [s.joint.type for s in leg.segments] == ["swing", "ball", "hinge", "hinge"]
    knee, ankle = leg.segments[2].joint, leg.segments[3].joint
    assert knee.axis == ankle.axis  # thigh, shank and foot stay in one plane
    assert knee.limits[0][0] == 0.0  # no hyperextension


def _err(text, name="models/bad.yaml"):
    with pytest.raises(ModelError) as info:
        parse_model(text.encode(), name)
    message = str(info.value)
    assert "\n" not in message and message.startswith(name)
    return message


@pytest.mark.parametrize("old,new,expected", [
    ("type: hinge", "type: balll", ":{line}: segments[2].joint.type must be one of ball, swing, hinge, fixed (got 'balll')"),
    ("{value: 0.43, estimate: true}", "-0.4", ":{line}: segments[2].length must be > 0 (got -0.4)"),
    ("{value: 0.43, estimate: true}", "0", "segments[2].length must be > 0 (got 0)"),
    ("{value: 0.43, estimate: true}", ".nan", "segments[2].length must be a finite number (got nan)"),
    ("{value: 0.43, estimate: true}", "'long'", "segments[2].length must be a number (got 'long')"),
    ("radius: 0.07", "radiuss: 0.07", "segments[1].radiuss is not a known key"),
    ("parent: l_thigh", "parent: l_thig", "segments[2].parent must be 'origin' or a segment name (got unknown 'l_thig')"),
    ("parent: l_hip", "parent: l_foot", "segments[1].parent forms a cycle"),
    ("name: l_shank", "name: l_thigh", "segments[2].name must be unique (got duplicate 'l_thigh')"),
    ("[0, 150]", "[150, 0]", "segments[2].joint.limits[0] min must be < max (got [150, 0])"),
    ("axes: xz", "axes: xy", "segments[0].joint.axes must be perpendicular to the rod direction"),
    ("order: yxz", "order: yyz", "segments[1].joint.order must be a permutation of 'xyz'"),
    ("name: l_knee", "name: l_hip", "markers[1].name must be unique"),
    ("segment: l_shank", "segment: l_shin", "markers[2].segment must be a segment name (got unknown 'l_shin')"),
    ("name: leg", "name: [leg", "invalid YAML"),
    ("axis: [0, 1, 0]", "axis: [0, 0, 0]", "segments[2].joint.axis must be a non-zero direction"),
    ("axis: [0, 1, 0]", "axis: [0, 1]", "segments[2].joint.axis must be a list of 3 numbers"),
])
def test_rejections_name_line_and_key(old, new, expected):
    assert old in LEG
    line = LEG[: LEG.index(old)].count("\n") + 1  # the line the replaced text is on
    assert expected.replace("{line}", str(line)) in _err(LEG.replace(old, new, 1))


@pytest.mark.parametrize("text,expected", [
    ("", "is empty"),
    ("- 1\n- 2\n", "must be a mapping"),
    ("!!python/object/apply:os.system ['echo hi']\n", "invalid YAML: could not determine a constructor"),
    ("name: x\nsegments: []\nmarkers: []\n", "segments must be a non-empty list"),
    ("name: x\nmarkers: []\n", "segments is required"),
])
def test_rejections_of_whole_files(text, expected):
    assert expected in _err(text)


def test_huge_file_is_refused_before_parsing(tmp_path):
    path = tmp_path / "huge.yaml"
    path.write_text("# " + "x" * 10_000_000)
    with pytest.raises(ModelError, match="too large"):
        load_model(path)


def test_missing_file():
    with pytest.raises(ModelError, match="no such model file"):
        load_model("/nonexistent/model.yaml")


def test_parents_may_come_after_children_but_yaml_order_is_kept_when_valid():
    data = yaml.safe_load(LEG)
    data["segments"] = data["segments"][::-1]
    model = parse_model(yaml.safe_dump(data).encode())
    assert [s.name for s in model.segments] == ["l_hip", "l_thigh", "l_shank", "l_foot"]
    assert [s.name for s in load_model("two_legs").segments][:4] == ["l_hip", "l_thigh", "l_shank", "l_foot"]


def test_hostile_names_are_kept_as_data():
    hostile = 'x); import os #"\\'
    model = parse_model(LEG.replace("name: l_knee", f"name: {yaml.safe_dump(hostile).split(chr(10))[0]}").encode())
    assert hostile in model.marker_names
    assert "must not contain control characters" in _err(LEG.replace("name: l_knee", 'name: "a\\nb"'))


@pytest.mark.parametrize("name", STANDARD_MODELS)
def test_dump_round_trip(name):
    model = load_model(name)
    back = parse_model(dump_model(model).encode())
    assert dataclasses.replace(back, source=model.source, source_sha256=model.source_sha256) == model


def test_with_params_bakes_values():
    model = load_model("leg")
    fitted = with_params(model, {"l_thigh.length": 0.5})
    assert fitted.segments[1].length.value == 0.5 and fitted.segments[1].length.estimate
    assert fitted.segments[2].length == model.segments[2].length


lengths = st.floats(min_value=1e-3, max_value=5.0, allow_nan=False)
angles = st.floats(min_value=-170, max_value=170, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(lengths, lengths, angles, st.floats(1, 20), st.text(min_size=1, max_size=20).filter(
    lambda s: s.strip() == s and s and s.isprintable()))
def test_property_round_trip(l1, l2, lo, width, marker_name):
    data = yaml.safe_load(LEG)
    data["segments"][1]["length"] = l1
    data["segments"][2]["length"] = {"value": l2, "estimate": True}
    data["segments"][2]["joint"]["limits"] = [[lo, lo + width]]
    data["markers"][1]["name"] = marker_name
    model = parse_model(yaml.safe_dump(data, allow_unicode=True).encode())
    assert model.segments[1].length.value == l1 and model.segments[2].length.estimate
    assert math.isclose(model.segments[2].joint.limits[0][0], math.radians(lo))
    assert model.markers[1].name == marker_name
    back = parse_model(dump_model(model).encode())
    assert back.markers == model.markers
    assert [s.length for s in back.segments] == [s.length for s in model.segments]
    assert math.isclose(back.segments[2].joint.limits[0][1], model.segments[2].joint.limits[0][1],
                        rel_tol=1e-14, abs_tol=1e-14)  # degrees <-> radians may move the last bit


junk = st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
                    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4),
                    max_leaves=20)


@settings(max_examples=150, deadline=None)
@given(junk)
def test_property_garbage_gives_model_error_only(value):
    data = yaml.safe_load(LEG)
    data["segments"][1]["joint"] = value
    with pytest.raises(ModelError):
        parse_model(yaml.safe_dump(data).encode())
