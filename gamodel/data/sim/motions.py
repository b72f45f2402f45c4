"""The paper's three motions as joint-angle trajectories in a model's own state.

Every motion is a function ``(module, fps=60, duration=..., seed=0) -> Q (T, N_STATE)`` (angles in
radians, origin in metres, T = round(duration * fps) frames, t = k / fps) taking a generated model
module (``gamodel.runtime.loader.load("two_legs")``), so the trajectories are exactly representable and
trackable. States are looked up by name in ``module.STATE_NAMES``; any state a motion does not
drive stays 0. The seed varies subject-level amplitudes and timing by a few percent.

- ``walking`` (two_legs): sagittal hip/knee/ankle curves shaped like the normal-gait averages of
  Winter (*Biomechanics and Motor Control of Human Movement*), pelvic list (compensated at the
  hip) and rotation, ~1.3 m/s with a ~1.1 s cycle. The horizontal origin motion over a cycle is
  the one that keeps the weighted floor-contact point still (``stride_profile``, smoothed to two
  harmonics), so the stance foot barely slips and the stride length follows from the joint
  curves; the cycle time is stride / speed. The subject walks back and forth along X over a
  3-stride walkway (the models have no whole-body heading, so it cannot turn round; with
  ``path="onwards"`` it walks forwards only, and gamodel.data.sim.scene lays that along a
  circle or a figure of eight, turning the subject with the path's tangent): the gait
  phase is tied to the distance walked, so the return pass is the time-reversed gait (which
  backward walking closely resembles, Thorstensson 1986), and the reversals happen at rest in
  double support. The height of the origin puts the lowest foot point (heel ~ ankle - 0.10 m,
  sole ~ toe - 0.02 m) on the floor z = 0, smoothed over the cycle (``height_profile``) so
  the feet are never below the floor and at most ~15 mm above it; that is the vertical bob.
- ``tap_dance`` (two_legs, gamodel.data.sim.tap_dance): shuffles, back brushes past the standing
  ankle, crossed shuffles in front of the standing foot and flaps at ~4.5-6 Hz, legs
  alternating every 2 s, toe speeds of several m/s, origin nearly still.
- ``golf`` (two_arms, gamodel.data.sim.golf): address, backswing (0.7 s), downswing (0.25 s, hands
  and wrists at high speed), follow-through and finish within 1.5 s, then a return to address;
  repeated, both hands on one club (see that module).
"""

from __future__ import annotations

import numpy as np

from gamodel.data.sim.base import (DEG, StateTable, floor_clearance, frame_times, periodic_curve,
                              stand_on_floor)
from gamodel.data.sim.golf import golf
from gamodel.data.sim.tap_dance import tap_dance

# Normal gait (deg) vs fraction of the cycle from heel strike, after Winter's averages.
GAIT_HIP_FLEXION = [(0.0, 25), (0.12, 21), (0.3, 4), (0.5, -13), (0.62, -3), (0.75, 17),
                    (0.87, 27)]
GAIT_KNEE_FLEXION = [(0.0, 4), (0.15, 17), (0.4, 4), (0.55, 20), (0.62, 40), (0.73, 63),
                     (0.87, 30), (0.97, 3)]
GAIT_ANKLE_DORSI = [(0.0, -2), (0.07, -7), (0.3, 6), (0.48, 11), (0.62, -17), (0.7, -8),
                    (0.8, 2), (0.92, 1)]


def _back_and_forth(t, length: float, speed: float):
    """Walkway position s(t) in [0, length] m, starting at rest at 0: cruise at ``speed`` m/s
    with smooth (tanh-shaped) reversals. Returns s (T,)."""
    k = 3.0
    sq = lambda x: np.tanh(k * np.sin(2 * np.pi * x)) / np.tanh(k)
    grid = np.linspace(0.0, 0.5, 4001)
    mean_half = np.trapezoid(sq(grid), grid) / 0.5          # mean |velocity| / speed over a pass
    period = 2.0 * length / (speed * mean_half)
    fine = np.arange(0.0, (t[-1] if len(t) else 0.0) + 0.01, 1.0 / 2400)   # fps-independent
    v = speed * sq(fine / period)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(fine))])
    return np.interp(t, fine, s)


def _gait_pose(module, phase_l, amp, twist) -> StateTable:
    """Pelvis and leg angles at left-leg gait phases (T,) (0 = left heel strike), origin at 0.
    amp (3,): hip, knee, ankle amplitude scales; twist (2,) rad: thigh rotation offsets."""
    st = StateTable(module, len(phase_l))
    hip = periodic_curve(GAIT_HIP_FLEXION, DEG * amp[0])
    knee = periodic_curve(GAIT_KNEE_FLEXION, DEG * amp[1])
    ankle = periodic_curve(GAIT_ANKLE_DORSI, DEG * amp[2])
    for k, (side, ph) in enumerate((("l", phase_l), ("r", phase_l + 0.5))):
        sign = 1.0 if side == "l" else -1.0
        pelvic_list = 4.0 * DEG * np.sin(2 * np.pi * (phase_l - 0.05))
        st[f"{side}_hip_x"] = pelvic_list
        st[f"{side}_hip_z"] = -5.0 * DEG * np.cos(2 * np.pi * phase_l)           # rotation
        st[f"{side}_thigh_y"] = -hip(ph)
        # hip ab/adduction compensates the list (feet stay under the hips) plus a small swing
        st[f"{side}_thigh_x"] = (sign * DEG * (-1.5 * np.cos(2 * np.pi * (ph - 0.15)) + 1.0)
                                 - pelvic_list)
        st[f"{side}_thigh_z"] = sign * (3.0 * DEG * np.sin(2 * np.pi * ph) + twist[k])
        st[f"{side}_shank_angle"] = knee(ph)
        st[f"{side}_foot_angle"] = -ankle(ph)
    return st


def _contact_points(module, Q) -> np.ndarray:
    """The four floor contact points (heels, soles) of floor_clearance, (T, 4, 3) m."""
    X = module.markers_batch(Q)
    names = list(module.MARKER_NAMES)
    idx = [names.index(f"{s}_{m}") for m, s in (("ankle", "l"), ("ankle", "r"), ("toe", "l"), ("toe", "r"))]
    return X[:, idx]


def stride_profile(module, amp, twist, harmonics: int = 2, n: int = 720):
    """Horizontal motion of the origin over one gait cycle that keeps the floor contact point
    still (the weighted lowest contact point of the legs, as on a treadmill), smoothed to its
    mean and first ``harmonics`` harmonics. Returns (stride m, XY(phase) -> (..., 2) m, with
    XY(0) = 0; x advances by ``stride`` per cycle, y is a periodic sway)."""
    ph = np.arange(n) / n
    st = _gait_pose(module, ph, amp, twist)
    stand_on_floor(module, st)
    h = floor_clearance(module, st.Q)
    w = np.exp(-(h - h.min(axis=1, keepdims=True)) / 0.003)
    w /= w.sum(axis=1, keepdims=True)
    rel = _contact_points(module, st.Q)[:, :, :2]                    # relative to a (a = 0)
    drel = (np.roll(rel, -1, axis=0) - np.roll(rel, 1, axis=0)) * (n / 2.0)
    spec = np.fft.rfft(-(w[..., None] * drel).sum(axis=1), axis=0) / n   # d(origin)/d(phase)
    stride, k = spec[0, 0].real, np.arange(1, harmonics + 1)[:, None]
    c = 2.0 * spec[1:harmonics + 1]                                  # (H, 2)

    def XY(phase):
        phase = np.asarray(phase, float)[..., None, None]
        wave = (c / (2j * np.pi * k) * (np.exp(2j * np.pi * k * phase) - 1.0)).real.sum(-2)
        return wave + np.array([stride, 0.0]) * phase[..., 0, :]
    return stride, XY


def height_profile(module, amp, twist, harmonics: int = 6, n: int = 720):
    """Origin height over a gait cycle: the height that puts the lowest foot contact point on
    the floor, smoothed to ``harmonics`` harmonics (realistic vertical accelerations instead of
    jolts at every change of contact) and raised just enough that no foot goes below the floor
    (feet then hover at most ~1.5 mm per harmonic dropped, ~14 mm here). Returns Z(phase) m."""
    st = _gait_pose(module, np.arange(n) / n, amp, twist)           # a_z = 0
    need = -floor_clearance(module, st.Q).min(axis=1)
    spec = np.fft.rfft(need) / n
    spec[harmonics + 1:] = 0.0
    shift = max(0.0, float((need - np.fft.irfft(spec * n, n)).max())) + 1e-4   # grid margin
    k = np.arange(len(spec))

    def Z(phase):
        e = np.exp(2j * np.pi * k * np.asarray(phase, float)[..., None])
        return (spec[0].real + 2.0 * (spec[1:] * e[..., 1:]).real.sum(-1)) + shift
    return Z


def _onwards(t, speed: float, start: float = 1.0):
    """Distance walked s(t) m along a path that never turns back: from rest, reaching
    ``speed`` m/s after ``start`` s (quintic ramp of the speed). Returns s (T,)."""
    x = np.clip(np.asarray(t, float) / start, 0.0, 1.0)
    ramp_area = start * x ** 4 * (2.5 - 3 * x + x * x)      # integral of the smoothstep
    return speed * (ramp_area + np.maximum(np.asarray(t, float) - start, 0.0))


def walking(module, fps: float = 60.0, duration: float = 20.0, seed: int = 0,
            path: str = "line") -> np.ndarray:
    """Walking back and forth along X (see the module docstring), or with ``path`` "onwards"
    always forwards (a_x the distance walked from 0, for gamodel.data.sim.scene to lay along a
    turning path). Returns Q (T, N_STATE)."""
    t, rng = frame_times(fps, duration), np.random.default_rng(seed)
    amp = np.array([1.05, 1.04, 1.0]) * (1.0 + 0.04 * rng.standard_normal(3))
    twist = DEG * rng.standard_normal(2)
    speed = 1.3 * (1.0 + 0.03 * rng.standard_normal())
    stride, progress = stride_profile(module, amp, twist)
    line = path == "line"
    s = _back_and_forth(t, 3.0 * stride, speed) if line else _onwards(t, speed)
    phase_l = 0.05 + s / stride                      # reversals at left loading response
    st = _gait_pose(module, phase_l, amp, twist)
    xy = progress(phase_l) - progress(0.05)
    st["a_x"] = xy[:, 0] - (1.5 * stride if line else 0.0)
    st["a_y"] = xy[:, 1] - (progress(np.linspace(0, 1, 100))[:, 1]).mean()
    st["a_z"] = height_profile(module, amp, twist)(phase_l)
    return st.Q


MOTIONS = {
    "walking": ("two_legs", walking),
    "tap_dance": ("two_legs", tap_dance),
    "golf": ("two_arms", golf),
}

__all__ = ["MOTIONS", "walking", "tap_dance", "golf", "floor_clearance", "periodic_curve",
           "stride_profile", "height_profile"]
