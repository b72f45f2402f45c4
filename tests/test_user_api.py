"""The one-call Python API, ``gamodel.track(detections, calib, model=..., fps=...)``: the same
numbers as ``gamodel track`` (byte-identical run folders), inputs as paths or in memory,
DataFrames of the markers, states, associations and health, the exports and the figures."""

import json

import numpy as np
import pytest
from test_cli_track import simulate_walk

import gamodel
from gamodel import io
from gamodel.cli import main
from gamodel.data.recording import read_c3d, read_trc
from gamodel.errors import InputError
from gamodel.vision.camera import load_calibration


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    return simulate_walk(tmp_path_factory, "1.5")


@pytest.fixture(scope="module")
def one_pass(take):
    """The take tracked in one pass from in-memory inputs (a dict of columns, Camera objects)."""
    cams = load_calibration(take / "calib.toml")
    det = io.read_detections(take / "detections.csv", [c.name for c in cams])
    table = {"frame": det.frame, "camera": np.array(det.cameras)[det.camera],
             "u": det.uv[:, 0], "v": det.uv[:, 1]}
    return gamodel.track(table, cams, model="two_legs", fps=60, refit_span=0)


def test_api_writes_what_the_command_writes(take, tmp_path):
    run = gamodel.track(take / "detections.csv", take / "calib.toml", model="two_legs", fps=60)
    run.save(tmp_path / "api")
    assert main(["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60", "--out",
                 str(tmp_path / "cli"), "--quiet"]) == 0
    for name in ("markers.csv", "markers_refined.csv", "state.csv", "associations.csv"):
        assert (tmp_path / "api" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert run.report["refit"]["refit"] == "done"  # the command's defaults: two passes
    assert run.report["settings"]["calib"] == str(take / "calib.toml")


def test_in_memory_inputs_track_like_files(take, one_pass):
    run = gamodel.track(str(take / "detections.csv"), str(take / "calib.toml"),
                        model="two_legs", fps=60, refit_span=0)
    np.testing.assert_array_equal(run.xyz, one_pass.xyz)
    assert one_pass.report["settings"]["calib"] is None and "refit" not in one_pass.report
    assert one_pass.subject == one_pass.report["params"] and "l_thigh.length" in one_pass.subject


def test_dataframes(one_pass):
    pd = pytest.importorskip("pandas")
    run, T, N = one_pass, 90, 8
    m = run.markers
    assert isinstance(m, pd.DataFrame) and list(m.columns) == ["frame", "marker", "x", "y", "z"]
    assert len(m) == T * N and m["marker"].iloc[:N].tolist() == list(run.marker_names)
    np.testing.assert_array_equal(m[["x", "y", "z"]].to_numpy().reshape(T, N, 3), run.xyz)
    assert run.states.index.name == "frame" and "a_x_std" in run.states.columns
    a = run.associations
    assert set(a.columns) == {"frame", "camera", "det_index", "marker"}
    assert (a["marker"] != "").mean() > 0.5
    h = run.health
    assert len(h) == T and set(h["status"]) <= {"tracked", "reinit", "backfilled"}
    assert (h["markers_seen"] > 0).all()
    assert len(run.markers_refined) == T * N


def test_exports_and_figures(one_pass, tmp_path):
    trc = read_trc(one_pass.to_trc(tmp_path / "m.trc"))
    np.testing.assert_allclose(trc.points, one_pass.xyz, atol=1e-8)
    c3d = read_c3d(one_pass.to_c3d(tmp_path / "m.c3d", refined=True, up="y"))
    assert c3d.up == "y" and c3d.n_frames == 90
    paths = one_pass.plot(tmp_path / "figs")
    assert paths and all(p.is_file() and p.suffix == ".png" for p in paths)


@pytest.mark.parametrize("options, key", [({"filtr": "pf"}, "filtr"), ({"filter": "kalman"}, "filter"),
                                          ({"out": "x"}, "out"), ({"fps": None}, "fps")])
def test_bad_options_are_one_line_errors(take, options, key):
    kwargs = {"model": "two_legs", "fps": 60, **options}
    with pytest.raises(InputError) as err:
        gamodel.track(take / "detections.csv", take / "calib.toml", **kwargs)
    assert str(err.value).startswith(key) and "\n" not in str(err.value)


def test_poor_fit_warns_and_quiet_silences_the_bars(take, monkeypatch, capsys):
    monkeypatch.setenv("GAMODEL_PROGRESS", "1")
    with pytest.warns(UserWarning, match="may not match the data"):
        run = gamodel.track(take / "detections.csv", take / "calib.toml", model="two_arms",
                            fps=60, refit_span=0, quiet=True)
    assert run.report["health"]["warnings"] and capsys.readouterr().err == ""


def test_bad_detection_table(take):
    with pytest.raises(InputError, match="frame, camera, u, v"):
        gamodel.track({"frame": [0]}, take / "calib.toml", fps=60)


def test_the_package_stays_callable_after_its_modules_are_imported():
    import gamodel.track.tracker
    assert callable(gamodel.track) and gamodel.Run is gamodel.api.Run


def test_the_command_is_a_thin_layer_over_the_api(take, tmp_path, monkeypatch):
    """``gamodel track`` parses, asks gamodel.api.track_parsed for the Run and saves it: the
    API's Run is what the command writes."""
    from gamodel import api
    from gamodel.cli import main
    runs = []

    def spy(args, cams=None, det=None):
        runs.append(real(args, cams, det))
        return runs[-1]
    real = api.track_parsed
    monkeypatch.setattr(api, "track_parsed", spy)
    out = tmp_path / "cli"
    assert main(["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60", "--out", str(out),
                 "--refit-span", "0", "--quiet"]) == 0
    assert len(runs) == 1
    assert json.loads((out / "report.json").read_text())["frames"] == runs[0].report["frames"]
