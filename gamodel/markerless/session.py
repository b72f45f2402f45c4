"""One markerless take from its files: the keypoints read for a model and calibration."""

from __future__ import annotations

from pathlib import Path

from gamodel.errors import InputError
from gamodel.markerless.frames import KeypointFrames, marker_index, match_cameras
from gamodel.markerless.layouts import keypoint_names
from gamodel.markerless.readers import read_keypoints


def load_frames(path, layout: str, module, cams) -> KeypointFrames:
    """The keypoints at ``path`` in ``layout`` as the tracker's detections for ``module``'s
    markers and the calibration's cameras ``cams``."""
    names = keypoint_names(layout)
    index = marker_index(names, module.MARKER_NAMES)
    if (index < 0).all():
        raise InputError(f"the model {module.MODEL_NAME} has none of the {layout} keypoints "
                         f"({', '.join(names[:3])}, ...) among its markers", key="--model")
    kps = read_keypoints(Path(path), names)
    if kps.n_frames == 0:
        raise InputError("holds no frame of keypoints", file=str(path))
    return KeypointFrames(kps, index, match_cameras(kps.cameras, cams, str(path)),
                          [c.name for c in cams])
