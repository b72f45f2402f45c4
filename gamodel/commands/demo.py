"""``gamodel demo``: simulate a take, track it, evaluate it against the truth and draw it.

With no arguments: 10 s of walking (two_legs) seen by 3 cameras, tracked with the EKF. Writes
--out (default demo_out/) atomically: the simulated take (calib.toml, detections.csv, truth*.csv,
case.json), the tracking run (markers.csv, markers_refined.csv, state.csv, associations.csv,
report.json), metrics.json, figures/*.png and report.html (one self-contained page).
"""

from __future__ import annotations

import time
from pathlib import Path

from gamodel.errors import InputError

MOTIONS = ("walking", "tap_dance", "golf")


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("demo", help="simulate, track, evaluate and draw a take (no input needed)",
                              description=__doc__.splitlines()[0])
    p.add_argument("--motion", choices=MOTIONS, default="walking", help="motion to simulate (default walking)")
    p.add_argument("--filter", choices=("ekf", "pf"), default="ekf", help="filter (default ekf)")
    p.add_argument("--out", type=Path, default=Path("demo_out"), help="output folder (default demo_out)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    p.add_argument("--duration", type=float, default=10.0, help="seconds to simulate (default 10)")
    p.add_argument("--cameras", type=int, default=3, help="cameras on the ring (default 3)")
    p.add_argument("--particles", type=int, default=500, help="particles for --filter pf (default 500)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--quiet", action="store_true", help="print nothing on success")
    p.add_argument("--markerless", action="store_true",
                   help="2D keypoints instead of markers: walking keypoints (BODY_25B) with "
                        "detector-like errors, tracked by gamodel track --keypoints "
                        "(docs/markerless.md)")
    p.set_defaults(run=run)


def _check(args) -> None:
    if not 0 < args.duration <= 600:
        raise InputError(f"must be in (0, 600] seconds (got {args.duration})", key="--duration")
    if not 1 <= args.cameras <= 32:
        raise InputError(f"must be in 1..32 (got {args.cameras})", key="--cameras")
    if args.particles < 10:
        raise InputError(f"must be >= 10 (got {args.particles})", key="--particles")
    from gamodel import io
    io.check_output_dir(args.out, args.overwrite)  # before the simulation, not after the drawing


def settings(args, case) -> dict:
    """The demo's settings (report.json's and report.html's settings table)."""
    return {"command": "gamodel demo", "motion": args.motion, "model": case.model, "fps": case.fps,
            "frames": case.n_frames, "duration_s": args.duration, "cameras": len(case.cams),
            "filter": args.filter, "particles": args.particles if args.filter == "pf" else None,
            "seed": args.seed, "association": "full", "lengths": "fit", "smooth": False,
            "initialisation": "automatic" if automatic_init_available() else "true first state",
            "simulator": dict(vars(case.settings)), "rig": dict(case.rig)}


def automatic_init_available() -> bool:
    import importlib.util
    return importlib.util.find_spec("gamodel.track.startup.init") is not None


def track(case, args):
    """Track the simulated detections with automatic initialisation (from the true first
    state only where this build has no initialiser; the report says so); (tracker, result)."""
    from gamodel.track.tracker import Tracker, TrackerConfig
    cfg = TrackerConfig().replace({"filter.kind": args.filter, "filter.n_particles": args.particles,
                                   "seed": args.seed,
                                   "outputs.keep_covariances": args.filter == "ekf",
                                   "outputs.keep_samples": args.filter == "pf"})
    from gamodel.commands.track_progress import TrackProgress
    tracker = Tracker(case.module, case.cams, case.fps, cfg)
    init = None
    if not automatic_init_available():
        Q = case.Q_true
        init = (Q[0], (Q[1] - Q[0]) * case.fps if len(Q) > 1 else None)
    bars = TrackProgress(case.n_frames, start_up=init is None, two_pass=False)
    try:
        return tracker, tracker.run(detections(case), init_state=init, progress=bars)
    finally:
        bars.close()


def detections(case):
    from gamodel import io
    res = case.result
    return io.Detections.from_arrays(res.frame, res.camera, res.uv, [c.name for c in case.cams],
                                     case.n_frames)


def write_outputs(folder: Path, case, tracker, result, sett: dict) -> dict:
    """Every file of the demo into ``folder`` (a fresh, empty folder); returns the metrics."""
    from gamodel import io
    from gamodel.commands.simulate import write_case
    from gamodel.evaluation import evaluate
    from gamodel.track.post import health, outputs
    write_case(case, folder, overwrite=True)  # fills the empty folder atomically
    report = outputs.run_report(case.module, result, sett)
    report["health"] = health.summary(result, detections(case), case.fps,
                                      case.module.MARKER_NAMES)  # as gamodel track's
    outputs.write_run(folder, case.module, tracker.pm, result, detections(case),
                      [c.name for c in case.cams], report, cams=case.cams)
    metrics = evaluate.evaluate(folder, folder)
    io.write_json(folder / "metrics.json", metrics)
    return metrics


def draw(folder: Path, case, tracker, result, metrics: dict, sett: dict) -> Path:
    """figures/*.png and report.html; returns the report's path."""
    from gamodel.evaluation import plots, report, viewer
    data = plots.from_memory(case.module, case.fps, result, case, metrics, {"settings": sett}, tracker.pm)
    (folder / "figures").mkdir()
    paths = plots.plot_run(data, folder / "figures")
    figs = [(p, plots.figure_title(p.name)) for p in paths]
    title = f"gamodel demo: {case.motion} ({case.model}), {len(case.cams)} cameras, {sett['filter'].upper()}"
    return report.write_report(folder / "report.html", title, sett, metrics, figs,
                               notes=_notes(case, metrics, sett), headline=report.headline(metrics),
                               view=viewer.report_view(data))


def _notes(case, metrics: dict, sett: dict) -> list:
    notes = [_summary(case, metrics)]
    if sett.get("initialisation") != "automatic":
        notes.append("This build has no automatic initialiser (gamodel.track.startup.init): the tracker "
                     "was started from the true first state.")
    return notes


def _summary(case, metrics: dict) -> str:
    def pct(key):
        v = metrics.get(key)
        return "-" if v is None else f"{100 * v:.2f} %"

    def mm(key):
        v = metrics.get(key)
        return "-" if v is None else f"{v:.2f} mm"
    return (f"{case.n_frames} frames ({case.n_frames / case.fps:.1f} s at {case.fps:g} fps): marker RMSE "
            f"{mm('rmse_mm')}, median {mm('median_mm')}, 95th percentile {mm('p95_mm')}; association "
            f"accuracy {pct('association_accuracy')}; coverage {pct('coverage')}; identity swaps "
            f"{metrics.get('swaps', '-')}; re-initialised at {metrics.get('reinitialised_frames', [])}; "
            f"{metrics.get('fps') or 0:.0f} frames/s")


def run(args) -> int:
    from gamodel import io
    from gamodel.data.sim.detections import simulate_case
    from gamodel.io import progress
    _check(args)
    if getattr(args, "markerless", False):
        return run_markerless(args)
    t0 = time.perf_counter()
    with progress.step(f"simulating {args.duration:g} s of {args.motion}"):
        case = simulate_case(args.motion, cameras=args.cameras, duration=args.duration,
                             seed=args.seed)
    sett = settings(args, case)
    tracker, result = track(case, args)
    with io.output_dir(args.out, overwrite=args.overwrite) as folder:
        with progress.step("writing the run and evaluating it against the truth"):
            metrics = write_outputs(folder, case, tracker, result, sett)
        draw(folder, case, tracker, result, metrics, sett)
    if not args.quiet:
        print(f"gamodel demo: {_summary(case, metrics)}")
        print(f"wrote {args.out}/ in {time.perf_counter() - t0:.1f} s; open {Path(args.out) / 'report.html'}")
    return 0


# ---------------------------------------------------------------------------- --markerless


def run_markerless(args) -> int:
    """``gamodel demo --markerless``: simulated walking keypoints (gamodel.markerless.simulate:
    BODY_25B, gamodel.data.sim.keypoint_noise's detector errors, a second person) written as
    OpenPose JSON folders with the calibration, tracked by ``gamodel track --keypoints`` into
    run/, scored against the truth beside per-frame triangulation (metrics.json), and drawn by
    ``gamodel plot`` (run/figures/: the figures and report.html with the 3D view)."""
    from gamodel import io
    from gamodel.io import progress
    from gamodel.markerless import simulate as sim

    t0 = time.perf_counter()
    with progress.step(f"simulating {args.duration:g} s of walking keypoints"):
        take = sim.simulate("body_25b", args.cameras, args.duration, 60.0, args.seed)
    with io.output_dir(args.out, overwrite=args.overwrite) as folder:
        _write_keypoint_inputs(folder, take)
        report = _track_keypoints(folder, take, args)
        metrics = _markerless_metrics(folder, take, report)
        io.write_json(folder / "metrics.json", metrics)
        with progress.step("drawing the run's figures and report.html"):
            _plot_run(folder / "run")
    if not args.quiet:
        print(f"gamodel demo --markerless: {_markerless_summary(metrics)}")
        print(f"wrote {args.out}/ in {time.perf_counter() - t0:.1f} s (run/ is gamodel track's); "
              f"open {Path(args.out) / 'run' / 'figures' / 'report.html'}")
    return 0


def _plot_run(run_dir: Path) -> None:
    """``gamodel plot`` on the run (its figures and report.html, with the 3D view), through
    the command's own parser."""
    import argparse

    from gamodel.commands import plot as plot_command

    sub = argparse.ArgumentParser().add_subparsers()
    plot_command.add_parser(sub)
    plot_command.run(sub.choices["plot"].parse_args([str(run_dir), "--quiet"]))


def _write_keypoint_inputs(folder: Path, take) -> None:
    """keypoints/<camera>_json/*.json, calib.toml and truth_markers.csv."""
    import numpy as np

    from gamodel import io
    from gamodel.data.sim import keypoint_noise
    from gamodel.markerless.layouts import keypoint_names
    from gamodel.vision.camera import save_calibration

    d, names = take.draws, keypoint_names("body_25b")
    keypoint_noise.write_openpose_json(folder / "keypoints", d.uv, d.conf,
                                       [c.name for c in take.cams], np.arange(len(names)),
                                       len(names), d.extra, d.subject_slot)
    save_calibration(folder / "calib.toml", take.cams)
    io.write_markers(folder / "truth_markers.csv", np.arange(len(take.truth)),
                     take.module.MARKER_NAMES, take.truth)


def _track_keypoints(folder: Path, take, args) -> dict:
    """``gamodel track --keypoints`` on the written take, through its own parser; report.json."""
    import argparse

    from gamodel.commands import track as track_command

    sub = argparse.ArgumentParser().add_subparsers()
    track_command.add_parser(sub)
    argv = ["--keypoints", str(folder / "keypoints"), "--layout", "body_25b", "--calib",
            str(folder / "calib.toml"), "--fps", str(take.fps), "--out", str(folder / "run"),
            "--filter", args.filter, "--seed", str(args.seed), "--quiet"]
    if args.filter == "pf":
        argv += ["--particles", str(args.particles)]
    return track_command.run_track(sub.choices["track"].parse_args(argv))


def _markerless_metrics(folder: Path, take, report: dict) -> dict:
    """The run's and per-frame triangulation's scores against the truth, and the run's
    bone-length CV and reprojection (report.json's markerless section)."""
    from gamodel import io
    from gamodel.markerless import simulate as sim

    X = io.read_markers(folder / "run" / "markers.csv", take.module.MARKER_NAMES).xyz
    ml = report["markerless"]
    return {"gamodel": sim.score(take, X), "triangulation": sim.score(take, sim.triangulated(take)),
            "frames": report["frames"], "frames_lost": report["frames_lost"],
            "frames_uncertain": report["frames_uncertain"], "bone_cv": ml["bone_cv"],
            "noise": ml["noise"], "people": ml["people"]}


def _markerless_summary(m: dict) -> str:
    g, t = m["gamodel"], m["triangulation"]
    return (f"{m['frames']} frames: keypoint RMSE {g['rmse_mm']:.1f} mm (per-frame triangulation "
            f"{t['rmse_mm']:.1f} mm, {100 * t['complete']:.1f} % estimated); "
            f"{m['frames_lost']} lost, {m['frames_uncertain']} flagged uncertain")
