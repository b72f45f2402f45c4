"""The one-call Python API: ``run = gamodel.track(detections, calib, model="two_legs", fps=100)``.

:func:`track` runs exactly what ``gamodel track`` runs (the same code,
gamodel.api.engine.track_in_memory, from the same defaults: the automatic start-up, two
passes with a refit of the subject, ...; every flag of the command is a keyword, ``refit_span=0`` for one pass) and returns
a :class:`Run`: the markers, states, associations and per-frame health as pandas DataFrames
(numpy arrays too, without pandas), the fitted subject, report.json's content, and
``run.save(dir)``, ``run.to_trc(path)``, ``run.to_c3d(path)``, ``run.plot(dir)``. Inputs are
file paths or in memory: detections as a gamodel.io.Detections or a table (a DataFrame, a dict
of arrays) with columns frame, camera, u, v; the calibration as a list of gamodel.vision.camera.
Camera.

The command is a thin layer over this package: ``gamodel track`` parses its flags, calls
:func:`track_parsed` and saves the :class:`Run` (gamodel.commands.track).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gamodel.errors import InputError

# what the API sets from its own arguments, not from **options
_OWN = ("model", "calib", "detections", "fps", "out", "overwrite", "export", "export_up")


def track(detections=None, calib=None, model=None, fps: float | None = None,
          **options) -> "Run":
    """Track a take as ``gamodel track`` does and return its :class:`Run` (nothing is written).

    detections: detections.csv path, gamodel.io.Detections, or a table with columns frame,
    camera (name or index), u, v; or none, with ``keypoints=`` a pose estimator's keypoints (an
    OpenPose / Pose2Sim JSON folder, a long CSV, DeepLabCut files) and ``layout=`` their layout
    (``"body_25b"``, ...; docs/markerless.md); calib: calibration TOML (or Qualisys .qca.txt)
    path or a list of Camera; model: a packaged model name, a model .yaml or a generated .py
    (default two_legs, or the layout's keypoint model); fps: frames per second; options:
    ``gamodel track``'s flags as keywords (``filter="pf"``, ``soft_tissue=3``,
    ``refit_span=0``, ``smooth=True``, ``config="tracker.toml"``, ``init_state=...``,
    ``quiet=True``: no progress bars). A poor fit (report["health"]["warnings"]) is also a
    UserWarning."""
    import warnings

    from gamodel.io import progress

    if fps is None:
        raise InputError("is required: the frames per second of the take", key="fps")
    if calib is None:
        raise InputError("is required: a calibration TOML path or a list of Camera", key="calib")
    keypoints = options.get("keypoints") is not None
    if keypoints == (detections is not None):
        raise InputError("give either detections or keypoints= (with layout=)", key="detections")
    args = track_args(model if model is not None or keypoints else "two_legs", fps, options)
    cams = _cameras(calib, args)
    det = None if keypoints else _detections(detections, cams, args)  # keypoints: read there
    with progress.quieted(bool(args.quiet)):
        run = track_parsed(args, cams, det)
    for text in run.report["health"]["warnings"]:  # what gamodel track prints
        warnings.warn(f"gamodel.track: {text}", UserWarning, stacklevel=2)
    return run


def track_parsed(args: argparse.Namespace, cams=None, det=None) -> "Run":
    """The take of ``gamodel track``'s parsed arguments ``args``, tracked in memory: what the
    command runs (then ``Run.save`` and its summary) and what :func:`track` runs after turning
    its arguments into the same namespace. ``cams`` (list of Camera) and ``det``
    (gamodel.io.Detections) replace reading --calib and --detections when given."""
    from gamodel.api.engine import track_in_memory
    return Run(track_in_memory(args, cams, det))


def _track_parser() -> argparse.ArgumentParser:
    from gamodel.commands import track as command
    sub = argparse.ArgumentParser().add_subparsers()
    command.add_parser(sub)
    return sub.choices["track"]


def track_args(model, fps: float, options: dict) -> argparse.Namespace:
    """The parsed arguments ``gamodel track`` would have: every default of its parser, then
    ``model``, ``fps`` and the options (checked against the flags' names and choices)."""
    actions = {a.dest: a for a in _track_parser()._actions if a.dest != "help"}
    args = argparse.Namespace(**{d: a.default for d, a in actions.items()})
    args.model = None if model is None else str(model)
    args.fps, args.calib, args.detections = float(fps), None, None
    for key, value in options.items():
        a = actions.get(key)
        if a is None or key in _OWN:
            known = ", ".join(sorted(set(actions) - set(_OWN)))
            raise InputError(f"is not an option of gamodel.track (options: {known})", key=key)
        if a.choices is not None and value not in a.choices:
            raise InputError(f"must be one of {', '.join(map(str, a.choices))} (got {value!r})",
                             key=key)
        setattr(args, key, Path(value) if a.type is Path and value is not None else value)
    return args


def _cameras(calib, args) -> list:
    from gamodel.commands.track_inputs import load_cameras
    if isinstance(calib, (str, Path)):
        args.calib = Path(calib)
        if not args.calib.is_file():
            raise InputError("file not found", file=str(calib))
        return load_cameras(args.calib)
    return list(calib)


def _detections(detections, cams, args):
    """gamodel.io.Detections from a path, a Detections or a frame/camera/u/v table."""
    from gamodel import io
    names = [c.name for c in cams]
    if isinstance(detections, (str, Path)):
        args.detections = Path(detections)
        if not args.detections.is_file():
            raise InputError("file not found", file=str(detections))
        return io.read_detections(args.detections, cameras=names)
    if isinstance(detections, io.Detections):
        return detections
    try:
        uv = np.column_stack([np.asarray(detections["u"]), np.asarray(detections["v"])])
        return io.Detections.from_arrays(np.asarray(detections["frame"]),
                                         np.asarray(detections["camera"]), uv, names)
    except (KeyError, ValueError, TypeError, IndexError) as err:
        raise InputError(f"must be a path, a Detections or a table with columns frame, camera, "
                         f"u, v ({err})", key="detections") from None


def _pandas():
    try:
        import pandas
    except ImportError:
        raise ImportError("Run's tables are pandas DataFrames: pip install pandas (or use "
                          "the numpy arrays: run.xyz, run.result)") from None
    return pandas


@dataclass
class Run:
    """A tracked take (from :func:`track`). ``take``: gamodel.api.engine.Tracked."""

    take: object
    _refined: object = field(default=None, repr=False)

    @property
    def report(self) -> dict:
        """report.json's content (settings, subject, health, timings, refit)."""
        return self.take.report

    @property
    def result(self):
        """The final pass's gamodel.track.post.outputs.TrackResult (numpy arrays)."""
        return self.take.result

    @property
    def marker_names(self) -> tuple:
        return tuple(self.take.module.MARKER_NAMES)

    @property
    def subject(self) -> dict:
        """The fitted subject: parameter name (``<segment>.length``, ``<marker>.offset_x``) ->
        metres."""
        return dict(zip(self.take.module.PARAM_NAMES, self.result.p.tolist()))

    @property
    def xyz(self) -> np.ndarray:
        """(T, N, 3) metres, the model's markers (markers.csv); NaN where lost."""
        from gamodel.track.post.outputs import marker_positions
        return marker_positions(self.take.module, self.result)

    @property
    def refined_xyz(self) -> np.ndarray:
        """(T, N, 3) metres, the refined markers (markers_refined.csv)."""
        if self._refined is None:
            from gamodel.track.post.outputs import refined_markers
            t = self.take
            self._refined = refined_markers(t.module, t.result, t.det, t.cams, self.xyz)
        return self._refined.xyz

    def _long(self, xyz: np.ndarray):
        frames = np.repeat(self.result.frames, len(self.marker_names))
        names = np.tile(np.array(self.marker_names, dtype=object), len(self.result.frames))
        flat = xyz.reshape(-1, 3)
        return _pandas().DataFrame({"frame": frames, "marker": names, "x": flat[:, 0],
                                    "y": flat[:, 1], "z": flat[:, 2]})

    @property
    def markers(self):
        """DataFrame frame, marker, x, y, z (metres), one row per frame and marker."""
        return self._long(self.xyz)

    @property
    def markers_refined(self):
        """DataFrame of the refined markers, as :attr:`markers`."""
        return self._long(self.refined_xyz)

    @property
    def states(self):
        """DataFrame indexed by frame: the states, their rates ``<name>_dot`` and ``<name>_std``
        (state.csv's columns)."""
        from gamodel.track.post.outputs import state_columns
        names, idx = state_columns(self.take.module, self.take.tracker.pm)
        data = dict(zip(names, self.result.x[:, idx].T))
        data.update(zip([f"{n}_std" for n in names], self.result.std[:, idx].T))
        return _pandas().DataFrame(data, index=_pandas().Index(self.result.frames, name="frame"))

    @property
    def associations(self):
        """DataFrame frame, camera, det_index, marker ('' = not assigned): associations.csv."""
        from gamodel.track.post.outputs import association_rows
        t = self.take
        frame, cams, det, marker = association_rows(t.result, t.det, [c.name for c in t.cams],
                                                    self.marker_names)
        return _pandas().DataFrame({"frame": frame, "camera": cams, "det_index": det,
                                    "marker": marker})

    @property
    def health(self):
        """DataFrame indexed by frame: status (tracked / lost / reinit / backfilled /
        uncertain), health (tracked / uncertain / lost, markers.csv's column), nis,
        markers_seen, views (gamodel.track.post.health), cameras (the dark cameras and
        false-alarm bursts covering the frame, "" when none: gamodel.track.post.cameras)."""
        from gamodel.track.post import cameras, health, outputs
        h = health.per_frame(self.result)
        status = np.array(outputs.STATUS_NAMES, dtype=object)[h["status"]]
        data = {"status": status, "health": outputs.health_words(h["status"]),
                **{k: h[k] for k in ("nis", "markers_seen", "views")},
                "cameras": cameras.per_frame(self.report["health"].get("cameras", []), h["frame"])}
        return _pandas().DataFrame(data, index=_pandas().Index(h["frame"], name="frame"))

    def save(self, folder, overwrite: bool = False, exports=(), up: str = "z") -> Path:
        """Write the run folder ``gamodel track`` writes (atomically); ``exports``: "trc",
        "c3d"; ``up``: the exported files' up axis."""
        from gamodel.api.engine import save_run
        save_run(self.take, folder, overwrite, tuple(exports), up)
        return Path(folder)

    def _recording(self, refined: bool):
        from gamodel.data.recording import from_markers
        xyz = self.refined_xyz if refined else self.xyz
        return from_markers(self.result.frames, self.marker_names, xyz, self.take.fps)

    def to_trc(self, path, refined: bool = False, up: str = "z") -> Path:
        """The markers (or the refined ones) as an OpenSim TRC in mm (``up="y"``: Y up)."""
        from gamodel.data.recording import write_trc
        write_trc(path, self._recording(refined), up)
        return Path(path)

    def to_c3d(self, path, refined: bool = False, up: str = "z") -> Path:
        """The markers (or the refined ones) as a C3D in mm, gaps with residual -1."""
        from gamodel.data.recording import write_c3d
        write_c3d(path, self._recording(refined), up)
        return Path(path)

    def plot(self, folder=None, truth=None) -> list:
        """The figures of ``gamodel plot`` (PNG) into ``folder`` (default: a new temporary
        folder); truth: a gamodel.data.sim SimCase to draw and score against. Returns the
        paths."""
        import tempfile

        from gamodel.evaluation import plots
        t = self.take
        folder = Path(folder) if folder is not None else Path(tempfile.mkdtemp(prefix="gamodel-"))
        folder.mkdir(parents=True, exist_ok=True)
        data = plots.from_memory(t.module, t.fps, t.result, truth, None, t.report, t.tracker.pm)
        if truth is None:  # a SimCase brings its own cameras and detections
            data.cams, data.detections = t.cams, t.det
        return plots.plot_run(data, folder)
