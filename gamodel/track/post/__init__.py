"""Post-processing of a run: its outputs and files (:mod:`.outputs`), refined marker positions
(:mod:`.refine`), and the refit of the subject with a second pass (:mod:`.refit`).

May import: gamodel.errors, gamodel.io, gamodel.vision, gamodel.runtime, gamodel.fitting,
gamodel.data, gamodel.track.filters, gamodel.track.startup, and (refit only) the tracker.
"""
