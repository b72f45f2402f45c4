"""Filters: the process model (:mod:`.dynamics`), the stage interface and the helpers both filters
share (:mod:`.stage`), the EKF (:mod:`.ekf`), the RTS smoother (:mod:`.rts`), the particle filter
(:mod:`.pf`), and their settings (:mod:`.config`).

May import: gamodel.errors, gamodel.vision, gamodel.runtime, and nothing else of gamodel.track.
"""
