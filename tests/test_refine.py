"""Markers triangulated from the tracker's assignments (gamodel.track.post.refine)."""

import numpy as np
import pytest

from gamodel.vision.camera import ring_rig
from gamodel.vision.projection import project
from gamodel.track.post import refine


@pytest.fixture(scope="module")
def tracked():
    from gamodel.data.sim.detections import simulate_case
    from gamodel.track.post.outputs import marker_positions
    from gamodel.track.tracker import Tracker, TrackerConfig
    case = simulate_case("walking", duration=2.0, seed=5, cameras=4, radius=4.0)
    Q = case.Q_true
    tr = Tracker(case.module, case.cams, case.fps, TrackerConfig().replace("startup.fit_lengths", False))
    res = tr.run(case.detections, init_state=(Q[0], (Q[1] - Q[0]) * case.fps))
    return case, res, marker_positions(case.module, res)


def _rmse(X, truth):
    return float(np.sqrt(np.nanmean(np.sum((X - truth) ** 2, axis=2)))) * 1e3


def test_triangulated_markers_beat_a_biased_model_on_a_tracked_walk(tracked):
    """Where the model is off (on real data: soft tissue; here every model marker shifted by
    6 mm), the assigned detections pin the markers: the triangulation does not use the model
    beyond the gap fill and the distance check."""
    case, res, X_model = tracked
    biased = X_model + np.array([0.006, 0.0, 0.0])
    R = refine.triangulated_markers(case.cams, case.detections, res.assign, biased)
    assert (R.source == refine.TRIANGULATED).mean() > 0.9
    assert np.isfinite(R.xyz).all()
    assert _rmse(R.xyz, case.markers_true) < 0.7 * _rmse(biased, case.markers_true)
    tri = R.source == refine.TRIANGULATED
    assert (R.views[tri] >= 1).all()
    # the model's spread is measured from the data, the triangulation's own noise taken out
    # (at the simulator's 0.5 px): SPREAD_FACTOR x sqrt(6^2 / 2.366) = 7.8 mm; the exact
    # model alone sits at the 1 mm floor
    s = refine.triangulated_markers(case.cams, case.detections, res.assign, biased,
                                    sigma_px=0.5).sigma_m
    assert (s > 0.0065).all() and (s < 0.0095).all(), s
    exact = refine.triangulated_markers(case.cams, case.detections, res.assign, X_model,
                                        sigma_px=0.5).sigma_m
    assert np.allclose(exact, refine.SIGMA_M_RANGE[0])


def test_fusion_uses_the_model_only_where_the_views_do_not_pin_the_point():
    """One view pins two directions; along the ray the model decides. Four views pin it all."""
    cams, dets, assign, X = _one_marker("x   ")
    model = X + np.array([0.004, 0.004, 0.004])
    one = refine.triangulated_markers(cams, dets, assign, model)
    ray = cams[0].centre - X[0, 0]
    ray /= np.linalg.norm(ray)
    off, moff = one.xyz[0, 0] - X[0, 0], model[0, 0] - X[0, 0]

    def across(v):
        return np.linalg.norm(v - ray * (v @ ray))

    assert across(off) < 0.5 * across(moff)                         # pulled onto the ray
    assert off @ ray == pytest.approx(moff @ ray, rel=0.3)          # depth from the model
    cams, dets, assign, X = _one_marker("xxxx")
    four = refine.triangulated_markers(cams, dets, assign, model)
    assert np.linalg.norm(four.xyz[0, 0] - X[0, 0]) < 0.0015        # vs 6.9 mm for the model


def _one_marker(views):
    """Detections (1 frame) of one marker at X seen by a 4-camera ring, each camera's view of
    X replaced by ``views[m]``: 'x' the marker, 'y' a point 30 mm away, '' nothing."""
    cams = ring_rig(4, 3.6, 1.5, look_at=(0, 0, 1), size=(1920, 1088))
    X, Y = np.array([[0.0, 0.0, 1.0]]), np.array([[0.0, 0.03, 1.02]])
    dets, assign = [], np.full((1, 4, 1), -1)
    for m, (cam, v) in enumerate(zip(cams, views)):
        pts = {"x": project(X, cam.packed()), "y": project(Y, cam.packed())}.get(v)
        dets.append(np.zeros((0, 2)) if pts is None else pts)
        assign[0, m, 0] = 0 if pts is not None else -1
    return cams, [dets], assign, X[None]


def test_one_wrong_view_of_four_is_dropped():
    cams, dets, assign, X = _one_marker("xxxy")
    R = refine.triangulated_markers(cams, dets, assign, X + 0.004)
    assert R.source[0, 0] == refine.TRIANGULATED and R.views[0, 0] == 3
    assert np.linalg.norm(R.xyz[0, 0] - X[0, 0]) < 0.0015   # the model is 6.9 mm off


def test_a_view_of_a_neighbour_is_dropped_against_the_model():
    """A marker seen in one camera and a neighbour 36 mm away in another: the two views do not
    agree with the model; the neighbour's is dropped, the marker's kept."""
    cams, dets, assign, X = _one_marker(["x", "", "y", ""])
    model = X + 0.003
    R = refine.triangulated_markers(cams, dets, assign, model)
    assert R.source[0, 0] == refine.TRIANGULATED and R.views[0, 0] == 1
    assert np.linalg.norm(R.xyz[0, 0] - X[0, 0]) < np.linalg.norm(model[0, 0] - X[0, 0])


def test_every_view_from_a_neighbour_falls_back_to_the_model():
    cams, dets, assign, X = _one_marker("yyyy")
    model = X + 0.002
    R = refine.triangulated_markers(cams, dets, assign, model)
    assert R.source[0, 0] == refine.MODEL
    np.testing.assert_array_equal(R.xyz, model)


def test_gap_fill_adds_an_unassigned_detection_near_the_model():
    cams, dets, assign, X = _one_marker("xxxx")
    assign[0, 1:, 0] = -1  # the tracker assigned camera 0 only
    R = refine.triangulated_markers(cams, dets, assign, X + 0.002)
    assert R.source[0, 0] == refine.TRIANGULATED and R.views[0, 0] == 4
    far = refine.triangulated_markers(cams, dets, assign, X + 0.05)   # 50 mm off: no gap fill
    assert far.source[0, 0] == refine.MODEL


def test_lost_frames_stay_empty():
    cams, dets, assign, X = _one_marker("xx  ")
    R = refine.triangulated_markers(cams, dets, np.full_like(assign, -1), np.full_like(X, np.nan))
    assert R.source[0, 0] == refine.NONE and np.isnan(R.xyz).all()
