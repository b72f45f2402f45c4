"""gamodel.data.render: projecting a (synthetic or real) recording into cameras like the simulator."""

from __future__ import annotations

import numpy as np
import pytest

from gamodel import io
from gamodel.data import render
from gamodel.vision.camera import look_at_camera
from gamodel.errors import InputError
from gamodel.data.sim.detections import SimSettings

QUIET = SimSettings(noise_px=0.0, p_detect=1.0, false_alarms=0.0, merge_px=0.0)


def walk(T=40):
    """A toy recording: 3 markers walking along +X, a 4th static 'clutter' marker, mm-free (m)."""
    t = np.arange(T)[:, None] * 0.02
    A = np.c_[t, np.zeros_like(t), np.full_like(t, 1.0)]
    B = A + [0.0, 0.1, -0.5]
    C = A + [0.1, 0.0, -0.9]
    D = np.tile([[0.5, -0.6, 0.3]], (T, 1))
    return ("sub:HIP", "sub:KNE", "sub:ANK", "sub:BOX"), np.stack([A, B, C, D], axis=1), 100.0


def assoc_labels(case):
    return np.array([case.names[k] if k >= 0 else "" for k in case.result.label], dtype=object)


def test_detections_project_the_recording_within_noise():
    labels, P, fps = walk()
    s = SimSettings(noise_px=0.7, p_detect=1.0, false_alarms=0.0, merge_px=0.0)
    case = render.render(labels, P, fps, [("HIP", "sub:HIP"), ("KNE", "KNE"), ("ANK", "ank")],
                         ring=3, settings=s, seed=3)
    res = case.result
    true_uv = np.stack([case.cams[m].project(case.markers_true[f, k][None])[0]
                        for f, m, k in zip(res.frame, res.camera, res.label)])
    err = res.uv - true_uv
    assert len(err) == 40 * 3 * 3  # every marker in every camera and frame
    assert 0.55 < err.std() < 0.85 and np.abs(err).max() < 5 * 0.7


def test_clutter_is_unlabelled_and_gaps_stay_gaps():
    labels, P, fps = walk()
    P[10:20, 1] = np.nan  # a real gap in KNE
    case = render.render(labels, P, fps, render.parse_markers("HIP,KNE,ANK"), ring=2,
                         clutter="rest", settings=QUIET)
    assert case.clutter == ("sub:BOX",)
    res = case.result
    assert case.counts["clutter"] == 40 * 2 and case.counts["false_alarms"] == 0
    assert ((res.label == -1).sum()) == 40 * 2           # the box, in both cameras, unlabelled
    kne = (res.label == 1)
    assert not np.isin(res.frame[kne], np.arange(10, 20)).any()
    assert kne.sum() == (40 - 10) * 2 and case.counts["gaps"] == 10 * 2
    assert np.isnan(case.markers_true[10:20, 1]).all()


def test_capsule_hides_a_marker_behind_it_and_never_its_own_markers():
    T = 3
    cam = look_at_camera("c", [3.0, 0.0, 1.0], [0.0, 0.0, 1.0])
    behind = np.tile([[-0.3, 0.0, 1.0]], (T, 1))           # behind the rod as seen from the camera
    rod_a, rod_b = np.tile([[0.0, 0.0, 1.3]], (T, 1)), np.tile([[0.0, 0.0, 0.7]], (T, 1))
    P = np.stack([behind, rod_a, rod_b], axis=1)
    labels = ("X", "A", "B")
    case = render.render(labels, P, 50.0, [("X", "X"), ("A", "A"), ("B", "B")], cams=[cam],
                         capsules=render.parse_capsules("A-B:0.05"), settings=QUIET)
    assert case.counts["occluded"] == T
    assert sorted(set(case.result.label.tolist())) == [1, 2]  # the capsule ends stay visible
    open_case = render.render(labels, P, 50.0, [("X", "X")], cams=[cam], settings=QUIET)
    assert open_case.counts["occluded"] == 0 and open_case.counts["true"] == T


def test_marker_ball_hides_the_marker_behind_it_clutter_balls_too():
    """--marker-diameter: a marker (or an untracked clutter marker) 5 mm off the sight line and
    nearer to the camera hides the marker behind it; at 0 (the default) nothing is hidden."""
    T = 3
    cam = look_at_camera("c", [3.0, 0.0, 1.0], [0.0, 0.0, 1.0])
    far = np.tile([[0.0, 0.0, 1.0]], (T, 1))
    near = np.tile([[1.0, 0.005, 1.0]], (T, 1))              # 5 mm off far's sight, 1 m nearer
    side = np.tile([[0.0, 0.3, 1.0]], (T, 1))                # nowhere near any sight
    labels = ("FAR", "NEAR", "SIDE")
    for tracked in ([("FAR", "FAR"), ("NEAR", "NEAR"), ("SIDE", "SIDE")], [("FAR", "FAR")]):
        clutter = None if len(tracked) == 3 else "rest"
        P = np.stack([far, near, side], axis=1)
        got = {mm: render.render(labels, P, 50.0, tracked, cams=[cam], clutter=clutter,
                                 settings=SimSettings(noise_px=0.0, p_detect=1.0,
                                                      false_alarms=0.0, merge_px=0.0,
                                                      marker_diameter_mm=mm))
               for mm in (0.0, 14.0, 8.0)}
        assert got[0.0].counts["occluded"] == 0 and got[0.0].counts["true"] == T * len(tracked)
        assert got[14.0].counts["occluded"] == T                 # FAR, behind NEAR's 7 mm ball
        assert 0 not in got[14.0].result.label.tolist()
        assert got[8.0].counts["occluded"] == 0                  # a 4 mm ball misses its sight
    with pytest.raises(InputError, match="--marker-diameter"):
        render.render(labels, P, 50.0, [("FAR", "FAR")], cams=[cam],
                      settings=SimSettings(marker_diameter_mm=-1.0))


def test_write_render_writes_every_file_like_simulate(tmp_path):
    labels, P, fps = walk(12)
    s = SimSettings(noise_px=0.5, p_detect=0.9, false_alarms=1.0, merge_px=2.0)
    case = render.render(labels, P, fps, [("HIP", "HIP"), ("KNE", "KNE")], ring=3,
                         clutter=["BOX"], settings=s, seed=1, frames=(2, 12))
    out = tmp_path / "case"
    render.write_render(case, out)
    assert sorted(p.name for p in out.iterdir()) == ["calib.toml", "case.json", "detections.csv",
                                                     "truth.csv", "truth_assoc.csv"]
    det = io.read_detections(out / "detections.csv", cameras=["cam_1", "cam_2", "cam_3"])
    assoc = io.read_associations(out / "truth_assoc.csv", markers=["HIP", "KNE"])
    truth = io.read_markers(out / "truth.csv")
    doc = io.read_json(out / "case.json")
    assert len(det) == len(assoc.frame) == len(case.result.uv) and det.n_frames == 10
    assert truth.names == ("HIP", "KNE") and np.allclose(truth.xyz, P[2:12, :2])
    assert doc["first_frame"] == 2 and doc["clutter"] == ["sub:BOX"] and doc["frames"] == 10
    assert doc["settings"]["p_detect"] == 0.9 and doc["counts"]["true"] == case.counts["true"]
    with pytest.raises(Exception):
        render.write_render(case, out)  # exists, no overwrite
    render.write_render(case, out, overwrite=True)


def test_y_up_recording_is_turned_z_up_and_placed():
    X = np.array([[1.0, 2.0, 3.0]])
    assert np.allclose(render.to_world(X, "y"), [[1.0, -3.0, 2.0]])
    from gamodel.data.recording import Recording, convert_up
    rec = convert_up(Recording(("a",), X[None], 100.0, up="y"), "z")
    assert np.allclose(rec.points[0], render.to_world(X, "y"))
    placed = render.to_world(X, "z", render.Placement(90.0, (1.0, 0.0, 0.5)))
    assert np.allclose(placed, [[1.0 - 2.0, 1.0, 3.5]])


def test_deterministic_for_a_seed():
    labels, P, fps = walk(10)
    s = SimSettings(noise_px=0.5, p_detect=0.8, false_alarms=2.0)
    a = render.render(labels, P, fps, [("HIP", "HIP")], ring=2, clutter="rest", settings=s, seed=5)
    b = render.render(labels, P, fps, [("HIP", "HIP")], ring=2, clutter="rest", settings=s, seed=5)
    c = render.render(labels, P, fps, [("HIP", "HIP")], ring=2, clutter="rest", settings=s, seed=6)
    assert np.array_equal(a.result.uv, b.result.uv) and not np.array_equal(a.result.uv, c.result.uv)


@pytest.mark.parametrize("fn, arg", [
    (render.parse_markers, ""), (render.parse_markers, "A,=B"), (render.parse_markers, "A,A"),
    (render.parse_capsules, "AB"), (render.parse_capsules, "A-B:0"), (render.parse_capsules, "A-:0.1"),
])
def test_bad_options_raise_one_line_input_errors(fn, arg):
    with pytest.raises(InputError) as err:
        fn(arg)
    assert "\n" not in str(err.value)


def test_frames_and_labels_are_checked():
    assert render.parse_frames("10:", 50) == (10, 50) and render.parse_frames(":-5", 50) == (0, 45)
    for bad in ("x", "5:5", "60:70"):
        with pytest.raises(InputError):
            render.parse_frames(bad, 50)
    with pytest.raises(InputError, match="not a label"):
        render.resolve_label(("a:LKNE",), "RKNE")
    with pytest.raises(InputError, match="several"):
        render.resolve_label(("a:LKNE", "b:LKNE"), "LKNE")
