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
    p.add_argument("--model", default=None, metavar="MODEL",
                   help="model name or .yaml / generated .py to draw with (default: the file the "
                        "run was tracked with, as report.json records it with its sha256)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--camera", default=None,
                   help="camera name or index for the per-camera and P_D figures (default: all / automatic)")
    p.add_argument("--frame", type=int, default=None, help="frame for the per-camera, P_D and sample figures")
    p.add_argument("--limb", default=None, help="limb for the particle histograms (default: the first)")
    p.add_argument("--window", default=None, metavar="START:STOP",
                   help="seconds shown by the stick figure (default: the whole run, or 2 s for a subject in place)")
    p.add_argument("--no-report", action="store_true", help="do not write report.html beside the figures")
    p.add_argument("--quiet", action="store_true", help="print nothing on success")
    p.set_defaults(run=run)


def _camera(value):
    if value is None:
        return None
    return int(value) if str(value).isdigit() else str(value)


def _window(text):
    if text is None:
        return None
    try:
        a, b = (float(v) for v in str(text).split(":"))
    except ValueError:
        raise InputError(f"must be START:STOP in seconds such as 0:2.5 (got {text!r})", key="--window") from None
    if not a < b:
        raise InputError(f"START must be < STOP (got {text!r})", key="--window")
    return a, b


def write_html(folder: Path, data, paths, title: str) -> Path:
    """report.html beside the figures: the run's settings, its metrics, every figure."""
    from gamodel.evaluation.plots import figure_title
    from gamodel.evaluation.report import headline, write_report
    from gamodel.evaluation.viewer import report_view
    metrics = dict(data.metrics)
    figs = [(p, figure_title(p.name)) for p in paths]
    return write_report(folder / "report.html", title, data.report.get("settings") or {}, metrics, figs,
                        headline=headline(metrics) if metrics else None, view=report_view(data))


def skipped(data) -> list:
    """Why figures were left out (missing inputs), one line each."""
    out = list(data.notes)
    if data.truth is None:
        out.append("no truth.csv (pass --truth DIR): error.png skipped, no truth drawn")
    if data.cams is None or data.detections is None:
        out.append("no calib.toml / detections.csv (RUN_DIR, --truth, or report.json's paths): per-camera and P_D figures skipped")
    if not data.samples and (data.report.get("settings") or {}).get("filter") == "pf":
        out.append("no particle samples (samples.npz): pf_samples.png skipped")
    return out


def run(args) -> int:
    from gamodel import io
    from gamodel.evaluation.plots import load_run, plot_run
    window = _window(args.window)
    out = args.out or args.run_dir / "figures"
    if args.run_dir.is_dir():  # else load_run names the missing run folder
        io.check_output_dir(out, args.overwrite)
    data = load_run(args.run_dir, args.truth, args.model)
    if args.frame is not None and not 0 <= args.frame < data.T:
        raise InputError(f"must be a frame in 0..{data.T - 1} (got {args.frame})", key="--frame")
    with io.output_dir(out, overwrite=args.overwrite) as tmp:
        paths = plot_run(data, tmp, _camera(args.camera), args.frame, args.limb, window)
        if not args.no_report:
            write_html(tmp, data, paths, f"gamodel run {args.run_dir.name}")
    if not args.quiet:
        for note in skipped(data):
            print(f"gamodel plot: {note}", file=sys.stderr)
        print(f"wrote {len(paths)} figures to {out}: {', '.join(p.name for p in paths)}", file=sys.stderr)
    return 0
