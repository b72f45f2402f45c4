"""Tap dance (two_legs): fast footwork on the spot, the working leg crossing the standing one.

Each 4 s bar the left leg works for 2 s while the right one stands (weight shifted over it,
knee bouncing softly in time), then the other way round. At the tap rate f (default 4.5 Hz,
the seed varies it by a few percent) a working leg does, s into its turn (MOVES):

- shuffles (0.05-0.5 s): brushes forward and back from the knee with the ankle flapping;
- back brushes (0.5-0.95 s): two fast swings from the hip, forward and back past the standing
  ankle, the feet a few centimetres apart as they pass;
- crossed shuffles (0.95-1.7 s): the thigh flexed and adducted so the working foot is in front
  of the standing one, shuffling there at f with a slow sideways sway: in the front camera the
  working toe and ankle keep passing over the standing foot's markers (hiding them), from behind
  the standing leg hides the crossed one;
- flaps (1.7-1.95 s): toe and heel taps from the ankle at ~6 Hz beside the standing foot.

Toe speeds reach 4-5 m/s in most strokes (peaks ~9 m/s in the brushes), ankle accelerations a
few hundred rad/s^2. Moves blend with quintic (C2) windows, so the motion is smooth (finite
jerk) but fast. Floor contact: the origin height puts the standing foot on the floor; wherever
the working foot would go through the floor its leg bends (knee and hip) just enough for the
foot to brush the floor instead, as a tap does. The choreography and these corrections are
computed on a fixed 240 Hz grid and sampled at the frame times, so takes at different fps
agree at shared instants.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.ndimage import gaussian_filter1d, maximum_filter1d

from gamodel.data.sim.base import StateTable, floor_clearance, frame_times, softmin

BAR = 4.0          # s: left leg works [0, 2), right leg [2, 4)
MOVES = {"shuffle": (0.05, 0.5), "brush": (0.5, 0.95), "cross": (0.95, 1.7), "flap": (1.7, 1.95)}
GRID_HZ = 240.0    # internal sampling rate of the choreography and floor corrections


def _ramp(x):
    """Quintic smoothstep 0 -> 1 on [0, 1] (C2)."""
    x = np.clip(x, 0.0, 1.0)
    return x ** 3 * (10 - 15 * x + 6 * x * x)


def _window(tau, start: float, stop: float, rise: float = 0.2):
    """Periodic (BAR) C2 box: 1 inside [start, stop], 0 outside, ramps of ``rise`` s centred on
    the edges. tau (T,) s -> (T,)."""
    return sum(_ramp((tau + k - start) / rise + 0.5) * _ramp((stop - tau - k) / rise + 0.5)
               for k in (-BAR, 0.0, BAR))


def _moves(t, f: float, amp: float):
    """The working-leg moves at times t (T,), tap rate f Hz, amplitude scale amp: each
    (thigh_y, thigh_x (towards the other leg), knee, foot) (4, T) rad with its window (MOVES,
    s into the leg's 2 s turn): [(move, start, stop)]."""
    w, z = 2 * np.pi * f * t, 0.0 * t
    shuffle = np.array([-0.45 - 0.06 * amp * np.sin(w), z, 0.75 + 0.15 * amp * np.sin(w + 0.9),
                        0.2 + 0.3 * amp * np.sin(w + 0.4)])
    a, b = MOVES["brush"]                                    # two brushes back past the
    swing = np.cos(4 * np.pi * (np.mod(t, BAR / 2) - a) / (b - a))   # ankle, forward at the ends
    brush = np.array([-0.15 - 0.18 * amp * swing, 0.07 + z, 0.55 + 0.1 * np.sin(w),
                      0.25 + 0.25 * amp * np.sin(w + 0.5)])
    sway = np.sin(0.5 * w + 1.0)                              # crossed shuffle in front
    cross = np.array([-0.75 - 0.1 * amp * np.sin(w), 0.24 + 0.04 * sway,
                      0.75 - 0.2 * amp * np.sin(w), 0.25 + 0.25 * amp * np.sin(w + 0.5)])
    flap = np.array([-0.4 + z, -0.04 + z, 0.6 + 0.05 * np.sin(1.33 * w),
                     0.1 + 0.15 * amp * np.sin(1.33 * w)])
    moves = dict(shuffle=shuffle, brush=brush, cross=cross, flap=flap)
    return [(moves[name], a, b) for name, (a, b) in MOVES.items()]


REST = np.array([-0.12, 0.0, 0.25, -0.13])   # soft standing leg: thigh_y, thigh_x, knee, foot


def _leg_angles(t, f: float, amp: float):
    """{side: (4, T)} thigh_y, thigh_x (towards the other leg), knee, foot of both legs."""
    tau = np.mod(t, BAR)
    bounce = np.array([-0.03, 0.0, 0.06, -0.03])[:, None] * np.sin(2 * np.pi * f * t)
    out = {}
    for side, t0 in (("l", 0.0), ("r", BAR / 2)):
        moves = _moves(t, f, amp)
        weight = sum(_window(tau, t0 + a, t0 + b) for _, a, b in moves)
        working = sum(m * _window(tau, t0 + a, t0 + b) for m, a, b in moves)
        standing = _window(tau, t0 + BAR / 2, t0 + BAR, rise=0.3)
        out[side] = working + (REST[:, None] + bounce * standing) * (1 - weight)
    return out


def _choreography(module, t, f: float, amp: float) -> StateTable:
    """Joint angles and horizontal origin at times t (T,), before the floor corrections."""
    st = StateTable(module, len(t))
    legs = _leg_angles(t, f, amp)
    st["a_x"] = 0.015 * np.sin(2 * np.pi * t / BAR)
    st["a_y"] = -0.04 * np.sin(2 * np.pi * t / BAR - 0.3)   # over the standing leg
    for side, sign in (("l", -1.0), ("r", 1.0)):
        thigh_y, thigh_x, knee, foot = legs[side]
        st[f"{side}_thigh_y"] = thigh_y
        st[f"{side}_thigh_x"] = sign * thigh_x
        st[f"{side}_shank_angle"] = knee
        st[f"{side}_foot_angle"] = foot
        st[f"{side}_hip_x"] = 0.03 * np.sin(2 * np.pi * t / BAR)
        st[f"{side}_hip_z"] = 0.06 * np.sin(2 * np.pi * t / BAR + 1.0)
    return st


def _cover(x, rate: float, sigma_s: float = 0.025):
    """A smooth envelope >= x (T,) >= 0 sampled at ``rate`` Hz: the Gaussian (sigma_s) mean of
    the running maximum over the kernel's own support (+-4 sigma), so it never dips below x."""
    sigma = sigma_s * rate
    return gaussian_filter1d(maximum_filter1d(x, size=2 * int(np.ceil(4 * sigma)) + 1), sigma,
                             truncate=4.0, mode="nearest")


def _bend_to_floor(module, st: StateTable, side: str, k: int, iterations: int = 24) -> None:
    """Where the foot of leg ``side`` (column k of floor_clearance) would go through the floor,
    bend that leg (knee += lam, hip flexion += lam / 2; lam >= 0 the smallest found by bisection,
    then smoothly enveloped) so the foot brushes the floor instead, as a tap or shuffle does."""
    iy, ik = st.index[f"{side}_thigh_y"], st.index[f"{side}_shank_angle"]

    def clearance(lam):
        Q = st.Q.copy()
        Q[:, iy] -= 0.5 * lam
        Q[:, ik] += lam
        return floor_clearance(module, Q)[:, [k, k + 2]].min(axis=1)
    lo, hi = np.zeros(len(st.Q)), np.where(clearance(np.zeros(len(st.Q))) < 0, 0.9, 0.0)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        ok = clearance(mid) >= 0
        lo, hi = np.where(ok, lo, mid), np.where(ok, mid, hi)
    lam = _cover(hi, GRID_HZ)
    st[f"{side}_thigh_y"] = st[f"{side}_thigh_y"] - 0.5 * lam
    st[f"{side}_shank_angle"] = st[f"{side}_shank_angle"] + lam


def _stand(module, st: StateTable, t) -> None:
    """Origin height: the standing foot (left in the right leg's turn, blended) on the floor,
    the working leg bent where it would go through it, then a smooth lift for what is left."""
    c = floor_clearance(module, st.Q)                        # l heel, r heel, l sole, r sole
    feet = np.stack([softmin(c[:, [0, 2]]), softmin(c[:, [1, 3]])], axis=1)
    left = _window(np.mod(t, BAR), BAR / 2, BAR, rise=0.3)
    st["a_z"] = -(left * feet[:, 0] + (1 - left) * feet[:, 1])
    for k, side in enumerate("lr"):
        _bend_to_floor(module, st, side, k)
    deficit = np.maximum(0.0, -floor_clearance(module, st.Q).min(axis=1))
    st["a_z"] = st["a_z"] + _cover(deficit, GRID_HZ, 0.04)


def tap_dance(module, fps: float = 60.0, duration: float = 20.0, seed: int = 0,
              rate: float = 4.5) -> np.ndarray:
    """Tap dancing on the spot (see the module docstring) at a tap rate of ``rate`` Hz (the
    seed varies it by a few percent). Returns Q (T, N_STATE)."""
    t, rng = frame_times(fps, duration), np.random.default_rng(seed)
    f = rate * (1.0 + 0.04 * rng.standard_normal())
    amp = 1.0 + 0.05 * rng.standard_normal()
    grid = np.arange(int(np.ceil(duration * GRID_HZ)) + 3) / GRID_HZ
    st = _choreography(module, grid, f, amp)
    _stand(module, st, grid)
    Q = CubicSpline(grid, st.Q, axis=0)(t)
    lim = np.asarray(module.LIMITS)
    return np.clip(Q, lim[:, 0], lim[:, 1])
