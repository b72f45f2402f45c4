"""The per-frame health flags (gamodel.track.post.flags, issue 15 section 3) on real simulated
takes: a body the cameras stop seeing is flagged, never reported as tracked; a take tracked
right is (almost) never flagged; the flags reach markers.csv, state.csv and report.json."""

import numpy as np
import pytest

from gamodel import io
from gamodel.bench import generalisation_metrics as gm
from gamodel.data.sim.detections import simulate_case
from gamodel.track.post import flags, health, outputs
from gamodel.track.post.outputs import LOST, UNCERTAIN, marker_positions
from gamodel.track.tracker import Tracker

BAD_MM = 30.0


@pytest.fixture(scope="module")
def walk():
    return simulate_case("walking", duration=2.0, seed=1)


def _run(case, dets=None, **cfg):
    tr = Tracker(case.module, case.cams, case.fps)
    if cfg:
        tr = Tracker(case.module, case.cams, case.fps, tr.cfg.replace(cfg))
    Q = case.Q_true
    start = (Q[0], np.gradient(Q, 1.0 / case.fps, axis=0)[0])
    return tr, tr.run(dets if dets is not None else case.detections, init_state=start)


def _frame_error_mm(case, res):
    return gm.frame_error_mm(1e3 * np.linalg.norm(marker_positions(case.module, res)
                                                   - case.markers_true, axis=-1))


def _blind(case, lo, hi, keep_camera=0):
    """The take's detections with every camera but ``keep_camera`` seeing nothing in [lo, hi)."""
    out = []
    for k in range(len(case.Q_true)):
        per = [np.asarray(d) for d in case.detections[k]]
        if lo <= k < hi:
            per = [d if m == keep_camera else d[:0] for m, d in enumerate(per)]
        out.append(per)
    return out


def test_a_take_tracked_right_is_vouched_for(walk):
    _, res = _run(walk)
    err = _frame_error_mm(walk, res)
    assert np.nanmax(err) < BAD_MM
    flagged = ~np.isin(res.status, gm.VOUCHED)
    assert flagged.mean() <= 0.02, np.flatnonzero(flagged)


def test_a_body_two_cameras_stop_seeing_is_never_reported_tracked(walk):
    """Cameras 1 and 2 see nothing for frames 40-89: camera 0 alone cannot hold the depth, the
    estimate drifts; every frame off by more than 30 mm is flagged (uncertain or lost), and the
    frames where most predicted markers found no detection are lost (no estimate)."""
    _, res = _run(walk, _blind(walk, 40, 90))
    err = _frame_error_mm(walk, res)
    bad = np.isfinite(err) & (err > BAD_MM)
    assert not (bad & np.isin(res.status, gm.VOUCHED)).any(), np.flatnonzero(bad)
    assert (res.status[45:85] == LOST).mean() > 0.9
    assert not np.isfinite(res.x[res.status == LOST]).any()
    assert (res.status[:35] != LOST).all()


def test_a_lost_run_re_initialises_from_the_detections(walk):
    """The blind frames are declared lost by the health evidence (not only by missing
    detections: camera 0 still assigns some) and the tracker starts again from the detections
    once the cameras see the body: the frames after are tracked (within 30 mm or flagged)."""
    _, res = _run(walk, _blind(walk, 30, 60))
    assert (res.status[35:55] == LOST).all()
    assert res.reinit_frames and 40 <= res.reinit_frames[-1] < 100
    err = _frame_error_mm(walk, res)
    after = slice(res.reinit_frames[-1] + 5, len(err))
    assert (err[after] < BAD_MM).mean() > 0.9 and (res.status[after] != LOST).mean() > 0.9
    bad = np.isfinite(err) & (err > BAD_MM)
    assert not (bad & np.isin(res.status, gm.VOUCHED)).any(), np.flatnonzero(bad)


def test_trailing_lost_needs_most_predicted_markers_missing():
    F = np.zeros((20, flags.N_FEATURES))
    F[:, flags.EXPECTED], F[:, flags.FOUND] = 20, 18
    assert not flags.trailing_lost(F, 15, 0)
    F[10:, flags.FOUND] = 2
    assert flags.trailing_lost(F, 19, 0)
    F[:, flags.FOUND] = 18
    F[4:11, flags.FOUND] = 0  # before the start-up at 12: not its evidence
    assert flags.trailing_lost(F, 12, 0) and not flags.trailing_lost(F, 12, 12)


def test_uncertain_is_flagged_not_vouched():
    d = np.full((4, 2), 50.0)  # every frame 50 mm off
    status = np.array([outputs.TRACKED, UNCERTAIN, LOST, outputs.BACKFILLED])
    fig = gm.health_figures(d, status, d)
    assert fig["bad frames"] == 4 and fig["silent"] == 2 and fig["uncertain"] == 1


def test_flags_reach_the_run_files(walk, tmp_path):
    tr, res = _run(walk, _blind(walk, 40, 90))
    report = outputs.run_report(walk.module, res, {})
    report["health"] = health.summary(res)
    outputs.write_run(tmp_path, walk.module, tr.pm, res, walk.detections,
                      [c.name for c in walk.cams], report)
    words = outputs.health_words(res.status)
    text = (tmp_path / "markers.csv").read_text().splitlines()
    assert text[0].endswith(",health") and text[1].split(",")[-1] == words[0]
    assert io.read_markers(tmp_path / "markers.csv").xyz.shape[0] == len(res.status)
    st = io.read_states(tmp_path / "state.csv")
    assert "health" not in st.names and st.std is not None
    rows = (tmp_path / "state.csv").read_text().splitlines()[1:]
    assert [r.rsplit(",", 1)[1] for r in rows] == list(words)
    counts = io.read_json(tmp_path / "report.json")["health"]["frames"]
    assert counts == {w: int((words == w).sum()) for w in ("tracked", "uncertain", "lost")}
    assert counts["lost"] > 30


def test_evaluate_counts_silent_frames(walk, tmp_path):
    from gamodel.evaluation.evaluate import health_stats
    err = np.zeros((4, 2))
    err[2:] = 40.0
    words = {0: "tracked", 1: "uncertain", 2: "tracked", 3: "lost"}
    out = health_stats(err, np.arange(4), words)
    assert out == {"bad_frames": 2, "silent_frames": 1, "flagged_good_frames": 1,
                   "frames_uncertain": 1}


def test_persistent_leftovers_and_an_always_unseen_marker_are_the_takes_baseline():
    """A real lab's take: markers the model leaves out (consistent leftovers every frame) and one
    marker hidden all take long are its baseline, not a failure; a rise above them still is."""
    from gamodel.track.post.flags import levels
    T = 200
    R = np.zeros((T, 5))
    R[:, 0], R[:, 1], R[:, 2], R[:, 3], R[:, 4] = 0.12, 0.8, 1.1, 3.0, 1.0
    assert (levels(R) == 0).all()
    up = R.copy()
    up[100:120, 1] = 1.2   # more leftovers than the take's own
    up[150:160, 4] = 2.0   # a second marker unseen
    lv = levels(up)
    assert (lv[100:120] == 1).all() and (lv[150:160] == 1).all()
    assert (np.delete(lv, np.r_[100:120, 150:160]) == 0).all()
    clean = R.copy()
    clean[:, 1], clean[:, 4] = 0.0, 0.0
    clean[50:60, 4] = 1.0  # a take whose markers are all seen: one unseen marker is a flag
    assert (levels(clean)[50:60] == 1).all() and levels(clean)[:50].max() == 0


def test_a_marker_without_detections_is_named_not_vouched_silently():
    """A marker that found no detection in most tracked frames (its offset wrong for the
    subject) is named in the health summary and its warnings, whatever the frame flags say."""
    from types import SimpleNamespace
    T, M, N = 50, 3, 4
    assign = np.zeros((T, M, N), dtype=np.int64)
    assign[:, :, 2] = -1            # marker 2 never assigned
    assign[:20, :, 3] = -1          # marker 3 assigned in 30 of 50 frames: fine
    status = np.zeros(T, dtype=np.int8)
    res = SimpleNamespace(assign=assign, status=status, frames=np.arange(T),
                          nis=np.ones(T))
    h = health.summary(res, names=["A", "B", "C", "D"])
    assert h["unassigned_markers"] == {"C": 0.0}
    assert any(w.startswith("marker C had a detection in only 0%") for w in h["warnings"])
    assert health.summary(res)["unassigned_markers"] == {}  # without names: nothing to name
