"""``gamodel track``: track a subject from unlabelled detections (association + EKF or PF).

Writes markers.csv, markers_refined.csv, state.csv, associations.csv and report.json
(docs/formats.md), and with --export the markers as TRC / C3D, into --out, atomically. The
filters, association and loss handling are described in docs/tracking.md.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import Callable, NamedTuple

import numpy as np

from gamodel.errors import InputError


class Flag(NamedTuple):
    """A flag that sets one TrackerConfig value: its key path, the flag's units per config unit
    (mm per m; 1: the same) or a {choice: value} table, and the range (on the config value) with
    what the flag and the file are expected to hold."""

    flag: str
    path: str
    scale: float | dict = 1.0
    ok: Callable | None = None
    expected: str = ""
    expected_file: str = ""

    @property
    def dest(self) -> str:
        return self.flag[2:].replace("-", "_")

    def to_config(self, value):
        if isinstance(self.scale, dict):
            return self.scale[value]
        return value / self.scale if self.scale != 1.0 else value

    def from_config(self, value):
        if isinstance(self.scale, dict):
            return next(k for k, v in self.scale.items() if v == value)
        return round(value * self.scale, 9) if self.scale != 1.0 else value


FLAGS = (
    Flag("--filter", "filter.kind"),
    Flag("--particles", "filter.n_particles", 1.0, lambda v: v >= 10, ">= 10"),
    Flag("--seed", "seed"),
    Flag("--lengths", "startup.fit_lengths", {"fit": True, "fixed": False}),
    Flag("--origin", "motion.origin"),
    Flag("--clutter-density", "association.clutter_density", 1.0, lambda v: v >= 0,
         "a finite number >= 0"),
    Flag("--p-absent", "association.p_absent", 1.0, lambda v: 0 <= v < 1, "a number in [0, 1)"),
    Flag("--soft-tissue", "motion.soft_tissue_sd", 1000.0, lambda v: v >= 0,
         "a finite number >= 0", "a finite number of metres >= 0"),
    Flag("--soft-tissue-tau", "motion.soft_tissue_tau", 1.0, lambda v: v > 0,
         "a finite number > 0"),
    Flag("--marker-diameter", "occlusion.marker_radius", 2000.0, lambda v: 0 <= v <= 0.05,
         "a number of mm in [0, 100]", "a radius in metres in [0, 0.05]"),
)
FLAG = {f.flag: f for f in FLAGS}


def default(flag: str):
    """The flag's default in its own units: the TrackerConfig field's default."""
    from gamodel.track.config import TrackerConfig
    f = FLAG[flag]
    return f.from_config(TrackerConfig().get(f.path))


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("track", help="track markers from unlabelled detections",
                              description=__doc__.splitlines()[0])
    p.add_argument("--model", required=True, help="standard model name or a model .yaml / generated .py")
    p.add_argument("--calib", type=Path, required=True, help="calibration TOML")
    p.add_argument("--detections", type=Path, required=True, help="detections.csv")
    p.add_argument("--fps", type=float, required=True, help="frames per second")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--config", type=Path, default=None, metavar="FILE.toml",
                   help="tracker settings: TOML tables named like TrackerConfig's sections "
                        "([filter], [association], [startup.init], ...; docs/tracking.md); the "
                        "flags below override it")
    _add_config_flags(p)
    p.add_argument("--smooth", action="store_true", help="RTS smoother after the EKF")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--init-state", type=Path, default=None,
                   help="state CSV (truth_state.csv / state.csv layout): start from its first row")
    p.add_argument("--refit-span", type=int, default=None, metavar="FRAMES",
                   help="two passes: track the first FRAMES frames, refit the subject's lengths "
                        "and offsets on the detections the tracker assigned there (up to 90 "
                        "frames spread over them), then track the whole take with them; 0: one "
                        f"pass (default refit.span, {_refit_default()}, with the automatic "
                        "start-up and --lengths fit, else 0)")
    p.add_argument("--association", choices=("full", "nn"), default="full",
                   help="the paper's multi-camera association (default) or nearest neighbour")
    p.add_argument("--export", default="", metavar="FORMATS",
                   help="also write markers and markers_refined as trc and/or c3d (mm), e.g. "
                        "trc,c3d (default none)")
    p.add_argument("--export-up", choices=("z", "y"), default="z",
                   help="up axis of the exported files: z keeps the calibration's world (Z up), "
                        "y turns it to OpenSim's Y up (default z)")
    p.set_defaults(run=run)


def _refit_default() -> int:
    from gamodel.track.config import TrackerConfig
    return TrackerConfig().refit.span


def _add_config_flags(p) -> None:
    """The flags that set TrackerConfig values; None (not given): the file's or the default."""
    d = default
    p.add_argument("--filter", choices=("ekf", "pf"), help=f"filter (default {d('--filter')})")
    p.add_argument("--particles", type=int,
                   help=f"particles for --filter pf (default {d('--particles')})")
    p.add_argument("--seed", type=int, help=f"random seed (default {d('--seed')})")
    p.add_argument("--lengths", choices=("fit", "fixed"),
                   help="fit subject lengths at start-up or keep the model's "
                        f"(default {d('--lengths')})")
    p.add_argument("--origin", choices=("constant_velocity", "random_walk"),
                   help=f"origin process model (default {d('--origin')})")
    p.add_argument("--clutter-density", type=float, metavar="PER_M3",
                   help="unmodelled 3D points (markers the model does not track) per m^3 near "
                        "the body, for the association (default "
                        f"{d('--clutter-density'):g}; 0: the paper's 2-D false alarms only)")
    p.add_argument("--p-absent", type=float, metavar="P",
                   help="probability that a marker is absent from a frame (a gap in the "
                        "recording: fallen off, hidden from every camera), for the association "
                        f"(default {d('--p-absent'):g}; 0: every marker always present, the "
                        "paper's model)")
    p.add_argument("--soft-tissue", type=float, metavar="MM",
                   help="give every marker a displacement state against its segment (soft "
                        "tissue, a subject's offsets a little off): its stationary std in mm "
                        f"(EKF; default {d('--soft-tissue'):g}: off; 3 suits skin markers a few "
                        "cm apart)")
    p.add_argument("--soft-tissue-tau", type=float, metavar="SECONDS",
                   help="correlation time of those displacements "
                        f"(default {d('--soft-tissue-tau'):g})")
    p.add_argument("--marker-diameter", type=float, metavar="MM",
                   help="diameter of the marker balls, which hide markers behind them in a "
                        f"camera (default {d('--marker-diameter'):g}; 0: only the model's rods "
                        "hide markers)")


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
    return int(cfg.refit.span) if auto else 0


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
    """(TrackResult, Tracker of the final pass, refit summary or None): one pass, or with a
    refit span the two passes of gamodel.track.post.refit.track_two_pass."""
    from gamodel.track.post.refit import track_two_pass
    from gamodel.track.tracker import Tracker

    cfg, make = _config_and_associator(args, module, cfg)
    span = refit_span(args, cfg)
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
    keys = ("model", "calib", "detections", "fps", "config", "smooth", "init_state",
            "association", "export", "export_up")
    out = {k: (str(getattr(args, k)) if isinstance(getattr(args, k), Path) else getattr(args, k))
           for k in keys}
    out.update({f.dest: f.from_config(cfg.get(f.path)) for f in FLAGS})
    out["refit_span"] = refit_span(args, cfg)
    out["tracker"] = cfg.to_dict()
    return out


def run(args) -> int:
    """``gamodel track``: :func:`run_track`, then its one-line summary."""
    report = run_track(args)
    if not args.quiet:
        _print_summary(args, report)
    return 0


def check(args):
    """Every check of the arguments and of the configuration they make that needs no model,
    calibration or detections read (gamodel batch runs it on each trial before any work);
    returns the TrackerConfig."""
    _check_args(args)
    return tracker_config(args)


def run_track(args) -> dict:
    """Track one take as ``gamodel track`` does, from its parsed arguments, and write the run
    folder; return report.json's content (gamodel batch runs each trial through this)."""
    from gamodel import io
    from gamodel.runtime import loader as model
    from gamodel.vision.camera import load_calibration
    from gamodel.track.post import outputs
    from gamodel.commands.track_progress import TrackProgress

    _check_args(args)
    io.check_output_dir(args.out, args.overwrite)  # before any work, not after the tracking
    cfg = tracker_config(args)
    module = model.load(args.model)
    cams = load_calibration(args.calib)
    det = io.read_detections(args.detections, cameras=[c.name for c in cams])
    init = read_init_state(args.init_state, module, args.fps) if args.init_state else None
    bars = TrackProgress(det.n_frames, start_up=init is None, two_pass=refit_span(args, cfg) > 0)
    try:
        result, tracker, refit = track_take(args, cfg, module, cams, det, init, bars)
    finally:
        bars.close()
    if args.smooth:
        result = outputs.smooth(result, tracker.pm)
    report = outputs.run_report(module, result, settings(args, cfg))
    report.update(model_source(args.model))
    if refit is not None:
        report["refit"] = refit
    with io.output_dir(args.out, overwrite=args.overwrite) as folder:
        outputs.write_run(folder, module, tracker.pm, result, det, [c.name for c in cams], report,
                          cams=cams, exports=export_formats(args), fps=args.fps, up=args.export_up)
    return report


def _print_summary(args, report: dict) -> None:
    refit = report.get("refit")
    if refit is not None:
        print(_refit_line(refit))
    rate = f"{report['fps']:.0f} frames/s"
    if refit is not None and refit.get("seconds", {}).get("second_pass"):
        total = sum(refit["seconds"].values())
        rate += f" (the final pass; both passes and the refit {total:.1f} s)"
    print(f"tracked {report['frames_tracked']}/{report['frames']} frames at {rate}, "
          f"re-initialised at {report['reinitialised_frames']}; wrote {args.out}")


def _refit_line(refit: dict) -> str:
    sec = refit.get("seconds", {})
    if refit.get("refit") != "done":
        return f"subject refit skipped: {refit.get('reason', '')}"
    return (f"subject refit on {refit['n_frames']} frames ({refit['observations']} detections, "
            f"{refit['dropped']} dropped): {refit['rms_px_before']:.2f} -> "
            f"{refit['rms_px_after']:.2f} px, in {sec.get('refit', 0.0):.1f} s (first pass "
            f"{sec.get('first_pass', 0.0):.1f} s)")
