"""The association's settings: one frozen object, each value defined here once.

The defaults are the tracker's (``gamodel track``): real recordings carry markers the model does
not track (3D clutter) and gaps (absent markers). :meth:`AssociationConfig.paper` is the paper's
model: independent 2D false alarms only, every marker present.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass


@dataclass(frozen=True)
class AssociationConfig:
    """B: hypotheses kept per camera for coupled markers (the Murty path); n_best: joint
    hypotheses returned; gate_prob: chi-square gate probability; false_alarm_rate: expected
    false alarms per camera per frame (uniform over the image); use_pr: add the multi-view
    triangulation term P_R; pr_sigma_px: per-view reprojection residual std (px) of a correct
    multi-view assignment, None = the model's pixel noise (MEASUREMENT_NOISE_PX, set by
    :meth:`for_model`; an Associator given None uses costs.DEFAULT_PR_SIGMA_PX, 1 px);
    clutter_density: unmodelled 3D points per m^3 near the body (0: the paper's 2D false alarms
    only); p_absent: probability that a marker is not in the frame at all (0: every marker
    present); max_combinations / beam_width: exhaustive-scoring limit and the beam above it;
    prune_gap: hypotheses costing more than the best + prune_gap nats are dropped; tables=False
    sends every group through the Murty path (the paper's search); fast=False skips the fast
    path for uncoupled frames (identical results); consensus: frames whose exhaustive tables
    would exceed exhaustive_limit tuples per marker build each marker's tuples from its
    triangulated views instead (:mod:`gamodel.track.association.consensus`: linear in the
    cameras; False: the exhaustive tables and the Murty path above max_combinations)."""

    # the search: hypotheses kept and returned, the gate
    B: int = 8
    n_best: int = 5
    gate_prob: float = 0.9999
    # the likelihood: what a joint hypothesis costs
    false_alarm_rate: float = 1.0
    use_pr: bool = True
    pr_sigma_px: float | None = None
    clutter_density: float = 50.0
    p_absent: float = 0.05
    # how exhaustively the search runs, and which paths it may take
    max_combinations: int = 4096
    beam_width: int = 256
    prune_gap: float = 10.0
    tables: bool = True
    fast: bool = True
    consensus: bool = True
    exhaustive_limit: int = 32

    @classmethod
    def paper(cls, **changes) -> "AssociationConfig":
        """Ringer & Lasenby's model: no 3D clutter, no absent markers (then ``changes``)."""
        return dataclasses.replace(cls(clutter_density=0.0, p_absent=0.0), **changes)

    def for_model(self, noise_px: float) -> "AssociationConfig":
        """This configuration with ``pr_sigma_px`` resolved to the model's pixel noise if None."""
        if self.pr_sigma_px is not None:
            return self
        return dataclasses.replace(self, pr_sigma_px=float(noise_px))
