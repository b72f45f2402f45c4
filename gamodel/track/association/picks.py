"""The k cheapest conflict-free picks of one detection tuple per marker.

When markers are coupled (two of them gate the same detection in some camera), the joint
hypotheses are picks of one option tuple per marker (its detection in every camera, or -1) such
that no camera gives one detection to two markers. ``conflict_free_kbest`` finds the k cheapest
exactly, with a greedy upper bound and best-bound pruning; the association calls it for coupled
groups (docs/tracking_association.md, "Search").
"""

from __future__ import annotations

import numpy as np

__all__ = ["conflict_free_kbest"]


def _clash(picks, cand_tup):
    """(P, L) bool: candidate tuple l (L, M) reuses a detection of partial pick p (P, M, i)."""
    same = (picks[:, None, :, :] == cand_tup[None, :, :, None]) & (cand_tup >= 0)[None, :, :, None]
    return same.any(axis=(2, 3))


def _greedy_total(tot, tup) -> float:
    """Cost of a feasible pick (markers in turn take their cheapest conflict-free tuple)."""
    taken = np.zeros((0, tup.shape[2]), dtype=tup.dtype)
    total = 0.0
    for t, u in zip(tot, tup):
        bad = ((u[:, None, :] == taken[None]) & (u >= 0)[:, None, :]).any(axis=(1, 2))
        j = int(np.argmin(np.where(bad, np.inf, t)))
        taken = np.concatenate([taken, u[j][None]])
        total += float(t[j])
    return total


def conflict_free_kbest(tot, tup, k: int, gap: float = np.inf, cap: int = 4096):
    """The k cheapest conflict-free picks of one detection tuple per marker (markers coupled
    through shared detections), among those within ``gap`` of the best pick (always exact).

    tot (n, T) tuple costs, tup (n, T, M) detection tuples (-1 = miss). A greedy feasible pick
    bounds the best (UB); a tuple whose excess over its marker's minimum is above
    ``UB + gap - sum of minima`` cannot take part, and partial picks whose cost plus the
    remaining markers' minima exceeds ``UB + gap`` are dropped while the product is grown
    marker by marker (partial picks giving one detection to two markers in a camera are
    dropped too; at most ``cap`` partial picks are kept, lowest cost first: the same markers
    remain for all, so this is best-bound order).
    Returns (costs (k',), picks (k', M, n)) in increasing cost.
    """
    mins = tot.min(axis=1)
    if not np.all(mins < np.inf):                                       # a marker has no option
        return np.zeros(0), np.zeros((0, tup.shape[2], tot.shape[0]), dtype=int)
    limit = _greedy_total(tot, tup) + gap
    keep = [np.flatnonzero((t < np.inf) & (t - m <= limit - mins.sum())) for t, m in zip(tot, mins)]
    rest = (np.cumsum(mins[::-1])[::-1] - mins).tolist()                 # minima still to add
    cost, picks = tot[0, keep[0]], tup[0, keep[0]][:, :, None]             # (P,), (P, M, 1)
    for i in range(1, tot.shape[0]):
        ci, ti = tot[i, keep[i]], tup[i, keep[i]]                          # (L,), (L, M)
        cand = cost[:, None] + ci[None, :]
        cand[_clash(picks, ti) | (cand + rest[i] > limit)] = np.inf
        p, l = np.nonzero(cand < np.inf)
        if p.size > cap:
            sel = np.argpartition(cand[p, l], cap - 1)[:cap]
            p, l = p[sel], l[sel]
        cost = cand[p, l]
        picks = np.concatenate([picks[p], ti[l][:, :, None]], axis=2)
    if cost.size > k:
        sel = np.argpartition(cost, k - 1)[:k]
        cost, picks = cost[sel], picks[sel]
    order = np.argsort(cost, kind="stable")
    return cost[order], picks[order]
