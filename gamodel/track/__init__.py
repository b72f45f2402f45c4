"""Tracking: one subject through unlabeled detections. The parts, each behind a small interface
(:mod:`.interfaces`, typing Protocols) and swappable, composed by the thin frame loop of
:mod:`.tracker`:

- :mod:`.association`: costs, gating, per-marker tables, Murty k-best, 3D clutter, hypotheses;
- :mod:`.occlusion`: the detection probabilities P_D (rods and marker balls);
- :mod:`.filters`: the process model, EKF and RTS smoother, particle filter, the stage interface;
- :mod:`.startup`: initialisation from a window, labelling, backfilling before a start;
- :mod:`.post`: outputs of a run, refinement, the refit and second pass.

May import: gamodel.errors, gamodel.io, gamodel.vision, gamodel.runtime, gamodel.fitting,
gamodel.data (writing recordings). Inside: association, occlusion and filters import no other
part; startup may import filters; post may import filters and startup; the tracker all of them.
"""
