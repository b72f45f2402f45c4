"""P_D on constructed self-occlusions (the paper's eq. 9 as documented in occlusion.py)."""

import numpy as np

from gamodel.vision.geometry import occluded
from gamodel.track.occlusion import detection_probability

CAM = np.array([[0.0, 0.0, 0.0]])
MARKER = np.array([[5.0, 0.0, 0.0]])
R = 0.05


def _pd(a, b, radii=(R,), exclude=None, pd0=0.95, cams=CAM, markers=MARKER):
    return detection_probability(cams, markers, np.atleast_2d(a), np.atleast_2d(b),
                                 np.array(radii), exclude, pd0)


def test_rod_across_the_line_of_sight_hides_the_marker():
    assert _pd([2, -1, 0], [2, 1, 0])[0, 0] < 1e-12


def test_offset_rod_follows_the_gaussian_fall_off():
    for dz in (0.02, 0.05, 0.1, 0.2):
        got = _pd([2, -1, dz], [2, 1, dz])[0, 0]
        assert np.isclose(got, 0.95 * (1 - np.exp(-dz ** 2 / (2 * R ** 2))))


def test_rod_behind_marker_excluded_rod_or_short_rod_do_not_hide():
    assert np.isclose(_pd([7, -1, 0], [7, 1, 0])[0, 0], 0.95)              # behind the marker
    assert np.isclose(_pd([2, -1, 0], [2, 1, 0], exclude=np.array([[True]]))[0, 0], 0.95)
    assert np.isclose(_pd([2, 0.4, 0], [2, 1, 0])[0, 0], 0.95)             # ends 0.4 m short
    assert np.isclose(_pd([2, -1, 0], [2, 1, 0], pd0=0.8, radii=(1e-4,))[0, 0] / 0.8, 0.0)


def test_rods_multiply_and_cameras_differ():
    cams = np.array([[0.0, 0.0, 0.0], [5.0, -5.0, 0.0]])
    a = np.array([[2, -1, 0.05], [3, -1, -0.05]])
    b = np.array([[2, 1, 0.05], [3, 1, -0.05]])
    pd = detection_probability(cams, MARKER, a, b, np.array([R, R]), None, 0.9)
    f = 1 - np.exp(-0.5)
    assert np.isclose(pd[0, 0], 0.9 * f * f)
    # camera 2 looks along +Y at the marker: its sight segment x = 5 is far from both rods
    assert pd[1, 0] > 0.9 * 0.999


def _random_scene(rng, n_markers: int, n_rods: int):
    """Three cameras around markers and rods near (0, 0, 1) m: (cams, markers, a, b, radii, exclude)."""
    cams = rng.uniform(-4, 4, size=(3, 3)) + [0, 0, 2]
    markers = rng.uniform(-0.5, 0.5, size=(n_markers, 3)) + [0, 0, 1]
    a = rng.uniform(-0.6, 0.6, size=(n_rods, 3)) + [0, 0, 1]
    b = a + rng.normal(0, 0.3, size=(n_rods, 3))
    radii = rng.uniform(0.03, 0.08, size=n_rods)
    return cams, markers, a, b, radii, rng.random((n_markers, n_rods)) < 0.2


def test_consistent_with_hard_occlusion_on_random_scenes():
    cams, markers, a, b, radii, exclude = _random_scene(np.random.default_rng(0), 30, 6)
    pd = detection_probability(cams, markers, a, b, radii, exclude, 0.95)
    hard = occluded(cams, markers, a, b, radii, exclude)
    assert hard.any() and (~hard).any()
    assert np.all(pd[hard] < 0.95 * (1 - np.exp(-0.5)) + 1e-12)   # inside a capsule: below the edge value
    assert np.all(pd <= 0.95 + 1e-12) and np.all(pd >= 0)
    # independent distance by dense sampling of both segments, for one hidden pair
    m, n = np.argwhere(hard)[0]
    u = np.linspace(0, 1, 801)
    sight = cams[m] + u[:, None] * (markers[n] - cams[m])
    factors = []
    for s_ in range(6):
        rod = a[s_] + u[:, None] * (b[s_] - a[s_])
        dist = np.linalg.norm(sight[:, None] - rod[None], axis=-1)
        i = np.unravel_index(dist.argmin(), dist.shape)[0]
        if not exclude[n, s_] and u[i] < 1:
            factors.append(1 - np.exp(-dist.min() ** 2 / (2 * radii[s_] ** 2)))
    assert np.isclose(pd[m, n], 0.95 * np.prod(factors), atol=2e-3)


def _general(cams, markers, a, b, radii, exclude, pd0):
    """P_D from gamodel.vision.geometry.sight_rod_closest (the branch-free general geometry)."""
    from gamodel.vision.geometry import sight_rod_closest

    d, s, _ = sight_rod_closest(cams, markers, a, b)
    factor = -np.expm1(-(d * d) / (2.0 * radii ** 2))
    counts = (s < 1.0 - 1e-9) & ~exclude[None]
    return pd0 * np.where(counts, factor, 1.0).prod(axis=-1)


def test_fast_closest_points_equal_the_general_geometry():
    rng = np.random.default_rng(5)
    for _ in range(20):
        cams, markers, a, b, radii, exclude = _random_scene(rng, 8, 8)
        got = detection_probability(cams, markers, a, b, radii, exclude, 0.9)
        np.testing.assert_allclose(got, _general(cams, markers, a, b, radii, exclude, 0.9),
                                   rtol=0, atol=1e-12)


def test_degenerate_rods_and_parallel_sights_use_the_general_geometry():
    cams = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 3.0]])
    markers = np.array([[5.0, 0.0, 0.0], [5.0, 0.1, 1.0]])
    a = np.array([[2.0, 0.0, 0.03], [2.0, -1.0, 0.0], [1.0, 0.02, 0.0]])
    b = np.array([[2.0, 0.0, 0.03], [2.0, 1.0, 0.0], [3.0, 0.02, 0.0]])  # point rod, parallel rod
    radii, exclude = np.array([0.05, 0.05, 0.05]), np.zeros((2, 3), bool)
    got = detection_probability(cams, markers, a, b, radii, exclude, 0.95)
    np.testing.assert_allclose(got, _general(cams, markers, a, b, radii, exclude, 0.95), atol=1e-12)
    assert got[0, 0] < 0.95 * 0.5


# ---------------------------------------------------------------- marker balls (marker_occlusion)

def test_ball_on_the_sight_hides_beside_or_behind_does_not():
    from gamodel.track.occlusion import marker_occlusion

    r = 0.007
    far = [5.0, 0.0, 0.0]
    for ball, want in (([4.0, 0.0, 0.0], 0.0),                                # on the sight
                       ([4.0, 0.0, r], 1 - np.exp(-0.5)),                    # one radius off
                       ([4.0, 0.0, 3 * r], 1 - np.exp(-4.5)),
                       ([6.0, 0.0, 0.0], 1.0),                               # behind the marker
                       ([5.0, 0.0, 0.03], 1.0),                              # beside, same depth
                       ([5.0 - 0.5 * r, 0.0, 0.002], 1.0)):                  # nearer by < r
        f = marker_occlusion(CAM, np.array([far, ball]), r)
        assert np.isclose(f[0, 0], want, atol=1e-9), (ball, f)
        assert f[0, 1] == 1.0 or ball[0] > far[0]   # the far marker never hides the near one
    assert (marker_occlusion(CAM, np.array([far, [np.nan] * 3]), r) == 1.0).all()


def test_marker_balls_hide_what_their_image_discs_cover():
    """Cross-check with OpenCV, pair by pair: ball j hides marker n (factor below its
    one-radius value) exactly where n's cv2.projectPoints image falls inside j's image disc
    (radius f r / distance) and j is nearer along the sight by a radius (edges excepted)."""
    import cv2

    from gamodel.track.occlusion import marker_occlusion

    rng = np.random.default_rng(4)
    r, f, c = 0.02, 1000.0, 500.0
    K = np.array([[f, 0, c], [0, f, c], [0, 0, 1.0]])
    X = rng.uniform([-0.15, -0.15, 2.0], [0.15, 0.15, 3.0], size=(40, 3))  # camera frame, +Z ahead
    uv = cv2.projectPoints(X, np.zeros(3), np.zeros(3), K, np.zeros(5))[0].reshape(-1, 2)
    got, want = [], []
    for n in range(len(X)):
        for j in range(len(X)):
            gap = np.linalg.norm(X[n]) - r - X[j] @ X[n] / np.linalg.norm(X[n])
            rho = np.linalg.norm(uv[n] - uv[j]) / (f * r / np.linalg.norm(X[j]))
            if j == n or abs(rho - 1.0) < 0.05 or abs(gap) < 1e-3:
                continue
            got.append(marker_occlusion(np.zeros((1, 3)), X[[n, j]], r)[0, 0] < 1 - np.exp(-0.5))
            want.append(rho < 1.0 and gap > 0)
    assert sum(want) >= 5 and len(want) - sum(want) > 100
    assert got == want


def test_tracker_multiplies_rods_by_marker_balls(monkeypatch):
    from gamodel.data.sim.detections import simulate_case
    from gamodel.track import tracker as pipeline
    from gamodel.track.occlusion import marker_occlusion

    case = simulate_case("walking", duration=0.1, seed=1)
    X = case.markers_true[0]
    pd = {}
    for radius in (0.0, 0.3):
        tr = pipeline.Tracker(case.module, case.cams, case.fps,
                              pipeline.TrackerConfig().replace("occlusion.marker_radius", radius))
        tr.start(case.Q_true[0])
        J = tr.be.joints(case.Q_true[0], tr.p)
        pd[radius] = tr.detection_probability(X, J)
    balls = marker_occlusion(tr.centres, X, 0.3)
    assert (balls < 1).any()          # 30 cm balls: something hides something
    np.testing.assert_allclose(pd[0.3], pd[0.0] * balls)
