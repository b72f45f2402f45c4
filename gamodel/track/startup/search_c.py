"""The start-up's labelling search (:func:`gamodel.track.startup.labelling.labellings`) in C.

The branch and bound visits up to ``max_nodes`` (100,000) nodes per frame it labels; in Python
each node costs ~15 us of interpreter and numpy call overhead (its arrays are small: N x P), so a
start-up that fails on a cluttered frame and retries spends minutes there (a lower-body model
among a full-body marker set: 18 markers, 40 points). No library offers this search (it is a
problem-specific branch and bound), so it is written by hand, once in Python (the reference and the
fallback) and once here, node for node the same: the same order, the same bounds, the same
tie-breaks, the same sums in the same order, so both return identical labellings (a test checks).

Compiled with cffi through :func:`gamodel.runtime.cbackend.build_c` into the user cache; without a
compiler :func:`search` returns None and the caller uses the Python search.
"""

from __future__ import annotations

import numpy as np

CDEF = """
int gam_labellings(const unsigned char *ok, const double *E, int N, int P, const int *order,
                   int min_markers, int keep, double miss_cost, long max_nodes,
                   int *out, double *work, unsigned char *cwork);
"""

SOURCE = r"""
#include <string.h>

typedef struct {
    const unsigned char *ok; const double *E; int N, P; const int *order;
    int min_markers, keep; double miss_cost; long max_nodes, nodes;
    int *assign, *heap_assign; double *heap_cost; long *heap_tie; int heap_n;
    double *acc_buf; unsigned char *cand_buf; int *opt; double *optv;
} S;

/* index of the entry heapq would pop: the largest cost, the earliest found among equal costs */
static int worst(const S *s) {
    int w = 0;
    for (int h = 1; h < s->heap_n; h++)
        if (s->heap_cost[h] > s->heap_cost[w] ||
            (s->heap_cost[h] == s->heap_cost[w] && s->heap_tie[h] < s->heap_tie[w])) w = h;
    return w;
}

static void leaf(S *s, double cost) {
    /* heapq's push then pop of the worst; reached only below the worst cost when full */
    int h = s->heap_n < s->keep ? s->heap_n++ : worst(s);
    s->heap_cost[h] = cost; s->heap_tie[h] = s->nodes;
    memcpy(s->heap_assign + (long)h * s->N, s->assign, sizeof(int) * s->N);
}

/* the options of marker i (points still allowed), stably sorted by their accumulated cost */
static int options(S *s, const unsigned char *cand, const double *acc, int i, int *opt) {
    int n = 0, P = s->P;
    for (int a = 0; a < P; a++) {
        if (!cand[(long)i * P + a]) continue;
        double v = acc[(long)i * P + a];
        int k = n++;
        while (k > 0 && acc[(long)i * P + opt[k - 1]] > v) { opt[k] = opt[k - 1]; k--; }
        opt[k] = a;
    }
    return n;
}

static void dfs(S *s, int depth, const unsigned char *cand, const double *acc, double cost,
                int n_assigned) {
    int N = s->N, P = s->P;
    long NP = (long)N * P;
    s->nodes++;
    int full = s->heap_n >= s->keep;
    if (s->nodes > s->max_nodes || (full && cost >= s->heap_cost[worst(s)]) ||
        n_assigned + N - depth < s->min_markers) return;
    if (depth == N) { leaf(s, cost); return; }
    int i = s->order[depth];
    int *opt = s->opt + (long)depth * P;
    int n = options(s, cand, acc, i, opt);
    unsigned char *nc = s->cand_buf + (long)(depth + 1) * NP;
    double *na = s->acc_buf + (long)(depth + 1) * NP;
    for (int t = 0; t < n; t++) {
        int a = opt[t];
        s->assign[i] = a;
        for (int j = 0; j < N; j++) {
            const unsigned char *okr = s->ok + (((long)i * N + j) * P + a) * P;
            const double *Er = s->E + (((long)i * N + j) * P + a) * P;
            for (int b = 0; b < P; b++) {
                nc[(long)j * P + b] = cand[(long)j * P + b] & okr[b];
                na[(long)j * P + b] = acc[(long)j * P + b] + Er[b];
            }
            nc[(long)j * P + a] = 0;
        }
        dfs(s, depth + 1, nc, na, cost + acc[(long)i * P + a], n_assigned + 1);
    }
    s->assign[i] = -1;
    dfs(s, depth + 1, cand, acc, cost + s->miss_cost, n_assigned);
}

/* out: keep x N assignments, cheapest first; returns how many were found. work: doubles of
   (N + 2) * N * P + keep; cwork: bytes of (N + 2) * N * P. */
int gam_labellings(const unsigned char *ok, const double *E, int N, int P, const int *order,
                   int min_markers, int keep, double miss_cost, long max_nodes,
                   int *out, double *work, unsigned char *cwork) {
    long NP = (long)N * P;
    int assign[N > 0 ? N : 1], opt[(N + 1) * (P > 0 ? P : 1)];
    long tie[keep > 0 ? keep : 1];
    int heap_assign[(keep > 0 ? keep : 1) * (N > 0 ? N : 1)];
    S s = {ok, E, N, P, order, min_markers, keep, miss_cost, max_nodes, 0,
           assign, heap_assign, work + (N + 2) * NP, tie, 0, work, cwork, opt, 0};
    for (int i = 0; i < N; i++) assign[i] = -1;
    memset(cwork, 1, NP);
    memset(work, 0, sizeof(double) * NP);
    if (keep > 0) dfs(&s, 0, cwork, work, 0.0, 0);
    for (int r = 0; r < s.heap_n; r++) {  /* selection by (cost, order found) */
        int b = r;
        for (int h = r + 1; h < s.heap_n; h++)
            if (s.heap_cost[h] < s.heap_cost[b] ||
                (s.heap_cost[h] == s.heap_cost[b] && s.heap_tie[h] < s.heap_tie[b])) b = h;
        double c = s.heap_cost[r]; s.heap_cost[r] = s.heap_cost[b]; s.heap_cost[b] = c;
        long t = s.heap_tie[r]; s.heap_tie[r] = s.heap_tie[b]; s.heap_tie[b] = t;
        for (int j = 0; j < N; j++) {
            int x = heap_assign[(long)r * N + j];
            heap_assign[(long)r * N + j] = heap_assign[(long)b * N + j];
            heap_assign[(long)b * N + j] = x;
        }
        memcpy(out + (long)r * N, heap_assign + (long)r * N, sizeof(int) * N);
    }
    return s.heap_n;
}
"""

_LIB: list = []


def _lib():
    """The compiled search (built once into the cache), or None without a compiler."""
    if not _LIB:
        from gamodel.runtime.cbackend import CompileUnavailable, build_c
        try:
            _LIB.append(build_c(SOURCE, label="labelling search", cdef=CDEF))
        except (CompileUnavailable, OSError):
            _LIB.append(None)
    return _LIB[0]


def search(ok, E, order, min_markers: int, keep: int, miss_cost: float,
           max_nodes: int) -> np.ndarray | None:
    """(S, N) int assignments, cheapest first, as labelling._labellings_py returns them; None
    when no compiled search is available."""
    mod = _lib()
    if mod is None:
        return None
    N, P = ok.shape[0], ok.shape[2]
    ok8 = np.ascontiguousarray(ok, dtype=np.uint8)
    E64 = np.ascontiguousarray(E, dtype=np.float64)
    order32 = np.ascontiguousarray(order, dtype=np.int32)
    out = np.empty((max(keep, 0), N), np.int32)
    work = np.empty((N + 2) * N * P + max(keep, 1))
    cwork = np.empty((N + 2) * N * P, np.uint8)
    f = mod.ffi
    n = mod.lib.gam_labellings(
        f.from_buffer("unsigned char[]", ok8), f.from_buffer("double[]", E64), N, P,
        f.from_buffer("int[]", order32), int(min_markers), int(keep), float(miss_cost),
        int(max_nodes), f.from_buffer("int[]", out), f.from_buffer("double[]", work),
        f.from_buffer("unsigned char[]", cwork))
    return out[:n].astype(int)
