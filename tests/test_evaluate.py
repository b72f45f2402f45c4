"""Evaluation metrics on hand-built truth / estimate folders with known answers."""

import numpy as np
import pytest

from gamodel.evaluation import evaluate
from gamodel import io


def _write(tmp_path, truth_xyz, est_xyz, truth_assoc, est_assoc, fps=123.0):
    t, e = tmp_path / "truth", tmp_path / "est"
    t.mkdir(), e.mkdir()
    names = ["a", "b"]
    frames = np.arange(len(truth_xyz))
    io.write_markers(t / "truth.csv", frames, names, truth_xyz)
    io.write_markers(e / "markers.csv", frames, names, est_xyz)
    io.write_associations(t / "truth_assoc.csv", *zip(*truth_assoc))
    io.write_associations(e / "associations.csv", *zip(*est_assoc))
    io.write_json(e / "report.json", {"fps": fps, "reinitialised_frames": [3]})
    return t, e


def test_marker_error_statistics_and_coverage(tmp_path):
    truth = np.zeros((4, 2, 3))
    est = truth.copy()
    est[:, 0, 0] = [0.001, 0.002, 0.003, 0.004]  # 1..4 mm on marker a
    est[3, 1] = np.nan  # one missing estimate
    assoc = [(0, "c1", 0, "a")]
    t, e = _write(tmp_path, truth, est, assoc, assoc)
    m = evaluate.evaluate(t, e)
    errs = np.array([1, 2, 3, 4, 0, 0, 0])
    assert m["rmse_mm"] == pytest.approx(np.sqrt(np.mean(errs**2)))
    assert m["median_mm"] == pytest.approx(1.0)
    assert m["max_mm"] == pytest.approx(4.0)
    assert m["coverage"] == pytest.approx(7 / 8)
    assert m["fps"] == 123.0 and m["reinitialised_frames"] == [3]


def test_association_accuracy_false_alarms_and_swaps(tmp_path):
    truth = np.zeros((6, 2, 3))
    ta, ea = [], []
    for f in range(6):
        ta += [(f, "c1", 0, "a"), (f, "c1", 1, "b"), (f, "c1", 2, "")]
        if 1 <= f <= 3:  # a and b swapped for three frames
            ea += [(f, "c1", 0, "b"), (f, "c1", 1, "a"), (f, "c1", 2, "")]
        elif f == 5:  # a missed, the false alarm taken as a
            ea += [(f, "c1", 0, ""), (f, "c1", 1, "b"), (f, "c1", 2, "a")]
        else:
            ea += [(f, "c1", 0, "a"), (f, "c1", 1, "b"), (f, "c1", 2, "")]
    t, e = _write(tmp_path, truth, truth, ta, ea)
    m = evaluate.evaluate(t, e)
    assert m["true_detections"] == 12 and m["false_alarms"] == 6
    assert m["association_accuracy"] == pytest.approx(5 / 12)
    assert m["missed_fraction"] == pytest.approx(1 / 12)
    assert m["false_alarms_accepted"] == pytest.approx(1 / 6)
    assert m["swaps"] == 2 and m["swap_max_frames"] == 3 and m["swaps_over_2_frames"] == 2
    table = evaluate.format_table(m)
    assert "association accuracy" in table and "41.667 %" in table


def test_swap_runs_split_on_gaps():
    frames = np.array([0, 1, 2, 5, 6, 9])
    true = np.array(["a"] * 6, dtype=object)
    est = np.array(["b", "b", "a", "b", "b", "b"], dtype=object)
    assert evaluate.swap_runs(frames, ["c"] * 6, true, est) == [2, 2, 1]
