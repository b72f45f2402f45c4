"""A user's model whose lengths are all observable (a marker on its origin) tracks and fits:
nothing to hold is an empty basis, not a crash (issue 15: lsq.union_directions)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from gamodel.fitting import fit, lsq

ROOT_MODEL = "gamodel/models/two_legs.yaml"


@pytest.fixture(scope="module")
def marked_origin(tmp_path_factory):
    """two_legs plus a marker on the origin (the proximal end of l_hip), loaded from its YAML."""
    from pathlib import Path

    import gamodel.runtime.loader as loader
    folder = tmp_path_factory.mktemp("marked")
    doc = yaml.safe_load((Path(__file__).resolve().parents[1] / ROOT_MODEL).read_text())
    doc["name"] = "legs_marked_origin"
    doc["markers"].insert(0, {"name": "mid_hip", "segment": "l_hip", "at": "proximal"})
    path = folder / "legs.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    mp = pytest.MonkeyPatch()
    mp.setenv("GAMODEL_CACHE", str(folder / "cache"))
    yield path, loader.load(path)
    mp.undo()


def test_union_of_empty_bases_is_empty():
    assert lsq.union_directions(np.zeros((5, 0)), np.zeros((5, 0))).shape == (5, 0)
    assert lsq.union_directions(None, np.zeros((5, 0))).shape == (5, 0)
    V = lsq.union_directions(np.zeros((3, 0)), np.eye(3)[:, :1], np.eye(3)[:, :1])
    assert V.shape == (3, 1)


def test_every_length_of_the_marked_model_is_observable(marked_origin):
    _, module = marked_origin
    assert fit.unobservable_params(fit.FastBackend(module)).shape == (module.N_PARAM, 0)


def test_track_through_the_cli_and_fit_3d_run_on_it(marked_origin, tmp_path):
    from gamodel import io
    from gamodel.cli import main
    from gamodel.data.sim.detections import default_rig, simulate_detections
    from gamodel.data.sim.motions import walking
    from gamodel.vision.camera import save_calibration
    path, module = marked_origin
    Q = walking(module, fps=60.0, duration=1.0)
    cams, _ = default_rig("walking", 3)
    res = simulate_detections(module, cams, Q, seed=1)
    save_calibration(tmp_path / "calib.toml", cams, {"adjusted": False, "error": 0.0})
    io.write_detections(tmp_path / "det.csv", io.Detections.from_arrays(
        res.frame, res.camera, res.uv, [c.name for c in cams], len(Q)))
    out = tmp_path / "run"
    code = main(["track", "--model", str(path), "--calib", str(tmp_path / "calib.toml"),
                 "--detections", str(tmp_path / "det.csv"), "--fps", "60", "--out", str(out),
                 "--quiet"])
    assert code == 0
    est = io.read_markers(out / "markers.csv")
    truth = module.markers_batch(Q)
    cols = [est.names.index(n) for n in module.MARKER_NAMES]
    err = np.linalg.norm(est.xyz[:, cols] - truth[est.frames], axis=2)
    assert np.nanmedian(err) < 0.02   # metres: tracked, not only not crashed
    X = truth[::6] + np.random.default_rng(0).normal(0, 0.001, truth[::6].shape)
    fitted = fit.fit_3d(fit.FastBackend(module), X, sigma=0.001)
    assert fitted.rms < 3.0 and np.allclose(fitted.p, module.DEFAULT_PARAMS, atol=0.01)
