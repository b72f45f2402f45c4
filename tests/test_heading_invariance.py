"""Issue 15, part 1: the default ``gamodel track`` does not care which way the lab's axes point.

One simulated walk (3 cameras) is tracked label-free
with the world rotated about the vertical by 0, 37, 90, 180 and 270 degrees, and once turned
Y-up: the pixels are the same detections each time, only the calibration (and the truth) turn.
Before the root heading, any rotation but 0 lost the body (400 mm RMSE at 90 degrees).
"""

from __future__ import annotations

import numpy as np
import pytest

from gamodel.bench import generalisation as g
from gamodel.bench import generalisation_metrics as gm
from gamodel.data.sim.detections import simulate_case
from gamodel.runtime import loader
from gamodel.track.post.outputs import marker_positions
from gamodel.vision import world


def _rz(deg: float) -> np.ndarray:
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])  # Z -> Y, X kept


@pytest.fixture(scope="module")
def case():
    return simulate_case("walking", seed=7, duration=2.0, heading=20.0,
                         path="line")


def _rmse(case, R: np.ndarray) -> tuple[float, dict]:
    """RMSE mm of the default track with the world turned by R (X' = R X), and report's up."""
    module = loader.load(case.model)
    args = g.track_args(case.model, case.fps, "full")
    from gamodel.commands import track as cmd
    cams = world.to_zup(case.cams, R)  # the same rotation of the rig as a world change
    result, _, _, up = cmd.track_take(args, cmd.tracker_config(args), module, cams,
                                      g.detections_of(case), None, None)
    est = marker_positions(cmd.world_module(module, up), result)
    d = gm.distances_mm(est, case.markers_true @ R.T)
    return gm.error_figures(d, case.markers_true)["RMSE mm"], up


@pytest.fixture(scope="module")
def reference(case):
    return _rmse(case, np.eye(3))


def test_the_unrotated_take_tracks(reference):
    rmse, up = reference
    assert up["axis"] == "z" and rmse < 10.0


@pytest.mark.parametrize("deg", [37, 90, 180, 270])
def test_rotated_about_the_vertical_same_rmse(case, reference, deg):
    rmse, up = _rmse(case, _rz(deg))
    assert up["axis"] == "z"
    assert abs(rmse - reference[0]) <= 0.05 * reference[0], (rmse, reference[0])


def test_y_up_world_is_detected_and_tracks_the_same(case, reference):
    rmse, up = _rmse(case, Y_UP @ _rz(37))
    assert up["axis"] == "y" and up["how"].startswith("detected")
    assert abs(rmse - reference[0]) <= 0.05 * reference[0], (rmse, reference[0])
