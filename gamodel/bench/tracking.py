"""Tracking benchmark: ``gamodel bench --only tracking`` (rows) or ``python -m gamodel.bench.tracking``.

On the simulator's defaults (3 cameras, 0.5 px noise, P_D0 0.95, 1 false alarm per camera per
frame, self-occlusion on) for walking and tap_dance (two_legs) and golf (two_arms), 20 s each
(``quick``: 3 s), runs in one process: the EKF with the paper's association, the EKF + RTS
smoother, the particle filter (500) and the nearest-neighbour baseline with the same EKF, and
prints one table: association accuracy, marker RMSE / median / p95 (mm), identity swaps, lost
frames, frames per second and the per-stage time (us per frame); plus the EKF from the automatic
start-up (lengths fitted) as ``EKF-auto``. Then the acceptance checks of
issue 4. One core: OpenBLAS is limited to one thread while the filters run, so the process's CPU
time is one core's time; the speed targets are checked on it (``cpufps``), since the wall clock
also counts whatever else the machine runs.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from gamodel.evaluation import evaluate
from gamodel.data.sim.detections import simulate_case
from gamodel.track.association import associator as association
from gamodel.track.post.outputs import LOST, marker_positions, smooth
from gamodel.track.tracker import Tracker, TrackerConfig, default_associator

MOTIONS = ("walking", "tap_dance", "golf")
METHODS = (  # label, filter settings, associator, smooth, start (truth | auto)
    ("EKF", {"filter.kind": "ekf"}, "full", False, "truth"),
    ("EKF+RTS", {"filter.kind": "ekf", "outputs.keep_covariances": True}, "full", True, "truth"),
    ("PF(500)", {"filter.kind": "pf", "filter.n_particles": 500}, "full", False, "truth"),
    ("NN+EKF", {"filter.kind": "ekf"}, "nn", False, "truth"),
    ("EKF-auto", {"filter.kind": "ekf"}, "full", False, "auto"),
)


def _initial_state(case, start: str = "truth"):
    """The true first state (q, q_dot) for "truth"; None (automatic start-up, lengths fitted)
    for "auto" when gamodel.track.startup.init exists (else the truth again)."""
    if start == "auto":
        try:
            import gamodel.track.startup.init  # noqa: F401 (only whether it exists)

            return None
        except ImportError:
            pass
    Q = case.Q_true
    return Q[0], (Q[1] - Q[0]) * case.fps


def label_arrays(case, assign):
    """Per detection: frame, camera, true and estimated marker names ('' = false alarm / none)."""
    names = np.array(list(case.module.MARKER_NAMES) + [""], dtype=object)
    frames, cams, true_m, est_m = [], [], [], []
    for k, per in enumerate(case.labels):
        for m, lab in enumerate(per):
            got = np.full(len(lab), -1)
            a = assign[k, m]
            got[a[a >= 0]] = np.flatnonzero(a >= 0)
            frames.append(np.full(len(lab), k))
            cams += [m] * len(lab)
            true_m.append(names[lab]), est_m.append(names[got])
    cat = np.concatenate
    return cat(frames), np.array(cams), cat(true_m), cat(est_m)


def score(case, res, seconds: float, cpu_seconds: float | None = None) -> dict:
    """Metrics of one run (the same definitions as gamodel evaluate)."""
    X = marker_positions(case.module, res)
    err = 1000.0 * np.linalg.norm(X - case.markers_true, axis=-1)
    row = evaluate.error_stats(err, case.markers_true)
    frames, cams, true_m, est_m = label_arrays(case, res.assign)
    row.update(evaluate.association_stats(true_m, est_m))
    row.update(evaluate.swap_stats(evaluate.swap_runs(frames, cams, true_m, est_m)))
    T, tm = len(res.frames), res.timings
    tracking = seconds - tm.get("initialisation", 0.0)  # start-up excluded from frames/s
    row.update(lost=int((res.status == LOST).sum()), reinit=len(res.reinit_frames),
               fps=T / tracking)
    cpu = (seconds - tm.get("initialisation", 0.0) if cpu_seconds is None
           else cpu_seconds - tm.get("initialisation_cpu", 0.0))
    row["cpu_fps"] = T / max(cpu, 1e-9)
    for key, name in (("prediction", "pred"), ("occlusion", "occl"), ("association", "assoc"),
                      ("assoc.combine", "comb"), ("update", "upd")):
        row[name + "_us"] = tm.get(key, 0.0) / T * 1e6
    return row


def run_method(case, method) -> dict:
    label, cfg, assoc, do_smooth, start = method
    init = _initial_state(case, start)
    config = TrackerConfig().replace(cfg)
    kind = (association.NearestNeighbourAssociator() if assoc == "nn" else   # as the tracker's own
            default_associator(config, case.module))
    tr = Tracker(case.module, case.cams, case.fps, config, associator=kind)
    t0, c0 = time.perf_counter(), time.process_time()
    res = tr.run(case.detections, init_state=init)
    if do_smooth:
        res = smooth(res, tr.pm)
    return score(case, res, time.perf_counter() - t0, time.process_time() - c0)


HEADER = (f"{'motion':<10}{'method':<9}{'assoc%':>8}{'RMSE':>7}{'med':>6}{'p95':>7}{'swaps':>6}"
          f"{'>2f':>4}{'maxf':>5}{'lost':>5}{'fps':>7}{'cpufps':>7}{'pred':>6}{'occl':>6}{'assoc':>7}"
          f"{'comb':>6}{'upd':>6}")


def format_row(motion: str, label: str, r: dict) -> str:
    def f(v, spec):
        return format(v, spec) if v is not None else "-".rjust(int(spec.split(".")[0]))

    return (f"{motion:<10}{label:<9}{f(100 * (r['association_accuracy'] or 0), '8.2f')}"
            f"{f(r['rmse_mm'], '7.2f')}{f(r['median_mm'], '6.2f')}{f(r['p95_mm'], '7.2f')}"
            f"{r['swaps']:>6d}{r['swaps_over_2_frames']:>4d}{r['swap_max_frames']:>5d}"
            f"{r['lost']:>5d}{r['fps']:>7.0f}{r['cpu_fps']:>7.0f}{r['pred_us']:>6.0f}{r['occl_us']:>6.0f}"
            f"{r['assoc_us']:>7.0f}{r['comb_us']:>6.0f}{r['upd_us']:>6.0f}")


def acceptance(results: dict) -> list[str]:
    """Issue 4's targets, one line each, PASS or FAIL."""
    lines = []
    for motion, rows in results.items():
        if any(r is None for r in rows.values()):
            failed = [k for k, r in rows.items() if r is None]
            lines.append(f"{motion:<10}FAIL: {', '.join(failed)} crashed")
            rows = {k: r for k, r in rows.items() if r is not None}
        if not {"EKF", "EKF+RTS", "PF(500)", "NN+EKF"} <= set(rows):
            continue
        e, s, p, n = rows["EKF"], rows["EKF+RTS"], rows["PF(500)"], rows["NN+EKF"]
        checks = [
            ("EKF assoc >= 99.5 %", e["association_accuracy"] >= 0.995),
            ("EKF RMSE <= 5 mm", (e["rmse_mm"] or 1e9) <= 5.0),
            ("EKF no loss", e["lost"] == 0),
            ("EKF no swap > 2 frames", e["swaps_over_2_frames"] == 0),
            ("smoother lower", (s["rmse_mm"] or 1e9) < (e["rmse_mm"] or 0)),
            ("PF no loss", p["lost"] == 0),
        ]
        if motion == "tap_dance":
            checks.append(("full beats NN (assoc)", e["association_accuracy"] > n["association_accuracy"]))
        if motion in ("walking", "tap_dance"):
            checks += [("EKF >= 1000 cpu-fps", e["cpu_fps"] >= 1000),
                       ("PF >= 150 cpu-fps", p["cpu_fps"] >= 150)]
        lines.append(f"{motion:<10}" + "  ".join(f"{name}: {'PASS' if ok else 'FAIL'}"
                                                 for name, ok in checks))
        lines.append(f"{'':<10}PF time per frame / EKF (CPU): {e['cpu_fps'] / p['cpu_fps']:.1f}x")
    return lines


def main(quick: bool = False) -> int:
    duration = 3.0 if quick else 20.0
    print(f"tracking benchmark: {duration:g} s per motion at 60 fps, 3 cameras, simulator defaults; "
          "times in us per frame (wall clock, association included); fps = frames per wall-clock "
          "second, cpufps = per CPU second of this process (less sensitive to other load)")
    print(HEADER)
    results = {}
    for motion in MOTIONS:
        case = simulate_case(motion, duration=duration, seed=0)
        results[motion] = {}
        for method in METHODS:
            try:
                r = run_method(case, method)
            except Exception as err:  # a crash is a result too: report it, run the rest
                print(f"{motion:<10}{method[0]:<9}FAILED: {type(err).__name__}: {err}", flush=True)
                results[motion][method[0]] = None
                continue
            results[motion][method[0]] = r
            print(format_row(motion, method[0], r), flush=True)
    print("start: the true first state and the model's lengths, except EKF-auto (automatic "
          "start-up, lengths fitted); frames/s exclude the start-up")
    print("\n".join(acceptance(results)))
    return 0


if __name__ == "__main__":
    sys.exit(main(quick="--quick" in sys.argv[1:]))
