"""The paper's three motions as joint-angle trajectories in a model's own state.

Every motion is a function ``(module, fps=60, duration=..., seed=0) -> Q (T, N_STATE)`` (angles in
radians, origin in metres, T = round(duration * fps) frames, t = k / fps) taking a generated model
module (``gamodel.model.load("two_legs")``), so the trajectories are exactly representable and
trackable. States are looked up by name in ``module.STATE_NAMES``; any state a motion does not
drive stays 0. The seed varies subject-level amplitudes and timing by a few percent.

- ``walking`` (two_legs): sagittal hip/knee/ankle curves shaped like the normal-gait averages of
  Winter (*Biomechanics and Motor Control of Human Movement*), pelvic list (compensated at the
  hip) and rotation, ~1.3 m/s with a ~1.1 s cycle. The horizontal origin motion over a cycle is
  the one that keeps the weighted floor-contact point still (``stride_profile``, smoothed to two
  harmonics), so the stance foot barely slips and the stride length follows from the joint
  curves; the cycle time is stride / speed. The subject walks back and forth along X over a
  3-stride walkway (the models have no whole-body heading, so it cannot turn round): the gait
  phase is tied to the distance walked, so the return pass is the time-reversed gait (which
  backward walking closely resembles, Thorstensson 1986), and the reversals happen at rest in
  double support. The height of the origin puts the lowest foot point (heel ~ ankle - 0.10 m,
  sole ~ toe - 0.02 m) on the floor z = 0, smoothed over the cycle (``height_profile``) so
  the feet are never below the floor and at most ~15 mm above it; that is the vertical bob.
- ``tap_dance`` (two_legs): 3-4 Hz shuffles, toe and heel taps, alternating legs, the left leg
  crossing in front of the right, origin nearly still.
- ``golf`` (two_arms): address, backswing (0.7 s), downswing (0.25 s, hands and wrists at high
  speed), follow-through and finish within 1.5 s, then a return to address; repeated. Shoulder
  turn, wrists and the arms' twist are keyframed (shape-preserving periodic interpolation);
  both hands hold one club: each arm's shoulder and elbow angles are then solved in closed
  form so the wrists sit as on a grip (GRIP) around the keyed wrists' midpoint.
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

DEG = np.pi / 180.0
HEEL_DROP, TOE_DROP = 0.10, 0.02   # floor below the ankle / toe markers of a flat foot, m

# Normal gait (deg) vs fraction of the cycle from heel strike, after Winter's averages.
GAIT_HIP_FLEXION = [(0.0, 25), (0.12, 21), (0.3, 4), (0.5, -13), (0.62, -3), (0.75, 17),
                    (0.87, 27)]
GAIT_KNEE_FLEXION = [(0.0, 4), (0.15, 17), (0.4, 4), (0.55, 20), (0.62, 40), (0.73, 63),
                     (0.87, 30), (0.97, 3)]
GAIT_ANKLE_DORSI = [(0.0, -2), (0.07, -7), (0.3, 6), (0.48, 11), (0.62, -17), (0.7, -8),
                    (0.8, 2), (0.92, 1)]


def periodic_curve(keys, scale: float = 1.0):
    """Periodic C2 cubic spline through ``keys`` [(phase in [0, 1), value)], period 1.
    Returns f(phase array) -> values * scale."""
    ph = np.array([k[0] for k in keys] + [1.0 + keys[0][0]])
    val = np.array([k[1] for k in keys] + [keys[0][1]], float) * scale
    spline = CubicSpline(ph, val, bc_type="periodic")
    return lambda x: spline(np.mod(np.asarray(x, float) - ph[0], 1.0) + ph[0])


def _frames(fps: float, duration: float) -> np.ndarray:
    """Frame times (T,) s, T = round(duration * fps); InputError for non-positive values."""
    from gamodel.errors import InputError
    if not fps > 0 or not duration > 0 or int(round(duration * fps)) < 1:
        raise InputError(f"fps and duration must give at least one frame (got fps={fps}, "
                         f"duration={duration})")
    return np.arange(int(round(duration * fps))) / float(fps)


class _State:
    """Q (T, N_STATE) with name-based assignment."""

    def __init__(self, module, T: int):
        self.index = {n: i for i, n in enumerate(module.STATE_NAMES)}
        self.Q = np.zeros((T, len(module.STATE_NAMES)))

    def __setitem__(self, name, value):
        self.Q[:, self.index[name]] = value

    def __getitem__(self, name):
        return self.Q[:, self.index[name]]


def _softmin(h: np.ndarray, tau: float = 0.003) -> np.ndarray:
    """Smooth lower bound of min over the last axis (within tau * log(n))."""
    m = h.min(axis=-1, keepdims=True)
    return m[..., 0] - tau * np.log(np.exp(-(h - m) / tau).sum(axis=-1))


def floor_clearance(module, Q) -> np.ndarray:
    """Height above the floor z = 0 of each foot's contact points, (T, 2 feet * 2 points) m:
    heel ~ ankle marker - HEEL_DROP and sole ~ toe marker - TOE_DROP."""
    X = module.markers_batch(np.atleast_2d(Q))
    names = list(module.MARKER_NAMES)
    cols = [X[:, names.index(f"{s}_ankle"), 2] - HEEL_DROP for s in "lr"]
    cols += [X[:, names.index(f"{s}_toe"), 2] - TOE_DROP for s in "lr"]
    return np.stack(cols, axis=1)


def _stand_on_floor(module, st: _State) -> None:
    """Shift a_z so the lowest foot contact point touches the floor (smoothly)."""
    st["a_z"] = st["a_z"] - _softmin(floor_clearance(module, st.Q))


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


def _gait_pose(module, phase_l, amp, twist) -> _State:
    """Pelvis and leg angles at left-leg gait phases (T,) (0 = left heel strike), origin at 0.
    amp (3,): hip, knee, ankle amplitude scales; twist (2,) rad: thigh rotation offsets."""
    st = _State(module, len(phase_l))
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
    _stand_on_floor(module, st)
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


def walking(module, fps: float = 60.0, duration: float = 20.0, seed: int = 0) -> np.ndarray:
    """Walking back and forth along X (see the module docstring). Returns Q (T, N_STATE)."""
    t, rng = _frames(fps, duration), np.random.default_rng(seed)
    amp = np.array([1.05, 1.04, 1.0]) * (1.0 + 0.04 * rng.standard_normal(3))
    twist = DEG * rng.standard_normal(2)
    speed = 1.3 * (1.0 + 0.03 * rng.standard_normal())
    stride, progress = stride_profile(module, amp, twist)
    s = _back_and_forth(t, 3.0 * stride, speed)
    phase_l = 0.05 + s / stride                      # reversals at left loading response
    st = _gait_pose(module, phase_l, amp, twist)
    xy = progress(phase_l) - progress(0.05)
    st["a_x"] = xy[:, 0] - 1.5 * stride
    st["a_y"] = xy[:, 1] - (progress(np.linspace(0, 1, 100))[:, 1]).mean()
    st["a_z"] = height_profile(module, amp, twist)(phase_l)
    return st.Q


# ----------------------------------------------------------------------------- tap dance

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
    t, rng = _frames(fps, duration), np.random.default_rng(seed)
    f = 3.75 * (1.0 + 0.04 * rng.standard_normal())
    amp = 1.0 + 0.05 * rng.standard_normal()
    st = _State(module, len(t))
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


def _shorten_leg(module, st: _State, side: str, k: int, fps: float, iterations: int = 20) -> None:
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


def _stand_on_support(module, st: _State, left_weight, fps: float) -> None:
    """Set a_z so the supporting foot (blend: left_weight (T,) in [0, 1]) stands on the floor,
    then lift smoothly wherever the gesturing foot would go through the floor."""
    from scipy.ndimage import gaussian_filter1d, maximum_filter1d
    c = floor_clearance(module, st.Q)                        # (T, 4): l heel, r heel, l toe, r toe
    foot = np.stack([_softmin(c[:, [0, 2]]), _softmin(c[:, [1, 3]])], axis=1)
    st["a_z"] = st["a_z"] - (left_weight * foot[:, 0] + (1 - left_weight) * foot[:, 1])
    for k, side in enumerate("lr"):
        _shorten_leg(module, st, side, k, fps)
    deficit = np.maximum(0.0, -floor_clearance(module, st.Q).min(axis=1))
    env = gaussian_filter1d(maximum_filter1d(deficit, size=int(0.25 * fps) | 1), 0.04 * fps,
                            mode="nearest")
    st["a_z"] = st["a_z"] + np.maximum(env, deficit)


# ----------------------------------------------------------------------------- golf

GOLF_CYCLE = 2.8      # s: a 1.5 s swing (0.3 takeaway -> 1.8 finish), return to address
GOLF_TIMES = [0.0, 0.3, 1.0, 1.12, 1.25, 1.45, 1.8, 2.3]
#       address  takeaway  top   mid-down impact follow finish relax
GOLF_KEYS = {
    "a_y":             [0.0, 0.0, -0.03, -0.01, 0.02, 0.04, 0.05, 0.02],
    "a_z":             [1.4, 1.4, 1.41, 1.39, 1.38, 1.39, 1.42, 1.41],
    "shoulder_z":      [0.0, 0.0, -1.3, -0.7, 0.15, 0.9, 1.3, 0.5],
    "shoulder_x":      [0.0, 0.0, -0.3, -0.2, 0.05, 0.2, 0.3, 0.1],
    "l_upper_arm_y":   [-0.5, -0.5, -1.6, -1.0, -0.55, -1.3, -2.0, -1.0],
    "l_upper_arm_x":   [-0.3, -0.3, -0.9, -0.6, -0.25, 0.4, 0.5, 0.0],
    "l_forearm_angle": [0.0, 0.0, 0.1, 0.1, 0.0, 0.9, 1.8, 0.6],
    "l_hand_y":        [-0.3, -0.3, -1.2, -1.1, 0.0, 1.0, 1.0, 0.2],
    "l_hand_z":        [0.0, 0.0, 0.6, 0.5, 0.0, -0.8, -0.6, -0.2],
    "r_upper_arm_y":   [-0.5, -0.5, -1.4, -0.9, -0.5, -1.4, -2.2, -1.0],
    "r_upper_arm_x":   [0.3, 0.3, -0.5, -0.2, 0.3, 0.9, 0.7, 0.3],
    "r_forearm_angle": [0.1, 0.1, 1.6, 1.0, 0.1, 0.1, 0.8, 0.5],
    "r_hand_y":        [-0.3, -0.3, -1.2, -1.1, 0.0, 1.0, 1.0, 0.2],
    "r_hand_z":        [0.0, 0.0, 0.6, 0.5, 0.0, -0.8, -0.6, -0.2],
}


def periodic_pchip(times, values, period: float):
    """Shape-preserving (no overshoot), C1, periodic interpolant. Returns f(t) -> values."""
    from scipy.interpolate import PchipInterpolator
    tt = np.concatenate([np.asarray(times) + k * period for k in (-1, 0, 1)])
    spline = PchipInterpolator(tt, np.tile(np.asarray(values, float), 3))
    return lambda t: spline(np.mod(t, period))


def golf(module, fps: float = 60.0, duration: float = 20.0, seed: int = 0) -> np.ndarray:
    """Golf swings (right-handed, target towards +Y), one every GOLF_CYCLE s: address,
    backswing with an 75 deg shoulder turn, fast downswing, follow-through, finish, return.
    Returns Q (T, N_STATE)."""
    t, rng = _frames(fps, duration), np.random.default_rng(seed)
    tempo = 1.0 + 0.03 * rng.standard_normal()
    amp = 1.0 + 0.04 * rng.standard_normal()
    st = _State(module, len(t))
    times = np.asarray(GOLF_TIMES) * tempo
    for key, values in GOLF_KEYS.items():
        curve = periodic_pchip(times, values, GOLF_CYCLE * tempo)(t)
        scale = 1.0 if key.startswith("a_") else amp
        names = [f"{s}_{key}" for s in "lr"] if key.startswith("shoulder") else [key]
        for name in names:
            st[name] = scale * curve
    _grip(module, st)
    return st.Q


GRIP = (0.08, 0.06)   # m: right wrist centre from the left one, along the grip and sideways


def _soft_reach(v, reach: float):
    """Shorten vectors v (T, 3) smoothly (C1) so none is longer than ``reach``; unchanged
    below 0.85 reach."""
    d = np.linalg.norm(v, axis=1, keepdims=True)
    k = 0.95 * reach
    soft = reach - (reach - k) * np.exp(-(d - k) / (reach - k))
    return v * np.where(d > k, soft / np.maximum(d, 1e-12), 1.0)


def _grip_targets(module, Q, centre=None):
    """Wrist targets {side: (T, 3)} holding one club: centred on ``centre`` (T, 3) (default:
    the wrists' midpoint in Q), the right wrist GRIP[0] further along the grip (the left-hand
    direction) and GRIP[1] towards the right shoulder, pulled within each arm's reach."""
    X = module.markers_batch(Q)
    m = {n: X[:, i] for i, n in enumerate(module.MARKER_NAMES)}
    unit = lambda v: v / np.linalg.norm(v, axis=1, keepdims=True)
    u = unit(m["l_hand"] - m["l_wrist"])
    side_dir = m["r_shoulder"] - m["l_shoulder"]
    n = unit(side_dir - np.einsum("ti,ti->t", side_dir, u)[:, None] * u)
    offset = GRIP[0] * u + GRIP[1] * n                         # left wrist -> right wrist
    centre = 0.5 * (m["l_wrist"] + m["r_wrist"]) if centre is None else centre
    out = {}
    for side, sign in (("l", -0.5), ("r", 0.5)):
        sh = m[f"{side}_shoulder"]
        reach = 0.995 * (np.linalg.norm(m[f"{side}_elbow"] - sh, axis=1)
                         + np.linalg.norm(m[f"{side}_wrist"] - m[f"{side}_elbow"], axis=1)).min()
        out[side] = sh + _soft_reach(centre + sign * offset - sh, reach)
    return out


def _wrap_near(x, ref):
    """x shifted by multiples of 2 pi to lie within pi of ref."""
    return ref + np.mod(x - ref + np.pi, 2 * np.pi) - np.pi


def _probe_frame(module, Q, base: str, tip: str, ay: str, ax: str):
    """Frame (T, 3, 3) (columns x, y, z) in which a ball joint's y and x angles act, probed
    through the model: with angles ``ay`` = ``ax`` = 0 the marker ``tip`` lies along -z from
    marker ``base``, with ``ay`` = pi / 2 along -x (rest direction -z). Also returns the base
    marker positions (T, 3) (the joint centre)."""
    names = list(module.MARKER_NAMES)
    b, e = names.index(base), names.index(tip)
    iy, ix = module.STATE_NAMES.index(ay), module.STATE_NAMES.index(ax)
    probe = np.array(Q, float)
    probe[:, [iy, ix]] = 0.0
    X0 = module.markers_batch(probe)
    probe[:, iy] = np.pi / 2
    X1 = module.markers_batch(probe)
    z, x = X0[:, b] - X0[:, e], X1[:, b] - X1[:, e]
    z /= np.linalg.norm(z, axis=1, keepdims=True)
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    return np.stack([x, np.cross(z, x), z], axis=2), X0[:, b]


def _shoulder_frame(module, Q, side: str):
    """Shoulder-rod frame of arm ``side`` (T, 3, 3) and the shoulder (T, 3) (ball order yxz)."""
    return _probe_frame(module, Q, f"{side}_shoulder", f"{side}_elbow", f"{side}_upper_arm_y",
                        f"{side}_upper_arm_x")


def _point_hand(module, st: _State, side: str, direction) -> None:
    """Wrist flexion (y) and deviation (x) of hand ``side`` (ball zyx, twist as keyed) so the
    hand points along ``direction`` (T, 3), within LIMITS: with F the forearm frame after the
    twist, F^T d = (-sin y cos x, sin x, -cos y cos x)."""
    F, _ = _probe_frame(module, st.Q, f"{side}_wrist", f"{side}_hand", f"{side}_hand_y",
                        f"{side}_hand_x")
    w = np.einsum("tji,tj->ti", F, direction / np.linalg.norm(direction, axis=1, keepdims=True))
    lim = np.asarray(module.LIMITS)
    for name, value in ((f"{side}_hand_x", np.arcsin(np.clip(w[:, 1], -1, 1))),
                        (f"{side}_hand_y", np.arctan2(-w[:, 0], -w[:, 2]))):
        lo, hi = lim[st.index[name]]
        st[name] = np.clip(value, lo, hi)


def _reach(module, st: _State, side: str, target) -> None:
    """Closed-form arm IK: shoulder flexion (y), abduction (x) and elbow of arm ``side`` so its
    wrist is on target (T, 3) m; twist (upper-arm z) as keyed; of the two shoulder solutions
    the one nearer the keyed angles; elbow clipped to its limits when out of reach."""
    names = list(module.MARKER_NAMES)
    X = module.markers_batch(st.Q)
    sh, el, wr = (X[:, names.index(f"{side}_{n}")] for n in ("shoulder", "elbow", "wrist"))
    L1, L2 = np.linalg.norm(el - sh, axis=1), np.linalg.norm(wr - el, axis=1)
    R, origin = _shoulder_frame(module, st.Q, side)
    t = np.einsum("tji,tj->ti", R, target - origin)                  # target in the rod frame
    cos_el = (np.einsum("ti,ti->t", t, t) - L1 ** 2 - L2 ** 2) / (2 * L1 * L2)
    lim = np.asarray(module.LIMITS)[st.index[f"{side}_forearm_angle"]]
    theta = np.clip(np.arccos(np.clip(cos_el, -1, 1)), lim[0], lim[1])
    c = st[f"{side}_upper_arm_z"]
    v = np.stack([L2 * np.sin(theta) * np.cos(c), L2 * np.sin(theta) * np.sin(c),
                  -L1 - L2 * np.cos(theta)], axis=1)
    rho, phi = np.hypot(t[:, 0], t[:, 2]), np.arctan2(t[:, 2], t[:, 0])
    alpha = np.arccos(np.clip(v[:, 0] / np.maximum(rho, 1e-12), -1, 1))
    a_key = st[f"{side}_upper_arm_y"]
    cands = np.stack([_wrap_near(-phi + alpha, a_key), _wrap_near(-phi - alpha, a_key)])
    a = np.take_along_axis(cands, np.abs(cands - a_key).argmin(axis=0)[None], 0)[0]
    py, pz = t[:, 1], np.sin(a) * t[:, 0] + np.cos(a) * t[:, 2]      # R_y(-a) t, y and z
    b = np.arctan2(pz, py) - np.arctan2(v[:, 2], v[:, 1])
    st[f"{side}_upper_arm_y"] = a
    st[f"{side}_upper_arm_x"] = _wrap_near(b, st[f"{side}_upper_arm_x"])
    st[f"{side}_forearm_angle"] = theta


def _grip(module, st: _State, passes: int = 3) -> None:
    """Both hands on the club: move each wrist to its grip target (see _grip_targets) and
    point the right hand along the grip (the left hand's direction), re-aiming a few times as
    the grip direction follows the solved left forearm."""
    X = module.markers_batch(st.Q)
    names = list(module.MARKER_NAMES)
    centre = 0.5 * (X[:, names.index("l_wrist")] + X[:, names.index("r_wrist")])
    for _ in range(passes):
        targets = _grip_targets(module, st.Q, centre)
        for side in "lr":
            _reach(module, st, side, targets[side])
        X = module.markers_batch(st.Q)
        _point_hand(module, st, "r", X[:, names.index("l_hand")] - X[:, names.index("l_wrist")])


MOTIONS = {
    "walking": ("two_legs", walking),
    "tap_dance": ("two_legs", tap_dance),
    "golf": ("two_arms", golf),
}
