"""``gamodel plot``: PNG figures of a tracking run (and its truth, when known).

Draws the tracked stick figure (the paper's Figs. 3-5a), each marker's x, y, z over time, the
error over time (with --truth), the per-marker coverage, one frame per camera with the
predicted markers, gates and chosen association, the predicted P_D (Fig. 2) and, for a
particle-filter run that kept its samples (samples.npz), the sample histograms (Fig. 5b).
"""

from __future__ import annotations

import sys
from pathlib import Path

from gamodel.errors import InputError


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("plot", help="draw PNG figures of a tracking run",
                              description=__doc__.splitlines()[0])
    p.add_argument("run_dir", type=Path, metavar="RUN_DIR", help="folder written by gamodel track")
    p.add_argument("--truth", type=Path, default=None,
                   help="folder written by gamodel simulate (truth, calibration, detections)")
    p.add_argument("--out", type=Path, default=None, help="figure folder (default RUN_DIR/figures)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--camera", default=None,
                   help="camera name or index for the per-camera and P_D figures (default: all / automatic)")
    p.add_argument("--frame", type=int, default=None, help="frame for the per-camera, P_D and sample figures")
    p.add_argument("--limb", default=None, help="limb for the particle histograms (default: the first)")
    p.add_argument("--quiet", action="store_true", help="print nothing on success")
    p.set_defaults(run=run)


def _camera(value):
    if value is None:
        return None
    return int(value) if str(value).isdigit() else str(value)


def run(args) -> int:
    from gamodel import io
    from gamodel.plots import load_run, plot_run
    data = load_run(args.run_dir, args.truth)
    out = args.out or args.run_dir / "figures"
    if args.frame is not None and not 0 <= args.frame < data.T:
        raise InputError(f"must be a frame in 0..{data.T - 1} (got {args.frame})", key="--frame")
    with io.output_dir(out, overwrite=args.overwrite) as tmp:
        paths = plot_run(data, tmp, _camera(args.camera), args.frame, args.limb)
    if not args.quiet:
        print(f"wrote {len(paths)} figures to {out}: {', '.join(p.name for p in paths)}", file=sys.stderr)
    return 0
