"""A body part that left the estimate (a leg on the wrong side of the body, a limb that
diverged in a fast phase) while the rest still tracks: the trailing evidence says so, the
tracker re-initialises from the detections and the part is back, instead of 8 cm off and
reported tracked."""

import numpy as np
import pytest

from gamodel.data.sim.detections import simulate_case
from gamodel.track.post import flags
from gamodel.track.post.outputs import TRACKED
from gamodel.track.tracker import Tracker, TrackerConfig


def _features(T, left, unseen, expected=40.0):
    F = np.zeros((T, flags.N_FEATURES))
    F[:, flags.EXPECTED], F[:, flags.LEFT3D], F[:, flags.UNSEEN] = expected, left, unseen
    return F


def test_a_part_is_lost_on_both_kinds_of_evidence_over_the_window_above_the_starts():
    W = flags.PART_WINDOW
    T = 3 * W
    both = _features(T, 0, 0)
    both[2 * W:, flags.LEFT3D], both[2 * W:, flags.UNSEEN] = flags.PART_LEFT, flags.PART_UNSEEN
    assert flags.trailing_part_lost(both, T - 1, 0)
    assert not flags.trailing_part_lost(both, T - 2, 0)  # not every frame of the window yet
    assert not flags.trailing_part_lost(both, T - 1, W + 2)  # too few frames since the start
    no_unseen = both.copy()
    no_unseen[:, flags.UNSEEN] = 0
    assert not flags.trailing_part_lost(no_unseen, T - 1, 0)
    no_left = both.copy()
    no_left[:, flags.LEFT3D] = 0
    assert not flags.trailing_part_lost(no_left, T - 1, 0)
    # a lab's baseline: 20 leftovers and one marker unseen from the start on are no part lost
    base = both + _features(T, 20, 1, 0.0)
    base[2 * W:, flags.LEFT3D] = 20 + flags.PART_LEFT - 1
    assert not flags.trailing_part_lost(base, T - 1, 0)
    base[2 * W:, flags.LEFT3D] = 20 + flags.PART_LEFT
    assert flags.trailing_part_lost(base, T - 1, 0)


@pytest.fixture(scope="module")
def walk():
    return simulate_case("walking", cameras=4, frames=240, seed=3)


def _run(case):
    """The left leg's markers hidden from every camera for frames 30-99 while it swings: the
    model's leg coasts away, and the leg's detections come back as leftovers."""
    m, Q = case.module, case.Q_true
    dets = [[d[~((lab >= 0) & (lab < 4))] if 30 <= k < 100 else d
             for d, lab in zip(case.detections[k], case.labels[k])] for k in range(case.n_frames)]
    tr = Tracker(m, case.cams, case.fps, TrackerConfig())
    res = tr.run(dets, init_state=(Q[0], (Q[1] - Q[0]) * case.fps))
    X = np.stack([m.markers(x[: m.N_STATE], tr.p) for x in res.x])
    return res, np.linalg.norm(X - case.markers_true, axis=2) * 1e3


def test_a_leg_that_coasted_away_is_found_again_from_the_detections(walk):
    res, err = _run(walk)
    assert len(res.reinit_frames) == 1 and 100 < res.reinit_frames[0] < 130
    s = res.reinit_frames[0]
    assert np.nanmax(err[s:]) < 15.0
    bad = np.nanmax(err, axis=1) > 30.0
    assert np.all(res.status[bad] != TRACKED)  # the frames off were flagged, never vouched


def test_without_the_part_evidence_the_leg_stays_away(walk, monkeypatch):
    import gamodel.track.runstate as runstate
    monkeypatch.setattr(runstate, "trailing_part_lost", lambda *a: False)
    res, err = _run(walk)
    assert not len(res.reinit_frames)
    assert np.nanmedian(err[110:150, :4]) > 100.0  # the reason for the evidence: the leg is off
