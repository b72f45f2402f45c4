"""The Murty path: groups of coupled markers too large for per-marker tables, searched the
paper's way (Ringer & Lasenby 2000, section 4).

Per camera, Murty's k-best over the group (``murty.k_best_sparse``, the paper's B best;
hypotheses worse than the camera's best by more than ``prune_gap`` dropped), then every
combination of one hypothesis per camera scored at once when there are at most
``max_combinations``, else a beam search adding one camera at a time (a heuristic).

A combination costs its per-camera costs plus, per marker, the tuple terms of
:mod:`gamodel.track.association.costs` for the detection tuple it receives: ln P_R, the 3D-clutter
term and the absence term, so that a hypothesis costs what the tables path would give it.
The clutter term of a marker needs its whole tuple table (its candidate points); it is
computed for markers whose table has at most ``max(max_combinations, CLUTTER_TABLE_LIMIT)``
tuples, beyond which no path could tabulate the marker and the term is left out.
"""

from __future__ import annotations

from math import prod

import numpy as np

from gamodel.track.association.costs import absence_terms, clutter_table
from gamodel.track.association.murty import k_best_sparse
from gamodel.track.association.tables import columns, grid, index_tuples, option_index, option_table

__all__ = ["CLUTTER_TABLE_LIMIT", "TupleTerms", "block_parts"]

CLUTTER_TABLE_LIMIT = 1 << 16  # tuples of one marker's table built for its clutter term


class TupleTerms:
    """The per-marker tuple terms a group's per-camera costs lack, other than P_R: the
    3D-clutter term (looked up in the marker's own table) and the absence term."""

    def __init__(self, frame, block, scorer, terms, cfg):
        fp, pair, miss, counts = frame
        self.p_absent = cfg.p_absent
        self.miss_total = miss[:, block].sum(axis=0)
        self.tables = {}
        n_det = int(fp.cols.max(initial=-1)) + 1
        limit = max(cfg.max_combinations, CLUTTER_TABLE_LIMIT)
        for local, n in enumerate(block):
            if cfg.clutter_density > 0 and (1 + counts[:, n].max()) ** miss.shape[0] <= limit:
                cost, det = option_table(fp, pair, miss, counts, np.array([n]))
                tot, tup = grid(cost, det)
                term = clutter_table(tot, tup, cost.shape[2], scorer, n, terms, cfg)
                if term is not None:
                    self.tables[local] = (term, option_index(det[:, 0], n_det), cost.shape[2])

    @property
    def active(self) -> bool:
        return self.p_absent > 0 or bool(self.tables)

    def __call__(self, marker: np.ndarray, tuples: np.ndarray) -> np.ndarray:
        """Terms (U,) of the detection tuples (U, M) (-1 = none) of group markers ``marker``."""
        out = absence_terms(self.miss_total[marker], (tuples < 0).all(axis=1), self.p_absent)
        for local, (term, opt, J) in self.tables.items():
            sel = marker == local
            if sel.any():
                out[sel] += term[columns(opt, tuples[sel], J)]
        return out


def block_parts(frame, blocks, scorer, terms, cfg):
    """Sorted lists [(cost, (block, assign (M, n_b)))], one per group in ``blocks``; frame =
    (fp, pair (P,), miss (M, N), counts (M, N)), scorer the frame's :class:`TupleScorer`, terms
    its :class:`gamodel.track.association.costs.FrameTerms`."""
    fp, pair = frame[:2]
    gated = fp.split()
    bounds = np.searchsorted(fp.cam, np.arange(len(gated) + 1)).tolist()
    pairs = [pair[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
    return [_block_part(gated, pairs, frame[2], b, scorer, TupleTerms(frame, b, scorer, terms, cfg),
                        cfg) for b in blocks]


def _block_part(gated, pairs, miss, block, scorer, extra, cfg):
    local = np.full(miss.shape[1], -1)
    local[block] = np.arange(len(block))
    A, c = [], []
    for m, g in enumerate(gated):
        s = local[g.rows] >= 0
        h = k_best_sparse(len(block), local[g.rows[s]], g.cols[s], pairs[m][s],
                          miss[m, block], cfg.B)
        h = [x for x in h if x[1] <= h[0][1] + cfg.prune_gap]
        A.append(np.array([a for a, _ in h], dtype=int).reshape(-1, len(block)))
        c.append(np.array([t for _, t in h]))
    combos, costs = _combine(A, c, (scorer, extra), cfg)
    return [(float(t), (block, np.stack([A[m][b] for m, b in enumerate(row)])))
            for row, t in zip(combos, costs)]


def _top(combos, scores, n):
    """The n lowest-scoring rows of combos (C, K), sorted: (combos (n', K), scores (n',))."""
    if scores.shape[0] > n:
        idx = np.argpartition(scores, n - 1)[:n]
        combos, scores = combos[idx], scores[idx]
    order = np.argsort(scores, kind="stable")
    return combos[order], scores[order]


def _unique_keys(keys: np.ndarray, space: int):
    """Distinct values of non-negative int keys (C, N) < space: (uk (U,), inverse (C, N))."""
    if space <= (1 << 22):
        mark = np.zeros(space, dtype=bool)
        mark[keys] = True
        return np.flatnonzero(mark), (np.cumsum(mark) - 1)[keys]
    uk, inv = np.unique(keys, return_inverse=True)
    return uk, inv.reshape(keys.shape)


def _distinct_tuples(combos, A, cams):
    """The distinct (marker, detection tuple) pairs of combos (C, K) over cameras ``cams``:
    (markers (U,), tuples (U, K), inverse (C, N) into them).

    P_R and the other tuple terms depend only on the tuple a marker receives, so they are
    evaluated once per distinct tuple. Per camera, hypothesis b's detection for marker n is
    identified with the first hypothesis giving n the same detection; mixed-radix keys over
    those then name distinct tuples."""
    N = A[cams[0]].shape[1]
    firsts = [np.argmax(A[m][:, None, :] == A[m][None, :, :], axis=1) for m in cams]
    sizes = [A[m].shape[0] for m in cams]
    space = int(prod(sizes))
    if space * N >= 1 << 62:  # many cameras: the mixed-radix keys would overflow int64
        return _distinct_rows(combos, A, cams, firsts)
    strides = np.cumprod([1] + sizes[:-1])
    key = sum(firsts[k][combos[:, k]] * int(strides[k]) for k in range(len(cams)))
    uk, inv = _unique_keys(key + np.arange(N) * space, N * space)
    n_u, loc = uk // space, uk % space
    tuples = np.stack([A[m][(loc // int(strides[k])) % sizes[k], n_u]
                       for k, m in enumerate(cams)], axis=1)
    return n_u, tuples, inv


def _distinct_rows(combos, A, cams, firsts):
    """:func:`_distinct_tuples` by unique rows (marker, first hypothesis per camera), for a key
    space too large for one integer."""
    C, N = combos.shape[0], A[cams[0]].shape[1]
    cols = [np.repeat(np.arange(N)[None], C, axis=0).ravel()]
    cols += [firsts[k][combos[:, k]].ravel() for k in range(len(cams))]
    rows, inv = np.unique(np.stack(cols, axis=1), axis=0, return_inverse=True)
    tuples = np.stack([A[m][rows[:, k + 1], rows[:, 0]] for k, m in enumerate(cams)], axis=1)
    return rows[:, 0], tuples, inv.reshape(C, N)


def _score(combos, A, c, cams, score_terms, cfg):
    """Joint costs (C,) of combos (C, K) over cameras ``cams`` (K,); A, c per camera.
    Cameras not in ``cams`` (a beam's later ones) count as no view in the tuple terms."""
    scorer, extra = score_terms
    base = sum(c[m][combos[:, k]] for k, m in enumerate(cams))
    use_pr = cfg.use_pr and len(cams) >= 2
    if not use_pr and not extra.active:
        return base
    n_u, tuples, inv = _distinct_tuples(combos, A, cams)
    full = np.full((tuples.shape[0], len(A)), -1)
    full[:, cams] = tuples
    add = extra(n_u, full) if extra.active else np.zeros(n_u.shape)
    if use_pr:
        add = add - scorer.log_pr(tuples, cams, cfg.pr_sigma_px)
    return base + add[inv].sum(axis=1)


def _combine(A, c, score_terms, cfg):
    """Best combinations of per-camera hypotheses: (combos (n, M) int, costs (n,))."""
    sizes = [a.shape[0] for a in A]
    M = len(A)
    if prod(sizes) <= cfg.max_combinations:
        combos = index_tuples(sizes)
        return _top(combos, _score(combos, A, c, list(range(M)), score_terms, cfg), cfg.n_best)
    combos = np.zeros((1, 0), dtype=int)
    for m in range(M):
        combos = np.concatenate([np.repeat(combos, sizes[m], axis=0),
                                 np.tile(np.arange(sizes[m]), combos.shape[0])[:, None]], axis=1)
        keep = cfg.beam_width if m < M - 1 else cfg.n_best
        combos, scores = _top(combos, _score(combos, A, c, list(range(m + 1)), score_terms, cfg),
                              keep)
    return combos, scores
