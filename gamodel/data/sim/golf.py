"""Golf (two_arms): address, backswing (0.7 s), downswing (0.25 s, hands and wrists at high
speed), follow-through and finish within 1.5 s, then a return to address; repeated. Shoulder
turn, wrists and the arms' twist are keyframed (shape-preserving periodic interpolation); both
hands hold one club: each arm's shoulder and elbow angles are then solved in closed form so the
wrists sit as on a grip (GRIP) around the keyed wrists' midpoint.
"""

from __future__ import annotations

import numpy as np

from gamodel.data.sim.base import StateTable, frame_times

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
    t, rng = frame_times(fps, duration), np.random.default_rng(seed)
    tempo = 1.0 + 0.03 * rng.standard_normal()
    amp = 1.0 + 0.04 * rng.standard_normal()
    st = StateTable(module, len(t))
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


def _point_hand(module, st: StateTable, side: str, direction) -> None:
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


def _reach(module, st: StateTable, side: str, target) -> None:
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


def _grip(module, st: StateTable, passes: int = 3) -> None:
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
