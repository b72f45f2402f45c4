"""The association's consensus path for many cameras (issue 18): tuples built, not enumerated.

With M cameras a marker's exhaustive table has J^M tuples (J options per camera: miss or one of
its gated detections), 4,096 at 12 cameras. Many cameras make that search unnecessary: a
marker's true views triangulate to one point, so the point found from its unambiguous views
tells which option every camera should take. Per marker, vectorised over all markers:

1. the *centre* tuple: triangulate the sure views (a marker's only candidate in a camera,
   gated by no other marker), then in every camera take the option minimising its pair or
   miss cost plus the reprojection term ``r^2 / (2 sigma^2)`` of the point (px, the P_R
   residual of that view); again from the centre's own point where it dropped a seed view.
   Markers with fewer than three sure views whose centre leaves candidates out try the points
   of every pair of their cheapest candidates instead (RANSAC-like) and keep the one the
   other views agree with best;
2. its *neighbours*: the centre with one camera's option changed (to miss, to another
   candidate, or a view added), kept where their cost estimated from the centre's point
   (O(1) each) is within ``prune_gap`` + PRUNE_MARGIN of the centre's; the all-miss tuple; a
   second point from the candidates the centre leaves
   (:func:`consensus_clutter.second_point`); and, for markers whose centres compete for a
   detection, the centre among the detections no other centre takes (:func:`exclusive`):
   at most 4 + M (J - 1) tuples;
3. every kept tuple scored by the paper's terms exactly as the tables score theirs (per-camera
   P_C, P_D and P_FA costs, ``-ln P_R`` by triangulation, the 3D-clutter arbitration
   (:mod:`~gamodel.track.association.consensus_clutter`) and the absence term). Where a
   neighbour beats its centre, the marker re-centres on it and its list is built again.

The per-marker lists then enter the tables' search (lone markers' n-best merge; conflict-free
picks for markers whose listed tuples share a detection;
:mod:`~gamodel.track.association.search`). The work per marker is O(M J) for the centre and the
estimates plus O(M) per kept tuple (a few kept per marker), instead of J^M triangulations.
Hypotheses two or more camera changes away from a centre are not listed: such a change costs
a consistent view (about 15 nats against ``prune_gap`` = 10) or a swap the reprojection term
rejects. Tested against the exhaustive tables where those are small, and against the capped
search where they are not.
"""

from __future__ import annotations

import numpy as np

from gamodel.track.association import consensus_clutter
from gamodel.track.association.consensus_frame import (Frame, allowed_options, best_options, dets,
                                                       gather, option_scores, points, score)
from gamodel.track.association.costs import with_absence
from gamodel.track.association.fast import merge_lone
from gamodel.track.association.murty import union_labels
from gamodel.track.association.search import assemble, coupled_parts, top_lists

__all__ = ["applies", "associate", "centre", "neighbours", "tables", "groups", "PAIR_CANDIDATES",
           "PRUNE_MARGIN"]

PAIR_CANDIDATES = 8  # a weak marker's pair search draws from its cheapest 8 candidates (28 pairs)
PRUNE_MARGIN = 1.0  # nats: slack for the estimate of a neighbour's cost (the point not re-fitted)


def applies(grid, limit: int) -> bool:
    """Whether a frame on this :class:`~gamodel.track.association.gating.DenseGrid` takes the
    consensus path: its exhaustive per-marker tables would exceed ``limit`` tuples."""
    ins = grid.inside
    if ins.shape[1] == 0 or ins.shape[2] == 0:
        return False
    J = 1 + int(ins.sum(axis=2).max())
    return float(J) ** ins.shape[0] > limit


def _seed(frame: Frame):
    """(seed option tuples (N, M), sure views per marker (N,)): each marker's sure views (its
    only candidate, gated by no other marker) where it has two or more, else its first
    candidate in every camera."""
    M, N, J = frame.det.shape
    if J == 1:
        return np.zeros((N, M), dtype=int), np.zeros(N, dtype=int)
    first = frame.det[:, :, 1]                                           # (M, N)
    only = (first >= 0) & (frame.det[:, :, 2] < 0 if J > 2 else True)
    sure = only & ~frame.shared[np.arange(M)[:, None], np.maximum(first, 0)]
    count = sure.sum(axis=0)
    return np.where(count[None, :] >= 2, sure, first >= 0).astype(int).T, count


def _pair_centre(frame: Frame, rows: np.ndarray, allowed=None):
    """(option tuples (n, M), option scores (n, M, J) as :func:`best_options`) of the markers
    ``rows`` (n,) built around the best point of a pair of their candidates (RANSAC-like, over
    every pair in two cameras of their PAIR_CANDIDATES cheapest candidates): a pair's point
    scores the sum over cameras of the least option cost plus reprojection term, and the
    lowest sum's options win; then once more from that tuple's point. Only options
    ``allowed`` (M, N, J) bool (None: all) take part."""
    M, N, J = frame.det.shape
    cost = frame.cost if allowed is None else np.where(allowed, frame.cost, np.inf)
    flat = cost[:, rows, 1:].transpose(1, 0, 2).reshape(rows.size, -1)   # (n, M (J-1))
    L = min(PAIR_CANDIDATES, flat.shape[1])
    idx = np.argsort(flat, axis=1, kind="stable")[:, :L]
    cam, opt = idx // (J - 1), idx % (J - 1) + 1
    ia, ib = np.triu_indices(L, 1)
    usable = (cam[:, ia] != cam[:, ib]) & np.isfinite(np.take_along_axis(flat, idx, 1)[:, ib])
    tup = np.zeros((rows.size, ia.size, M), dtype=int)
    r, p = np.arange(rows.size)[:, None], np.arange(ia.size)[None, :]
    tup[r, p, cam[:, ia]], tup[r, p, cam[:, ib]] = opt[:, ia], opt[:, ib]
    X, ok = points(frame, tup, rows)
    sc = option_scores(frame, X, ok & usable, rows)                      # (n, pairs, M, J)
    if allowed is not None:
        sc = np.where(allowed_options(allowed, rows)[:, None], sc, np.inf)
    total = np.where(ok & usable, sc.min(axis=-1).sum(axis=-1), np.inf)
    opt = np.argmin(sc[np.arange(rows.size), np.argmin(total, axis=1)], axis=-1)
    return best_options(frame, *points(frame, opt, rows), allowed, rows)


def centre(frame: Frame):
    """(centre option tuples (N, M), the option scores (N, M, J) they were chosen by): from the
    seed's point, per camera the option of least cost plus reprojection term (again from the
    centre's own point where it dropped a seed view). A marker with fewer than three sure views
    (too few to outvote a wrong one) whose centre then leaves two or more of its cameras'
    candidates out (or has fewer than two views) takes the pair search's tuple instead."""
    seed, sure = _seed(frame)
    opt, sc = best_options(frame, *points(frame, seed))
    # a seed view the centre drops was wrong and pulled the seed's point, which may have
    # rejected right views: those markers choose again from their centre's own point
    redo = np.flatnonzero(((seed > 0) & (opt == 0)).any(axis=1) & ((opt > 0).sum(axis=1) >= 2))
    if redo.size:
        opt[redo], sc[redo] = best_options(frame, *points(frame, opt[redo], redo), rows=redo)
    if frame.det.shape[2] > 1:
        cams = (frame.det[:, :, 1] >= 0).sum(axis=0)                     # cameras with candidates
        weak = np.flatnonzero((sure < 3) & ((opt > 0).sum(axis=1) < np.maximum(cams - 1, 2)))
        if weak.size:
            opt[weak], sc[weak] = _pair_centre(frame, weak)
    return opt, sc


def _taken(frame: Frame, mid: np.ndarray):
    """(allowed (M, N, J) bool: options whose detection no other marker's centre takes,
    conflicted (N,) bool: markers whose centre takes a detection another centre takes too)."""
    M, N, J = frame.det.shape
    D = dets(frame, mid).T                                               # (M, N)
    Q1 = frame.shared.shape[1] + 1                                       # detections and "none"
    flat = (np.arange(M)[:, None] * Q1 + np.where(D >= 0, D, Q1 - 1)).ravel()
    count = np.bincount(flat, minlength=M * Q1).reshape(M, Q1)
    count[:, -1] = 0
    cam = np.arange(M)[:, None, None]
    others = count[cam, frame.det] - ((frame.det == D[:, :, None]) & (frame.det >= 0))
    conflicted = ((count[np.arange(M)[:, None], D] > 1) & (D >= 0)).any(axis=0)
    return (frame.det >= 0) & (others == 0), conflicted


def exclusive(frame: Frame, mid: np.ndarray) -> np.ndarray:
    """Option tuples (N, M): for markers whose centre mid (N, M) shares a detection with another
    marker's centre (two markers close in several views may both centre on one of them), the
    pair search's tuple among the detections no other centre takes; the centre elsewhere."""
    allowed, conflicted = _taken(frame, mid)
    out = mid.copy()
    rows = np.flatnonzero(conflicted)
    if rows.size:
        out[rows] = _pair_centre(frame, rows, allowed)[0]
    return out


def pick(arr: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """``np.take_along_axis(arr, idx, axis=2)`` for arr (N, M, J) and idx (N, M, K), as one flat
    take (take_along_axis builds its index grids at every call)."""
    N, M, J = arr.shape
    flat = (np.arange(N * M) * J).reshape(N, M, 1) + idx
    return np.take(np.ascontiguousarray(arr).reshape(-1), flat)


def alternatives(opt: np.ndarray, J: int) -> np.ndarray:
    """The J - 1 options (N, M, J - 1) other than opt (N, M) in every camera, in order."""
    k = np.arange(J - 1)
    return k[None, None, :] + (k[None, None, :] >= opt[:, :, None])


def neighbours(opt: np.ndarray, J: int) -> np.ndarray:
    """Option tuples (N, T, M), T = 2 + M (J - 1): the centre opt (N, M), the centre with camera
    m's option replaced by each of the J - 1 others (camera by camera), the all-miss tuple."""
    N, M = opt.shape
    k = np.arange(J - 1)
    alt = alternatives(opt, J)
    out = np.repeat(opt[:, None, :], 2 + M * (J - 1), axis=1)
    rows = 1 + np.arange(M)[:, None] * (J - 1) + k[None, :]               # (M, J-1)
    out[:, rows, np.arange(M)[:, None]] = alt
    out[:, -1] = 0
    return out


def _listed(mid, second, alone, keep) -> np.ndarray:
    """``keep`` (N, T) without the tuples listed twice, each once: T = 2 + M (J - 1) + 2 (the
    neighbours of mid (N, M), the all-miss tuple, second, alone). A centre with no view is the
    all-miss tuple; with one view, its drop-that-view neighbour is (the all-miss column stays).
    The second point shares no detection with the centre (so it is no neighbour); ``alone``
    one camera off the centre is that neighbour (kept whatever its estimate), on the centre or
    without views it is listed already. O(N M)."""
    N, M = mid.shape
    J = (keep.shape[1] - 4) // M + 1
    keep = keep.copy()
    views = (mid > 0).sum(axis=1)
    keep[views == 0, -3] = False
    one = np.flatnonzero(views == 1)
    keep[one, 1 + np.argmax(mid[one] > 0, axis=1) * (J - 1)] = False   # option 0 is alternative 0
    keep[:, -2] &= (second > 0).sum(axis=1) >= 2
    diff = alone != mid
    nd = diff.sum(axis=1)
    keep[:, -1] &= (nd >= 2) & ((alone > 0).sum(axis=1) > 0) & (alone != second).any(axis=1)
    d1 = np.flatnonzero(nd == 1)
    m = np.argmax(diff[d1], axis=1)
    j = alone[d1, m]
    keep[d1, 1 + m * (J - 1) + j - (j > mid[d1, m])] = True
    return keep


def _promising(frame: Frame, mid: np.ndarray, sc: np.ndarray, cfg, extra: int) -> np.ndarray:
    """(N, T) bool: the neighbours of the centres mid (N, M) (then ``extra`` tuples, kept) worth
    scoring exactly. A neighbour's cost is estimated from the option scores sc (N, M, J) the
    centre was chosen by (its changed view's cost plus reprojection term replacing the
    centre's; the point not re-fitted, which moves it by about one view in K); it is kept when
    within ``cfg.prune_gap`` + PRUNE_MARGIN of the centre's estimate (the search drops
    hypotheses beyond prune_gap of the best). O(1) per neighbour."""
    N, M = mid.shape
    J = frame.det.shape[2]
    sc = sc if cfg.use_pr else frame.cost.transpose(1, 0, 2)
    delta = (pick(sc, alternatives(mid, J)) - pick(sc, mid[:, :, None])).reshape(N, -1)
    keep = np.ones((N, 2 + M * (J - 1) + extra), dtype=bool)
    keep[:, 1:1 + delta.shape[1]] = ~(delta > cfg.prune_gap + PRUNE_MARGIN)   # NaN: keep
    return keep


def _camera_sums(frame: Frame, mid: np.ndarray, extra: np.ndarray) -> np.ndarray:
    """Per-camera cost sums (N, T) of the neighbours of mid (N, M) (each the centre's sum with
    one camera's cost replaced: O(1) per neighbour) and of the ``extra`` tuples (N, E, M)."""
    M, N, J = frame.det.shape
    cost = frame.cost.transpose(1, 0, 2)                                 # (N, M, J)
    own = pick(cost, mid[:, :, None])                                    # (N, M, 1)
    base = own.sum(axis=(1, 2))[:, None]
    swap = (pick(cost, alternatives(mid, J)) - own).reshape(N, -1)
    more = gather(frame.cost, extra).sum(axis=2)                         # (N, E)
    return np.concatenate([base, base + swap, more], axis=1)


def tables(frame: Frame, cfg):
    """Scored per-marker lists: tot (N, T) tuple costs (nats) and tup (N, T, M) detections.
    Where a neighbour beats its centre (the centre's point misjudged a view: e.g. two views
    that triangulate poorly, so that adding either of two right views looks expensive until
    both are in), the markers re-centre on it and the lists are built once more (one step of
    local search)."""
    mid, sc = centre(frame)
    tot, tup, opt = _lists(frame, mid, sc, cfg)
    T = 2 + frame.det.shape[0] * (frame.det.shape[2] - 1)              # centre and neighbours
    best = np.argmin(tot[:, :T - 1], axis=1)
    moved = np.flatnonzero((best > 0) & (tot[np.arange(len(best)), best] < tot[:, 0]))
    if moved.size:
        mid = mid.copy()
        mid[moved] = opt[moved, best[moved]]
        sc = option_scores(frame, *points(frame, mid))
        tot, tup, _ = _lists(frame, mid, sc, cfg)
    return tot, tup


def _lists(frame: Frame, mid: np.ndarray, sc: np.ndarray, cfg):
    """(tot (N, T), tup (N, T, M), opt (N, T, M)): the scored lists around the centres mid
    (N, M), their neighbours pruned by the option scores sc (N, M, J)."""
    M, N, J = frame.det.shape
    second = consensus_clutter.second_point(frame, mid)                  # (N, M)
    alone = mid if not frame.shared.any() else exclusive(frame, mid)     # nothing to share
    opt = np.concatenate([neighbours(mid, J), second[:, None], alone[:, None]],
                         axis=1)                                         # (N, T, M)
    keep = _listed(mid, second, alone, _promising(frame, mid, sc, cfg, extra=2))
    tot = np.where(keep, _camera_sums(frame, mid, opt[:, -3:]), np.inf)
    live = np.nonzero(tot < np.inf)                      # gather and score the kept ones only
    tup = np.full(opt.shape, -1)
    tup[live] = gather(frame.det, opt[live], live[0])
    if cfg.use_pr and M > 1:
        tot[live] -= score(frame, opt[live][:, None], live[0])[0][:, 0]
        if cfg.clutter_density > 0:
            tot += consensus_clutter.terms(frame, opt, second, cfg)
    if cfg.p_absent > 0:
        with_absence(tot, (tup < 0).all(axis=2), cfg.p_absent)
    return tot, tup, opt


def groups(tot: np.ndarray, tup: np.ndarray) -> list:
    """Marker groups (lists, two or more markers each) whose listed tuples (tot (N, T) finite,
    tup (N, T, M)) give one detection to two markers: only they need conflict-free picks.
    Markers that merely gate a common detection but never list it both are independent."""
    N, T, M = tup.shape
    n, t = np.nonzero(tot < np.inf)
    views = tup[n, t]                                                    # (U, M)
    u, m = np.nonzero(views >= 0)
    Q1 = int(views.max(initial=0)) + 1
    key = np.unique((m * Q1 + views[u, m]) * N + n[u])                   # (camera, det, marker)
    det, marker = key // N, key % N
    dup = np.flatnonzero(det[1:] == det[:-1])
    if dup.size == 0:
        return []
    labels = np.array(union_labels(N, zip(marker[dup].tolist(), marker[dup + 1].tolist())))
    found = [np.flatnonzero(labels == g).tolist() for g in np.unique(labels)]
    return [g for g in found if len(g) > 1]


def associate(grid, pd, valid, rig, image_sizes, cfg):
    """(hypotheses as ``Associator.associate``, coupled groups) of a frame on the dense grid
    (rig ``TupleScorer.rig``, cfg the :class:`AssociationConfig`, pr_sigma_px resolved)."""
    frame = Frame(grid, pd, valid, rig, image_sizes, cfg)
    tot, tup = tables(frame, cfg)
    M, N = valid.shape
    coupled = groups(tot, tup) if frame.shared.any() else []
    if not coupled:
        out = merge_lone(tot, tup, cfg.n_best)
        if out is not None:
            return out, 0
    parts, lone = coupled_parts(tot, tup, np.arange(N), coupled, cfg)
    table = top_lists(tot[lone], tup[lone], cfg.n_best)
    return assemble(np.flatnonzero(lone), table, parts, (M, N), cfg.n_best), len(coupled)
