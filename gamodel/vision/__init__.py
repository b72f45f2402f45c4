"""Vision: cameras and image geometry, model-free. Owns the camera model and calibration files
(:mod:`.camera`), pinhole projection with distortion and its Jacobian (:mod:`.projection`),
multi-view triangulation and epipolar geometry (:mod:`.triangulate`), and sight-line geometry
against rods and marker balls (:mod:`.geometry`).

May import: gamodel.errors, gamodel.io.
"""
