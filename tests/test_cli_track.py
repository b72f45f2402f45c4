"""``gamodel track`` and ``gamodel evaluate`` end to end on a short simulated take; bad input
exits 2 with one line and leaves nothing behind; same seed -> byte-identical outputs."""

import json

import numpy as np
import pytest

from gamodel.cli import main


def simulate_walk(tmp_path_factory, duration: str):
    """A simulated walking take (seed 4) in a fresh folder, by ``gamodel simulate``."""
    d = tmp_path_factory.mktemp("take") / "walk"
    assert main(["simulate", "walking", "--duration", duration, "--seed", "4", "--out", str(d),
                 "--quiet"]) == 0
    return d


def track_argv(take, out, *extra) -> list:
    """``gamodel track`` on a simulated take with the two_legs model at 60 fps."""
    return ["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
            "--detections", str(take / "detections.csv"), "--fps", "60", "--out", str(out),
            *extra]


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    return simulate_walk(tmp_path_factory, "1.5")


def _track(take, out, *extra):
    return main(track_argv(take, out, "--init-state", str(take / "truth_state.csv"), "--quiet",
                           *extra))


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


def test_export_writes_trc_and_c3d_with_the_stated_up_axis(take, tmp_path):
    from gamodel import io
    from gamodel.data.recording import read_recording
    out = tmp_path / "run"
    assert _track(take, out, "--export", "trc,c3d", "--export-up", "y") == 0
    for stem in ("markers", "markers_refined"):
        csv = io.read_markers(out / f"{stem}.csv")
        for fmt in ("trc", "c3d"):
            rec = read_recording(out / f"{stem}.{fmt}", up="z")  # back to the world's Z up
            assert rec.up == "z" and tuple(rec.labels) == tuple(csv.names)
            np.testing.assert_allclose(rec.points, csv.xyz, atol=2e-6)  # written in mm
    assert "up=y" in (out / "markers.trc").read_text().splitlines()[0]
    rep = json.loads((out / "report.json").read_text())
    assert rep["settings"]["export"] == "trc,c3d" and rep["settings"]["export_up"] == "y"


@pytest.mark.parametrize("flags,key", [(("--export", "fbx"), "--export"),
                                       (("--clutter-density", "-1"), "--clutter-density"),
                                       (("--clutter-density", "nan"), "--clutter-density"),
                                       (("--soft-tissue", "-2"), "--soft-tissue"),
                                       (("--p-absent", "1"), "--p-absent"),
                                       (("--p-absent", "-0.1"), "--p-absent"),
                                       (("--soft-tissue", "inf"), "--soft-tissue"),
                                       (("--soft-tissue-tau", "0"), "--soft-tissue-tau"),
                                       (("--soft-tissue", "3", "--filter", "pf"),
                                        "--soft-tissue"),
                                       (("--marker-diameter", "-1"), "--marker-diameter"),
                                       (("--marker-diameter", "nan"), "--marker-diameter")])
def test_bad_export_and_clutter_flags_are_one_line_errors(take, tmp_path, capsys, flags, key):
    out = tmp_path / "run"
    assert _track(take, out, *flags) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and key in err[0] and not out.exists()


def test_clutter_density_reaches_the_association(take, tmp_path):
    """The flag sets the associator of every pass (0 = the paper's model) and is recorded; P_R
    uses the model's pixel noise."""
    from gamodel.cli import build_parser
    from gamodel.commands.track import _config_and_associator
    from gamodel.runtime.loader import load
    module = load("two_legs")
    for rho in (0.0, 50.0, 7.5):
        args = build_parser().parse_args(["track", "--model", "two_legs", "--calib", "c.toml",
                                          "--detections", "d.csv", "--fps", "60", "--out", "o",
                                          "--clutter-density", str(rho)])
        cfg, make = _config_and_associator(args, module)
        assert cfg.association.clutter_density == rho and make().clutter_density == rho
        assert cfg.association.p_absent == 0.05 and make().p_absent == 0.05  # the default
        assert make().pr_sigma_px == module.MEASUREMENT_NOISE_PX == 0.5
        assert cfg.occlusion.marker_radius == 0.007  # --marker-diameter 14 (mm) by default
    out = tmp_path / "run"
    assert _track(take, out, "--clutter-density", "0") == 0
    settings = json.loads((out / "report.json").read_text())["settings"]
    assert settings["clutter_density"] == 0.0 and settings["marker_diameter"] == 14.0


def test_soft_tissue_flag_adds_displacement_states(take, tmp_path):
    """--soft-tissue MM reaches the config in metres, the markers carry the displacements (the
    smoothed run's markers.csv differs from the rigid one) and the setting is recorded."""
    from gamodel import io
    rigid, soft = tmp_path / "rigid", tmp_path / "soft"
    assert _track(take, rigid, "--smooth") == 0
    assert _track(take, soft, "--smooth", "--soft-tissue", "3", "--soft-tissue-tau", "0.5") == 0
    rep = json.loads((soft / "report.json").read_text())["settings"]
    assert rep["soft_tissue"] == 3.0 and rep["soft_tissue_tau"] == 0.5
    a, b = io.read_markers(rigid / "markers.csv"), io.read_markers(soft / "markers.csv")
    d = np.linalg.norm(a.xyz - b.xyz, axis=-1)
    assert 0 < np.nanmax(d) < 0.01  # metres: displaced, by millimetres on an exact model
    truth = io.read_markers(take / "truth.csv")
    for run in (a, b):  # both within a few mm of the truth on this exact model
        assert np.sqrt(np.nanmean(np.sum((run.xyz - truth.xyz) ** 2, axis=-1))) < 0.006


def _parsed(*extra):
    from gamodel.cli import build_parser
    return build_parser().parse_args(["track", "--model", "two_legs", "--calib", "c.toml",
                                      "--detections", "d.csv", "--fps", "60", "--out", "o",
                                      *extra])


def test_config_file_then_flags_override_the_defaults(tmp_path):
    """default < --config file < flag, for a nested value and a flag in other units."""
    from gamodel.commands.track import tracker_config
    conf = tmp_path / "track.toml"
    conf.write_text("seed = 3\n[association]\nclutter_density = 20\n[occlusion]\n"
                    "marker_radius = 0.005\n[startup.init]\ngate_px = 5\n[loss]\nframes = 7\n")
    cfg = tracker_config(_parsed())
    assert cfg.association.clutter_density == 50.0 and cfg.loss.frames == 10  # the defaults
    cfg = tracker_config(_parsed("--config", str(conf)))
    assert cfg.association.clutter_density == 20.0 and cfg.occlusion.marker_radius == 0.005
    assert cfg.startup.init.gate_px == 5.0 and cfg.loss.frames == 7 and cfg.seed == 3
    cfg = tracker_config(_parsed("--config", str(conf), "--clutter-density", "7",
                                 "--marker-diameter", "12"))
    assert cfg.association.clutter_density == 7.0 and cfg.occlusion.marker_radius == 0.006
    assert cfg.loss.frames == 7  # the file's, where no flag says otherwise


@pytest.mark.parametrize("text, needle", [
    ("[association]\nclutter = 20\n", "association.clutter is not a setting"),
    ("[association]\nclutter_density = 'many'\n", "association.clutter_density must be a number"),
    ("[startup.init]\nmax_nodes = 1.5\n", "startup.init.max_nodes must be an integer"),
    ("[filter]\nkind = 'ukf'\n", "filter.kind must be one of 'ekf', 'pf'"),
    ("filter = 3\n", "filter must be a table"),
    ("[association]\np_absent = 2.0\n", "association.p_absent must be a number in [0, 1)"),
    ("[association\n", "is not valid TOML"),
])
def test_bad_config_file_is_a_one_line_error(take, tmp_path, capsys, text, needle):
    conf = tmp_path / "bad.toml"
    conf.write_text(text)
    out = tmp_path / "run"
    assert _track(take, out, "--config", str(conf)) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(conf) in err[0] and needle in err[0] and not out.exists()
