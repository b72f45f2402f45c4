"""The consensus path (many cameras): its scoring is the tables', its best hypotheses the
exhaustive search's where that is small, and more cameras never make the association worse."""

import numpy as np
import pytest

from gamodel.bench.association import _Predictor, _truth
from gamodel.data.sim.detections import simulate_case
from gamodel.track.association import consensus
from gamodel.track.association.associator import Associator
from gamodel.track.association.config import AssociationConfig
from gamodel.track.association.consensus_frame import Frame, dets, score
from gamodel.track.association.gating import dense_grid
from gamodel.vision.triangulate import TupleScorer

FORCED = {"exhaustive_limit": 0}        # every frame on the consensus path
EXHAUSTIVE = {"consensus": False}       # the tables (and the Murty path above their cap)


def _take(cameras: int, frames: int = 40, sigma_q: float = 0.01, seed: int = 0):
    """(associate() inputs per frame, true assignments, noise px) of simulated walking."""
    case = simulate_case("walking", cameras=cameras, frames=frames, seed=seed)
    pred = _Predictor(case.module, case.cams, sigma_q, np.random.default_rng(seed + 1))
    sizes = np.array([c.size for c in case.cams], dtype=float)
    inputs = [pred(q) + (case.detections[t], pred.packed, sizes) for t, q in enumerate(case.Q_true)]
    truths = [_truth(case.labels[t], case.module.N_MARKER) for t in range(frames)]
    return inputs, truths, case.module.MEASUREMENT_NOISE_PX


def _best(config, inputs):
    A = Associator(config)
    return [A.associate(*a)[0] for a in inputs]


def _rates(hyps, truths):
    """(true detections given the right marker, given a wrong marker), fractions."""
    right = sum(int(((h.assign == t) & (t >= 0)).sum()) for h, t in zip(hyps, truths))
    wrong = sum(int(((h.assign != t) & (t >= 0) & (h.assign >= 0)).sum())
                for h, t in zip(hyps, truths))
    n = sum(int((t >= 0).sum()) for t in truths)
    return right / n, wrong / n


@pytest.fixture(scope="module")
def four():
    return _take(4, frames=40, sigma_q=0.03)


@pytest.mark.parametrize("config", [AssociationConfig(), AssociationConfig.paper()],
                         ids=["tracker", "paper"])
def test_agrees_with_the_exhaustive_tables_where_small(four, config):
    inputs, _, noise = four
    config = config.for_model(noise)
    new = _best(config.__class__(**{**config.__dict__, **FORCED}), inputs)
    old = _best(config.__class__(**{**config.__dict__, **EXHAUSTIVE}), inputs)
    same = [np.array_equal(a.assign, b.assign) for a, b in zip(new, old)]
    assert np.mean(same) >= 0.97
    # the same hypothesis costs the same: the consensus path scores with the tables' terms
    scores = [(a.log_score, b.log_score) for a, b, s in zip(new, old, same) if s]
    a, b = np.array(scores).T
    assert np.allclose(a - a[0], b - b[0], atol=1e-6)


def test_scores_are_the_tuple_scorers(four):
    inputs, _, _ = four
    cfg = AssociationConfig(pr_sigma_px=0.5)
    uv, S, pd, valid, d, cams, sizes = inputs[5]
    rig = TupleScorer.rig(cams)
    frame = Frame(dense_grid(uv, S, d, cfg.gate_prob, valid), pd, valid, rig, sizes, cfg)
    opt = consensus.neighbours(consensus.centre(frame)[0], frame.det.shape[2])
    tup = dets(frame, opt)
    views = tup >= 0
    ok = (views.sum(axis=2) >= 2) & (np.take_along_axis(frame.cost.transpose(1, 0, 2)[:, None],
                                                        opt[..., None], 3)[..., 0] < np.inf).all(2)
    log_pr, scale = score(frame, opt)
    ref = TupleScorer(d, rig).consistency(tup[ok], views[ok], range(len(d)), 0.5)
    assert ok.sum() > 20
    np.testing.assert_allclose(log_pr[ok], ref[0], rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(scale[ok], ref[1], rtol=1e-9)


def test_tuples_grow_linearly_in_cameras():
    for M, J in ((3, 2), (12, 2), (40, 3)):
        opt = np.zeros((5, M), dtype=int)
        out = consensus.neighbours(opt, J)
        assert out.shape == (5, 2 + M * (J - 1), M)
        # every neighbour differs from the centre in exactly one camera, all distinct
        diff = (out[:, 1:-1] != opt[:, None]).sum(axis=2)
        assert (diff == 1).all()
        assert len({tuple(r) for r in out[0, :-1]}) == out.shape[1] - 1


def test_more_cameras_never_worse():
    """On the same motion and seed with loose predictions, 12 and 24 cameras (the consensus
    path) give no detection to a wrong marker more often than 3 (the exhaustive tables), and
    associate as many detections right as the exhaustive tables do on the 12-camera take."""
    rates, exhaustive = {}, None
    for M in (3, 12, 24):
        inputs, truths, noise = _take(M, frames=30, sigma_q=0.03)
        cfg = AssociationConfig().for_model(noise)
        rates[M] = _rates(_best(cfg, inputs), truths)
        if M == 12:
            exhaustive = _rates(_best(cfg.__class__(**{**cfg.__dict__, **EXHAUSTIVE}), inputs),
                                truths)
    assert rates[12][1] <= rates[3][1] and rates[24][1] <= rates[3][1]
    assert rates[12][0] >= exhaustive[0] - 0.001 and rates[12][0] > 0.99
    assert rates[24][0] > 0.99


def test_default_uses_consensus_only_above_the_limit(four):
    uv, S, _, valid, d, _, _ = four[0][0]
    grid = dense_grid(uv, S, d, 0.9999, valid)
    J = 1 + int(grid.inside.sum(axis=2).max())
    assert consensus.applies(grid, J ** 4 - 1) and not consensus.applies(grid, J ** 4)


def _synthetic(rng, cams, X, noise_px=0.5, pred_sigma=0.004, size=(1280, 1024)):
    """associate() inputs and the true assignment (M, N) for points X (N, 3) seen by packed
    cameras: every marker detected, one false alarm per camera, shuffled."""
    from gamodel.vision.projection import project, project_jacobian
    M, N = len(cams), len(X)
    dets, truth, uv_pred, S = [], np.full((M, N), -1), [], []
    Xp = X + rng.normal(0, pred_sigma, X.shape)
    for m, cam in enumerate(cams):
        pts = np.concatenate([project(X, cam) + rng.normal(0, noise_px, (N, 2)),
                              rng.uniform([0, 0], size, (1, 2))])
        perm = rng.permutation(len(pts))
        dets.append(pts[perm])
        truth[m] = np.argsort(perm)[:N]
        u, J = project_jacobian(Xp, cam)
        uv_pred.append(u)
        S.append((2 * pred_sigma) ** 2 * J @ J.transpose(0, 2, 1) + noise_px ** 2 * np.eye(2))
    args = (np.array(uv_pred), np.array(S), np.full((M, N), 0.95), np.ones((M, N), bool), dets,
            cams, np.tile(size, (M, 1)))
    return args, truth


@pytest.mark.parametrize("distort", [False, True])
def test_agrees_with_the_fast_tables_on_distorted_eight_camera_rigs(distort):
    """8 cameras, 2^8 tuples per marker: the exhaustive fast path is exact and small."""
    from gamodel.vision.camera import Camera, pack_cameras, ring_rig
    cams = ring_rig(8, 4.0, 2.0, look_at=(0, 0, 1), size=(1280, 1024))
    if distort:
        cams = [Camera(c.name, c.size, c.K, [-0.1, 0.02, 0.0005, -0.0005, 0.0], c.rvec, c.tvec)
                for c in cams]
    packed, rng = pack_cameras(cams), np.random.default_rng(3)
    cfg = AssociationConfig(pr_sigma_px=0.5)
    new, old = Associator(cfg, **FORCED), Associator(cfg, **EXHAUSTIVE)
    for _ in range(15):
        X = rng.uniform([-0.25, -0.3, 0.1], [0.25, 0.3, 1.1], (8, 3))
        args, truth = _synthetic(rng, packed, X)
        a, b = new.associate(*args)[0], old.associate(*args)[0]
        assert np.array_equal(a.assign, b.assign) and np.array_equal(a.assign, truth)
        assert a.log_score == pytest.approx(b.log_score, abs=1e-6)


@pytest.mark.parametrize("changes", [{"use_pr": False}, {"p_absent": 0.0, "clutter_density": 0.0},
                                     {"n_best": 1}], ids=["no P_R", "paper", "n_best 1"])
def test_empty_cameras_and_unseen_markers(changes):
    """A camera with no detection, a marker valid nowhere: the consensus path agrees with the
    exact fast tables (8 cameras) and gives the unseen marker nothing."""
    from gamodel.vision.camera import pack_cameras, ring_rig
    packed = pack_cameras(ring_rig(8, 4.0, 2.0, look_at=(0, 0, 1), size=(1280, 1024)))
    rng = np.random.default_rng(5)
    cfg = AssociationConfig(pr_sigma_px=0.5, **changes)
    for _ in range(6):
        X = rng.uniform([-0.25, -0.3, 0.1], [0.25, 0.3, 1.1], (6, 3))
        (uv, S, pd, valid, dets, cams, sizes), _ = _synthetic(rng, packed, X)
        dets[2] = np.zeros((0, 2))
        valid[:, 4] = False
        args = (uv, S, pd, valid, dets, cams, sizes)
        a = Associator(cfg, **FORCED).associate(*args)
        b = Associator(cfg, **EXHAUSTIVE).associate(*args)
        assert np.array_equal(a[0].assign, b[0].assign)
        assert (a[0].assign[:, 4] == -1).all() and (a[0].assign[2] == -1).all()
        assert len(a) <= cfg.n_best and abs(sum(h.prob for h in a) - 1.0) < 1e-9


def test_never_costlier_than_the_capped_search_at_twelve_cameras():
    """Golf (two arms, hands together) seen by 12 cameras with loose predictions: the
    exhaustive tables exceed their cap there (the Murty and beam path); the consensus path's
    best hypothesis never costs more than that search's (it re-centres where a neighbour beats
    its centre: two poorly triangulating views once made two right views look expensive)."""
    case = simulate_case("golf", cameras=12, frames=40, seed=0)
    pred = _Predictor(case.module, case.cams, 0.03, np.random.default_rng(1))
    sizes = np.array([c.size for c in case.cams], dtype=float)
    inputs = [pred(q) + (case.detections[t], pred.packed, sizes) for t, q in enumerate(case.Q_true)]
    cfg = AssociationConfig().for_model(case.module.MEASUREMENT_NOISE_PX)
    new, old = _best(cfg, inputs), _best(cfg.__class__(**{**cfg.__dict__, **EXHAUSTIVE}), inputs)
    gain = np.array([a.log_score - b.log_score for a, b in zip(new, old)])
    assert gain.min() > -1e-6


def test_distinct_tuples_without_integer_keys_where_they_would_overflow():
    """24 cameras x 7 hypotheses: a key space of 7**24 x N markers does not fit int64 (it raised
    OverflowError); the row-unique path must give what the key path gives on a small rig."""
    from gamodel.track.association.blocks import _distinct_rows, _distinct_tuples
    rng = np.random.default_rng(5)
    N, B = 6, 7
    A = [rng.integers(-1, 4, size=(B, N)) for _ in range(24)]
    combos = rng.integers(0, B, size=(50, 24))
    n_u, tuples, inv = _distinct_tuples(combos, A, list(range(24)))
    assert inv.shape == (50, N) and len(n_u) == len(tuples)
    for c in range(0, 50, 7):  # every (combo, marker) maps to the tuple it receives
        for n in range(N):
            want = [A[m][combos[c, m], n] for m in range(24)]
            assert n_u[inv[c, n]] == n and list(tuples[inv[c, n]]) == want
    small = list(range(3))
    firsts = [np.argmax(A[m][:, None, :] == A[m][None, :, :], axis=1) for m in small]
    by_key = _distinct_tuples(combos[:, :3], A, small)
    by_rows = _distinct_rows(combos[:, :3], A, small, firsts)
    for (n_a, t_a, i_a), (n_b, t_b, i_b) in [(by_key, by_rows)]:  # the same sets, any order
        assert len(n_a) == len(n_b)
        np.testing.assert_array_equal(n_a[i_a], n_b[i_b])
        np.testing.assert_array_equal(t_a[i_a], t_b[i_b])
