"""Scenes (gamodel.data.sim.scene and simulate_case's scene options): default takes unchanged,
seeds reproduce, a moved world gives the same pixels, paths turn smoothly with the feet on the
floor, random rigs see the subject, outliers, and the CLI flags."""

import json

import numpy as np
import pytest

from gamodel import io
from gamodel.cli import main
from gamodel.data.sim.detections import (
    SimSettings,
    default_rig,
    settings_dict,
    simulate_case,
    simulate_detections,
)
from gamodel.data.sim.motions import MOTIONS
from gamodel.data.sim.scene import (
    CAMERA_MODELS,
    RIG_HEIGHT,
    RIG_RADIUS,
    Y_UP,
    PathSpec,
    lay_on_path,
    move_world,
    random_detector,
    random_rig,
    rz,
)
from gamodel.runtime.loader import load
from gamodel.vision.projection import project

RANDOM = dict(subject="random", heading="random", rig="random", detector="random", up="random")


@pytest.mark.parametrize("motion", sorted(MOTIONS))
def test_default_arguments_reproduce_the_old_take(motion):
    """The old path, step by step: the motion on the generated module, its markers, the ring,
    the detector with the knobs."""
    model, fn = MOTIONS[motion]
    module = load(model)
    Q = fn(module, fps=60.0, duration=1.0, seed=5)
    cams, _ = default_rig(motion, 4)
    old = simulate_detections(module, cams, Q, SimSettings(noise_px=0.7), 5, X=module.markers_batch(Q))
    case = simulate_case(motion, cameras=4, frames=60, seed=5, noise_px=0.7)
    assert np.array_equal(case.Q_true, Q) and case.heading is None
    assert np.array_equal(case.markers_true, module.markers_batch(Q))
    for field in ("frame", "camera", "det_index", "uv", "label", "members"):
        assert np.array_equal(getattr(case.result, field), getattr(old, field))
    assert case.counts == old.counts and case.cams == cams
    assert set(settings_dict(case.settings)) == {"noise_px", "p_detect", "false_alarms", "reflections",
                                                 "merge_px", "occlusion", "marker_diameter_mm"}


def test_seeds_reproduce_exactly():
    a, b = (simulate_case("walking", frames=60, seed=9, **RANDOM) for _ in range(2))
    assert np.array_equal(a.result.uv, b.result.uv) and np.array_equal(a.markers_true, b.markers_true)
    assert a.draw == b.draw and a.cams == b.cams
    c = simulate_case("walking", frames=60, seed=10, **RANDOM)
    assert c.draw["subject"] != a.draw["subject"] and c.draw["rig"] != a.draw["rig"]


def test_options_draw_from_their_own_streams():
    """Turning the rig random leaves the subject, path and detector drawn as before."""
    a = simulate_case("walking", frames=30, seed=3, subject="random", heading="random")
    b = simulate_case("walking", frames=30, seed=3, subject="random", heading="random", rig="random")
    assert a.draw["subject"] == b.draw["subject"] and a.draw["path"] == b.draw["path"]
    assert np.array_equal(a.markers_true, b.markers_true)


@pytest.mark.parametrize("turn", [np.radians(37.0), None])
def test_a_moved_world_gives_the_same_pixels(turn):
    """Markers and cameras rotated together about the vertical by 37 deg (and shifted), or
    changed from Z up to Y up: every pixel stays where it was."""
    case = simulate_case("tap_dance", frames=20, seed=1, rig="random")
    R, t = (rz([turn])[0], np.array([0.4, -1.2, 0.0])) if turn is not None else (Y_UP, np.zeros(3))
    cams, X = move_world(case.cams, case.markers_true, R, t)
    for a, b in zip(case.cams, cams):
        before, after = project(case.markers_true, a.packed()), project(X, b.packed())
        assert np.abs(before - after).max() < 1e-6


def test_a_y_up_take_has_the_z_up_takes_images():
    z = simulate_case("walking", frames=45, seed=2, subject="random", heading=30.0, path="circle")
    y = simulate_case("walking", frames=45, seed=2, subject="random", heading=30.0, path="circle", up="y")
    assert np.allclose(y.markers_true, z.markers_true @ Y_UP.T, atol=1e-12)
    assert np.array_equal(y.result.label, z.result.label)
    assert np.abs(y.result.uv - z.result.uv).max() < 1e-6
    assert np.allclose([c.centre for c in y.cams], np.array([c.centre for c in z.cams]) @ Y_UP.T)
    assert y.draw["up"] == "y" and np.allclose(y.draw["world"]["R_up"], Y_UP)


@pytest.mark.parametrize("kind", ["circle", "figure8"])
def test_closed_paths_are_walked_at_unit_speed_and_turn_continuously(kind):
    path = PathSpec(kind, 1.2, 0.7)
    s = np.linspace(-0.2, 30.0, 30001)
    xy, psi = lay_on_path(path, s)
    speed = np.linalg.norm(np.diff(xy, axis=0), axis=1) / np.diff(s)
    assert np.allclose(speed, 1.0, atol=1e-3)
    assert np.abs(np.diff(psi) / np.diff(s)).max() < 1.0 / 1.2 + 1e-3   # tightest turn: 1.2 m
    tangent = np.diff(xy, axis=0) / np.diff(s)[:, None]
    mid = 0.5 * (psi[1:] + psi[:-1])
    assert np.allclose(tangent, np.c_[np.cos(mid), np.sin(mid)], atol=1e-3)
    assert abs(psi[np.searchsorted(s, 0.0)] - 0.7) < 1e-3              # the start heading


@pytest.mark.parametrize("path", ["circle", "figure8"])
def test_walking_along_a_path_turns_smoothly_with_the_feet_on_the_floor(path):
    case = simulate_case("walking", duration=3.0, seed=4, subject="random", heading=200.0, path=path)
    turn = np.diff(case.heading)
    assert np.abs(turn).max() < 0.03 and np.abs(case.heading[-1] - case.heading[0]) > 0.5
    assert abs(case.heading[0] - np.radians(200.0)) < 0.05
    names = list(case.module.MARKER_NAMES)
    z = case.markers_true[..., 2]
    contact = np.stack([z[:, names.index(f"{s}_ankle")] - 0.10 for s in "lr"]
                       + [z[:, names.index(f"{s}_toe")] - 0.02 for s in "lr"], axis=1)
    assert contact.min() > -0.003 and contact.min(axis=1).max() < 0.03
    step = np.linalg.norm(np.diff(case.markers_true[:, 0, :2], axis=0), axis=1) * case.fps
    assert step.max() < 3.0                                            # no jumps in the world


@pytest.mark.parametrize("seed", range(4))
def test_every_camera_of_a_random_rig_sees_the_subject(seed):
    case = simulate_case("walking", duration=2.0, seed=seed, heading="random", rig="random")
    assert 3 <= len(case.cams) <= 12
    sizes = {m[1] for m in CAMERA_MODELS}
    for cam in case.cams:
        assert cam.size in sizes
        seen = cam.visible(case.markers_true.reshape(-1, 3))
        assert seen.all()
    heights = [c.centre[2] for c in case.cams]
    assert min(heights) >= RIG_HEIGHT[0] and max(heights) <= RIG_HEIGHT[1]
    assert RIG_RADIUS[0] <= case.draw["rig"]["radius_drawn"] <= RIG_RADIUS[1]
    tilts = np.array([c["tilt_down_deg"] for c in case.draw["rig"]["camera"]])
    assert len(tilts) == len(case.cams) and (tilts > 5.0).any()     # some look down on it


def test_random_rig_aims_at_a_distant_volume():
    volume = np.random.default_rng(0).uniform([8.0, -3.0, 0.0], [10.0, -1.0, 1.8], (300, 3))
    cams, info = random_rig(np.random.default_rng(1), volume)
    assert all(c.visible(volume).all() for c in cams)
    assert np.allclose(info["volume_centre"][:2], [9.0, -2.0], atol=0.1)


def test_random_detector_profiles_are_in_their_ranges():
    for seed in range(20):
        d = random_detector(np.random.default_rng(seed))
        assert 0.3 <= d["noise_px"] <= 1.5 and d["outlier_rate"] == 0.02 and d["outlier_px"] == (3.0, 10.0)
        assert 10 <= d["marker_diameter_mm"] <= 20 and 0 <= d["reflections"] <= 3
        assert 0 <= d["false_alarms"] <= 2
        SimSettings(**d).check()


def test_outliers_move_detections_by_their_size():
    module = load("two_legs")
    Q = MOTIONS["walking"][1](module, duration=0.5, seed=0)
    cams, _ = default_rig("walking", 3)
    s = SimSettings(noise_px=0.0, p_detect=1.0, false_alarms=0.0, merge_px=0.0, occlusion=False,
                    outlier_rate=1.0, outlier_px=(3.0, 10.0))
    res = simulate_detections(module, cams, Q, s, seed=1)
    X = module.markers_batch(Q)
    true = np.stack([project(X, c.packed()) for c in cams], axis=1)       # (T, M, N, 2)
    gap = np.linalg.norm(res.uv - true[res.frame, res.camera, res.label], axis=1)
    assert gap.min() >= 3.0 - 1e-9 and gap.max() <= 10.0 + 1e-9 and res.counts["outliers"] == len(gap)
    assert settings_dict(s)["outlier_rate"] == 1.0


def test_cli_flags_round_trip_into_case_json(tmp_path):
    out = tmp_path / "take"
    argv = ["simulate", "walking", "--frames", "40", "--seed", "6", "--subject", "random",
            "--heading", "random", "--rig", "random", "--up", "y", "--detector", "random",
            "--out", str(out), "--quiet"]
    assert main(argv) == 0
    case = simulate_case("walking", frames=40, seed=6, subject="random", heading="random",
                         rig="random", up="y", detector="random")
    doc = io.read_json(out / "case.json")
    assert doc["draw"] == json.loads(io.json_text(case.draw))
    assert doc["draw"]["path"]["kind"] in ("circle", "figure8") and doc["draw"]["up"] == "y"
    assert doc["settings"]["noise_px"] == case.draw["detector"]["noise_px"]
    assert len(doc["cameras"]) == len(case.cams) == doc["draw"]["rig"]["cameras"]
    states = io.read_states(out / "truth_state.csv", (*case.module.STATE_NAMES, "heading"))
    assert np.array_equal(states.values[:, -1], case.heading)
    assert np.array_equal(io.read_markers(out / "truth.csv").xyz, case.markers_true)


def test_cli_outlier_flags_reach_the_settings(tmp_path):
    out = tmp_path / "take"
    assert main(["simulate", "golf", "--frames", "10", "--outliers", "0.1", "--outlier-px", "4,6",
                 "--heading", "45", "--out", str(out), "--quiet"]) == 0
    doc = io.read_json(out / "case.json")
    assert doc["settings"]["outlier_rate"] == 0.1 and doc["settings"]["outlier_px"] == [4.0, 6.0]
    assert doc["draw"]["world"]["start_heading_deg"] == 45.0


@pytest.mark.parametrize("extra,flag", [
    (["--heading", "north"], "--heading"), (["--outlier-px", "3"], "--outlier-px"),
    (["--outlier-px", "5,2"], "--outlier-px"), (["--outliers", "1.5"], "--outliers"),
    (["--path", "circle"], "--path"), (["--model", "no/such.yaml"], "no/such.yaml"),
    (["--states", "no/such.csv"], "no/such.csv"), (["--subject", "tall"], "--subject"),
    (["--up", "x"], "--up")])
def test_bad_flag_values_exit_2_with_one_line(tmp_path, capsys, extra, flag):
    argv = ["simulate", "golf", "--frames", "5", *extra, "--out", str(tmp_path / "x")]
    try:
        code = main(argv)
    except SystemExit as exit_:                      # argparse's own choices check
        code = exit_.code
    err = capsys.readouterr().err.strip()
    assert code == 2 and flag in err and len(err.splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_random_rig_refuses_a_calibration(tmp_path, capsys):
    calib = tmp_path / "calib.toml"
    from gamodel.vision.camera import save_calibration
    save_calibration(calib, default_rig("golf", 3)[0])
    code = main(["simulate", "golf", "--frames", "5", "--calib", str(calib), "--rig", "random",
                 "--out", str(tmp_path / "x")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and "--rig" in err and len(err.splitlines()) == 1
