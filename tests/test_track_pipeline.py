"""End-to-end tracking on short simulated takes: accuracy, smoother, PF limits, determinism,
track loss with re-initialisation, and a long run keeping P symmetric positive definite."""

from types import SimpleNamespace

import numpy as np
import pytest

from gamodel.data.sim.detections import simulate_case
from gamodel.track.association import associator as association
from gamodel.track.post.outputs import LOST, REINIT, marker_positions, smooth
from gamodel.track.filters.stage import frame_pairs
from gamodel.track.startup.init import InitFailed
from gamodel.track.tracker import Tracker, TrackerConfig


@pytest.fixture(scope="module")
def walk():
    return simulate_case("walking", duration=2.0, seed=3)


def _start(case):
    Q = case.Q_true
    return Q[0], np.gradient(Q, 1.0 / case.fps, axis=0)[0]


def _errors_mm(case, res):
    X = marker_positions(case.module, res)
    return 1000 * np.linalg.norm(X - case.markers_true, axis=-1)


def _assoc_accuracy(case, res, frames=None):
    """Fraction of true detections given the right marker (over ``frames``, default all)."""
    ok = tot = 0
    for k in range(len(case.labels)) if frames is None else frames:
        for m, lab in enumerate(case.labels[k]):
            got = np.full(len(lab), -1)
            a = res.assign[k, m]
            got[a[a >= 0]] = np.flatnonzero(a >= 0)
            ok += int((got[lab >= 0] == lab[lab >= 0]).sum())
            tot += int((lab >= 0).sum())
    return ok / tot


def _run(case, **cfg):
    tr = Tracker(case.module, case.cams, case.fps, TrackerConfig().replace(cfg))
    return tr, tr.run(case.detections, init_state=_start(case))


def test_frame_pairs_builds_rows_and_measurements():
    dets = [np.array([[1.0, 2.0], [3.0, 4.0]]), np.zeros((0, 2)), np.array([[5.0, 6.0]])]
    assign = np.array([[1, -1], [-1, -1], [-1, 0]])
    rows, z, pairs = frame_pairs(assign, dets)
    assert rows.tolist() == [0, 1, 10, 11]  # camera-major (M=3, N=2), u and v rows
    assert z.tolist() == [3.0, 4.0, 5.0, 6.0]
    assert pairs.tolist() == [[0, 0], [2, 1]]


def test_ekf_tracks_walking_and_smoother_lowers_error(walk):
    tr, res = _run(walk, **{"outputs.keep_covariances": True})
    err = _errors_mm(walk, res)
    rmse = np.sqrt(np.mean(err**2))
    assert rmse < 5.0 and not (res.status == LOST).any()
    assert _assoc_accuracy(walk, res) > 0.99
    sm = smooth(res, tr.pm.F)
    rmse_s = np.sqrt(np.mean(_errors_mm(walk, sm) ** 2))
    assert rmse_s < 0.9 * rmse
    assert set(res.timings) >= {"prediction", "occlusion", "association", "update"}


def test_pf_tracks_walking_within_limits(walk):
    tr, res = _run(walk, **{"filter.kind": "pf", "filter.n_particles": 200, "seed": 1})
    rmse = np.sqrt(np.mean(_errors_mm(walk, res) ** 2))
    assert rmse < 8.0 and not (res.status == LOST).any()
    lim = walk.module.LIMITS
    X = tr.stage.pf.X[:, : walk.module.N_STATE]
    assert np.all(X >= lim[:, 0]) and np.all(X <= lim[:, 1])


def test_same_seed_gives_identical_results(walk):
    short = [walk.detections[k] for k in range(30)]
    outs = []
    for _ in range(2):
        tr = Tracker(walk.module, walk.cams, walk.fps, TrackerConfig().replace(
            {"filter.kind": "pf", "filter.n_particles": 100, "seed": 5}))
        outs.append(tr.run(short, init_state=_start(walk)))
    assert np.array_equal(outs[0].x, outs[1].x) and np.array_equal(outs[0].assign, outs[1].assign)


def test_loss_is_detected_and_reinitialised(walk):
    dets = [list(d) for d in walk.detections]
    empty = [np.zeros((0, 2))] * len(walk.cams)
    for k in range(40, 70):  # a burst of 30 frames without any detection
        dets[k] = empty
    calls = []

    def initialiser(module, cams, window, fps, fit_lengths=True):
        calls.append(len(window))  # a fake initialiser that sees the truth, like a perfect one
        if all(len(d) == 0 for d in window[0]):
            raise InitFailed("no detections")
        k = next(i for i in range(len(dets)) if dets[i] is window[0])
        return SimpleNamespace(q=walk.Q_true[k], qdot=np.zeros(len(walk.Q_true[k])),
                               p=module.DEFAULT_PARAMS, frame_offset=0, residual_px=0.3, labels=None)

    cfg = TrackerConfig().replace({"loss.frames": 8, "startup.retry_frames": 3})
    tr = Tracker(walk.module, walk.cams, walk.fps, cfg, initialiser=initialiser)
    res = tr.run(dets, init_state=_start(walk))
    assert res.reinit_frames and 48 <= res.reinit_frames[0] <= 75
    assert (res.status[45:65] == LOST).all() and res.status[res.reinit_frames[0]] == REINIT
    err = _errors_mm(walk, res)
    assert np.sqrt(np.mean(err[90:] ** 2)) < 5.0  # tracking again after the re-start


class _StillSubject:
    """Detections of a still subject generated on demand: noise, clutter, and every 500 frames
    a 50-frame stretch with 30 % of the markers missed."""

    def __init__(self, y_true, sizes, n_frames, seed=0):
        self.y, self.sizes, self.n_frames, self.seed = y_true, sizes, n_frames, seed

    def __getitem__(self, k):
        # the same frame each time it is read (the health flags read frames again after the run)
        rng = np.random.default_rng((self.seed, int(k)))
        pd = 0.7 if k % 500 < 50 else 0.95
        out = []
        for m, y in enumerate(self.y):
            d = np.vstack([y[rng.random(len(y)) < pd], rng.random((1, 2)) * self.sizes[m]])
            out.append(d + 0.5 * rng.standard_normal(d.shape))
        return out


def test_long_run_keeps_P_symmetric_positive_definite():
    case = simulate_case("tap_dance", duration=0.2, seed=2)
    mod, cams = case.module, case.cams
    def no_occlusion(centres, markers, rod_a, rod_b, radii, exclude, pd0):
        return np.full((len(centres), len(markers)), pd0)

    tr = Tracker(mod, cams, case.fps, TrackerConfig(), occlusion=no_occlusion,
                 associator=association.NearestNeighbourAssociator())
    y_true, _ = mod.measure(case.Q_true[0], cams)
    dets = _StillSubject(y_true.reshape(len(cams), mod.N_MARKER, 2), [c.size for c in cams], 10000)
    checked = []

    def check(k, T):
        if k % 2500 == 2499:
            P = tr.stage.P
            checked.append(bool(np.array_equal(P, P.T) and np.linalg.eigvalsh(P).min() > 0))

    res = tr.run(dets, init_state=(case.Q_true[0], None), progress=check)
    assert checked == [True] * 4
    assert np.isfinite(res.x).all() and not (res.status == LOST).any()
    err = np.linalg.norm(mod.markers(tr.stage.x[: mod.N_STATE]) - case.markers_true[0], axis=-1)
    assert err.max() < 0.01


def test_random_walk_origin_state_layout():
    case = simulate_case("tap_dance", duration=1.0, seed=1)
    tr = Tracker(case.module, case.cams, case.fps, TrackerConfig().replace("motion.origin", "random_walk"))
    res = tr.run(case.detections, init_state=_start(case))
    assert res.x.shape == (len(case.Q_true), 2 * case.module.N_STATE - 3)
    assert np.sqrt(np.mean(_errors_mm(case, res) ** 2)) < 5.0


def test_association_rows_table_and_lists_agree(walk):
    from gamodel import io
    from gamodel.track.post.outputs import TrackResult, association_rows

    fr, cam, uv = [], [], []
    for k, per in enumerate(walk.detections[:20]):
        for m, d in enumerate(per):
            fr += [k] * len(d)
            cam += [m] * len(d)
            uv.append(d)
    det = io.Detections.from_arrays(fr, cam, np.vstack(uv), [c.name for c in walk.cams], 20)
    rng = np.random.default_rng(0)
    assign = np.full((20, len(walk.cams), 8), -1)
    for k in range(20):
        for m in range(len(walk.cams)):
            perm = rng.permutation(len(det.get(k, m)))[:8]
            assign[k, m, : len(perm)] = perm
    res = TrackResult(np.arange(20), None, None, assign, None, None, None)
    names = list(walk.module.MARKER_NAMES)
    a = association_rows(res, det, det.cameras, names)
    b = association_rows(res, [det.per_camera(k) for k in range(20)], det.cameras, names)
    assert all(np.array_equal(np.asarray(x), np.asarray(y)) for x, y in zip(a, b))
    assert sum(1 for n in a[3] if n) == int((assign >= 0).sum())
