"""A dark camera and a burst of false alarms are named in report.json, the warnings and the API's
per-frame health (gamodel.track.post.cameras), and the rules behind them hold on synthetic counts."""

import json
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from gamodel.cli import main
from gamodel.io import Detections
from gamodel.track.post import cameras

FPS = 100


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    """A 4-camera walk; cam_2 dark in frames 40-79, cam_3 with 200 false alarms per frame in
    frames 100-149 (uniform over its image), written as detections.csv."""
    d = tmp_path_factory.mktemp("dark") / "sim"
    assert main(["simulate", "walking", "--frames", "200", "--cameras", "4", "--seed", "3",
                 "--out", str(d), "--quiet"]) == 0
    det = pd.read_csv(d / "detections.csv")
    det = det[~((det.camera == "cam_2") & det.frame.between(40, 79))]
    rng = np.random.default_rng(0)
    fr = np.repeat(np.arange(100, 150), 200)
    burst = pd.DataFrame({"frame": fr, "camera": "cam_3", "u": rng.uniform(0, 1280, fr.size),
                          "v": rng.uniform(0, 1024, fr.size)})
    pd.concat([det, burst]).sort_values(["frame", "camera"], kind="stable").to_csv(
        d / "detections.csv", index=False)
    return d


def test_track_names_the_dark_camera_and_the_burst(take, tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", str(FPS),
                 "--out", str(out)]) == 0
    health = json.loads((out / "report.json").read_text())["health"]
    got = {(e["camera"], e["kind"]): e["frames"] for e in health["cameras"]}
    assert got == {("cam_2", "dark"): [40, 79], ("cam_3", "false alarms"): [100, 149]}
    assert health["frames"]["uncertain"] == 0  # three cameras carried the track: vouched for
    burst = next(e for e in health["cameras"] if e["kind"] == "false alarms")
    assert burst["false_alarms_per_frame"] >= 200 and burst["usual_per_frame"] < 10
    err = capsys.readouterr().err
    assert "camera cam_2 saw nothing in frames 40-79 (0.4 s)" in err
    assert "camera cam_3: a burst of false alarms in frames 100-149 (0.5 s)" in err


def test_api_health_has_the_cameras_column(take):
    import gamodel
    run = gamodel.track(str(take / "detections.csv"), str(take / "calib.toml"), fps=FPS,
                        quiet=True, refit_span=0)
    col = run.health["cameras"]
    assert (col.loc[40:79] == "cam_2 dark").all() and (col.loc[100:149] == "cam_3 false alarms").all()
    assert (col.loc[0:39] == "").all() and (col.loc[150:] == "").all()


def _case(n, assigned):
    """A run of len(n) frames whose detections per (frame, camera) are n (T, C) and whose
    assignments count ``assigned`` (T, C) (each as that many markers assigned)."""
    T, C = n.shape
    rows = [(t + 10, c) for t in range(T) for c in range(C) for _ in range(n[t, c])]
    frame, cam = (np.array(x, dtype=np.int64) for x in zip(*rows)) if rows else ([], [])
    det = Detections.from_arrays(frame, cam, np.zeros((len(rows), 2)), [f"c{c}" for c in range(C)],
                                 T + 10)
    N = int(assigned.max()) if assigned.size else 0
    assign = -np.ones((T, C, max(N, 1)), dtype=np.int64)
    for t in range(T):
        for c in range(C):
            assign[t, c, :assigned[t, c]] = 0
    return SimpleNamespace(frames=np.arange(T) + 10, assign=assign), det


def test_rules_steady_clutter_short_gaps_and_a_blind_camera():
    T = 100
    n = np.full((T, 3), 6)
    assigned = np.full((T, 3), 5)
    n[:, 1] = 40                  # steady clutter: 35 false alarms every frame, not a burst
    n[20:22, 0] = 0               # 2 frames dark: shorter than the shortest event (0.1 s)
    n[50:60, 0] = 0               # dark 50-59 with one frame back on at 55: bridged
    n[55, 0] = 6
    n[:, 2] = 0                   # never sees anything
    assigned[:, 2] = 0
    assigned[n == 0] = 0
    result, det = _case(n, assigned)
    ev = cameras.events(result, det, fps=FPS)
    assert [(e["camera"], e["kind"], e["frames"]) for e in ev] == [
        ("c2", "dark", [10, 109]), ("c0", "dark", [60, 69])]
    assert cameras.per_frame(ev, result.frames)[55] == "c2 dark; c0 dark"


def test_rules_a_burst_is_relative_to_the_cameras_own_level():
    T = 80
    n = np.full((T, 1), 8)
    assigned = np.full((T, 1), 5)
    n[30:42, 0] = 8 + 12          # +12 over a level of 3: above the minimum excess of 10
    n[60:70, 0] = 8 + 9           # +9: below it, not reported
    result, det = _case(n, assigned)
    (e,) = cameras.events(result, det, fps=FPS)
    assert e["kind"] == "false alarms" and e["frames"] == [40, 51]  # frames 30-41 of a run from frame 10
    assert e["false_alarms_per_frame"] == 15 and e["usual_per_frame"] == 3
