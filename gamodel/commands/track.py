"""``gamodel track``: track a subject from unlabelled detections (association + EKF or PF).

Writes markers.csv, markers_refined.csv, state.csv, associations.csv and report.json
(docs/formats.md), and with --export the markers as TRC / C3D, into --out, atomically. The
filters, association and loss handling are described in docs/tracking.md.
"""

from __future__ import annotations

import sys
from pathlib import Path

# the engine lives with the API (the command is a thin layer over it); these names stay
# importable from here for gamodel batch and the benchmarks, which run a take as the command does
from gamodel.api.engine import (
    FACING_WARNING,
    Tracked,
    _check_args,
    _config_and_associator,
    export_formats,
    model_source,
    read_init_state,
    refit_span,
    save_run,
    settings,
    track_in_memory,
    track_take,
    tracker_config,
    world_module,
)
from gamodel.commands.track_flags import add_config_flags, refit_default
from gamodel.commands.track_inputs import KEYPOINT_LAYOUTS, require_input_flags


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("track", help="track markers from unlabelled detections",
                              description=__doc__.splitlines()[0])
    p.add_argument("--model", default=None,
                   help="standard model name or a model .yaml / generated .py (with --keypoints "
                        "default: the layout's keypoint model)")
    p.add_argument("--calib", type=Path, required=True,
                   help="calibration TOML (or a Qualisys .qca.txt, read as Pose2Sim reads it)")
    p.add_argument("--detections", type=Path, default=None,
                   help="detections.csv (unlabelled markers; or --keypoints)")
    p.add_argument("--keypoints", type=Path, default=None, metavar="DIR_OR_CSV",
                   help="2D keypoints of a pose estimator instead of --detections: a folder of "
                        "OpenPose / Pose2Sim JSON camera folders, a folder of DeepLabCut .csv / "
                        ".h5 files (one per camera) or a long CSV frame,camera,keypoint,u,v,"
                        "confidence (docs/markerless.md)")
    p.add_argument("--layout", default=None, choices=KEYPOINT_LAYOUTS,
                   help="the keypoints' layout (needed with --keypoints)")
    p.add_argument("--fps", type=float, required=True, help="frames per second")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--config", type=Path, default=None, metavar="FILE.toml",
                   help="tracker settings: TOML tables named like TrackerConfig's sections "
                        "([filter], [association], [startup.init], ...; docs/tracking.md); the "
                        "flags below override it")
    add_config_flags(p)
    p.add_argument("--smooth", action="store_true", help="RTS smoother after the EKF")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--init-state", type=Path, default=None,
                   help="state CSV (truth_state.csv / state.csv layout): start from its first row")
    p.add_argument("--refit-span", type=int, default=None, metavar="FRAMES",
                   help="two passes: track the first FRAMES frames, refit the subject's lengths "
                        "and offsets on the detections the tracker assigned there (up to 90 "
                        "frames spread over them), then track the whole take with them; 0: one "
                        f"pass (default refit.span, {refit_default()}, with the automatic "
                        "start-up and --lengths fit, else 0)")
    p.add_argument("--association", choices=("full", "nn"), default="full",
                   help="the paper's multi-camera association (default) or nearest neighbour")
    p.add_argument("--export", default="", metavar="FORMATS",
                   help="also write markers and markers_refined as trc and/or c3d (mm), e.g. "
                        "trc,c3d (default none)")
    p.add_argument("--up", default="auto", metavar="AXIS",
                   help="the calibration world's up axis: auto (default: read from the cameras, "
                        "which are mounted upright; report.json says which it found) or one of "
                        "z, y, x, -z, -y, -x. The tracker works Z-up; markers.csv is written in "
                        "the calibration's world")
    p.add_argument("--export-up", choices=("z", "y"), default="z",
                   help="up axis of the exported files: z keeps the calibration's world (Z up), "
                        "y turns it to OpenSim's Y up (default z)")
    p.set_defaults(run=run)
    require_input_flags(p)


def run(args) -> int:
    """``gamodel track``: :func:`run_track`, then its one-line summary."""
    report = run_track(args)
    if not args.quiet:
        _print_summary(args, report)
    print_warnings(report)
    return 0


def check(args):
    """Every check of the arguments and of the configuration they make that needs no model,
    calibration or detections read (gamodel batch runs it on each trial before any work);
    returns the TrackerConfig."""
    _check_args(args)
    return tracker_config(args)


def run_track(args) -> dict:
    """Track one take as ``gamodel track`` does, from its parsed arguments, and write the run
    folder; return report.json's content (gamodel batch runs each trial through this). The
    command is the API's: :func:`gamodel.api.track_parsed`, then ``Run.save``."""
    from gamodel import api, io

    _check_args(args)
    io.check_output_dir(args.out, args.overwrite)  # before any work, not after the tracking
    run = api.track_parsed(args)
    run.save(args.out, args.overwrite, export_formats(args), args.export_up)
    return run.report


def print_warnings(report: dict, command: str = "track") -> None:
    """The poor-fit warnings of report.json's health on stderr (also with --quiet: the run
    succeeded, but its numbers may mean little)."""
    for text in (report.get("health") or {}).get("warnings", []):
        print(f"gamodel {command}: warning: {text}", file=sys.stderr)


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
