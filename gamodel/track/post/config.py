"""Settings of a run's post-processing (sections ``refit`` and ``outputs`` of
:class:`gamodel.track.config.TrackerConfig`); each default is defined here once."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal


@dataclass(frozen=True)
class RefitSettings:
    """span: first-pass frames the refit draws from (0: the whole take); n_frames: frames fitted
    jointly; min_frames, min_usable_frac: fewer usable frames than min_frames, or than this
    fraction of the span, raise RefitSkipped (a first pass mostly lost or thinly seen has
    untrustworthy associations); min_marker_frac: a usable frame has this fraction of the
    markers assigned in >= 2 cameras; f_scale in sigmas (the model's
    MEASUREMENT_NOISE_PX); prior_sigma m (toward the YAML values; length_prior relative, for
    lengths: anthropometric); pose_sigma rad (toward
    neutral, for directions the data leaves free); outlier_px: observations with a larger
    residual after the first fit are dropped before the second (0: one fit only); rounds:
    refit-and-track rounds in :func:`track_two_pass` (each refit starts from the previous
    round's pass over the span)."""

    span: int = 600
    n_frames: int = 90
    min_frames: int = 20
    min_usable_frac: float = 0.5
    min_marker_frac: float = 0.6
    loss: Literal["linear", "soft_l1", "huber", "cauchy", "arctan"] = "soft_l1"
    f_scale: float = 3.0
    prior_sigma: float | None = 0.02
    length_prior: float = 0.12  # relative: with the YAML values as the prior's centre, a
                                # length's std is max(prior_sigma, this x its value)
    pose_sigma: float | None = 1.0
    max_nfev: int = 30
    outlier_px: float = 4.0
    rounds: int = 1


@dataclass(frozen=True)
class OutputsConfig:
    """What a run keeps besides the estimates: keep_samples, the particle filter's particles and
    weights of every frame (histograms); keep_covariances, the filtered and predicted states and
    covariances (the RTS smoother needs them)."""

    keep_samples: bool = False
    keep_covariances: bool = False
