"""gamodel: marker-based multi-camera tracking of articulated bodies.

In Python: ``run = gamodel.track(detections, calib, model="two_legs", fps=100)`` (docs/api.md).

Limb chains are written as geometric-algebra rotor chains (YAML -> :mod:`gamodel.kinematics.spec`),
:mod:`codegen` emits closed-form measurement functions into ``generated/``, and the tracker
(:mod:`gamodel.track`) imports those modules.
"""

import importlib

__version__ = "0.1.0"

__all__ = ["Run", "api", "track"]


def __getattr__(name):
    """``gamodel.Run`` and ``gamodel.api`` on first use (``import gamodel`` stays light for
    the command line); ``gamodel.track`` is the tracker's package, callable as
    :func:`gamodel.api.track`."""
    if name == "track":
        return importlib.import_module("gamodel.track")
    if name in ("Run", "api"):  # by name: a from-import would ask this very function again
        api = importlib.import_module("gamodel.api")
        return api if name == "api" else api.Run
    raise AttributeError(f"module 'gamodel' has no attribute {name!r}")
