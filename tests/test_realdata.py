"""Oracle baseline and real-data benchmark helpers (synthetic data; real data when ../shared exists)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gamodel.data import oracle, render
from gamodel.bench import realdata as rd
from gamodel.vision.camera import load_calibration, ring_rig
from gamodel.data.sim.detections import SimSettings

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
needs_shared = pytest.mark.skipif(not (SHARED / "mocap").is_dir(), reason="../shared/data absent")


def toy_case(T=30, **knobs):
    rng = np.random.default_rng(0)
    P = np.cumsum(rng.normal(0, 0.01, (T, 4, 3)), axis=0) + [[0, 0, 1.0], [0.2, 0, 1.0],
                                                              [0, 0.2, 0.5], [0.3, 0.3, 0.3]]
    s = SimSettings(**{"noise_px": 0.5, "p_detect": 0.8, "false_alarms": 1.0, **knobs})
    return render.render(("A", "B", "C", "D"), P, 100.0, [("A", "A"), ("B", "B"), ("C", "C")],
                         ring=3, clutter="rest", settings=s, seed=2)


def test_oracle_recovers_markers_from_true_labels_only():
    case = toy_case()
    res = case.result
    orc = oracle.oracle_markers(case.cams, res.frame, res.camera, res.uv, res.label, case.n_frames, 3)
    d = np.linalg.norm(orc.xyz - case.markers_true, axis=2) * 1e3
    ok = orc.views >= 2
    assert np.isfinite(d[ok]).all() and np.isnan(d[~ok]).all()
    assert np.sqrt(np.mean(d[ok] ** 2)) < 5.0 and orc.coverage == pytest.approx(ok.mean())
    assert np.nanmedian(orc.residual_px) < 1.0
    wrong = res.label.copy()
    wrong[wrong == 0] = 1  # give A's detections to B: B is then triangulated from a mix
    bad = oracle.oracle_markers(case.cams, res.frame, res.camera, res.uv, wrong, case.n_frames, 3)
    assert np.isnan(bad.xyz[:, 0]).all() and np.nanmedian(bad.residual_px[:, 1]) > 5.0


def test_oracle_folder_round_trip_matches_memory(tmp_path):
    case = toy_case()
    render.write_render(case, tmp_path / "case")
    written = oracle.write_oracle(tmp_path / "case", tmp_path / "orc")
    res = case.result
    mem = oracle.oracle_markers(case.cams, res.frame, res.camera, res.uv, res.label, case.n_frames, 3)
    assert np.allclose(written.xyz, mem.xyz, equal_nan=True, atol=1e-9)
    assert (tmp_path / "orc" / "markers.csv").is_file() and (tmp_path / "orc" / "associations.csv").is_file()


def test_assigned_rows_and_swaps_follow_the_assignment():
    case = toy_case(p_detect=1.0, false_alarms=0.0, merge_px=0.0)
    T, M = case.n_frames, len(case.cams)
    truth_assign = np.full((T, M, 3), -1)
    for t in range(T):
        for m in range(M):
            for k, lab in enumerate(case.result.labels[t][m]):
                if lab >= 0:
                    truth_assign[t, m, lab] = k
    f, c, uv, est = rd.assigned_rows(case, truth_assign)
    assert np.array_equal(est, case.result.label)
    assert rd.swaps(case, truth_assign, "ABC")[:2] == (0, 0)
    swapped = truth_assign.copy()
    swapped[5:10, 0, [0, 1]] = truth_assign[5:10, 0, [1, 0]]  # A <-> B in camera 0 for 5 frames
    n, sustained, right = rd.swaps(case, swapped, "ABC")
    assert n == 2 and sustained == 2 and right < 1.0


def test_error_stats_and_placement():
    truth = np.zeros((4, 2, 3))
    E = truth + [0.003, 0.0, 0.0]
    E[0, 0] = np.nan
    s = rd.error_stats(E, truth)
    assert s["coverage"] == pytest.approx(7 / 8) and s["rmse"] == pytest.approx(3.0)
    cams = ring_rig(4, 3.0, 2.0, (1.0, -0.5, 0.8))
    assert np.allclose(rd.rig_centre(cams), [1.0, -0.5, 0.8], atol=1e-9)
    walk = np.stack([np.c_[np.zeros(10), np.linspace(0, 2, 10), np.full(10, 1.0)]], axis=1)
    placed = rd.placement_for(cams, walk).apply(walk.reshape(-1, 3))
    assert np.ptp(placed[:, 1]) < 1e-9 and np.ptp(placed[:, 0]) == pytest.approx(2.0)
    assert np.allclose((placed.min(0) + placed.max(0))[:2] / 2, [1.0, -0.5])


@needs_shared
def test_real_rig_sees_the_placed_walk():
    trial = rd.TRIALS[0]
    labels, points, fps, up, pairs = rd.load_trial(trial)
    cams = load_calibration(SHARED / rd.RIG)
    W = render.to_world(rd.labelled(labels, points, pairs)[slice(*trial.frames[:2])], up)
    placed = rd.placement_for(cams, W).apply(W.reshape(-1, 3))
    seen = np.stack([c.visible(placed) for c in cams]).sum(axis=0)
    assert (seen >= 2).mean() > 0.99 and not (np.stack([c.visible(W.reshape(-1, 3)) for c in cams])
                                             .sum(axis=0) >= 2).mean() > 0.99




@needs_shared
def test_sternum_keeps_its_point_against_the_untracked_neighbours_in_the_real_rig():
    """Upper-limb trial in the real 4-camera rig, started from the labelled pose: STER is hidden
    in one camera while STERr (26 mm away, not tracked) is seen in all four. The paper's 2-D
    false alarms give STER STERr's views from the first frame (the thorax follows); with
    unmodelled 3D points the sternum keeps its own (gamodel.track.association.clutter3d)."""
    from gamodel.track.association.associator import Associator
    from gamodel.track.association.config import AssociationConfig
    from gamodel.track.post.outputs import marker_positions
    from gamodel.track.tracker import Tracker, TrackerConfig
    trial = next(t for t in rd.TRIALS if t.name == "vicon_upper_limb")
    module = rd.module_for(trial)
    data = rd.load_trial(trial)
    X = rd.labelled(data[0], data[1], data[4])
    sub = rd.fit_subject(module, render.to_world(X[0:580:20], data[3]))
    case = rd.render_trial(trial, data, "qualisys4", trial.frames)
    init = rd.start_state(module, case.markers_true, sub.p, case.fps)
    err = {}
    for rho in (0.0, 50.0):
        tr = Tracker(module, case.cams, case.fps, TrackerConfig().replace("startup.fit_lengths", False), p=sub.p,
                     associator=Associator(AssociationConfig.paper(pr_sigma_px=1.0, clutter_density=rho)))
        res = tr.run(case.detections[:60], n_frames=60, init_state=init)
        d = np.linalg.norm(marker_positions(module, res) - case.markers_true[:60], axis=2) * 1e3
        rms = np.sqrt(np.nanmean(d ** 2, axis=0))
        err[rho] = {n: float(rms[module.MARKER_NAMES.index(n)]) for n in ("STER", "XIPH")}
    # measured: STER 25.4 / XIPH 24.1 mm (paper's model) against 6.6 / 4.9 mm
    assert err[0.0]["STER"] > 15.0 and err[0.0]["XIPH"] > 15.0, err
    assert err[50.0]["STER"] < 9.0 and err[50.0]["XIPH"] < 8.0, err
