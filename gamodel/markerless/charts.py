"""Equivalent Euler coordinates of a ball joint, so the filter is not stopped by its own chart.

A three-axis (Tait-Bryan) ball joint ``R = R_a(t0) R_b(t1) R_c(t2)`` (a, b, c distinct axes)
gives the same rotation at ``(t0 + pi, pi - t1, t2 + pi)`` (its twin) and at any angle shifted
by 2 pi. An arm moving overhead leaves the box of its joint limits in one of these coordinates
while the posture itself is inside the box in another: the flexion -180 of the shoulder meets
the abduction 180 on the frontal plane above the head, and the twist about the rod is a
circle, not an interval. Clipping there holds the arm against a bound it has not reached
(measured on the C3D-based hdm05_arms truth take: the shoulder ball clipped at its limits for
tens of frames while the arms went overhead). :func:`rechart` moves an estimate that left the
box to the equivalent coordinates inside it, with its velocity and covariance (the twin's
middle angle runs backwards: its rows and columns change sign), before any clipping.

A hinge at the end of a chain (the elbow) below such a ball is the same kind of chart: the
joint positions at (twist, angle) and (twist + pi, -angle) are equal, and at a straight elbow
the twist has no effect on them, so an estimate that drifted in twist while the arm was
straight bends the wrong way when the arm bends, and is clipped at 0 (tennis_serve truth take:
the serving arm's elbow held at 0 for 30 frames, the wrist 14 cm off). :func:`rechart` takes a
hinge below its lower bound to the twin instead (:func:`hinge_pairs` finds them).
"""

from __future__ import annotations

import itertools

import numpy as np

_TWO_PI = 2.0 * np.pi


def ball_triples(module) -> list[tuple[int, int, int]]:
    """State indices (i, i+1, i+2) of the module's three-axis ball joints, found by their
    default DOF names ``<segment>_<axis>`` (three distinct axes) and kept only where the twin
    coordinates give the same joint positions (checked on a random pose)."""
    names = list(module.STATE_NAMES)
    return [(i, i + 1, i + 2) for i in range(len(names) - 2)
            if _named_ball(names[i:i + 3]) and _twin_holds(module, i)]


def _named_ball(names) -> bool:
    parts = [n.rsplit("_", 1) for n in names]
    return (all(len(p) == 2 for p in parts) and len({p[0] for p in parts}) == 1
            and sorted(p[1] for p in parts) == ["x", "y", "z"])


def hinge_pairs(module, triples) -> list[tuple[int, int]]:
    """(twist index, hinge index) of hinges right after a ball triple (``<segment>_angle``)
    whose joints and markers are the same at (twist + pi, -angle) (checked on a random pose;
    a hinge with children or markers off its rod fails it)."""
    names = list(module.STATE_NAMES)
    out = []
    for i, _, k in triples:
        h = k + 1
        if h < len(names) and names[h].endswith("_angle") and _hinge_twin_holds(module, k, h):
            out.append((k, h))
    return out


def _hinge_twin_holds(module, k: int, h: int) -> bool:
    q = np.random.default_rng(h).uniform(-1.0, 1.0, module.N_STATE)
    q2 = q.copy()
    q2[k], q2[h] = q[k] + np.pi, -q[h]
    return bool(np.allclose(module.joints(q), module.joints(q2), atol=1e-9)
                and np.allclose(module.markers(q), module.markers(q2), atol=1e-9))


def _twin_holds(module, i: int) -> bool:
    q = np.random.default_rng(i).uniform(-1.0, 1.0, module.N_STATE)
    q2 = q.copy()
    q2[i:i + 3] = twin(q[i:i + 3])
    return bool(np.allclose(module.joints(q), module.joints(q2), atol=1e-9))


def twin(t: np.ndarray) -> np.ndarray:
    """The twin coordinates of one Tait-Bryan triple (t0, t1, t2) (module docstring)."""
    return np.array([t[0] + np.pi, np.pi - t[1], t[2] + np.pi])


def _excess(t: np.ndarray, lim: np.ndarray) -> float:
    """How far (radians, summed) the triple t (3,) lies outside the limits (3, 2)."""
    return float(np.sum(np.maximum(lim[:, 0] - t, 0) + np.maximum(t - lim[:, 1], 0)))


def _candidates(t: np.ndarray):
    """(coordinates, twin?) of the triple and its twin, each angle shifted by -2pi, 0, 2pi."""
    for base, flip in ((t, False), (twin(t), True)):
        for k in itertools.product((-1, 0, 1), repeat=3):
            yield base + _TWO_PI * np.asarray(k), flip


def rechart(x: np.ndarray, P: np.ndarray, triples, limits: np.ndarray, vel_index,
            hinges=()) -> bool:
    """Move each hinge of ``hinges`` (twist, hinge) below its lower bound to its twin, then each
    triple of ``triples`` whose angles in x (n_x,) left ``limits`` (N_STATE, 2) to the
    equivalent coordinates inside them, or the least outside (x, P changed in place; ties keep
    the current ones). Returns whether any moved."""
    moved = False
    for k, h in hinges:
        if x[h] < limits[h, 0] and -x[h] <= limits[h, 1]:
            x[k] += np.pi
            x[h] = -x[h]
            _flip_middle(x, P, h, vel_index)
            moved = True
    for tri in triples:
        idx = list(tri)
        t, lim = x[idx], limits[idx]
        if _excess(t, lim) == 0.0:
            continue
        best, flip = min(_candidates(t), key=lambda c: _excess(c[0], lim))
        if _excess(best, lim) >= _excess(t, lim):
            continue
        x[idx] = best
        if flip:
            _flip_middle(x, P, tri[1], vel_index)
        moved = True
    return moved


def _flip_middle(x: np.ndarray, P: np.ndarray, i: int, vel_index) -> None:
    """The twin's middle angle (or hinge) runs backwards: its velocity and covariance change
    sign (x[i] itself the caller sets)."""
    rows = [i] + ([int(vel_index[i])] if vel_index[i] >= 0 else [])
    for r in rows[1:]:
        x[r] = -x[r]
    for r in rows:
        P[r, :] = -P[r, :]
        P[:, r] = -P[:, r]


# ------------------------------------------------------------------ a run's history, continuous

def _group_candidates(x: np.ndarray, tri, h, near: np.ndarray):
    """(angles (4 or 3,), indices flipped) of the equivalent coordinates of a triple and its
    hinge (h None: none): twin or not, hinge twin or not, the triple's angles each shifted by
    the whole turns that bring it nearest ``near`` (the triple's angles there)."""
    t = x[list(tri)]
    theta = None if h is None else x[h]
    for twin3 in (False, True):
        base = twin(t) if twin3 else t.copy()
        for hinge in ((False, True) if h is not None else (False,)):
            b, th = base.copy(), theta
            if hinge:
                b[2], th = b[2] + np.pi, -theta
            flips = ([tri[1]] if twin3 else []) + ([h] if hinge else [])
            a = b + _TWO_PI * np.round((near - b) / _TWO_PI)
            yield (a if h is None else np.append(a, th)), flips


def _frame_map(x, prev, groups, n_x: int):
    """The affine map (sign D (n_x,), offset c (n_x,)) taking frame state x to the equivalent
    coordinates nearest ``prev`` (None: the identity), group by group."""
    D, c = np.ones(n_x), np.zeros(n_x)
    if prev is None:
        return D, c
    for tri, h in groups:
        idx = list(tri) + ([] if h is None else [h])
        best, flips = min(_group_candidates(x, tri, h, prev[list(tri)]),
                          key=lambda cand: float(np.sum((cand[0] - prev[idx]) ** 2)))
        D[flips] = -1.0
        c[idx] = best - D[idx] * x[idx]
    return D, c


def _groups(triples, hinges):
    by_twist = dict(hinges)
    return [(tri, by_twist.get(tri[2])) for tri in triples]


def unwrap_history(result, triples, hinges, vel_index) -> None:
    """Put a run's states (result.x, and its covariances) in coordinates continuous in time:
    each frame's equivalent coordinates nearest the frame before (:func:`rechart` jumps between
    them). The joint positions are unchanged; the RTS smoother (``--smooth``) needs it, its
    differences x_s(k+1) - x_pred(k+1) being taken in one chart (on the C3D-based hdm05_arms
    take it otherwise doubled the RMSE). A frame's prediction takes the map of the frame it
    was predicted from (the one before, or after for a backfilled frame)."""
    from gamodel.track.post.outputs import BACKFILLED
    groups = _groups(triples, hinges)
    x, cov = result.x, result.covariances
    T, n_x = x.shape
    if not groups:
        return
    vel = np.asarray(vel_index)
    maps, prev = [], None
    for k in range(T):
        ok = np.isfinite(x[k]).all()
        maps.append(_frame_map(x[k], prev, groups, n_x) if ok else (np.ones(n_x), np.zeros(n_x)))
        prev = _apply(x[k], *maps[k], vel) if ok else None
    if cov is None:
        return
    status = result.run_status()
    for k in range(T):
        _apply_cov(cov, "P", k, maps[k], vel)
        src = k + 1 if status[k] == BACKFILLED else k - 1
        if 0 <= src < T:
            cov["x_pred"][k] = _apply(cov["x_pred"][k], *maps[src], vel)
            _apply_cov(cov, "P_pred", k, maps[src], vel)


def _apply(x, D, c, vel):
    """x (n_x,) mapped in place: positions D x + c, velocities of flipped positions negated."""
    flip = np.flatnonzero(D < 0)
    x += c
    x[flip] *= -1.0
    x[flip] += 2.0 * c[flip]  # D x + c for the flipped: -(x) + c, x already has + c
    v = vel[flip]
    x[v[v >= 0]] *= -1.0
    return x


def _apply_cov(cov, key, k, m, vel) -> None:
    D = m[0].copy()
    flip = np.flatnonzero(D < 0)
    v = vel[flip]
    D[v[v >= 0]] = -1.0
    cov[key][k] = D[:, None] * cov[key][k] * D[None, :]
