"""``gamodel track``: track a subject from unlabelled detections (association + EKF or PF).

Writes markers.csv, markers_refined.csv, state.csv, associations.csv and report.json
(docs/formats.md), and with --export the markers as TRC / C3D, into --out, atomically. The
filters, association and loss handling are described in docs/tracking.md.
"""

from __future__ import annotations

import functools
import math
import sys
from pathlib import Path

import numpy as np

from gamodel.errors import InputError

DEFAULT_REFIT_SPAN = 600  # frames of the first pass the default two-pass refit draws from


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("track", help="track markers from unlabelled detections",
                              description=__doc__.splitlines()[0])
    p.add_argument("--model", required=True, help="standard model name or a model .yaml / generated .py")
    p.add_argument("--calib", type=Path, required=True, help="calibration TOML")
    p.add_argument("--detections", type=Path, required=True, help="detections.csv")
    p.add_argument("--fps", type=float, required=True, help="frames per second")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--filter", choices=("ekf", "pf"), default="ekf", help="filter (default ekf)")
    p.add_argument("--particles", type=int, default=500, help="particles for --filter pf (default 500)")
    p.add_argument("--smooth", action="store_true", help="RTS smoother after the EKF")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--init-state", type=Path, default=None,
                   help="state CSV (truth_state.csv / state.csv layout): start from its first row")
    p.add_argument("--lengths", choices=("fit", "fixed"), default="fit",
                   help="fit subject lengths at start-up (default) or keep the model's")
    p.add_argument("--refit-span", type=int, default=None, metavar="FRAMES",
                   help="two passes: track the first FRAMES frames, refit the subject's lengths "
                        "and offsets on the detections the tracker assigned there (up to 90 "
                        "frames spread over them), then track the whole take with them; 0: one "
                        f"pass (default {DEFAULT_REFIT_SPAN} with the automatic start-up and "
                        "--lengths fit, else 0)")
    p.add_argument("--association", choices=("full", "nn"), default="full",
                   help="the paper's multi-camera association (default) or nearest neighbour")
    p.add_argument("--origin", choices=("constant_velocity", "random_walk"),
                   default="constant_velocity", help="origin process model (default constant_velocity)")
    p.add_argument("--clutter-density", type=float, default=50.0, metavar="PER_M3",
                   help="unmodelled 3D points (markers the model does not track) per m^3 near "
                        "the body, for the association (default 50; 0: the paper's 2-D false "
                        "alarms only)")
    p.add_argument("--p-absent", type=float, default=0.05, metavar="P",
                   help="probability that a marker is absent from a frame (a gap in the "
                        "recording: fallen off, hidden from every camera), for the association "
                        "(default 0.05; 0: every marker always present, the paper's model)")
    p.add_argument("--soft-tissue", type=float, default=0.0, metavar="MM",
                   help="give every marker a displacement state against its segment (soft "
                        "tissue, a subject's offsets a little off): its stationary std in mm "
                        "(EKF; default 0: off; 3 suits skin markers a few cm apart)")
    p.add_argument("--soft-tissue-tau", type=float, default=1.0, metavar="SECONDS",
                   help="correlation time of those displacements (default 1.0)")
    p.add_argument("--marker-diameter", type=float, default=14.0, metavar="MM",
                   help="diameter of the marker balls, which hide markers behind them in a "
                        "camera (default 14; 0: only the model's rods hide markers)")
    p.add_argument("--export", default="", metavar="FORMATS",
                   help="also write markers and markers_refined as trc and/or c3d (mm), e.g. "
                        "trc,c3d (default none)")
    p.add_argument("--export-up", choices=("z", "y"), default="z",
                   help="up axis of the exported files: z keeps the calibration's world (Z up), "
                        "y turns it to OpenSim's Y up (default z)")
    p.set_defaults(run=run)


def _check_args(args) -> None:
    if not (math.isfinite(args.fps) and args.fps > 0):
        raise InputError(f"must be a finite number > 0 (got {args.fps})", key="--fps")
    if args.particles < 10:
        raise InputError(f"must be >= 10 (got {args.particles})", key="--particles")
    if args.smooth and args.filter != "ekf":
        raise InputError("works with --filter ekf only", key="--smooth")
    if args.refit_span is not None and args.refit_span < 0:
        raise InputError(f"must be >= 0 (got {args.refit_span})", key="--refit-span")
    if args.refit_span and args.lengths == "fixed":
        raise InputError("refits the lengths: it needs --lengths fit", key="--refit-span")
    for key, value, ok, expected in _numeric_rules(args):
        if not (math.isfinite(value) and ok):
            raise InputError(f"must be {expected} (got {value})", key=key)
    if args.soft_tissue and args.filter != "ekf":
        raise InputError("works with --filter ekf only", key="--soft-tissue")
    bad = [f for f in export_formats(args) if f not in ("trc", "c3d")]
    if bad:
        raise InputError(f"formats must be trc and/or c3d (got {','.join(bad)})", key="--export")
    for key in ("calib", "detections", "init_state"):
        path = getattr(args, key)
        if path is not None and not path.is_file():
            raise InputError("file not found", file=str(path))


def _numeric_rules(args) -> tuple:
    """(flag, value, in range, what is expected) of the association and model-size flags."""
    return (("--clutter-density", args.clutter_density, args.clutter_density >= 0,
             "a finite number >= 0"),
            ("--p-absent", args.p_absent, 0 <= args.p_absent < 1, "a number in [0, 1)"),
            ("--soft-tissue", args.soft_tissue, args.soft_tissue >= 0, "a finite number >= 0"),
            ("--soft-tissue-tau", args.soft_tissue_tau, args.soft_tissue_tau > 0,
             "a finite number > 0"),
            ("--marker-diameter", args.marker_diameter, 0 <= args.marker_diameter <= 100,
             "a number of mm in [0, 100]"))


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


def _progress(enabled: bool):
    if not enabled:
        return None

    def bar(k: int, T: int) -> None:
        if k % 50 == 0 or k == T - 1:
            done = int(40 * (k + 1) / T)
            sys.stderr.write(f"\rtracking [{'#' * done}{'.' * (40 - done)}] {k + 1}/{T}")
            if k == T - 1:
                sys.stderr.write("\n")
            sys.stderr.flush()

    return bar


def refit_span(args) -> int:
    """The effective --refit-span: as given, else DEFAULT_REFIT_SPAN with the automatic start-up
    and --lengths fit, else 0 (one pass)."""
    if args.refit_span is not None:
        return int(args.refit_span)
    auto = args.init_state is None and args.lengths == "fit"
    return DEFAULT_REFIT_SPAN if auto else 0


def _config_and_associator(args, module):
    from gamodel.track.association import associator as association
    from gamodel.track.tracker import TrackerConfig, default_associator

    cfg = TrackerConfig(filter=args.filter, n_particles=args.particles, seed=args.seed,
                        fit_lengths=args.lengths == "fit", origin=args.origin,
                        keep_covariances=args.smooth, clutter_density=args.clutter_density,
                        p_absent=args.p_absent, soft_tissue_sd=args.soft_tissue / 1000.0,
                        soft_tissue_tau=args.soft_tissue_tau,
                        marker_radius=args.marker_diameter / 2000.0)
    if args.association == "nn":
        return cfg, association.NearestNeighbourAssociator
    return cfg, functools.partial(default_associator, cfg, module)


def build_tracker(args, module, cams):
    """Tracker configured from the command-line arguments (one pass)."""
    from gamodel.track.tracker import Tracker

    cfg, kind = _config_and_associator(args, module)
    return Tracker(module, cams, args.fps, cfg, associator=kind())


def track_take(args, module, cams, det, init, progress):
    """(TrackResult, Tracker of the final pass, refit summary or None): one pass, or with a
    refit span the two passes of gamodel.track.post.refit.track_two_pass."""
    span = refit_span(args)
    if not span:
        tracker = build_tracker(args, module, cams)
        return tracker.run(det, init_state=init, progress=progress), tracker, None
    from gamodel.track.post.refit import RefitSettings, track_two_pass

    cfg, kind = _config_and_associator(args, module)
    result, _, info = track_two_pass(module, cams, det, args.fps, cfg, RefitSettings(span=span),
                                     associator=kind, init_state=init, progress=progress)
    summary = {k: v for k, v in info.items() if k not in ("first", "tracker", "p_first")}
    if "p_first" in info:
        summary["params_first_pass"] = dict(zip(module.PARAM_NAMES, info["p_first"].tolist()))
    return result, info["tracker"], summary


def settings(args) -> dict:
    keys = ("model", "calib", "detections", "fps", "filter", "particles", "smooth", "seed",
            "init_state", "lengths", "association", "origin", "clutter_density", "p_absent",
            "soft_tissue", "soft_tissue_tau", "marker_diameter", "export",
            "export_up")
    out = {k: (str(getattr(args, k)) if isinstance(getattr(args, k), Path) else getattr(args, k))
           for k in keys}
    out["refit_span"] = refit_span(args)
    return out


def run(args) -> int:
    from gamodel import io
    from gamodel.runtime import loader as model
    from gamodel.vision.camera import load_calibration
    from gamodel.track.post import outputs

    _check_args(args)
    module = model.load(args.model)
    cams = load_calibration(args.calib)
    det = io.read_detections(args.detections, cameras=[c.name for c in cams])
    init = read_init_state(args.init_state, module, args.fps) if args.init_state else None
    show = not args.quiet and sys.stderr.isatty()
    result, tracker, refit = track_take(args, module, cams, det, init, _progress(show))
    if args.smooth:
        result = outputs.smooth(result, tracker.pm)
    report = outputs.run_report(module, result, settings(args))
    if refit is not None:
        report["refit"] = refit
    with io.output_dir(args.out, overwrite=args.overwrite) as folder:
        outputs.write_run(folder, module, tracker.pm, result, det, [c.name for c in cams], report,
                          cams=cams, exports=export_formats(args), fps=args.fps, up=args.export_up)
    if not args.quiet:
        if refit is not None:
            print(_refit_line(refit))
        rate = f"{report['fps']:.0f} frames/s"
        if refit is not None and refit.get("seconds", {}).get("second_pass"):
            total = sum(refit["seconds"].values())
            rate += f" (the final pass; both passes and the refit {total:.1f} s)"
        print(f"tracked {report['frames_tracked']}/{report['frames']} frames at {rate}, "
              f"re-initialised at {report['reinitialised_frames']}; wrote {args.out}")
    return 0


def _refit_line(refit: dict) -> str:
    sec = refit.get("seconds", {})
    if refit.get("refit") != "done":
        return f"subject refit skipped: {refit.get('reason', '')}"
    return (f"subject refit on {refit['n_frames']} frames ({refit['observations']} detections, "
            f"{refit['dropped']} dropped): {refit['rms_px_before']:.2f} -> "
            f"{refit['rms_px_after']:.2f} px, in {sec.get('refit', 0.0):.1f} s (first pass "
            f"{sec.get('first_pass', 0.0):.1f} s)")
