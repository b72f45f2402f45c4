"""gamodel: marker-based multi-camera tracking of articulated bodies.

Limb chains are written as geometric-algebra rotor chains (YAML -> :mod:`gamodel.kinematics.spec`),
:mod:`codegen` emits closed-form measurement functions into ``generated/``, and the tracker
(:mod:`gamodel.track`) imports those modules.
"""

__version__ = "0.1.0"
