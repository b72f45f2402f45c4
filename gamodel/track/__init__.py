"""Tracking: one subject through unlabeled detections. The parts, each behind a small interface
(:mod:`.interfaces`, typing Protocols) and swappable, composed by :class:`.tracker.Tracker`
(one frame: predict, P_D, associate, update) and the frame loop of :mod:`.runstate` (loss,
probation, re-initialisation, backfilling), configured by one frozen :mod:`.config`:

- :mod:`.association`: costs, gating, per-marker tables, Murty k-best, 3D clutter, hypotheses;
- :mod:`.occlusion`: the detection probabilities P_D (rods and marker balls);
- :mod:`.filters`: the process model, the EKF, the RTS smoother, the particle filter, the stage
  interface they share;
- :mod:`.startup`: initialisation from a window, labelling, backfilling before a start;
- :mod:`.post`: outputs of a run, refinement, the refit and second pass.

May import: gamodel.errors, gamodel.io, gamodel.vision, gamodel.runtime, gamodel.fitting,
gamodel.data (writing recordings). Inside: association, occlusion and filters import no other
part; startup may import filters; post may import filters and startup; the tracker all of them.

The package is callable: ``gamodel.track(detections, calib, model=..., fps=...)`` is the
one-call API, :func:`gamodel.api.track`, which sits above every layer and is looked up by name
when called (this package never imports it).
"""

import importlib
import sys
import types


class _CallableModule(types.ModuleType):
    """This package, callable as gamodel.api.track."""

    def __call__(self, *args, **kwargs):
        return importlib.import_module("gamodel.api").track(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
