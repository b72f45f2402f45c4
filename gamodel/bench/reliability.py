"""Issue 7's long and hostile runs, as a benchmark that prints its figures (not a timed test).

* long run: a simulated walking take of 100,000 frames tracked by the EKF; per block of frames it
  reports speed, resident memory, the symmetry error and smallest eigenvalue of P, and marker RMSE;
* stress: 30 % dropped markers, 10 false alarms per camera per frame, one camera dark for 5 s and a
  50-frame burst with no detections at all, tracked with automatic (re-)initialisation.

Run: ``gamodel bench --only reliability [--quick] [--json FILE]`` (the rows) or
``python -m gamodel.bench.reliability [--frames N] [--quick]`` (the printed report).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from gamodel.track.post.outputs import LOST


def rss_mb() -> tuple[float, float]:
    """(current, peak) resident set size of this process in MiB (Linux /proc)."""
    fields = {}
    with open("/proc/self/status") as f:
        for line in f:
            key, _, value = line.partition(":")
            fields[key] = value
    return (float(fields["VmRSS"].split()[0]) / 1024, float(fields["VmHWM"].split()[0]) / 1024)


def _tracker(case, fit_lengths=False):
    from gamodel.track.tracker import Tracker, TrackerConfig

    return Tracker(case.module, case.cams, case.fps, TrackerConfig().replace("startup.fit_lengths", fit_lengths))


def _start(case):
    q0 = case.Q_true[0]
    return q0, (case.Q_true[1] - q0) * case.fps


def _marker_error_mm(case, result) -> np.ndarray:
    """(T, N) per-frame marker error in mm (NaN where not estimated)."""
    nq = case.module.N_STATE
    q = result.x[:, :nq]
    est = np.full(case.markers_true.shape, np.nan)
    ok = np.isfinite(q).all(axis=1)
    est[ok] = case.module.markers_batch(q[ok], result.p)
    return np.linalg.norm(est - case.markers_true, axis=-1) * 1e3


class _BlockProbe:
    """Progress callback recording speed, memory and the health of P every ``block`` frames."""

    def __init__(self, tracker, block: int):
        self.tracker, self.block, self.rows = tracker, block, []
        self.t0 = time.perf_counter()

    def __call__(self, k: int, T: int) -> None:
        if (k + 1) % self.block and k != T - 1:
            return
        now = time.perf_counter()
        P = np.asarray(self.tracker.stage.P)
        sym = float(np.abs(P - P.T).max())
        eig = float(np.linalg.eigvalsh(0.5 * (P + P.T)).min())
        start = self.rows[-1]["frame"] if self.rows else 0
        self.rows.append({"frame": k + 1, "fps": (k + 1 - start) / (now - self.t0),
                          "rss_mb": rss_mb()[0], "P_asym": sym, "P_min_eig": eig})
        self.t0 = now


def long_run(frames: int = 100_000, block: int = 10_000, seed: int = 0) -> dict:
    """Track a ``frames``-long simulated walking take; returns per-block rows and a summary."""
    from gamodel.data.sim.detections import simulate_case

    t0 = time.perf_counter()
    case = simulate_case("walking", frames=frames, seed=seed)
    sim_s = time.perf_counter() - t0
    tracker = _tracker(case)
    probe = _BlockProbe(tracker, block)
    result = tracker.run(case.detections, init_state=_start(case), progress=probe)
    err = _marker_error_mm(case, result)
    for row in probe.rows:
        lo = row["frame"] - block if row["frame"] % block == 0 else row["frame"] - row["frame"] % block
        row["rmse_mm"] = float(np.sqrt(np.nanmean(err[lo:row["frame"]] ** 2)))
    fps = [r["fps"] for r in probe.rows]
    return {"frames": frames, "simulate_s": sim_s, "blocks": probe.rows,
            "nan_frames": int((~np.isfinite(result.x).all(axis=1)).sum()),
            "lost_frames": int((result.status == LOST).sum()),
            "reinit_frames": list(result.reinit_frames), "peak_rss_mb": rss_mb()[1],
            "speed_drift": (fps[-1] - fps[0]) / fps[0] if len(fps) > 1 else 0.0}


def stress(duration: float = 30.0, fps: float = 60.0, seed: int = 1) -> dict:
    """30 % dropped markers, 10 false alarms/camera/frame, camera 0 dark for 5 s, 50 blank frames."""
    from gamodel.data.sim.detections import simulate_case

    case = simulate_case("walking", duration=duration, fps=fps, seed=seed, p_detect=0.7,
                         false_alarms=10.0)
    T = len(case.detections)
    dark = range(int(5 * fps), int(10 * fps))
    blank = range(int(15 * fps), int(15 * fps) + 50)
    dets = [list(frame) for frame in case.detections]
    for k in dark:
        dets[k][0] = np.zeros((0, 2))
    for k in blank:
        dets[k] = [np.zeros((0, 2)) for _ in dets[k]]
    tracker = _tracker(case, fit_lengths=True)
    t0 = time.perf_counter()
    result = tracker.run(dets)
    wall = time.perf_counter() - t0
    err = _marker_error_mm(case, result)
    outside = np.ones(T, bool)
    outside[list(blank)] = False
    return {"frames": T, "fps": T / wall, "reinit_frames": list(result.reinit_frames),
            "tracked_frames": int(np.isfinite(err).all(axis=1).sum()),
            "rmse_mm_tracked": float(np.sqrt(np.nanmean(err[outside] ** 2))),
            "dark_camera_frames": [dark.start, dark.stop], "blank_frames": [blank.start, blank.stop]}


def print_long(res: dict) -> None:
    print(f"long run: {res['frames']} frames (simulated in {res['simulate_s']:.1f} s)")
    print(f"{'frames':>8} {'fps':>8} {'RSS MiB':>8} {'|P-P^T|':>9} {'min eig P':>10} {'RMSE mm':>8}")
    for r in res["blocks"]:
        print(f"{r['frame']:>8} {r['fps']:>8.0f} {r['rss_mb']:>8.1f} {r['P_asym']:>9.1e} "
              f"{r['P_min_eig']:>10.2e} {r['rmse_mm']:>8.2f}")
    print(f"NaN frames {res['nan_frames']}, lost frames {res['lost_frames']}, re-initialisations {len(res['reinit_frames'])}, "
          f"peak RSS {res['peak_rss_mb']:.0f} MiB, speed drift first->last block "
          f"{100 * res['speed_drift']:+.1f} %")


def print_stress(res: dict) -> None:
    print(f"stress: {res['frames']} frames at {res['fps']:.0f} frames/s; camera 0 dark over frames "
          f"{res['dark_camera_frames']}, no detections over {res['blank_frames']}")
    print(f"re-initialised at {res['reinit_frames']}; frames with an estimate "
          f"{res['tracked_frames']}/{res['frames']}; RMSE outside the blank burst "
          f"{res['rmse_mm_tracked']:.2f} mm")


def long_rows(res: dict) -> list:
    """The long run as table rows: one per block, then its totals."""
    out = [{"section": "long run", "item": f"{r['frame']} frames", "frames/s": r["fps"],
            "RSS MiB": r["rss_mb"], "|P-P^T|": r["P_asym"], "min eig P": r["P_min_eig"],
            "RMSE mm": r["rmse_mm"]} for r in res["blocks"]]
    out.append({"section": "long run", "item": "total", "frames": res["frames"],
                "simulate s": res["simulate_s"], "NaN frames": res["nan_frames"],
                "lost": res["lost_frames"], "re-initialisations": len(res["reinit_frames"]),
                "peak RSS MiB": res["peak_rss_mb"], "speed drift %": 100 * res["speed_drift"]})
    return out


def stress_row(res: dict) -> dict:
    """The stress take as one table row."""
    return {"section": "stress", "item": "auto start, dark camera, blank burst",
            "frames": res["frames"], "frames/s": res["fps"],
            "re-initialised at": " ".join(map(str, res["reinit_frames"])),
            "frames with an estimate": res["tracked_frames"], "RMSE mm": res["rmse_mm_tracked"],
            "note": f"camera 0 dark over frames {res['dark_camera_frames']}, no detections over "
                    f"{res['blank_frames']}; RMSE outside the blank burst"}


def rows(quick: bool = False) -> list:
    """Every row (``gamodel bench --only reliability``); quick: 10,000 frames, a 20 s stress take."""
    frames = 10_000 if quick else 100_000
    return long_rows(long_run(frames, block=frames // 10)) + [stress_row(stress(20.0 if quick else 30.0))]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=100_000)
    ap.add_argument("--quick", action="store_true", help="10,000 frames and a 20 s stress take")
    args = ap.parse_args(argv)
    frames = 10_000 if args.quick else args.frames
    print_long(long_run(frames, block=max(frames // 10, 1)))
    print_stress(stress(20.0 if args.quick else 30.0))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
