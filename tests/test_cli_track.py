"""``gamodel track`` and ``gamodel evaluate`` end to end on a short simulated take; bad input
exits 2 with one line and leaves nothing behind; same seed -> byte-identical outputs."""

import json

import numpy as np
import pytest

from gamodel.cli import main


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    d = tmp_path_factory.mktemp("take") / "walk"
    assert main(["simulate", "walking", "--duration", "1.5", "--seed", "4", "--out", str(d),
                 "--quiet"]) == 0
    return d


def _track(take, out, *extra):
    return main(["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60", "--out", str(out),
                 "--init-state", str(take / "truth_state.csv"), "--quiet", *extra])


def test_track_then_evaluate(take, tmp_path, capsys):
    out = tmp_path / "run"
    assert _track(take, out, "--smooth") == 0
    assert sorted(p.name for p in out.iterdir()) == ["associations.csv", "markers.csv",
                                                     "markers_refined.csv", "report.json",
                                                     "state.csv"]
    rep = json.loads((out / "report.json").read_text())
    assert rep["refined"]["from_detections"] > 0.9
    assert rep["frames"] == 90 and rep["settings"]["smooth"] is True
    assert rep["frames_lost"] == 0 and "l_thigh.length" in rep["params"]
    header = (out / "state.csv").read_text().splitlines()[0].split(",")
    assert header[:2] == ["frame", "a_x"] and "l_knee" not in header and "a_x_std" in header
    assert main(["evaluate", "--truth", str(take), "--est", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "marker RMSE" in printed
    m = json.loads((out / "metrics.json").read_text())
    assert m["rmse_mm"] < 5.0 and m["association_accuracy"] > 0.99 and m["coverage"] == 1.0
    assert m["refined_rmse_mm"] < 5.0 and m["refined_coverage"] == 1.0 and "refined RMSE" in printed


@pytest.mark.parametrize("filt", ["pf", "ekf"])
def test_same_seed_is_byte_identical(take, tmp_path, filt):
    runs = [tmp_path / "a", tmp_path / "b"]
    for r in runs:
        assert _track(take, r, "--filter", filt, "--particles", "100", "--seed", "9") == 0
    for name in ("markers.csv", "markers_refined.csv", "state.csv", "associations.csv"):
        assert (runs[0] / name).read_bytes() == (runs[1] / name).read_bytes()


@pytest.mark.parametrize("extra, needle", [
    (["--fps", "0"], "--fps"),
    (["--fps", "nan"], "--fps"),
    (["--filter", "pf", "--smooth"], "--smooth"),
    (["--particles", "3", "--filter", "pf"], "--particles"),
])
def test_bad_arguments_exit_2_without_output(take, tmp_path, capsys, extra, needle):
    out = tmp_path / "bad"
    assert _track(take, out, *extra) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1
    assert not out.exists()


def test_missing_file_and_existing_output(take, tmp_path, capsys):
    out = tmp_path / "x"
    code = main(["track", "--model", "two_legs", "--calib", str(take / "nope.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60", "--out", str(out)])
    assert code == 2 and "nope.toml" in capsys.readouterr().err and not out.exists()
    out.mkdir()
    (out / "keep.txt").write_text("previous run")
    assert _track(take, out) == 2
    assert "--overwrite" in capsys.readouterr().err
    assert (out / "keep.txt").read_text() == "previous run"


def test_evaluate_missing_folder(tmp_path, capsys):
    assert main(["evaluate", "--truth", str(tmp_path / "no"), "--est", str(tmp_path)]) == 2
    assert "no" in capsys.readouterr().err


def test_automatic_start_up_fits_lengths(take, tmp_path):
    pytest.importorskip("gamodel.track.init")
    out = tmp_path / "auto"
    assert main(["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60", "--out", str(out),
                 "--quiet"]) == 0
    rep = json.loads((out / "report.json").read_text())
    assert rep["initialisations"] and rep["initialisations"][0]["frame"] < 10
    assert rep["reinitialised_frames"] == []
    assert abs(rep["params"]["l_thigh.length"] - 0.45) < 0.02  # the simulated subject's length
    assert main(["evaluate", "--truth", str(take), "--est", str(out), "--quiet"]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m["rmse_mm"] < 6.0 and m["coverage"] > 0.85


def test_refined_markers_file_matches_the_markers_file(take, tmp_path):
    from gamodel import io
    out = tmp_path / "run"
    assert _track(take, out) == 0
    model, refined = io.read_markers(out / "markers.csv"), io.read_markers(out / "markers_refined.csv")
    assert refined.names == model.names and np.array_equal(refined.frames, model.frames)
    truth = io.read_markers(take / "truth.csv")
    err = lambda X: np.sqrt(np.nanmean(np.sum((X - truth.xyz) ** 2, axis=2))) * 1e3  # noqa: E731
    assert err(refined.xyz) < 1.3 * err(model.xyz)  # simulated rigid body: the model is exact
