"""The generalisation benchmark: its figures (silent failures, pooled errors), that it tracks as
the default ``gamodel track`` does, and that the oracle runs on the take's own detections."""

from __future__ import annotations

import numpy as np
import pytest

from gamodel.bench import generalisation as gen
from gamodel.bench import generalisation_metrics as gm


def _distances(per_frame_mm, n=4):
    """(T, n) distances whose frame RMS is per_frame_mm (NaN rows stay NaN)."""
    return np.repeat(np.asarray(per_frame_mm, float)[:, None], n, axis=1)


def test_frame_error_is_the_rms_over_the_markers_present():
    d = np.array([[3.0, 4.0, np.nan], [np.nan] * 3])
    err = gm.frame_error_mm(d)
    assert err[0] == pytest.approx(np.sqrt((9 + 16) / 2)) and np.isnan(err[1])


def test_silent_failures_are_bad_frames_the_tracker_vouched_for():
    d = _distances([10.0, 40.0, 50.0, np.nan, 20.0])
    status = np.array([0, 0, 3, 1, 1])           # tracked, tracked, backfilled, lost, lost
    d_orc = _distances([1.0, 1.0, 1.0, 1.0, 1.0])
    h = gm.health_figures(d, status, d_orc)
    assert h == {"bad frames": 2, "silent": 2, "flagged good": 2, "good frames": 3,
                 "uncertain": 0, "frames": 5}
    # an uncertain frame (status 4) is flagged, not vouched for: a bad one is not silent
    h = gm.health_figures(d, np.array([0, 4, 3, 1, 1]), d_orc)
    assert h["silent"] == 1 and h["uncertain"] == 1
    # a frame without an estimate that the oracle cannot reconstruct well is not a good one
    h = gm.health_figures(d, status, _distances([1.0, 1.0, 1.0, 99.0, 1.0]))
    assert h["flagged good"] == 1


def test_error_figures_count_coverage_over_the_true_positions():
    truth = np.zeros((2, 3, 3))
    truth[1, 2] = np.nan                           # a gap in the recording
    d = np.array([[1.0, 1.0, np.nan], [1.0, np.nan, np.nan]])
    f = gm.error_figures(d, truth)
    assert f["coverage"] == pytest.approx(3 / 5) and f["RMSE mm"] == pytest.approx(1.0)
    pooled = gm.pooled([d, d], [truth, truth])
    assert pooled["coverage"] == pytest.approx(3 / 5) and pooled["RMSE mm"] == pytest.approx(1.0)


def test_the_runs_use_the_default_track_options():
    from gamodel.commands import track as cmd
    from gamodel.track.config import TrackerConfig
    args = gen.track_args("two_legs", 60.0, "full")
    assert cmd.tracker_config(args).to_dict() == TrackerConfig().to_dict()
    assert cmd.refit_span(args, cmd.tracker_config(args)) == TrackerConfig().refit.span
    assert gen.track_args("two_legs", 60.0, "nn").association == "nn"


def test_the_aggregate_pools_and_sums_the_runs():
    rows = []
    for k, e in enumerate((2.0, 4.0)):
        d = _distances([e] * 10)
        rows.append({"kind": "draw", "set": "walking", "method": "full", "ratio": e / 2,
                     "_d": d, "_orc": _distances([2.0] * 10), "_truth": np.zeros((10, 4, 3)),
                     "assoc %": 100.0, "sustained": k, "lost": k, "bad frames": 0, "silent": 0,
                     "flagged good": 0, "frames": 10, "swaps": k, "frames/s": 100.0 * (k + 1)})
    agg = gen.aggregate(rows, "walking", "full")
    assert agg["RMSE mm"] == pytest.approx(np.sqrt((4 + 16) / 2))
    assert agg["ratio"] == pytest.approx(agg["RMSE mm"] / 2.0)
    assert (agg["fully tracked"], agg["lost"], agg["takes with sustained swaps"]) == (1, 1, 1)
    assert agg["ratio max"] == 2.0 and agg["frames/s"] == 150.0


def test_a_draw_is_tracked_and_compared_with_the_oracle_on_its_own_detections():
    from gamodel.runtime import loader
    from gamodel.vision.projection import project
    case = gen.draw_case("walking", seed=5, duration=1.0)
    module = loader.load(case.model)
    X_orc = gen.oracle_estimate(case, module.N_MARKER)
    res = case.result
    mine = res.label >= 0
    uv = np.array([project(X_orc[f, m][None], case.cams[c].packed())[0]
                   for f, c, m in zip(res.frame[mine], res.camera[mine], res.label[mine])])
    ok = np.isfinite(uv).all(axis=1)
    # the oracle's points reproject onto the take's labelled rows (within the drawn noise and
    # outliers): it triangulated these detections, not others
    assert ok.mean() > 0.8
    assert np.median(np.linalg.norm(uv[ok] - res.uv[mine][ok], axis=1)) < 3.0
    rows = gen.take_rows(module, case.model, case, {"kind": "draw", "set": "walking"})
    assert [r["method"] for r in rows] == ["full", "NN"]
    for r in rows:
        assert "error" in r or (r["frames"] == case.n_frames and r["oracle RMSE mm"] > 0)


def test_the_status_codes_are_the_trackers():
    from gamodel.track.post import outputs
    assert gm.VOUCHED == (outputs.TRACKED, outputs.REINIT, outputs.BACKFILLED)
    assert gm.LOST == outputs.LOST


def test_takes_run_on_a_local_cluster_come_back_in_the_jobs_order():
    pytest.importorskip("dask.distributed")
    jobs = [(sorted, ([3, 1, 2],)), (sorted, ([5, 4],)), (sorted, ([0],))]
    assert gen.run_tasks(jobs, 2, log=lambda _: None) == [1, 2, 3, 4, 5, 0]
    assert gen.run_tasks(jobs, 1, log=lambda _: None) == [1, 2, 3, 4, 5, 0]


def test_a_kept_take_is_read_back_not_run_again(tmp_path, monkeypatch):
    from gamodel.bench import generalisation_cache as cache
    monkeypatch.setenv("GAMODEL_BENCH_CACHE", str(tmp_path / "store"))
    calls = []

    def take(x):
        calls.append(x)
        return [{"x": x, "_d": np.arange(3.0)}]
    first = cache.cached(tmp_path, take, 7)
    again = cache.cached(tmp_path, take, 7)
    other = cache.cached(tmp_path, take, 8)
    assert calls == [7, 8] and np.array_equal(again[0]["_d"], first[0]["_d"])
    assert other[0]["x"] == 8
    cache.cached(None, take, 7)  # no store: always the call
    assert calls == [7, 8, 7]
    assert len(cache.fingerprint()) == 16 and cache.folder().name == cache.fingerprint()


def test_sets_a_cut_short_run_never_reached_still_have_their_rows():
    rows = [{"kind": "not run", "of": "real", "set": s, "take": f"{s} ring3"} for s in "ab"]
    agg = gen.aggregates(rows)
    assert [(r["set"], r["takes"], r["not run"]) for r in agg if r["method"] == "full"] == [
        ("a", 0, 1), ("b", 0, 1), ("all real", 0, 2)]
