"""The filter's and the process model's settings (sections ``filter`` and ``motion`` of
:class:`gamodel.track.config.TrackerConfig`); each default is defined here once."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class FilterConfig:
    """kind: ``ekf`` or ``pf`` (particle filter); n_particles, proposal (``linearised``: the
    locally linearised optimal proposal, ``prior``: bootstrap) and estimate (``mean`` or
    ``map``, the highest-weight particle) of the particle filter; sd0: the initial std of a
    (re)start: origin (m), angles (rad), origin velocity (m/s), angular velocities (rad/s)."""

    kind: Literal["ekf", "pf"] = "ekf"
    n_particles: int = 500
    proposal: Literal["linearised", "prior"] = "linearised"
    estimate: Literal["mean", "map"] = "mean"
    sd0: tuple[float, float, float, float] = (0.01, 0.02, 0.2, 1.0)


@dataclass(frozen=True)
class MotionConfig:
    """The process model (gamodel.track.filters.dynamics).

    origin: ``constant_velocity`` (white acceleration noise, like the angles) or ``random_walk``.
    A walking subject moves the origin by centimetres per frame, which a random walk predicts as
    no motion at all: its gates must then cover the whole step, and neighbouring markers fall
    inside them; a constant-velocity origin predicts the step and keeps the gates small.
    origin_accel: m/s^2, the origin's acceleration std. The hip's height has kinks where the
    stance foot changes; this covers them without widening the gates much.
    soft_tissue_sd (m, 0 = off) and soft_tissue_tau (s): stationary std and correlation time of
    each marker's displacement states (EKF only; dynamics.with_displacements).
    soft_tissue_start: a (re)start's displacement std as a fraction of soft_tissue_sd. The
    start-up put the model on the detections, so the displacements start near 0 and spread to
    their stationary std over ~tau: a wide start would let a marker slide onto a neighbouring
    point while the pose is still uncertain.
    """

    origin: Literal["constant_velocity", "random_walk"] = "constant_velocity"
    origin_accel: float = 40.0
    soft_tissue_sd: float = 0.0
    soft_tissue_tau: float = 1.0
    soft_tissue_start: float = 0.05
