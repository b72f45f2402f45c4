"""The seams of the tracker: what each swappable part must provide (typing Protocols).

The frame loop (:mod:`gamodel.track.tracker`) talks to its parts only through these; any object
with the same methods can replace the default part (Stone Soup's habit). Shapes: M cameras,
N markers, Q_m detections in camera m, n_x filter states; units pixels, metres, radians.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

if TYPE_CHECKING:  # annotations only: the parts import nothing of each other
    from gamodel.track.association.hypotheses import JointHypothesis


@runtime_checkable
class Associator(Protocol):
    """Data association of one frame (default: :class:`gamodel.track.association.associator.Associator`)."""

    last_timings: dict

    def associate(self, uv_pred: np.ndarray, S: np.ndarray, pd: np.ndarray | None,
                  valid: np.ndarray, detections: list, cams_packed: np.ndarray,
                  image_sizes: np.ndarray) -> list[JointHypothesis]:
        """The best joint hypotheses, best first, probabilities summing to 1.

        uv_pred (M, N, 2) predicted images; S (M, N, 2, 2) innovation covariances (px^2);
        pd (M, N) detection probabilities or None; valid (M, N) bool; detections: M arrays
        (Q_m, 2) px; cams_packed (M, 21); image_sizes (M, 2) (width, height) px.
        """


@runtime_checkable
class Occlusion(Protocol):
    """Detection probabilities from the predicted pose (default:
    :func:`gamodel.track.occlusion.detection_probability`)."""

    def __call__(self, centres: np.ndarray, X: np.ndarray, A: np.ndarray, B: np.ndarray,
                 radii: np.ndarray, exclude: np.ndarray | None, pd0: float) -> np.ndarray:
        """P_D (M, N): camera centres (M, 3), markers X (N, 3), rods from A to B (S, 3) with
        radii (S,), ``exclude`` (N, S) bool rods that cannot hide a marker (its own), the
        unoccluded P_D ``pd0``."""


@runtime_checkable
class FilterStage(Protocol):
    """A recursive filter as the frame loop drives it (EKF or particle filter,
    :mod:`gamodel.track.filters`)."""

    x: np.ndarray

    def reset(self, x: np.ndarray, P: np.ndarray, p: np.ndarray) -> None:
        """Start from state x (n_x,), covariance P (n_x, n_x), subject parameters p."""

    def predict(self) -> None:
        """Propagate the state one frame (``x(k+1) = F x(k) + G v(k)``)."""

    def predicted(self, p: np.ndarray) -> tuple:
        """(uv (M, N, 2), S (M, N, 2, 2), valid (M, N), X (N, 3), J (joints, 3)) at the
        prediction."""

    def update(self, hyps: list, detections: list, uv: np.ndarray, S: np.ndarray) -> tuple:
        """Correct with the joint hypotheses; returns (assign (M, N) int, -1 = missed, mean
        normalised innovation per pair)."""


class StartResult(Protocol):
    """What an initialiser returns: pose q and velocity qdot (N_STATE,) at window frame
    ``frame_offset``, subject parameters p (N_PARAM,), RMS reprojection residual (px)."""

    q: np.ndarray
    qdot: np.ndarray
    p: np.ndarray
    frame_offset: int
    residual_px: float


@runtime_checkable
class Initialiser(Protocol):
    """Start-up from a window of unlabeled detections (default:
    :func:`gamodel.track.startup.init.initialise`); raises
    :class:`gamodel.track.startup.init.InitFailed` when the window holds no body."""

    def __call__(self, module, cams: list, frames_dets: list, fps: float, *,
                 fit_lengths: bool = True, **kwargs) -> StartResult:
        """frames_dets: per frame, per camera (Q_m, 2) pixel arrays."""
