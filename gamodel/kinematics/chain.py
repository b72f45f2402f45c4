"""Compose joint rotors down a model's segment tree: joint points and marker positions.

Conventions (docs/architecture.md): ``R_seg = R_parent R_joint``, the parent of a segment hanging
from the origin being the origin's rotation (``R_root``, identity without one); a rod runs from its proximal
point to ``proximal + R_seg (length * direction)``; a marker sits at ``anchor + R_seg offset``.

Two implementations of the same chain:

* :func:`reference` -- numeric, with clifford rotors (products of ``MultiVector`` s and the
  sandwich ``R X ~R``); the oracle the generated code is tested against.
* :func:`generic` -- over any scalar type (floats, symengine or sympy expressions), with each
  joint rotor lowered to its 3x3 rotation block by :mod:`gamodel.kinematics.algebra` (one ``cos`` and one
  ``sin`` per angle) and blocks composed without expanding. ``codegen`` runs it on symbols.
  Nothing here imports a symbolic package.
"""

from __future__ import annotations

import importlib.util
import math
import sys

import numpy as np

from gamodel.kinematics.spec import Model


def _lazy(name: str):
    """``name`` imported on first attribute use (the standard library's LazyLoader): clifford
    JIT-compiles with numba for about 2 s at import, and the simulator and runtime need only this
    module's index helpers (joint_axes, state_slices, ...), never a rotor."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    spec.loader = importlib.util.LazyLoader(spec.loader)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


algebra = _lazy("gamodel.kinematics.algebra")

AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}
IDENTITY = ((1, 0, 0), (0, 1, 0), (0, 0, 1))


def joint_axes(seg) -> str:
    """Euler/swing axis letters of a segment's joint (default: perpendicular axes first, rod axis last)."""
    if seg.joint.axes:
        return seg.joint.axes
    rod = "xyz"[int(np.argmax(np.abs(seg.direction)))]
    perp = "".join(a for a in "xyz" if a != rod)
    return perp + rod if seg.joint.type == "ball" else perp


def root_slice(model: Model) -> slice:
    """Index range in q of the origin's rotation angles (empty without one): after q[0:3]."""
    rot = model.origin.rotation
    return slice(3, 3 + (rot.dof if rot is not None else 0))


def state_slices(model: Model) -> list[slice]:
    """Index range in q of each segment's joint angles (q[0:3] is the origin, then its rotation)."""
    out, k = [], root_slice(model).stop
    for seg in model.segments:
        out.append(slice(k, k + seg.joint.dof))
        k += seg.joint.dof
    return out


def param_index(model: Model) -> dict[str, int]:
    """Parameter name -> index in p."""
    return {name: i for i, name in enumerate(model.param_names)}


def segment_rows(model: Model) -> list[tuple[int, int]]:
    """(proximal, distal) row of ``joints(q)`` for each segment (row 0 = origin, row i+1 = segment i)."""
    index = {s.name: i for i, s in enumerate(model.segments)}
    return [(0 if s.parent not in index else index[s.parent] + 1, i + 1)
            for i, s in enumerate(model.segments)]


def _value(scalar, p, pindex):
    """A length/offset component: ``p[k]`` when estimated, else its (cleaned) constant."""
    if scalar.estimate:
        return p[pindex[scalar.name]]
    return algebra._clean(scalar.value)


# ---------------------------------------------------------------------------- numeric reference

def reference(model: Model, q, p=None) -> tuple[np.ndarray, np.ndarray]:
    """Clifford-rotor chain. q (N_STATE,), p (N_PARAM,) or None -> (joints (N_SEG+1, 3), markers (N_MARKER, 3)) m."""
    q = np.asarray(q, dtype=float)
    p = np.array([s.value for s in model.params]) if p is None else np.asarray(p, dtype=float)
    pindex, rows = param_index(model), segment_rows(model)
    points = [q[0:3].copy()]
    rotors, root = [], reference_root_rotor(model, q)
    for seg, sl, (prox, _) in zip(model.segments, state_slices(model), rows):
        parent = rotors[prox - 1] if prox else root
        r = parent * reference_joint_rotor(seg, q[sl])
        rod = float(_value(seg.length, p, pindex)) * np.asarray(seg.direction, dtype=float)
        points.append(points[prox] + algebra.sandwich(r, rod))
        rotors.append(r)
    return np.array(points), _reference_markers(model, points, rotors, rows, p, pindex)


def _reference_markers(model, points, rotors, rows, p, pindex) -> np.ndarray:
    index = {s.name: i for i, s in enumerate(model.segments)}
    out = []
    for m in model.markers:
        i = index[m.segment]
        anchor = points[rows[i][1] if m.at == "distal" else rows[i][0]]
        offset = np.array([float(_value(c, p, pindex)) for c in m.offset])
        out.append(anchor + algebra.sandwich(rotors[i], offset))
    return np.array(out).reshape(len(model.markers), 3)


def reference_root_rotor(model: Model, q):
    """Numeric clifford rotor of the origin's rotation (``ONE`` without one)."""
    r, rot = algebra.ONE, model.origin.rotation
    if rot is not None:
        for letter, angle in zip(rot.axes, q[root_slice(model)]):
            r = r * algebra.rotor(AXES[letter], angle)
    return r


def reference_joint_rotor(seg, angles):
    """Numeric clifford rotor of one joint (parent frame) for its angles (dof,) rad."""
    kind = seg.joint.type
    if kind == "fixed":
        return algebra.ONE
    if kind == "hinge":
        return algebra.rotor(seg.joint.axis, angles[0])
    axes = joint_axes(seg)
    r = algebra.ONE
    for letter, angle in zip(axes, angles):
        r = r * algebra.rotor(AXES[letter], angle)
    if kind == "ball":
        return r
    d = np.asarray(seg.direction, dtype=float)
    return algebra.swing_rotor(d, algebra.sandwich(r, d))


# ---------------------------------------------------------------------------- generic path

def generic(model: Model, q, p, cos=math.cos, sin=math.sin) -> tuple[list, list]:
    """Chain over any scalar type: q, p sequences -> (joints [[x, y, z], ...], markers [[x, y, z], ...]).

    ``cos`` and ``sin`` are called exactly once per joint angle.
    """
    pindex, rows = param_index(model), segment_rows(model)
    points = [[q[0], q[1], q[2]]]
    frames, root = [], root_block(model, q, cos, sin)
    for seg, sl, (prox, _) in zip(model.segments, state_slices(model), rows):
        trig = [(cos(q[k]), sin(q[k])) for k in range(sl.start, sl.stop)]
        block = joint_block(seg, trig)
        parent = frames[prox - 1] if prox else root
        frame = block if parent is None else algebra.matmul(parent, block)
        rod = _scale(_value(seg.length, p, pindex), seg.direction)
        points.append(_add(points[prox], algebra.matvec(frame, rod)))
        frames.append(frame)
    return points, _generic_markers(model, points, frames, rows, p, pindex)


def _generic_markers(model, points, frames, rows, p, pindex) -> list:
    index = {s.name: i for i, s in enumerate(model.segments)}
    out = []
    for m in model.markers:
        i = index[m.segment]
        anchor = points[rows[i][1] if m.at == "distal" else rows[i][0]]
        offset = [_value(c, p, pindex) for c in m.offset]
        out.append(_add(anchor, algebra.matvec(frames[i], offset)))
    return out


def root_block(model: Model, q, cos, sin):
    """3x3 block of the origin's rotation over any scalar type, or None without one."""
    rot = model.origin.rotation
    if rot is None:
        return None
    block = None
    for letter, k in zip(rot.axes, range(root_slice(model).start, root_slice(model).stop)):
        b = algebra.axis_block(AXES[letter], cos(q[k]), sin(q[k]))
        block = b if block is None else algebra.matmul(block, b)
    return block


def joint_block(seg, trig) -> list:
    """3x3 rotation block (parent frame) of one joint from its (cos, sin) pairs, any scalar type."""
    kind = seg.joint.type
    if kind == "fixed":
        return [list(r) for r in IDENTITY]
    if kind == "hinge":
        return algebra.axis_block(seg.joint.axis, *trig[0])
    block = None
    for letter, (c, s) in zip(joint_axes(seg), trig):
        b = algebra.axis_block(AXES[letter], c, s)
        block = b if block is None else algebra.matmul(block, b)
    return block if kind == "ball" else swing_block(seg.direction, block)


def swing_block(direction, swing) -> list:
    """Twist-free block taking rest direction d to ``d' = swing d``: block of ``(1 + d' d)`` over ``|1 + d' d|^2``.

    ``|1 + d' d|^2 = 2 (1 + d . d')`` for unit vectors.
    """
    d = [algebra._clean(x) for x in direction]
    d2 = algebra.matvec(swing, d)
    r = algebra.gp([0] + list(d2) + [0] * 4, [0] + d + [0] * 4)
    r[0] = r[0] + 1
    inv = 1 / (2 * r[0])
    block = algebra.rotor_block(r)
    return [[x * inv if algebra._nonzero(x) else 0 for x in row] for row in block]


def _scale(k, v) -> list:
    return [0 if x == 0 else (k if x == 1 else (-k if x == -1 else k * x)) for x in
            (algebra._clean(c) for c in v)]


def _add(a, b) -> list:
    return [x if not algebra._nonzero(y) else (y if not algebra._nonzero(x) else x + y)
            for x, y in zip(a, b)]
