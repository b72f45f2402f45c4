"""detections.csv, truth.csv / markers.csv, state CSVs, association CSVs and JSON."""

from __future__ import annotations


import numpy as np
import pytest
from error_checks import assert_unreadable

from gamodel.errors import InputError
from gamodel.io import (Detections, json_text, read_associations, read_detections, read_json,
                        read_markers, read_states, write_associations, write_detections, write_json,
                        write_markers, write_states)

CAMS = ["cam_1", "cam_2", "cam_10"]


def _csv(tmp_path, text, name="d.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_detections_any_order_sorted_stably(tmp_path):
    text = ("frame,camera,u,v\n"
            "3,cam_2,1.5,2.5\n"
            "1,cam_1,10,20\n"
            "3,cam_2,7,8\n"
            "3,cam_1,0,0\n"
            "1,cam_1,10,20\n"  # duplicated row: kept
            "3,cam_2,-1e-3,4e2\n")
    det = read_detections(_csv(tmp_path, text), CAMS)
    assert det.cameras == tuple(CAMS)
    assert det.frames.tolist() == [1, 3] and det.n_frames == 4 and len(det) == 6
    np.testing.assert_array_equal(det.get(3, 1), [[1.5, 2.5], [7, 8], [-1e-3, 400]])  # file order
    np.testing.assert_array_equal(det.get(1, 0), [[10, 20], [10, 20]])
    assert det.get(2, 0).shape == (0, 2) and det.get(99, 2).shape == (0, 2)
    assert [a.shape[0] for a in det.per_camera(3)] == [1, 3, 0]


def test_detections_cameras_from_file_sorted_naturally(tmp_path):
    det = read_detections(_csv(tmp_path, "frame,camera,u,v\n0,cam_10,1,1\n0,cam_2,2,2\n"))
    assert det.cameras == ("cam_2", "cam_10")
    np.testing.assert_array_equal(det.get(0, 1), [[1, 1]])


def test_detections_extra_columns_blank_lines_and_column_order(tmp_path):
    text = "v,u,camera,frame,score\n2,1,cam_1,0,0.9\n\n4,3,cam_1,5,0.1\n"
    det = read_detections(_csv(tmp_path, text), CAMS)
    np.testing.assert_array_equal(det.get(5, 0), [[3, 4]])


def test_detections_header_only_is_empty(tmp_path):
    det = read_detections(_csv(tmp_path, "frame,camera,u,v\n"), CAMS, n_frames=10)
    assert len(det) == 0 and det.n_frames == 10 and det.frames.size == 0
    assert det.get(3, 0).shape == (0, 2)


def test_detections_round_trip_is_exact_and_deterministic(tmp_path):
    rng = np.random.default_rng(0)
    n = 5000
    det = Detections.from_arrays(rng.integers(0, 300, n), rng.integers(0, 3, n),
                                 rng.uniform(-0.5, 1279.5, (n, 2)), CAMS)
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    write_detections(a, det)
    back = read_detections(a, CAMS)
    write_detections(b, back)
    assert a.read_bytes() == b.read_bytes()
    for f in range(0, 300, 37):
        for m in range(3):
            np.testing.assert_array_equal(back.get(f, m), det.get(f, m))


def test_from_arrays_keeps_order_within_frame_and_camera():
    det = Detections.from_arrays([2, 0, 2, 2], ["cam_2", "cam_1", "cam_1", "cam_2"],
                                 [[1, 1], [2, 2], [3, 3], [4, 4]], CAMS)
    np.testing.assert_array_equal(det.get(2, 1), [[1, 1], [4, 4]])
    np.testing.assert_array_equal(det.get(2, 0), [[3, 3]])
    with pytest.raises(ValueError):
        Detections.from_arrays([0], ["nope"], [[0, 0]], CAMS)


BAD_DETECTIONS = [
    ("empty", "", 1, "is empty; expected the header 'frame,camera,u,v'"),
    ("no header", "0,cam_1,1,2\n", 1, "header is missing the column 'frame'"),
    ("missing column", "frame,camera,u\n0,cam_1,1\n", 1, "missing the column 'v'"),
    ("repeated column", "frame,camera,u,v,u\n", 1, "repeated column"),
    ("non-numeric u", "frame,camera,u,v\n0,cam_1,1,2\n1,cam_1,abc,2\n", 3, "row 2 column 'u' must be a finite number (got 'abc')"),
    ("nan v", "frame,camera,u,v\n0,cam_1,1,nan\n", 2, "row 1 column 'v' must be a finite number (got 'nan')"),
    ("inf u", "frame,camera,u,v\n0,cam_1,-inf,1\n", 2, "column 'u' must be a finite number"),
    ("empty u", "frame,camera,u,v\n0,cam_1,,1\n", 2, "column 'u' must be a finite number (got '')"),
    ("negative frame", "frame,camera,u,v\n-1,cam_1,1,1\n", 2, "row 1 column 'frame' must be an integer >= 0 (got '-1')"),
    ("fractional frame", "frame,camera,u,v\n0,cam_1,1,1\n\n1.5,cam_1,1,1\n", 4, "row 2 column 'frame' must be an integer >= 0"),
    ("huge frame", "frame,camera,u,v\n99999999999999999999999,cam_1,1,1\n", 2, "must be an integer >= 0"),
    ("unknown camera", "frame,camera,u,v\n0,cam_7,1,1\n", 2, "column 'camera' must be one of cam_1, cam_2, cam_10 (got 'cam_7')"),
    ("empty camera", "frame,camera,u,v\n0, ,1,1\n", 2, "column 'camera' must be one of"),
    ("short row", "frame,camera,u,v\n0,cam_1,1,1\n0,cam_1,1\n", 3, "row 2 has 3 fields (expected 4)"),
    ("NUL byte", "frame,camera,u,v\n0,cam_1,1\x00,1\n", 2, "row 1 column 'u' must be a finite number"),
]


@pytest.mark.parametrize("label,text,line,message", BAD_DETECTIONS, ids=[b[0] for b in BAD_DETECTIONS])
def test_detections_rejections(tmp_path, label, text, line, message):
    path = _csv(tmp_path, text)
    with pytest.raises(InputError) as info:
        read_detections(path, CAMS)
    err = str(info.value)
    assert "\n" not in err and message in err, err
    assert err.startswith(f"{path}:{line}:" if line else f"{path}:"), err


def test_detections_frame_beyond_n_frames(tmp_path):
    with pytest.raises(InputError, match="must be < 5 frames"):
        read_detections(_csv(tmp_path, "frame,camera,u,v\n5,cam_1,0,0\n"), CAMS, n_frames=5)


def test_detections_missing_file_and_bad_encoding(tmp_path):
    assert_unreadable(read_detections, tmp_path, b"frame,camera,u,v\n0,\xff,1,1\n", "cannot read CSV")


def test_detections_100k_rows_round_trip(tmp_path):
    # Speed is measured by the benchmark, not asserted here (a timed test is flaky under load).
    rng = np.random.default_rng(1)
    n = 120_000
    det = Detections.from_arrays(rng.integers(0, 6000, n), rng.integers(0, 3, n),
                                 rng.uniform(0, 1000, (n, 2)), CAMS)
    path = tmp_path / "big.csv"
    write_detections(path, det)
    back = read_detections(path, CAMS)
    assert len(back) == n
    for frame in (0, 17, 5999):
        for cam in range(3):
            np.testing.assert_array_equal(back.get(frame, cam), det.get(frame, cam))


def test_huge_frame_get_is_a_view_in_row_order():
    n = 10_000
    uv = np.random.default_rng(0).uniform(0, 9, (n, 2))
    det = Detections.from_arrays(np.full(n, 7), np.zeros(n, int), uv, CAMS)
    got = det.get(7, 0)
    np.testing.assert_array_equal(got, uv)
    assert not got.flags.writeable and det.get(7, 1).shape == (0, 2)


def test_markers_round_trip_with_nan(tmp_path):
    rng = np.random.default_rng(2)
    xyz = rng.normal(size=(4, 3, 3))
    xyz[1, 2] = np.nan
    path = tmp_path / "truth.csv"
    write_markers(path, [0, 1, 2, 5], ["hip", "knee", "ankle"], xyz)
    table = read_markers(path)
    assert table.frames.tolist() == [0, 1, 2, 5] and table.names == ("hip", "knee", "ankle")
    np.testing.assert_array_equal(table.xyz, xyz)  # bit-exact, NaN in place
    assert path.read_text().splitlines()[0] == "frame,marker,x,y,z"


def test_markers_missing_rows_are_nan_and_order_can_be_fixed(tmp_path):
    text = "frame,marker,x,y,z\n2,b,1,2,3\n0,a,4,5,6\n0,b,,,\n"
    table = read_markers(_csv(tmp_path, text), markers=["a", "b", "c"])
    assert table.frames.tolist() == [0, 2] and table.names == ("a", "b", "c")
    np.testing.assert_array_equal(table.xyz[0, 0], [4, 5, 6])
    assert np.isnan(table.xyz[0, 1]).all() and np.isnan(table.xyz[1, 0]).all() and np.isnan(table.xyz[:, 2]).all()


@pytest.mark.parametrize("text,message", [
    ("frame,marker,x,y,z\n0,a,1,2,3\n0,a,1,2,3\n", "row 2 column 'marker' repeats frame 0 marker 'a'"),
    ("frame,marker,x,y,z\n0,a,1,inf,3\n", "column 'y' must be a finite number or nan"),
    ("frame,marker,x,y\n", "missing the column 'z'"),
    ("frame,marker,x,y,z\n0,zz,1,2,3\n", "column 'marker' must be one of a, b"),
])
def test_markers_rejections(tmp_path, text, message):
    with pytest.raises(InputError, match=None) as info:
        read_markers(_csv(tmp_path, text), markers=["a", "b"])
    assert message in str(info.value)


def test_states_round_trip_with_and_without_std(tmp_path):
    names = ["a_x", "a_y", "thigh_x"]
    q = np.random.default_rng(3).normal(size=(5, 3))
    std = np.abs(q) / 10
    write_states(tmp_path / "truth_state.csv", range(5), names, q)
    t = read_states(tmp_path / "truth_state.csv")
    assert t.names == tuple(names) and t.std is None
    np.testing.assert_array_equal(t.values, q)
    write_states(tmp_path / "state.csv", [4, 0, 1, 2, 3], names, q, std)
    header = (tmp_path / "state.csv").read_text().splitlines()[0]
    assert header == "frame,a_x,a_y,thigh_x,a_x_std,a_y_std,thigh_x_std"
    t = read_states(tmp_path / "state.csv", names=names)
    assert t.frames.tolist() == [0, 1, 2, 3, 4]  # sorted on read
    np.testing.assert_array_equal(t.values, q[[1, 2, 3, 4, 0]])
    np.testing.assert_array_equal(t.std, std[[1, 2, 3, 4, 0]])
    with pytest.raises(InputError, match="missing the column 'knee_angle'"):
        read_states(tmp_path / "state.csv", names=["a_x", "knee_angle"])


def test_associations_round_trip_and_validation(tmp_path):
    path = tmp_path / "truth_assoc.csv"
    write_associations(path, [0, 0, 1], ["cam_1", "cam_2", "cam_1"], [0, 1, 0], ["hip", "", "knee"])
    assert path.read_text() == "frame,camera,det_index,marker\n0,cam_1,0,hip\n0,cam_2,1,\n1,cam_1,0,knee\n"
    a = read_associations(path, cameras=CAMS, markers=["hip", "knee"])
    assert a.frame.tolist() == [0, 0, 1] and a.camera == ("cam_1", "cam_2", "cam_1")
    assert a.det_index.tolist() == [0, 1, 0] and a.marker == ("hip", "", "knee")
    assert a.marker_index(["hip", "knee"]).tolist() == [0, -1, 1]
    with pytest.raises(InputError, match="column 'marker' must be empty or a model marker"):
        read_associations(path, markers=["hip"])
    with pytest.raises(InputError, match="column 'camera' must be one of"):
        read_associations(path, cameras=["cam_1"])


def test_csv_writers_reject_unsafe_names(tmp_path):
    with pytest.raises(InputError, match="commas"):
        write_markers(tmp_path / "m.csv", [0], ["a,b"], np.zeros((1, 1, 3)))
    assert not list(tmp_path.iterdir())


def test_json_is_deterministic_and_strict(tmp_path):
    obj = {"z": np.float64(0.1), "a": [np.int64(3), float("nan"), np.inf], "m": {"k": np.array([1.5, 2.0])},
           "flag": np.bool_(True), 2: "int key"}
    text = json_text(obj)
    assert text == json_text(dict(reversed(list(obj.items()))))
    assert text.index('"2"') < text.index('"a"') < text.index('"flag"') < text.index('"z"')
    assert '"z": 0.1' in text and "NaN" not in text and "null" in text
    assert json_text({"x": 1 / 3}, digits=6) == '{\n  "x": 0.333333\n}\n'
    path = tmp_path / "case.json"
    write_json(path, obj)
    back = read_json(path)
    assert back["m"]["k"] == [1.5, 2.0] and back["a"] == [3, None, None]
    with pytest.raises(TypeError):
        json_text({"x": object()})


def test_read_json_errors(tmp_path):
    p = _csv(tmp_path, '{\n  "a": 1,\n  "b": \n}\n', "bad.json")
    with pytest.raises(InputError, match=r"bad.json:4: is not valid JSON"):
        read_json(p)
    with pytest.raises(InputError, match="must hold a JSON object"):
        read_json(_csv(tmp_path, "[1, 2]", "list.json"))
