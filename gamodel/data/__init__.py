"""Data: where detections come from. Owns recordings (:mod:`.recording`: C3D, TRC), rendering a
recording into cameras (:mod:`.render`), the simulator (:mod:`.sim`: motions and detections),
and the labelled-oracle triangulation (:mod:`.oracle`) that evaluations compare against.

May import: gamodel.errors, gamodel.io, gamodel.kinematics, gamodel.vision, gamodel.runtime.
"""
