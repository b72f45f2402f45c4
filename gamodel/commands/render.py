"""``gamodel render``: project a real recording's 3D markers into cameras, like ``gamodel simulate``.

Writes calib.toml, detections.csv, truth.csv, truth_assoc.csv and case.json into --out, atomically.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from gamodel.commands.flags import add_detection_flags
from gamodel.errors import InputError


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("render", help="render a real recording (.c3d/.trc) into cameras",
                              description=__doc__.splitlines()[0])
    p.add_argument("recording", type=Path, help="recording (.c3d or .trc)")
    p.add_argument("--markers", required=True,
                   help="tracked markers: LABEL or NAME=LABEL, comma-separated, or a model (name or "
                        ".yaml) whose marker names are the labels")
    p.add_argument("--map", default="", metavar="MODEL_MARKER=LABEL,...",
                   help="with a model in --markers: recording label of a model marker whose "
                        "name differs (as in gamodel fit-model)")
    rig = p.add_mutually_exclusive_group(required=True)
    rig.add_argument("--calib", type=Path, help="calibration TOML")
    rig.add_argument("--ring", type=int, help="this many cameras on a ring fitted to the subject")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--clutter", default=None,
                   help="other recording labels shown unlabelled (comma-separated, or 'rest')")
    p.add_argument("--frames", default=None, help="frame range A:B of the recording (default all)")
    p.add_argument("--capsules", default="", help="occluding limbs A-B[:RADIUS m], comma-separated")
    p.add_argument("--up", choices=("z", "y"), default=None, help="the recording's up axis "
                   "(default: what the file says, else z); y-up is turned Z-up")
    p.add_argument("--rotate-z", type=float, default=0.0, help="then rotate about Z, degrees")
    p.add_argument("--shift", default="0,0,0", help="then shift X,Y,Z metres (default 0,0,0; write --shift=-1,0,0 for a negative X)")
    add_detection_flags(p, "do not hide markers behind capsules")
    p.set_defaults(run=run)


def marker_pairs(text: str, map_text: str = "") -> list[tuple[str, str]]:
    """--markers: a model (its marker names are the labels, except those --map renames) or the
    label list."""
    from gamodel.data import render
    from gamodel.commands.fit_model import parse_map
    from gamodel.kinematics.spec import available_models
    from gamodel.kinematics.parse import load_model
    if text in available_models() or text.endswith((".yaml", ".yml")):
        names = load_model(text).marker_names
        mapping = parse_map(map_text, names)
        return [(n, mapping.get(n, n)) for n in names]
    if map_text.strip():
        raise InputError("needs a model in --markers (a label list names labels itself)", key="--map")
    return render.parse_markers(text)


def _shift(text: str) -> tuple:
    try:
        values = tuple(float(x) for x in text.split(","))
    except ValueError:
        values = ()
    if len(values) != 3 or not all(abs(v) < 1e6 for v in values):
        raise InputError(f"must be three numbers X,Y,Z in metres (got {text!r})", key="--shift")
    return values


def case_from_args(args):
    """Build the RenderCase the arguments describe."""
    from gamodel.data import render
    from gamodel.vision.camera import load_calibration
    from gamodel.data.sim.detections import SimSettings
    labels, points, fps, up = render.load_recording(args.recording, args.up)
    clutter = None if args.clutter is None else (
        "rest" if args.clutter.strip() == "rest" else [x.strip() for x in args.clutter.split(",") if x.strip()])
    settings = SimSettings(noise_px=args.noise, p_detect=args.pd, false_alarms=args.false_alarms,
                           reflections=args.reflections, merge_px=args.merge_px,
                           occlusion=not args.no_occlusion,
                           marker_diameter_mm=args.marker_diameter)
    cams = load_calibration(args.calib) if args.calib is not None else None
    return render.render(labels, points, fps, marker_pairs(args.markers, args.map), cams=cams,
                         ring=args.ring,
                         clutter=clutter, capsules=render.parse_capsules(args.capsules),
                         settings=settings, seed=args.seed,
                         frames=render.parse_frames(args.frames, len(points)), up=up,
                         placement=render.Placement(args.rotate_z, _shift(args.shift)),
                         source=str(args.recording))


def run(args) -> int:
    from gamodel import io
    from gamodel.data import render
    from gamodel.io import progress
    io.check_output_dir(args.out, args.overwrite)  # before the rendering
    start = time.perf_counter()
    with progress.step(f"rendering {args.recording.name} into the cameras"):
        case = case_from_args(args)
        extra = {"calib_source": str(args.calib)} if args.calib is not None else {}
        render.write_render(case, args.out, args.overwrite, extra)
    if not args.quiet:
        c = case.counts
        print(f"rendered {args.recording.name}: {case.n_frames} frames x {len(case.cams)} cameras, "
              f"{len(case.names)} markers + {len(case.clutter)} clutter in "
              f"{time.perf_counter() - start:.2f} s; detections: {c['true']} true, {c['clutter']} "
              f"clutter, {c['false_alarms']} false alarms, {c['occluded']} occluded, {c['gaps']} "
              f"gaps, {c['dropped']} dropped, {c['merged']} merged -> {args.out}", file=sys.stderr)
    return 0
