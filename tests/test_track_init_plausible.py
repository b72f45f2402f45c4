"""Start-up ties: two labellings fit the 3D points within noise, the plausible pose must win."""

import numpy as np

from gamodel.fitting import fit
from gamodel.data.sim.detections import simulate_case
from gamodel.track.startup import init, labelling


def test_reinit_after_blank_burst_keeps_the_foot_the_right_way_round():
    # the stress case (walking seed 1, P_D0 0.7, 10 false alarms per camera per frame) re-starts
    # at frame 945 after 50 frames without detections: the window's first 5 frames are blank and
    # the reference frame (950) misses r_ankle, so a ghost point taken as r_toe fits as well as
    # the true r_toe (1.2 vs 4.0 mm). Before: r_ankle / r_toe 255 mm off, the foot read backwards
    # and the knee bent to match; the tracker followed that for the rest of the take.
    case = simulate_case("walking", duration=30.0, fps=60.0, seed=1, p_detect=0.7,
                         false_alarms=10.0)  # the draws depend on the take length
    m = case.module
    window = [list(f) for f in case.detections[945:955]]
    window[:5] = [[np.zeros((0, 2)) for _ in window[0]] for _ in range(5)]
    res = init.initialise(m, case.cams, window, case.fps, fit_lengths=False)
    t = 945 + res.frame_offset
    err = np.linalg.norm(m.markers(res.q, res.p) - case.markers_true[t], axis=1)
    assert err.max() < 0.025, err
    got, truth = np.concatenate(res.labels), np.concatenate(case.labels[t])
    assert np.mean(got[truth >= 0] == truth[truth >= 0]) >= 0.95


def test_implausibility_is_zero_at_neutral_and_grows_toward_the_limits():
    case = simulate_case("walking", cameras=3, frames=2, seed=0)
    m = case.module
    q0 = fit.neutral_pose(m)
    X = m.markers(q0)
    a = np.arange(m.N_MARKER)
    assert labelling.implausibility(m, X, a, q0, m.DEFAULT_PARAMS) < 1e-6
    knee = m.STATE_NAMES.index("r_shank_angle")
    lo, hi = m.LIMITS[knee]
    costs = []
    for frac in (0.25, 0.5):
        q = q0.copy()
        q[knee] = lo + frac * (hi - lo)
        costs.append(labelling.implausibility(m, m.markers(q), a, q, m.DEFAULT_PARAMS))
    assert 0 < costs[0] < costs[1]
    a[m.MARKER_NAMES.index("r_toe")] = -1  # unseen: r_foot's angle is free, refitted to 0
    q = q0.copy()
    q[m.STATE_NAMES.index("r_foot_angle")] = 0.5
    assert labelling.implausibility(m, m.markers(q), a, q, m.DEFAULT_PARAMS) < 1e-3
