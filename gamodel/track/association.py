"""The paper's multi-camera data association (Ringer & Lasenby 2000, section 4), made precise.

Per camera m (cost = negative log-likelihood ratio, lower is better):

* gated pair (marker n, detection q):
  ``-[ln P_D + ln N(z_q; uv_n, S_n) - ln lambda_m]``; ``lambda_m = false_alarm_rate / (w h)``
  is the false-alarm density (px^-2), the P_FA term: every detection not given to a marker is
  a false alarm, so after dividing the frame likelihood by ``lambda^Q`` only assigned pairs
  carry it;
* marker n missed: ``-ln(1 - P_D)``; markers not ``valid`` in the camera are missed at cost 0.

Murty's k-best (``murty.k_best_sparse``) gives the B best assignments of each camera. Over the
combinations of per-camera hypotheses, P_R scores each marker's multi-view consistency: the
detections a combination gives to one marker in K >= 2 cameras are triangulated (linear DLT)
and ``ln P_R = -sum_k r_k^2 / (2 sigma_R^2)`` with the reprojection residuals r_k (px). The
joint cost of a combination is the sum of its per-camera costs minus the P_R terms.

Combination scoring is vectorised: a P_R term depends only on the tuple of detections the
marker receives, so per camera each hypothesis's column for marker n is replaced by the index
of the first hypothesis with the same detection; a (combination, marker) pair then maps by
mixed radix to a key, equal keys share one triangulation, and every distinct tuple of the
frame is triangulated in one batched SVD. All ``prod B_m`` combinations are scored at once
when that is at most ``max_combinations``; otherwise a beam search adds one camera at a time
and keeps the ``beam_width`` best partial combinations (P_R on the views so far), which is
exact for the first two cameras' pairs and a heuristic after that.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from math import comb, factorial, prod

import numpy as np

from gamodel.projection import undistort
from gamodel.track.gating import gate_frame
from gamodel.track.murty import k_best_sparse, merge_sums
from gamodel.triangulate import normalised_projections, triangulate_lsq

__all__ = ["JointHypothesis", "Associator", "NearestNeighbourAssociator", "count_combinations"]

_LOG2PI = float(np.log(2.0 * np.pi))


@dataclass
class JointHypothesis:
    """One joint association of a frame.

    assign (M, N) int: detection index given to marker n in camera m, or -1 (missed / not seen);
    log_score: log-likelihood ratio of the hypothesis (up to a per-frame constant);
    prob: probability normalised over the hypotheses returned for the frame.
    """
    assign: np.ndarray
    log_score: float
    prob: float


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


def _camera_costs(g, pd_m, log_fa):
    """Pair costs (P,) and miss costs (N,) of one camera from its gated pairs ``g``."""
    logpd = np.log(np.maximum(pd_m, 1e-300))
    pair = -(logpd[g.rows] - 0.5 * g.d2 - _LOG2PI - 0.5 * g.logdet[g.rows] - log_fa)
    return pair, -np.log1p(-pd_m)


def _softmax_hypotheses(assigns, costs):
    """JointHypothesis list from assigns (n, M, N) and costs (n,) in increasing cost."""
    ls = -np.asarray(costs, dtype=float)
    w = np.exp(ls - ls.max()) if ls.size else ls
    w = w / w.sum() if ls.size else w
    return [JointHypothesis(a, float(s), float(p)) for a, s, p in zip(assigns, ls, w)]


class _Frame:
    """Per-frame data for the P_R terms: undistorted gated detections and the cameras.

    Residuals are measured in ideal (undistorted) pixels, ``f * (x_reprojected - x_detected)``
    in normalised coordinates, which differs from distorted-pixel residuals only by the local
    distortion scale; that keeps the whole P_R evaluation one vectorised pass.
    """

    def __init__(self, detections, cams, gated, iterations: int = 4):
        self.cams = np.asarray(cams, dtype=float)
        self.P = normalised_projections(self.cams)                   # (M, 3, 4)
        self.f = self.cams[:, 0:2]
        self.xy = []
        for m, (d, g) in enumerate(zip(detections, gated)):
            d = np.asarray(d, dtype=float).reshape(-1, 2)
            xy = np.full(d.shape, np.nan)
            idx = np.unique(g.cols)
            if idx.size:
                xy[idx] = undistort(d[idx], self.cams[m], iterations)
            self.xy.append(xy)

    def log_pr(self, tuples: np.ndarray, cam_idx, sigma: float) -> np.ndarray:
        """ln P_R (U,) of detection tuples (U, K) (-1 = no view) over cameras ``cam_idx`` (K,)."""
        views = tuples >= 0
        out = np.zeros(tuples.shape[0])
        multi = views.sum(axis=1) >= 2
        if not multi.any():
            return out
        cams = list(cam_idx)
        t, v = tuples[multi], views[multi]
        xy = np.zeros(t.shape + (2,))
        for k, m in enumerate(cams):
            xy[v[:, k], k] = self.xy[m][t[v[:, k], k]]
        P = self.P[cams]
        X = triangulate_lsq(xy, P, v.astype(float))
        Xc = np.einsum("kij,uj->uki", P[:, :, :3], X) + P[:, :, 3]
        e = (Xc[..., :2] / Xc[..., 2:3] - xy) * self.f[cams]
        r2 = np.where(v, e[..., 0] ** 2 + e[..., 1] ** 2, 0.0).sum(axis=1)
        out[multi] = -0.5 * np.where(np.isnan(r2), 1e12, r2) / sigma ** 2
        return out


def _link_markers(gated, N):
    """Block label (N,) per marker: markers sharing a gated detection in any camera are linked."""
    parent = list(range(N))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for g in gated:
        if g.cols.size < 2:
            continue
        order = np.argsort(g.cols, kind="stable")
        c, r = g.cols[order], g.rows[order]
        for i in np.flatnonzero(c[1:] == c[:-1]).tolist():
            ra, rb = find(int(r[i])), find(int(r[i + 1]))
            if ra != rb:
                parent[ra] = rb
    return np.array([find(x) for x in range(N)])


def _option_table(gated, pair_costs, miss, markers, M):
    """Per-camera options of independent markers: cost (M, n, J), det (M, n, J); option 0 = miss."""
    N = miss.shape[1]
    local = np.full(N, -1)
    local[markers] = np.arange(markers.size)
    sel = [local[g.rows] >= 0 for g in gated]
    counts = np.array([np.bincount(g.rows[s], minlength=N) for g, s in zip(gated, sel)])
    J = 1 + int(counts[:, markers].max(initial=0))
    cost = np.full((M, markers.size, J), np.inf)
    det = np.full((M, markers.size, J), -1)
    cost[:, :, 0] = miss[:, markers]
    for m, (g, s) in enumerate(zip(gated, sel)):
        rows = g.rows[s]                                   # sorted by marker
        starts = np.cumsum(counts[m]) - counts[m]
        j = 1 + np.arange(rows.size) - starts[rows]
        cost[m, local[rows], j] = pair_costs[m][s]
        det[m, local[rows], j] = g.cols[s]
    return cost, det


def _grid(cost, det):
    """All option combinations over cameras: totals (n, J^M) and detection tuples (n, J^M, M)."""
    M, n, J = cost.shape
    tot, tup = cost[0], det[0][:, :, None]
    for m in range(1, M):
        tot = (tot[:, :, None] + cost[m][:, None, :]).reshape(n, -1)
        tup = np.concatenate([np.repeat(tup, J, axis=1),
                              np.tile(det[m], (1, tup.shape[1]))[:, :, None]], axis=2)
    return tot, tup


class Associator:
    """Multi-camera association: per-camera k-best (Murty), P_R over camera combinations.

    B: hypotheses kept per camera for coupled markers; n_best: joint hypotheses returned;
    gate_prob: chi-square gate probability; pd0: P_D used when ``pd`` is None;
    false_alarm_rate: expected false alarms per camera per frame (uniform over the image);
    use_pr: add the triangulation term; pr_sigma_px: per-view reprojection residual std (px) of
    a correct multi-view assignment; max_combinations / beam_width: exhaustive-scoring limit
    per block and the beam size above it.
    """

    def __init__(self, B: int = 8, n_best: int = 5, gate_prob: float = 0.9999, pd0: float = 0.95,
                 false_alarm_rate: float = 1.0, use_pr: bool = True, pr_sigma_px: float = 1.0,
                 max_combinations: int = 4096, beam_width: int = 256):
        self.B, self.n_best, self.gate_prob, self.pd0 = int(B), int(n_best), gate_prob, pd0
        self.false_alarm_rate, self.use_pr, self.pr_sigma_px = false_alarm_rate, use_pr, pr_sigma_px
        self.max_combinations, self.beam_width = int(max_combinations), int(beam_width)
        self.last_timings: dict = {}

    def _pd(self, pd, valid):
        pd = np.full(valid.shape, self.pd0) if pd is None else np.asarray(pd, dtype=float)
        return np.where(valid, np.clip(pd, 1e-4, 1.0 - 1e-6), 0.0)

    def _costs(self, gated, pd, image_sizes):
        """Pair costs (list of M (P_m,)) and miss costs (M, N)."""
        area = np.prod(np.asarray(image_sizes, dtype=float), axis=1)
        log_fa = np.log(np.maximum(self.false_alarm_rate, 1e-12) / area)
        pairs, miss = [], []
        for m, g in enumerate(gated):
            p, q = _camera_costs(g, pd[m], log_fa[m])
            pairs.append(p)
            miss.append(q)
        return pairs, np.array(miss)

    # -- independent markers: every option combination, vectorised ----------------------------
    def _table_parts(self, gated, pairs, miss, markers, frame):
        """Per-marker sorted lists [(cost, j)] of independent ``markers`` and their best
        detection tuples (n, k, M) (entry j of marker i's list is tuple [i, j])."""
        cost, det = _option_table(gated, pairs, miss, markers, len(gated))
        tot, tup = _grid(cost, det)
        if self.use_pr and len(gated) > 1:
            ok = np.isfinite(tot) & ((tup >= 0).sum(axis=2) >= 2)
            tot[ok] -= frame.log_pr(tup[ok], range(len(gated)), self.pr_sigma_px)
        k = min(self.n_best, tot.shape[1])
        idx = np.argpartition(tot, k - 1, axis=1)[:, :k] if tot.shape[1] > k else \
            np.broadcast_to(np.arange(tot.shape[1]), tot.shape)
        best = np.take_along_axis(tot, idx, axis=1)
        order = np.argsort(best, axis=1, kind="stable")
        idx, best = np.take_along_axis(idx, order, 1), np.take_along_axis(best, order, 1)
        fin = np.isfinite(best)
        parts = [[(t, j) for t, j, ok in zip(b, range(k), f) if ok]
                 for b, f in zip(best.tolist(), fin.tolist())]
        return parts, np.take_along_axis(tup, idx[:, :, None], axis=1)   # (n, k, M)

    # -- coupled markers: per-camera Murty k-best, then combinations ----------------------------
    def _block_part(self, gated, pairs, miss, block, frame):
        """Sorted hypothesis list [(cost, (block, assign (M, n_b)))] of one coupled block."""
        local = np.full(miss.shape[1], -1)
        local[block] = np.arange(len(block))
        hyps = []
        for m, g in enumerate(gated):
            s = local[g.rows] >= 0
            hyps.append(k_best_sparse(len(block), local[g.rows[s]], g.cols[s], pairs[m][s],
                                      miss[m, block], self.B))
        A = [np.array([a for a, _ in h], dtype=int).reshape(-1, len(block)) for h in hyps]
        combos, costs = self._combine(A, [np.array([t for _, t in h]) for h in hyps], frame)
        return [(float(t), (block, np.stack([A[m][b] for m, b in enumerate(row)])))
                for row, t in zip(combos, costs)]

    def _score(self, combos, A, c, frame, cams):
        """Joint costs (C,) of combos (C, K) over cameras ``cams`` (K,); A, c per camera."""
        base = sum(c[m][combos[:, k]] for k, m in enumerate(cams))
        if not self.use_pr or len(cams) < 2:
            return base
        N = A[cams[0]].shape[1]
        firsts = [np.argmax(A[m][:, None, :] == A[m][None, :, :], axis=1) for m in cams]
        sizes = [A[m].shape[0] for m in cams]
        strides = np.cumprod([1] + sizes[:-1])
        local = sum(firsts[k][combos[:, k]] * int(strides[k]) for k in range(len(cams)))
        space = int(prod(sizes))
        keys = local + np.arange(N) * space                          # (C, N)
        uk, inv = _unique_keys(keys, N * space)
        n_u, loc = uk // space, uk % space
        tuples = np.stack([A[m][(loc // int(strides[k])) % sizes[k], n_u]
                           for k, m in enumerate(cams)], axis=1)      # (U, K)
        lpr = frame.log_pr(tuples, cams, self.pr_sigma_px)
        return base - lpr[inv].sum(axis=1)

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

    def associate(self, uv_pred, S, pd, valid, detections, cams_packed, image_sizes):
        """The n best joint hypotheses of one frame.

        uv_pred (M, N, 2) px predicted marker images; S (M, N, 2, 2) px^2 innovation
        covariances; pd (M, N) detection probabilities (or None = pd0); valid (M, N) bool
        (marker expected in the image); detections: list of M arrays (Q_m, 2) px;
        cams_packed (M, 21); image_sizes (M, 2) (width, height) px.
        Returns a list of :class:`JointHypothesis`, best first, probs summing to 1.
        """
        t0 = time.perf_counter()
        valid = np.asarray(valid, dtype=bool)
        M, N = valid.shape
        gated = gate_frame(np.asarray(uv_pred, float), np.asarray(S, float), detections,
                           self.gate_prob, valid)
        pairs, miss = self._costs(gated, self._pd(pd, valid), image_sizes)
        t1 = time.perf_counter()
        frame = _Frame(detections, cams_packed, gated)
        single, blocks = self._split(gated, miss)
        table = self._table_parts(gated, pairs, miss, single, frame) if single.size else ([], None)
        t2 = time.perf_counter()
        parts = [self._block_part(gated, pairs, miss, b, frame) for b in blocks]
        t3 = time.perf_counter()
        out = self._assemble(single, table, parts, M, N)
        t4 = time.perf_counter()
        self.last_timings = {"gate": t1 - t0, "independent": t2 - t1, "kbest": t3 - t2,
                             "merge": t4 - t3, "combine": t4 - t1, "total": t4 - t0,
                             "n_blocks": len(blocks)}
        return out

    def _split(self, gated, miss):
        """Independent markers to enumerate (int array) and coupled blocks (list of lists)."""
        M, N = miss.shape
        labels = _link_markers(gated, N)
        lone = np.bincount(labels, minlength=N)[labels] == 1
        opts = 1 + np.array([np.bincount(g.rows, minlength=N) for g in gated])   # (M, N)
        fits = opts.max(axis=0).astype(float) ** M <= self.max_combinations
        single = np.flatnonzero(lone & fits)
        blocks: dict[int, list[int]] = {}
        for n in np.flatnonzero(~(lone & fits)).tolist():
            blocks.setdefault(int(labels[n]), []).append(n)
        return single, list(blocks.values())

    def _assemble(self, single, table, block_parts, M, N):
        """Merge the independent markers' and the blocks' sorted lists into the n best."""
        lists, tup = table
        ns = len(lists)
        assigns, costs = [], []
        for total, idx in merge_sums(lists + block_parts, self.n_best):
            a = np.full((M, N), -1, dtype=int)
            if ns:
                a[:, single] = tup[np.arange(ns), idx[:ns]].T
            for part, i in zip(block_parts, idx[ns:]):
                cols, val = part[i][1]
                a[:, cols] = val
            assigns.append(a)
            costs.append(total)
        return _softmax_hypotheses(assigns, costs)


def _unique_keys(keys: np.ndarray, space: int):
    """Distinct values of non-negative int keys (C, N) < space: (uk (U,), inverse (C, N))."""
    if space <= (1 << 22):
        mark = np.zeros(space, dtype=bool)
        mark[keys] = True
        uk = np.flatnonzero(mark)
        ids = np.cumsum(mark) - 1
        return uk, ids[keys]
    uk, inv = np.unique(keys, return_inverse=True)
    return uk, inv.reshape(keys.shape)


def _top(combos, scores, n):
    """The n lowest-scoring rows of combos (C, K), sorted: (combos (n', K), scores (n',))."""
    if scores.shape[0] > n:
        idx = np.argpartition(scores, n - 1)[:n]
        combos, scores = combos[idx], scores[idx]
    order = np.argsort(scores, kind="stable")
    return combos[order], scores[order]


class NearestNeighbourAssociator:
    """Baseline: per camera, greedy nearest neighbour inside the gate (no Murty, no P_R).

    Pairs are taken in increasing Mahalanobis distance, each marker and detection once.
    Same constructor keywords and ``associate`` signature as :class:`Associator`; returns one
    hypothesis with prob 1 and log_score ``-sum d1^2 / 2``.
    """

    def __init__(self, gate_prob: float = 0.9999, **_ignored):
        self.gate_prob = gate_prob
        self.last_timings: dict = {}

    def associate(self, uv_pred, S, pd, valid, detections, cams_packed, image_sizes):
        """See :meth:`Associator.associate`; ``pd``, ``cams_packed`` and ``image_sizes`` unused."""
        t0 = time.perf_counter()
        valid = np.asarray(valid, dtype=bool)
        gated = gate_frame(np.asarray(uv_pred, float), np.asarray(S, float), detections,
                           self.gate_prob, valid)
        assign = np.full(valid.shape, -1, dtype=int)
        total = 0.0
        for m, g in enumerate(gated):
            used: set[int] = set()
            for i in np.argsort(g.d2, kind="stable").tolist():
                r, q = int(g.rows[i]), int(g.cols[i])
                if assign[m, r] < 0 and q not in used:
                    assign[m, r] = q
                    used.add(q)
                    total += float(g.d2[i])
        dt = time.perf_counter() - t0
        self.last_timings = {"kbest": dt, "combine": 0.0, "total": dt, "n_combinations": 1}
        return [JointHypothesis(assign, -0.5 * total, 1.0)]
