"""Multi-camera association on synthetic scenes: false alarms, misses, close markers, P_R."""

import itertools
from math import comb, factorial

import numpy as np
import pytest

from gamodel.vision.camera import Camera, pack_cameras, ring_rig
from gamodel.vision.projection import project, project_jacobian
from gamodel.track.association.associator import (Associator, JointHypothesis, NearestNeighbourAssociator,
                                       count_combinations)
from gamodel.track.association.config import AssociationConfig

SIZE = (1280, 1024)
PAPER = AssociationConfig.paper(pr_sigma_px=1.0)  # the model these tests assert (no 3D clutter)


def _rig(distort=False, n=3):
    cams = ring_rig(n, 4.0, 2.0, look_at=(0, 0, 1), size=SIZE)
    if distort:
        cams = [Camera(c.name, c.size, c.K, [-0.1, 0.02, 0.0005, -0.0005, 0.0], c.rvec, c.tvec)
                for c in cams]
    return pack_cameras(cams)


def _predict(X_pred, cams, sigma_m, noise_px):
    """uv_pred (M, N, 2) and S (M, N, 2, 2) for an isotropic 3D uncertainty sigma_m."""
    uv, S = [], []
    for cam in cams:
        u, J = project_jacobian(X_pred, cam)
        uv.append(u)
        S.append(sigma_m ** 2 * J @ J.transpose(0, 2, 1) + noise_px ** 2 * np.eye(2))
    return np.array(uv), np.array(S)


def _scene(rng, cams, X, miss_p=0.05, fa_rate=1.0, noise_px=0.5, pred_sigma=0.005):
    """Detections (shuffled), the true assignment (M, N) and predictions for true points X."""
    M, N = len(cams), len(X)
    dets, truth = [], np.full((M, N), -1)
    for m, cam in enumerate(cams):
        uv = project(X, cam) + rng.normal(0, noise_px, (N, 2))
        seen = rng.random(N) >= miss_p
        fa = rng.uniform([0, 0], SIZE, size=(rng.poisson(fa_rate), 2))
        pts = np.concatenate([uv[seen], fa])
        perm = rng.permutation(len(pts))
        dets.append(pts[perm])
        inv = np.argsort(perm)
        truth[m, np.flatnonzero(seen)] = inv[:seen.sum()]
    X_pred = X + rng.normal(0, pred_sigma, X.shape)
    uv_pred, S = _predict(X_pred, cams, 2 * pred_sigma, noise_px)
    return dets, truth, uv_pred, S


def _body(rng, n=8):
    return rng.uniform([-0.25, -0.3, 0.1], [0.25, 0.3, 1.1], size=(n, 3))


def _run(assoc, cams, dets, uv_pred, S, pd=None):
    M, N = uv_pred.shape[:2]
    pd = np.full((M, N), 0.95) if pd is None else pd
    return assoc.associate(uv_pred, S, pd, np.ones((M, N), bool), dets, cams, np.tile(SIZE, (M, 1)))


def test_count_combinations_reproduces_the_paper():
    assert f"{count_combinations(8, [7, 7, 7]):.3g}" == "6.13e+16"
    assert count_combinations(8, [7, 7, 7]) == 61327526255824977


def test_count_combinations_matches_enumeration():
    for N, Q in [(2, 2), (3, 2), (2, 4), (3, 3)]:
        per_cam = sum(1 for f in itertools.product(range(-1, Q), repeat=N)
                      if len([x for x in f if x >= 0]) == len({x for x in f if x >= 0}))
        assert count_combinations(N, [Q]) == per_cam
        assert count_combinations(N, [Q, Q + 1]) == per_cam * count_combinations(N, [Q + 1])
    assert count_combinations(4, []) == 1
    assert count_combinations(3, [0, 2]) == sum(comb(3, k) * comb(2, k) * factorial(k) for k in range(3))


@pytest.mark.parametrize("distort", [False, True])
def test_recovers_true_assignment_with_false_alarms_and_misses(distort):
    rng = np.random.default_rng(10 + distort)
    cams = _rig(distort)
    assoc = Associator(PAPER)
    correct = 0
    for _ in range(30):
        dets, truth, uv_pred, S = _scene(rng, cams, _body(rng), miss_p=0.1, fa_rate=3.0)
        hyps = _run(assoc, cams, dets, uv_pred, S)
        assert 1 <= len(hyps) <= assoc.n_best
        assert np.isclose(sum(h.prob for h in hyps), 1.0)
        assert all(a.log_score >= b.log_score for a, b in zip(hyps, hyps[1:]))
        assert hyps[0].assign.shape == (3, 8)
        correct += np.array_equal(hyps[0].assign, truth)
    assert correct >= 29
    assert set(assoc.last_timings) >= {"kbest", "combine", "total"}


def _close_pair_scene(rng, cams):
    """Two markers 2 px apart in camera 0 (along its line of sight), far apart elsewhere."""
    C0 = -cams[0, 9:18].reshape(3, 3).T @ cams[0, 18:21]
    XA = np.array([0.0, 0.0, 1.0])
    ray = (XA - C0) / np.linalg.norm(XA - C0)
    side = np.cross(ray, [0, 0, 1.0])
    XB = XA + 0.25 * ray + 0.004 * side / np.linalg.norm(side)
    X = np.array([XA, XB, [0.2, 0.25, 0.4], [-0.2, -0.2, 0.6]])
    dets, truth, _, _ = _scene(rng, cams, X, miss_p=0.0, fa_rate=0.0, noise_px=0.3)
    # prediction: A and B displaced towards each other in camera 0's image, poorly known
    X_pred = X.copy()
    X_pred[0] += 0.7 * (XB - XA) - 0.25 * 0.7 * ray
    X_pred[1] -= 0.7 * (XB - XA) - 0.25 * 0.7 * ray
    uv_pred, S = _predict(X_pred, cams, 0.02, 0.3)
    return dets, truth, uv_pred, S


def test_pr_disambiguates_markers_close_in_one_camera():
    rng = np.random.default_rng(5)
    cams = _rig()
    wins_pr = wins_plain = 0
    for _ in range(10):
        dets, truth, uv_pred, S = _close_pair_scene(rng, cams)
        sep = np.linalg.norm(dets[0][truth[0, 0]] - dets[0][truth[0, 1]])
        assert sep < 6.0  # genuinely close in camera 0
        with_pr = _run(Associator(PAPER, use_pr=True, pr_sigma_px=0.5), cams, dets, uv_pred, S)
        plain = _run(Associator(PAPER, use_pr=False), cams, dets, uv_pred, S)
        wins_pr += np.array_equal(with_pr[0].assign, truth)
        wins_plain += np.array_equal(plain[0].assign, truth)
    assert wins_pr == 10
    assert wins_plain <= 2  # without P_R camera 0 swaps the pair


def _camera_options(dets, uv_pred, S, pd, lam, gate_prob):
    """Per camera and marker: [(detection or -1, cost)], the miss first, then the gated
    detections in increasing index (scipy densities)."""
    from scipy.stats import multivariate_normal

    from gamodel.track.association.gating import gate_threshold
    M, N = uv_pred.shape[:2]
    opts = [[[(-1, -np.log(1 - pd[m, n]))] for n in range(N)] for m in range(M)]
    for m, n in itertools.product(range(M), range(N)):
        for q, z in enumerate(dets[m]):
            e = z - uv_pred[m, n]
            if e @ np.linalg.solve(S[m, n], e) <= gate_threshold(gate_prob):
                ll = multivariate_normal(uv_pred[m, n], S[m, n]).logpdf(z)
                opts[m][n].append((q, -(np.log(pd[m, n]) + ll - np.log(lam))))
    return opts


def _opportunity(key, cams, dets, pd, lam, sigma, rho, shared):
    """o(t) of one marker's tuple from scratch: the unmodelled-point explanation's log-odds
    against false alarms where the views are chi-square consistent, else 0."""
    from scipy.stats import chi2

    from gamodel.vision.triangulate import triangulate
    ms = [m for m, q in enumerate(key) if q >= 0]
    if len(ms) < 2 or any(shared[m, key[m]] for m in ms):
        return 0.0
    X, res = triangulate(np.array([dets[m][key[m]] for m in ms]), cams[ms])
    log_pr, k = -0.5 * (res ** 2).sum() / sigma ** 2, len(ms)
    if -2 * log_pr > chi2.ppf(0.99, 2 * k - 3):
        return 0.0
    depth = [(cams[m, 9:18].reshape(3, 3) @ X + cams[m, 18:21])[2] / cams[m, 0:2].mean() for m in ms]
    c = (np.log(rho) + 1.5 * np.log(2 * np.pi) + 3 * np.log(sigma * np.mean(depth))
         + 1.5 * np.log(1.5 / k) + log_pr - k * np.log(2 * np.pi * sigma ** 2)
         + sum(np.log(pd[m]) - np.log(lam) for m in ms))
    return max(0.0, c)


def _clutter_reference(tuples, o):
    """The 3D-clutter term of every tuple of one marker (dict), from its opportunities o: the
    points are the maximal tuples with o > 0, best first, greedily disjoint (at most 8); with
    two or more, a tuple owes o(F) - o(F minus t) per point F it touches, less the cheapest."""
    views = {t: {(m, q) for m, q in enumerate(t) if q >= 0} for t in tuples}
    maximal = [t for t in tuples if o[t] > 0 and not any(
        o[u] > 0 and views[t] < views[u] and len(views[u]) == len(views[t]) + 1 for u in tuples)]
    points = []
    for t in sorted(maximal, key=lambda t: -o[t])[:8]:
        if not any(views[t] & views[f] for f in points):
            points.append(t)
    if len(points) < 2:
        return dict.fromkeys(tuples, 0.0)
    def owed(t):
        rest = [tuple(-1 if (m, q) in views[t] else q for m, q in enumerate(f)) for f in points]
        return sum(o[f] - o[r] for f, r in zip(points, rest) if views[t] & views[f])
    return {t: max(0.0, owed(t) - min(o[f] for f in points)) for t in tuples}


def _tuple_terms(opts, cams, dets, pd, lam, sigma, rho):
    """{(marker, tuple): 3D-clutter term} over every tuple of every marker (rho 0: none)."""
    M, N = len(opts), len(opts[0])
    if not rho:
        return {}
    shared = np.zeros((M, max(len(d) for d in dets) + 1), dtype=bool)
    for m in range(M):
        gated = [q for n in range(N) for q, _ in opts[m][n][1:]]
        shared[m, [q for q in set(gated) if gated.count(q) > 1]] = True
    out = {}
    for n in range(N):
        tuples = list(itertools.product(*[[q for q, _ in opts[m][n]] for m in range(M)]))
        o = {t: _opportunity(t, cams, dets, pd[:, n], lam, sigma, rho, shared) for t in tuples}
        out.update({(n, t): v for t, v in _clutter_reference(tuples, o).items()})
    return out


def _brute_force_joint(cams, dets, uv_pred, S, pd, fa_rate, sigma, gate_prob, p_absent=0.0,
                       rho=0.0, size=SIZE):
    """Every joint hypothesis inside the gate, scored from scratch (scipy densities, cv-free DLT;
    p_absent: each marker absent from the frame with that probability; rho: unmodelled 3D
    points per m^3)."""
    from gamodel.vision.triangulate import triangulate
    M, N = uv_pred.shape[:2]
    lam = fa_rate / (size[0] * size[1])
    opts = _camera_options(dets, uv_pred, S, pd, lam, gate_prob)
    clutter = _tuple_terms(opts, cams, dets, pd, lam, sigma, rho)
    per_cam = []
    for m in range(M):
        hyps = []
        for combo in itertools.product(*opts[m]):
            used = [q for q, _ in combo if q >= 0]
            if len(used) == len(set(used)):
                hyps.append((np.array([q for q, _ in combo]), sum(c for _, c in combo)))
        per_cam.append(hyps)
    cache, scores = {}, []
    for joint in itertools.product(*per_cam):
        A = np.stack([h[0] for h in joint])
        cost = sum(h[1] for h in joint)
        for n in range(N):
            key = tuple(A[:, n])
            if key not in cache:
                ms = np.flatnonzero(A[:, n] >= 0)
                cache[key] = 0.0
                if ms.size >= 2:
                    _, res = triangulate(np.array([dets[m][A[m, n]] for m in ms]), cams[ms])
                    cache[key] = 0.5 * (res ** 2).sum() / sigma ** 2
            cost += cache[key] + clutter.get((n, key), 0.0)
            if p_absent and (A[:, n] < 0).all():  # missed everywhere: or absent
                miss = np.log(1 - pd[:, n]).sum()
                cost += miss - np.log((1 - p_absent) * np.exp(miss) + p_absent)
            elif p_absent:
                cost -= np.log(1 - p_absent)
        scores.append((cost, A))
    scores.sort(key=lambda x: x[0])
    return scores


@pytest.mark.parametrize("use_pr,path", [(True, "tables"), (False, "tables"), (True, "murty"),
                                         (False, "murty")])
def test_matches_brute_force_over_the_whole_gated_space(use_pr, path):
    rng = np.random.default_rng(6)
    cams = _rig()
    dets, truth, uv_pred, S = _close_pair_scene(rng, cams)
    dets[1] = np.concatenate([dets[1], dets[1][truth[1, 2]][None] + [2.0, -1.0]])   # clutter
    dets[2] = np.concatenate([dets[2], dets[2][truth[2, 3]][None] + [-1.5, 1.0]])
    pd = np.full((3, 4), 0.9)
    # "murty": per-camera Murty k-best + combinations (forced by a tiny table limit; the beam
    # is wider than all combinations, so exact); "tables": per-marker tables + constrained search
    limits = dict(tables=False, beam_width=10 ** 6) if path == "murty" else {}
    assoc = Associator(PAPER, B=1000, n_best=25, use_pr=use_pr, pr_sigma_px=0.7,
                       false_alarm_rate=2.0, prune_gap=1e3, **limits)
    got = _run(assoc, cams, dets, uv_pred, S, pd)
    if path == "murty":
        assert assoc.last_timings["n_blocks"] == 3       # every group goes to Murty
    else:
        assert assoc.last_timings["n_coupled"] == 1      # the close pair is coupled in camera 0
    ref = _brute_force_joint(cams, dets, uv_pred, S, pd, 2.0, 0.7 if use_pr else np.inf,
                             assoc.gate_prob)
    # the reference triangulates by SVD and measures distorted-pixel residuals; the associator
    # uses the inhomogeneous DLT and ideal-pixel residuals: equal to well below 0.01 nats here
    np.testing.assert_allclose([-h.log_score for h in got], [c for c, _ in ref[:25]], atol=2e-3)
    assert np.array_equal(got[0].assign, ref[0][1])
    assert len({h.assign.tobytes() for h in got}) == len(got)


def test_absent_markers_match_brute_force():
    """With p_absent, the "missed everywhere" tuple of a marker costs -ln((1-p) prod(1-P_D) + p)
    (the marker is not in the frame) and every other tuple -ln(1-p) more: the tables path and
    the fast path agree with the brute force, and a marker without a detection is now cheap."""
    rng = np.random.default_rng(6)
    cams = _rig()
    dets, truth, uv_pred, S = _close_pair_scene(rng, cams)
    dets[1] = np.concatenate([dets[1], dets[1][truth[1, 2]][None] + [2.0, -1.0]])
    pd = np.full((3, 4), 0.9)
    for fast in (True, False):
        assoc = Associator(PAPER, B=1000, n_best=25, pr_sigma_px=0.7, false_alarm_rate=2.0,
                           prune_gap=1e3, p_absent=0.05, fast=fast)
        got = _run(assoc, cams, dets, uv_pred, S, pd)
        ref = _brute_force_joint(cams, dets, uv_pred, S, pd, 2.0, 0.7, assoc.gate_prob, 0.05)
        np.testing.assert_allclose([-h.log_score for h in got], [c for c, _ in ref[:25]],
                                   atol=2e-3)
        assert np.array_equal(got[0].assign, ref[0][1])
    lone = [d[:0] for d in dets]  # nothing detected anywhere but one point in camera 0
    lone[0] = dets[0][:1]
    on, off = (_run(Associator(PAPER, p_absent=p), cams, lone, uv_pred, S, pd) for p in (0.05, 0.0))
    assert on[0].log_score > off[0].log_score  # "absent" explains the empty cameras better


def test_beam_search_agrees_with_exhaustive_on_easy_frames():
    rng = np.random.default_rng(7)
    cams = _rig(n=4)
    for _ in range(5):
        dets, truth, uv_pred, S = _scene(rng, cams, _body(rng))
        full = _run(Associator(PAPER, B=6, max_combinations=10 ** 6), cams, dets, uv_pred, S)
        beam = _run(Associator(PAPER, B=6, max_combinations=10, beam_width=64), cams, dets, uv_pred,
                    S)
        assert np.array_equal(full[0].assign, beam[0].assign)
        assert np.isclose(full[0].log_score, beam[0].log_score)
        assert np.array_equal(full[0].assign, truth)


def test_invalid_markers_and_empty_cameras():
    rng = np.random.default_rng(8)
    cams = _rig()
    dets, truth, uv_pred, S = _scene(rng, cams, _body(rng, 4), miss_p=0.0, fa_rate=0.0)
    valid = np.ones((3, 4), bool)
    valid[1, 2] = False
    dets[2] = np.zeros((0, 2))
    hyps = Associator(PAPER).associate(uv_pred, S, None, valid, dets, cams, np.tile(SIZE, (3, 1)))
    assert hyps[0].assign[1, 2] == -1 and np.all(hyps[0].assign[2] == -1)
    expect = truth.copy()
    expect[1, 2] = -1
    expect[2] = -1
    assert np.array_equal(hyps[0].assign, expect)
    assert isinstance(hyps[0], JointHypothesis)


def test_low_pd_prefers_a_miss():
    cams = _rig(n=2)
    X = np.array([[0.0, 0.0, 1.0]])
    uv_pred, S = _predict(X, cams, 0.01, 0.5)
    dets = [project(X, cams[0]) + [6.0, 0.0], project(X, cams[1])]  # far-ish off in camera 0
    pd = np.array([[0.95], [0.95]])
    # 200 false alarms per frame: a detection 2 sigma off is plausibly clutter
    hi = _run(Associator(PAPER, use_pr=False, false_alarm_rate=200.0), cams, dets, uv_pred, S, pd)
    pd[0, 0] = 1e-3
    lo = _run(Associator(PAPER, use_pr=False, false_alarm_rate=200.0), cams, dets, uv_pred, S, pd)
    rare = _run(Associator(PAPER, use_pr=False, false_alarm_rate=1.0), cams, dets, uv_pred, S, pd)
    assert hi[0].assign[0, 0] == 0 and lo[0].assign[0, 0] == -1
    assert rare[0].assign[0, 0] == 0  # with rare clutter even an unlikely detection is the marker


def test_nearest_neighbour_baseline():
    rng = np.random.default_rng(9)
    cams = _rig()
    dets, truth, uv_pred, S = _scene(rng, cams, _body(rng), miss_p=0.0, fa_rate=0.0)
    nn = _run(NearestNeighbourAssociator(), cams, dets, uv_pred, S)
    assert len(nn) == 1 and nn[0].prob == 1.0
    assert np.array_equal(nn[0].assign, truth)
    # on the close pair the greedy baseline takes the wrong detection, the full method does not
    wrong = 0
    for _ in range(5):
        dets, truth, uv_pred, S = _close_pair_scene(rng, cams)
        wrong += not np.array_equal(_run(NearestNeighbourAssociator(), cams, dets, uv_pred, S)[0].assign,
                                    truth)
    assert wrong >= 4


def test_dense_clutter_camera_and_single_camera():
    rng = np.random.default_rng(11)
    cams = _rig()
    X = _body(rng)
    dets, truth, uv_pred, S = _scene(rng, cams, X, miss_p=0.0, fa_rate=0.0, pred_sigma=0.002)
    clutter = rng.uniform([0, 0], SIZE, size=(10000, 2))
    far = np.min(np.linalg.norm(clutter[:, None] - dets[1][None], axis=-1), axis=1) > 15.0
    dets[1] = np.concatenate([dets[1], clutter[far]])           # true detections keep their index
    assoc = Associator(PAPER, false_alarm_rate=10000.0)
    hyps = _run(assoc, cams, dets, uv_pred, S)
    assert np.array_equal(hyps[0].assign, truth)
    one = Associator(PAPER).associate(uv_pred[:1], S[:1], None, np.ones((1, 8), bool), dets[:1],
                                      cams[:1], np.array([SIZE]))
    assert np.array_equal(one[0].assign, truth[:1])


@pytest.mark.parametrize("n_best", [1, 2, 5, 40])
def test_n_best_lists_are_prefixes(n_best):
    rng = np.random.default_rng(12)
    cams = _rig()
    dets, truth, uv_pred, S = _scene(rng, cams, _body(rng), miss_p=0.1, fa_rate=3.0, pred_sigma=0.01)
    ref = _run(Associator(PAPER, n_best=60), cams, dets, uv_pred, S)
    got = _run(Associator(PAPER, n_best=n_best), cams, dets, uv_pred, S)
    assert len(got) == min(n_best, len(ref))
    np.testing.assert_allclose([h.log_score for h in got], [h.log_score for h in ref[:len(got)]])
    assert np.array_equal(got[0].assign, ref[0].assign)


@pytest.mark.parametrize("distort", [False, True])
def test_fast_path_equals_general_path(distort):
    """Frames with at most one candidate per camera and marker take assoc_fast (independent or
    coupled); it must give the general path's hypotheses."""
    rng = np.random.default_rng(11)
    cams = _rig(distort)
    fast_frames = coupled_frames = 0
    for trial in range(40):
        X = _body(rng)
        if trial % 2:  # a close pair: shared gated detections (the coupled fast path)
            X[1] = X[0] + rng.normal(0, 0.006, 3)
        dets, _, uv_pred, S = _scene(rng, cams, X, miss_p=0.2, fa_rate=2.0)
        pd = rng.uniform(0.3, 0.99, size=uv_pred.shape[:2])
        for n_best in (1, 3, 5, 12):
            kw = dict(n_best=n_best, use_pr=trial % 4 != 3)
            fast = Associator(PAPER, **kw)
            got = _run(fast, cams, dets, uv_pred, S, pd)
            ref = _run(Associator(PAPER, fast=False, **kw), cams, dets, uv_pred, S, pd)
            on_fast = fast.last_timings["merge"] == 0.0
            fast_frames += on_fast and fast.last_timings["n_coupled"] == 0
            coupled_frames += on_fast and fast.last_timings["n_coupled"] > 0
            assert len(got) == len(ref)
            for g, r in zip(got, ref):
                np.testing.assert_array_equal(g.assign, r.assign)
                assert g.log_score == pytest.approx(r.log_score, rel=1e-12, abs=1e-9)
                assert g.prob == pytest.approx(r.prob, rel=1e-9, abs=1e-12)
    assert fast_frames > 20 and coupled_frames >= 4, (fast_frames, coupled_frames)


@pytest.mark.parametrize("p_absent", [0.0, 0.05])
def test_fewer_feasible_hypotheses_than_asked(p_absent):
    """A frame with six joint hypotheses in all returns those six, distinct and finite, on every
    path (options a marker lacks never stand in for a miss, with or without absent markers)."""
    cams = _rig(n=2)
    X = np.array([[0.0, 0.0, 1.0], [0.3, 0.2, 0.8]])
    uv_pred, S = _predict(X, cams, 0.01, 0.5)
    d0 = project(X, cams[0])
    dets = [np.concatenate([d0, d0[:1] + [3.0, 0.0]]), np.zeros((0, 2))]
    ref = _brute_force_joint(cams, dets, uv_pred, S, np.full((2, 2), 0.95), 1.0, 1.0, 0.9999,
                             p_absent)
    assert len(ref) == 6
    for kw in ({}, {"fast": False}, {"tables": False}):
        got = _run(Associator(PAPER, n_best=10, p_absent=p_absent, prune_gap=1e3, **kw), cams,
                   dets, uv_pred, S)
        assert len({h.assign.tobytes() for h in got}) == len(got) == 6
        np.testing.assert_allclose([-h.log_score for h in got], [c for c, _ in ref], atol=1e-6)


def test_index_tuples_are_np_indices_without_a_dimension_per_camera():
    import numpy as np

    from gamodel.track.association.tables import digits, index_tuples
    for sizes in [(2, 3, 1, 4), (3,), (1, 5, 2)]:
        assert np.array_equal(index_tuples(sizes), np.indices(sizes).reshape(len(sizes), -1).T)
    assert np.array_equal(digits(3, 4), np.indices((3,) * 4).reshape(4, -1))
    many = index_tuples((1,) * 40 + (2,) + (1,) * 40)   # 81 cameras: numpy allows 64 dimensions
    assert many.shape == (2, 81) and many[:, 40].tolist() == [0, 1]
