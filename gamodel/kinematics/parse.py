"""Reading model YAML: safe loading, line numbers, typed getters and the model rules.

:func:`load_model` (a packaged name or a file) and :func:`parse_model` (bytes) return a validated
:class:`~gamodel.kinematics.spec.Model`; loading never constructs Python objects from YAML tags.

Every problem raises a one-line :class:`~gamodel.errors.ModelError` naming the file, the line,
the key path and what was expected, e.g.
``models/arm.yaml:14: segments[2].joint.type must be one of ball, swing, hinge, fixed (got 'balll')``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from pathlib import Path

from gamodel.errors import ModelError
from gamodel.io.safeload import yaml_tree
from gamodel.kinematics.spec import (JOINT_DOF, ROOT_NAMES, Joint, Marker, Model, Origin, Scalar, Segment, available_models,
                                     standard_model_path)

MAX_BYTES = 1_000_000  # a model is a few kB; refuse absurd files before parsing them
MAX_NUMBER = 1e6  # no length (m), limit (deg) or noise of a model is larger; 1e308 only overflows
AXES = "xyz"
_TOP_KEYS = ("name", "description", "origin", "defaults", "measurement_noise", "segments", "markers")
_ORIGIN_KEYS = ("name", "position", "noise", "rotation")
_ROTATION_KEYS = ("axes", "limits", "names", "noise", "gauge", "gauge_sigma")
ROOT_TILT_DEG = 30.0  # default bound of a root pitch or roll: a standing or walking trunk
_DEFAULT_KEYS = ("joint_noise", "radius")
_SEGMENT_KEYS = ("name", "parent", "length", "direction", "joint", "radius")
_JOINT_KEYS = ("type", "order", "axes", "axis", "limits", "names", "noise")
_MARKER_KEYS = ("name", "segment", "at", "offset", "estimate_offset", "aliases")


def load_model(source) -> Model:
    """Load and validate a model: a standard model name (``"two_legs"``) or a YAML file path."""
    path = Path(source)
    if str(source) in available_models() and not path.exists():
        path = standard_model_path(str(source))
    if not path.is_file():
        raise ModelError(f"no such model file or standard model (standard: {', '.join(available_models())})",
                         file=str(source))
    if path.stat().st_size > MAX_BYTES:
        raise ModelError(f"file is too large for a model ({path.stat().st_size} bytes, limit {MAX_BYTES})",
                         file=str(source))
    raw = path.read_bytes()
    return parse_model(raw, str(source))



def parse_model(raw: bytes, filename: str = "<memory>") -> Model:
    """Validate YAML bytes into a :class:`Model`; every problem raises a one-line ModelError."""
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ModelError(f"is not UTF-8 text ({err.reason} at byte {err.start})", file=filename) from None
    data, lines = safe_load(text, filename)
    model = build_model(Ctx(filename, lines), data)
    return dataclasses.replace(model, source=filename, source_sha256=hashlib.sha256(raw).hexdigest())


def safe_load(text: str, filename: str):
    """YAML -> (plain data, {key path tuple: line}). Safe loading only: no Python object tags, no
    anchors or aliases, bounded nesting (:func:`gamodel.io.safeload.yaml_tree`)."""
    return yaml_tree(text, filename, ModelError)


class Ctx:
    """Where we are in the file: builds errors naming file, line and key path."""

    def __init__(self, filename, lines):
        self.filename, self.lines = filename, lines

    def fail(self, path, message):
        line = None
        for k in range(len(path), -1, -1):
            if path[:k] in self.lines:
                line = self.lines[path[:k]]
                break
        raise ModelError(message, file=self.filename, line=line, key=_key(path) or None)


def _key(path) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _got(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


# ---------------------------------------------------------------------------- typed getters

def _mapping(ctx, path, value, allowed):
    if not isinstance(value, dict):
        ctx.fail(path, f"must be a mapping (got {_got(value)})")
    for key in value:
        if key not in allowed:
            ctx.fail(path + (key,), f"is not a known key (expected one of {', '.join(allowed)})")
    return value


def _number(ctx, path, value, positive=False, nonneg=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        ctx.fail(path, f"must be a number (got {_got(value)})")
    try:
        value = float(value)
    except OverflowError:  # an integer of hundreds of digits
        ctx.fail(path, f"must be a finite number (got an integer of {value.bit_length()} bits)")
    if not math.isfinite(value):
        ctx.fail(path, f"must be a finite number (got {value})")
    if abs(value) > MAX_NUMBER:
        ctx.fail(path, f"must be within +-{MAX_NUMBER:g} (got {value:g})")
    if positive and value <= 0:
        ctx.fail(path, f"must be > 0 (got {value:g})")
    if nonneg and value < 0:
        ctx.fail(path, f"must be >= 0 (got {value:g})")
    return value


def _vector(ctx, path, value, unit=False):
    if not isinstance(value, list) or len(value) != 3:
        ctx.fail(path, f"must be a list of 3 numbers (got {_got(value)})")
    vec = tuple(_number(ctx, path + (i,), v) for i, v in enumerate(value))
    norm = math.sqrt(sum(c * c for c in vec))
    if unit:
        if norm < 1e-9:
            ctx.fail(path, f"must be a non-zero direction (got {list(vec)})")
        vec = tuple(c / norm for c in vec)
    return vec


def _name(ctx, path, value):
    if not isinstance(value, str) or not value.strip():
        ctx.fail(path, f"must be a non-empty string (got {_got(value)})")
    if len(value) > 100:
        ctx.fail(path, f"must be at most 100 characters (got {len(value)})")
    if not value.isprintable():
        ctx.fail(path, f"must not contain control characters such as newlines (got {_got(value)})")
    return value


def _scalar(ctx, path, value, param_name):
    """A length: a number, or ``{value: 0.45, estimate: true}``."""
    if isinstance(value, dict):
        _mapping(ctx, path, value, ("value", "estimate"))
        if "value" not in value:
            ctx.fail(path + ("value",), "is required")
        estimate = value.get("estimate", False)
        if not isinstance(estimate, bool):
            ctx.fail(path + ("estimate",), f"must be true or false (got {_got(estimate)})")
        number = _number(ctx, path + ("value",), value["value"], positive=True)
        return Scalar(number, estimate, param_name if estimate else "")
    return Scalar(_number(ctx, path, value, positive=True))


# ---------------------------------------------------------------------------- the model

def build_model(ctx, data) -> Model:
    if data is None:
        ctx.fail((), "is empty (expected a mapping with name, origin, segments and markers)")
    _mapping(ctx, (), data, _TOP_KEYS)
    for key in ("name", "segments", "markers"):
        if key not in data:
            ctx.fail((key,), "is required")
    defaults = _defaults(ctx, data.get("defaults", {}))
    origin = _origin(ctx, data.get("origin", {}), defaults)
    segments = _segments(ctx, data["segments"], origin, defaults)
    markers = _markers(ctx, data["markers"], segments)
    model = Model(
        name=_name(ctx, ("name",), data["name"]), origin=origin, segments=segments,
        markers=markers, description=str(data.get("description", "")),
        measurement_noise=_number(ctx, ("measurement_noise",), data.get("measurement_noise", 0.5),
                                  positive=True))
    _check_unique_states(ctx, model)
    _check_gauge(ctx, model)
    return model


def _check_gauge(ctx, model):
    joint_states = model.state_names[3 + (model.origin.rotation.dof if model.origin.rotation else 0):]
    for i, name in enumerate(model.origin.gauge):
        if name not in joint_states:
            ctx.fail(("origin", "rotation", "gauge", i),
                     f"must be a joint state name of a segment (got unknown {name!r})")


def _defaults(ctx, value):
    value = _mapping(ctx, ("defaults",), value, _DEFAULT_KEYS)
    out = {"joint_noise": 20.0, "radius": 0.04}
    for key in ("joint_noise", "radius"):
        if key in value:
            out[key] = _number(ctx, ("defaults", key), value[key], positive=True)
    return out


def _origin(ctx, value, defaults) -> Origin:
    value = _mapping(ctx, ("origin",), value, _ORIGIN_KEYS)
    name = _name(ctx, ("origin", "name"), value.get("name", "a"))
    position = _vector(ctx, ("origin", "position"), value.get("position", [0, 0, 0]))
    noise = _number(ctx, ("origin", "noise"), value.get("noise", 1.0), positive=True)
    rot = value.get("rotation")
    if rot is None:
        return Origin(name, position, noise)
    path = ("origin", "rotation")
    rotation = _rotation(ctx, path, rot, name, defaults)
    gauge = rot.get("gauge", [])
    if not isinstance(gauge, list):
        ctx.fail(path + ("gauge",), f"must be a list of joint state names (got {_got(gauge)})")
    gauge = tuple(_name(ctx, path + ("gauge", i), g) for i, g in enumerate(gauge))
    sigma = _number(ctx, path + ("gauge_sigma",), rot.get("gauge_sigma", 2.0), positive=True)
    return Origin(name, position, noise, rotation, gauge, math.radians(sigma))


def _rotation(ctx, path, value, origin_name, defaults) -> Joint:
    """The origin's rotation: Euler angles about 1-3 different world axes (heading "z" first)."""
    value = _mapping(ctx, path, value, _ROTATION_KEYS)
    axes = value.get("axes", "z")
    if not isinstance(axes, str) or not 1 <= len(axes) <= 3 or len(set(axes)) != len(axes) \
            or set(axes) - set(AXES):
        ctx.fail(path + ("axes",), f"must be 1-3 different axes from 'xyz' such as 'z' or 'zyx' (got {_got(axes)})")
    names = _dof_names(ctx, path + ("names",),
                       value.get("names", [f"{origin_name}_{ROOT_NAMES[a]}" for a in axes]), len(axes))
    default = [None if a == "z" else [-ROOT_TILT_DEG, ROOT_TILT_DEG] for a in axes]
    limits = _root_limits(ctx, path + ("limits",), value.get("limits", default), len(axes))
    noise = _noise(ctx, path + ("noise",), value.get("noise", defaults["joint_noise"]), len(axes))
    return Joint("root", axes, None, names, limits, noise)


def _root_limits(ctx, path, value, dof):
    """Like a joint's limits, but a ``null`` pair leaves that angle free (an unbounded heading)."""
    if not isinstance(value, list) or len(value) != dof:
        ctx.fail(path, f"must be a list of {dof} [min, max] pairs in degrees or null (got {_got(value)})")
    free = (-math.inf, math.inf)
    return tuple(free if pair is None else _pair(ctx, path + (i,), pair) for i, pair in enumerate(value))


def _segments(ctx, value, origin, defaults) -> tuple[Segment, ...]:
    if not isinstance(value, list) or not value:
        ctx.fail(("segments",), f"must be a non-empty list of segments (got {_got(value)})")
    segs = [_segment(ctx, ("segments", i), item, origin, defaults) for i, item in enumerate(value)]
    names = [s.name for s in segs]
    for i, seg in enumerate(segs):
        if seg.name in names[:i] or seg.name == origin.name:
            ctx.fail(("segments", i, "name"), f"must be unique (got duplicate {seg.name!r})")
    for i, seg in enumerate(segs):
        if seg.parent not in names and seg.parent != origin.name:
            ctx.fail(("segments", i, "parent"),
                     f"must be 'origin' or a segment name (got unknown {seg.parent!r})")
    return _parents_first(ctx, segs, origin.name)


def _parents_first(ctx, segs, root):
    """Order segments so every parent precedes its children; report cycles."""
    placed, order, pending = {root}, [], list(range(len(segs)))
    while pending:
        ready = [i for i in pending if segs[i].parent in placed]
        if not ready:
            i = pending[0]
            ctx.fail(("segments", i, "parent"),
                     f"forms a cycle (segment {segs[i].name!r} is its own ancestor)")
        placed.add(segs[ready[0]].name)  # the first ready one: YAML order is kept when valid
        order.append(segs[ready[0]])
        pending.remove(ready[0])
    return tuple(order)


def _segment(ctx, path, value, origin, defaults) -> Segment:
    value = _mapping(ctx, path, value, _SEGMENT_KEYS)
    for key in ("name", "length", "joint"):
        if key not in value:
            ctx.fail(path + (key,), "is required")
    name = _name(ctx, path + ("name",), value["name"])
    parent = _name(ctx, path + ("parent",), value.get("parent", "origin"))
    parent = origin.name if parent == "origin" else parent
    direction = _vector(ctx, path + ("direction",), value.get("direction", [0, 0, -1]), unit=True)
    length = _scalar(ctx, path + ("length",), value["length"], f"{name}.length")
    radius = _number(ctx, path + ("radius",), value.get("radius", defaults["radius"]), positive=True)
    joint = _joint(ctx, path + ("joint",), value["joint"], name, direction, defaults)
    return Segment(name, parent, length, direction, joint, radius)


def _joint(ctx, path, value, seg_name, direction, defaults) -> Joint:
    if isinstance(value, str):
        value = {"type": value}
    value = _mapping(ctx, path, value, _JOINT_KEYS)
    jtype = value.get("type")
    if jtype not in JOINT_DOF:
        ctx.fail(path + ("type",), f"must be one of {', '.join(JOINT_DOF)} (got {_got(jtype)})")
    axes, axis = _joint_axes(ctx, path, value, jtype, direction)
    dof = JOINT_DOF[jtype]
    default_names = [f"{seg_name}_{a}" for a in axes] if jtype in ("ball", "swing") else (
        [f"{seg_name}_angle"] if jtype == "hinge" else [])
    names = _dof_names(ctx, path + ("names",), value.get("names", default_names), dof)
    limits = _limits(ctx, path + ("limits",), value.get("limits"), dof)
    noise = _noise(ctx, path + ("noise",), value.get("noise", defaults["joint_noise"]), dof)
    return Joint(jtype, axes, axis, names, limits, noise)


def _joint_axes(ctx, path, value, jtype, direction):
    for key, allowed in (("order", "ball"), ("axes", "swing"), ("axis", "hinge")):
        if key in value and jtype != allowed:
            ctx.fail(path + (key,), f"is only for {allowed} joints (this joint is {jtype})")
    if jtype == "hinge":
        if "axis" not in value:
            ctx.fail(path + ("axis",), "is required for a hinge joint (a 3-vector in the parent frame)")
        return "", _vector(ctx, path + ("axis",), value["axis"], unit=True)
    if jtype == "ball":
        order = value.get("order", _default_order(direction))
        if not isinstance(order, str) or sorted(order) != list(AXES):
            ctx.fail(path + ("order",), f"must be a permutation of 'xyz' such as 'yxz' (got {_got(order)})")
        return order, None
    if jtype == "swing":
        axes = value.get("axes", _default_order(direction)[:2])
        if not isinstance(axes, str) or len(axes) != 2 or len(set(axes)) != 2 or set(axes) - set(AXES):
            ctx.fail(path + ("axes",), f"must be two different axes from 'xyz' such as 'xz' (got {_got(axes)})")
        for a in axes:
            if abs(direction[AXES.index(a)]) > 1e-9:
                ctx.fail(path + ("axes",), f"must be perpendicular to the rod direction "
                         f"{list(direction)} (axis {a!r} is not)")
        return axes, None
    return "", None


def _default_order(direction) -> str:
    """The two axes most perpendicular to the rod first (y before x before z), the twist axis last."""
    twist = max(range(3), key=lambda i: abs(direction[i]))
    return "".join(a for a in "yxz" if a != AXES[twist]) + AXES[twist]


def _dof_names(ctx, path, value, dof):
    if not isinstance(value, list) or len(value) != dof:
        ctx.fail(path, f"must be a list of {dof} names (got {_got(value)})")
    return tuple(_name(ctx, path + (i,), v) for i, v in enumerate(value))


def _limits(ctx, path, value, dof):
    if value is None:
        return tuple((-math.pi, math.pi) for _ in range(dof))
    if dof == 1 and isinstance(value, list) and len(value) == 2 and not isinstance(value[0], list):
        value = [value]
    if not isinstance(value, list) or len(value) != dof:
        ctx.fail(path, f"must be a list of {dof} [min, max] pairs in degrees (got {_got(value)})")
    return tuple(_pair(ctx, path + (i,), pair) for i, pair in enumerate(value))


def _pair(ctx, path, pair):
    """One [min, max] limit pair in degrees -> (min, max) radians."""
    if not isinstance(pair, list) or len(pair) != 2:
        ctx.fail(path, f"must be a [min, max] pair in degrees (got {_got(pair)})")
    lo, hi = (_number(ctx, path + (k,), pair[k]) for k in (0, 1))
    if lo >= hi:
        ctx.fail(path, f"min must be < max (got [{lo:g}, {hi:g}])")
    return math.radians(lo), math.radians(hi)


def _noise(ctx, path, value, dof):
    values = value if isinstance(value, list) else [value] * dof
    if len(values) != dof:
        ctx.fail(path, f"must be a number or a list of {dof} numbers in rad/s^2 (got {_got(value)})")
    return tuple(_number(ctx, path + ((i,) if isinstance(value, list) else ()), v, positive=True)
                 for i, v in enumerate(values))


def _markers(ctx, value, segments) -> tuple[Marker, ...]:
    if not isinstance(value, list) or not value:
        ctx.fail(("markers",), f"must be a non-empty list of markers (got {_got(value)})")
    names = [s.name for s in segments]
    out = []
    for i, item in enumerate(value):
        marker = _marker(ctx, ("markers", i), item, names)
        if marker.name in [m.name for m in out]:
            ctx.fail(("markers", i, "name"), f"must be unique (got duplicate {marker.name!r})")
        out.append(marker)
    return tuple(out)


def _marker(ctx, path, value, seg_names) -> Marker:
    value = _mapping(ctx, path, value, _MARKER_KEYS)
    for key in ("name", "segment"):
        if key not in value:
            ctx.fail(path + (key,), "is required")
    name = _name(ctx, path + ("name",), value["name"])
    segment = _name(ctx, path + ("segment",), value["segment"])
    if segment not in seg_names:
        ctx.fail(path + ("segment",), f"must be a segment name (got unknown {segment!r})")
    at = value.get("at", "distal")
    if at not in ("distal", "proximal"):
        ctx.fail(path + ("at",), f"must be one of distal, proximal (got {_got(at)})")
    estimate = value.get("estimate_offset", False)
    if not isinstance(estimate, bool):
        ctx.fail(path + ("estimate_offset",), f"must be true or false (got {_got(estimate)})")
    vec = _vector(ctx, path + ("offset",), value.get("offset", [0, 0, 0]))
    offset = tuple(Scalar(c, estimate, f"{name}.offset_{a}" if estimate else "")
                   for c, a in zip(vec, AXES))
    return Marker(name, segment, at, offset, _aliases(ctx, path + ("aliases",), value.get("aliases", [])))


def _aliases(ctx, path, value) -> tuple[str, ...]:
    """Other recording labels of a marker: a list of non-empty strings (gamodel.kinematics.labels)."""
    if not isinstance(value, list):
        ctx.fail(path, f"must be a list of labels (got {_got(value)})")
    for i, label in enumerate(value):
        if not isinstance(label, str) or not label.strip() or len(label) > 100:
            ctx.fail(path + (i,), f"must be a label of 1-100 characters (got {_got(label)})")
    return tuple(value)


def _check_unique_states(ctx, model):
    seen = set()
    for i, name in enumerate(model.state_names):
        if name in seen:
            seg = next((k for k, s in enumerate(model.segments) if name in s.joint.dof_names), None)
            where = ("origin", "rotation", "names") if seg is None else ("segments", seg, "joint", "names")
            ctx.fail(where, f"state name {name!r} is used twice")
        seen.add(name)


