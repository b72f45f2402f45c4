"""Murty's k-best assignment on top of ``scipy.optimize.linear_sum_assignment``.

``k_best(cost, k)`` returns the ``k`` cheapest assignments of a rectangular cost matrix
(forbidden entries ``inf``) in increasing cost.  An assignment gives every row a distinct
column when ``N <= C`` (every column a distinct row when ``N > C``, the other rows -1), as
``linear_sum_assignment`` does.

Speed-ups over a plain Murty (all exact, checked against brute force in the tests):

1. The bipartite graph of finite entries is split into connected components; the k best of
   the whole problem are the k smallest sums of one solution per component (a heap merge).
   In tracking almost every marker gates one or two detections, so components are tiny.
2. A component small enough is solved by direct enumeration of the product of its row
   options (plain Python up to ``ENUM_LIMIT`` combinations, numpy up to ``VEC_ENUM_LIMIT``).
3. Larger components run Murty's partitioning with *lazy* children: each child is pushed with
   a cheap relaxation lower bound (row minima, ignoring column conflicts) and only solved by
   ``linear_sum_assignment`` when it reaches the top of the queue.

``k_best_sparse`` is the form the association uses: rows (markers) may either take one of
their candidate columns (detections) or "miss" at a per-row cost; it never builds the
``N x (Q + N)`` matrix with the miss block.
"""

from __future__ import annotations

import heapq
import itertools

import numpy as np
from scipy.optimize import linear_sum_assignment

__all__ = ["k_best", "k_best_sparse", "merge_sums", "murty_plain", "brute_force"]

ENUM_LIMIT = 96  # enumerate a component in Python when the product of its row option counts <= this
VEC_ENUM_LIMIT = 20000  # ... with numpy up to this many combinations; Murty above


def _lsa(cost: np.ndarray):
    """Optimal full-row assignment of ``cost`` (n, c), n <= c: (cols (n,), total) or None."""
    try:
        rows, cols = linear_sum_assignment(cost)
    except ValueError:  # infeasible
        return None
    total = float(cost[rows, cols].sum())
    if not np.isfinite(total):
        return None
    return cols, total


def murty_plain(cost: np.ndarray, k: int) -> list[tuple[np.ndarray, float]]:
    """Textbook Murty (no splitting, eager children); the reference the fast path is timed against.

    ``cost`` (N, C) with N <= C; returns up to ``k`` (cols (N,), cost) in increasing cost.
    """
    cost = np.asarray(cost, dtype=float)
    first = _lsa(cost)
    if first is None:
        return []
    heap, out, tick = [(first[1], 0, first[0], 0, ())], [], itertools.count(1)
    while heap and len(out) < k:
        total, _, sol, fixed, excl = heapq.heappop(heap)
        out.append((sol.copy(), total))
        for j in range(fixed, cost.shape[0]):
            child = _solve_child(cost, sol, j, excl + ((j, int(sol[j])),))
            if child is not None:
                heapq.heappush(heap, (child[1], next(tick), child[0], j,
                                      tuple(e for e in excl + ((j, int(sol[j])),) if e[0] >= j)))
    return out


def _solve_child(cost, sol, j, excl):
    """Solve the Murty subproblem: rows < j fixed to ``sol``, entries in ``excl`` forbidden."""
    keep = np.ones(cost.shape[1], dtype=bool)
    keep[sol[:j]] = False
    sub = cost[j:].copy()
    for r, cc in excl:
        if r >= j:
            sub[r - j, cc] = np.inf
    sub = sub[:, keep]
    try:
        rows, cols = linear_sum_assignment(sub)
    except ValueError:
        return None
    rest = float(sub[rows, cols].sum())
    if rest == np.inf:
        return None
    new = sol.copy()
    new[j:] = np.flatnonzero(keep)[cols]
    return new, float(cost[np.arange(j), sol[:j]].sum()) + rest


def _row_minima(cost):
    """Per-row best and second-best costs and the best column: (m1 (n,), a1 (n,), m2 (n,))."""
    if cost.shape[1] < 2:
        return cost[:, 0], np.zeros(cost.shape[0], dtype=int), np.full(cost.shape[0], np.inf)
    part = np.argpartition(cost, 1, axis=1)[:, :2]
    vals = np.take_along_axis(cost, part, axis=1)
    swap = vals[:, 1] < vals[:, 0]
    a1 = np.where(swap, part[:, 1], part[:, 0])
    return vals.min(axis=1), a1, vals.max(axis=1)


def _child_bounds(cost, sol, fixed, minima):
    """Relaxation lower bounds (n - fixed,) for Murty's children j = fixed..n-1 of ``sol``.

    Child j keeps rows < j, moves row j off ``sol[j]`` and frees rows > j; ignoring column
    conflicts and older exclusions gives ``sum_{r<j} c[r, sol_r] + min_{c != sol_j} c[j, c]
    + sum_{r>j} min_c c[r, c]``.
    """
    m1, a1, m2, suffix = minima
    chosen = cost[np.arange(cost.shape[0]), sol]
    prefix = np.cumsum(chosen) - chosen
    alt = np.where(a1 == sol, m2, m1)
    return (prefix + alt + suffix)[fixed:]


def _murty_lazy(cost: np.ndarray, k: int) -> list[tuple[np.ndarray, float]]:
    """Murty with lazily solved children; ``cost`` (n, c), n <= c. Exact k best."""
    first = _lsa(cost)
    if first is None:
        return []
    m1, a1, m2 = _row_minima(cost)
    minima = (m1, a1, m2, np.cumsum(m1[::-1])[::-1] - m1)
    tick = itertools.count()
    # entries: (key, tick, solved, sol, fixed, excl); unsolved entries carry the parent's sol
    heap = [(first[1], next(tick), True, first[0], 0, ())]
    out = []
    while heap and len(out) < k:
        key, _, solved, sol, fixed, excl = heapq.heappop(heap)
        if not solved:
            child = _solve_child(cost, sol, fixed, excl)
            if child is not None:
                heapq.heappush(heap, (child[1], next(tick), True, child[0], fixed, excl))
            continue
        out.append((sol, key))
        if len(out) == k:
            break
        for j, bound in enumerate(_child_bounds(cost, sol, fixed, minima).tolist(), fixed):
            if bound < np.inf:
                ex = tuple(e for e in excl if e[0] >= j) + ((j, int(sol[j])),)
                heapq.heappush(heap, (max(bound, key), next(tick), False, sol, j, ex))
    return out


def _enumerate(options: list[list[tuple[int, float]]], k: int):
    """k best by enumeration. ``options[r]`` lists (column or -1 = private miss, cost) of row r."""
    sols = []
    for combo in itertools.product(*options):
        cols = [c for c, _ in combo if c >= 0]
        if len(cols) == len(set(cols)):
            sols.append((sum(x for _, x in combo), tuple(c for c, _ in combo)))
    sols.sort()
    return [(np.array(c, dtype=int), float(t)) for t, c in sols[:k]]


def _enumerate_vec(options: list[list[tuple[int, float]]], k: int):
    """:func:`_enumerate` in numpy: the product is grown row by row, dropping partial
    assignments that reuse a column as soon as they appear (a miss, -1, never conflicts)."""
    cols = np.zeros((1, 0), dtype=int)
    tot = np.zeros(1)
    for o in options:
        oc = np.array([c for c, _ in o], dtype=int)
        ox = np.array([x for _, x in o])
        n_prev, J = tot.size, oc.size
        prev = np.repeat(cols, J, axis=0)
        new = np.tile(oc, n_prev)
        ok = ~((prev == new[:, None]).any(axis=1) & (new >= 0))
        cols = np.concatenate([prev[ok], new[ok, None]], axis=1)
        tot = (np.repeat(tot, J) + np.tile(ox, n_prev))[ok]
    sel = np.argpartition(tot, k - 1)[:k] if tot.size > k else np.arange(tot.size)
    sel = sel[np.argsort(tot[sel], kind="stable")]
    return [(cols[i], float(tot[i])) for i in sel.tolist()]


def merge_sums(parts: list[list[tuple[float, object]]], k: int) -> list[tuple[float, tuple]]:
    """k smallest sums choosing one entry from each sorted list ``parts[i]`` of (cost, item).

    Returns [(total, index tuple into parts)] in increasing total (a heap over index tuples).
    Entries whose excess over their list's first entry is larger than the (k-1)-th smallest
    such excess overall can never be among the k best (each single change is itself a
    candidate), so they are dropped first; lists left with one entry become constants.
    """
    if k <= 0 or any(not p for p in parts):
        return []
    excess = sorted(e[0] - p[0][0] for p in parts for e in p[1:])
    if k == 1:
        thr = -np.inf
    else:
        thr = excess[k - 2] if len(excess) >= k - 1 else np.inf
    active = [i for i, p in enumerate(parts) if len(p) > 1 and p[1][0] - p[0][0] <= thr]
    trimmed = [[e for e in parts[i] if e[0] - parts[i][0][0] <= thr] for i in active]
    total0 = sum(p[0][0] for p in parts)
    zero = [0] * len(parts)
    start = (0,) * len(active)
    heap, seen, out = [(total0, start)], {start}, []
    while heap and len(out) < k:
        total, idx = heapq.heappop(heap)
        full = zero.copy()
        for i, j in zip(active, idx):
            full[i] = j
        out.append((total, tuple(full)))
        for i, p in enumerate(trimmed):
            if idx[i] + 1 < len(p):
                nxt = idx[:i] + (idx[i] + 1,) + idx[i + 1:]
                if nxt not in seen:
                    seen.add(nxt)
                    heapq.heappush(heap, (total - p[idx[i]][0] + p[idx[i] + 1][0], nxt))
    return out


def union_labels(n: int, links) -> list[int]:
    """Root label per item 0..n-1 after joining every pair (a, b) of ``links`` (union-find with
    path halving; written here because scipy's connected_components costs more than the tiny
    graphs of one frame)."""
    parent = list(range(n))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in links:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    return [find(x) for x in range(n)]


def _components(n_rows: int, edges) -> list[list[int]]:
    """Connected components of rows linked through shared columns; ``edges`` iterable of (r, c)."""
    owner: dict[int, int] = {}
    links = []
    for r, c in edges:
        if c in owner:
            links.append((r, owner[c]))
        else:
            owner[c] = r
    groups: dict[int, list[int]] = {}
    for r, root in enumerate(union_labels(n_rows, links)):
        groups.setdefault(root, []).append(r)
    return list(groups.values())


def _component_kbest(options, rows, k):
    """k best of one component: list of (cost, cols tuple aligned with ``rows``)."""
    if len(rows) == 1:
        opts = sorted((x, c) for c, x in options[rows[0]])
        return [(x, (c,)) for x, c in opts[:k]]
    sub = [options[r] for r in rows]
    size = np.prod([len(o) for o in sub], dtype=float)
    if size <= ENUM_LIMIT:
        return [(t, tuple(s)) for s, t in _enumerate(sub, k)]
    if size <= VEC_ENUM_LIMIT:
        return [(t, tuple(s.tolist())) for s, t in _enumerate_vec(sub, k)]
    cols = sorted({c for o in sub for c, _ in o if c >= 0})
    pos = {c: i for i, c in enumerate(cols)}
    n = len(rows)
    mat = np.full((n, len(cols) + n), np.inf)
    for i, o in enumerate(sub):
        for c, x in o:
            mat[i, pos[c] if c >= 0 else len(cols) + i] = x
    back = np.array(cols + [-1] * n)
    return [(t, tuple(back[s])) for s, t in _murty_lazy(mat, k)]


def _kbest_options(options: list[list[tuple[int, float]]], k: int):
    """k best over rows with option lists (column, cost); column -1 is the row's private miss."""
    n = len(options)
    comps = _components(n, ((r, c) for r in range(n) for c, _ in options[r] if c >= 0))
    parts = [_component_kbest(options, rows, k) for rows in comps]
    out = []
    for total, idx in merge_sums(parts, k):
        cols = [0] * n
        for rows, part, i in zip(comps, parts, idx):
            for r, c in zip(rows, part[i][1]):
                cols[r] = c
        out.append((np.array(cols, dtype=int), float(total)))
    return out


def k_best_sparse(n_rows: int, rows: np.ndarray, cols: np.ndarray, costs: np.ndarray,
                  miss_costs: np.ndarray, k: int) -> list[tuple[np.ndarray, float]]:
    """k best partial assignments from a sparse candidate list.

    Row r may take one candidate column c (pair cost ``costs``) or miss (``miss_costs[r]``,
    inf = must be assigned); each column is used at most once.
    ``rows, cols, costs`` (P,), ``miss_costs`` (n_rows,). Returns up to ``k`` (assign (n_rows,)
    int with -1 = miss, total cost) in increasing cost.
    """
    options = [[] for _ in range(n_rows)]
    for r, c, x in zip(rows.tolist(), cols.tolist(), costs.tolist()):
        if x < np.inf:
            options[r].append((c, x))
    for r, x in enumerate(np.asarray(miss_costs, dtype=float).tolist()):
        if x < np.inf:
            options[r].append((-1, x))
    return _kbest_options(options, k)


def _dense_kbest(mat: np.ndarray, k: int) -> list[tuple[float, tuple]]:
    """k best of one connected dense block ``mat`` (n, c), n <= c: [(cost, cols tuple)]."""
    finite = np.isfinite(mat)
    size = np.prod(finite.sum(axis=1), dtype=float)
    if size <= VEC_ENUM_LIMIT:
        opts = [[(int(c), float(mat[r, c])) for c in np.flatnonzero(finite[r])]
                for r in range(mat.shape[0])]
        fn = _enumerate if size <= ENUM_LIMIT else _enumerate_vec
        return [(t, tuple(np.asarray(s).tolist())) for s, t in fn(opts, k)]
    return [(t, tuple(s.tolist())) for s, t in _murty_lazy(mat, k)]


def k_best(cost: np.ndarray, k: int) -> list[tuple[np.ndarray, float]]:
    """The ``k`` cheapest assignments of ``cost`` (N, C) (``inf`` = forbidden), increasing cost.

    Returns a list of (assignment (N,) int column per row, -1 = unassigned row when N > C,
    total cost float). Fewer than ``k`` when fewer feasible assignments exist; [] if none.
    """
    cost = np.asarray(cost, dtype=float)
    if cost.ndim != 2:
        raise ValueError(f"cost must be 2-D (got shape {cost.shape})")
    if k <= 0 or cost.size == 0:
        return [] if k <= 0 else [(np.full(cost.shape[0], -1), 0.0)]
    if cost.shape[0] > cost.shape[1]:
        return [(_invert(a, cost.shape[0]), t) for a, t in k_best(cost.T, k)]
    finite = np.isfinite(cost)
    if finite.sum() <= 6 * cost.shape[0]:  # sparse: row option lists (no matrix slicing)
        r, c = np.nonzero(finite)
        options = [[] for _ in range(cost.shape[0])]
        for ri, ci, x in zip(r.tolist(), c.tolist(), cost[r, c].tolist()):
            options[ri].append((ci, x))
        return [(a, t) for a, t in _kbest_options(options, k)]
    if finite.all(axis=0).any():  # one column reaches every row: a single component
        if np.prod(finite.sum(axis=1), dtype=float) > VEC_ENUM_LIMIT:
            return [(s, t) for s, t in _murty_lazy(cost, k)]
        comps = [list(range(cost.shape[0]))]
    else:
        comps = _components(cost.shape[0], zip(*np.nonzero(finite)))
    parts, colsets = [], []
    for rows in comps:
        cols = np.flatnonzero(finite[rows].any(axis=0))
        colsets.append(cols)
        parts.append(_dense_kbest(cost[np.ix_(rows, cols)], k) if cols.size >= len(rows) else [])
    out = []
    for total, idx in merge_sums(parts, k):
        assign = np.empty(cost.shape[0], dtype=int)
        for rows, cols, part, i in zip(comps, colsets, parts, idx):
            assign[rows] = cols[list(part[i][1])]
        out.append((assign, float(total)))
    return out


def _invert(assign: np.ndarray, n: int) -> np.ndarray:
    """Column-per-row array (C,) of a transposed problem -> row-major (n,) with -1 gaps."""
    out = np.full(n, -1)
    out[assign] = np.arange(assign.size)
    return out


def brute_force(cost: np.ndarray, k: int) -> list[tuple[np.ndarray, float]]:
    """Reference k best by enumerating every injective row -> column map (tiny problems only)."""
    cost = np.asarray(cost, dtype=float)
    n, c = cost.shape
    if n > c:
        return [(_invert(a, n), t) for a, t in brute_force(cost.T, k)]
    sols = []
    for perm in itertools.permutations(range(c), n):
        total = float(cost[np.arange(n), perm].sum())
        if np.isfinite(total):
            sols.append((total, perm))
    sols.sort()
    return [(np.array(p, dtype=int), t) for t, p in sols[:k]]
