"""The search over a frame's joint hypotheses, shared by the association's paths.

The joint cost is a sum of per-marker tuple costs (:mod:`gamodel.track.association.costs`);
markers interact only through the rule that a camera gives a detection to one marker at most.
So the frame splits into groups of markers linked by a shared gated detection
(:func:`split`); a lone marker's hypotheses are its sorted tuple list (:func:`top_lists`), a
coupled group's are its conflict-free picks (:func:`coupled_parts`), and the joint n best are
the n smallest sums of one entry per list (:func:`assemble`, ``murty.merge_sums``).
"""

from __future__ import annotations

import numpy as np

from gamodel.track.association.hypotheses import softmax_hypotheses
from gamodel.track.association.murty import merge_sums, union_labels
from gamodel.track.association.picks import conflict_free_kbest

__all__ = ["link_markers", "split", "top_lists", "coupled_parts", "table_parts",
           "merge_threshold", "active_lists", "lone_tuples", "assemble"]


def link_markers(fp, N: int) -> np.ndarray:
    """Group label (N,) per marker: markers sharing a gated detection in a camera are linked."""
    key = fp.cam * (int(fp.cols.max(initial=0)) + 1) + fp.cols
    order = np.argsort(key, kind="stable")
    dup = np.flatnonzero(key[order][1:] == key[order][:-1])
    if dup.size == 0:
        return np.arange(N)
    rows = fp.rows[order]
    return np.array(union_labels(N, zip(rows[dup].tolist(), rows[dup + 1].tolist())))


def split(fp, counts, cfg):
    """Partition markers: (table markers (n_t,) int, coupled groups among them as lists of row
    indices into the table, groups too large for tables as marker lists). A group goes to the
    tables when every marker's J^M option grid fits ``cfg.max_combinations`` and cfg.tables."""
    M, N = counts.shape
    labels = link_markers(fp, N)
    fits = (1.0 + counts.max(axis=0)) ** M <= cfg.max_combinations
    fits &= cfg.tables
    if fits.all() and np.array_equal(labels, np.arange(N)):       # nothing coupled
        return np.arange(N), [], []
    groups: dict[int, list[int]] = {}
    for n in range(N):
        groups.setdefault(int(labels[n]), []).append(n)
    table, coupled, big = [], [], []
    for g in groups.values():
        if fits[g].all():
            if len(g) > 1:
                coupled.append(list(range(len(table), len(table) + len(g))))
            table.extend(g)
        else:
            big.append(g)
    return np.array(table, dtype=int), coupled, big


def top_lists(tot, tup, k: int):
    """Per-marker sorted k cheapest costs (n, k') (inf padded) and their tuples (n, k', M)."""
    k = min(k, tot.shape[1])
    r = np.arange(tot.shape[0])[:, None]
    if tot.shape[1] > 4 * k:
        idx = np.argpartition(tot, k - 1, axis=1)[:, :k]
        idx = idx[r, np.argsort(tot[r, idx], axis=1, kind="stable")]
    else:
        idx = np.argsort(tot, axis=1, kind="stable")[:, :k]
    return tot[r, idx], tup[r, idx]


def coupled_parts(tot, tup, markers, coupled, cfg):
    """The coupled groups' sorted lists [(cost, (markers, assign (M, n_g)))] from the tables
    (tot (n, T), tup (n, T, M) of ``markers``; ``coupled`` row lists) and the lone rows mask."""
    lone = np.ones(markers.size, dtype=bool)
    parts = []
    for g in coupled:
        lone[g] = False
        cost, picks = conflict_free_kbest(tot[g], tup[g], cfg.n_best, cfg.prune_gap,
                                          cfg.max_combinations)
        parts.append([(t, (markers[g], a)) for t, a in zip(cost.tolist(), picks)])
    return parts, lone


def table_parts(tot, tup, markers, coupled, cfg):
    """The tables' contribution to the merge: (the coupled groups' lists, the lone markers
    (n_l,), their sorted lists as :func:`top_lists`)."""
    parts, lone = coupled_parts(tot, tup, markers, coupled, cfg)
    return parts, markers[lone], top_lists(tot[lone], tup[lone], cfg.n_best)


def merge_threshold(costs, parts, n: int) -> float:
    """The rule of ``murty.merge_sums``: an entry whose excess over its list's best exceeds the
    (n-1)-th smallest excess of all lists cannot be among the n best sums (costs (n_l, k) sorted
    lone lists, parts the groups' lists). inf when fewer than n - 1 finite excesses exist."""
    if n == 1:
        return -np.inf
    delta = costs[:, 1:] - costs[:, :1]
    excess = np.concatenate([delta[delta < np.inf], [e[0] - p[0][0] for p in parts for e in p[1:]]])
    return float(np.partition(excess, n - 2)[n - 2]) if excess.size >= n - 1 else np.inf


def active_lists(costs, thr: float):
    """(active rows (a,), entries within thr per active row (a,), the other rows' best sum)."""
    within = (costs[:, 1:] - costs[:, :1] <= thr).sum(axis=1)
    active = np.flatnonzero(within)
    return active, within[active], float(costs[:, 0].sum() - costs[active, 0].sum())


def lone_tuples(tups, active, picked) -> np.ndarray:
    """Assignments (H, M, n) of lone markers with tuple lists tups (n, k, M): the active ones
    take their entries ``picked`` (H, a), the others their best."""
    pick = np.zeros((picked.shape[0], tups.shape[0]), dtype=int)
    pick[:, active] = picked
    return tups[np.arange(tups.shape[0]), pick].transpose(0, 2, 1)


def assemble(single, table, parts, shape, n: int):
    """The n best joint hypotheses from the lone markers' lists (single (n_l,) markers, table =
    (costs (n_l, k), tuples (n_l, k, M))) and the groups' sorted lists ``parts``; shape (M, N).

    Lone lists are pruned vectorised first (:func:`merge_threshold`), so most become constants
    and only a few lists enter the heap merge. Fewer than n hypotheses are returned when the
    frame has fewer feasible ones."""
    costs, tup = table
    thr = merge_threshold(costs, parts, n)
    active, within, const = active_lists(costs, thr)
    lists = [[(t, j) for j, t in enumerate(costs[i, :c + 1].tolist())]
             for i, c in zip(active.tolist(), within.tolist())]
    best = [b for b in merge_sums(lists + parts, n) if b[0] < np.inf]  # inf: an absent option
    if not best:
        return []
    idx = np.array([i for _, i in best], dtype=int).reshape(len(best), -1)   # (H, lists)
    out = np.full((len(best),) + tuple(shape), -1, dtype=int)
    if costs.shape[0]:
        out[:, :, single] = lone_tuples(tup, active, idx[:, :active.size])
    for b, part in enumerate(parts):
        cols = part[0][1][0]
        out[:, :, cols] = np.stack([part[i][1][1] for i in idx[:, active.size + b].tolist()])
    return softmax_hypotheses(list(out), [t + const for t, _ in best])
