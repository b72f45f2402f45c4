"""Sight-rod closest points and self-occlusion on constructed cases, against a brute-force reference."""

import numpy as np
import pytest

from gamodel.vision.geometry import occluded, occluded_batch, own_rods, segment_closest, sight_rod_closest


def _brute(p0, p1, q0, q1):
    """Min distance between segments: the convex QP's minimum is interior or on one of 4 edges;
    edges are 1D clamped projections, plus a dense grid as a belt-and-braces check."""
    d1, d2 = p1 - p0, q1 - q0
    cands = []
    for s in (0.0, 1.0):
        x = p0 + s * d1
        t = np.clip(np.dot(x - q0, d2) / max(np.dot(d2, d2), 1e-300), 0, 1)
        cands.append(np.linalg.norm(x - q0 - t * d2))
    for t in (0.0, 1.0):
        y = q0 + t * d2
        s = np.clip(np.dot(y - p0, d1) / max(np.dot(d1, d1), 1e-300), 0, 1)
        cands.append(np.linalg.norm(p0 + s * d1 - y))
    M = np.array([[d1 @ d1, -d1 @ d2], [-d1 @ d2, d2 @ d2]])
    if abs(np.linalg.det(M)) > 1e-12:
        s, t = np.linalg.solve(M, [-(d1 @ (p0 - q0)), d2 @ (p0 - q0)])
        if 0 <= s <= 1 and 0 <= t <= 1:
            cands.append(np.linalg.norm(p0 + s * d1 - q0 - t * d2))
    g = np.linspace(0, 1, 201)
    pts = p0 + g[:, None] * d1
    qts = q0 + g[:, None] * d2
    grid = np.linalg.norm(pts[:, None] - qts[None], axis=-1).min()
    return min(cands), grid


def test_closest_matches_brute_force_random():
    rng = np.random.default_rng(1)
    for _ in range(300):
        p0, p1, q0, q1 = rng.normal(size=(4, 3))
        d, s, t = segment_closest(p0, p1, q0, q1)
        ref, grid = _brute(p0, p1, q0, q1)
        assert d == pytest.approx(ref, abs=1e-10)
        assert d <= grid + 1e-12
        assert 0 <= s <= 1 and 0 <= t <= 1
        # s and t locate points that really are at distance d
        assert np.linalg.norm(p0 + s * (p1 - p0) - q0 - t * (q1 - q0)) == pytest.approx(d, abs=1e-10)


@pytest.mark.parametrize("case", ["parallel_overlap", "parallel_apart", "collinear", "point_rod",
                                  "point_sight", "both_points"])
def test_closest_degenerate(case):
    p0, p1 = np.zeros(3), np.array([1.0, 0, 0])
    q0, q1 = {
        "parallel_overlap": ([0.3, 0.2, 0], [1.5, 0.2, 0]),
        "parallel_apart": ([2.0, 0.1, 0], [3.0, 0.1, 0]),
        "collinear": ([0.5, 0, 0], [0.7, 0, 0]),
        "point_rod": ([0.4, 0.3, 0], [0.4, 0.3, 0]),
        "point_sight": ([0.3, 0.2, 0], [1.5, 0.2, 0]),
        "both_points": ([0.0, 0.5, 0], [0.0, 0.5, 0]),
    }[case]
    q0, q1 = np.array(q0, float), np.array(q1, float)
    if case in ("point_sight", "both_points"):
        p1 = p0.copy()
    d, s, t = segment_closest(p0, p1, q0, q1)
    ref, _ = _brute(p0, p1, q0, q1)
    assert np.isfinite([d, s, t]).all()
    assert d == pytest.approx(ref, abs=1e-12)
    assert np.linalg.norm(p0 + s * (p1 - p0) - q0 - t * (q1 - q0)) == pytest.approx(d, abs=1e-12)


def test_sight_rod_closest_shapes_and_known_values():
    cams = np.array([[0.0, 0, 0], [0, 0, 10]])
    pts = np.array([[10.0, 0, 0], [10, 1, 0], [5, 0, 5]])
    rod_a = np.array([[5.0, -1, 0.5], [20, 0, 0]])
    rod_b = np.array([[5.0, 1, 0.5], [21, 0, 0]])
    d, s, t = sight_rod_closest(cams, pts, rod_a, rod_b)
    assert d.shape == s.shape == t.shape == (2, 3, 2)
    assert d[0, 0, 0] == pytest.approx(0.5)             # rod crosses 0.5 m above the sight line
    assert s[0, 0, 0] == pytest.approx(0.5) and t[0, 0, 0] == pytest.approx(0.5)
    assert d[0, 0, 1] == pytest.approx(10.0) and s[0, 0, 1] == 1.0 and t[0, 0, 1] == 0.0


def _rig():
    cam = np.array([[0.0, 0.0, 0.0]])
    rod_a, rod_b = np.array([[5.0, 0.0, -1.0]]), np.array([[5.0, 0.0, 1.0]])   # vertical rod at x=5
    return cam, rod_a, rod_b, np.array([0.05])


def test_marker_exactly_behind_rod_is_hidden():
    cam, a, b, r = _rig()
    assert occluded(cam, np.array([[10.0, 0, 0]]), a, b, r).tolist() == [[True]]


def test_marker_beside_rod_is_visible():
    cam, a, b, r = _rig()
    # line of sight passes 0.1 m to the side of the rod at x = 5 (beyond its 0.05 m radius)
    assert occluded(cam, np.array([[10.0, 0.2, 0]]), a, b, r).tolist() == [[False]]
    # ... and passes just inside the radius
    assert occluded(cam, np.array([[10.0, 0.09, 0]]), a, b, r).tolist() == [[True]]
    # above the rod's end (capsule cap of radius 0.05 at z = 1): sight at z = 1.1 at x = 5
    assert occluded(cam, np.array([[10.0, 0, 2.2]]), a, b, r).tolist() == [[False]]


def test_rod_behind_marker_never_hides_it():
    cam, a, b, r = _rig()
    assert occluded(cam, np.array([[3.0, 0, 0]]), a, b, r).tolist() == [[False]]
    # rod just behind the marker, capsule containing it: still visible
    assert occluded(cam, np.array([[4.97, 0, 0]]), a, b, r).tolist() == [[False]]


def test_exclude_own_rod_and_per_camera():
    cam = np.array([[0.0, 0, 0], [10.0, 10.0, 0]])
    _, a, b, r = _rig()
    m = np.array([[10.0, 0, 0]])
    assert occluded(cam, m, a, b, r).tolist() == [[True], [False]]
    assert occluded(cam, m, a, b, r, exclude=np.array([[True]])).tolist() == [[False], [False]]


def test_rod_along_line_of_sight():
    cam, _, _, r = _rig()
    a, b = np.array([[2.0, 0, 0]]), np.array([[4.0, 0, 0]])   # collinear, in front of the marker
    assert occluded(cam, np.array([[10.0, 0, 0]]), a, b, r).tolist() == [[True]]
    a, b = np.array([[12.0, 0, 0]]), np.array([[14.0, 0, 0]])  # collinear, behind
    assert occluded(cam, np.array([[10.0, 0, 0]]), a, b, r).tolist() == [[False]]


def test_batch_equals_loop():
    rng = np.random.default_rng(3)
    cams = rng.normal(size=(3, 3)) * 5
    X, A = rng.normal(size=(4, 6, 3)), rng.normal(size=(4, 5, 3))
    B = A + rng.normal(size=(4, 5, 3)) * 0.5
    radii, excl = np.full(5, 0.3), rng.random((6, 5)) < 0.2
    batch = occluded_batch(cams, X, A, B, radii, excl)
    for k in range(4):
        assert (batch[k] == occluded(cams, X[k], A[k], B[k], radii, excl)).all()


def test_own_rods_mask():
    joints = np.array([[0, 0, 0.9], [0, 0, 0.45], [0, 0, 0.02], [0.18, 0, 0.02]], float)
    ends = np.array([[0, 1], [1, 2], [2, 3]])
    markers = joints[[1, 2, 3]]                    # knee, ankle, toe
    mask = own_rods(markers, joints, ends, np.array([0, 1, 2]))
    assert mask.tolist() == [[True, True, False], [False, True, True], [False, False, True]]


def test_rod_touching_the_marker_does_not_hide_it():
    """A neighbouring limb whose capsule contains the marker but whose axis passes less than a
    radius in front of it leaves the marker visible; the same rod further in front hides it."""
    cam, a, b, r = _rig()                                    # rod at x = 5, radius 0.05
    assert occluded(cam, np.array([[5.03, 0.0, 0.0]]), a, b, r).tolist() == [[False]]
    assert occluded(cam, np.array([[5.2, 0.0, 0.0]]), a, b, r).tolist() == [[True]]


def test_rod_nearly_along_the_sight_line_hides():
    """A rod lying almost along the line of sight, within its radius of it for a stretch in
    front of the marker, hides it; its nearest approach is near the marker."""
    cam = np.array([[0.0, 0, 0]])
    a, b = np.array([[9.5, 0.03, 0.0]]), np.array([[9.9, 0.012, 0.0]])
    assert occluded(cam, np.array([[10.0, 0, 0]]), a, b, np.array([0.05])).tolist() == [[True]]
    # the same rod offset sideways beyond its radius along the whole stretch: visible
    assert occluded(cam, np.array([[10.0, 0, 0]]), a + [0, 0.06, 0], b + [0, 0.06, 0],
                    np.array([0.05])).tolist() == [[False]]


def test_hidden_by_balls_is_the_hard_edge_of_marker_occlusion_per_frame():
    """The renderer's hard ball test and the tracker's soft factor share one geometry: a point is
    hidden by a single ball exactly where that ball's factor is below its one-radius value, and a
    batch of frames gives each frame's answer."""
    from gamodel.vision.geometry import hidden_by_balls
    from gamodel.track.occlusion import marker_occlusion

    rng = np.random.default_rng(8)
    cams = np.array([[3.0, 0.0, 1.0], [0.0, 3.0, 1.5]])
    X = rng.uniform(-0.2, 0.2, size=(4, 30, 3)) + [0.0, 0.0, 1.0]
    X[1, 5] = np.nan                                          # a gap hides nothing, is not hidden
    r = 0.02
    hid = hidden_by_balls(cams, X, r)
    assert hid.shape == (4, 2, 30) and hid.any() and not hid[1, :, 5].any()
    for t in range(4):
        np.testing.assert_array_equal(hid[t], hidden_by_balls(cams, X[t], r))
        for j in range(30):
            pair = np.stack([X[t], np.broadcast_to(X[t, j], X[t].shape)], axis=0)  # n, ball j
            single = np.array([[marker_occlusion(cams, pair[:, n], r)[m, 0] for n in range(30)]
                               for m in range(2)])
            alone = hidden_by_balls(cams, pair.transpose(1, 0, 2), r)[:, :, 0].T   # (M, N)
            ok = np.isfinite(single)
            np.testing.assert_array_equal(alone[ok], (single < 1 - np.exp(-0.5))[ok])
