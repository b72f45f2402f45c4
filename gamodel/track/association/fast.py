"""The association's fast path for the common frame (gamodel.track.association.associator.Associator).

Applies when, in every camera, no marker gates more than one detection and no detection is
gated by more than one marker: then nothing is coupled, every marker's options per camera are
"miss" or its one candidate, and the joint n best are the n smallest sums of independent
per-marker lists. This computes exactly what the general path computes for such a frame
(per-marker tuple tables with the same arithmetic, the same P_R triangulation, the same
sorting; the n-best merge enumerates the few entries that can appear instead of running a
heap), in a fixed few dozen numpy calls on (M, N) arrays instead of flat pair lists.
Tested against the general path (``Associator(fast=False)``).
"""

from __future__ import annotations

from math import prod

import numpy as np

from gamodel.vision.projection import undistort
from gamodel.track.association import clutter3d
from gamodel.track.association.hypotheses import softmax_hypotheses
from gamodel.vision.triangulate import TupleScorer

_LOG2PI = float(np.log(2.0 * np.pi))
MAX_ENUM = 4096  # joint hypotheses enumerated in the merge; above: the general path
_BITS: dict = {}


def applies(grid, M: int, max_combinations: int):
    """Which fast path the frame on this :class:`gamodel.track.association.gating.DenseGrid` takes: None
    (the general path), "independent" (nothing coupled) or "coupled" (at most one candidate
    per camera and marker, but some detection gated by two markers)."""
    ins = grid.inside
    if ins.shape[2] == 0 or ins.shape[1] == 0 or 2 ** M > max_combinations:
        return None
    if ins.sum(axis=2).max() > 1:
        return None
    return "independent" if ins.sum(axis=1).max() <= 1 else "coupled"


def _bits(M: int):
    """Tuple digits: (dig (M, 2^M) int, bits (2^M, M) bool, views (2^M,) int), tuple c giving
    camera m its candidate when bit m is set (camera 0 most significant, as np.indices)."""
    if M not in _BITS:
        dig = np.indices((2,) * M).reshape(M, -1)
        _BITS[M] = (dig, dig.T.astype(bool), dig.sum(axis=0))
    return _BITS[M]


_COMBOS: dict = {}


def _combos(sizes: tuple):
    """Index tuples (C, len(sizes)) in lexicographic order (as np.indices), None above MAX_ENUM."""
    if sizes not in _COMBOS:
        if prod(sizes) > MAX_ENUM:
            return None
        if len(_COMBOS) > 512:
            _COMBOS.clear()
        _COMBOS[sizes] = np.indices(sizes).reshape(len(sizes), -1).T
    return _COMBOS[sizes]


def associate(assoc, grid, pd, valid, cams_packed, image_sizes, mode="independent"):
    """The n best joint hypotheses (as ``Associator.associate``) or None when the merge would
    need the general machinery (fewer finite alternatives than n - 1, or too many ties).
    mode "coupled" (see :func:`applies`): the tables are built here, the coupled groups and
    the merge are the general path's (``Associator._coupled_part``, ``_assemble``)."""
    M = valid.shape[0]
    ins = grid.inside
    has = ins.any(axis=2)                                                 # (M, N)
    det = np.where(has, ins.argmax(axis=2), -1)
    d2 = np.where(ins, grid.d2, 0.0).sum(axis=2)                         # the one gated d1^2
    pd = assoc._pd(pd, valid)
    area = np.prod(np.asarray(image_sizes, dtype=float), axis=1)
    log_fa = np.log(max(assoc.false_alarm_rate, 1e-12) / area)
    ll = -0.5 * d2 - _LOG2PI - 0.5 * grid.logdet
    pair = np.where(has, -(np.log(np.where(has, pd, 1.0)) + ll - log_fa[:, None]), np.inf)
    cost = np.stack([-np.log1p(-pd), pair], axis=-1)                      # (M, N, 2)
    dig, bits, views = _bits(M)
    tot = cost[np.arange(M)[:, None], :, dig].sum(axis=0)                 # (2^M, N)
    if assoc.use_pr and M > 1:
        _add_pr(assoc, tot, grid, det, has, views, bits, cams_packed, (pd, log_fa))
    if getattr(assoc, "p_absent", 0.0) > 0:
        from gamodel.track.association.associator import with_absence
        with_absence(tot, np.broadcast_to((views == 0)[:, None], tot.shape), assoc.p_absent)
    if mode == "coupled":
        return _coupled(assoc, grid, tot.T, bits, det, has)
    return _merge(tot.T, bits, det, assoc.n_best)


def _coupled(assoc, grid, tot, bits, det, has):
    """The general path's groups and merge on the tables tot (N, T) (one candidate per camera
    and marker, so the tuples are bits (T, M) of the candidates det (M, N))."""
    M, N = det.shape
    markers, coupled, _ = assoc._split(grid.pairs(), has.astype(int), M, N)
    tot = tot[markers]
    tup = np.where(bits[None], det.T[markers, None, :], -1)              # (n, T, M)
    in_group = np.zeros(markers.size, dtype=bool)
    parts = []
    for g in coupled:
        in_group[g] = True
        parts.append(assoc._coupled_part(tot[g], tup[g], markers[g]))
    table = assoc._lone_lists(tot[~in_group], tup[~in_group])
    assoc._n_coupled = len(coupled)
    return assoc._assemble(markers[~in_group], table, parts, M, N)


def _add_pr(assoc, tot, grid, det, has, views, bits, cams_packed, pd_fa):
    """tot (2^M, N) -= ln P_R of every finite tuple with >= 2 views, += the 3D clutter term
    when ``assoc.clutter_density`` > 0 (in place); pd_fa = (P_D (M, N), ln lambda (M,))."""
    ok = (tot < np.inf) & (views >= 2)[:, None]
    tc, nc = np.nonzero(ok)
    if tc.size == 0:
        return
    M = det.shape[0]
    rig = assoc._rig(cams_packed)
    cams, f = rig[0], rig[2]
    uv = grid.pad[np.arange(M)[:, None], np.maximum(det, 0)]             # (M, N, 2)
    xy = (uv - cams[:, None, 2:4]) / f[:, None]
    for m in rig[3]:                                                      # distorted cameras
        xy[m, has[m]] = undistort(uv[m, has[m]], cams[m], 4)
    xy[~has] = 0.0
    v = bits[tc]
    t = np.repeat(nc[:, None], M, axis=1)
    scorer = TupleScorer.from_points(xy, rig)
    log_pr, scale = scorer.consistency(t, v, range(M), assoc.pr_sigma_px)
    tot[tc, nc] -= log_pr
    if assoc.clutter_density > 0 and (has.sum(axis=0) >= 4).any():  # else no two points
        dig = _bits(M)[0]
        terms = clutter3d.tuple_log_terms(clutter3d.option_terms(*pd_fa, 2), dig)   # (N, 2^M)
        o = np.zeros(tot.shape[::-1])
        o[nc, tc] = clutter3d.opportunity(np.log(assoc.clutter_density), assoc.pr_sigma_px,
                                          log_pr, scale, views[tc], terms[nc, tc])
        shared = (grid.inside.sum(axis=1) > 1)[np.arange(M)[:, None], np.maximum(det, 0)] & has
        o[(shared.T[:, None, :] & bits[None]).any(axis=2)] = 0.0  # see clutter3d.shared_tuples
        tot += clutter3d.point_terms(o, dig, 2).T


def _merge(tot, bits, det, n):
    """n best sums of independent per-marker lists tot (N, T): hypotheses or None."""
    N, T = tot.shape
    k = min(n, T)
    r = np.arange(N)[:, None]
    if T > 4 * k:  # as Associator._lone_lists
        idx = np.argpartition(tot, k - 1, axis=1)[:, :k]
        idx = idx[r, np.argsort(tot[r, idx], axis=1, kind="stable")]
    else:
        idx = np.argsort(tot, axis=1, kind="stable")[:, :k]
    cs = tot[r, idx]                                                      # (N, k) sorted
    if n == 1:
        active, combos = [], np.zeros((1, 0), dtype=int)
    else:  # the rule of murty.merge_sums, on Python floats (N x k is tiny)
        rows = cs.tolist()
        excess = [[x - row[0] for x in row[1:]] for row in rows]
        fin = sorted(d for ex in excess for d in ex if d < np.inf)
        if len(fin) < n - 1:
            return None
        thr = fin[n - 2]
        cnt = [sum(d <= thr for d in ex) for ex in excess]
        active = [i for i, c in enumerate(cnt) if c]
        combos = _combos(tuple(cnt[i] + 1 for i in active))
        if combos is None:
            return None
    const = float(cs[:, 0].sum() - cs[active, 0].sum())
    totals = cs[active, combos].sum(axis=1) + const
    order = np.argsort(totals, kind="stable")[:n]
    pick = np.zeros((order.size, N), dtype=int)
    pick[:, active] = combos[order]
    chosen = bits[idx[np.arange(N), pick]]                                # (H, N, M)
    assign = np.where(chosen.transpose(0, 2, 1), det[None], -1)
    return softmax_hypotheses(list(assign), totals[order].tolist())
