"""``gamodel simulate``: a synthetic take (true motion, camera rig, unlabelled detections).

Writes calib.toml, detections.csv, truth.csv, truth_state.csv, truth_assoc.csv and case.json
(docs/formats.md) into --out, atomically (a run folder renamed into place).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from gamodel.commands.flags import add_detection_flags
from gamodel.errors import InputError


# gamodel.data.sim.motions.MOTIONS's keys, named here so that building the parser (every
# gamodel command's --help) does not import the simulator and scipy with it;
# tests/test_user_cli_help.py checks they agree.
MOTION_NAMES = ("golf", "tap_dance", "walking")


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("simulate", help="simulate a take: motion, cameras, detections, truth",
                              description=__doc__.splitlines()[0])
    p.add_argument("motion", choices=MOTION_NAMES, help="motion to simulate")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--cameras", type=int, default=3, help="cameras on the default ring (default 3)")
    p.add_argument("--calib", type=Path, default=None, help="use this calibration TOML instead of a ring")
    p.add_argument("--radius", type=float, default=None, help="ring radius, m (default per motion)")
    p.add_argument("--height", type=float, default=None, help="ring height, m (default per motion)")
    length = p.add_mutually_exclusive_group()
    length.add_argument("--frames", type=int, default=None, help="number of frames")
    length.add_argument("--duration", type=float, default=None, help="seconds (default 20)")
    p.add_argument("--fps", type=float, default=60.0, help="frames per second (default 60)")
    add_detection_flags(p, "do not hide markers behind the body")
    add_scene_flags(p)
    p.set_defaults(run=run)


def add_scene_flags(p) -> None:
    """The subject, path, rig, world and detector generator (all seeded by --seed)."""
    p.add_argument("--subject", choices=("default", "random"), default="default",
                   help="the model's lengths, offsets and radii, or a random subject's")
    p.add_argument("--heading", default=None, metavar="{random,DEG}",
                   help="start heading, degrees from +X, or random (default: facing +X)")
    p.add_argument("--path", choices=("line", "circle", "figure8"), default=None,
                   help="walking path (default line; a random heading picks circle or figure8)")
    p.add_argument("--rig", choices=("ring", "random"), default="ring",
                   help="the motion's ring of --cameras, or a random rig of real mocap cameras")
    p.add_argument("--up", choices=("z", "y", "random"), default="z", help="the world's up axis")
    p.add_argument("--detector", choices=("fixed", "random"), default="fixed",
                   help="the detection flags, or a random profile (noise, outliers, balls, merges, "
                        "reflections, false alarms; keeps --pd and --no-occlusion)")
    p.add_argument("--outliers", type=float, default=0.0, metavar="RATE",
                   help="fraction of detections displaced by --outlier-px (default 0)")
    p.add_argument("--outlier-px", default="3,10", metavar="LO,HI",
                   help="outlier displacement range, px (default 3,10)")
    p.add_argument("--model", type=Path, default=None, metavar="FILE",
                   help="drive this model YAML (states mapped by name; default: the motion's model)")
    p.add_argument("--states", type=Path, default=None, metavar="CSV",
                   help="drive the model by this joint-angle CSV (truth_state.csv layout) instead "
                        "of the motion (every row, or the first --frames)")


def _check_args(args) -> None:
    """InputError naming the flag for out-of-range lengths, rate or rig values."""
    if args.frames is not None and args.frames < 1:
        raise InputError(f"must be >= 1 (got {args.frames})", key="--frames")
    if args.duration is not None and not args.duration > 0:
        raise InputError(f"must be > 0 (got {args.duration})", key="--duration")
    if not args.fps > 0:
        raise InputError(f"must be > 0 (got {args.fps})", key="--fps")
    if args.calib is None and args.cameras < 1:
        raise InputError(f"must be >= 1 (got {args.cameras})", key="--cameras")
    for key in ("radius", "height"):
        value = getattr(args, key)
        if value is not None and not (value > 0 if key == "radius" else np.isfinite(value)):
            raise InputError(f"must be {'> 0' if key == 'radius' else 'finite'} (got {value})", key=f"--{key}")


def _number(text: str, key: str, expected: str) -> float:
    """float(text), or InputError naming ``key``."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not np.isfinite(value):
        raise InputError(f"must be {expected} (got {text!r})", key=key)
    return value


def _pair(text: str, key: str) -> tuple:
    """'LO,HI' -> (lo, hi) floats (their range is checked by SimSettings)."""
    parts = str(text).split(",")
    if len(parts) != 2:
        raise InputError(f"must be LO,HI (got {text!r})", key=key)
    return tuple(_number(x, key, "LO,HI numbers") for x in parts)


def _scene_kwargs(args) -> dict:
    """simulate_case's scene and outlier arguments from the flags (InputError naming a bad one)."""
    heading = args.heading
    if heading is not None and heading != "random":
        heading = _number(heading, "--heading", "'random' or degrees")
    optional = lambda path: None if path is None else str(path)
    return dict(outlier_rate=args.outliers, outlier_px=_pair(args.outlier_px, "--outlier-px"),
                subject=args.subject, heading=heading, path=args.path,
                rig=None if args.rig == "ring" else args.rig, up=args.up,
                detector=None if args.detector == "fixed" else args.detector,
                model=optional(args.model), states=optional(args.states))


def case_from_args(args):
    """Build the SimCase the arguments describe."""
    from gamodel.vision.camera import load_calibration, require_visible
    from gamodel.data.sim.detections import simulate_case
    _check_args(args)
    cams = load_calibration(args.calib) if args.calib is not None else args.cameras
    case = simulate_case(args.motion, cameras=cams, duration=args.duration or 20.0, fps=args.fps,
                         seed=args.seed, frames=args.frames, radius=args.radius, height=args.height,
                         noise_px=args.noise, p_detect=args.pd, false_alarms=args.false_alarms,
                         reflections=args.reflections, merge_px=args.merge_px,
                         occlusion=not args.no_occlusion, marker_diameter_mm=args.marker_diameter,
                         **_scene_kwargs(args))
    if args.calib is not None:  # a user's rig: every camera must see some of the motion
        require_visible(case.cams, case.markers_true[::10], file=str(args.calib))
    return case


def case_json(case, args=None, seconds: float | None = None) -> dict:
    """The case.json document: model, fps, frames, rig, every simulator setting, seed, counts."""
    from gamodel.data.sim.detections import settings_dict
    doc = {"motion": case.motion, "model": case.model, "fps": case.fps, "frames": case.n_frames,
           "seed": case.seed, "cameras": [c.name for c in case.cams], "rig": case.rig,
           "settings": settings_dict(case.settings), "counts": dict(case.counts),
           "markers": list(case.module.MARKER_NAMES), "states": list(case.module.STATE_NAMES),
           "draw": case.draw}
    if args is not None and args.calib is not None:
        doc["calib_source"] = str(args.calib)
    if seconds is not None:
        doc["simulate_seconds"] = round(seconds, 4)
    return doc


def write_case(case, out, overwrite: bool = False, args=None, seconds=None) -> None:
    """Write every file of a simulated take into the folder ``out`` (atomically)."""
    from gamodel import io
    from gamodel.vision.camera import save_calibration
    res, names = case.result, [c.name for c in case.cams]
    frames = np.arange(case.n_frames)
    with io.output_dir(out, overwrite) as tmp:
        save_calibration(tmp / "calib.toml", case.cams, {"adjusted": False, "error": 0.0,
                                                         "source": f"gamodel simulate {case.motion}"})
        det = io.Detections.from_arrays(res.frame, res.camera, res.uv, names, case.n_frames)
        io.write_detections(tmp / "detections.csv", det)
        io.write_markers(tmp / "truth.csv", frames, case.module.MARKER_NAMES, case.markers_true)
        _write_truth_states(tmp / "truth_state.csv", case)
        marker = [case.module.MARKER_NAMES[k] if k >= 0 else "" for k in res.label.tolist()]
        io.write_associations(tmp / "truth_assoc.csv", res.frame, [names[m] for m in res.camera],
                              res.det_index, marker)
        io.write_json(tmp / "case.json", case_json(case, args, seconds))


def _write_truth_states(path, case) -> None:
    """truth_state.csv: the model's states (the subject's own frame), plus the heading (rad
    about the world's up axis) when the take turned the subject."""
    from gamodel import io
    names, values = case.module.STATE_NAMES, case.Q_true
    if case.heading is not None:
        names, values = (*names, "heading"), np.column_stack([values, case.heading])
    io.write_states(path, np.arange(case.n_frames), names, values)


def run(args) -> int:
    """Simulate, write the run folder, print a one-line summary with the timing to stderr."""
    from gamodel import io
    from gamodel.io import progress
    io.check_output_dir(args.out, args.overwrite)  # before the simulation
    start = time.perf_counter()
    with progress.step(f"simulating {args.motion}"):
        case = case_from_args(args)
    sim_seconds = time.perf_counter() - start
    write_case(case, args.out, args.overwrite, args, sim_seconds)
    if not args.quiet:
        c = case.counts
        print(f"simulated {case.motion}: {case.n_frames} frames x {len(case.cams)} cameras in "
              f"{sim_seconds:.2f} s (total {time.perf_counter() - start:.2f} s); detections: "
              f"{c['true']} true, {c['false']} false, {c['occluded']} occluded, {c['dropped']} "
              f"dropped, {c['merged']} merged -> {args.out}", file=sys.stderr)
    return 0
