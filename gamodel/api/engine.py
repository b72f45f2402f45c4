"""What one ``gamodel track`` run does, from its parsed flags to a tracked take in memory
(:class:`Tracked`) and its run folder: the API's engine. :func:`gamodel.api.track` and the
command (gamodel.commands.track, a thin layer: parse, :func:`gamodel.api.track_parsed`, save,
print) both run exactly this, so a script and the command line give the same numbers.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import NamedTuple

import numpy as np

from gamodel.commands.track_flags import FLAG, FLAGS, Flag
from gamodel.commands.track_inputs import (
    check_input_kind,
    is_markerless,
    load_cameras,
    model_arg,
)
from gamodel.errors import InputError


def _check_args(args) -> None:
    """The flags on their own (before any file is read)."""
    if not (math.isfinite(args.fps) and args.fps > 0):
        raise InputError(f"must be a finite number > 0 (got {args.fps})", key="--fps")
    if args.refit_span is not None and args.refit_span < 0:
        raise InputError(f"must be >= 0 (got {args.refit_span})", key="--refit-span")
    for f in FLAGS:
        value = getattr(args, f.dest)
        if f.ok is not None and value is not None and not (
                math.isfinite(value) and f.ok(f.to_config(value))):
            raise InputError(f"must be {f.expected} (got {value})", key=f.flag)
    bad = [f for f in export_formats(args) if f not in ("trc", "c3d")]
    if bad:
        raise InputError(f"formats must be trc and/or c3d (got {','.join(bad)})", key="--export")
    for key in ("calib", "detections", "init_state", "config"):
        path = getattr(args, key)
        if path is not None and not path.is_file():
            raise InputError("file not found", file=str(path))
    check_input_kind(args)


def tracker_config(args):
    """The run's TrackerConfig: the defaults, then --config's file, then the flags given."""
    from gamodel.track.config import TrackerConfig

    cfg = TrackerConfig.from_toml(args.config) if args.config else TrackerConfig()
    changes = {f.path: f.to_config(getattr(args, f.dest)) for f in FLAGS
               if getattr(args, f.dest) is not None}
    if args.smooth:
        changes["outputs.keep_covariances"] = True
    cfg = cfg.replace(changes)
    _check_config(args, cfg)
    return cfg


def _check_config(args, cfg) -> None:
    """The file's values in range, and the settings that need each other."""
    for f in FLAGS:
        value = cfg.get(f.path)
        if f.ok is not None and getattr(args, f.dest) is None and not (
                math.isfinite(value) and f.ok(value)):
            raise InputError(f"must be {f.expected_file or f.expected} (got {value})",
                             file=str(args.config), key=f.path)
    ekf = cfg.filter.kind == "ekf"
    if args.smooth and not ekf:
        raise InputError("works with --filter ekf only", key="--smooth")
    if cfg.motion.soft_tissue_sd and not ekf:
        raise InputError("works with --filter ekf only", **_source(args, FLAG["--soft-tissue"]))
    if args.refit_span and not cfg.startup.fit_lengths:
        raise InputError("refits the lengths: it needs --lengths fit", key="--refit-span")


def _source(args, f: Flag) -> dict:
    """InputError's where: the flag when given, else the config file's key path."""
    if getattr(args, f.dest) is not None or args.config is None:
        return {"key": f.flag}
    return {"file": str(args.config), "key": f.path}


def export_formats(args) -> tuple:
    """The --export formats, in order, without repeats."""
    parts = [f.strip().lower() for f in args.export.split(",") if f.strip()]
    return tuple(dict.fromkeys(parts))


def read_init_state(path, module, fps: float):
    """(q, q_dot) from a state CSV: its first row, the velocity from the first two rows."""
    from gamodel import io

    table = io.read_states(path, names=list(module.STATE_NAMES))
    if len(table.frames) == 0 or not np.isfinite(table.values[0]).all():
        raise InputError("needs a first row with every state finite", file=str(path))
    q = table.values[0]
    qdot = np.zeros_like(q)
    if len(table.frames) > 1 and np.isfinite(table.values[1]).all():
        gap = max(int(table.frames[1] - table.frames[0]), 1)
        qdot = (table.values[1] - q) * fps / gap
    return q, qdot


def refit_span(args, cfg) -> int:
    """The effective --refit-span: as given, else ``refit.span`` with the automatic start-up and
    lengths fitted, else 0 (one pass)."""
    if args.refit_span is not None:
        return int(args.refit_span)
    auto = args.init_state is None and cfg.startup.fit_lengths
    # keypoints: the start-up fits the lengths on triangulated keypoints; no second pass
    return int(cfg.refit.span) if auto and not is_markerless(args) else 0


def _config_and_associator(args, module, cfg=None):
    """(TrackerConfig (``tracker_config`` unless given), a callable making a fresh associator
    for each pass)."""
    from gamodel.track.association import associator as association
    from gamodel.track.tracker import default_associator

    cfg = cfg or tracker_config(args)
    if args.association == "nn":
        return cfg, association.NearestNeighbourAssociator
    return cfg, functools.partial(default_associator, cfg, module)


def track_take(args, cfg, module, cams, det, init, progress):
    """(TrackResult, Tracker of the final pass, refit summary or None, report.json's ``up``):
    one pass, or with a refit span the two passes of gamodel.track.post.refit.track_two_pass,
    in the tracker's Z-up frame (the cameras rotated by ``up["R_up"]``, gamodel.vision.world)."""
    from gamodel.vision import world

    up = world.resolve_up(getattr(args, "up", "auto"), cams)
    cams = world.to_zup(cams, np.array(up["R_up"])) if up["axis"] != "z" else cams
    return (*_track_zup(args, cfg, module, cams, det, init, progress), up)


def world_module(module, up: dict):
    """The module as the calibration's world sees it (gamodel.vision.world.WorldModule), or
    the module itself when the world is Z up."""
    from gamodel.vision import world
    return module if up["axis"] == "z" else world.WorldModule(module, np.array(up["R_up"]))


def _track_zup(args, cfg, module, cams, det, init, progress):
    from gamodel.track.post.refit import track_two_pass
    from gamodel.track.tracker import Tracker

    cfg, make = _config_and_associator(args, module, cfg)
    span = refit_span(args, cfg)
    if is_markerless(args):
        from gamodel.markerless.tracking import KeypointTracker
        tracker = KeypointTracker(module, cams, args.fps, cfg)
        return tracker.run(det, init_state=init, progress=progress), tracker, None
    if not span:
        tracker = Tracker(module, cams, args.fps, cfg, associator=make())
        return tracker.run(det, init_state=init, progress=progress), tracker, None
    result, _, info = track_two_pass(module, cams, det, args.fps, cfg.replace("refit.span", span),
                                     associator=make, init_state=init, progress=progress)
    summary = {k: v for k, v in info.items() if k not in ("first", "tracker", "p_first")}
    if "p_first" in info:
        summary["params_first_pass"] = dict(zip(module.PARAM_NAMES, info["p_first"].tolist()))
    return result, info["tracker"], summary


def model_source(text: str) -> dict:
    """report.json's ``model_file`` (absolute) and ``model_sha256``: the file --model was read
    from (a user's .yaml / .py, or the packaged YAML of a model name), so that gamodel plot draws
    that very model and not a packaged one that shares its name."""
    from gamodel import io
    from gamodel.kinematics.spec import available_models, standard_model_path

    path = Path(text)
    if not path.is_file():
        if text not in available_models():
            return {}
        path = standard_model_path(text)
    return {"model_file": str(path.resolve()), "model_sha256": io.file_sha256(path)}


def settings(args, cfg) -> dict:
    """report.json's settings: the command's arguments, the flags' effective values (from the
    file or the defaults when not given) and the whole configuration."""
    keys = ("model", "calib", "detections", "keypoints", "layout", "fps", "config", "smooth",
            "init_state", "association", "export", "export_up")
    out = {k: (str(getattr(args, k, None)) if isinstance(getattr(args, k, None), Path)
               else getattr(args, k, None)) for k in keys}
    out["model"] = model_arg(args)
    out.update({f.dest: f.from_config(cfg.get(f.path)) for f in FLAGS})
    out["refit_span"] = refit_span(args, cfg)
    out["tracker"] = cfg.to_dict()
    return out


class Tracked(NamedTuple):
    """One tracked take in memory (what run_track writes, what gamodel.api.Run holds): the
    generated module, cameras, detections (gamodel.io.Detections), the final pass's Tracker,
    its TrackResult, report.json's content and the frame rate."""

    module: object
    cams: list
    det: object
    tracker: object
    result: object
    report: dict
    fps: float


FACING_WARNING = ("the model can only face the way its YAML directions point (+X for the "
                  "standard layout): it has no origin.rotation (docs/models.md)")


def track_in_memory(args, cams=None, det=None) -> Tracked:
    """Track as ``gamodel track`` does, writing nothing; ``cams`` (list of Camera) and ``det``
    (gamodel.io.Detections) replace reading --calib and --detections when given."""
    from gamodel import io
    from gamodel.runtime import loader as model
    from gamodel.track.post import health, outputs

    _check_args(args)
    cfg = tracker_config(args)
    module = model.load(model_arg(args))
    cams = cams if cams is not None else load_cameras(args.calib)
    if det is None and is_markerless(args):
        from gamodel.markerless.session import load_frames
        det = load_frames(args.keypoints, args.layout, module, cams)
    elif det is None:
        det = io.read_detections(args.detections, cameras=[c.name for c in cams])
    init = read_init_state(args.init_state, module, args.fps) if args.init_state else None
    result, tracker, refit, up = _track_with_bars(args, cfg, module, cams, det, init)
    if args.smooth:
        result = outputs.smooth(result, tracker.pm)
    report = outputs.run_report(module, result, settings(args, cfg))
    report.update(model_source(model_arg(args)), up=up,
                  health=health.summary(result, det, args.fps, module.MARKER_NAMES))
    if is_markerless(args):
        from gamodel.markerless.report import markerless_report
        report["markerless"] = markerless_report(module, tracker, result, det, up)
    module = world_module(module, up)
    if not getattr(module, "CAN_TURN", True):  # a user's model without a root heading
        report["health"]["warnings"].insert(0, FACING_WARNING)
    if refit is not None:
        report["refit"] = refit
    return Tracked(module, cams, det, tracker, result, report, float(args.fps))


def _track_with_bars(args, cfg, module, cams, det, init):
    """track_take with the progress bars of gamodel.commands.track_progress."""
    from gamodel.commands.track_progress import TrackProgress

    bars = TrackProgress(det.n_frames, start_up=init is None, two_pass=refit_span(args, cfg) > 0)
    try:
        return track_take(args, cfg, module, cams, det, init, bars)
    finally:
        bars.close()


def save_run(take: Tracked, out, overwrite: bool = False, exports=(), up: str = "z") -> None:
    """Write a tracked take's run folder ``out`` atomically (markers.csv, ..., report.json, and
    the ``exports`` "trc" / "c3d" with the world's Z up written as ``up``)."""
    from gamodel import io
    from gamodel.track.post import outputs

    with io.output_dir(out, overwrite=overwrite) as folder:
        outputs.write_run(folder, take.module, take.tracker.pm, take.result, take.det,
                          [c.name for c in take.cams], take.report, cams=take.cams,
                          exports=exports, fps=take.fps, up=up)
