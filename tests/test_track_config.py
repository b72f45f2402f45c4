"""TrackerConfig: one nested frozen configuration; values changed by key path, read from TOML,
checked against their fields' types; each default defined once (the sections' dataclasses)."""

import dataclasses

import pytest

from gamodel.errors import InputError
from gamodel.track.association.config import AssociationConfig
from gamodel.track.config import TrackerConfig
from gamodel.track.filters import dynamics


def test_replace_by_key_path_and_by_section():
    cfg = TrackerConfig()
    one = cfg.replace("association.clutter_density", 20)
    assert one.association.clutter_density == 20.0 and cfg.association.clutter_density == 50.0
    many = cfg.replace({"filter.kind": "pf", "filter": {"n_particles": 100}, "seed": 4})
    assert (many.filter.kind, many.filter.n_particles, many.seed) == ("pf", 100, 4)
    paper = dataclasses.replace(cfg, association=AssociationConfig.paper())
    assert paper.association.p_absent == 0.0 and paper.get("association.clutter_density") == 0.0
    assert cfg.replace("startup.init.gate_px", 5).startup.init.gate_px == 5.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.loss.frames = 3


@pytest.mark.parametrize("path, value, needle", [
    ("loss.frame", 3, "loss.frame is not a setting"),
    ("loss.frames", 2.5, "loss.frames must be an integer"),
    ("startup.backfill", 1, "startup.backfill must be true or false"),
    ("filter.sd0", [1, 2], "filter.sd0 must be an array of 4 numbers"),
    ("motion.origin", "still", "motion.origin must be one of"),
])
def test_wrong_key_or_type_is_an_input_error(path, value, needle):
    with pytest.raises(InputError, match=needle):
        TrackerConfig().replace(path, value)


def test_a_section_given_as_a_value_is_refused():
    with pytest.raises(TypeError, match="replace"):
        TrackerConfig(filter="pf")


def test_from_toml_and_to_dict(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text("[filter]\nkind = 'pf'\nsd0 = [0.02, 0.02, 0.2, 1]\n[refit]\nspan = 0\n")
    cfg = TrackerConfig.from_toml(path)
    assert cfg.filter.kind == "pf" and cfg.filter.sd0 == (0.02, 0.02, 0.2, 1.0)
    assert cfg.refit.span == 0 and cfg.to_dict()["refit"]["span"] == 0
    path.write_text("[loss]\nnis = 'high'\n")
    with pytest.raises(InputError, match=r"c\.toml: loss\.nis must be a number"):
        TrackerConfig.from_toml(path)


def test_defaults_are_defined_once():
    cfg = TrackerConfig()
    assert dynamics.DEFAULT_ORIGIN == cfg.motion.origin
    assert dynamics.DEFAULT_ORIGIN_ACCEL == cfg.motion.origin_accel
