"""Matching recording labels to model markers (gamodel.kinematics.labels) and picking a shipped model."""

import pytest

from gamodel.errors import InputError, ModelError
from gamodel.kinematics import labels as lab
from gamodel.kinematics.parse import load_model, parse_model
from gamodel.kinematics.spec import (
    available_models,
    shipped_models,
    standard_model_path,
)

MODEL = b"""
name: tiny
segments:
- {name: thigh, length: 0.4, joint: {type: ball}}
markers:
- {name: LKNE, segment: thigh}
- {name: LTHI, segment: thigh, offset: [0, 0.05, 0.1], aliases: ['l thigh wand']}
- {name: LASI, segment: thigh, at: proximal}
"""


def test_prefix_case_spacing_and_aliases_match():
    spec = parse_model(MODEL, "tiny.yaml")
    m = lab.match_labels(spec, ["meinard:lkne", "L_THIGH  WAND", "*0", "meinard:LASI"])
    assert m.cols == (0, 1, 3)
    assert m.missing == () and m.extra == ("*0",)


def test_exact_label_wins_over_a_folded_one_and_missing_markers_are_listed():
    spec = parse_model(MODEL, "tiny.yaml")
    m = lab.match_labels(spec, ["lkne", "LKNE", "RASI"])
    assert m.cols == (1, None, None)
    assert m.missing == ("LTHI", "LASI") and m.extra == ("lkne", "RASI")


def test_explicit_map_comes_before_the_marker_name():
    spec = parse_model(MODEL, "tiny.yaml")
    m = lab.match_labels(spec, ["LKNE", "knee_marker"], {"LKNE": "knee_marker"})
    assert m.cols[0] == 1


def test_a_marker_matching_two_subjects_is_a_one_line_error():
    spec = parse_model(MODEL, "tiny.yaml")
    with pytest.raises(InputError, match="several recording labels"):
        lab.match_labels(spec, ["anna:LKNE", "ben:LKNE"])


@pytest.mark.parametrize("aliases,message", [("'r knee'", "aliases must be a list"),
                                             ("[3]", "aliases[0] must be a label"),
                                             ("['']", "aliases[0] must be a label")])
def test_bad_aliases_are_one_line_model_errors(aliases, message):
    bad = MODEL.replace(b"aliases: ['l thigh wand']", f"aliases: {aliases}".encode())
    with pytest.raises(ModelError) as err:
        parse_model(bad, "tiny.yaml")
    assert str(err.value).startswith("tiny.yaml:7: markers[1].") and message in str(err.value)
    assert "\n" not in str(err.value)


def test_aliases_survive_a_fitted_subject_written_back():
    from gamodel.kinematics.spec import dump_model
    spec = parse_model(MODEL, "tiny.yaml")
    assert parse_model(dump_model(spec).encode()).markers[1].aliases == ("l thigh wand",)


@pytest.mark.parametrize("labels,want", [
    (["Derrick:" + n for n in load_model("plugin_gait_lower").marker_names], "plugin_gait_lower"),
    ([f"male:{n}" for n in load_model("hdm05_lower").marker_names] + ["male:C7"], "hdm05_lower"),
    (["sacrum", "r asis", "l asis", "r knee 1", "l knee 1", "r heel", "l heel", "c7"],
     "bts_davis_lower"),
])
def test_best_model_picks_the_set_the_labels_come_from(labels, want):
    name, match, runners = lab.best_model(labels)
    assert name == want
    score = match.n_matched - 0.5 * len(match.missing)  # a stray trunk label: not a full body
    assert all(m.n_matched - 0.5 * len(m.missing) <= score for _, m in runners)
    assert "runners-up" in lab.format_choice(name, match, runners, len(load_model(name).markers))


def test_no_matching_model_is_an_input_error():
    with pytest.raises(InputError, match="no shipped model matches"):
        lab.best_model(["foo", "bar", "baz"], "x.c3d")


@pytest.mark.parametrize("old, new", [("pig_lower", "bts_davis_lower"),
                                      ("upper_limb", "vicon_upper_limb")])
def test_renamed_models_load_by_their_old_names_with_one_warning(old, new, capsys):
    from gamodel.kinematics import spec
    spec._WARNED.discard(old)
    assert old in available_models() and old not in shipped_models()
    assert standard_model_path(old) == standard_model_path(new)
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "deprecated" in err and repr(new) in err
    standard_model_path(old)
    assert capsys.readouterr().err == ""  # once per process
    assert load_model(old).marker_names == load_model(new).marker_names
