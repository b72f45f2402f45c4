"""Start-up: a pose, velocity and subject from a window of unlabeled detections (:mod:`.init`,
:mod:`.labelling`, :mod:`.window`), and backfilling the frames before a start (:mod:`.backfill`).

May import: gamodel.errors, gamodel.vision, gamodel.runtime, gamodel.fitting, gamodel.track.filters.
"""
