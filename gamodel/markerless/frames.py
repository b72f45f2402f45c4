"""Keypoints as the tracker's per-frame detections, their labels kept beside the pixels.

The frame loop and the outputs handle each camera's detections as a (Q, 2) pixel array; a
:class:`LabelledPoints` is such an array (a numpy subclass, so every existing consumer works
unchanged) that also carries, per row, the keypoint's marker index ``kp``, the detected person
``person`` and the detector confidence ``conf``, which the keypoint associator, start-up and the
confidence-weighted update read. Only keypoints that were detected become rows.
"""

from __future__ import annotations

import numpy as np

from gamodel.errors import InputError


class LabelledPoints(np.ndarray):
    """(Q, 2) pixels with per-row ``kp`` (marker index), ``person`` and ``conf`` (Q,)."""

    kp: np.ndarray
    person: np.ndarray
    conf: np.ndarray

    @classmethod
    def make(cls, uv, kp, person, conf) -> LabelledPoints:
        out = np.ascontiguousarray(uv, dtype=float).reshape(-1, 2).view(cls)
        out.kp = np.asarray(kp, dtype=np.intp)
        out.person, out.conf = np.asarray(person, dtype=np.intp), np.asarray(conf, dtype=float)
        return out

    def __array_finalize__(self, obj):
        # a slice or copy of the table is plain pixels: the labels are only the whole table's
        empty = np.zeros(0, dtype=np.intp)
        self.kp, self.person, self.conf = empty, empty, np.zeros(0)


def label_table(cameras) -> dict:
    """Normalised camera name (lower case, letters and digits only) -> index."""
    return {"".join(ch for ch in str(c).lower() if ch.isalnum()): i for i, c in enumerate(cameras)}


def match_cameras(kp_cameras, cams, source: str) -> list[int]:
    """For every calibration camera, the keypoint camera it is: by name (``cam01_json`` is
    ``cam_01``), else by order when the counts agree (Pose2Sim's own rule)."""
    table = label_table(kp_cameras)
    names = ["".join(ch for ch in c.name.lower() if ch.isalnum()) for c in cams]
    if all(n in table for n in names):
        return [table[n] for n in names]
    if len(kp_cameras) == len(cams):
        return list(range(len(cams)))
    raise InputError(f"has cameras {', '.join(kp_cameras)}; the calibration has "
                     f"{', '.join(c.name for c in cams)} (matched by name or, with as many, by "
                     "order)", file=source)


class KeypointFrames:
    """The tracker's view of a Keypoints table (gamodel.markerless.readers): ``per_camera(k)``
    frame k's LabelledPoints per calibration camera, with keypoints reordered to the model's
    markers (``marker_index[j]``: the model marker of layout keypoint j, -1 if none)."""

    def __init__(self, kps, marker_index, camera_order, cameras=None):
        self.kps, self.n_frames = kps, kps.n_frames
        self.marker_index = np.asarray(marker_index, dtype=np.intp)
        self.camera_order = list(camera_order)
        self.cameras = tuple(cameras) if cameras is not None else tuple(
            kps.cameras[m] for m in self.camera_order)
        self._cache: dict = {}
        self._rows = None

    def _table(self):
        """(frame, camera, uv) of every row, sorted by frame then camera, each camera's rows in
        per_camera's order (the layout of gamodel.io.Detections, which the outputs and the
        camera-event checks read)."""
        if self._rows is None:
            frame, cam, uv = [], [], []
            for k in range(self.n_frames):
                for m, d in enumerate(self.per_camera(k)):
                    frame.append(np.full(len(d), k))
                    cam.append(np.full(len(d), m))
                    uv.append(np.asarray(d))
            self._rows = tuple(np.concatenate(x) if x else np.zeros(0) for x in (frame, cam, uv))
        return self._rows

    frame = property(lambda self: self._table()[0].astype(np.int64))
    camera = property(lambda self: self._table()[1].astype(np.int64))
    uv = property(lambda self: self._table()[2].reshape(-1, 2))

    def per_camera(self, k: int) -> list:
        if k not in self._cache:
            self._cache[k] = [self._camera(k, m) for m in self.camera_order]
        return self._cache[k]

    __getitem__ = per_camera

    def __len__(self) -> int:
        return self.n_frames

    def _camera(self, k: int, m: int) -> LabelledPoints:
        conf = self.kps.conf[k, m]                       # (P, N)
        ok = (conf > 0) & (self.marker_index >= 0)[None, :]
        person, j = np.nonzero(ok)
        return LabelledPoints.make(self.kps.uv[k, m][person, j], self.marker_index[j], person,
                                   conf[person, j])


def marker_index(layout_names, marker_names) -> np.ndarray:
    """(N_layout,) model marker index of every layout keypoint (-1: not in the model)."""
    where = {n: i for i, n in enumerate(marker_names)}
    return np.array([where.get(n, -1) for n in layout_names], dtype=np.intp)
