"""The limb model as frozen data (:class:`Model`: origin, segments, joints, markers, parameters),
the packaged models, and writing a model back to YAML. Reading and validating YAML is
:mod:`gamodel.kinematics.parse`; the format is documented in docs/models.md.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import yaml


JOINT_DOF = {"ball": 3, "swing": 2, "hinge": 1, "fixed": 0}


@dataclass(frozen=True)
class Scalar:
    """A length or offset component: a baked constant, or a runtime parameter when ``estimate``."""

    value: float
    estimate: bool = False
    name: str = ""  # parameter name when estimated, e.g. "thigh.length"


@dataclass(frozen=True)
class Joint:
    type: str  # ball | swing | hinge | fixed
    axes: str = ""  # ball: Euler order, e.g. "yxz"; swing: two axes, e.g. "xz"; else ""
    axis: tuple[float, float, float] | None = None  # hinge axis (unit, parent frame)
    dof_names: tuple[str, ...] = ()
    limits: tuple[tuple[float, float], ...] = ()  # radians, one (min, max) per DOF
    noise: tuple[float, ...] = ()  # angular acceleration std, rad/s^2, one per DOF

    @property
    def dof(self) -> int:
        return JOINT_DOF[self.type]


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


@dataclass(frozen=True)
class Origin:
    name: str = "a"
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)  # typical start, metres
    noise: float = 1.0  # random-walk std, m / sqrt(s)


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
        for seg in self.segments:
            names.extend(seg.joint.dof_names)
        return tuple(names)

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

    def segment_index(self, name: str) -> int:
        return [s.name for s in self.segments].index(name)


# ---------------------------------------------------------------------------- packaged models

STANDARD_MODELS = ("leg", "two_legs", "two_arms", "full_body")


def standard_model_path(name: str) -> Path:
    """Path of a packaged standard model YAML, e.g. ``standard_model_path("two_legs")``."""
    return Path(str(resources.files("gamodel") / "models" / f"{name}.yaml"))


def available_models() -> tuple[str, ...]:
    """Names of the packaged models (the standard ones and the real marker sets)."""
    folder = resources.files("gamodel") / "models"
    return tuple(sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml")))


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
        "origin": {"name": model.origin.name, "position": list(model.origin.position),
                   "noise": model.origin.noise},
        "segments": [_segment_dict(s, model.origin.name) for s in model.segments],
        "markers": [_marker_dict(m) for m in model.markers],
    }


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
    return out


def dump_model(model: Model) -> str:
    """YAML text of ``model`` (load_model reads it back to an equal model)."""
    header = f"# gamodel model {model.name!r}\n"
    return header + yaml.safe_dump(to_dict(model), sort_keys=False, allow_unicode=True, width=100)
