"""Evaluation: what a run is worth and how it looks. Owns the metrics against truth
(:mod:`.evaluate`), the HTML report (:mod:`.report`) and the figures (:mod:`.plots`).

May import: gamodel.errors, gamodel.io, gamodel.kinematics, gamodel.vision, gamodel.runtime,
gamodel.data, gamodel.track (its gating and occlusion, for the figures that draw them).
"""
