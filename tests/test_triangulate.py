"""Triangulation and epipolar geometry against OpenCV and exact synthetic points."""

import cv2
import numpy as np
import pytest

from gamodel.vision.camera import Camera, look_at_camera, pack_cameras, ring_rig
from gamodel.vision.triangulate import (camera_centres, epipolar_distance, essential_matrix,
                                 fundamental_matrix, normalised_projections, triangulate,
                                 triangulate_batch)


def _distorted_rig(n=4):
    cams = []
    for i, c in enumerate(ring_rig(n, 4.0, 2.0, look_at=(0, 0, 1))):
        dist = np.array([-0.12, 0.03, 0.001, -0.0007, 0.002]) * (1 + 0.2 * i)
        cams.append(Camera(c.name, c.size, c.K, dist, c.rvec, c.tvec))
    return pack_cameras(cams), cams


def _cv_project(X, cam: Camera):
    uv, _ = cv2.projectPoints(X.reshape(-1, 1, 3), np.asarray(cam.rvec, float),
                              np.asarray(cam.tvec, float), np.asarray(cam.K, float),
                              np.asarray(cam.dist, float))
    return uv.reshape(-1, 2)


def test_camera_centres_match_look_at():
    cam = look_at_camera("a", [3.0, -1.0, 2.5], [0, 0, 1])
    np.testing.assert_allclose(camera_centres(pack_cameras([cam]))[0], [3.0, -1.0, 2.5], atol=1e-12)


def test_exact_points_with_distortion():
    packed, cams = _distorted_rig(4)
    rng = np.random.default_rng(0)
    X = rng.uniform([-0.8, -0.8, 0.2], [0.8, 0.8, 1.8], size=(50, 3))
    uv = np.stack([_cv_project(X, c) for c in cams], axis=1)      # (50, 4, 2) via OpenCV
    for i in range(5):
        Xi, res = triangulate(uv[i], packed)
        np.testing.assert_allclose(Xi, X[i], atol=1e-9)
        assert res.shape == (4,) and np.all(res < 1e-6)
    Xb, resb = triangulate_batch(uv, packed)
    np.testing.assert_allclose(Xb, X, atol=1e-9)
    assert np.nanmax(resb) < 1e-6


def test_matches_cv2_triangulate_points_with_noise():
    packed, cams = _distorted_rig(2)
    rng = np.random.default_rng(1)
    X = rng.uniform([-0.5, -0.5, 0.5], [0.5, 0.5, 1.5], size=(40, 3))
    uv = np.stack([_cv_project(X, c) for c in cams], axis=1) + rng.normal(0, 1.0, (40, 2, 2))
    P = normalised_projections(packed)
    xy = [cv2.undistortPoints(uv[:, k].reshape(-1, 1, 2), np.asarray(cams[k].K, float),
                              np.asarray(cams[k].dist, float),
                              criteria=(cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-14)
                              ).reshape(-1, 2) for k in range(2)]
    h = cv2.triangulatePoints(P[0], P[1], xy[0].T, xy[1].T)
    ref = (h[:3] / h[3]).T
    got, res = triangulate_batch(uv, packed)
    np.testing.assert_allclose(got, ref, atol=1e-6)
    # residuals are the OpenCV reprojection distances
    for k in range(2):
        np.testing.assert_allclose(res[:, k], np.linalg.norm(_cv_project(got, cams[k]) - uv[:, k], axis=1),
                                   atol=1e-6)
    assert 0.1 < np.median(res) < 1.5


def test_reweighting_lowers_reprojection_error():
    packed, cams = _distorted_rig(4)
    rng = np.random.default_rng(2)
    X = rng.uniform([-0.8, -0.8, 0.2], [0.8, 0.8, 1.8], size=(300, 3))
    uv = np.stack([_cv_project(X, c) for c in cams], axis=1) + rng.normal(0, 2.0, (300, 4, 2))
    _, r0 = triangulate_batch(uv, packed)
    _, r2 = triangulate_batch(uv, packed, iterations=2)
    assert (r2 ** 2).sum() < (r0 ** 2).sum()


def test_batch_mask_equals_subsets():
    packed, cams = _distorted_rig(4)
    rng = np.random.default_rng(3)
    X = rng.uniform(-0.5, 0.5, size=(6, 3)) + [0, 0, 1]
    uv = np.stack([_cv_project(X, c) for c in cams], axis=1) + rng.normal(0, 0.5, (6, 4, 2))
    mask = np.array([[1, 1, 0, 0], [0, 1, 1, 1], [1, 0, 1, 0], [1, 1, 1, 1], [0, 0, 0, 1],
                     [1, 0, 0, 1]], dtype=bool)
    Xb, res = triangulate_batch(uv, packed, mask)
    for i in range(6):
        if mask[i].sum() < 2:
            assert np.all(np.isnan(Xb[i])) and np.all(np.isnan(res[i]))
            continue
        Xi, ri = triangulate(uv[i, mask[i]], packed[mask[i]])
        np.testing.assert_allclose(Xb[i], Xi, atol=1e-9)
        np.testing.assert_allclose(res[i, mask[i]], ri, atol=1e-9)
        assert np.all(np.isnan(res[i, ~mask[i]]))


def test_needs_two_views():
    packed, _ = _distorted_rig(2)
    with pytest.raises(ValueError):
        triangulate(np.zeros((1, 2)), packed[:1])


def test_fundamental_matrix_matches_cv2_eight_point():
    cams = ring_rig(3, 4.0, 2.0)
    packed = pack_cameras(cams)
    rng = np.random.default_rng(4)
    X = rng.uniform([-1, -1, 0], [1, 1, 2], size=(60, 3))
    u1, u2 = _cv_project(X, cams[0]), _cv_project(X, cams[2])
    F = fundamental_matrix(packed[0], packed[2])
    h1, h2 = np.c_[u1, np.ones(60)], np.c_[u2, np.ones(60)]
    assert np.abs(np.einsum("ni,ij,nj->n", h2, F, h1)).max() < 1e-9
    Fcv, _ = cv2.findFundamentalMat(u1, u2, cv2.FM_8POINT)
    Fcv = Fcv / np.linalg.norm(Fcv)
    assert min(np.abs(F - Fcv).max(), np.abs(F + Fcv).max()) < 1e-6
    E = essential_matrix(packed[0], packed[2])
    assert np.linalg.matrix_rank(E, tol=1e-9 * np.abs(E).max()) == 2


def test_epipolar_distance_against_cv2_lines():
    packed, cams = _distorted_rig(3)
    rng = np.random.default_rng(5)
    X = rng.uniform([-0.8, -0.8, 0.2], [0.8, 0.8, 1.8], size=(12, 3))
    u1, u2 = _cv_project(X, cams[0]), _cv_project(X, cams[1])
    D = epipolar_distance(u1, u2, packed[0], packed[1])
    assert D.shape == (12, 12)
    assert np.abs(np.diag(D)).max() < 1e-6          # true pairs lie on their epipolar lines
    # off-diagonal: compare with OpenCV epilines on OpenCV-undistorted pixels
    ideal = [cv2.undistortPoints(u.reshape(-1, 1, 2), np.asarray(c.K, float), np.asarray(c.dist, float),
                                 P=np.asarray(c.K, float),
                                 criteria=(cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-14)
                                 ).reshape(-1, 2) for u, c in ((u1, cams[0]), (u2, cams[1]))]
    F = fundamental_matrix(packed[0], packed[1])
    l2 = cv2.computeCorrespondEpilines(ideal[0].reshape(-1, 1, 2), 1, F).reshape(-1, 3)
    l1 = cv2.computeCorrespondEpilines(ideal[1].reshape(-1, 1, 2), 2, F).reshape(-1, 3)
    d2 = np.abs(l2 @ np.c_[ideal[1], np.ones(12)].T)      # lines are normalised by OpenCV
    d1 = np.abs(l1 @ np.c_[ideal[0], np.ones(12)].T).T
    np.testing.assert_allclose(D, 0.5 * (d1 + d2), atol=1e-5)
    assert np.median(D[~np.eye(12, dtype=bool)]) > 5.0


def test_fast_inhomogeneous_dlt():
    from gamodel.vision.projection import undistort
    from gamodel.vision.triangulate import triangulate_lsq, triangulate_normalised
    packed, cams = _distorted_rig(3)
    rng = np.random.default_rng(6)
    X = rng.uniform([-0.8, -0.8, 0.2], [0.8, 0.8, 1.8], size=(40, 3))
    uv = np.stack([_cv_project(X, c) for c in cams], axis=1)
    xy = np.stack([undistort(uv[:, k], packed[k]) for k in range(3)], axis=1)
    P = normalised_projections(packed)
    w = np.ones((40, 3))
    w[:5, 2] = 0.0
    w[5, 1:] = 0.0                       # a single view: undetermined
    got = triangulate_lsq(xy, P, w)
    ok = np.arange(40) != 5
    np.testing.assert_allclose(got[ok], X[ok], atol=1e-9)
    assert np.all(np.isnan(got[5]))
    noisy = xy + rng.normal(0, 1e-3, xy.shape)
    np.testing.assert_allclose(triangulate_lsq(noisy, P, w)[ok],
                               triangulate_normalised(noisy, P, w)[ok], atol=2e-3)


def test_tuple_scorer_scores_consistency():
    from gamodel.vision.triangulate import TupleScorer
    packed, cams = _distorted_rig(3)
    rng = np.random.default_rng(7)
    X = rng.uniform([-0.5, -0.5, 0.5], [0.5, 0.5, 1.5], size=(5, 3))
    dets = [_cv_project(X, c) + rng.normal(0, 0.3, (5, 2)) for c in cams]
    sc = TupleScorer(dets, TupleScorer.rig(packed))
    true = np.array([[i, i, i] for i in range(5)] + [[0, 0, -1]])
    wrong = np.array([[0, 1, 2], [1, 0, -1], [-1, 3, 4]])
    lt, lw = sc.log_pr(true, range(3), 0.5), sc.log_pr(wrong, range(3), 0.5)
    assert np.all(lt > -15) and np.all(lw < -100)
    # equals the reprojection residuals of the same (inhomogeneous) triangulation
    _, res = triangulate(np.array([dets[k][2] for k in range(3)]), packed, iterations=3)
    assert np.isclose(lt[2], -0.5 * (res ** 2).sum() / 0.25, rtol=0.05, atol=0.1)
    assert sc.log_pr(np.array([[1, -1, -1]]), range(3), 0.5)[0] == 0.0   # one view: no term


def test_triangulate_lsq_empty_batch():
    from gamodel.vision.triangulate import triangulate_lsq

    X = triangulate_lsq(np.zeros((0, 3, 2)), np.zeros((3, 3, 4)), np.zeros((0, 3)))
    assert X.shape == (0, 3)


def test_undistort_rows_of_several_cameras_at_once_match_opencv_and_each_camera():
    from gamodel.vision.projection import undistort, undistort_rows
    packed, cams = _distorted_rig(4)
    packed = np.array(packed)
    packed[2, 4:9] = 0.0  # one camera without distortion among them
    rng = np.random.default_rng(2)
    X = rng.uniform([-0.8, -0.8, 0.2], [0.8, 0.8, 1.8], size=(30, 3))
    cam_of = rng.integers(0, 4, 30)
    uv = np.array([_cv_project(x[None], cams[c])[0] for x, c in zip(X, cam_of)])
    got = undistort_rows(uv, packed[cam_of])
    each = np.array([undistort(u[None], packed[c])[0] for u, c in zip(uv, cam_of)])
    np.testing.assert_allclose(got, each, atol=1e-13)
    for k in range(4):
        rows = cam_of == k
        dist = packed[k, 4:9]
        ref = cv2.undistortPoints(uv[rows].reshape(-1, 1, 2), np.asarray(cams[k].K, float), dist,
                                  criteria=(cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100,
                                            1e-14)).reshape(-1, 2)
        np.testing.assert_allclose(got[rows], ref, atol=1e-9)
