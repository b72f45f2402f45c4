"""The Pose2Sim reference: its axes undone, calibration subsets, and a run on JSON our writer made."""

from __future__ import annotations

import numpy as np
import pytest

from gamodel.bench import pose2sim_ref
from gamodel.data.sim import keypoint_truth as kt
from gamodel.data.sim.keypoint_noise import write_openpose_json
from gamodel.io.safeload import read_toml
from gamodel.vision.camera import look_at_camera, save_calibration

needs_pose2sim = pytest.mark.skipif(not pose2sim_ref.available(), reason="pose2sim not installed")


def _rig(n=4):
    ang = np.linspace(0, 2 * np.pi, n, endpoint=False) + 0.3
    return [look_at_camera(f"cam{i + 1:02d}", (4 * np.cos(a), 4 * np.sin(a), 1.6), (0, 0, 1.0),
                           size=(1280, 1024)) for i, a in enumerate(ang)]


def _body(T=40):
    """A made-up moving body in the joint set (shape only matters for triangulation)."""
    rng = np.random.default_rng(0)
    base = rng.uniform([-0.3, -0.3, 0.1], [0.3, 0.3, 1.6], (len(kt.JOINTS), 3))
    t = np.arange(T)[:, None, None] / 30.0
    return base[None] + 0.1 * np.sin(2 * np.pi * 0.5 * t + np.arange(3))


@needs_pose2sim
def test_axes_undo_pose2sims_own_permutation():
    import pandas as pd
    from Pose2Sim.common import zup2yup
    X = np.random.default_rng(1).normal(size=(5, 2, 3))
    df = pd.DataFrame(X.reshape(5, 6), columns=[f"{m}_{a}" for m in "ab" for a in "xyz"])
    back = pose2sim_ref.from_trc_axes(zup2yup(df).to_numpy().reshape(5, 2, 3))
    assert np.allclose(back, X)


def test_subset_calibration_keeps_the_named_tables(tmp_path):
    cams = _rig()
    save_calibration(tmp_path / "c.toml", cams)
    pose2sim_ref.subset_calibration(tmp_path / "c.toml", ["cam03", "cam01"], tmp_path / "s.toml")
    doc = read_toml(tmp_path / "s.toml")[1]
    assert [k for k in doc if k != "metadata"] == ["cam03", "cam01"]
    assert np.allclose(doc["cam03"]["rotation"], cams[2].rvec)
    with pytest.raises(ValueError, match="cam09"):
        pose2sim_ref.subset_calibration(tmp_path / "c.toml", ["cam09"], tmp_path / "x.toml")


@needs_pose2sim
def test_pose2sim_reads_our_json_and_triangulates_it(tmp_path):
    cams, X = _rig(), _body()
    save_calibration(tmp_path / "calib.toml", cams)
    uv, _ = kt.project_joints(cams, X)
    conf = np.where(np.isfinite(uv[..., 0]), 0.9, 0.0)
    slots = [kt.BODY_25B_INDEX[n] for n in kt.JOINTS]
    dirs = write_openpose_json(tmp_path / "json", uv, conf, [c.name for c in cams], slots,
                               kt.BODY_25B_SIZE)
    run = pose2sim_ref.run(dirs, tmp_path / "calib.toml", fps=30)
    idx = [run.names.index(n) for n in kt.JOINTS]
    err = np.linalg.norm(run.triangulated[:, idx] - X, axis=-1)
    assert np.nanmax(err) < 2e-3  # exact 2D in, exact 3D out (distortion-free cameras)
    assert np.isfinite(run.triangulated[:, idx]).all()
    # the face and toe keypoints were never detected: Pose2Sim has nothing there
    assert np.isnan(run.triangulated[:, run.names.index("Nose")]).all()
    filt = np.linalg.norm(run.filtered[:-1, idx] - X[:-1], axis=-1)
    assert np.nanmedian(filt) < 0.01
