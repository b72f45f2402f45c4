"""The paper's multi-camera data association (Ringer & Lasenby 2000, section 4), made precise.

The likelihood (pair and miss costs, P_R, the 3D-clutter and absence terms) is
:mod:`gamodel.track.association.costs`; the search over the joint hypotheses (an exact
restructuring of "B best per camera, then the B^M combinations"; docs/tracking_association.md):

1. Per-marker tables (:mod:`~gamodel.track.association.tables`): the joint cost is a sum over
   markers of ``c_n(t_n)``, the costs of the detection tuple ``t_n`` (M,) marker n receives;
   every tuple of every marker is scored at once, with one batched triangulation per frame.
2. Markers sharing no gated detection are independent: the joint n best are the n smallest
   sums of per-marker lists (:mod:`~gamodel.track.association.search`, ``murty.merge_sums``).
3. Coupled groups (markers sharing a gated detection): the n best conflict-free picks of one
   tuple per marker (``picks.conflict_free_kbest``).
4. Groups too large for tables: Murty's k-best per camera, then the combinations
   (:mod:`~gamodel.track.association.blocks`).

Frames where no marker gates two detections in a camera take :mod:`~gamodel.track.association.fast`
(the same costs and search on (M, N) arrays). Frames whose tables would exceed
``exhaustive_limit`` tuples per marker (many cameras) take
:mod:`~gamodel.track.association.consensus`: per marker, a tuple built from its triangulated
views and its one-camera neighbours, scored by the same costs, then the same search.
"""

from __future__ import annotations

import dataclasses
import time
from math import comb, factorial

import numpy as np

from gamodel.track.association import consensus, fast
from gamodel.track.association.blocks import block_parts
from gamodel.track.association.config import AssociationConfig
from gamodel.track.association.costs import (DEFAULT_PD, DEFAULT_PR_SIGMA_PX, FrameTerms, clip_pd,
                                             log_false_alarm, miss_costs, pair_costs, score_tables,
                                             shared_detections, with_absence)
from gamodel.track.association.gating import dense_grid, gate_pairs
from gamodel.track.association.hypotheses import JointHypothesis
from gamodel.track.association.search import assemble, split, table_parts
from gamodel.track.association.tables import grid as tuple_grid
from gamodel.track.association.tables import option_table
from gamodel.vision.triangulate import TupleScorer

__all__ = ["JointHypothesis", "Associator", "NearestNeighbourAssociator", "count_combinations",
           "AssociationConfig", "DEFAULT_PD", "with_absence"]

_FIELDS = frozenset(f.name for f in dataclasses.fields(AssociationConfig))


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


def _timings(stamps, n_coupled: int, n_blocks: int) -> dict:
    """last_timings from the stamps (start, gated, tables, Murty path, merged)."""
    t0, t1, t2, t3, t4 = stamps
    return {"gate": t1 - t0, "independent": t2 - t1, "kbest": t3 - t2, "merge": t4 - t3,
            "combine": t4 - t1, "total": t4 - t0, "n_coupled": n_coupled, "n_blocks": n_blocks}


class Associator:
    """Multi-camera association: per-marker tuple tables, conflict-free picks of coupled
    groups, per-camera Murty k-best for groups too large for tables; P_R over the views.

    ``Associator(config, **changes)``: the settings are an :class:`AssociationConfig` (None =
    its defaults, the tracker's) with ``changes`` as field overrides, e.g.
    ``Associator(use_pr=False)`` or ``Associator(AssociationConfig.paper(), n_best=1)``.
    A ``pr_sigma_px`` left None (the configuration resolves it to the model's pixel noise with
    ``for_model``) is DEFAULT_PR_SIGMA_PX = 1 px here, the associator knowing no model.
    The settings read as attributes (``assoc.n_best``); ``config`` holds them all.
    """

    def __init__(self, config: AssociationConfig | None = None, **changes):
        config = dataclasses.replace(config or AssociationConfig(), **changes)
        self.config = config.for_model(DEFAULT_PR_SIGMA_PX)
        self.last_timings: dict = {}
        self._rig_cache = None

    def __getattr__(self, name):
        if name in _FIELDS and "config" in self.__dict__:
            return getattr(self.__dict__["config"], name)
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    def associate(self, uv_pred, S, pd, valid, detections, cams_packed, image_sizes):
        """The n best joint hypotheses of one frame.

        uv_pred (M, N, 2) px predicted marker images; S (M, N, 2, 2) px^2 innovation
        covariances; pd (M, N) detection probabilities (None = DEFAULT_PD); valid (M, N) bool
        (marker expected in the image); detections: list of M arrays (Q_m, 2) px;
        cams_packed (M, 21); image_sizes (M, 2) (width, height) px.
        Returns a list of :class:`JointHypothesis`, best first, probs summing to 1.
        ``last_timings`` then holds seconds per stage: gate (gating and costs), independent
        (per-marker tuple tables, their terms and the coupled groups), kbest (groups on the
        Murty path), merge, combine (all after gating), total; and the counts n_coupled,
        n_blocks (Murty-path groups).
        """
        t0 = time.perf_counter()
        cfg = self.config
        valid = np.asarray(valid, dtype=bool)
        uv_pred, S = np.asarray(uv_pred, float), np.asarray(S, float)
        grid = dense_grid(uv_pred, S, detections, cfg.gate_prob, valid)
        if grid is not None and cfg.tables and cfg.consensus and \
                consensus.applies(grid, cfg.exhaustive_limit):
            return self._consensus(grid, pd, valid, cams_packed, image_sizes, t0)
        mode = fast.applies(grid, valid.shape[0], cfg.max_combinations) if \
            cfg.fast and cfg.tables and grid is not None else None
        if mode is not None:
            t1 = time.perf_counter()
            out = fast.associate(grid, pd, valid, self._rig(cams_packed), image_sizes, mode, cfg)
            if out is not None:
                t2 = time.perf_counter()
                self.last_timings = _timings((t0, t1, t2, t2, t2), out[1], 0)  # no kbest, merge
                return out[0]
        fp = grid.pairs() if grid is not None else gate_pairs(uv_pred, S, detections,
                                                              cfg.gate_prob, valid)
        return self._general(fp, clip_pd(pd, valid), detections, cams_packed, image_sizes, t0)

    def _consensus(self, grid, pd, valid, cams_packed, image_sizes, t0):
        """The consensus path (many cameras) on the frame's dense grid."""
        t1 = time.perf_counter()
        out, n_coupled = consensus.associate(grid, pd, valid, self._rig(cams_packed), image_sizes,
                                             self.config)
        t2 = time.perf_counter()
        self.last_timings = _timings((t0, t1, t2, t2, t2), n_coupled, 0)  # no kbest, merge
        return out

    def _general(self, fp, pd, detections, cams_packed, image_sizes, t0):
        """The general path on the frame's gated pairs fp (and clipped P_D (M, N))."""
        cfg = self.config
        M, N = pd.shape
        log_fa = log_false_alarm(cfg.false_alarm_rate, image_sizes)
        pair = pair_costs(fp.d2, fp.logdet[fp.cam, fp.rows], pd[fp.cam, fp.rows], log_fa[fp.cam])
        miss = miss_costs(pd)
        t1 = time.perf_counter()
        scorer = TupleScorer(detections, self._rig(cams_packed), (fp.cam, fp.cols))
        counts = np.bincount(fp.cam * N + fp.rows, minlength=M * N).reshape(M, N)
        terms = FrameTerms(pd, log_fa, shared_detections(fp.cam, fp.cols, M), counts.sum(axis=0))
        markers, coupled, big = split(fp, counts, cfg)
        parts, lone, table = [], markers, (np.zeros((0, 1)), None)
        if markers.size:
            cost, det = option_table(fp, pair, miss, counts, markers)
            tot, tup = tuple_grid(cost, det)
            score_tables(tot, tup, cost.shape[2], scorer, tup, markers, terms, cfg)
            parts, lone, table = table_parts(tot, tup, markers, coupled, cfg)
        t2 = time.perf_counter()
        if big:
            parts += block_parts((fp, pair, miss, counts), big, scorer, terms, cfg)
        t3 = time.perf_counter()
        out = assemble(lone, table, parts, (M, N), cfg.n_best)
        self.last_timings = _timings((t0, t1, t2, t3, time.perf_counter()), len(coupled), len(big))
        return out

    def _rig(self, cams):
        """Camera constants, recomputed only when the cameras change."""
        cached = self._rig_cache
        if cached is None or cached[0].shape != np.shape(cams) or not np.array_equal(cached[0], cams):
            self._rig_cache = cached = TupleScorer.rig(cams)
        return cached


# the baseline lives in its own module; re-exported here (its documented home)
from gamodel.track.association.nearest import NearestNeighbourAssociator  # noqa: E402
