"""hypothesis: TRC round trips, and garbage TRC text only ever raises InputError."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gamodel.errors import InputError
from gamodel.data.recording import Recording, read_trc, write_trc

from test_recording_formats import OPENSIM

SETTINGS = settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
_counter = itertools.count()
coord = st.one_of(st.floats(-1e4, 1e4, allow_nan=False), st.just(float("nan")))
label = st.text("abcXYZ019_.:-", min_size=1, max_size=10)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("trc_props")


@SETTINGS
@given(labels=st.lists(label, min_size=1, max_size=4, unique=True), T=st.integers(1, 6),
       fps=st.floats(1.0, 1000.0), first=st.integers(0, 10**6), up=st.sampled_from("zy"), data=st.data())
def test_trc_round_trip(folder, labels, T, fps, first, up, data):
    pts = np.array(data.draw(st.lists(coord, min_size=T * len(labels) * 3, max_size=T * len(labels) * 3)))
    rec = Recording(labels, pts.reshape(T, len(labels), 3), fps, "m", first, up)
    path = folder / f"r{next(_counter)}.trc"
    write_trc(path, rec)
    back = read_trc(path)
    assert back.labels == rec.labels and back.fps == rec.fps and back.up == up and back.first_frame == first
    np.testing.assert_array_equal(np.isnan(back.points), np.isnan(rec.points))
    np.testing.assert_allclose(back.points, rec.points, atol=1e-9, equal_nan=True)


TOKENS = ["", "\t", "\n", "nan", "inf", "-1", "0", "1e999", "mm", "m", "x", "up=q", "up=y", "NumFrames"]


@SETTINGS
@given(start=st.integers(0, len(OPENSIM)), length=st.integers(0, 30),
       insert=st.one_of(st.sampled_from(TOKENS), st.text(max_size=10)))
def test_mutated_trc_raises_input_error_only(folder, start, length, insert):
    path = folder / f"g{next(_counter)}.trc"
    path.write_text(OPENSIM[:start] + insert + OPENSIM[start + length:], encoding="utf-8")
    try:
        rec = read_trc(path)
    except InputError as err:
        assert "\n" not in str(err)
    else:
        assert rec.points.shape == (rec.n_frames, len(rec.labels), 3) and rec.fps > 0
