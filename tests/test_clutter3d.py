"""The unmodelled-3D-point term of the association (gamodel.track.association.clutter3d) on synthetic scenes."""

import numpy as np
import pytest
from test_track_assoc import PAPER, _predict

from gamodel.vision.camera import pack_cameras, ring_rig
from gamodel.vision.projection import project
from gamodel.track.association.associator import Associator

SIZE = (1920, 1088)


def _rig(n=4):
    return pack_cameras(ring_rig(n, 3.6, 1.5, look_at=(0, 0, 1), size=SIZE))


def _prediction(X_pred, cams, sigma_m, noise_px=0.7):
    return _predict(X_pred, cams, sigma_m, noise_px)


def _run(assoc, cams, dets, uv, S, pd=0.95):
    M, N = uv.shape[:2]
    return assoc.associate(uv, S, np.full((M, N), pd), np.ones((M, N), bool), dets, cams,
                           np.tile(SIZE, (M, 1)))


def _marker_and_neighbour(rng, cams, hidden_cam=3, offset=(0.005, 0.0, 0.015), noise=0.3):
    """One marker at X (its point hidden in camera ``hidden_cam``) and an unmodelled real marker
    ``offset`` away seen in every camera; detections shuffled. Returns dets, X, index of the
    true detection per camera (-1 where hidden)."""
    X = np.array([[0.05, -0.02, 1.1]])
    Y = X + np.asarray(offset)
    dets, truth = [], []
    for m, cam in enumerate(cams):
        pts = [project(Y, cam)[0] + rng.normal(0, noise, 2)]
        if m != hidden_cam:
            pts.append(project(X, cam)[0] + rng.normal(0, noise, 2))
        perm = rng.permutation(len(pts))
        dets.append(np.array(pts)[perm])
        truth.append(int(np.argsort(perm)[1]) if m != hidden_cam else -1)
    return dets, X, np.array(truth)


def test_a_marker_hidden_in_one_camera_keeps_its_point_against_a_neighbour_seen_in_all():
    """The paper's 2-D false-alarm model rewards views: the marker swaps to the unmodelled point
    seen in every camera. With unmodelled 3D points in the model, the prediction decides."""
    rng = np.random.default_rng(3)
    cams = _rig()
    right_paper = right_3d = 0
    for _ in range(10):
        dets, X, truth = _marker_and_neighbour(rng, cams)
        uv, S = _prediction(X + rng.normal(0, 0.002, 3), cams, 0.010)
        paper = _run(Associator(PAPER), cams, dets, uv, S)[0].assign[:, 0]
        ours = _run(Associator(PAPER, clutter_density=50.0), cams, dets, uv, S)[0].assign[:, 0]
        right_paper += np.array_equal(paper, truth)
        right_3d += np.array_equal(ours, truth)
    assert right_3d == 10
    assert right_paper <= 2


def test_a_lone_point_is_taken_whole_as_in_the_paper_model():
    """No competing point: the term is not applied; all four views are taken even with a wide,
    uncertain prediction and a low P_D."""
    rng = np.random.default_rng(4)
    cams = _rig()
    X = np.array([[0.0, 0.1, 0.9]])
    dets = [project(X, c) + rng.normal(0, 0.3, (1, 2)) for c in cams]
    uv, S = _prediction(X + 0.01, cams, 0.02)
    for pd in (0.95, 0.3):
        ref = _run(Associator(PAPER), cams, dets, uv, S, pd)
        got = _run(Associator(PAPER, clutter_density=50.0), cams, dets, uv, S, pd)
        np.testing.assert_array_equal(got[0].assign[:, 0], [0, 0, 0, 0])
        assert [h.log_score for h in got] == pytest.approx([h.log_score for h in ref])


def test_taking_part_of_a_point_costs_more_than_taking_it_whole():
    """Two competing points: the marker takes every view of the one it is predicted at, not the
    subset that happens to be nearer in some cameras."""
    rng = np.random.default_rng(8)
    cams = _rig()
    for _ in range(10):
        dets, X, truth = _marker_and_neighbour(rng, cams, hidden_cam=-1, offset=(0.0, 0.0, 0.02))
        uv, S = _prediction(X, cams, 0.004)
        best = _run(Associator(PAPER, clutter_density=50.0, n_best=8), cams, dets, uv, S)
        np.testing.assert_array_equal(best[0].assign[:, 0], truth)


@pytest.mark.parametrize("rho", [1.0, 50.0, 5000.0])
def test_fast_path_equals_general_path_with_the_term(rho):
    rng = np.random.default_rng(12)
    cams = _rig(3)
    for trial in range(30):
        X = rng.uniform([-0.25, -0.3, 0.6], [0.25, 0.3, 1.4], size=(6, 3))
        X[1] = X[0] + rng.normal(0, 0.01, 3)
        dets = []
        for cam in cams:
            keep = rng.random(len(X)) > 0.15
            pts = np.concatenate([project(X[keep], cam) + rng.normal(0, 0.5, (keep.sum(), 2)),
                                  rng.uniform([0, 0], SIZE, (2, 2))])
            dets.append(pts[rng.permutation(len(pts))])
        uv, S = _prediction(X + rng.normal(0, 0.003, X.shape), cams, 0.006)
        pd = rng.uniform(0.3, 0.99)
        for n_best in (1, 5):
            fast = _run(Associator(PAPER, clutter_density=rho, n_best=n_best), cams, dets, uv, S, pd)
            ref = _run(Associator(PAPER, clutter_density=rho, n_best=n_best, fast=False), cams, dets,
                       uv, S, pd)
            assert len(fast) == len(ref)
            for g, r in zip(fast, ref):
                np.testing.assert_array_equal(g.assign, r.assign)
                assert g.log_score == pytest.approx(r.log_score, rel=1e-12, abs=1e-9)


def test_point_terms_on_a_hand_made_table():
    """Two cameras, two detections each (options 0 = none, 1, 2; column = 3 d0 + d1). Points
    (1, 1) with o = 10 and (2, 2) with o = 20; a tuple owes o(F) - o(F minus t) per point it
    touches, minus the cheaper point's 10."""
    from gamodel.track.association import clutter3d
    from gamodel.track.association.tables import digits as _digits
    dig = _digits(3, 2)
    o = np.zeros((1, 9))
    o[0, 3 * 1 + 1], o[0, 3 * 2 + 2] = 10.0, 20.0
    pay = clutter3d.point_terms(o, dig, 3)[0]
    col = {(a, b): 3 * a + b for a in range(3) for b in range(3)}
    assert pay[col[1, 1]] == 0.0 and pay[col[2, 2]] == 10.0        # whole points
    assert pay[col[1, 0]] == 0.0 and pay[col[0, 2]] == 10.0        # a view of one point
    assert pay[col[1, 2]] == 20.0                                  # a view of each
    assert pay[col[0, 0]] == 0.0
    single = o.copy()
    single[0, col[2, 2]] = 0.0                                     # one point: no competition
    assert not clutter3d.point_terms(single, dig, 3).any()


def _paths(**kw):
    """The fast path, the tables path and the Murty path (every group, exhaustive) with
    kw; their searches are exact here (no pruning, and not the consensus path, which lists
    only the tuples near each marker's centre: tests/test_association_consensus.py)."""
    kw = dict(B=1000, n_best=25, prune_gap=1e3, pr_sigma_px=0.7, consensus=False, **kw)
    return {"fast": Associator(PAPER, **kw), "tables": Associator(PAPER, fast=False, **kw),
            "murty": Associator(PAPER, tables=False, beam_width=10 ** 6, **kw)}


def _check_paths_and_brute_force(cams, dets, uv, S, pd, rho, p_absent):
    """Every path gives the brute force's hypotheses and scores, and the same probabilities."""
    from test_track_assoc import _brute_force_joint
    ref = _brute_force_joint(cams, dets, uv, S, pd, 1.0, 0.7, 0.9999, p_absent, rho, SIZE)
    got = {}
    for name, assoc in _paths(clutter_density=rho, p_absent=p_absent).items():
        got[name] = _run(assoc, cams, dets, uv, S, pd)
        # the reference triangulates by SVD: equal to well below 0.01 nats here
        np.testing.assert_allclose([-h.log_score for h in got[name]],
                                   [c for c, _ in ref[:len(got[name])]], atol=2e-3)
        assert np.array_equal(got[name][0].assign, ref[0][1]), name
    for name in ("fast", "murty"):
        assert [h.assign.tolist() for h in got[name]] == [h.assign.tolist() for h in got["tables"]]
        np.testing.assert_allclose([h.prob for h in got[name]], [h.prob for h in got["tables"]],
                                   rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose([h.log_score for h in got[name]],
                                   [h.log_score for h in got["tables"]], rtol=1e-12, atol=1e-9)
    return ref


def _far_marker(rng, cams, dets, X):
    """dets with a second, isolated marker added (its detection last in every camera)."""
    Z = X + [0.3, 0.2, -0.3]
    return [np.concatenate([d, project(Z, c) + rng.normal(0, 0.3, (1, 2))])
            for d, c in zip(dets, cams)], np.concatenate([X, Z])


@pytest.mark.parametrize("seed", [3, 4])
def test_every_path_scores_competing_points_as_the_brute_force(seed):
    """A marker hidden in one camera beside an unmodelled point seen in all (two candidates
    per camera: the tables and the Murty path), with 3D clutter and absent markers in the
    model: both paths agree with every joint hypothesis scored from scratch."""
    rng = np.random.default_rng(seed)
    cams = _rig()
    dets, X, _ = _marker_and_neighbour(rng, cams)
    dets, X2 = _far_marker(rng, cams, dets, X)
    uv, S = _prediction(X2 + rng.normal(0, 0.002, X2.shape), cams, 0.010)
    pd = np.full(uv.shape[:2], 0.95)
    ref = _check_paths_and_brute_force(cams, dets, uv, S, pd, 50.0, 0.05)
    paper = _brute_force_joint_paper(cams, dets, uv, S, pd)
    assert not np.array_equal(paper[0][1], ref[0][1])  # the clutter term decides this frame


def _brute_force_joint_paper(cams, dets, uv, S, pd):
    from test_track_assoc import _brute_force_joint
    return _brute_force_joint(cams, dets, uv, S, pd, 1.0, 0.7, 0.9999, 0.0, 0.0, SIZE)


def test_every_path_scores_disjoint_points_on_the_fast_path_as_the_brute_force():
    """One candidate per camera (the fast path applies) forming two disjoint points: the
    marker's own in cameras 0 and 1, an unmodelled one in cameras 2 and 3, with absent
    markers in the model: the fast, tables and Murty paths agree with the brute force."""
    rng = np.random.default_rng(5)
    cams = _rig()
    X = np.array([[0.05, -0.02, 1.1]])
    Y = X + [0.0, 0.0, 0.015]
    dets = [project(X if m < 2 else Y, c) + rng.normal(0, 0.3, (1, 2)) for m, c in enumerate(cams)]
    dets, X2 = _far_marker(rng, cams, dets, X)
    uv, S = _prediction(X2 + rng.normal(0, 0.002, X2.shape), cams, 0.010)
    pd = np.full(uv.shape[:2], 0.9)
    assoc = _paths(clutter_density=50.0, p_absent=0.05)["fast"]
    _run(assoc, cams, dets, uv, S, pd)
    assert assoc.last_timings["merge"] == 0.0                    # the fast path took the frame
    ref = _check_paths_and_brute_force(cams, dets, uv, S, pd, 50.0, 0.05)
    paper = _brute_force_joint_paper(cams, dets, uv, S, pd)
    assert [c for c, _ in paper[:5]] != pytest.approx([c for c, _ in ref[:5]], abs=0.1)
