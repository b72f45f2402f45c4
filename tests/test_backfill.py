"""Backfilling (gamodel.track.startup.backfill): the frames before a late first start-up and between a
loss and its re-initialisation are tracked backwards in time and recorded as BACKFILLED."""

from types import SimpleNamespace

import numpy as np
import pytest
from test_track_pipeline import _assoc_accuracy

from gamodel.data.sim.detections import simulate_case
from gamodel.track.startup import backfill
from gamodel.track.filters import dynamics
from gamodel.track.post.outputs import (
    BACKFILLED,
    LOST,
    REINIT,
    TRACKED,
    marker_positions,
    run_report,
    smooth,
)
from gamodel.track.startup.init import InitFailed
from gamodel.track.tracker import Tracker, TrackerConfig


@pytest.fixture(scope="module")
def walk():
    return simulate_case("walking", duration=2.0, seed=3)


def _late_initialiser(case, dets, refused):
    """A perfect initialiser (true state and velocity) that refuses windows starting at a frame
    in ``refused``."""
    qdot = np.gradient(case.Q_true, 1.0 / case.fps, axis=0)

    def initialise(module, cams, window, fps, fit_lengths=True):
        k = next(i for i in range(len(dets)) if dets[i] is window[0])
        if k in refused:
            raise InitFailed("not here")
        return SimpleNamespace(q=case.Q_true[k], qdot=qdot[k], p=module.DEFAULT_PARAMS,
                               frame_offset=0, residual_px=0.3, labels=None)

    return initialise


def _run(case, dets, refused=range(20), **cfg):
    tr = Tracker(case.module, case.cams, case.fps, TrackerConfig().replace(cfg),
                 initialiser=_late_initialiser(case, dets, refused))
    return tr, tr.run(dets)


def _rmse_mm(case, res, frames):
    err = 1000 * np.linalg.norm(marker_positions(case.module, res) - case.markers_true, axis=-1)
    return float(np.sqrt(np.mean(err[frames] ** 2)))


def test_reversed_model_is_the_forward_model():
    for origin in ("constant_velocity", "random_walk"):
        pm = dynamics.constant_velocity(np.full(6, 0.5), 60.0, origin=origin)
        d = backfill.reversal_signs(pm)
        # x_{k+1} = F x_k + G w_k  <=>  D x_k = F D x_{k+1} - F D G w_k, and -F D G = +-G
        # column by column (a symmetric noise), so the same F, Q run backwards on D x
        assert np.allclose((d[:, None] * pm.F) * d, np.linalg.inv(pm.F))
        FDG = pm.F @ (d[:, None] * pm.G)
        assert np.allclose(np.abs(FDG), np.abs(pm.G))
        assert np.allclose(FDG @ np.diag(pm.sigma_w**2) @ FDG.T, pm.Q)


@pytest.mark.parametrize("filt", ["ekf", "pf"])
def test_late_first_start_is_backfilled(walk, filt):
    dets = list(walk.detections)
    tr, res = _run(walk, dets, **{"filter.kind": filt, "filter.n_particles": 150, "seed": 2,
                                   "outputs.keep_covariances": filt == "ekf"})
    assert res.status[20] == REINIT and (res.status[:20] == BACKFILLED).all()
    assert (res.status[21:] == TRACKED).all() and not res.reinit_frames
    assert np.isfinite(res.x).all() and np.isfinite(res.std).all()
    bf, fw = np.arange(20), np.arange(20, len(dets))
    rmse_bf, rmse_fw = _rmse_mm(walk, res, bf), _rmse_mm(walk, res, fw)
    assert rmse_bf < min(2 * rmse_fw, 10.0)
    assert _assoc_accuracy(walk, res, bf) > 0.99
    rep = run_report(walk.module, res, {})
    assert rep["frames_backfilled"] == 20 and rep["backfilled_frames"] == [[0, 19]]
    assert rep["frames_tracked"] == len(dets) and rep["frames_lost"] == 0
    if filt == "ekf":  # the backfilled run is smoothed in its own (reversed) time order
        sm = smooth(res, tr.pm.F)
        assert _rmse_mm(walk, sm, bf) < 0.9 * rmse_bf
        assert _rmse_mm(walk, sm, fw) < 0.9 * rmse_fw


def test_reinitialisation_gap_is_backfilled(walk):
    dets = list(walk.detections)
    for k in range(40, 51):  # 11 frames without any detection, then a late re-start at 72
        dets[k] = [np.zeros((0, 2)) for _ in walk.cams]
    _, res = _run(walk, dets, refused=set(range(20)) | set(range(41, 70)), **{"loss.frames": 8,
                                                                       "startup.retry_frames": 3})
    s = res.reinit_frames[0]
    assert s == 72 and res.status[s] == REINIT
    # forward: tracked to 39, lost at 47 (40-47 blanked); the backward pass from 72 fills
    # 71..51, then loses itself in the blackout (50..43 bad) and blanks it
    assert (res.status[51:s] == BACKFILLED).all() and (res.status[40:51] == LOST).all()
    assert np.isnan(res.x[40:51]).all() and (res.assign[40:51] == -1).all()
    assert (res.status[:21] == BACKFILLED).all() and res.status[21] == REINIT  # retries 0, 3, ..
    bf = np.arange(51, s)
    assert _rmse_mm(walk, res, bf) < 10.0 and _assoc_accuracy(walk, res, bf) > 0.99


def test_start_lost_at_once_is_not_backfilled_from(walk):
    dets = list(walk.detections)
    for k in range(20, 30):  # the start-up at 20 is followed by 10 frames without detections
        dets[k] = [np.zeros((0, 2)) for _ in walk.cams]
    _, res = _run(walk, dets)
    assert [i["frame"] for i in res.init_info] == [20, 30] and res.reinit_frames == [30]
    # 20 was blanked with its bad run (lost at 29), so it starts no backward pass; the one from
    # 30 loses itself in 29..20 and never reaches 0..19
    assert (res.status[:30] == LOST).all() and (res.status[31:] == TRACKED).all()


def test_start_struggling_after_loss_frames_is_not_backfilled_from(walk):
    dets = list(walk.detections)
    for k in range(22, 41):  # 2 good frames after the start-up at 20, then 19 empty ones
        dets[k] = [np.zeros((0, 2)) for _ in walk.cams]
    _, res = _run(walk, dets, refused=set(range(20)) | set(range(32, 41)))
    assert [i["frame"] for i in res.init_info] == [20, 42]
    # at 29 (= 20 + loss_frames - 1) the track from 20 is in a bad run: no backward pass from
    # 20; the one from 42 fills 41 and loses itself in the empty frames
    assert (res.status[:20] == LOST).all() and (res.status[22:41] == LOST).all()
    assert res.status[41] == BACKFILLED and (res.status == BACKFILLED).sum() == 1


def test_backfill_off_keeps_the_forward_run(walk):
    dets = list(walk.detections)
    _, on = _run(walk, dets, **{"filter.kind": "pf", "filter.n_particles": 100, "seed": 4})
    _, off = _run(walk, dets, **{"filter.kind": "pf", "filter.n_particles": 100, "seed": 4,
                                 "startup.backfill": False})
    assert (off.status[:20] == LOST).all() and not (off.status == BACKFILLED).any()
    assert np.isnan(off.x[:20]).all() and (off.assign[:20] == -1).all()
    # the forward frames are the same with and without the backward pass (own random stream)
    assert np.array_equal(on.x[20:], off.x[20:]) and np.array_equal(on.assign[20:], off.assign[20:])
    assert np.array_equal(on.nis[20:], off.nis[20:])
    given = Tracker(walk.module, walk.cams, walk.fps).run(
        dets, init_state=(walk.Q_true[0], None))
    assert not (given.status == BACKFILLED).any()  # nothing before frame 0 to fill


def test_backfill_is_deterministic(walk):
    dets = list(walk.detections[:50])
    outs = [_run(walk, dets, **{"filter.kind": "pf", "filter.n_particles": 100, "seed": 7})[1] for _ in range(2)]
    a, b = outs
    assert (a.status[:20] == BACKFILLED).all()
    assert np.array_equal(a.x, b.x, equal_nan=True) and np.array_equal(a.assign, b.assign)
    assert np.array_equal(a.status, b.status)


def test_start_lost_before_it_is_proved_is_retracted_and_backfilled(walk):
    """A first start-up at a wrong pose that is lost within its probation leaves no frame: all
    of them are blanked, not only the bad run that declared the loss (the frames of that start
    are reported bad but for its third, so that run starts after it), the next start is
    backfilled down to frame 0 and the wrong start is marked retracted."""
    dets = list(walk.detections)
    qdot = np.gradient(walk.Q_true, 1.0 / walk.fps, axis=0)
    calls = []

    def initialise(module, cams, window, fps, fit_lengths=True):
        k = next(i for i in range(len(dets)) if dets[i] is window[0])
        calls.append(k)
        q = walk.Q_true[k].copy()
        if len(calls) == 1:
            q[:3] += 0.5  # origin half a metre off: every frame of this start is bad
        return SimpleNamespace(q=q, qdot=qdot[k], p=module.DEFAULT_PARAMS, frame_offset=0,
                               residual_px=0.3, labels=None)

    tr = Tracker(walk.module, walk.cams, walk.fps, TrackerConfig(), initialiser=initialise)
    step, seen = tr.step, []

    def step_one_good(d):
        assign, nis, bad = step(d)
        seen.append(bad)
        return assign, nis, bad if len(calls) > 1 else len(seen) != 3

    tr.step = step_one_good
    res = tr.run(dets)
    assert len(calls) >= 2 and res.init_info[0].get("retracted") is True
    s = res.init_info[-1]["frame"]
    assert not res.init_info[-1].get("retracted") and s >= tr.cfg.loss.frames
    assert (res.status[:s] == BACKFILLED).all(), res.status[:s]
    assert _rmse_mm(walk, res, np.arange(len(dets))) < 10.0
