"""Tap dance (two_legs)."""

from __future__ import annotations

import numpy as np

from gamodel.sim.base import StateTable, floor_clearance, frame_times, softmin

def _window(tau, start: float, stop: float, rise: float = 0.25, period: float = 4.0):
    """Periodic C2 smooth box: 1 inside [start, stop] (mod period), 0 outside, quintic ramps of
    ``rise`` s centred on the edges. tau (T,) s -> (T,)."""
    def ramp(x):
        x = np.clip(x, 0.0, 1.0)
        return x ** 3 * (10 - 15 * x + 6 * x * x)
    return sum(ramp((tau + k - start) / rise + 0.5) * ramp((stop - tau - k) / rise + 0.5)
               for k in (-period, 0.0, period))


def _tap_moves(tau, t, f):
    """Gesture-leg targets (thigh_y, thigh_x, knee, foot) per 4 s bar for the left (0-2 s) and
    right (2-4 s) legs; ``f`` the tap rate (Hz). The crossing leg swings across in front of the
    other leg and back at f / 4 once it is forward (so it never passes through it).
    Returns {side: (4, T) rad}."""
    w = 2 * np.pi * f * t
    shuffle = np.array([-0.22 - 0.12 * np.sin(w), 0 * t, 0.5 + 0.15 * np.sin(w + 1.0),
                        0.25 + 0.3 * np.sin(w + 0.5)])
    swing = (-0.16 - 0.18 * np.cos(0.5 * w)) * _window(tau, 1.15, 1.65, rise=0.2)
    cross = np.array([-0.6 + 0 * t, swing, 0.6 + 0.12 * np.sin(0.75 * w),
                      0.3 + 0.28 * np.sin(0.75 * w)])
    heel_toe = np.array([-0.18 + 0.05 * np.sin(0.5 * w), 0 * t, 0.3 + 0.25 * np.sin(0.5 * w),
                         0.05 + 0.45 * np.sin(0.5 * w)])
    rest = np.array([-0.06 + 0 * t, 0 * t, 0.15 + 0 * t, -0.08 + 0 * t])
    out = {}
    for side, t0 in (("l", 0.0), ("r", 2.0)):
        moves = [(shuffle, t0 + 0.2, t0 + 1.0),
                 (cross if side == "l" else heel_toe, t0 + 1.0, t0 + 1.8)]
        weight = sum(_window(tau, a, b) for _, a, b in moves)
        out[side] = sum(m * _window(tau, a, b) for m, a, b in moves) + rest * (1 - weight)
    return out


def tap_dance(module, fps: float = 60.0, duration: float = 20.0, seed: int = 0) -> np.ndarray:
    """Tap dancing on the spot: in each 4 s bar the left leg shuffles then crosses in front of
    the right with toe taps, then the right leg shuffles and does heel/toe taps, at ~3.5-4 Hz.
    Returns Q (T, N_STATE)."""
    t, rng = frame_times(fps, duration), np.random.default_rng(seed)
    f = 3.75 * (1.0 + 0.04 * rng.standard_normal())
    amp = 1.0 + 0.05 * rng.standard_normal()
    st = StateTable(module, len(t))
    st["a_x"] = 0.015 * np.sin(2 * np.pi * 0.5 * t)
    st["a_y"] = 0.03 * np.sin(2 * np.pi * 0.25 * t - 0.3)   # weight over the supporting leg
    moves = _tap_moves(np.mod(t, 4.0), t, f)
    for side in "lr":
        thigh_y, thigh_x, knee, foot = moves[side]
        st[f"{side}_thigh_y"] = amp * thigh_y
        st[f"{side}_thigh_x"] = amp * thigh_x * (1.0 if side == "l" else -1.0)
        st[f"{side}_shank_angle"] = amp * knee
        st[f"{side}_foot_angle"] = amp * foot
        st[f"{side}_hip_x"] = 0.03 * np.sin(2 * np.pi * 0.25 * t)
        st[f"{side}_hip_z"] = 0.06 * np.sin(2 * np.pi * 0.25 * t + 1.0)
    tau = np.mod(t, 4.0)
    left_support = _window(tau, 2.0, 4.0, rise=0.2)
    _stand_on_support(module, st, left_support, fps)
    return st.Q


def _shorten_leg(module, st: StateTable, side: str, k: int, fps: float, iterations: int = 20) -> None:
    """Where the foot of leg ``side`` (column k of floor_clearance) would go through the floor,
    bend that leg (knee += lam, hip flexion += lam / 2, the smallest lam >= 0 found by
    bisection) so the foot just brushes the floor instead, as a tap or shuffle does."""
    def clearance(lam):
        Q = st.Q.copy()
        Q[:, st.index[f"{side}_thigh_y"]] -= 0.5 * lam
        Q[:, st.index[f"{side}_shank_angle"]] += lam
        return floor_clearance(module, Q)[:, [k, k + 2]].min(axis=1)
    need = clearance(np.zeros(len(st.Q))) < 0
    lo, hi = np.zeros(len(st.Q)), np.where(need, 0.8, 0.0)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        ok = clearance(mid) >= 0
        lo, hi = np.where(ok, lo, mid), np.where(ok, mid, hi)
    from scipy.ndimage import gaussian_filter1d, maximum_filter1d
    smooth = gaussian_filter1d(maximum_filter1d(hi, int(0.15 * fps) | 1), 0.033 * fps, mode="nearest")
    lam = np.maximum(hi, smooth)
    st[f"{side}_thigh_y"] = st[f"{side}_thigh_y"] - 0.5 * lam
    st[f"{side}_shank_angle"] = st[f"{side}_shank_angle"] + lam


def _stand_on_support(module, st: StateTable, left_weight, fps: float) -> None:
    """Set a_z so the supporting foot (blend: left_weight (T,) in [0, 1]) stands on the floor,
    then lift smoothly wherever the gesturing foot would go through the floor."""
    from scipy.ndimage import gaussian_filter1d, maximum_filter1d
    c = floor_clearance(module, st.Q)                        # (T, 4): l heel, r heel, l toe, r toe
    foot = np.stack([softmin(c[:, [0, 2]]), softmin(c[:, [1, 3]])], axis=1)
    st["a_z"] = st["a_z"] - (left_weight * foot[:, 0] + (1 - left_weight) * foot[:, 1])
    for k, side in enumerate("lr"):
        _shorten_leg(module, st, side, k, fps)
    deficit = np.maximum(0.0, -floor_clearance(module, st.Q).min(axis=1))
    env = gaussian_filter1d(maximum_filter1d(deficit, size=int(0.25 * fps) | 1), 0.04 * fps,
                            mode="nearest")
    st["a_z"] = st["a_z"] + np.maximum(env, deficit)
