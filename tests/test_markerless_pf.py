"""The keypoint particle filter weighs each keypoint by its detector confidence
(gamodel.markerless.tracking.ConfidencePFStage): its whitened update is the Gaussian likelihood
with the diagonal R of the noise model, written out here by hand."""

import numpy as np

from gamodel.markerless.frames import LabelledPoints
from gamodel.markerless.tracking import ConfidencePFStage, KeypointTracker
from gamodel.runtime.loader import load
from gamodel.track.association.hypotheses import JointHypothesis
from gamodel.track.association.keypoints import ConfidenceNoise
from gamodel.track.config import TrackerConfig
from gamodel.vision.camera import Camera


def _cams():
    K = np.array([[1000.0, 0, 640], [0, 1000.0, 360], [0, 0, 1]])
    out = []
    for i, a in enumerate((0.0, 1.6)):  # two cameras 4 m from the origin, looking at it
        R = np.array([[np.sin(a), -np.cos(a), 0], [0, 0, -1], [np.cos(a), np.sin(a), 0]])
        out.append(Camera(f"c{i}", (1280, 720), K, np.zeros(5),
                          _rvec(R), -R @ np.array([-4 * np.cos(a), -4 * np.sin(a), 1.0])))
    return out


def _rvec(R):
    from scipy.spatial.transform import Rotation
    return Rotation.from_matrix(R).as_rotvec()


def test_pf_update_is_the_diagonal_R_likelihood():
    m = load("body_25b")
    noise = ConfidenceNoise(s0=3.0, floor=1.5)
    cfg = TrackerConfig().replace({"filter": {"kind": "pf", "n_particles": 64}})
    tr = KeypointTracker(m, _cams(), 60.0, cfg, noise=noise)
    stage = tr.make_stage(np.random.default_rng(0))
    assert isinstance(stage, ConfidencePFStage)
    q = np.zeros(m.N_STATE)
    q[2] = 0.95
    x = np.concatenate([q, np.zeros(m.N_STATE)])
    stage.reset(x, np.diag(np.full(len(x), 1e-3)), m.DEFAULT_PARAMS)
    stage.predict()
    uv, S, _, _, _ = stage.predicted(m.DEFAULT_PARAMS)
    rng = np.random.default_rng(1)
    dets, assign, conf_of = [], np.full((2, m.N_MARKER), -1), {}
    for c in range(2):
        kp = np.arange(0, m.N_MARKER, 2)
        conf = rng.uniform(0.05, 1.0, len(kp))
        dets.append(LabelledPoints.make(uv[c, kp] + rng.normal(0, 3, (len(kp), 2)), kp,
                                        np.zeros(len(kp)), conf))
        assign[c, kp] = np.arange(len(kp))
        conf_of.update({(c, int(k)): float(f) for k, f in zip(kp, conf)})
    seen = {}
    stage.pf.update = lambda Y, hyps, r_var, H=None: seen.update(Y=Y, h=hyps[0], r=r_var)
    stage.update([JointHypothesis(assign, 0.0, 1.0)], dets, uv, S)
    h, Y = seen["h"], seen["Y"]
    whitened = -0.5 * np.sum((h.z - Y[:, h.rows]) ** 2, axis=1) / seen["r"]
    # by hand: u, v of each pair with variance floor^2 + (s0 / max(conf, 0.1))^2
    Y0 = stage._Y
    z, v = [], []
    for c in range(2):
        for j, k in enumerate(dets[c].kp):
            z += list(dets[c][j])
            v += [1.5 ** 2 + (3.0 / max(conf_of[(c, int(k))], 0.1)) ** 2] * 2
    rows = np.concatenate([2 * (c * m.N_MARKER + dets[c].kp[:, None]) + [0, 1]
                           for c in range(2)]).ravel()
    direct = -0.5 * np.sum((np.array(z) - Y0[:, rows]) ** 2 / np.array(v), axis=1)
    np.testing.assert_allclose(whitened - whitened[0], direct - direct[0], rtol=1e-9, atol=1e-9)
    assert np.ptp(direct) > 1.0  # the particles differ: the check has something to compare
