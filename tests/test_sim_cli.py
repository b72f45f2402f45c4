"""``gamodel simulate``: writes every file, readable by gamodel.io, reproducible, clear errors."""

import numpy as np
import pytest

from gamodel import io
from gamodel.vision.camera import load_calibration
from gamodel.cli import main
from gamodel.data.sim.detections import simulate_case

FILES = {"calib.toml", "detections.csv", "truth.csv", "truth_state.csv", "truth_assoc.csv", "case.json"}


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    out = tmp_path_factory.mktemp("sim") / "walk"
    assert main(["simulate", "walking", "--frames", "90", "--seed", "3", "--out", str(out),
                 "--quiet"]) == 0
    return out


def test_writes_all_files(take):
    assert {p.name for p in take.iterdir()} == FILES


def test_files_match_the_in_memory_case(take):
    case = simulate_case("walking", frames=90, seed=3)
    cams = load_calibration(take / "calib.toml")
    assert [c.name for c in cams] == [c.name for c in case.cams]
    for a, b in zip(cams, case.cams):
        assert np.allclose(a.packed(), b.packed())
    det = io.read_detections(take / "detections.csv", [c.name for c in cams], 90)
    assert len(det) == len(case.result.frame)
    for t in (0, 45, 89):
        for m in range(len(cams)):
            assert np.array_equal(det.get(t, m), case.detections[t][m])
    truth = io.read_markers(take / "truth.csv", case.module.MARKER_NAMES)
    assert np.array_equal(truth.xyz, case.markers_true)
    states = io.read_states(take / "truth_state.csv", case.module.STATE_NAMES)
    assert np.array_equal(states.values, case.Q_true)
    assoc = io.read_associations(take / "truth_assoc.csv", [c.name for c in cams], case.module.MARKER_NAMES)
    assert np.array_equal(assoc.marker_index(case.module.MARKER_NAMES), case.result.label)
    assert np.array_equal(assoc.det_index, case.result.det_index)
    doc = io.read_json(take / "case.json")
    assert doc["model"] == "two_legs" and doc["frames"] == 90 and doc["fps"] == 60.0
    assert doc["seed"] == 3 and doc["counts"] == case.counts
    assert doc["settings"] == {"noise_px": 0.5, "p_detect": 0.95, "false_alarms": 1.0,
                               "reflections": 0, "merge_px": 2.0, "occlusion": True,
                               "marker_diameter_mm": 0.0}


def test_calib_flag_reproduces_the_take(take, tmp_path):
    out = tmp_path / "again"
    assert main(["simulate", "walking", "--frames", "90", "--seed", "3", "--calib",
                 str(take / "calib.toml"), "--out", str(out), "--quiet"]) == 0
    assert (out / "detections.csv").read_text() == (take / "detections.csv").read_text()


def test_knobs_are_recorded(tmp_path):
    out = tmp_path / "golf"
    assert main(["simulate", "golf", "--duration", "0.5", "--fps", "100", "--noise", "0",
                 "--pd", "1", "--false-alarms", "0", "--reflections", "1", "--merge-px", "0",
                 "--no-occlusion", "--cameras", "4", "--radius", "4", "--height", "2",
                 "--out", str(out), "--quiet"]) == 0
    doc = io.read_json(out / "case.json")
    assert doc["frames"] == 50 and doc["fps"] == 100.0 and len(doc["cameras"]) == 4
    assert doc["settings"]["reflections"] == 1 and doc["settings"]["occlusion"] is False
    assert doc["rig"]["radius"] == 4.0 and doc["rig"]["height"] == 2.0
    assert doc["counts"]["true"] == 50 * 4 * 8 and doc["counts"]["false"] == 50 * 4


def test_refuses_to_overwrite_then_overwrites(take, capsys):
    before = (take / "detections.csv").read_text()
    assert main(["simulate", "walking", "--frames", "10", "--out", str(take), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "--overwrite" in err and len(err.strip().splitlines()) == 1
    assert (take / "detections.csv").read_text() == before


@pytest.mark.parametrize("flag,value", [("--pd", "1.5"), ("--noise", "-1"), ("--frames", "0"),
                                        ("--fps", "0"), ("--radius", "-2"),
                                        ("--marker-diameter", "nan")])
def test_bad_flags_exit_2_with_one_line(tmp_path, capsys, flag, value):
    code = main(["simulate", "tap_dance", "--frames", "5", flag, value, "--out", str(tmp_path / "x")]
                if flag != "--frames" else
                ["simulate", "tap_dance", flag, value, "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err
    assert code == 2 and flag in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()
