"""The benchmark baseline association: per camera, greedy nearest neighbour inside the gate.

Re-exported by :mod:`gamodel.track.association.associator` (``NearestNeighbourAssociator``).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from gamodel.track.association.config import AssociationConfig
from gamodel.track.association.gating import gate_frame
from gamodel.track.association.hypotheses import JointHypothesis

__all__ = ["NearestNeighbourAssociator"]


class NearestNeighbourAssociator:
    """Baseline: per camera, greedy nearest neighbour inside the gate (no Murty, no P_R).

    Pairs are taken in increasing Mahalanobis distance, each marker and detection once.
    Constructed as :class:`Associator` (``config``, field overrides); of the settings only
    ``gate_prob`` applies. Same ``associate`` signature; returns one hypothesis with prob 1 and
    log_score ``-sum d1^2 / 2``.
    """

    def __init__(self, config: AssociationConfig | None = None, **changes):
        self.config = dataclasses.replace(config or AssociationConfig(), **changes)
        self.gate_prob = self.config.gate_prob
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
        self.last_timings = {"gate": dt, "independent": 0.0, "kbest": 0.0, "merge": 0.0,
                             "combine": 0.0, "total": dt, "n_blocks": 0}
        return [JointHypothesis(assign, -0.5 * total, 1.0)]
