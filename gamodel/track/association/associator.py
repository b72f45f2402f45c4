"""The paper's multi-camera data association (Ringer & Lasenby 2000, section 4), made precise.

Costs are negative log-likelihood ratios (lower is better). In camera m:

* gated pair (marker n, detection q): ``-[ln P_D + ln N(z_q; uv_n, S_n) - ln lambda_m]``, with
  ``lambda_m = false_alarm_rate / (w h)`` the false-alarm density (px^-2), the P_FA term:
  every detection not given to a marker is a false alarm, so after dividing the frame
  likelihood by ``lambda^Q`` only assigned pairs carry it;
* marker n missed: ``-ln(1 - P_D)``; markers not ``valid`` in the camera are missed at cost 0.

P_R scores a marker's multi-view consistency: the detections a joint hypothesis gives one
marker in K >= 2 cameras are triangulated (linear DLT) and ``ln P_R = -sum_k r_k^2 /
(2 sigma_R^2)`` with the reprojection residuals r_k (ideal pixels). A joint hypothesis costs
the sum of its per-camera costs minus its P_R terms.

Search (an exact restructuring of "B best per camera, then the B^M combinations"; see
docs/tracking_association.md):

1. Per-marker tables: the joint cost is a sum over markers of ``c_n(t_n)`` (its per-camera
   costs plus its P_R) where ``t_n`` (M,) is the detection tuple marker n receives; every tuple
   of every marker (``prod_m (1 + gated_mn)``, usually 8) is scored at once, with one batched
   triangulation for the whole frame.
2. Markers sharing no gated detection are independent: the joint n best are the n smallest
   sums of per-marker lists (``murty.merge_sums``).
3. Coupled groups (markers sharing a gated detection): the n best conflict-free picks of one
   tuple per marker (greedy bound, ``prune_gap`` pruning, product grown marker by marker).
4. Groups too large for tables: Murty's k-best (``murty.k_best_sparse``) per camera, then all
   ``prod B_m`` combinations (or a beam search above ``max_combinations``).
"""

from __future__ import annotations

import time
from math import comb, factorial, prod

import numpy as np

from gamodel.track.association import clutter3d, fast as assoc_fast
from gamodel.track.association.gating import dense_grid, gate_pairs
from gamodel.track.association.hypotheses import JointHypothesis
from gamodel.track.association.hypotheses import softmax_hypotheses as _softmax_hypotheses
from gamodel.track.association.murty import k_best_sparse, merge_sums, union_labels
from gamodel.track.association.picks import conflict_free_kbest
from gamodel.vision.triangulate import TupleScorer

__all__ = ["JointHypothesis", "Associator", "NearestNeighbourAssociator", "count_combinations"]

_LOG2PI = float(np.log(2.0 * np.pi))


def with_absence(tot: np.ndarray, none: np.ndarray, p_absent: float) -> None:
    """A marker is absent from the whole frame with probability p_absent (a real recording's
    gap: the marker fell off, or no camera saw it): its "missed everywhere" tuple (``none``,
    the same shape as tot) costs ``-ln((1 - p) prod_m (1 - P_D) + p)`` and every other tuple
    ``-ln(1 - p)`` more (in place)."""
    tot[none] = -np.logaddexp(np.log1p(-p_absent) - tot[none], np.log(p_absent))
    tot[~none] -= np.log1p(-p_absent)


def count_combinations(N: int, Q_list) -> int:
    """Exact number of joint hypotheses for N markers and Q_m detections per camera.

    Per camera: partial one-to-one maps markers -> detections, ``sum_k C(N,k) C(Q,k) k!``
    (k markers detected; the other markers missed, the other detections false alarms); the
    cameras multiply. N = 8, Q = (7, 7, 7) gives 6.13e16 as in the paper.
    """
    total = 1
    for Q in Q_list:
        total *= sum(comb(N, k) * comb(int(Q), k) * factorial(k) for k in range(min(N, int(Q)) + 1))
    return total


def _link_markers(fp, N):
    """Block label (N,) per marker: markers sharing a gated detection in a camera are linked."""
    key = fp.cam * (int(fp.cols.max(initial=0)) + 1) + fp.cols
    order = np.argsort(key, kind="stable")
    dup = np.flatnonzero(key[order][1:] == key[order][:-1])
    if dup.size == 0:
        return np.arange(N)
    rows = fp.rows[order]
    return np.array(union_labels(N, zip(rows[dup].tolist(), rows[dup + 1].tolist())))


def _option_table(fp, pair, miss, counts, single):
    """Options of independent markers: cost (M, n, J) and detection (M, n, J); option 0 = miss."""
    M, N = miss.shape
    local = np.full(N, -1)
    local[single] = np.arange(single.size)
    flat = counts.ravel()
    group = fp.cam * N + fp.rows                                       # pairs sorted by group
    j = 1 + np.arange(group.size) - (np.cumsum(flat) - flat)[group]
    sel = local[fp.rows] >= 0
    J = 1 + int(counts[:, single].max(initial=0))
    cost = np.full((M, single.size, J), np.inf)
    det = np.full((M, single.size, J), -1)
    cost[:, :, 0] = miss[:, single]
    at = (fp.cam[sel], local[fp.rows[sel]], j[sel])
    cost[at] = pair[sel]
    det[at] = fp.cols[sel]
    return cost, det


_DIGITS: dict = {}


def _digits(J: int, M: int) -> np.ndarray:
    """Mixed-radix digits (M, J^M): column c lists the option index per camera of combination c."""
    if (J, M) not in _DIGITS:
        _DIGITS[(J, M)] = np.indices((J,) * M).reshape(M, -1)
    return _DIGITS[(J, M)]


def _grid(cost, det):
    """All option combinations over cameras: totals (n, J^M) and detection tuples (n, J^M, M)."""
    M, n, J = cost.shape
    cam = np.arange(M)[:, None]
    dig = _digits(J, M)                                               # (M, J^M)
    return cost[cam, :, dig].sum(axis=0).T, det[cam, :, dig].transpose(2, 1, 0)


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


class Associator:
    """Multi-camera association: per-camera Murty k-best, P_R over camera combinations.

    B: hypotheses kept per camera for coupled markers; n_best: joint hypotheses returned;
    gate_prob: chi-square gate probability; pd0: P_D used when ``pd`` is None;
    false_alarm_rate: expected false alarms per camera per frame (uniform over the image);
    use_pr: add the triangulation term; pr_sigma_px: per-view reprojection residual std (px) of
    a correct multi-view assignment; p_absent: probability that a marker is not in the frame at
    all (:func:`with_absence`; 0: the paper's model, every marker present; not on the Murty
    path); max_combinations / beam_width: exhaustive-scoring limit
    (per block, and per independent marker) and the beam size above it; prune_gap: joint
    hypotheses of a coupled group (and per-camera hypotheses on the Murty path) costing more
    than the best + prune_gap nats are not kept (odds below e^-prune_gap; the best is exact);
    tables=False sends every group through the Murty path (the paper's algorithm, for comparison);
    fast=False skips the fast path for uncoupled frames (``assoc_fast``; identical results);
    clutter_density: unmodelled 3D points per m^3 near the body (real markers the model does
    not track), 0 = the paper's independent 2-D false alarms only (see
    :mod:`gamodel.track.association.clutter3d`; not applied to groups on the Murty path).
    """

    def __init__(self, B: int = 8, n_best: int = 5, gate_prob: float = 0.9999, pd0: float = 0.95,
                 false_alarm_rate: float = 1.0, use_pr: bool = True, pr_sigma_px: float = 1.0,
                 max_combinations: int = 4096, beam_width: int = 256, prune_gap: float = 10.0,
                 tables: bool = True, fast: bool = True, clutter_density: float = 0.0,
                 p_absent: float = 0.0):
        self.B, self.n_best, self.gate_prob, self.pd0 = int(B), int(n_best), gate_prob, pd0
        self.false_alarm_rate, self.use_pr, self.pr_sigma_px = false_alarm_rate, use_pr, pr_sigma_px
        self.max_combinations, self.beam_width = int(max_combinations), int(beam_width)
        self.prune_gap, self.tables, self.fast = float(prune_gap), bool(tables), bool(fast)
        self.clutter_density = float(clutter_density)
        self.p_absent = float(p_absent)
        self.last_timings: dict = {}

    def associate(self, uv_pred, S, pd, valid, detections, cams_packed, image_sizes):
        """The n best joint hypotheses of one frame.

        uv_pred (M, N, 2) px predicted marker images; S (M, N, 2, 2) px^2 innovation
        covariances; pd (M, N) detection probabilities (or None = pd0); valid (M, N) bool
        (marker expected in the image); detections: list of M arrays (Q_m, 2) px;
        cams_packed (M, 21); image_sizes (M, 2) (width, height) px.
        Returns a list of :class:`JointHypothesis`, best first, probs summing to 1.
        ``last_timings`` then holds seconds per stage: gate (gating and costs), independent
        (per-marker tuple tables, their P_R and the coupled groups), kbest (groups on the Murty
        path: per-camera k-best + combinations), merge, combine (all after gating), total; and
        the counts n_coupled, n_blocks (Murty-path groups).
        """
        t0 = time.perf_counter()
        valid = np.asarray(valid, dtype=bool)
        M, N = valid.shape
        uv_pred, S = np.asarray(uv_pred, float), np.asarray(S, float)
        grid = dense_grid(uv_pred, S, detections, self.gate_prob, valid)
        mode = assoc_fast.applies(grid, M, self.max_combinations) if \
            self.fast and self.tables and grid is not None else None
        if mode is not None:
            t1 = time.perf_counter()
            self._n_coupled = 0
            out = assoc_fast.associate(self, grid, pd, valid, cams_packed, image_sizes, mode)
            if out is not None:
                t2 = time.perf_counter()
                self.last_timings = {"gate": t1 - t0, "independent": t2 - t1, "kbest": 0.0,
                                     "merge": 0.0, "combine": t2 - t1, "total": t2 - t0,
                                     "n_coupled": self._n_coupled, "n_blocks": 0}
                return out
        fp = grid.pairs() if grid is not None else gate_pairs(uv_pred, S, detections,
                                                              self.gate_prob, valid)
        pd = self._pd(pd, valid)
        pair, miss = self._costs(fp, pd, image_sizes)
        t1 = time.perf_counter()
        frame = TupleScorer(detections, self._rig(cams_packed), (fp.cam, fp.cols))
        counts = np.bincount(fp.cam * N + fp.rows, minlength=M * N).reshape(M, N)
        markers, coupled, big = self._split(fp, counts, M, N)
        parts, lone = [], markers
        if markers.size:
            tot, tup = self._tables(fp, pair, miss, counts, markers, frame,
                                    (pd, self._log_fa(image_sizes)))
            in_group = np.zeros(markers.size, dtype=bool)
            for g in coupled:
                in_group[g] = True
                parts.append(self._coupled_part(tot[g], tup[g], markers[g]))
            lone = markers[~in_group]
            table = self._lone_lists(tot[~in_group], tup[~in_group])
        else:
            table = (np.zeros((0, 1)), None)
        t2 = time.perf_counter()
        if big:
            parts += self._blocks(fp, pair, miss, big, frame)
        t3 = time.perf_counter()
        out = self._assemble(lone, table, parts, M, N)
        t4 = time.perf_counter()
        self.last_timings = {"gate": t1 - t0, "independent": t2 - t1, "kbest": t3 - t2,
                             "merge": t4 - t3, "combine": t4 - t1, "total": t4 - t0,
                             "n_coupled": len(coupled), "n_blocks": len(big)}
        return out

    def _rig(self, cams):
        """Camera constants, recomputed only when the cameras change."""
        cached = getattr(self, "_rig_cache", None)
        if cached is None or cached[0].shape != np.shape(cams) or not np.array_equal(cached[0], cams):
            self._rig_cache = cached = TupleScorer.rig(cams)
        return cached

    def _pd(self, pd, valid):
        pd = np.full(valid.shape, self.pd0) if pd is None else np.asarray(pd, dtype=float)
        return np.where(valid, np.minimum(np.maximum(pd, 1e-4), 1.0 - 1e-6), 0.0)

    def _log_fa(self, image_sizes):
        """ln lambda_m (M,): the false-alarm density per camera (px^-2)."""
        area = np.prod(np.asarray(image_sizes, dtype=float), axis=1)
        return np.log(max(self.false_alarm_rate, 1e-12) / area)

    def _costs(self, fp, pd, image_sizes):
        """Pair costs (P,) and miss costs (M, N)."""
        log_fa = self._log_fa(image_sizes)
        ll = -0.5 * fp.d2 - _LOG2PI - 0.5 * fp.logdet[fp.cam, fp.rows]
        return -(np.log(pd[fp.cam, fp.rows]) + ll - log_fa[fp.cam]), -np.log1p(-pd)

    def _split(self, fp, counts, M, N):
        """Partition markers: (table markers (n_t,) int, coupled groups among them as lists of
        row indices into the table, coupled groups too large for tables as marker lists)."""
        labels = _link_markers(fp, N)
        fits = (1.0 + counts.max(axis=0)) ** M <= self.max_combinations
        fits &= self.tables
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

    # -- per-marker option tables: every option combination, vectorised ------------------------
    def _tables(self, fp, pair, miss, counts, markers, frame, pd_fa):
        """Costs (n, T) (P_C, misses, P_R and the 3D clutter term) of every detection tuple
        (n, T, M) per marker; pd_fa = (P_D (M, N), ln lambda (M,))."""
        cost, det = _option_table(fp, pair, miss, counts, markers)
        tot, tup = _grid(cost, det)
        M, _, J = cost.shape
        if self.use_pr and M > 1:
            views = tup >= 0
            ok = (tot < np.inf) & (views.sum(axis=2) >= 2)
            log_pr, scale = frame.consistency(tup[ok], views[ok], range(M), self.pr_sigma_px)
            tot[ok] -= log_pr
            # two disjoint points (>= 2 views each) need >= 4 candidates: else nothing to do
            sel = np.flatnonzero(counts[:, markers].sum(axis=0) >= 4)
            if self.clutter_density > 0 and sel.size:
                tot[sel] += clutter3d.table_terms(
                    tup[sel], ok, (log_pr, scale), views, sel, (pd_fa[0][:, markers[sel]], pd_fa[1]),
                    (fp.cam, fp.cols, fp.rows), _digits(J, M), J, self)
        if self.p_absent > 0:
            with_absence(tot, (tup < 0).all(axis=2), self.p_absent)
        return tot, tup

    def _lone_lists(self, tot, tup):
        """Per-marker sorted top-k costs (n, k) (inf padded) and the tuples (n, k, M)."""
        k = min(self.n_best, tot.shape[1])
        r = np.arange(tot.shape[0])[:, None]
        if tot.shape[1] > 4 * k:
            idx = np.argpartition(tot, k - 1, axis=1)[:, :k]
            idx = idx[r, np.argsort(tot[r, idx], axis=1, kind="stable")]
        else:
            idx = np.argsort(tot, axis=1, kind="stable")[:, :k]
        return tot[r, idx], tup[r, idx]

    def _coupled_part(self, tot, tup, markers):
        """Sorted list [(cost, (markers, assign (M, n_b)))] of a coupled group from its tables."""
        cost, picks = conflict_free_kbest(tot, tup, self.n_best, self.prune_gap,
                                          self.max_combinations)
        return [(t, (markers, a)) for t, a in zip(cost.tolist(), picks)]

    # -- coupled markers: per-camera Murty k-best, then combinations ----------------------------
    def _blocks(self, fp, pair, miss, blocks, frame):
        """Sorted lists [(cost, (block, assign (M, n_b)))], one per coupled block."""
        gated = fp.split()
        bounds = np.searchsorted(fp.cam, np.arange(len(gated) + 1)).tolist()
        pairs = [pair[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
        return [self._block_part(gated, pairs, miss, b, frame) for b in blocks]

    def _block_part(self, gated, pairs, miss, block, frame):
        local = np.full(miss.shape[1], -1)
        local[block] = np.arange(len(block))
        A, c = [], []
        for m, g in enumerate(gated):
            s = local[g.rows] >= 0
            h = k_best_sparse(len(block), local[g.rows[s]], g.cols[s], pairs[m][s],
                              miss[m, block], self.B)
            h = [x for x in h if x[1] <= h[0][1] + self.prune_gap]
            A.append(np.array([a for a, _ in h], dtype=int).reshape(-1, len(block)))
            c.append(np.array([t for _, t in h]))
        combos, costs = self._combine(A, c, frame)
        return [(float(t), (block, np.stack([A[m][b] for m, b in enumerate(row)])))
                for row, t in zip(combos, costs)]

    def _score(self, combos, A, c, frame, cams):
        """Joint costs (C,) of combos (C, K) over cameras ``cams`` (K,); A, c per camera."""
        base = sum(c[m][combos[:, k]] for k, m in enumerate(cams))
        if not self.use_pr or len(cams) < 2:
            return base
        N = A[cams[0]].shape[1]
        # per camera, hypothesis b's detection for marker n is identified with the first
        # hypothesis giving n the same detection; keys then name distinct detection tuples
        firsts = [np.argmax(A[m][:, None, :] == A[m][None, :, :], axis=1) for m in cams]
        sizes = [A[m].shape[0] for m in cams]
        strides = np.cumprod([1] + sizes[:-1])
        local = sum(firsts[k][combos[:, k]] * int(strides[k]) for k in range(len(cams)))
        space = int(prod(sizes))
        uk, inv = _unique_keys(local + np.arange(N) * space, N * space)      # (C, N) keys
        n_u, loc = uk // space, uk % space
        tuples = np.stack([A[m][(loc // int(strides[k])) % sizes[k], n_u]
                           for k, m in enumerate(cams)], axis=1)          # (U, K)
        return base - frame.log_pr(tuples, cams, self.pr_sigma_px)[inv].sum(axis=1)

    def _combine(self, A, c, frame):
        """Best combinations of per-camera hypotheses: (combos (n, M) int, costs (n,))."""
        sizes = [a.shape[0] for a in A]
        M = len(A)
        if prod(sizes) <= self.max_combinations:
            combos = np.indices(sizes).reshape(M, -1).T
            return _top(combos, self._score(combos, A, c, frame, list(range(M))), self.n_best)
        combos = np.zeros((1, 0), dtype=int)
        for m in range(M):
            combos = np.concatenate([np.repeat(combos, sizes[m], axis=0),
                                     np.tile(np.arange(sizes[m]), combos.shape[0])[:, None]], axis=1)
            keep = self.beam_width if m < M - 1 else self.n_best
            combos, scores = _top(combos, self._score(combos, A, c, frame, list(range(m + 1))), keep)
        return combos, scores

    def _assemble(self, single, table, block_parts, M, N):
        """Merge the independent markers' and the blocks' sorted lists into the n best.

        Independent markers are pruned vectorised first (the rule of ``merge_sums``: an entry
        whose excess over its marker's best exceeds the (n-1)-th smallest excess of all lists
        cannot appear), so most become constants and only a few lists enter the heap merge.
        """
        costs, tup = table
        n = self.n_best
        delta = costs[:, 1:] - costs[:, :1]
        excess = np.concatenate([delta[delta < np.inf],
                                 [e[0] - p[0][0] for p in block_parts for e in p[1:]]])
        if n == 1:
            thr = -np.inf
        else:
            thr = np.partition(excess, n - 2)[n - 2] if excess.size >= n - 1 else np.inf
        active = np.flatnonzero((delta <= thr).any(axis=1)) if delta.shape[1] else np.zeros(0, int)
        lists = [[(t, j) for j, t in enumerate(costs[i].tolist()) if t - costs[i, 0] <= thr]
                 for i in active.tolist()]
        const = float(costs[:, 0].sum() - costs[active, 0].sum())
        best = merge_sums(lists + block_parts, n)
        if not best:
            return []
        idx = np.array([i for _, i in best], dtype=int).reshape(len(best), -1)   # (H, parts)
        out = np.full((len(best), M, N), -1, dtype=int)
        if costs.shape[0]:
            pick = np.zeros((len(best), costs.shape[0]), dtype=int)
            pick[:, active] = idx[:, :active.size]
            out[:, :, single] = tup[np.arange(costs.shape[0]), pick].transpose(0, 2, 1)
        for b, part in enumerate(block_parts):
            cols = part[0][1][0]
            out[:, :, cols] = np.stack([part[i][1][1] for i in idx[:, active.size + b].tolist()])
        return _softmax_hypotheses(list(out), [t + const for t, _ in best])


# the baseline lives in its own module; re-exported here (its documented home)
from gamodel.track.association.nearest import NearestNeighbourAssociator
