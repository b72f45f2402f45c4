"""Markerless input: 2D keypoints of pose estimators tracked with the generated kinematic models.

Owns the keypoint readers (OpenPose / Pose2Sim JSON folders, the long CSV, DeepLabCut CSV / HDF5:
:mod:`.readers`), the layouts (BODY_25, BODY_25B, COCO_17, HALPE_26: :mod:`.layouts`), the
keypoints as the tracker's labelled detections (:mod:`.frames`), the start-up from triangulated
keypoints (:mod:`.startup`), the tracker with the keypoint associator
(gamodel.track.association.keypoints) and the confidence-weighted EKF (:mod:`.tracking`), the
report's bone-length and reprojection figures (:mod:`.report`) and the simulated detector
(:mod:`.simulate`). docs/markerless.md.

May import (besides itself and gamodel.errors): io, kinematics, vision, runtime, fitting, data,
track (a layer beside gamodel.evaluation, below the commands).
"""
