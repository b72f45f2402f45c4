"""Chi-square gate: statistics, the exact threshold, and the large-frame pre-filter."""

import numpy as np
import pytest
from scipy.stats import chi2

from gamodel.track.association import gating
from gamodel.track.association.gating import gate, gate_threshold, inverse_2x2


def _random_cov(rng, n, scale=3.0):
    A = rng.normal(0, scale, size=(n, 2, 2))
    return A @ A.transpose(0, 2, 1) + 0.25 * np.eye(2)


def test_threshold_is_chi2_quantile():
    for p in (0.5, 0.9, 0.99, 0.9999):
        assert np.isclose(gate_threshold(p), chi2.ppf(p, 2))
    with pytest.raises(ValueError):
        gate_threshold(1.0)


def test_inverse_2x2():
    rng = np.random.default_rng(0)
    S = _random_cov(rng, 20)
    inv, det = inverse_2x2(S)
    np.testing.assert_allclose(inv, np.linalg.inv(S), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(det, np.linalg.det(S), rtol=1e-10)


@pytest.mark.parametrize("p", [0.5, 0.9, 0.99])
def test_gate_accepts_the_stated_fraction(p):
    rng = np.random.default_rng(1)
    S = _random_cov(rng, 1)
    uv = np.array([[300.0, 200.0]])
    n = 40000
    z = rng.multivariate_normal(uv[0], S[0], size=n)
    g = gate(uv, S, z, gate_prob=p)
    frac = g.rows.size / n
    assert abs(frac - p) < 4 * np.sqrt(p * (1 - p) / n)
    np.testing.assert_allclose(g.d2, np.einsum("ni,ij,nj->n", z[g.cols] - uv, np.linalg.inv(S[0]),
                                               z[g.cols] - uv))


def test_valid_mask_and_empty_inputs():
    uv = np.array([[10.0, 10.0], [12.0, 10.0]])
    S = np.tile(np.eye(2) * 4.0, (2, 1, 1))
    g = gate(uv, S, np.array([[11.0, 10.0]]), valid=np.array([False, True]))
    assert g.rows.tolist() == [1] and g.cols.tolist() == [0]
    assert np.isnan(g.logdet[0]) and np.isclose(g.logdet[1], np.log(16.0))
    g = gate(uv, S, np.zeros((0, 2)))
    assert g.rows.size == 0


def test_strip_prefilter_equals_dense(monkeypatch):
    rng = np.random.default_rng(2)
    N, Q = 8, 3000
    uv = rng.uniform(0, 1000, size=(N, 2))
    S = _random_cov(rng, N, scale=15.0)
    dets = rng.uniform(0, 1000, size=(Q, 2))
    dets[:40] = uv[rng.integers(0, N, 40)] + rng.normal(0, 10, (40, 2))
    strip = gate(uv, S, dets, gate_prob=0.999)
    monkeypatch.setattr(gating, "DENSE_LIMIT", 10 ** 9)
    dense = gate(uv, S, dets, gate_prob=0.999)
    assert strip.rows.size > 20
    order = np.lexsort((dense.cols, dense.rows))
    np.testing.assert_array_equal(strip.rows, dense.rows[order])
    np.testing.assert_array_equal(strip.cols, dense.cols[order])
    np.testing.assert_allclose(strip.d2, dense.d2[order])


def test_frame_gating_equals_per_camera(monkeypatch):
    rng = np.random.default_rng(4)
    M, N = 3, 6
    uv = rng.uniform(0, 200, size=(M, N, 2))
    S = _random_cov(rng, M * N, scale=6.0).reshape(M, N, 2, 2)
    valid = rng.random((M, N)) < 0.8
    dets = [rng.uniform(0, 200, size=(q, 2)) for q in (5, 0, 400)]
    frame = gating.gate_frame(uv, S, dets, 0.999, valid)
    for m in range(M):
        ref = _brute(uv[m], S[m], dets[m], gate_threshold(0.999), valid[m])
        assert list(zip(frame[m].rows.tolist(), frame[m].cols.tolist())) == ref
    assert sum(f.rows.size for f in frame) > 10


def _brute(uv, S, dets, gamma, valid):
    out = []
    for n in range(len(uv)):
        for q in range(len(dets)):
            e = dets[q] - uv[n]
            if valid[n] and e @ np.linalg.solve(S[n], e) <= gamma:
                out.append((n, q))
    return out
