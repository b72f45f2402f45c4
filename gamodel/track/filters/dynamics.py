"""Process model: constant angular velocity with white acceleration noise (Ringer & Lasenby, eqs 1-3).

The filter state is ``x = (q, q_dot)`` with ``q = (a, theta)`` the generated module's state
(``STATE_NAMES``): the origin ``a`` (metres) and the joint angles ``theta`` (radians). Over one
frame ``dt = 1 / fps`` each angle follows

    theta_{k+1}     = theta_k + dt theta_dot_k + dt^2 / 2 w_k
    theta_dot_{k+1} = theta_dot_k + dt w_k,            w_k ~ N(0, sigma^2)   [rad/s^2]

i.e. ``x_{k+1} = F x_k + G w_k`` and ``Q = G diag(sigma^2) G^T``. The origin is either a random
walk (``a_{k+1} = a_k + v_k``, ``v_k ~ N(0, sigma_a^2 dt)``, sigma_a in m/sqrt(s); no velocity
states, so ``len(x) = 2 N_STATE - 3``) or, optionally, constant velocity with white acceleration
noise like the angles. The positions ``q`` always come first in ``x``, so a measurement Jacobian
wrt ``q`` is the first ``N_STATE`` columns of the one wrt ``x``.

The defaults and their reasons: gamodel.track.filters.config.MotionConfig.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import block_diag

from gamodel.track.filters.config import MotionConfig

ORIGIN_MODES = ("random_walk", "constant_velocity")
DEFAULT_ORIGIN = MotionConfig.origin
DEFAULT_ORIGIN_ACCEL = MotionConfig.origin_accel  # m/s^2


@dataclass(frozen=True)
class ProcessModel:
    """Linear process ``x_{k+1} = F x_k + G w_k``, ``w_k ~ N(0, diag(sigma_w^2))``.

    Attributes: F (n_x, n_x), G (n_x, n_w), sigma_w (n_w,), n_q (positions, first in x),
    vel_index (n_q,) int: index in x of each position's velocity, or -1 if it has none;
    n_disp: trailing marker-displacement states (3 per marker, :func:`with_displacements`), 0
    without them.
    """

    F: np.ndarray
    G: np.ndarray
    sigma_w: np.ndarray
    n_q: int
    vel_index: np.ndarray
    dt: float
    n_disp: int = 0

    @property
    def n_x(self) -> int:
        return self.F.shape[0]

    @property
    def Q(self) -> np.ndarray:
        """Process noise covariance ``G diag(sigma_w^2) G^T``, (n_x, n_x)."""
        return (self.G * self.sigma_w**2) @ self.G.T

    @property
    def disp_slice(self) -> slice:
        """The marker-displacement block of x (empty without one)."""
        return slice(self.n_x - self.n_disp, self.n_x)

    def state(self, q: np.ndarray, q_dot: np.ndarray | None = None) -> np.ndarray:
        """Filter state (n_x,) from positions q (n_q,) and velocities q_dot (n_q,) (0 if None);
        marker displacements start at 0."""
        x = np.zeros(self.n_x)
        x[: self.n_q] = q
        if q_dot is not None:
            has = self.vel_index >= 0
            x[self.vel_index[has]] = np.asarray(q_dot)[has]
        return x

    def velocity(self, x: np.ndarray) -> np.ndarray:
        """Velocities (..., n_q) of state(s) x (..., n_x); 0 where the model has none."""
        x = np.asarray(x)
        out = np.zeros(x.shape[:-1] + (self.n_q,))
        has = self.vel_index >= 0
        out[..., has] = x[..., self.vel_index[has]]
        return out


def _cv_block(dt: float) -> tuple[np.ndarray, np.ndarray]:
    """F (2, 2) and G (2, 1) of one constant-velocity coordinate."""
    return np.array([[1.0, dt], [0.0, 1.0]]), np.array([[0.5 * dt * dt], [dt]])


def constant_velocity(noise: np.ndarray, fps: float, n_origin: int = 3,
                      origin: str = DEFAULT_ORIGIN,
                      origin_accel: float = DEFAULT_ORIGIN_ACCEL) -> ProcessModel:
    """Process model for one generated module.

    noise: (N_STATE,) the module's PROCESS_NOISE (origin: random-walk std m/sqrt(s); angles:
    acceleration std rad/s^2). fps: frames per second (dt = 1/fps). n_origin: leading origin
    coordinates. origin: "random_walk" or "constant_velocity" (then ``origin_accel`` m/s^2).
    """
    if origin not in ORIGIN_MODES:
        raise ValueError(f"origin must be one of {', '.join(ORIGIN_MODES)} (got {origin!r})")
    noise = np.asarray(noise, dtype=float)
    n, dt = noise.size, 1.0 / float(fps)
    moving = np.arange(n) >= (n_origin if origin == "random_walk" else 0)
    vel_index = np.full(n, -1)
    vel_index[moving] = n + np.arange(int(moving.sum()))
    n_x = n + int(moving.sum())
    F, G = np.eye(n_x), np.zeros((n_x, n))
    sigma = noise.copy()
    for j in range(n):
        _fill_coordinate(F, G, j, vel_index[j], dt)
        if j < n_origin:
            sigma[j] = origin_accel if moving[j] else noise[j] * np.sqrt(dt)
    return ProcessModel(F, G, sigma, n, vel_index, dt)


def _fill_coordinate(F: np.ndarray, G: np.ndarray, j: int, v: int, dt: float) -> None:
    """Write coordinate j's rows of F and column j of G (v = its velocity index or -1)."""
    if v < 0:
        G[j, j] = 1.0  # random walk: the noise is the displacement itself
        return
    Fb, Gb = _cv_block(dt)
    F[j, v] = Fb[0, 1]
    G[j, j], G[v, j] = Gb[0, 0], Gb[1, 0]


def for_module(module, fps: float, origin: str = DEFAULT_ORIGIN,
               origin_accel: float = DEFAULT_ORIGIN_ACCEL) -> ProcessModel:
    """Process model of a generated module (uses PROCESS_NOISE; origin = first 3 states)."""
    return constant_velocity(module.PROCESS_NOISE, fps, 3, origin, origin_accel)


def with_displacements(pm: ProcessModel, n_markers: int, sd: float, tau: float) -> ProcessModel:
    """``pm`` with a world-frame displacement d_n (3,) per marker appended to x (soft tissue:
    skin markers move against the bone, and a subject fitted on another take has offsets a few
    cm off in parts of this one). Each coordinate is a first-order Gauss-Markov process

        d_{k+1} = a d_k + w_k,   a = exp(-dt / tau),   w_k ~ N(0, sd^2 (1 - a^2))

    stationary with std ``sd`` (metres) and correlation time ``tau`` (seconds): d follows a
    displacement that persists for about tau and decays to 0 where nothing is seen, so the
    skeleton, not the displacements, carries what all markers agree on. The model marker n is
    then ``X_n(q) + d_n``. The process is time-reversible (same a and noise backwards), which
    backfilling relies on (gamodel.track.startup.backfill)."""
    if sd <= 0 or tau <= 0:
        raise ValueError(f"displacement sd and tau must be > 0 (got {sd}, {tau})")
    if pm.n_disp:
        raise ValueError("the process model already has displacement states")
    n = 3 * int(n_markers)
    a = float(np.exp(-pm.dt / tau))
    F = block_diag(pm.F, a * np.eye(n))
    G = block_diag(pm.G, np.eye(n))
    sigma = np.concatenate([pm.sigma_w, np.full(n, sd * np.sqrt(1.0 - a * a))])
    return ProcessModel(F, G, sigma, pm.n_q, pm.vel_index, pm.dt, n)


def stack(models: list[ProcessModel]) -> ProcessModel:
    """Block-diagonal stack of several limbs' process models, keeping positions first.

    The stacked x is (q_1, ..., q_L, velocities of 1, ..., velocities of L).
    """
    if any(m.n_disp for m in models):
        raise ValueError("stack the limbs first, then add displacement states")
    perm, vel_index, n_q = [], [], sum(m.n_q for m in models)
    off_v, off_x = n_q, 0
    for m in models:
        perm += [off_x + i for i in range(m.n_q)]
        off_x += m.n_x
    off_x = 0
    for m in models:
        nv = m.n_x - m.n_q
        perm += [off_x + m.n_q + i for i in range(nv)]
        vel_index += [(-1 if v < 0 else off_v + v - m.n_q) for v in m.vel_index]
        off_v, off_x = off_v + nv, off_x + m.n_x
    perm = np.array(perm)
    F = block_diag(*[m.F for m in models])[np.ix_(perm, perm)]
    G = block_diag(*[m.G for m in models])[perm]
    sigma = np.concatenate([m.sigma_w for m in models])
    return ProcessModel(F, G, sigma, n_q, np.array(vel_index), models[0].dt)
