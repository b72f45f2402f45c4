"""The label-free real takes (gamodel.bench.generalisation_real): every shared recording in every
rig, truth recomputed from the C3D files, the oracle, the cameras' view, the Plug-in Gait model."""

from __future__ import annotations

import functools
import json
from pathlib import Path

import numpy as np
import pytest

from gamodel.bench import generalisation_real as gr
from gamodel.data import oracle

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data"
needs_shared = pytest.mark.skipif(not (SHARED / "mocap").is_dir(), reason="../shared/data absent")


@pytest.fixture(scope="module")
def takes():
    return list(gr.real_takes(quick=True))


@functools.lru_cache(maxsize=None)
def c3d_points(file: str):
    """(labels without subject prefix, upper case; points (T, N, 3) m) read with ezc3d alone."""
    import ezc3d
    c = ezc3d.c3d(str(SHARED / file))
    point = c["parameters"]["POINT"]
    labels = [lab.split(":")[-1].strip().upper() for lab in point["LABELS"]["value"]]
    scale = {"mm": 1e-3, "m": 1.0}[point["UNITS"]["value"][0].strip()]
    return labels, c["data"]["points"][:3].transpose(2, 1, 0) * scale


def c3d_truth(rec, draw) -> np.ndarray:
    """(T, N, 3) m: the recording's labelled markers straight from ezc3d, in the model's marker
    order, turned Z up, rotated by the recorded heading and shifted by the recorded placement."""
    from gamodel.runtime.loader import load
    labels, points = c3d_points(rec.file)
    mapping = dict(rec.markers)
    idx = [labels.index(mapping.get(n, n).upper()) for n in load(rec.model).MARKER_NAMES]
    a, b = draw["frames"]
    X = points[a:b, idx]
    if rec.up == "y":
        X = np.stack([X[..., 0], -X[..., 2], X[..., 1]], axis=-1)
    t = np.radians(draw["placement"]["rotate_z_deg"])
    R = np.array([[np.cos(t), -np.sin(t), 0.0], [np.sin(t), np.cos(t), 0.0], [0.0, 0.0, 1.0]])
    return X @ R.T + np.asarray(draw["placement"]["shift"])


@needs_shared
def test_every_recording_has_a_quick_take_in_every_rig(takes):
    got = {(t.name, t.rig) for t in takes}
    want = {(r.name, rig) for r in gr.recordings() for rig in gr.RIGS}
    assert got == want and len(takes) == len(want)
    used = {r.file for r in gr.recordings()} | set(gr.SKIPPED)
    assert used == {f"mocap/{p.name}" for p in (SHARED / "mocap").glob("*.c3d")}
    for t in takes:
        assert t.case.n_frames == t.draw["frames"][1] - t.draw["frames"][0] <= gr.QUICK_FRAMES
        assert json.loads(json.dumps(t.draw)) == t.draw


@needs_shared
def test_truth_is_the_recording_under_the_recorded_heading_and_placement(takes):
    recs = {r.name: r for r in gr.recordings()}
    for t in takes:
        X = c3d_truth(recs[t.name], t.draw)
        assert t.case.markers_true.shape == X.shape
        assert np.allclose(t.case.markers_true, X, atol=1e-9, equal_nan=True), (t.name, t.rig)
        assert t.draw["placement"]["rotate_z_deg"] == t.draw["heading_deg"]


@needs_shared
def test_headings_are_random_and_shared_by_the_rigs(takes):
    by_name = {}
    for t in takes:
        by_name.setdefault(t.name, set()).add(t.draw["heading_deg"])
    assert all(len(h) == 1 for h in by_name.values())
    heads = np.array([h.pop() for h in by_name.values()])
    assert ((0 <= heads) & (heads < 360)).all()
    assert (np.minimum(heads, 360 - heads) > 10).sum() >= len(heads) // 2
    assert gr.heading_deg("x", seed=1) != gr.heading_deg("x", seed=0)


def oracle_bound_mm(case) -> float:
    """Twice the per-view error of the pixel noise at the farthest camera (mm): a few mm for a
    rig around a person, more for the ~9 m ring a 4 m walkway needs."""
    X = case.markers_true.reshape(-1, 3)
    mid = np.nanmean(X, axis=0)
    far = max(np.linalg.norm(c.centre - mid) / c.K[0, 0] for c in case.cams)
    return 2e3 * case.settings.noise_px * far


@needs_shared
def test_the_oracle_reconstructs_the_truth_to_a_few_mm(takes):
    for t in takes:
        res, N = t.case.result, len(t.case.names)
        orc = oracle.oracle_markers(t.case.cams, res.frame, res.camera, res.uv, res.label,
                                    t.case.n_frames, N)
        d = np.linalg.norm(orc.xyz - t.case.markers_true, axis=2) * 1e3
        ok, bound = np.isfinite(d), oracle_bound_mm(t.case)
        assert ok.mean() > 0.8 * np.isfinite(t.case.markers_true[..., 0]).mean(), (t.name, t.rig)
        assert np.median(d[ok]) < bound and np.percentile(d[ok], 90) < 2 * bound, (t.name, t.rig)
        assert bound < 15.0 and (bound < 5.0 or t.name == "bts_walk"), (t.name, t.rig, bound)


@needs_shared
def test_every_camera_sees_the_subject(takes):
    for t in takes:
        n = t.draw["n_frames"]
        assert set(t.draw["seen_frames"]) == {c.name for c in t.case.cams}
        assert min(t.draw["seen_frames"].values()) >= n // 2, (t.name, t.rig, t.draw["seen_frames"])
        assert t.draw["frames_seen_by_2"] >= 0.9 * n


@needs_shared
def test_qualisys_takes_sit_in_the_real_rig_and_rings_circle_the_subject(takes):
    from gamodel.bench.realdata import rig_centre
    for t in takes:
        X = t.case.markers_true.reshape(-1, 3)
        mid = (np.nanmin(X, axis=0) + np.nanmax(X, axis=0)) / 2
        centre = rig_centre(t.case.cams) if t.rig == "qualisys4" else t.draw["rig"]["look_at"]
        assert np.allclose(mid[:2], np.asarray(centre)[:2], atol=1e-6), (t.name, t.rig)
        assert len(t.case.cams) == {"ring3": 3, "ring4": 4, "ring8": 8, "qualisys4": 4}[t.rig]


@needs_shared
def test_plugin_gait_lower_loads_and_names_the_tennis_markers():
    from gamodel.data.render import load_recording
    from gamodel.runtime.loader import load
    mod = load("plugin_gait_lower")
    labels, points, _, _ = load_recording(SHARED / "mocap" / "ktk_tennis_serve.c3d")
    names = {lab.split(":")[-1] for lab in labels}
    assert set(mod.MARKER_NAMES) <= names and len(mod.MARKER_NAMES) == 16
    assert mod.N_PARAM > 3 * len(mod.MARKER_NAMES)
    from gamodel.data.render import resolve_label
    from gamodel.fitting.fit import fit_3d
    X = points[::55][:, [resolve_label(labels, n) for n in mod.MARKER_NAMES]]
    assert fit_3d(mod, X, loss="soft_l1", max_nfev=30).rms < 8.0  # mm, skin markers


def test_no_takes_without_the_shared_data(tmp_path, monkeypatch):
    monkeypatch.setattr(gr, "SHARED", tmp_path)
    assert list(gr.real_takes(quick=True)) == [] and gr._skipped() == {}
