"""hypothesis: calibration TOML round trips, and garbage only ever raises InputError."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gamodel.vision.camera import Camera, calibration_toml, natural_key, read_calibration, save_calibration
from gamodel.errors import InputError

from test_camera_calibration import VALID

SETTINGS = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
_counter = itertools.count()

finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
positive = st.floats(1.0, 1e5, allow_nan=False, allow_infinity=False)
name = st.text(st.characters(blacklist_categories=("Cs", "Cc")), min_size=1, max_size=12).filter(
    lambda s: s.strip() == s and s and s != "metadata")


@st.composite
def cameras(draw):
    names = draw(st.lists(name, min_size=1, max_size=4, unique=True))
    out = []
    for n in names:
        K = [[draw(positive), draw(finite), draw(finite)], [0.0, draw(positive), draw(finite)], [0.0, 0.0, 1.0]]
        dist = draw(st.lists(st.floats(-1, 1), min_size=5, max_size=5))
        rvec = draw(st.lists(st.floats(-3, 3), min_size=3, max_size=3))
        tvec = draw(st.lists(finite, min_size=3, max_size=3))
        size = (draw(st.integers(1, 10000)), draw(st.integers(1, 10000)))
        out.append(Camera(n, size, K, dist, rvec, tvec))
    return out


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("toml_props")


def _load_text(folder, text):
    path = folder / f"c{next(_counter)}.toml"
    path.write_text(text, encoding="utf-8")
    return read_calibration(path)


@SETTINGS
@given(cams=cameras())
def test_round_trip(folder, cams):
    path = folder / f"r{next(_counter)}.toml"
    save_calibration(path, cams, {"error": 0.0})
    back, meta = read_calibration(path)
    assert back == sorted(cams, key=lambda c: natural_key(c.name))
    assert meta == {"error": 0.0}


@SETTINGS
@given(text=st.text(max_size=300))
def test_garbage_raises_input_error_only(folder, text):
    try:
        cams, _ = _load_text(folder, text)
    except InputError as err:
        assert "\n" not in str(err)
    else:
        assert all(isinstance(c, Camera) for c in cams)


TOKENS = ["nan", "inf", "-inf", "1e400", "10" * 30, "1" + "0" * 400, "true", '"x"', "[]", "[[1]]", "{a = 1}",
          "1979-05-27T07:32:00Z", "0", "-1", "[1, [2]]", "", "=", "[", "]", '"', "\n", "[cam_1]"]


@SETTINGS
@given(start=st.integers(0, len(VALID)), length=st.integers(0, 20),
       insert=st.one_of(st.sampled_from(TOKENS), st.text(max_size=8)))
def test_mutated_valid_file_raises_input_error_only(folder, start, length, insert):
    text = VALID[:start] + insert + VALID[start + length:]
    try:
        cams, _ = _load_text(folder, text)
    except InputError as err:
        assert "\n" not in str(err)
    else:
        assert len(cams) >= 1 and all(np.isfinite(c.packed()).all() for c in cams)
        calibration_toml(cams)  # anything we accept we can also write
