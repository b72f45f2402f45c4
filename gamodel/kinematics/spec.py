"""The limb model as frozen data (:class:`Model`: origin, segments, joints, markers, parameters),
the packaged models, and writing a model back to YAML. Reading and validating YAML is
:mod:`gamodel.kinematics.parse`; the format is documented in docs/models.md.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import yaml


JOINT_DOF = {"ball": 3, "swing": 2, "hinge": 1, "fixed": 0}
# The root rotation's Euler letters and their default state-name suffixes (Z up, facing +X).
ROOT_NAMES = {"z": "heading", "y": "pitch", "x": "roll"}


@dataclass(frozen=True)
class Scalar:
    """A length or offset component: a baked constant, or a runtime parameter when ``estimate``."""

    value: float
    estimate: bool = False
    name: str = ""  # parameter name when estimated, e.g. "thigh.length"


@dataclass(frozen=True)
class Joint:
    type: str  # ball | swing | hinge | fixed | root (the origin's rotation)
    axes: str = ""  # ball: Euler order, e.g. "yxz"; swing: two axes, e.g. "xz"; root: 1-3 letters; else ""
    axis: tuple[float, float, float] | None = None  # hinge axis (unit, parent frame)
    dof_names: tuple[str, ...] = ()
    limits: tuple[tuple[float, float], ...] = ()  # radians, one (min, max) per DOF
    noise: tuple[float, ...] = ()  # angular acceleration std, rad/s^2, one per DOF

    @property
    def dof(self) -> int:
        return len(self.axes) if self.type == "root" else JOINT_DOF[self.type]


@dataclass(frozen=True)
class Segment:
    name: str
    parent: str  # a segment name, or the origin's name
    length: Scalar
    direction: tuple[float, float, float]  # unit rest direction, parent frame
    joint: Joint
    radius: float  # rod radius in metres (occlusion)


@dataclass(frozen=True)
class Marker:
    name: str
    segment: str
    at: str = "distal"  # distal | proximal
    offset: tuple[Scalar, Scalar, Scalar] = (Scalar(0.0), Scalar(0.0), Scalar(0.0))
    # other labels a recording may give this marker (gamodel.kinematics.labels matches them)
    aliases: tuple[str, ...] = ()


@dataclass(frozen=True)
class Origin:
    name: str = "a"
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)  # typical start, metres
    noise: float = 1.0  # random-walk std, m / sqrt(s)
    # The root orientation (a Joint of type "root": intrinsic Euler angles about the world axes
    # ``axes``, heading first), applied to every segment hanging from the origin; None: the
    # model can only face the way its YAML directions point (the paper's models: +X).
    rotation: Joint | None = None
    # Joint angles whose mean is held near 0 (std ``gauge_sigma`` rad) so that the rotation
    # carries their common part: the paper's hip rods each swing about the vertical, so with a
    # heading their common yaw would be unobservable and drift.
    gauge: tuple[str, ...] = ()
    gauge_sigma: float = math.radians(2.0)


@dataclass(frozen=True)
class Model:
    name: str
    origin: Origin
    segments: tuple[Segment, ...]
    markers: tuple[Marker, ...]
    measurement_noise: float = 0.5  # pixels
    source: str = "<memory>"  # file the model came from
    source_sha256: str = ""
    description: str = ""
    meta: dict = field(default_factory=dict, compare=False, hash=False)

    @property
    def state_names(self) -> tuple[str, ...]:
        names = [f"{self.origin.name}_{c}" for c in "xyz"]
        for joint in self.joints:
            names.extend(joint.dof_names)
        return tuple(names)

    @property
    def joints(self) -> tuple[Joint, ...]:
        """Every joint in state order: the origin's rotation (if any), then each segment's."""
        root = (self.origin.rotation,) if self.origin.rotation is not None else ()
        return root + tuple(s.joint for s in self.segments)

    @property
    def params(self) -> tuple[Scalar, ...]:
        """Every estimated scalar, in YAML order (segment lengths, then marker offsets)."""
        out = [s.length for s in self.segments if s.length.estimate]
        out += [c for m in self.markers for c in m.offset if c.estimate]
        return tuple(out)

    @property
    def param_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.params)

    @property
    def marker_names(self) -> tuple[str, ...]:
        return tuple(m.name for m in self.markers)

    @property
    def can_turn(self) -> bool:
        """Whether the model can face any way about the vertical (Z): a root rotation with a
        heading, or every segment on the origin turning about Z over a full turn or more (a
        pelvis ball joint whose first, yaw, angle is wide, as in hdm05_lower)."""
        rot = self.origin.rotation
        if rot is not None and "z" in rot.axes:
            return True
        top = [s for s in self.segments if s.parent == self.origin.name]
        return bool(top) and all(_turns_about_z(s.joint) for s in top)

    def segment_index(self, name: str) -> int:
        return [s.name for s in self.segments].index(name)


def _turns_about_z(j: Joint) -> bool:
    if j.type == "ball" and j.axes[:1] == "z":
        lo, hi = j.limits[0]
    elif j.type == "hinge" and j.axis is not None and abs(abs(j.axis[2]) - 1.0) < 1e-9:
        lo, hi = j.limits[0]
    else:
        return False
    return hi - lo >= 2 * math.pi - 1e-9


# ---------------------------------------------------------------------------- packaged models

STANDARD_MODELS = ("leg", "two_legs", "two_arms", "full_body")


# Old names of packaged models, still accepted with a warning: {old name: (new name, why)}.
MODEL_ALIASES = {
    "pig_lower": ("bts_davis_lower",
                  "it is the BTS/Davis marker set, not Plug-in Gait (plugin_gait_lower is)"),
    "upper_limb": ("vicon_upper_limb",
                   "it is the Vicon upper-limb marker set of the ezc3d test trial, not any arm"),
}
_WARNED: set = set()


def resolve_model_name(name: str) -> str:
    """The packaged model name ``name`` stands for: itself, or (with a one-line warning on
    stderr, once per process) the new name of a renamed model."""
    if name not in MODEL_ALIASES:
        return name
    new, why = MODEL_ALIASES[name]
    if name not in _WARNED:
        _WARNED.add(name)
        print(f"gamodel: warning: model {name!r} is deprecated: {why}; use {new!r}",
              file=sys.stderr)
    return new


def standard_model_path(name: str) -> Path:
    """Path of a packaged standard model YAML, e.g. ``standard_model_path("two_legs")``."""
    name = resolve_model_name(name)
    return Path(str(resources.files("gamodel") / "models" / f"{name}.yaml"))


def shipped_models() -> tuple[str, ...]:
    """Names of the packaged model files (no deprecated aliases)."""
    folder = resources.files("gamodel") / "models"
    return tuple(sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml")))


def available_models() -> tuple[str, ...]:
    """Names a packaged model is known by: the standard ones, the real marker sets and the
    deprecated aliases of renamed ones (:data:`MODEL_ALIASES`)."""
    return tuple(sorted(shipped_models() + tuple(MODEL_ALIASES)))


# ---------------------------------------------------------------------------- writing back

def with_params(model: Model, values: dict) -> Model:
    """A copy of ``model`` with estimated parameters replaced by ``values`` {param name: value}."""
    def upd(s: Scalar) -> Scalar:
        return dataclasses.replace(s, value=float(values[s.name])) if s.estimate and s.name in values else s
    segs = tuple(dataclasses.replace(s, length=upd(s.length)) for s in model.segments)
    marks = tuple(dataclasses.replace(m, offset=tuple(upd(c) for c in m.offset)) for m in model.markers)
    return dataclasses.replace(model, segments=segs, markers=marks)


def to_dict(model: Model) -> dict:
    """Plain data that :func:`parse_model` turns back into an equal model."""
    return {
        "name": model.name, "description": model.description,
        "measurement_noise": model.measurement_noise,
        "origin": _origin_dict(model.origin),
        "segments": [_segment_dict(s, model.origin.name) for s in model.segments],
        "markers": [_marker_dict(m) for m in model.markers],
    }


def _origin_dict(o: Origin) -> dict:
    out = {"name": o.name, "position": list(o.position), "noise": o.noise}
    if o.rotation is not None:
        r = o.rotation
        out["rotation"] = {"axes": r.axes, "names": list(r.dof_names), "noise": list(r.noise),
                           "limits": [None if math.isinf(lo) else [math.degrees(lo), math.degrees(hi)]
                                      for lo, hi in r.limits]}
        if o.gauge:
            out["rotation"].update(gauge=list(o.gauge), gauge_sigma=math.degrees(o.gauge_sigma))
    return out


def _segment_dict(s: Segment, root: str) -> dict:
    j = s.joint
    joint = {"type": j.type, "names": list(j.dof_names), "noise": list(j.noise),
             "limits": [[math.degrees(lo), math.degrees(hi)] for lo, hi in j.limits]}
    if j.type == "ball":
        joint["order"] = j.axes
    elif j.type == "swing":
        joint["axes"] = j.axes
    elif j.type == "hinge":
        joint["axis"] = list(j.axis)
    length = {"value": s.length.value, "estimate": True} if s.length.estimate else s.length.value
    return {"name": s.name, "parent": "origin" if s.parent == root else s.parent, "length": length,
            "direction": list(s.direction), "radius": s.radius, "joint": joint}


def _marker_dict(m: Marker) -> dict:
    out = {"name": m.name, "segment": m.segment, "at": m.at, "offset": [c.value for c in m.offset]}
    if any(c.estimate for c in m.offset):
        out["estimate_offset"] = True
    if m.aliases:
        out["aliases"] = list(m.aliases)
    return out


def dump_model(model: Model) -> str:
    """YAML text of ``model`` (load_model reads it back to an equal model)."""
    header = f"# gamodel model {model.name!r}\n"
    return header + yaml.safe_dump(to_dict(model), sort_keys=False, allow_unicode=True, width=100)
