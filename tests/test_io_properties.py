"""hypothesis: CSV loaders round trip, and garbage only ever raises InputError."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gamodel.errors import InputError
from gamodel.io import (Detections, read_associations, read_detections, read_markers, read_states,
                        write_detections, write_markers)

SETTINGS = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
_counter = itertools.count()
CAMS = ("cam_1", "cam_2", "cam_10")

safe_name = st.text("abcXYZ019_-.:", min_size=1, max_size=8)
any_float = st.floats(allow_nan=False, allow_infinity=False)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("csv_props")


def _file(folder, text):
    path = folder / f"f{next(_counter)}.csv"
    path.write_text(text, encoding="utf-8", newline="")
    return path


@SETTINGS
@given(rows=st.lists(st.tuples(st.integers(0, 40), st.integers(0, 2), any_float, any_float), max_size=60))
def test_detections_round_trip(folder, rows):
    frame = [r[0] for r in rows]
    det = Detections.from_arrays(frame, [r[1] for r in rows], [r[2:] for r in rows], CAMS)
    path = folder / f"d{next(_counter)}.csv"
    write_detections(path, det)
    back = read_detections(path, CAMS)
    assert back.n_frames == det.n_frames
    for f in set(frame):
        for m in range(3):
            expect = [r[2:] for r in rows if r[0] == f and r[1] == m]  # original order per camera
            np.testing.assert_array_equal(back.get(f, m), np.array(expect, dtype=float).reshape(-1, 2))


@SETTINGS
@given(names=st.lists(safe_name, min_size=1, max_size=4, unique=True), frames=st.lists(
    st.integers(0, 10**6), min_size=1, max_size=5, unique=True), data=st.data())
def test_markers_round_trip(folder, names, frames, data):
    xyz = np.array(data.draw(st.lists(st.one_of(any_float, st.just(float("nan"))),
                                      min_size=len(frames) * len(names) * 3,
                                      max_size=len(frames) * len(names) * 3))).reshape(len(frames), len(names), 3)
    path = folder / f"m{next(_counter)}.csv"
    write_markers(path, frames, names, xyz)
    table = read_markers(path)
    order = np.argsort(frames)
    assert table.names == tuple(names) and table.frames.tolist() == sorted(frames)
    np.testing.assert_array_equal(table.xyz, xyz[order])


HEADERS = ["frame,camera,u,v\n", "frame,marker,x,y,z\n", "frame,camera,det_index,marker\n", "frame,a_x\n", ""]
CELLS = st.one_of(st.sampled_from(["0", "1", "-1", "1.5", "nan", "inf", "", "cam_1", "cam_9", " ", '"',
                                   "1e999", "9" * 30, "\x00", "a,b", '"x,y"', "\r"]), st.text(max_size=6))


@st.composite
def garbage_csv(draw):
    rows = draw(st.lists(st.lists(CELLS, min_size=0, max_size=6), max_size=6))
    body = "\n".join(",".join(r) for r in rows)
    return draw(st.sampled_from(HEADERS)) + body


READERS = [lambda p: read_detections(p, list(CAMS)), read_detections, read_markers,
           lambda p: read_markers(p, ["a"]), read_states, lambda p: read_states(p, ["a_x"]),
           lambda p: read_associations(p, list(CAMS), ["m"]), read_associations]


@SETTINGS
@given(text=st.one_of(garbage_csv(), st.text(max_size=200)), which=st.integers(0, len(READERS) - 1))
def test_garbage_raises_input_error_only(folder, text, which):
    path = _file(folder, text)
    try:
        READERS[which](path)
    except InputError as err:
        assert "\n" not in str(err) and str(path) in str(err)
