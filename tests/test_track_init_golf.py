"""Automatic start-up on golf (two_arms): no marker on the origin, so the shoulder rods' split is
unobservable; the start-up must hold it at YAML and the tracker must then follow the swing."""

import numpy as np

from gamodel.data.sim.detections import simulate_case
from gamodel.track.startup.init import initialise
from gamodel.track.post.outputs import marker_positions
from gamodel.track.tracker import Tracker, TrackerConfig


def test_golf_start_up_holds_shoulder_rods_and_origin():
    case = simulate_case("golf", frames=10, seed=0)
    m = case.module
    res = initialise(m, case.cams, case.detections, case.fps, fit_lengths=True)
    sh = [m.PARAM_NAMES.index("l_shoulder.length"), m.PARAM_NAMES.index("r_shoulder.length")]
    # before: both rods ~9 mm long and the origin 57 mm forward of the shoulder line
    assert np.abs(res.p[sh] - m.DEFAULT_PARAMS[sh]).max() < 5e-4
    assert np.linalg.norm(res.q[:3] - case.Q_true[res.frame_offset, :3]) < 0.03
    # the hands' first angle (about the forearm axis, on which the hand marker sits) is free in
    # the data; the window fit's weak pose prior picks the neutral value (before: 11 and -23 deg)
    twist = [m.STATE_NAMES.index("l_hand_z"), m.STATE_NAMES.index("r_hand_z")]
    assert np.degrees(np.abs(res.q[twist] - case.Q_true[res.frame_offset, twist])).max() < 5.0


def test_auto_started_golf_tracks_the_swing():
    case = simulate_case("golf", duration=3.0, seed=0)
    tr = Tracker(case.module, case.cams, case.fps, TrackerConfig().replace("startup.fit_lengths", True))
    res = tr.run(case.detections)
    err = np.linalg.norm(marker_positions(case.module, res) - case.markers_true, axis=-1)
    assert np.isfinite(err).all()
    assert np.sqrt(np.mean(err ** 2)) * 1e3 < 5.0  # mm; before the fix 180 mm (lost in the swing)


def test_marker_seen_by_one_camera_gets_its_other_views():
    # seed 1, frame 600 (the grip): l_hand is seen by one camera in the richest frame, so it is
    # free along that camera's ray and its other view lay outside the 6 px gate; the 3D candidate
    # point sharing its detection supplies that view (before: l_hand 171 mm off)
    case = simulate_case("golf", frames=612, seed=1)  # the draws depend on the take length
    m = case.module
    res = initialise(m, case.cams, case.detections[600:610], case.fps, fit_lengths=True)
    X_true = case.markers_true[600 + res.frame_offset]
    err = np.linalg.norm(m.markers(res.q, res.p) - X_true, axis=1)
    assert err.max() < 0.01, err
