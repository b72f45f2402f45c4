"""Murty's k-best assignment against brute-force enumeration."""

import itertools

import numpy as np
import pytest

from gamodel.track.association import murty
from gamodel.track.association.murty import brute_force, k_best, k_best_sparse, murty_plain


def _random_cost(rng, n, c, p_inf):
    cost = rng.uniform(0, 10, size=(n, c))
    cost[rng.random((n, c)) < p_inf] = np.inf
    return cost


def _check_same(got, ref, cost):
    assert len(got) == len(ref)
    np.testing.assert_allclose([t for _, t in got], [t for _, t in ref], atol=1e-9)
    seen = set()
    for a, t in got:
        rows = np.flatnonzero(a >= 0)
        assert len(set(a[rows].tolist())) == rows.size  # columns used once
        assert np.isclose(cost[rows, a[rows]].sum(), t)
        seen.add(tuple(a.tolist()))
    assert len(seen) == len(got)  # no duplicates


@pytest.mark.parametrize("seed", range(40))
def test_k_best_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    n, c = rng.integers(1, 5), rng.integers(1, 7)
    cost = _random_cost(rng, n, c, p_inf=rng.choice([0.0, 0.3, 0.6]))
    k = int(rng.integers(1, 30))
    _check_same(k_best(cost, k), brute_force(cost, k), cost)


@pytest.mark.parametrize("seed", range(10))
@pytest.mark.parametrize("path", ["vectorised", "murty"])
def test_dense_murty_paths_match_brute_force(seed, path, monkeypatch):
    monkeypatch.setattr(murty, "ENUM_LIMIT", 0)  # force the numpy enumeration ...
    if path == "murty":
        monkeypatch.setattr(murty, "VEC_ENUM_LIMIT", 0)  # ... or the lazy Murty path
    rng = np.random.default_rng(100 + seed)
    cost = _random_cost(rng, 5, 7, p_inf=0.2 * (seed % 3))
    ref = brute_force(cost, 40)
    _check_same(k_best(cost, 40), ref, cost)
    _check_same(murty_plain(cost, 40), ref, cost)


@pytest.mark.parametrize("vec_limit", [0, 10 ** 6])
def test_integer_ties_have_no_duplicates(monkeypatch, vec_limit):
    monkeypatch.setattr(murty, "ENUM_LIMIT", 0)
    monkeypatch.setattr(murty, "VEC_ENUM_LIMIT", vec_limit)
    rng = np.random.default_rng(7)
    cost = rng.integers(0, 3, size=(4, 6)).astype(float)
    _check_same(k_best(cost, 200), brute_force(cost, 200), cost)


def test_infeasible_and_trivial():
    assert k_best(np.full((2, 3), np.inf), 5) == []
    cost = np.array([[1.0, np.inf], [2.0, np.inf]])  # both rows need column 0
    assert k_best(cost, 3) == []
    (a, t), = k_best(np.array([[3.0]]), 4)
    assert a.tolist() == [0] and t == 3.0


def test_more_rows_than_columns():
    rng = np.random.default_rng(3)
    cost = _random_cost(rng, 5, 3, 0.2)
    got, ref = k_best(cost, 20), brute_force(cost, 20)
    _check_same(got, ref, cost)
    assert all((a >= 0).sum() == 3 for a, _ in got)


def _sparse_brute(n, rows, cols, costs, miss, k):
    opts = [[(-1, miss[r])] if np.isfinite(miss[r]) else [] for r in range(n)]
    for r, c, x in zip(rows, cols, costs):
        opts[r].append((c, x))
    sols = []
    for combo in itertools.product(*opts):
        used = [c for c, _ in combo if c >= 0]
        if len(used) == len(set(used)):
            sols.append((sum(x for _, x in combo), [c for c, _ in combo]))
    sols.sort()
    return sols[:k]


@pytest.mark.parametrize("seed", range(30))
@pytest.mark.parametrize("limits", [(96, 20000), (0, 20000), (0, 0)])
def test_sparse_partial_assignment_matches_brute_force(seed, limits, monkeypatch):
    monkeypatch.setattr(murty, "ENUM_LIMIT", limits[0])
    monkeypatch.setattr(murty, "VEC_ENUM_LIMIT", limits[1])
    rng = np.random.default_rng(1000 + seed)
    n, q = int(rng.integers(1, 7)), int(rng.integers(0, 6))
    pairs = [(r, c) for r in range(n) for c in range(q) if rng.random() < 0.35]
    rows = np.array([p[0] for p in pairs], dtype=int)
    cols = np.array([p[1] for p in pairs], dtype=int)
    costs = rng.normal(0, 3, size=len(pairs))
    miss = rng.uniform(0, 4, size=n)
    k = int(rng.integers(1, 12))
    got = k_best_sparse(n, rows, cols, costs, miss, k)
    ref = _sparse_brute(n, rows, cols, costs, miss, k)
    np.testing.assert_allclose([t for _, t in got], [t for t, _ in ref], atol=1e-9)
    assert len({tuple(a.tolist()) for a, _ in got}) == len(got)
    for a, t in got:
        total = sum(miss[r] if a[r] < 0 else costs[(rows == r) & (cols == a[r])][0]
                    for r in range(n))
        assert np.isclose(total, t)


def test_sparse_forced_rows_and_shared_detection():
    # two markers competing for one detection; marker 1 cannot miss
    got = k_best_sparse(2, np.array([0, 1]), np.array([0, 0]), np.array([-5.0, -1.0]),
                        np.array([0.0, np.inf]), 5)
    assert [a.tolist() for a, _ in got] == [[-1, 0]]
    assert got[0][1] == -1.0


@pytest.mark.parametrize("seed", range(20))
def test_merge_sums_matches_enumeration(seed):
    from gamodel.track.association.murty import merge_sums
    rng = np.random.default_rng(500 + seed)
    parts = [sorted((float(x), i) for i, x in enumerate(rng.integers(0, 6, size=rng.integers(1, 4))))
             for _ in range(rng.integers(1, 5))]
    k = int(rng.integers(1, 15))
    got = merge_sums(parts, k)
    ref = sorted(sum(p[j][0] for p, j in zip(parts, combo))
                 for combo in itertools.product(*[range(len(p)) for p in parts]))[:k]
    np.testing.assert_allclose([t for t, _ in got], ref)
    assert len({idx for _, idx in got}) == len(got)
    for t, idx in got:
        assert np.isclose(sum(p[j][0] for p, j in zip(parts, idx)), t)


@pytest.mark.parametrize("seed", range(15))
def test_conflict_free_kbest_matches_brute_force(seed):
    from gamodel.track.association.picks import conflict_free_kbest
    rng = np.random.default_rng(900 + seed)
    n, T, M = int(rng.integers(1, 4)), int(rng.integers(1, 6)), int(rng.integers(1, 4))
    tup = rng.integers(-1, 3, size=(n, T, M))                    # detections 0..2 or miss
    tot = rng.uniform(0, 10, size=(n, T))
    tot[rng.random((n, T)) < 0.2] = np.inf
    k = int(rng.integers(1, 12))
    got_cost, got_picks = conflict_free_kbest(tot, tup, k)
    ref = []
    for combo in itertools.product(range(T), repeat=n):
        picks = np.stack([tup[i, j] for i, j in enumerate(combo)], axis=1)   # (M, n)
        ok = all(len(set(r[r >= 0].tolist())) == (r >= 0).sum() for r in picks)
        total = sum(tot[i, j] for i, j in enumerate(combo))
        if ok and np.isfinite(total):
            ref.append(total)
    ref = sorted(ref)[:k]
    np.testing.assert_allclose(got_cost, ref)
    for c, p in zip(got_cost, got_picks):
        assert p.shape == (M, n)
        assert all(len(set(r[r >= 0].tolist())) == (r >= 0).sum() for r in p)
