"""Building blocks shared by the motions (gamodel.data.sim.motions, .tap_dance, .golf).

Frame times, a name-addressed state table, smooth periodic curves and the floor contact model
of the two-legs motions: a flat foot touches the floor z = 0 at its heel (HEEL_DROP below the
ankle marker) and sole (TOE_DROP below the toe marker).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

DEG = np.pi / 180.0
HEEL_DROP, TOE_DROP = 0.10, 0.02   # floor below the ankle / toe markers of a flat foot, m


def frame_times(fps: float, duration: float) -> np.ndarray:
    """Frame times (T,) s, T = round(duration * fps); InputError for non-positive values."""
    from gamodel.errors import InputError
    if not fps > 0 or not duration > 0 or int(round(duration * fps)) < 1:
        raise InputError(f"fps and duration must give at least one frame (got fps={fps}, "
                         f"duration={duration})")
    return np.arange(int(round(duration * fps))) / float(fps)


class StateTable:
    """Q (T, N_STATE) of a generated model module with name-based column access."""

    def __init__(self, module, T: int):
        self.index = {n: i for i, n in enumerate(module.STATE_NAMES)}
        self.Q = np.zeros((T, len(module.STATE_NAMES)))

    def __setitem__(self, name, value):
        self.Q[:, self.index[name]] = value

    def __getitem__(self, name):
        return self.Q[:, self.index[name]]


def periodic_curve(keys, scale: float = 1.0):
    """Periodic C2 cubic spline through ``keys`` [(phase in [0, 1), value)], period 1.
    Returns f(phase array) -> values * scale."""
    ph = np.array([k[0] for k in keys] + [1.0 + keys[0][0]])
    val = np.array([k[1] for k in keys] + [keys[0][1]], float) * scale
    spline = CubicSpline(ph, val, bc_type="periodic")
    return lambda x: spline(np.mod(np.asarray(x, float) - ph[0], 1.0) + ph[0])


def softmin(h: np.ndarray, tau: float = 0.003) -> np.ndarray:
    """Smooth lower bound of min over the last axis (within tau * log(n))."""
    m = h.min(axis=-1, keepdims=True)
    return m[..., 0] - tau * np.log(np.exp(-(h - m) / tau).sum(axis=-1))


def floor_clearance(module, Q) -> np.ndarray:
    """Height above the floor z = 0 of each foot's contact points, (T, 2 feet * 2 points) m:
    heel ~ ankle marker - HEEL_DROP and sole ~ toe marker - TOE_DROP (columns l heel, r heel,
    l sole, r sole)."""
    X = module.markers_batch(np.atleast_2d(Q))
    names = list(module.MARKER_NAMES)
    cols = [X[:, names.index(f"{s}_ankle"), 2] - HEEL_DROP for s in "lr"]
    cols += [X[:, names.index(f"{s}_toe"), 2] - TOE_DROP for s in "lr"]
    return np.stack(cols, axis=1)


def has_feet(module) -> bool:
    """Whether a model has the markers of floor_clearance (l_ankle, r_ankle, l_toe, r_toe)."""
    return {f"{s}_{m}" for s in "lr" for m in ("ankle", "toe")} <= set(module.MARKER_NAMES)


def refloor(module, Q) -> np.ndarray:
    """Q (T, N_STATE) with the origin's height (column 2) shifted so the lowest foot contact
    point touches the floor in every frame (smoothly, as stand_on_floor)."""
    Q = np.array(Q, float)
    Q[:, 2] -= softmin(floor_clearance(module, Q))
    return Q


def stand_on_floor(module, st: StateTable) -> None:
    """Shift a_z so the lowest foot contact point touches the floor (smoothly)."""
    st["a_z"] = st["a_z"] - softmin(floor_clearance(module, st.Q))
