"""Figures of a tracking run (PNG, matplotlib Agg): :func:`plot_run` draws the full set.

Every figure function takes a :class:`RunData` (from :func:`load_run` or :func:`from_memory`)
and an output path, writes one PNG atomically, returns the path, and raises
:class:`gamodel.errors.InputError` when the run lacks what the figure needs.
"""

from __future__ import annotations

from pathlib import Path

from gamodel.errors import InputError
from gamodel.evaluation.plots.data import RunData, from_memory, load_run
from gamodel.evaluation.plots.samples import pf_histograms
from gamodel.evaluation.plots.series import (coverage_timeline, error_over_time, health_timeline,
                                             marker_trajectories)
from gamodel.evaluation.plots.stick import model_figure, stick_figure
from gamodel.evaluation.plots.views import camera_frame, detection_probability_figure

__all__ = ["RunData", "load_run", "from_memory", "plot_run", "stick_figure", "model_figure",
           "marker_trajectories", "error_over_time", "coverage_timeline", "health_timeline",
           "camera_frame",
           "detection_probability_figure", "pf_histograms", "FIGURES"]

# file name -> (title used by the HTML report, what the figure needs)
FIGURES = {
    "stick_figure.png": "Tracked stick figure (the paper's Figs. 3-5a)",
    "markers_xyz.png": "Marker positions over time, tracked vs truth",
    "error.png": "Tracking error over time",
    "coverage.png": "Coverage per marker and cameras used",
    "health.png": "Per-frame health: markers with a detection, normalised innovation",
    "detection_probability.png": "Predicted probability of detection (the paper's Fig. 2)",
    "pf_samples.png": "Particle-filter samples of one limb (the paper's Fig. 5b)",
}


def _figure_jobs(data: RunData, camera, frame, limb, window=None):
    jobs = [("stick_figure.png", lambda p: stick_figure(data, p, window=window)),
            ("markers_xyz.png", lambda p: marker_trajectories(data, p)),
            ("coverage.png", lambda p: coverage_timeline(data, p))]
    if data.truth is not None:
        jobs.append(("error.png", lambda p: error_over_time(data, p)))
    if data.assign is not None:
        jobs.append(("health.png", lambda p: health_timeline(data, p)))
    if data.cams is not None and data.q is not None:
        jobs.append(("detection_probability.png",
                     lambda p: detection_probability_figure(data, p, camera, frame)))
    if data.cams is not None and data.detections is not None and data.q is not None:
        cams = range(len(data.cams)) if camera is None else [camera]
        for m in cams:
            name = data.cams[m].name if isinstance(m, int) else str(m)
            jobs.append((f"camera_{name}.png", lambda p, m=m: camera_frame(data, p, m, frame)))
    if data.samples:
        jobs.append(("pf_samples.png", lambda p: pf_histograms(data, p, limb, frame)))
    return jobs


def plot_run(data: RunData, out_dir, camera=None, frame=None, limb=None, window=None) -> list:
    """Draw every figure the run has the inputs for into ``out_dir`` (must exist); returns
    the written paths in a fixed order. ``camera`` (index or name), ``frame`` and ``limb``
    choose what the per-camera, P_D and particle figures show, ``window`` (start, stop) s the
    stick figure's times (None = a sensible default)."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise InputError("figure folder does not exist", file=str(out_dir))
    from gamodel.io import progress
    jobs = _figure_jobs(data, camera, frame, limb, window)
    return [fn(out_dir / name) for name, fn in progress.frames(jobs, "drawing figures", "figure")]


def figure_title(name: str) -> str:
    """Human title of a figure file written by :func:`plot_run`."""
    if name.startswith("camera_"):
        return f"Camera {name[7:-4]}: one frame with gates and the chosen association"
    return FIGURES.get(name, name)
