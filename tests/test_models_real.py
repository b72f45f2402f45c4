"""The real marker-set models: they load, generate, have well-posed parameters, and fit real data."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gamodel.data import render
from gamodel.fitting import fit
from gamodel.kinematics.parse import load_model
from gamodel.kinematics.spec import available_models, standard_model_path
from gamodel.runtime import loader as model

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
needs_shared = pytest.mark.skipif(not (SHARED / "mocap").is_dir(), reason="../shared/data absent")
REAL = {"hdm05_lower": ("mocap/HDM05_mm_01-02_03_locomotion.c3d", (3240, 3990, 75), "z", ()),
        "vicon_upper_limb": ("mocap/ezc3d_Vicon_upperlimb.c3d", (0, 580, 58), "z", ()),
        "bts_davis_lower": ("mocap/BTS_gait_walk.c3d", (360, 600, 12), "y", "bts"),
        "cluster_lower": ("mocap/c3dorg_Sample01_Eb015pi_walk.c3d", (0, 450, 45), "z", ())}


@pytest.fixture(scope="module", params=sorted(REAL))
def generated(request):
    return request.param, model.load(standard_model_path(request.param))


def test_real_models_are_packaged_and_estimate_offsets(generated):
    name, mod = generated
    spec = load_model(name)
    assert name in available_models() and mod.MARKER_NAMES == spec.marker_names
    assert all(any(m.offset[i].estimate for i in range(3)) for m in spec.markers)
    segs_with_markers = {m.segment for m in spec.markers}
    assert any(sum(m.segment == s for m in spec.markers) >= 2 for s in segs_with_markers)
    assert mod.N_PARAM == len(spec.param_names) > 3 * len(spec.markers)


def test_generated_params_jacobian_matches_finite_differences(generated):
    _, mod = generated
    rng = np.random.default_rng(1)
    q = np.clip(rng.normal(0, 0.3, mod.N_STATE), *np.asarray(mod.LIMITS).T)
    p = np.asarray(mod.DEFAULT_PARAMS, float)
    J = mod.params_jacobian(q, p)
    for j in rng.choice(mod.N_PARAM, 5, replace=False):
        dp = np.zeros_like(p)
        dp[j] = 1e-6
        fd = (mod.markers(q, p + dp) - mod.markers(q, p - dp)) / 2e-6
        assert np.allclose(J[:, :, j], fd, atol=1e-6)


@needs_shared
def test_real_models_fit_their_trials_with_small_residuals(generated):
    name, mod = generated
    path, (a, b, s), up, mapping = REAL[name]
    labels, points, _, up = render.load_recording(SHARED / path, up)
    pairs = _pairs(name, mapping, mod)
    X = render.to_world(points[a:b:s][:, [render.resolve_label(labels, lab) for _, lab in pairs]], up)
    res = fit.fit_3d(mod, X, loss="soft_l1", max_nfev=40)
    assert res.rms < 8.0, res.per_marker
    assert np.nanmax(res.per_marker) < 15.0, dict(zip(mod.MARKER_NAMES, res.per_marker.round(1)))


def _pairs(name, mapping, mod):
    if mapping == "bts":
        from gamodel.bench.realdata import BTS_LABELS
        return [(n, BTS_LABELS[n]) for n in mod.MARKER_NAMES]
    return [(n, n) for n in mod.MARKER_NAMES]


@needs_shared
def test_fit_model_command_fits_each_real_model(generated, tmp_path, capsys):
    import re

    from gamodel.cli import main
    name, mod = generated
    path, (a, b, _), _, mapping = REAL[name]
    extra = []
    if mapping == "bts":
        extra = ["--map", ",".join(f"{n}={lab}" for n, lab in _pairs(name, mapping, mod))]
    out = tmp_path / "subject.yaml"
    rc = main(["fit-model", "--model", name, "--c3d", str(SHARED / path), "--frames", f"{a}:{b}",
               "--max-frames", "20", "--out", str(out), *extra])
    text = capsys.readouterr()
    rms = float(re.search(r"RMS residual ([0-9.]+) mm", text.out + text.err).group(1))
    assert rc == 0 and rms < 8.0
    assert load_model(out).marker_names == mod.MARKER_NAMES
