"""Fitting: least-squares fits of a generated model to 3D points or 2D detections, with joint
limits and subject parameters (:mod:`.fit`), on the bounded, sparse problems of :mod:`.lsq`.

May import: gamodel.errors, gamodel.io, gamodel.vision, gamodel.runtime.
"""
