"""Run results: the per-frame histories of a tracking run and the run folder files.

``Recorder`` preallocates the histories; ``TrackResult`` is what ``Tracker.run`` returns;
``write_run`` writes markers.csv, state.csv, associations.csv and report.json (docs/formats.md)
through gamodel.io (atomic files inside an atomic run folder).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

TRACKED, LOST, REINIT = 0, 1, 2


@dataclass
class TrackResult:
    """frames (T,), x (T, n_x) and std (T, n_x) (NaN when lost), assign (T, M, N) detection
    index or -1, status (T,) TRACKED / LOST / REINIT, nis (T,) mean per-pair normalised
    innovation, p (N_PARAM,) subject parameters, reinit_frames, timings (seconds per stage)."""

    frames: np.ndarray
    x: np.ndarray
    std: np.ndarray
    assign: np.ndarray
    status: np.ndarray
    nis: np.ndarray
    p: np.ndarray
    reinit_frames: list = field(default_factory=list)
    timings: dict = field(default_factory=dict)
    init_info: list = field(default_factory=list)
    covariances: dict | None = None  # {"P": (T,n,n), "x_pred": (T,n), "P_pred": (T,n,n)}
    samples: list | None = None



class Recorder:
    """Preallocated per-frame histories of a run."""

    def __init__(self, T: int, n_x: int, M: int, N: int, keep_cov: bool):
        self.x = np.full((T, n_x), np.nan)
        self.std = np.full((T, n_x), np.nan)
        self.assign = np.full((T, M, N), -1, dtype=np.int32)
        self.status = np.full(T, LOST, dtype=np.int8)
        self.nis = np.full(T, np.nan)
        self.reinit, self.init_info = [], []
        self.cov = ({"P": np.full((T, n_x, n_x), np.nan), "x_pred": np.full((T, n_x), np.nan),
                     "P_pred": np.full((T, n_x, n_x), np.nan)} if keep_cov else None)

    def frame(self, k: int, tracker, assign, nis) -> None:
        st = tracker.stage
        self.x[k], self.std[k] = st.x, st.std
        self.assign[k], self.nis[k] = assign, nis
        if self.status[k] != REINIT:
            self.status[k] = TRACKED
        if self.cov is not None:
            self.cov["P"][k] = st.P
            self.cov["x_pred"][k], self.cov["P_pred"][k] = st.x_pred, st.P_pred

    def result(self, tracker, wall: float) -> TrackResult:
        tm = dict(tracker.timings)
        tm["total"] = wall
        T = len(self.x)
        tm["frames_per_second"] = T / wall if wall > 0 else float("inf")
        samples = getattr(tracker.stage, "samples", None)
        return TrackResult(np.arange(T), self.x, self.std, self.assign, self.status, self.nis,
                           tracker.p.copy(), self.reinit, tm, self.init_info, self.cov, samples)


