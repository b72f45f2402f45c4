"""Longer-span subject refit from the tracker's own 2D associations (gamodel.track.post.refit) and
the two-pass ``gamodel track --refit-span``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gamodel.runtime import loader as model
from gamodel.data.sim.detections import SimSettings, default_rig, simulate_detections
from gamodel.data.sim.motions import MOTIONS
from gamodel.track.tracker import TrackerConfig
from gamodel.track.post.refit import (
    RefitSettings,
    RefitSkipped,
    select_frames,
    track_two_pass,
)

FPS = 60.0


@pytest.fixture(scope="module")
def subject():
    """A 6 s walk of a subject whose thighs, shanks and feet are 3 % longer than the YAML values
    (1.3-1.4 cm; the hip rods, which no marker determines, stay at YAML), seen by the default
    3-camera ring with the simulator's default noise, misses and false alarms."""
    name, motion = MOTIONS["walking"]
    m = model.load(name)
    cams, _ = default_rig("walking", 3)
    Q = motion(m, fps=FPS, duration=6.0, seed=0)
    p_true = np.array(m.DEFAULT_PARAMS, float)
    longer = np.array([n.endswith(".length") and "_hip." not in n for n in m.PARAM_NAMES])
    p_true[longer] *= 1.03
    X = m.markers_batch(Q, p_true)
    sim = simulate_detections(m, cams, Q, SimSettings(), seed=0, X=X)
    return m, cams, Q, X, p_true, sim.detections


def rmse_mm(m, res, p, X):
    E = m.markers_batch(res.x[:, :m.N_STATE], p)
    return float(np.sqrt(np.nanmean(np.sum((E - X[:len(E)]) ** 2, axis=2))) * 1e3)


def test_refit_recovers_the_subject_and_the_second_pass_is_better(subject):
    m, cams, Q, X, p_true, dets = subject
    init = (Q[0], (Q[1] - Q[0]) * FPS)
    # first pass with the YAML lengths fixed (1.3-1.4 cm short per segment), from the true pose
    res, p, info = track_two_pass(m, cams, dets, FPS, TrackerConfig().replace("startup.fit_lengths", False),
                                  RefitSettings(span=0), init_state=init)
    assert info["refit"] == "done" and info["n_frames"] == 90
    first = info["first"]
    assert np.allclose(first.p, m.DEFAULT_PARAMS)
    assert np.abs(p - p_true).max() < 0.002          # every length within 2 mm (was 13.5 mm off)
    assert info["rms_px_after"] < 0.7 < info["rms_px_before"]
    e1, e2 = rmse_mm(m, first, first.p, X), rmse_mm(m, res, p, X)
    assert e2 < 0.5 * e1 and e2 < 4.0, (e1, e2)
    assert np.allclose(res.p, p)
    assert set(info["seconds"]) == {"first_pass", "refit", "second_pass"}


def test_two_pass_from_the_automatic_start_up_with_a_short_span(subject):
    m, cams, _, X, p_true, dets = subject
    res, p, info = track_two_pass(m, cams, dets, FPS, TrackerConfig().replace("startup.fit_lengths", True),
                                  RefitSettings(span=120))
    assert len(info["first"].x) == 120 and len(res.x) == len(dets)   # first pass stops at span
    assert info["refit"] == "done" and max(info["frames"]) < 120
    assert np.abs(p - p_true).max() < 0.005                          # within 5 mm
    assert rmse_mm(m, res, p, X) < 4.0


def test_too_few_tracked_frames_skip_the_refit_and_keep_the_first_pass(subject):
    m, cams, Q, _, _, dets = subject
    short = dets[:15]
    init = (Q[0], (Q[1] - Q[0]) * FPS)
    res, p, info = track_two_pass(m, cams, short, FPS, TrackerConfig().replace("startup.fit_lengths", False),
                                  RefitSettings(span=0), init_state=init)
    assert info["refit"] == "skipped" and "needs 20" in info["reason"]
    assert res is info["first"] and np.allclose(p, m.DEFAULT_PARAMS)
    with pytest.raises(RefitSkipped, match="refit needs 20"):
        select_frames(m, res)
    # the first pass stopped at a span shorter than the take: the second pass still covers it
    res2, p2, info2 = track_two_pass(m, cams, dets[:40], FPS, TrackerConfig().replace("startup.fit_lengths", False),
                                     RefitSettings(span=10), init_state=init)
    assert info2["refit"] == "skipped" and len(res2.x) == 40 and np.allclose(p2, m.DEFAULT_PARAMS)


def test_selected_frames_spread_over_the_span_and_skip_lost_frames(subject):
    m, cams, Q, _, _, dets = subject
    init = (Q[0], (Q[1] - Q[0]) * FPS)
    from gamodel.track.tracker import Tracker
    res = Tracker(m, cams, FPS, TrackerConfig().replace("startup.fit_lengths", False)).run(dets[:200], init_state=init)
    res.status[50:100] = 1  # LOST
    idx = select_frames(m, res, RefitSettings(span=180, n_frames=30))
    assert len(idx) == 30 and idx.max() < 180 and not ((idx >= 50) & (idx < 100)).any()
    assert np.diff(idx).max() < 70 and idx.min() < 15 and idx.max() > 165
    res.status[20:150] = 1  # a pass mostly lost: its associations are not trusted
    with pytest.raises(RefitSkipped, match="refit needs 90"):
        select_frames(m, res, RefitSettings(span=180, n_frames=30))


# ----------------------------------------------------------------------------- command line

@pytest.fixture(scope="module")
def take(tmp_path_factory):
    from test_cli_track import simulate_walk
    return simulate_walk(tmp_path_factory, "2")


def _track(take, out, *extra):
    from test_cli_track import track_argv

    from gamodel.cli import main
    return main(track_argv(take, out, *extra))


def test_cli_refit_span(take, tmp_path, capsys):
    out = tmp_path / "two"
    assert _track(take, out, "--refit-span", "100") == 0
    printed = capsys.readouterr().out
    assert "subject refit on" in printed and "tracked 120/120" in printed
    rep = json.loads((out / "report.json").read_text())
    assert rep["settings"]["refit_span"] == 100 and rep["refit"]["refit"] == "done"
    assert max(rep["refit"]["frames"]) < 100 and "l_thigh.length" in rep["refit"]["params_first_pass"]
    assert rep["frames_lost"] == 0
    # default: two passes with the automatic start-up and --lengths fit; one with --init-state
    assert _track(take, tmp_path / "auto", "--quiet") == 0
    assert json.loads((tmp_path / "auto" / "report.json").read_text())["settings"]["refit_span"] == 600
    assert _track(take, tmp_path / "given", "--quiet", "--init-state",
                  str(take / "truth_state.csv")) == 0
    rep = json.loads((tmp_path / "given" / "report.json").read_text())
    assert rep["settings"]["refit_span"] == 0 and "refit" not in rep
    assert _track(take, tmp_path / "off", "--quiet", "--refit-span", "0") == 0
    assert "refit" not in json.loads((tmp_path / "off" / "report.json").read_text())


@pytest.mark.parametrize("extra, needle", [
    (["--refit-span", "-5"], "--refit-span"),
    (["--refit-span", "50", "--lengths", "fixed"], "--lengths fit"),
])
def test_cli_refit_span_bad_arguments(take, tmp_path, capsys, extra, needle):
    out = tmp_path / "bad"
    assert _track(take, out, "--quiet", *extra) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1 and not out.exists()
