"""YAML limb model -> frozen, validated :class:`Model`.

The format is documented in docs/models.md. Loading never constructs Python objects from YAML
tags (safe loading only), and every problem is reported as a one-line :class:`ModelError`
naming the file, line and key path.
"""

from __future__ import annotations

from dataclasses import dataclass, field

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
