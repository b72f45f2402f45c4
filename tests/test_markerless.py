"""Markerless input, the parts: layouts against Pose2Sim's skeletons, the three readers on files
written here by other means (json, pandas), their one-line errors, the keypoint associator's
person choice, flip test and gate on a hand-made frame."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from gamodel.errors import InputError
from gamodel.markerless import layouts
from gamodel.markerless.frames import KeypointFrames, LabelledPoints, match_cameras
from gamodel.markerless.readers import read_keypoints
from gamodel.track.association.keypoints import ConfidenceNoise, KeypointAssociator
from gamodel.vision.camera import look_at_camera

NAMES = layouts.keypoint_names("body_25b")


@pytest.mark.parametrize("layout", ["BODY_25B", "BODY_25", "HALPE_26", "COCO_17"])
def test_layouts_give_pose2sim_ids(layout):
    """Every keypoint of Pose2Sim's skeleton sits at its id in our layout (the independent
    reference: Pose2Sim's own skeletons.py)."""
    skeletons = pytest.importorskip("Pose2Sim.skeletons")
    anytree = pytest.importorskip("anytree")
    nodes = [n for n in anytree.PreOrderIter(getattr(skeletons, layout)) if n.id is not None]
    names = layouts.keypoint_names(layout.lower())
    assert len(nodes) >= 13
    assert all(names[n.id] == n.name for n in nodes), [(n.id, n.name) for n in nodes]


def test_symmetric_pairs_and_unknown_layout():
    pairs = layouts.symmetric_pairs(NAMES)
    assert (NAMES.index("LHip"), NAMES.index("RHip")) in pairs and len(pairs) == 11
    with pytest.raises(InputError, match="--layout must be one of"):
        layouts.keypoint_names("mpii")


def _truth(rng, T=3, M=2, P=2):
    uv = rng.uniform(0, 1000, size=(T, M, P, len(NAMES), 2))
    conf = rng.uniform(0.1, 1.0, size=(T, M, P, len(NAMES)))
    conf[0, 0, 0, 3] = 0.0  # a missing keypoint
    return uv, conf


def test_openpose_folders_read_back(tmp_path):
    rng = np.random.default_rng(1)
    uv, conf = _truth(rng)
    for m in range(2):
        d = tmp_path / f"cam{m + 1:02d}_json"
        d.mkdir()
        for t in range(3):
            people = [{"person_id": [-1], "pose_keypoints_2d": np.concatenate(
                [uv[t, m, p], conf[t, m, p, :, None]], axis=1).ravel().tolist()} for p in range(2)]
            (d / f"x.{t:04d}.json").write_text(json.dumps({"version": 1.3, "people": people}))
    k = read_keypoints(tmp_path, NAMES)
    assert k.cameras == ("cam01", "cam02") and k.uv.shape == (3, 2, 2, 25, 2)
    assert np.isnan(k.uv[0, 0, 0, 3]).all() and k.conf[0, 0, 0, 3] == 0
    ok = conf > 0
    np.testing.assert_allclose(k.uv[ok], uv[ok])
    np.testing.assert_allclose(k.conf, conf)


def test_long_csv_reads_back(tmp_path):
    rows = [(0, "c1", "LHip", 10.0, 20.0, 0.9), (0, "c2", "LHip", 11.0, 21.0, 0.8),
            (2, "c1", "Nose", 5.0, 6.0, 0.5)]
    path = tmp_path / "kp.csv"
    pd.DataFrame(rows, columns=["frame", "camera", "keypoint", "u", "v", "confidence"]).to_csv(
        path, index=False)
    k = read_keypoints(path, NAMES)
    assert k.n_frames == 3 and k.cameras == ("c1", "c2")
    np.testing.assert_allclose(k.uv[0, 1, 0, NAMES.index("LHip")], [11.0, 21.0])
    assert k.conf[2, 0, 0, 0] == 0.5 and (k.conf[1] == 0).all()


def test_long_csv_people_without_a_person_column_and_bad_rows(tmp_path):
    """Two rows for one frame, camera and keypoint without a person column are two people (in
    row order), never the last silently replacing the first; a repeated person row, a person or
    a frame out of range are one-line errors."""
    cols = ["frame", "camera", "keypoint", "u", "v", "confidence"]
    rows = [(0, "c1", "LHip", 10.0, 20.0, 0.9), (0, "c1", "LHip", 400.0, 300.0, 0.7),
            (0, "c1", "Nose", 5.0, 6.0, 0.5)]
    path = tmp_path / "kp.csv"
    pd.DataFrame(rows, columns=cols).to_csv(path, index=False)
    k = read_keypoints(path, NAMES)
    hip = NAMES.index("LHip")
    np.testing.assert_allclose(k.uv[0, 0, :2, hip], [[10.0, 20.0], [400.0, 300.0]])
    pd.DataFrame([r + (0,) for r in rows[:2]], columns=cols + ["person"]).to_csv(path, index=False)
    with pytest.raises(InputError, match=r"kp.csv:3: repeats the frame, camera, person"):
        read_keypoints(path, NAMES)
    pd.DataFrame([rows[0] + (-1,)], columns=cols + ["person"]).to_csv(path, index=False)
    with pytest.raises(InputError, match=r"kp.csv: person must be integers in 0..99"):
        read_keypoints(path, NAMES)
    pd.DataFrame([(10**12,) + rows[0][1:]], columns=cols).to_csv(path, index=False)
    with pytest.raises(InputError, match=r"kp.csv: frame must be integers in 0..1000000"):
        read_keypoints(path, NAMES)


def test_deeplabcut_csv_reads_back(tmp_path):
    """A DeepLabCut table written by pandas with DLC's three header rows, one per camera."""
    rng = np.random.default_rng(2)
    parts = ["LHip", "LKnee", "Nose"]
    cols = pd.MultiIndex.from_product([["DLC_resnet50"], parts, ["x", "y", "likelihood"]],
                                      names=["scorer", "bodyparts", "coords"])
    values = rng.uniform(0.2, 500, size=(4, 9))
    values[:, 2::3] = rng.uniform(0.2, 1.0, size=(4, 3))
    for cam in ("camA", "camB"):
        pd.DataFrame(values, columns=cols).to_csv(tmp_path / f"{cam}.csv")
    k = read_keypoints(tmp_path, NAMES)
    assert k.cameras == ("camA", "camB") and k.uv.shape[:2] == (4, 2)
    np.testing.assert_allclose(k.uv[:, 1, 0, NAMES.index("LKnee")], values[:, 3:5])
    np.testing.assert_allclose(k.conf[:, 0, 0, NAMES.index("Nose")], values[:, 8])
    assert (k.conf[:, :, 0, NAMES.index("RHip")] == 0).all()


def test_reader_errors_are_one_line(tmp_path):
    d = tmp_path / "cam1_json"
    d.mkdir()
    (d / "f0.json").write_text(json.dumps({"people": [{"pose_keypoints_2d": [1, 2, 3]}]}))
    with pytest.raises(InputError, match=r"f0.json: people\[0\].pose_keypoints_2d expected 75"):
        read_keypoints(tmp_path, NAMES)
    bad = tmp_path / "bad.csv"
    bad.write_text("frame,camera,keypoint,u,v,confidence\n0,c1,Elbow,1,2,0.5\n")
    with pytest.raises(InputError, match=r"bad.csv:2: keypoint 'Elbow' is not in the layout"):
        read_keypoints(bad, NAMES)
    bad.write_text("frame,camera,u,v\n0,c1,1,2\n")
    with pytest.raises(InputError, match=r"needs the columns .* \(missing keypoint,confidence\)"):
        read_keypoints(bad, NAMES)
    h5 = tmp_path / "dlc"
    h5.mkdir()
    (h5 / "cam1.h5").write_bytes(b"")
    try:
        import tables  # noqa: F401
    except ImportError:
        with pytest.raises(InputError, match="cam1.h5: reading DeepLabCut HDF5 needs the 'tables'"):
            read_keypoints(h5, NAMES)


def test_cameras_matched_by_name_or_order():
    cams = [look_at_camera(f"cam_0{i}", (3, i, 2), (0, 0, 1)) for i in (1, 2)]
    assert match_cameras(("cam02", "cam01"), cams, "x") == [1, 0]
    assert match_cameras(("left", "right"), cams, "x") == [0, 1]
    with pytest.raises(InputError, match="x: has cameras left"):
        match_cameras(("left",), cams, "x")


# ---------------------------------------------------------------------------- association


def _frame(pred, people, conf=0.9):
    """One camera's LabelledPoints from people: list of (N, 2) pixel arrays (NaN: missing)."""
    uv, kp, who = [], [], []
    for p, pts in enumerate(people):
        ok = np.isfinite(pts).all(axis=1)
        uv.append(pts[ok]), kp.append(np.flatnonzero(ok)), who.append(np.full(ok.sum(), p))
    uv, kp, who = (np.concatenate(x) for x in (uv, kp, who))
    return LabelledPoints.make(uv, kp, who, np.full(len(kp), conf))


def _associate(pred, dets, s0=2.0):
    names = list(NAMES)
    mirror = [names.index(layouts.mirror(n)) for n in names]
    noise = ConfidenceNoise(s0=s0, c_ref=0.9)
    a = KeypointAssociator(mirror, noise)
    M, N = len(dets), len(names)
    S = np.tile(np.eye(2) * (9.0 + noise.ref_var), (M, N, 1, 1))  # H P H^T = 3 px std
    hyp = a.associate(np.stack([pred] * M), S, None, np.ones((M, N), bool), dets,
                      np.zeros((M, 21)), np.zeros((M, 2)))
    return hyp[0].assign, a


def test_associator_takes_the_subject_unflips_and_gates():
    rng = np.random.default_rng(3)
    pred = rng.uniform(200, 800, size=(25, 2))
    subject = pred + rng.normal(0, 1.5, size=pred.shape)
    bystander = pred + 120.0
    i, j = NAMES.index("LKnee"), NAMES.index("RKnee")
    subject[[i, j]] = subject[[j, i]]                    # a left/right flip
    o = NAMES.index("Nose")
    subject[o] += 60.0                                   # an outlier
    det = _frame(pred, [bystander, subject])
    assign, a = _associate(pred, [det])
    rows = np.flatnonzero(det.person == 1)
    assert set(assign[0][assign[0] >= 0]) <= set(rows)   # only the subject's rows
    kp_of = dict(zip(range(len(det)), det.kp))
    assert kp_of[assign[0, i]] == j and kp_of[assign[0, j]] == i  # the flip undone
    assert assign[0, o] == -1 and (assign[0] >= 0).sum() == 24
    assert a.last_people.tolist() == [1] and a.last_flips == 2
    assign, a = _associate(pred, [_frame(pred, [bystander])])  # the subject not in this camera
    assert (assign < 0).all() and a.last_people.tolist() == [-1]


def test_associator_joins_a_split_skeleton_but_no_bystander():
    rng = np.random.default_rng(4)
    pred = rng.uniform(200, 800, size=(25, 2))
    upper, lower = pred.copy(), pred.copy()
    upper[11:17] = lower[:11] = lower[17:19] = np.nan    # legs in one, the rest in the other
    upper[19:] = np.nan
    near = pred + 0.5                                    # another person on the same keypoints
    assign, a = _associate(pred, [_frame(pred, [lower, upper, near + 200])])
    assert (assign[0] >= 0).sum() == 25 and a.last_fragments == 1
    assign, _ = _associate(pred, [_frame(pred, [lower, near])])
    dets = _frame(pred, [lower, near])
    assert len(set(dets.person[assign[0][assign[0] >= 0]].tolist())) == 1  # never two people


def test_keypoint_frames_keep_labels_per_camera():
    rng = np.random.default_rng(5)
    from gamodel.markerless.readers import Keypoints
    uv = rng.uniform(0, 100, size=(2, 2, 1, 25, 2))
    conf = np.ones((2, 2, 1, 25))
    conf[1, 0, 0, :5] = 0
    frames = KeypointFrames(Keypoints(("a", "b"), NAMES, uv, conf), np.arange(25), [1, 0])
    d = frames.per_camera(1)
    assert len(d[0]) == 25 and len(d[1]) == 20 and d[1].kp[0] == 5
    np.testing.assert_allclose(np.asarray(d[0]), uv[1, 1, 0])
    assert frames.frame.tolist().count(1) == 45 and frames.cameras == ("b", "a")


QCA = Path(__file__).resolve().parents[1].parent / "shared" / "data" / "calib"


@pytest.mark.skipif(not QCA.is_dir(), reason="shared calibrations not present")
def test_qualisys_qca_reads_as_pose2sim_converted_it():
    """The .qca.txt against the TOML Pose2Sim wrote from the same calibration."""
    from gamodel.markerless.qualisys import read_qca
    from gamodel.vision.camera import load_calibration

    ours = read_qca(QCA / "pose2sim_demo_Calib.qca.txt")
    theirs = load_calibration(QCA / "pose2sim_demo_Calib_qualisys.toml")
    assert [c.name for c in ours] == ["cam01", "cam02", "cam03", "cam04"]
    for a, b in zip(ours, theirs):
        assert a.size == b.size
        for key in ("K", "dist", "rvec", "tvec"):
            np.testing.assert_allclose(getattr(a, key), getattr(b, key), atol=1e-9)


def test_qualisys_errors_name_the_file(tmp_path):
    from gamodel.markerless.qualisys import read_qca

    bad = tmp_path / "c.qca.txt"
    bad.write_text("<calibration><cameras><camera model='none'><fov_video left='0'/>"
                   "</camera></cameras></calibration>")
    with pytest.raises(InputError, match=r"c.qca.txt: cameras/camera\[0\]/fov_video needs"):
        read_qca(bad)
    bad.write_text("not xml")
    with pytest.raises(InputError, match="c.qca.txt: not a Qualisys calibration XML"):
        read_qca(bad)


def test_cameras_with_different_frame_counts_are_refused(tmp_path):
    frame = json.dumps({"people": [{"pose_keypoints_2d": [1.0] * 75}]})
    for cam, n in (("cam1_json", 3), ("cam2_json", 2)):
        (tmp_path / cam).mkdir()
        for t in range(n):
            (tmp_path / cam / f"{t}.json").write_text(frame)
    with pytest.raises(InputError, match="cam2_json: has 2 frames where cam1_json has 3"):
        read_keypoints(tmp_path, NAMES)


@pytest.mark.parametrize("layout", sorted(layouts.LAYOUTS))
def test_keypoint_models_name_their_markers_as_the_layout(layout):
    """The packaged model of each layout (parsed, not generated) has the layout's keypoints as
    its markers, in the layout's order."""
    from gamodel.kinematics.parse import load_model
    from gamodel.kinematics.spec import standard_model_path

    spec = load_model(standard_model_path(layouts.model_name(layout)))
    assert tuple(m.name for m in spec.markers) == layouts.keypoint_names(layout)


def test_noise_model_fit_recovers_known_floor_and_scale():
    """Residuals drawn from sigma(conf)^2 = floor^2 + (s0 / conf)^2 (2D Gaussian, numpy's
    draws) give back floor and s0 by the start-up's maximum likelihood fit."""
    from gamodel.markerless.startup import fit_noise

    rng = np.random.default_rng(6)
    conf = rng.uniform(0.2, 1.0, 20000)
    for floor, s0 in ((6.0, 2.0), (0.5, 4.0)):
        sigma = np.sqrt(floor ** 2 + (s0 / conf) ** 2)
        r = np.linalg.norm(rng.normal(size=(len(conf), 2)) * sigma[:, None], axis=1)
        f, s = fit_noise(r, conf, 0.1)
        assert abs(s - s0) < 0.1 * s0 and abs(f - floor) < max(0.1 * floor, 0.5), (f, s)


def test_recover_takes_back_views_the_cameras_agree_on():
    """A keypoint outside the gate in three real cameras: its views triangulate to one point and
    are taken back; two views of which one is 80 px off disagree and stay out."""
    from gamodel.track.association.keypoints import recover
    from gamodel.vision.camera import pack_cameras
    from gamodel.vision.projection import project

    cams = [look_at_camera(f"c{i}", (4 * np.cos(a), 4 * np.sin(a), 1.5), (0, 0, 1))
            for i, a in enumerate((0.0, 1.6, 3.2))]
    packed = pack_cameras(cams)
    X = np.array([0.2, 0.1, 1.2])

    def views(shift):
        return [LabelledPoints.make(project(X[None], c) + s, [7], [0], [0.9])
                for c, s in zip(packed, shift)]

    assign = np.full((3, 25), -1)
    assert recover([(m, 7, 0) for m in range(3)], views([0, 0, 0]), packed, assign, 25.0) == 3
    assert assign[:, 7].tolist() == [0, 0, 0] and (assign[:, :7] < 0).all()
    assign = np.full((3, 25), -1)
    assert recover([(0, 7, 0), (1, 7, 0)], views([0, 80.0, 0]), packed, assign, 25.0) == 0
    assert (assign < 0).all()
