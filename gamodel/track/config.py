"""A tracking run's configuration: one frozen, nested object, each value defined once.

::

    TrackerConfig
    |- filter:      FilterConfig       kind, n_particles, proposal, estimate, sd0
    |- motion:      MotionConfig       origin, origin_accel, soft_tissue_sd, soft_tissue_tau,
    |                                  soft_tissue_start
    |- association: AssociationConfig  B, n_best, gate_prob, ..., clutter_density, p_absent
    |- occlusion:   OcclusionConfig    pd0, marker_radius
    |- startup:     StartupConfig      window, fit_lengths, retry_frames, backfill,
    |                                  init: InitSettings (the initialiser's thresholds)
    |- loss:        LossConfig         frames, nis
    |- refit:       RefitSettings      span, n_frames, ... (gamodel.track.post.refit)
    |- outputs:     OutputsConfig      keep_samples, keep_covariances
    '- seed

Each section lives beside the part it configures (gamodel.track.filters.config,
gamodel.track.association.config, gamodel.track.startup.config, gamodel.track.post.config; the
tracker's own two here). The Python API, ``gamodel track --config FILE.toml`` (tables named like
the sections: ``[association]``, ``[startup.init]``) and the command-line flags all fill this
object: ``TrackerConfig().replace("association.clutter_density", 20)``, ``replace({...})`` for
several values, :meth:`TrackerConfig.from_toml` for a file. Every value is checked against its
field's type; an unknown key or a wrong type is an :class:`gamodel.errors.InputError` naming the
key path (and the file).
"""

from __future__ import annotations

import dataclasses
import functools
import types
import typing
from dataclasses import dataclass, field
from typing import Literal, Union

from gamodel.errors import InputError
from gamodel.track.association.config import AssociationConfig
from gamodel.track.filters.config import FilterConfig, MotionConfig
from gamodel.track.post.config import OutputsConfig, RefitSettings
from gamodel.track.startup.config import InitSettings, StartupConfig

_UNSET = object()


@dataclass(frozen=True)
class OcclusionConfig:
    """pd0: a marker's detection probability when nothing hides it; marker_radius: radius (m) of
    the marker balls, which hide the markers behind them (gamodel.track.occlusion; 0: only the
    model's rods hide markers, the paper's model)."""

    pd0: float = 0.95
    marker_radius: float = 0.007


@dataclass(frozen=True)
class LossConfig:
    """A track is lost after ``frames`` consecutive bad frames: frames without any assigned
    detection, with a median per-pair normalised innovation above ``nis`` (1.4 expected: chi^2
    with 2 dof; the median, so that one outlier in the gate does not make a frame bad), or
    whose health evidence says lost (gamodel.track.post.flags.trailing_lost)."""

    frames: int = 10
    nis: float = 12.0


@dataclass(frozen=True)
class TrackerConfig:
    """Settings of a tracking run (units: metres, radians, seconds, pixels); sections as in the
    module docstring, ``seed`` of the particle filter's random stream."""

    filter: FilterConfig = field(default_factory=FilterConfig)
    motion: MotionConfig = field(default_factory=MotionConfig)
    association: AssociationConfig = field(default_factory=AssociationConfig)
    occlusion: OcclusionConfig = field(default_factory=OcclusionConfig)
    startup: StartupConfig = field(default_factory=StartupConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    refit: RefitSettings = field(default_factory=RefitSettings)
    outputs: OutputsConfig = field(default_factory=OutputsConfig)
    seed: int = 0

    def __post_init__(self):
        for name, cls in _hints(type(self)).items():
            if dataclasses.is_dataclass(cls) and not isinstance(getattr(self, name), cls):
                raise TypeError(f"TrackerConfig.{name} must be a {cls.__name__} (got "
                                f"{getattr(self, name)!r}); change one value with "
                                f"TrackerConfig().replace(\"{name}.<key>\", value)")

    def replace(self, changes, value=_UNSET, /) -> "TrackerConfig":
        """A copy with changed values: ``replace("loss.frames", 8)`` or
        ``replace({"loss.frames": 8, "filter": {"kind": "pf"}})`` (dotted key paths and/or
        nested tables). Raises InputError on an unknown key or a wrong type."""
        if isinstance(changes, str):
            changes = {changes: value}
        out = self
        for path, val in changes.items():  # in order: a later change wins
            for name in reversed(path.split(".")):
                val = {name: val}
            out = merged(out, val)
        return out

    def get(self, path: str):
        """The value at a dotted key path, e.g. ``get("association.clutter_density")``."""
        return functools.reduce(getattr, path.split("."), self)

    def to_dict(self) -> dict:
        """Nested plain dict of every value (report.json's ``config``)."""
        return dataclasses.asdict(self)

    @classmethod
    def from_toml(cls, path, base: "TrackerConfig | None" = None) -> "TrackerConfig":
        """``base`` (default: the defaults) with the values of a TOML file."""
        return merged(base or cls(), read_toml(path), file=str(path))


def read_toml(path) -> dict:
    """The tables of a TOML file; InputError (one line, with the line number where known; an
    array nested 20,000 deep too: :func:`gamodel.io.safeload.read_toml`)."""
    from gamodel.io.safeload import read_toml as _read
    return _read(path, "the file")[1]


def merged(obj, tree: dict, file: str | None = None, prefix: str = ""):
    """The frozen dataclass ``obj`` with the values of the nested dict ``tree``, each checked
    against its field's type (a nested section takes a dict or an instance)."""
    hints = _hints(type(obj))
    changes = {}
    for key, value in tree.items():
        path = prefix + key
        if key not in hints:
            raise InputError(f"is not a setting (expected one of {', '.join(hints)})",
                             file=file, key=path)
        hint = hints[key]
        if dataclasses.is_dataclass(hint) and isinstance(value, dict):
            value = merged(getattr(obj, key), value, file, path + ".")
        elif dataclasses.is_dataclass(hint) and not isinstance(value, hint):
            raise InputError(f"must be a table of {hint.__name__} settings (got {value!r})",
                             file=file, key=path)
        elif not dataclasses.is_dataclass(hint):
            value = _checked(value, hint, file, path)
        changes[key] = value
    return dataclasses.replace(obj, **changes)


@functools.cache
def _hints(cls) -> dict:
    """Field name -> resolved type of a dataclass, in field order."""
    hints = typing.get_type_hints(cls)
    return {f.name: hints[f.name] for f in dataclasses.fields(cls)}


class _Wrong(Exception):
    """A value does not fit a type; the argument says what was expected."""


def _checked(value, hint, file, path):
    try:
        return _convert(value, hint)
    except _Wrong as err:
        raise InputError(f"must be {err.args[0]} (got {value!r})", file=file, key=path) from None


_SCALARS = {bool: "true or false", int: "an integer", float: "a number", str: "a string"}
_PLURAL = {int: "integers", float: "numbers", str: "strings"}


def _convert(value, hint):
    """``value`` as type ``hint`` (bool, int, float, str, Literal, X | None, tuple[...]);
    raises _Wrong(what was expected)."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin is Literal:
        if isinstance(value, str) and value in args:
            return value
        raise _Wrong("one of " + ", ".join(map(repr, args)))
    if origin in (Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        return _convert(value, next(a for a in args if a is not type(None)))
    if origin is tuple:
        if not isinstance(value, (list, tuple)) or len(value) != len(args):
            raise _Wrong(f"an array of {len(args)} {_PLURAL.get(args[0], 'values')}")
        return tuple(_convert(v, a) for v, a in zip(value, args))
    numeric = hint is float and isinstance(value, int)
    if isinstance(value, bool) != (hint is bool) or not (isinstance(value, hint) or numeric):
        raise _Wrong(_SCALARS.get(hint, getattr(hint, "__name__", str(hint))))
    return float(value) if hint is float else value


__all__ = ["AssociationConfig", "FilterConfig", "InitSettings", "LossConfig", "MotionConfig",
           "OcclusionConfig", "OutputsConfig", "RefitSettings", "StartupConfig", "TrackerConfig",
           "merged", "read_toml"]
