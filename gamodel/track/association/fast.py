"""The association's fast path for the common frame (:class:`gamodel.track.association.associator.Associator`).

Applies when, in every camera, no marker gates more than one detection: every marker's options
per camera are then "miss" or its one candidate, so the frame is scored on (M, N) arrays straight
from the gating grid instead of flat pair lists. The costs, the tuple tables and their terms are
the general path's (:mod:`gamodel.track.association.costs`, :mod:`~gamodel.track.association.tables`);
the P_R triangulation works on the candidates directly (``TupleScorer.from_points``). When no
detection is gated by two markers (nothing coupled) the n-best merge enumerates the few entries
that can appear instead of running a heap; otherwise the groups and the merge are the general
path's (:mod:`gamodel.track.association.search`). Tested against ``Associator(fast=False)``.
"""

from __future__ import annotations

from math import prod

import numpy as np

from gamodel.track.association.costs import (FrameTerms, clip_pd, log_false_alarm, miss_costs,
                                             pair_costs, score_tables)
from gamodel.track.association.hypotheses import softmax_hypotheses
from gamodel.track.association.search import (active_lists, assemble, lone_tuples, merge_threshold,
                                              split, table_parts, top_lists)
from gamodel.track.association.tables import grid as tuple_grid
from gamodel.track.association.tables import index_tuples
from gamodel.track.association.consensus_frame import distorted
from gamodel.vision.projection import undistort_rows
from gamodel.vision.triangulate import TupleScorer

__all__ = ["MAX_ENUM", "applies", "associate", "merge_lone"]

MAX_ENUM = 4096  # joint hypotheses enumerated in the merge; above: the general path
_COMBOS: dict = {}


def applies(grid, M: int, max_combinations: int):
    """Which fast path the frame on this :class:`gamodel.track.association.gating.DenseGrid`
    takes: None (the general path), "independent" (nothing coupled) or "coupled" (at most one
    candidate per camera and marker, but some detection gated by two markers)."""
    ins = grid.inside
    if ins.shape[2] == 0 or ins.shape[1] == 0 or 2 ** M > max_combinations:
        return None
    if ins.sum(axis=2).max() > 1:
        return None
    return "independent" if ins.sum(axis=1).max() <= 1 else "coupled"


def _combos(sizes: tuple):
    """Index tuples (C, len(sizes)) in lexicographic order (as np.indices), None above MAX_ENUM."""
    if not sizes:
        return np.zeros((1, 0), dtype=int)
    if sizes not in _COMBOS:
        if prod(sizes) > MAX_ENUM:
            return None
        if len(_COMBOS) > 512:
            _COMBOS.clear()
        _COMBOS[sizes] = index_tuples(sizes)
    return _COMBOS[sizes]


def associate(grid, pd, valid, rig, image_sizes, mode, cfg):
    """(hypotheses as ``Associator.associate``, coupled groups) or None when the merge would
    need the general machinery (fewer finite alternatives than n - 1, or too many to
    enumerate). rig: ``TupleScorer.rig`` of the cameras; mode from :func:`applies`; cfg the
    :class:`AssociationConfig` (pr_sigma_px resolved)."""
    M, N = valid.shape
    ins = grid.inside
    has = ins.any(axis=2)                                                 # (M, N)
    det = np.where(has, ins.argmax(axis=2), -1)
    pd = clip_pd(pd, valid)
    log_fa = log_false_alarm(cfg.false_alarm_rate, image_sizes)
    d2 = np.where(ins, grid.d2, 0.0).sum(axis=2)                         # the one gated d1^2
    pair = np.where(has, pair_costs(d2, grid.logdet, np.where(has, pd, 1.0), log_fa[:, None]),
                    np.inf)
    tot, tup = tuple_grid(np.stack([miss_costs(pd), pair], axis=-1),
                          np.stack([np.full_like(det, -1), det], axis=-1))   # (N, 2^M), (N, 2^M, M)
    terms = FrameTerms(pd, log_fa, ins.sum(axis=1) > 1, has.sum(axis=0))
    keys = np.broadcast_to(np.arange(N)[:, None, None], tup.shape)        # point n of camera m
    scorer = _scorer(grid, det, has, rig) if cfg.use_pr and M > 1 else None
    score_tables(tot, tup, 2, scorer, keys, np.arange(N), terms, cfg)
    if mode == "coupled":
        markers, coupled, _ = split(grid.pairs(), has.astype(int), cfg)
        parts, lone, table = table_parts(tot[markers], tup[markers], markers, coupled, cfg)
        return assemble(lone, table, parts, (M, N), cfg.n_best), len(coupled)
    out = merge_lone(tot, tup, cfg.n_best)
    return None if out is None else (out, 0)


def _scorer(grid, det, has, rig) -> TupleScorer:
    """P_R's scorer over the candidates: point n of camera m is marker n's candidate there."""
    M = det.shape[0]
    cams, f = rig[0], rig[2]
    uv = grid.pad[np.arange(M)[:, None], np.maximum(det, 0)]             # (M, N, 2)
    xy = (uv - cams[:, None, 2:4]) / f[:, None]
    sel = distorted(rig, M)[:, None] & has
    if sel.any():  # every distorted camera's candidates in one Newton iteration
        xy[sel] = undistort_rows(uv[sel], cams[np.nonzero(sel)[0]], 4)
    xy[~has] = 0.0
    return TupleScorer.from_points(xy, rig)


def merge_lone(tot, tup, n):
    """n best sums of independent per-marker lists tot (N, T) with tuples tup (N, T, M):
    hypotheses or None."""
    cs, tups = top_lists(tot, tup, n)
    thr = merge_threshold(cs, [], n)
    if thr == np.inf:
        return None
    active, within, const = active_lists(cs, thr)
    combos = _combos(tuple((within + 1).tolist()))
    if combos is None:
        return None
    totals = cs[active, combos].sum(axis=1) + const
    order = np.argsort(totals, kind="stable")[:n]
    assign = lone_tuples(tups, active, combos[order])
    return softmax_hypotheses(list(assign), totals[order].tolist())
