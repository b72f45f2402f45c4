"""Subjects: a model's body at its own segment lengths, marker offsets and rod radii, and the
numeric chain that poses any model spec at them (numpy, vectorised over frames).

The tracker's generated module only knows the model's YAML lengths (its estimated parameters
aside) and radii; a :class:`Subject` is a body drawn independently of them, so a simulated take
need not share the tracker's assumptions. The chain follows docs/architecture.md exactly
(``R_seg = R_parent R_joint``, ``distal = proximal + R_seg (length direction)``, markers at
``anchor + R_seg offset``; ball joints in the Euler order of
:func:`gamodel.kinematics.chain.joint_axes`, swing joints twist-free as ``chain.swing_block``),
so at :meth:`Subject.default` it reproduces the generated ``markers_batch`` / ``joints_batch``.
:class:`SubjectBody` dresses a (model, subject) pair in the module attributes the motions use.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gamodel.kinematics.chain import AXES, joint_axes, root_slice, segment_rows, state_slices

LENGTH_SCALE = (0.75, 1.25)   # independent factor per segment (left and right differ)
OFFSET_MOVE = 0.03            # m: a marker moves up to this far from the model's offset
RADIUS_SCALE = (0.7, 1.4)     # factor per segment on the model's capsule radius
ASYMMETRY = 0.03              # left and right lengths differ by up to this fraction
SIDES = (("l_", "r_"), ("left_", "right_"), ("L", "R"))


def side_pairs(model) -> np.ndarray:
    """(N_SEG,) index of the segment whose length factor each segment shares: its left side's
    (l_thigh for r_thigh, by the prefixes SIDES), else itself."""
    names = [s.name for s in model.segments]
    out = np.arange(len(names))
    for i, name in enumerate(names):
        for left, right in SIDES:
            if name.startswith(right) and left + name[len(right):] in names:
                out[i] = names.index(left + name[len(right):])
    return out


@dataclass(frozen=True)
class Subject:
    """One body for a model: ``lengths`` (N_SEG,) m, ``offsets`` (N_MARKER, 3) m in each
    marker's segment frame, ``radii`` (N_SEG,) m (the occluding capsules), and ``kind``
    ("default" or "random")."""

    lengths: tuple
    offsets: tuple
    radii: tuple
    kind: str = "default"

    @classmethod
    def default(cls, model) -> Subject:
        """The model's YAML values (what the generated module uses at ``p = None``)."""
        return cls(tuple(float(s.length.value) for s in model.segments),
                   tuple(tuple(float(c.value) for c in m.offset) for m in model.markers),
                   tuple(float(s.radius) for s in model.segments))

    @classmethod
    def random(cls, model, rng, asymmetry: float | None = ASYMMETRY) -> Subject:
        """Segment lengths scaled by factors in LENGTH_SCALE, every marker moved by up to
        OFFSET_MOVE (uniform in the ball), every radius scaled in RADIUS_SCALE. rng: a numpy
        Generator (the draws are made in this fixed order). Each pair of sides (l_thigh and
        r_thigh, see :func:`side_pairs`) draws one factor, and each side its own factor within
        +-``asymmetry`` of it (the pair's drawn so that both stay in LENGTH_SCALE): left and right differ, but not by the
        decimetres with which no gait keeps both feet on the floor. ``asymmetry`` None: every
        segment independent."""
        base = cls.default(model)
        n_seg, n_mark = len(model.segments), len(model.markers)
        a, (lo, hi) = asymmetry or 0.0, LENGTH_SCALE
        factor = rng.uniform(lo / (1 - a), hi / (1 + a), n_seg)   # with a side's factor: in range
        if asymmetry is not None:
            factor = factor[side_pairs(model)] * rng.uniform(1 - a, 1 + a, n_seg)
        lengths = np.array(base.lengths) * factor
        move = rng.standard_normal((n_mark, 3))
        move *= OFFSET_MOVE * rng.random((n_mark, 1)) ** (1 / 3) / np.linalg.norm(move, axis=1, keepdims=True)
        radii = np.array(base.radii) * rng.uniform(*RADIUS_SCALE, n_seg)
        return cls(tuple(lengths.tolist()), tuple(map(tuple, (np.array(base.offsets) + move).tolist())),
                   tuple(radii.tolist()), "random")

    def describe(self, model) -> dict:
        """Every value of the subject by name, and its ratios to the model's (for case.json)."""
        base, segs = Subject.default(model), [s.name for s in model.segments]
        marks = [m.name for m in model.markers]
        moves = np.array(self.offsets) - np.array(base.offsets)
        return {"kind": self.kind,
                "lengths": dict(zip(segs, self.lengths)),
                "length_scales": dict(zip(segs, (np.array(self.lengths) / base.lengths).tolist())),
                "offsets": {m: list(o) for m, o in zip(marks, self.offsets)},
                "offset_moves_m": dict(zip(marks, np.linalg.norm(moves, axis=1).tolist())),
                "radii": dict(zip(segs, self.radii)),
                "radius_scales": dict(zip(segs, (np.array(self.radii) / base.radii).tolist()))}


# ----------------------------------------------------------------------------- the chain

def axis_rotation(axis, angle) -> np.ndarray:
    """Right-handed rotations about the unit ``axis`` (3,) by ``angle`` (T,) rad: (T, 3, 3)
    (Rodrigues: c I + s [n]x + (1 - c) n n^T)."""
    n = np.asarray(axis, float)
    c, s = np.cos(angle)[:, None, None], np.sin(angle)[:, None, None]
    cross = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return c * np.eye(3) + s * cross + (1 - c) * np.outer(n, n)


def twist_free(d, swung) -> np.ndarray:
    """The minimal rotations (T, 3, 3) taking the unit rest direction d (3,) to d' = swung d
    for each swing block (T, 3, 3): ``c I + [v]x + v v^T / (1 + c)``, v = d x d', c = d . d'."""
    d = np.asarray(d, float)
    d2 = swung @ d
    v, c = np.cross(d, d2), d2 @ d
    cross = np.zeros(swung.shape)
    cross[:, 0, 1], cross[:, 0, 2], cross[:, 1, 2] = -v[:, 2], v[:, 1], -v[:, 0]
    cross -= cross.transpose(0, 2, 1)
    outer = v[:, :, None] * v[:, None, :] / (1 + c)[:, None, None]
    return c[:, None, None] * np.eye(3) + cross + outer


def joint_rotation(seg, angles) -> np.ndarray:
    """One joint's rotation in its parent frame, (T, 3, 3), for its angles (T, dof) rad."""
    kind, T = seg.joint.type, len(angles)
    if kind == "fixed":
        return np.broadcast_to(np.eye(3), (T, 3, 3))
    if kind == "hinge":
        return axis_rotation(seg.joint.axis, angles[:, 0])
    R = np.broadcast_to(np.eye(3), (T, 3, 3))
    for k, letter in enumerate(joint_axes(seg)):   # intrinsic: left to right
        R = R @ axis_rotation(AXES[letter], angles[:, k])
    return R if kind == "ball" else twist_free(seg.direction, R)


def root_rotation(model, Q) -> np.ndarray:
    """(T, 3, 3) rotation of the origin for states Q (T, N_STATE) (identity without one)."""
    R = np.broadcast_to(np.eye(3), (len(Q), 3, 3))
    rot = model.origin.rotation
    for k, letter in enumerate(rot.axes if rot is not None else ""):
        R = R @ axis_rotation(AXES[letter], Q[:, root_slice(model).start + k])
    return R


def pose(model, subject: Subject, Q) -> tuple[np.ndarray, np.ndarray]:
    """Pose ``model`` (kinematics.spec.Model) at ``subject`` for states Q (T, N_STATE) ->
    (joints (T, N_SEG + 1, 3), markers (T, N_MARKER, 3)) m; joint row 0 the origin, row i + 1
    segment i's distal point."""
    Q = np.atleast_2d(np.asarray(Q, float))
    rows = segment_rows(model)
    points, frames, root = [Q[:, 0:3]], [], root_rotation(model, Q)
    for i, (seg, sl, (prox, _)) in enumerate(zip(model.segments, state_slices(model), rows)):
        R = joint_rotation(seg, Q[:, sl])
        R = (frames[prox - 1] if prox else root) @ R
        points.append(points[prox] + R @ (subject.lengths[i] * np.asarray(seg.direction, float)))
        frames.append(R)
    index = {s.name: i for i, s in enumerate(model.segments)}
    markers = []
    for m, offset in zip(model.markers, subject.offsets):
        i = index[m.segment]
        anchor = points[rows[i][1] if m.at == "distal" else rows[i][0]]
        markers.append(anchor + frames[i] @ np.asarray(offset, float))
    T = len(Q)
    return np.stack(points, axis=1), np.stack(markers, axis=1).reshape(T, len(model.markers), 3)


class SubjectBody:
    """A (model, subject) pair with the module attributes the motions and the detection
    simulator use: STATE_NAMES, MARKER_NAMES, MARKER_SEGMENT, SEGMENT_ENDS, SEGMENT_RADII (the
    subject's), LIMITS (radians), markers_batch(Q), joints_batch(Q). ``p`` must be None: the
    subject's values replace the parameters."""

    def __init__(self, model, subject: Subject | None = None):
        self.model, self.subject = model, subject or Subject.default(model)
        index = {s.name: i for i, s in enumerate(model.segments)}
        self.STATE_NAMES, self.MARKER_NAMES = model.state_names, model.marker_names
        self.MARKER_SEGMENT = tuple(index[m.segment] for m in model.markers)
        self.SEGMENT_ENDS = np.array(segment_rows(model), int).reshape(-1, 2)
        self.SEGMENT_RADII = np.array(self.subject.radii, float)
        lims = [(-np.inf, np.inf)] * 3 + [lim for j in model.joints for lim in j.limits]
        self.LIMITS = np.array(lims, float).reshape(-1, 2)
        self.N_STATE, self.N_MARKER = len(self.STATE_NAMES), len(self.MARKER_NAMES)

    def markers_batch(self, Q, p=None) -> np.ndarray:
        """(T, N_MARKER, 3) m for Q (T, N_STATE)."""
        return pose(self.model, self._no_params(p), Q)[1]

    def joints_batch(self, Q, p=None) -> np.ndarray:
        """(T, N_SEG + 1, 3) m for Q (T, N_STATE)."""
        return pose(self.model, self._no_params(p), Q)[0]

    def _no_params(self, p) -> Subject:
        if p is not None:
            raise ValueError("a SubjectBody has the subject's values; pass p=None")
        return self.subject


# ----------------------------------------------------------------------------- driving a model

def map_states(Q, source_names, target_names) -> tuple[np.ndarray, list]:
    """A motion of one model given to another by state name: Q (T, len(source_names)) ->
    (Q' (T, len(target_names)) with every state of the same name copied and the rest 0, the
    names copied)."""
    src = {n: i for i, n in enumerate(source_names)}
    out = np.zeros((len(Q), len(target_names)))
    matched = [n for n in target_names if n in src]
    for j, n in enumerate(target_names):
        if n in src:
            out[:, j] = Q[:, src[n]]
    return out, matched


def read_drive(path, names, frames: int | None = None) -> np.ndarray:
    """Joint angles from a CSV in the truth_state.csv layout (docs/formats.md): the columns
    ``names`` (a model's STATE_NAMES; radians, metres), every row or the first ``frames``.
    Returns Q (T, len(names)); InputError naming the file for gaps or too few rows."""
    from gamodel import io
    from gamodel.errors import InputError
    Q = io.read_states(path, names).values
    if frames is not None:
        if len(Q) < frames:
            raise InputError(f"has {len(Q)} rows, fewer than the {frames} frames asked for", file=str(path))
        Q = Q[:frames]
    bad = np.flatnonzero(~np.isfinite(Q).all(axis=1))
    if len(Q) == 0 or bad.size:
        raise InputError(f"must give every state in every row (got {len(Q)} rows"
                         f"{f', a gap in row {bad[0]}' if bad.size else ''})", file=str(path))
    return Q
