"""Every figure writes a plausible PNG from a small simulated + tracked run, and refuses bad input."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from gamodel.errors import InputError


def png_size(path):
    """(width, height) from a PNG header; fails if the file is not a PNG."""
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path.name} is not a PNG"
    return struct.unpack(">II", head[16:24])


def check_png(path, min_bytes=15_000, min_w=500, min_h=250):
    assert path.is_file()
    w, h = png_size(path)
    assert path.stat().st_size >= min_bytes, f"{path.name}: only {path.stat().st_size} bytes"
    assert w >= min_w and h >= min_h and w <= 3000 and h <= 3000, (w, h)


@pytest.fixture(scope="module")
def run_dirs(tmp_path_factory):
    """A 1.5 s walking take (truth folder) and its EKF run folder, started from the true state."""
    from gamodel import io
    from gamodel.commands.simulate import write_case
    from gamodel.data.sim.detections import simulate_case
    from gamodel.track.post import outputs
    from gamodel.track.tracker import Tracker, TrackerConfig
    root = tmp_path_factory.mktemp("plots")
    case = simulate_case("walking", duration=1.5, seed=3)
    write_case(case, root / "truth")
    tr = Tracker(case.module, case.cams, case.fps, TrackerConfig())
    det = io.read_detections(root / "truth" / "detections.csv", [c.name for c in case.cams])
    Q = case.Q_true
    res = tr.run(det, init_state=(Q[0], (Q[1] - Q[0]) * case.fps))
    report = outputs.run_report(case.module, res, {"model": "two_legs", "fps": case.fps})
    with io.output_dir(root / "run") as tmp:
        outputs.write_run(tmp, case.module, tr.pm, res, det, [c.name for c in case.cams], report)
    return root / "run", root / "truth"


@pytest.fixture(scope="module")
def data(run_dirs):
    from gamodel.evaluation.plots import load_run
    return load_run(*run_dirs)


def test_load_run_reads_everything(data):
    assert data.T == 90 and data.fps == 60.0
    assert data.est.shape == (90, 8, 3) and np.isfinite(data.est).all()
    assert data.truth.shape == data.est.shape and data.truth_q.shape == (90, 18)
    assert data.assign.shape == (90, 3, 8) and (data.assign >= 0).mean() > 0.8
    err = np.linalg.norm(data.est - data.truth, axis=-1)
    assert np.sqrt(np.mean(err**2)) < 0.02  # the tracked run is a real one


def test_stick_figure(data, tmp_path):
    from gamodel.evaluation.plots import stick_figure
    check_png(stick_figure(data, tmp_path / "s.png"))
    with pytest.raises(InputError):
        stick_figure(data, tmp_path / "s2.png", n_poses=0)


def test_stick_figure_window_and_film_strip(data, tmp_path):
    from dataclasses import replace
    from gamodel.evaluation.plots import stick_figure
    from gamodel.evaluation.plots.stick import _pose_frames, _spread_step
    frames = _pose_frames(data, 4, (0.5, 1.0))
    assert len(frames) == 4 and data.times[frames].min() >= 0.5 and data.times[frames].max() <= 1.0
    assert _spread_step(data, _pose_frames(data, 8)) == 0.0  # walking travels: no offsets
    still = data.est - data.est[:, :1, :] + np.array([0.0, 0.0, 1.0])  # pinned in place
    assert _spread_step(replace(data, est=still), _pose_frames(data, 8)) > 0
    check_png(stick_figure(data, tmp_path / "w.png", window=(0.2, 0.9)))
    with pytest.raises(InputError):
        stick_figure(data, tmp_path / "w2.png", window=(1.0, 0.5))


def test_stick_figure_from_markers_only(data, tmp_path):
    """Without state.csv the rods come from the markers."""
    from dataclasses import replace
    from gamodel.evaluation.plots import stick_figure
    check_png(stick_figure(replace(data, q=None, truth_q=None), tmp_path / "s.png"))


def test_marker_trajectories_and_gaps(data, tmp_path):
    from dataclasses import replace
    from gamodel.evaluation.plots import marker_trajectories
    est = data.est.copy()
    est[30:40] = np.nan
    check_png(marker_trajectories(replace(data, est=est, reinit=[40]), tmp_path / "m.png"), min_h=800)


def test_error_needs_truth(data, tmp_path):
    from dataclasses import replace
    from gamodel.evaluation.plots import error_over_time
    check_png(error_over_time(data, tmp_path / "e.png"))
    with pytest.raises(InputError, match="truth"):
        error_over_time(replace(data, truth=None), tmp_path / "e2.png")
    assert not (tmp_path / "e2.png").exists()


def test_coverage(data, tmp_path):
    from gamodel.evaluation.plots import coverage_timeline
    check_png(coverage_timeline(data, tmp_path / "c.png"), min_bytes=8_000)


def test_camera_frame(data, tmp_path):
    from gamodel.evaluation.plots import camera_frame
    check_png(camera_frame(data, tmp_path / "c0.png", camera=0))
    check_png(camera_frame(data, tmp_path / "c1.png", camera="cam_2", frame=10))
    for bad in (dict(camera=7), dict(camera="nope"), dict(frame=500), dict(frame=-1)):
        with pytest.raises(InputError):
            camera_frame(data, tmp_path / "bad.png", **bad)


def test_gate_ellipse_matches_innovation_covariance(data):
    """The drawn gate is the chi-square ellipse of S = H P H^T + R."""
    from gamodel.evaluation.plots.views import gate_ellipses
    from gamodel.track.association.gating import gate_threshold
    mod, cam = data.module, data.cams[0]
    q = data.q[20]
    P = np.diag(np.full(mod.N_STATE, 1e-4))
    uv, ell = gate_ellipses(mod, cam, q, P, data.params)
    y, H = mod.measure(q, [cam], None, data.params)
    S0 = H[:2] @ P @ H[:2].T + np.eye(2) * mod.MEASUREMENT_NOISE_PX**2
    axes = np.sort(np.sqrt(gate_threshold(0.9999) * np.linalg.eigvalsh(S0)) * 2)
    np.testing.assert_allclose(np.sort(ell[0, :2]), axes, rtol=1e-9)
    np.testing.assert_allclose(uv[0], y[:2])


def test_detection_probability_figure(data, tmp_path):
    from gamodel.evaluation.plots import detection_probability_figure
    from gamodel.evaluation.plots.views import predicted_pd
    check_png(detection_probability_figure(data, tmp_path / "pd.png"))
    pd = predicted_pd(data, 0, 20)
    assert pd.shape == (8,) and ((pd >= 0) & (pd <= 0.95 + 1e-12)).all()
    with pytest.raises(InputError):
        detection_probability_figure(data, tmp_path / "pd2.png", camera=3)


def test_pf_histograms(tmp_path):
    from gamodel.evaluation.plots import from_memory, pf_histograms
    from gamodel.evaluation.plots.samples import limb_states
    from gamodel.data.sim.detections import simulate_case
    from gamodel.track.tracker import Tracker, TrackerConfig
    case = simulate_case("walking", duration=0.3, seed=1)
    tr = Tracker(case.module, case.cams, case.fps, TrackerConfig().replace(
        {"filter.kind": "pf", "filter.n_particles": 100, "outputs.keep_samples": True}))
    Q = case.Q_true
    res = tr.run(case.detections, init_state=(Q[0], (Q[1] - Q[0]) * case.fps))
    data = from_memory(case.module, case.fps, res, case, pm=tr.pm)
    check_png(pf_histograms(data, tmp_path / "pf.png", limb="r_hip"))
    assert limb_states(case.module, "l_hip")[1] == list(range(4, 11))
    with pytest.raises(InputError, match="limb"):
        pf_histograms(data, tmp_path / "pf2.png", limb="tail")
    with pytest.raises(InputError, match="samples"):
        pf_histograms(from_memory(case.module, case.fps, None, case), tmp_path / "pf3.png")


def test_model_figures(tmp_path):
    from gamodel.runtime.loader import load
    from gamodel.evaluation.plots import model_figure
    for name in ("leg", "two_arms"):
        check_png(model_figure(load(name), tmp_path / f"{name}.png"))
    with pytest.raises(InputError):
        model_figure(load("leg"), tmp_path / "x.png", q=np.zeros(2))


def test_load_run_rejects_bad_folders(tmp_path, run_dirs):
    from gamodel.evaluation.plots import load_run
    with pytest.raises(InputError, match="markers.csv"):
        load_run(tmp_path)
    with pytest.raises(InputError):
        load_run(tmp_path / "missing")
    with pytest.raises(InputError):
        load_run(run_dirs[0], tmp_path / "missing")


def test_plot_command(run_dirs, tmp_path, capsys):
    from gamodel.cli import main
    run, truth = run_dirs
    out = tmp_path / "figs"
    assert main(["plot", str(run), "--truth", str(truth), "--out", str(out), "--quiet"]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(["stick_figure.png", "markers_xyz.png", "coverage.png", "error.png",
                            "detection_probability.png", "camera_cam_1.png", "camera_cam_2.png",
                            "camera_cam_3.png", "health.png", "report.html"])
    assert (out / "report.html").read_text().count("data:image/png;base64,") == 9
    assert main(["plot", str(run), "--out", str(out), "--quiet"]) == 2  # exists, no --overwrite
    assert main(["plot", str(run), "--out", str(tmp_path / "f2"), "--frame", "9999"]) == 2
    assert "--frame" in capsys.readouterr().err
    assert not (tmp_path / "f2").exists()


def test_plot_finds_inputs_through_report_settings(run_dirs, tmp_path, capsys):
    """A gamodel track folder alone: calib and detections come from report.json's paths."""
    import json
    import shutil
    from gamodel.cli import main
    run, truth = run_dirs
    alone = tmp_path / "alone"
    shutil.copytree(run, alone)
    rep = json.loads((alone / "report.json").read_text())
    rep["settings"].update(calib=str(truth / "calib.toml"), detections=str(truth / "detections.csv"))
    (alone / "report.json").write_text(json.dumps(rep))
    assert main(["plot", str(alone), "--no-report"]) == 0
    err = capsys.readouterr().err
    assert "no truth.csv" in err and "per-camera" not in err and "particle" not in err
    names = {p.name for p in (alone / "figures").iterdir()}
    assert "camera_cam_1.png" in names and "error.png" not in names and "report.html" not in names
