"""Generalisation benchmark (``gamodel bench --only generalisation``): takes whose truth is not
the tracker's own model, tracked label-free with the default ``gamodel track``.

Simulated draws: for each of the paper's motions (walking, tap dance, golf), DRAWS seeded takes
(gamodel.data.sim.detections.simulate_case with subject, heading, rig, up axis and detector all
"random": segment lengths 0.75-1.25x the YAML values, left and right apart, markers up to 3 cm
off, other limb radii; walking along a circle or a figure of eight at any heading; 3-12 real
mocap cameras; a Z-up or Y-up world; 0.3-1.5 px noise with outliers, marker balls, merges,
reflections). Real recordings: every shared recording rendered into 3-, 4- and 8-camera rings and
the real Qualisys rig at a random heading (gamodel.bench.generalisation_real).

Each take is tracked as a user would: the options of ``gamodel track`` at their defaults (the
model's YAML values, its own start-up and refit; nothing of the take's draw is given), once with
the paper's association ("full") and once with ``--association nn`` (nearest neighbour); the
labelled oracle (gamodel.data.oracle: multi-view triangulation of the truly associated
detections) runs on the same detections in the same run. The figures of a run are in
gamodel.bench.generalisation_metrics (RMSE, p95, coverage, silent failures: bad frames the
tracker vouched for); association accuracy and swaps as the real-data benchmark counts them.

Rows (JSON): ``kind`` "draw" (one simulated take and method), "real" (one real take and method)
and "aggregate" (per motion or recording and method, and over all of them): pooled errors, the
oracle's, their ratio, sustained swaps, lost, bad and silent frames, frames per second.

The takes run on a local Dask cluster, one single-threaded worker per core
($GAMODEL_BENCH_WORKERS); a take already run by the same code is read back from
gamodel.bench.generalisation_cache (``GAMODEL_BENCH_RESUME=0`` runs every take again), so its
frames/s are those of the run that made it. ``GAMODEL_BENCH_KEPT_ONLY=1`` makes the table of
the kept takes only, naming the takes it leaves out (a run cut short).
"""

from __future__ import annotations

import os
import sys
import time
from dataclasses import replace

import numpy as np

from gamodel.bench import generalisation_metrics as gm
from gamodel.bench.realdata_metrics import swaps

MOTIONS = ("walking", "tap_dance", "golf")
DRAWS, QUICK_DRAWS = 30, 2
DURATION, QUICK_DURATION = 3.0, 2.0  # seconds of each simulated take at 60 frames/s
# The real takes' recording frames (first, stop): a part of each generalisation_real window that
# holds its hardest motion, at most REAL_FRAMES long, so the whole suite runs in well under an
# hour on two cores (a take the tracker loses costs ~20x one it keeps: re-initialisations);
# recordings not named use their window's first REAL_FRAMES; --quick: the first QUICK_REAL_FRAMES.
REAL_FRAMES, QUICK_REAL_FRAMES = 360, 120
QUICK_RIGS = ("ring3", "qualisys4")
REAL_WINDOWS = {
    "hdm05_walk": (3420, 3780),   # the upright walk into its turn
    "cmu_karate": (1040, 1400),   # stepping into the first two kicks (~1120, ~1360)
    "hdm05_arms": (4320, 4680),   # the steps (the legs' only motion), arms moving beside them
    "tennis_serve": (100, 460),   # the first two serves (~150, ~350) at 50 Hz
}
METHODS = (("full", "full"), ("NN", "nn"))  # table name, gamodel track --association
RANDOM = dict(subject="random", heading="random", rig="random", up="random", detector="random")


def draw_case(motion: str, seed: int, duration: float):
    """One simulated take with every scene element drawn from ``seed``."""
    from gamodel.data.sim.detections import simulate_case
    return simulate_case(motion, seed=seed, duration=duration, **RANDOM)


def track_args(model: str, fps: float, association: str):
    """The namespace ``gamodel track`` parses for a run at its defaults (the file flags are
    placeholders: the take is passed in memory)."""
    from gamodel.cli import build_parser
    argv = ["track", "--model", str(model), "--calib", "calib.toml", "--detections",
            "detections.csv", "--fps", repr(float(fps)), "--out", "out", "--quiet",
            "--association", association]
    return build_parser().parse_args(argv)


def detections_of(case):
    """The take's detections as ``gamodel track`` reads them from detections.csv."""
    from gamodel import io
    res = case.result
    return io.Detections.from_arrays(res.frame, res.camera, res.uv, [c.name for c in case.cams],
                                     case.n_frames)


def track_default(module, model: str, case, association: str):
    """(TrackResult, wall s, cpu s, the module in the calibration's world) of the default
    ``gamodel track`` on a take (its up axis found from the cameras, as gamodel track does)."""
    from gamodel.commands import track as cmd
    args = track_args(model, case.fps, association)
    cfg = cmd.tracker_config(args)
    wall, cpu = time.perf_counter(), time.process_time()
    result, _, _, up = cmd.track_take(args, cfg, module, case.cams, detections_of(case), None, None)
    return (result, time.perf_counter() - wall, time.process_time() - cpu,
            cmd.world_module(module, up))


def oracle_estimate(case, n_marker: int) -> np.ndarray:
    """The labelled oracle's markers (T, N, 3) from the take's own detection rows."""
    from gamodel.data import oracle
    res = case.result
    return oracle.oracle_markers(case.cams, res.frame, res.camera, res.uv, res.label,
                                 case.n_frames, n_marker).xyz


def method_run(module, model: str, case, association: str, d_orc: np.ndarray) -> dict:
    """A method's figures on a take (module docstring), with its (T, N) distances under "_d"."""
    from gamodel.track.post.outputs import marker_positions
    try:
        result, wall, cpu, seen = track_default(module, model, case, association)
    except Exception as err:  # a crash is a result: reported in the row, the rest still run
        return {"error": f"{type(err).__name__}: {err}"[:160]}
    X = marker_positions(seen, result)
    d = gm.distances_mm(X, case.markers_true)
    d_ref = gm.distances_mm(refined(seen, result, case, X), case.markers_true)
    n_swaps, sustained, right = swaps(case, result.assign, module.MARKER_NAMES)
    out = {**gm.error_figures(d, case.markers_true), **gm.health_figures(d, result.status, d_orc),
           "assoc %": 100.0 * right, "swaps": n_swaps, "sustained": sustained,
           "lost": int((result.status == gm.LOST).sum()),
           "frames/s": case.n_frames / wall, "cpu frames/s": case.n_frames / max(cpu, 1e-9)}
    out.update({f"refined {k}": v for k, v in gm.error_figures(d_ref, case.markers_true).items()
                if k != "coverage"})
    out["_d"], out["_dref"] = d, d_ref
    return out


def refined(module, result, case, X) -> np.ndarray:
    """(T, N, 3) the run's markers_refined.csv (gamodel.track.post.refine: each marker's
    assigned detections fused with the model), what a user reads besides the model's markers."""
    from gamodel.track.post.outputs import refined_markers
    return refined_markers(module, result, detections_of(case), case.cams, X).xyz


def take_rows(module, model: str, case, base: dict) -> list:
    """The rows of one take: each method, with the oracle's figures beside; "_d" and "_truth"
    keep the arrays for the aggregates (dropped before the JSON)."""
    d_orc = gm.distances_mm(oracle_estimate(case, module.N_MARKER), case.markers_true)
    orc = gm.error_figures(d_orc, case.markers_true)
    rows = []
    for name, association in METHODS:
        r = method_run(module, model, case, association, d_orc)
        rows.append({**base, "method": name, **r, "oracle RMSE mm": orc["RMSE mm"],
                     "oracle coverage": orc["coverage"],
                     "ratio": gm.ratio(r.get("RMSE mm"), orc["RMSE mm"]),
                     "refined ratio": gm.ratio(r.get("refined RMSE mm"), orc["RMSE mm"]),
                     "_orc": d_orc, "_truth": case.markers_true})
    return rows


def draw_summary(case) -> dict:
    """What was drawn for a simulated take, in a few columns (the whole draw is in case.draw)."""
    draw = getattr(case, "draw", None) or {}
    path, det = draw.get("path") or {}, draw.get("detector") or {}
    scales = list(((draw.get("subject") or {}).get("length_scales") or {}).values())
    return {"heading deg": path.get("start_heading_deg"), "path": path.get("kind"),
            "cameras": len(case.cams), "up": draw.get("up", "z"),
            "noise px": det.get("noise_px", case.settings.noise_px),
            "scale min": min(scales) if scales else None,
            "scale max": max(scales) if scales else None}


def draw_task(motion: str, i: int, quick: bool) -> list:
    """The rows of simulated draw ``i`` of ``motion`` (kind "draw")."""
    from gamodel.runtime import loader
    seed = 1000 * (MOTIONS.index(motion) + 1) + i
    case = draw_case(motion, seed, QUICK_DURATION if quick else DURATION)
    base = {"kind": "draw", "set": motion, "take": f"{motion} #{i}", "seed": seed,
            **draw_summary(case)}
    return take_rows(loader.load(case.model), case.model, case, base)


def real_task(name: str, rig: str, quick: bool) -> list:
    """The rows of one shared recording rendered into one rig (kind "real")."""
    from gamodel.bench import generalisation_real as real
    from gamodel.runtime import loader
    rec = next(r for r in real.recordings() if r.name == name)
    take = real.render_take(replace(rec, frames=real_window(rec, quick)), real.load(rec), rig)
    a, b = take.draw["frames"]
    base = {"kind": "real", "set": take.name, "take": f"{take.name} {take.rig}", "rig": take.rig,
            "model": take.model, "window": f"{a}-{b}", "heading deg": take.draw.get("heading_deg"),
            "cameras": len(take.case.cams)}
    return take_rows(loader.load(take.model), take.model, take.case, base)


def real_window(rec, quick: bool) -> tuple:
    """(first, stop) recording frames of a recording's real takes (REAL_WINDOWS)."""
    a, b = REAL_WINDOWS.get(rec.name, rec.frames)
    n = QUICK_REAL_FRAMES if quick else REAL_FRAMES
    return a, min(b, a + n, rec.frames[1])


def tasks(quick: bool) -> list:
    """(function, arguments) of every take: the draws of the motions interleaved, then every
    recording x rig (none without ../shared), one rig after another. The draws come first: a real
    take the tracker loses costs minutes of CPU (each re-initialisation is a labelling search),
    so a run cut short has the draws of every motion alike and the real takes it reached."""
    from gamodel.bench import generalisation_real as real
    n = QUICK_DRAWS if quick else DRAWS
    out = [(draw_task, (m, i, quick)) for i in range(n) for m in MOTIONS]
    if (real.SHARED / "mocap").is_dir():
        rigs = QUICK_RIGS if quick else real.RIGS
        out += [(real_task, (r.name, rig, quick)) for rig in rigs for r in real.recordings()]
    return out


def workers() -> int:
    """Takes run at once: $GAMODEL_BENCH_WORKERS, else one per core."""
    return max(1, int(os.environ.get("GAMODEL_BENCH_WORKERS") or os.cpu_count() or 1))


def run_tasks(jobs: list, n_workers: int, log=print, store=None) -> list:
    """Every job's rows, in the jobs' order: on a local Dask cluster of ``n_workers`` single-
    threaded processes (each take is independent), or in this process for one worker; with a
    ``store`` folder (gamodel.bench.generalisation_cache) a take done by an earlier run of the
    same code is read back instead of run again."""
    from gamodel.bench.generalisation_cache import cached, is_kept
    skipped = []
    if store is not None and os.environ.get("GAMODEL_BENCH_KEPT_ONLY") == "1":
        skipped = [not_run(f, a) for f, a in jobs if not is_kept(store, f, *a)]
        jobs = [(f, a) for f, a in jobs if is_kept(store, f, *a)]
        log(f"bench generalisation: {len(jobs)} kept takes read back, {len(skipped)} not run")
    jobs = [(cached, (store, f) + tuple(a)) for f, a in jobs]
    return _run(jobs, n_workers, log) + skipped


def not_run(f, args) -> dict:
    """The row of a take a cut-short run did not reach (kind "not run")."""
    kind = "draw" if f is draw_task else "real"
    name = f"{args[0]} #{args[1]}" if kind == "draw" else f"{args[0]} {args[1]}"
    return {"kind": "not run", "of": kind, "set": args[0], "take": name,
            "error": "not run: the run was cut short"}


def _run(jobs: list, n_workers: int, log) -> list:
    """run_tasks' work: the jobs in this process or on a local Dask cluster."""
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:  # the [batch] extra is not installed: one take after another
        n_workers = 1
    if n_workers <= 1 or len(jobs) <= 1:
        return [row for f, a in jobs for row in _logged(f, a, log)]
    with LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        futures = [client.submit(f, *a, pure=False) for f, a in jobs]
        for k, fut in enumerate(as_completed(futures), 1):
            log(f"bench generalisation: {k}/{len(jobs)} takes done")
        return [row for fut in futures for row in fut.result()]


def _logged(f, args, log) -> list:
    out = f(*args)
    log(f"bench generalisation: {args[1].__name__}{args[2:]} done")
    return out


AGG_SUMS = ("bad frames", "silent", "flagged good", "frames", "lost", "sustained", "swaps")


def aggregate(rows: list, name: str, method: str) -> dict:
    """One aggregate row over the runs ``rows`` of one method (pooled errors, sums, medians)."""
    ok = [r for r in rows if "error" not in r]
    mine, orc = gm.pooled([r["_d"] for r in ok], [r["_truth"] for r in ok]), gm.pooled(
        [r["_orc"] for r in ok], [r["_truth"] for r in ok])
    ref = gm.pooled([r["_dref"] for r in ok if "_dref" in r], [r["_truth"] for r in ok if "_dref" in r])
    ratios = [r["ratio"] for r in ok if r.get("ratio") is not None]
    out = {"kind": "aggregate", "set": name, "method": method, "takes": len(rows),
           "crashed": len(rows) - len(ok), "fully tracked": sum(r["lost"] == 0 for r in ok),
           "RMSE mm": mine["RMSE mm"], "p95 mm": mine["p95 mm"], "oracle RMSE mm": orc["RMSE mm"],
           "ratio": gm.ratio(mine["RMSE mm"], orc["RMSE mm"]),
           "refined RMSE mm": ref["RMSE mm"], "refined ratio": gm.ratio(ref["RMSE mm"], orc["RMSE mm"]),
           "ratio median": float(np.median(ratios)) if ratios else None,
           "ratio max": max(ratios) if ratios else None, "coverage": mine["coverage"],
           "oracle coverage": orc["coverage"],
           "assoc %": float(np.mean([r["assoc %"] for r in ok])) if ok else None,
           "takes with sustained swaps": sum(r["sustained"] > 0 for r in ok)}
    out.update({k: sum(r[k] for r in ok) for k in AGG_SUMS})
    out["silent %"] = 100.0 * out["silent"] / out["frames"] if out["frames"] else None
    out["frames/s"] = float(np.median([r["frames/s"] for r in ok])) if ok else None
    return out


def aggregates(rows: list) -> list:
    """Aggregate rows per set (motion / recording) and method, then over all draws and all real
    takes."""
    out = []
    for kind, label in (("draw", "all simulated"), ("real", "all real")):
        mine = [r for r in rows if r["kind"] == kind]
        absent = [r for r in rows if r["kind"] == "not run" and r["of"] == kind]
        sets = list(dict.fromkeys(r["set"] for r in mine + absent))
        for method, _ in METHODS:
            for s in sets:
                out.append({**aggregate([r for r in mine if r["set"] == s and
                                         r["method"] == method], s, method),
                            "not run": sum(r["set"] == s for r in absent)})
            if len(sets) > 1:
                out.append({**aggregate([r for r in mine if r["method"] == method], label,
                                        method), "not run": len(absent)})
    return out


def public(row: dict) -> dict:
    """A row without its arrays (what the JSON keeps)."""
    return {k: v for k, v in row.items() if not k.startswith("_")}


def rows(quick: bool = False, n_workers: int | None = None) -> list:
    """Every row of the benchmark: aggregates first, then the draws and real takes."""
    log = lambda text: print(text, file=sys.stderr, flush=True)  # noqa: E731
    from gamodel.bench.generalisation_cache import folder
    store = folder() if os.environ.get("GAMODEL_BENCH_RESUME", "1") != "0" else None
    runs = run_tasks(tasks(quick), workers() if n_workers is None else n_workers, log, store)
    return [public(r) for r in aggregates(runs) + runs]
