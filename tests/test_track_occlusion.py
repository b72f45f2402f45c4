"""P_D on constructed self-occlusions (the paper's eq. 9 as documented in occlusion.py)."""

import numpy as np

from gamodel.geometry import occluded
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


def test_consistent_with_hard_occlusion_on_random_scenes():
    rng = np.random.default_rng(0)
    cams = rng.uniform(-4, 4, size=(3, 3)) + [0, 0, 2]
    markers = rng.uniform(-0.5, 0.5, size=(30, 3)) + [0, 0, 1]
    a = rng.uniform(-0.6, 0.6, size=(6, 3)) + [0, 0, 1]
    b = a + rng.normal(0, 0.3, size=(6, 3))
    radii = rng.uniform(0.03, 0.08, size=6)
    exclude = rng.random((30, 6)) < 0.2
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
    """P_D from gamodel.geometry.sight_rod_closest (the branch-free general geometry)."""
    from gamodel.geometry import sight_rod_closest

    d, s, _ = sight_rod_closest(cams, markers, a, b)
    factor = -np.expm1(-(d * d) / (2.0 * radii ** 2))
    counts = (s < 1.0 - 1e-9) & ~exclude[None]
    return pd0 * np.where(counts, factor, 1.0).prod(axis=-1)


def test_fast_closest_points_equal_the_general_geometry():
    rng = np.random.default_rng(5)
    for _ in range(20):
        cams = rng.uniform(-4, 4, size=(3, 3)) + [0, 0, 2]
        markers = rng.uniform(-0.5, 0.5, size=(8, 3)) + [0, 0, 1]
        a = rng.uniform(-0.6, 0.6, size=(8, 3)) + [0, 0, 1]
        b = a + rng.normal(0, 0.3, size=(8, 3))
        radii = rng.uniform(0.03, 0.08, size=8)
        exclude = rng.random((8, 8)) < 0.2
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
