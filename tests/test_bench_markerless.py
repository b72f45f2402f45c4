"""The markerless benchmark's measures on cases with known answers, its targets, and a small run."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gamodel.bench import markerless_metrics as mm
from gamodel.bench import markerless_runs as runs
from gamodel.bench.markerless_targets import target_lines
from gamodel.data.sim.keypoint_noise import write_openpose_json
from gamodel.vision.camera import look_at_camera

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
NAMES = ("A", "B", "C")
BONES = (("A", "B"), ("B", "C"))


def _rigid(T=50, seed=0):
    """A rigid 3-point body turning and moving: every bone keeps its length."""
    from scipy.spatial.transform import Rotation
    body = np.array([[0.0, 0.0, 0.0], [0.4, 0.0, 0.0], [0.4, 0.3, 0.0]])
    R = Rotation.random(T, random_state=seed).as_matrix()
    return np.einsum("tij,kj->tki", R, body) + np.linspace(0, 1, T)[:, None, None]


def test_bone_cv_rigid_is_zero_and_known_otherwise():
    X = _rigid()
    assert mm.bone_cv(X, NAMES, BONES) < 1e-12
    Y = X.copy()
    Y[::2, 1] = Y[::2, 0] + [1.0, 0, 0]
    Y[1::2, 1] = Y[1::2, 0] + [3.0, 0, 0]
    L = mm.bone_lengths(Y, NAMES, BONES[:1])
    assert np.allclose(L[:2, 0], [1.0, 3.0])
    assert np.isclose(mm.bone_cv(Y, NAMES, BONES[:1]), 0.5)  # lengths 1, 3: std 1 / mean 2


def test_complete_rmse_agreement():
    X = _rigid(T=10)
    Y = X + np.array([0.003, 0.004, 0.0])
    Y[2, 1] = np.nan
    assert mm.complete(Y) == 0.9
    assert np.isclose(mm.rmse_mm(Y, X), 5.0)
    assert np.isclose(mm.agreement_mm(Y, X), 5.0)
    assert np.isnan(mm.rmse_mm(np.full_like(X, np.nan), X))


def test_reprojection_nearest_person_and_confidence():
    cam = look_at_camera("c", (4.0, 0.0, 1.0), (0.0, 0.0, 1.0))
    X = _rigid(T=6) + [0, 0, 1.0]
    uv = cam.project(X.reshape(-1, 3)).reshape(6, 1, 1, 3, 2)
    subject = uv + np.array([3.0, 4.0])  # 5 px off
    bystander = uv + 300.0
    people = np.concatenate([bystander, subject], axis=2)  # (T, C, P, K, 2), subject second
    conf = np.ones(people.shape[:-1])
    assert np.allclose(mm.reprojection_px(X, [cam], people, conf), (5.0, 5.0))
    # the subject's first keypoint unsure: not counted, and the bystander's never is
    conf[:, :, 1, 0] = 0.1
    assert np.allclose(mm.reprojection_px(X, [cam], people, conf), (5.0, 5.0))
    # one keypoint of the subject 45 px off in one frame: the mean shows it, the median not
    people[0, 0, 1, 2] += [27.0, 36.0]
    mean, med = mm.reprojection_px(X, [cam], people, conf)
    assert med == pytest.approx(5.0) and mean == pytest.approx((11 * 5.0 + 50.0) / 12, rel=0.03)
    assert all(np.isnan(mm.reprojection_px(np.full_like(X, np.nan), [cam], people, conf)))


def test_openpose_people_read_back(tmp_path):
    rng = np.random.default_rng(0)
    uv = rng.uniform(0, 900, (4, 2, 3, 2))
    conf = rng.uniform(0.4, 1.0, (4, 2, 3))
    conf[1, 0, 2] = 0.0
    extra = np.full((4, 2, 1, 3, 3), np.nan)
    extra[:, 1, 0] = np.concatenate([uv[:, 1] + 50, conf[:, 1, :, None]], axis=-1)
    dirs = write_openpose_json(tmp_path, uv, conf, ["a", "b"], [0, 2, 4], 5, extra)
    got_uv, got_conf = mm.read_openpose_people(dirs, 5)
    assert got_uv.shape == (4, 2, 2, 5, 2)
    assert np.allclose(got_conf[:, 0, 0][:, [0, 2, 4]], conf[:, 0], atol=1e-4)
    assert np.allclose(got_uv[:, 0, 0][:, [0, 2, 4]][conf[:, 0] > 0], uv[:, 0][conf[:, 0] > 0],
                       atol=1e-3)
    assert np.isnan(got_uv[1, 0, 0, 4]).all() and np.isnan(got_uv[:, 0, 1]).all()
    assert np.allclose(got_uv[:, 1, 1][:, [0, 2, 4]], uv[:, 1] + 50, atol=1e-3)


def _rows(g_cv, p_cv, g_rmse=None, p_rmse=None):
    return [{"section": "x (4 cams)", "item": "gamodel", "bone CV %": g_cv, "RMSE mm": g_rmse},
            {"section": "x (4 cams)", "item": "Pose2Sim", "bone CV %": p_cv, "RMSE mm": p_rmse}]


def test_targets_met_not_met_not_measured():
    lines = target_lines(_rows(0.2, 3.0, 7.0, 10.0))
    assert lines[0].startswith("MET") and lines[1].startswith("MET")
    lines = target_lines(_rows(0.5, 3.0, 9.0, 10.0))
    assert lines[0].startswith("NOT MET") and lines[1].startswith("NOT MET")
    lines = target_lines(_rows(None, 3.0))
    assert all(line.startswith("NOT MEASURED") for line in lines)
    two = [{**r, "section": "x (2 cams)", "complete %": c} for r, c in zip(_rows(0.2, 3.0, 70.0, 50.0),
                                                                          (90.0, 40.0))]
    line = target_lines(two)[1]
    assert line.startswith("MET") and line.endswith("(RMSE mm: gamodel 70, Pose2Sim 50)")


def test_gamodel_without_the_core_says_so():
    err = "gamodel: error: unrecognized arguments: --keypoints x --layout body_25b"
    assert runs._why(err) == "not run: core not landed (gamodel track has no --keypoints)"
    assert runs._why("gamodel track: error: x.json: bad").startswith("FAILED: ")


@pytest.mark.skipif(not (SHARED / "mocap").is_dir(), reason="../shared/data absent")
def test_quick_truth_take_end_to_end(monkeypatch):
    from gamodel.bench import markerless, markerless_truth, pose2sim_ref
    monkeypatch.setattr(markerless_truth, "QUICK_FRAMES", 30)
    monkeypatch.setattr(pose2sim_ref, "available", lambda: False)  # the row without pose2sim
    rows = markerless.truth_rows("tennis_serve", quick=True)
    by = {(r["section"], r["item"]): r for r in rows}
    assert by[("tennis_serve (4 cams)", "truth joint centres")]["RMSE mm"] == 0.0
    assert by[("tennis_serve (4 cams)", "Pose2Sim")]["note"] == "not run: pose2sim not installed"
    assert "RMSE mm" not in by[("tennis_serve (2 cams)", "Pose2Sim")]
    g = by[("tennis_serve (4 cams)", "gamodel")]
    assert "RMSE mm" in g, g.get("note")
    assert 0 < g["RMSE mm"] < 100 and g["complete %"] > 50  # a tracked body, not a wild one


def test_docs_page_is_what_the_json_gives():
    from gamodel.bench import docs, markerless_docs
    if not (docs.DATA / "bench_markerless.json").is_file():
        pytest.skip("docs/data/bench_markerless.json not recorded yet")
    text = markerless_docs.PAGE.read_text(encoding="utf-8")
    assert markerless_docs.render(text, docs.Data()) == text
    for name in markerless_docs.SECTIONS:
        assert f"<!-- bench:{name} -->" in text
    # no measured-looking figure typed outside the generated sections
    import re
    figure = r"\b(\d+\.\d+|\d{2,}) ?(mm|px)\b"  # 12 mm, 4.5 px (not the "vs 4 mm" column name)
    assert not re.search(figure, docs.outside(text).replace("3-10 px", ""))


def test_docs_tables_render_from_rows(tmp_path):
    import json

    from gamodel.bench import docs, markerless_docs
    rows = [{"section": "S00 balancing (real, 4 cams)", "item": "gamodel", "reproj px": 12.5},
            {"section": "tennis_serve (4 cams)", "item": "Pose2Sim", "RMSE mm": 9.0}]
    (tmp_path / "bench_markerless.json").write_text(json.dumps({"rows": rows}))
    data = docs.Data(tmp_path)
    assert "| gamodel | 12.5 |" in markerless_docs.real_table(data)
    assert "| tennis_serve (4 cams) | Pose2Sim | 9 |" in markerless_docs.truth_table(data)
    page = "a\n<!-- bench:markerless.real -->\nold\n<!-- /bench -->\nb\n"
    assert "old" not in markerless_docs.render(page, data) and "12.5" in markerless_docs.render(page, data)
