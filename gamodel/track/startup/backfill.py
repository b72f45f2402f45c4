"""Backfilling: the frames before a start-up, tracked backwards in time from the first good state.

The automatic start-up (gamodel.track.startup.init) succeeds only on some window, at frame s say, and a
re-initialisation after a loss likewise; the frames before s were LOST. Once the forward filter
has its state at s (after the update at s) and has proved it (``loss_frames`` frames later the
track is not lost and that frame was good; gamodel.track.runstate), ``fill_before`` runs the same filter
backwards over frames s-1, s-2, ... down to ``lo`` (frame 0, or the frame after the previous
tracked segment) and writes its estimates into those frames with status BACKFILLED.

Time reversal. With the sign vector D = (+1 for positions, -1 for velocities) the reversed state
x' = D x follows the forward model backwards: for one constant-velocity coordinate
(gamodel.track.filters.dynamics, x_{k+1} = F x_k + G w_k)

    theta_k         = theta_{k+1} + dt (-theta_dot_{k+1}) + dt^2 / 2 w_k
    (-theta_dot_k)  = (-theta_dot_{k+1}) + dt w_k

i.e. ``x'_k = F x'_{k+1} + G w_k`` with the same F, G and Q; a random-walk origin (no velocity)
is symmetric as it is, and so is a marker displacement (gamodel.track.filters.dynamics.with_displacements:
stationary, hence time-reversible). So the backward pass is the unchanged filter (association, occlusion,
update, joint limits: the EKF's clip zeroes a velocity, the PF's reflection negates it, both
sign-symmetric) started from (D x_s, D P_s D) and fed the frames in reverse order. In forward
coordinates its transition is D F D (``backward_transition``; F^-1 but for the displacements),
which the smoother uses (outputs.smooth).

The backward pass stops at ``lo`` or when it would itself be declared lost (``loss_frames``
consecutive bad frames, same rule as forward, counted by its own counter); its bad run is then
blanked (LOST) like the forward loop's. The forward filter, the run's state and (PF) its random
stream are untouched: the backward pass runs a fresh stage (the PF one seeded from (seed, s)), so
the forward frames are identical with and without backfilling.
"""

from __future__ import annotations

import time

import numpy as np


def reversal_signs(pm) -> np.ndarray:
    """D (n_x,): +1 for the positions (and marker displacements), -1 for the velocities of
    process model ``pm``."""
    d = np.ones(pm.n_x)
    d[pm.n_q: pm.n_x - getattr(pm, "n_disp", 0)] = -1.0
    return d


def backward_transition(pm) -> np.ndarray:
    """The backward pass's transition in forward coordinates, D F D (n_x, n_x): F^-1 for the
    constant-velocity and random-walk blocks; the displacement block (stationary, reversible)
    keeps its decay a."""
    d = reversal_signs(pm)
    return pm.F * np.outer(d, d)


def reversed_start(stage, pm) -> tuple[np.ndarray, np.ndarray]:
    """The backward filter's start (D x, D P D) (copies) from a forward stage's estimate x
    (n_x,), covariance P (n_x, n_x) (EKF: filtered; PF: the particles' weighted mean and
    covariance); pm: the process model."""
    d = reversal_signs(pm)
    return np.asarray(stage.x, float) * d, np.asarray(stage.P, float) * np.outer(d, d)


def fill_before(tracker, get, rec, s: int, lo: int, start, counter) -> int:
    """Track frames s-1 down to lo backwards from ``start`` = (D x, D P D), frame s's state
    (``reversed_start``), and record them as BACKFILLED. get(k): frame k's detections (list over
    cameras of (Q, 2) pixel arrays); rec: the run's outputs.Recorder; counter: a fresh loss
    counter of the backward pass (gamodel.track.runstate.LossCounter). Returns the first frame
    left filled (s when nothing was filled)."""
    if s <= lo:
        return s
    t0 = time.perf_counter()
    d = reversal_signs(tracker.pm)
    stage = tracker.make_stage(rng=np.random.default_rng([tracker.cfg.seed, s]), samples=False)
    stage.reset(*start, tracker.p)
    first = s
    for k in range(s - 1, lo - 1, -1):
        assign, nis, bad = tracker.process(stage, get(k))
        rec.backfilled(k, stage, d, assign, nis)
        first = k
        if counter.count(bad):  # lost backwards: blank its bad run
            rec.blank(k, k + counter.bad)
            first = k + counter.bad
            break
    tracker.add_time("backfill", time.perf_counter() - t0)
    return first


def previous_end(status: np.ndarray, s: int, lost: int) -> int:
    """The first frame a backward pass from s may fill: one after the last frame before s whose
    status (T,) is not ``lost`` (0 when there is none)."""
    kept = np.flatnonzero(status[:s] != lost)
    return int(kept[-1]) + 1 if kept.size else 0
