"""Filters: the process model (:mod:`.dynamics`), the EKF and RTS smoother (:mod:`.ekf`), the
particle filter (:mod:`.pf`), and the stage interface the tracker drives (:mod:`.stage`).

May import: gamodel.errors, gamodel.vision, gamodel.runtime, and nothing else of gamodel.track.
"""
