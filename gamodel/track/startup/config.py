"""The start-up's settings (section ``startup`` of :class:`gamodel.track.config.TrackerConfig`):
when and on what the tracker (re)starts, and the initialiser's thresholds (``startup.init``);
each default is defined here once."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class InitSettings:
    """Thresholds (pixels, metres, relative). ``min_markers`` None: max(3, ceil(0.6 N_MARKER))."""

    epipolar_px: float = 3.0        # pair match: symmetric epipolar distance
    reproj_px: float = 3.0          # 3D candidate: max reprojection residual per view
    extend_px: float = 4.0          # gate for adding a third (fourth, ...) view
    length_tol: float = 0.3         # relative tolerance on kinematic distances with the lengths
                                    # free (label_frame with fit_lengths: when the YAML lengths
                                    # fail, any subject 0.75-1.25x them)
    fixed_tol: float = 0.05         # the same with lengths fixed
    abs_tol: float = 0.02           # metres added to every bound
    fit3d_rms: float = 0.02         # metres: a labelled 3D fit must be this good
    gate_px: float = 6.0            # 2D association gate after a fit
    first_gate_px: float = 15.0     # first window-fit pass with fit_lengths (0: one pass)
    wide_gate_px: float = 25.0      # first association in a new frame
    max_residual_px: float = 3.0    # final RMS reprojection residual (inliers)
    min_markers: int | None = None
    n_labellings: int = 12          # labellings fitted in 3D
    n_free_labellings: int = 40     # the same in the population search (looser bounds rank
                                    # the true labelling lower: 19th in a 12-camera walk)
    max_nodes: int = 100000         # labelling search budget (branch-and-bound nodes)
    n_starts: int = 3               # pose starts per labelling
    samples: int = 3000             # poses sampled for the kinematic bounds
    smooth: float = 0.05            # std of q_t - q_{t-1} in the window fit (m, rad per frame)
    prior_sigma: float = 0.02       # m: prior on p toward the YAML values (weakly seen parts)
    length_prior: float = 0.12      # relative: a length's prior std is this x its YAML value
                                    # (if larger than prior_sigma): adult segments vary by about
                                    # +-12 % (1 sd) across people, so 0.75-1.25x is ~2 sd
    n_window_checks: int = 4        # labellings of that search checked on the whole window
    complete_frac: float = 0.9      # a start-up with the YAML lengths that associates fewer
                                    # of the window's (frame, marker) pairs also tries that search
    pose_sigma: float | None = 1.0  # rad: prior on the angles toward neutral (free directions)
    noise_floor: float = 0.005      # m: labelling fits below this residual tie ...
    plausibility: float = 1.0       # ... and are told apart by the pose (labelling.implausibility)
    pose_scale: float = 0.005       # m: weight of that pull toward neutral in its 3D refit
    seed: int = 0


@dataclass(frozen=True)
class StartupConfig:
    """window: frames handed to the initialiser; fit_lengths: the first automatic start-up fits
    the subject's lengths and offsets (re-starts keep them); retry_frames: frames between failed
    (re-)initialisation attempts; backfill: track the lost frames before each (re-)start
    backwards in time (gamodel.track.startup.backfill); init: the initialiser's thresholds."""

    window: int = 10
    fit_lengths: bool = True
    retry_frames: int = 5
    backfill: bool = True
    init: InitSettings = field(default_factory=InitSettings)
