"""The detector-like keypoint error model: its statistics (seeded) and its writers read back."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from gamodel.data.sim.keypoint_noise import (
    KeypointNoise,
    apply,
    apply_detailed,
    sigma_for_depth,
    write_long_csv,
    write_openpose_json,
)
from gamodel.errors import InputError

PAIRS = [(0, 1), (2, 3)]


def _scene(F=600, K=6, depths=(2.0, 4.0, 6.0, 8.0), seed=1):
    rng = np.random.default_rng(seed)
    C = len(depths)
    uv = rng.uniform(100, 900, (F, C, K, 2))
    depth = np.broadcast_to(np.array(depths)[None, :, None], (F, C, K)).copy()
    return uv, depth


def test_error_grows_with_distance_and_matches_sigma():
    uv, depth = _scene()
    s = KeypointNoise(outlier_rate=0.0, drop_rate=0.0, flip_rate=0.0)
    r = apply_detailed(uv, depth, PAIRS, np.random.default_rng(3), s)
    # per-axis RMS of (detection - truth) per camera, against the stated sigma at that depth
    rms = np.sqrt(np.nanmean((r.uv - uv) ** 2, axis=(0, 2, 3)))
    want = sigma_for_depth(np.array([2.0, 4.0, 6.0, 8.0]), s)
    assert np.allclose(want, [3.0, 3 + 7 / 3, 3 + 14 / 3, 10.0])
    assert np.allclose(rms, want, rtol=0.05)
    assert np.all(np.diff(rms) > 0)


def test_flips_drops_outliers_at_their_rates():
    uv, depth = _scene(F=2000)
    s = KeypointNoise(flip_rate=0.05, drop_rate=0.04, outlier_rate=0.03)
    r = apply_detailed(uv, depth, PAIRS, np.random.default_rng(4), s)
    pair_flipped = r.flipped[:, :, [0, 2]]  # one entry per (frame, camera, pair)
    # runs of 4 overlap a little: the realised fraction is 1 - exp(-rate) or so, below the rate
    assert 0.8 * s.flip_rate < pair_flipped.mean() < 1.05 * s.flip_rate
    assert not r.flipped[:, :, 4:].any()  # keypoints outside the pairs never flip
    assert 0.8 * s.drop_rate < r.dropped.mean() < 1.05 * s.drop_rate
    assert abs(r.outlier.mean() - s.outlier_rate) < 0.004
    # a flipped keypoint sits at its partner's noisy position; runs last flip_frames frames
    f, c = np.argwhere(r.flipped[:, :, 0] & ~r.dropped[:, :, 0] & ~r.dropped[:, :, 1])[0]
    assert np.linalg.norm(r.uv[f, c, 0] - uv[f, c, 1]) < 80
    starts = np.diff(pair_flipped.astype(int), axis=0) == 1
    lengths = pair_flipped.sum() / max(starts.sum(), 1)
    assert 3.0 < lengths <= s.flip_frames + 0.5


def test_dropped_are_missing_and_confidence_falls_with_error():
    uv, depth = _scene()
    r = apply_detailed(uv, depth, PAIRS, np.random.default_rng(5), KeypointNoise(flip_rate=0.0))
    assert np.isnan(r.uv[r.dropped]).all() and (r.conf[r.dropped] == 0).all()
    ok = ~r.dropped
    err, conf = r.error_px[ok], r.conf[ok]
    assert np.corrcoef(err, conf)[0, 1] < -0.6
    assert conf[err < 5].mean() > conf[(err > 10) & (err < 20)].mean() > conf[err > 25].mean()
    assert conf.min() >= 0.05 and conf.max() <= 1.0


def test_invisible_stay_missing_and_second_person_in_some_cameras():
    uv, depth = _scene(F=50)
    uv[:, 0, 2] = np.nan
    uv3, conf, extra = apply(uv, depth, PAIRS, np.random.default_rng(6),
                             KeypointNoise(extra_camera_rate=0.5))
    assert np.isnan(uv3[:, 0, 2]).all() and (conf[:, 0, 2] == 0).all()
    shown = np.isfinite(extra[..., 0]).any(axis=(0, 2, 3))
    assert shown.sum() == 2 and extra.shape == (50, 4, 1, 6, 3)
    # the default second body is the subject 30 frames later, shifted 150 px in the image
    c = int(np.argmax(shown))
    d = np.linalg.norm(extra[:-30, c, 0, :, :2] - uv[30:, c], axis=-1)
    assert 100 < np.nanmedian(d) < 200


def test_same_seed_same_take():
    uv, depth = _scene(F=40)
    a = apply(uv, depth, PAIRS, np.random.default_rng(9))
    b = apply(uv, depth, PAIRS, np.random.default_rng(9))
    for x, y in zip(a, b):
        assert np.array_equal(x, y, equal_nan=True)


@pytest.mark.parametrize("kwargs", [{"flip_rate": 1.5}, {"drop_frames": 0},
                                    {"depth_near_m": 9.0}])
def test_bad_settings_name_the_knob(kwargs):
    uv, depth = _scene(F=5)
    with pytest.raises(InputError, match="keypoint noise"):
        apply(uv, depth, PAIRS, np.random.default_rng(0), KeypointNoise(**kwargs))


def test_bad_shapes_and_pairs():
    uv, depth = _scene(F=5)
    with pytest.raises(InputError, match="depth"):
        apply(uv, depth[..., :3], PAIRS, np.random.default_rng(0))
    with pytest.raises(InputError, match="pairs"):
        apply(uv, depth, [(0, 9)], np.random.default_rng(0))


def _noisy_take():
    uv, depth = _scene(F=6)
    return apply_detailed(uv, depth, PAIRS, np.random.default_rng(2),
                          KeypointNoise(drop_rate=0.2, extra_camera_rate=0.5))


def test_long_csv_round_trip(tmp_path):
    r, names, cams = _noisy_take(), list("abcdef"), ["c1", "c2", "c3", "c4"]
    path = tmp_path / "k.csv"
    write_long_csv(path, r.uv, r.conf, names, cams, r.extra, r.subject_slot)
    rows = list(csv.DictReader(path.open()))
    assert list(rows[0]) == ["frame", "camera", "keypoint", "u", "v", "confidence", "person"]
    n_extra = int(np.isfinite(r.extra[..., 0]).sum())
    assert len(rows) == int((r.conf > 0).sum()) + n_extra
    f, c, k = np.argwhere(r.conf > 0)[3]
    hits = [w for w in rows if (int(w["frame"]), w["camera"], w["keypoint"]) == (f, cams[c], names[k])]
    assert any(abs(float(w["u"]) - r.uv[f, c, k, 0]) < 1e-3 for w in hits)


def test_openpose_json_subject_at_its_slot(tmp_path):
    r, cams = _noisy_take(), ["c1", "c2", "c3", "c4"]
    slots = [0, 1, 2, 3, 4, 18]  # where the six keypoints sit in a 25-keypoint layout
    dirs = write_openpose_json(tmp_path, r.uv, r.conf, cams, slots, 25, r.extra, r.subject_slot)
    assert [d.name for d in dirs] == [f"{c}_json" for c in cams]
    for c in range(4):
        for f in range(6):
            doc = json.loads((dirs[c] / f"{cams[c]}_{f:012d}_keypoints.json").read_text())
            people = [np.reshape(p["pose_keypoints_2d"], (25, 3)) for p in doc["people"]]
            has_extra = np.isfinite(r.extra[f, c, 0, :, 0]).any()
            assert len(people) == 1 + has_extra
            me = people[r.subject_slot[f, c]]
            seen = r.conf[f, c] > 0
            assert np.allclose(me[slots][seen, :2], r.uv[f, c][seen], atol=1e-3)
            assert (me[slots][~seen] == 0).all() and (me[[5, 6, 24]] == 0).all()


def _subject_of(kp, r):
    """The subject's (T, C, K, 2) from a reader's (T, C, P, K, 2), by the writer's slots."""
    T, C = r.subject_slot.shape
    return kp.uv[np.arange(T)[:, None], np.arange(C)[None, :], r.subject_slot]


def test_the_core_reader_reads_both_writers(tmp_path):
    readers = pytest.importorskip("gamodel.markerless.readers")
    r, names, cams = _noisy_take(), ["LHip", "RHip", "LKnee", "RKnee", "LAnkle", "Neck"], \
        ["c1", "c2", "c3", "c4"]
    layout = pytest.importorskip("gamodel.markerless.layouts").BODY_25B
    slots = [layout.index(n) for n in names]
    write_long_csv(tmp_path / "k.csv", r.uv, r.conf, names, cams, r.extra, r.subject_slot)
    write_openpose_json(tmp_path / "json", r.uv, r.conf, cams, slots, 25, r.extra, r.subject_slot)
    from_csv = readers.read_keypoints(tmp_path / "k.csv", names)
    from_json = readers.read_keypoints(tmp_path / "json", layout)
    assert from_csv.cameras == tuple(cams) and from_json.cameras == tuple(cams)
    seen = r.conf > 0
    assert np.allclose(_subject_of(from_csv, r)[seen], r.uv[seen], atol=1e-3)
    got = _subject_of(from_json, r)[:, :, slots]
    assert np.allclose(got[seen], r.uv[seen], atol=1e-3) and np.isnan(got[~seen]).all()
