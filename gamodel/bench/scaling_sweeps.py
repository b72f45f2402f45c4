"""The scaling benchmark's other sweeps (issue 18): markers, particles, and the per-frame floor.

Rows of ``gamodel bench --only scaling`` beside the camera and false-alarm sweeps of
:mod:`gamodel.bench.scaling`, measured in the same run:

* ``markers``: the EKF on 12 cameras, two_legs (8 markers) and full_body (22 markers) driven by
  the same walk (full_body's leg states take the walk's angles, its arms stay at the YAML pose).
* ``particles``: the particle filter (linearised proposal) on 3 cameras, 500 to 20,000
  particles; per-stage CPU us per frame and the cost per particle relative to 500 particles
  (1.0: linear).
* ``floor``: what one frame of two_legs on 3 cameras cannot cost less than, measured here: one
  generated-C call of H and its Jacobian for every camera x marker pair, plus one LAPACK Kalman
  predict and update of the sizes a frame has (``gamodel.track.filters.ekf.EKF``); and the
  tracker's whole frame (CPU) against it.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from gamodel.bench.tracking import score
from gamodel.track.tracker import Tracker, TrackerConfig, default_associator

STAGES = (("pred us", "prediction"), ("occl us", "occlusion"), ("assoc us", "association"),
          ("score us", "assoc.independent"), ("upd us", "update"))
MARKER_MODELS, MARKER_CAMERAS = ("two_legs", "full_body"), 12
PARTICLES, QUICK_PARTICLES, PF_CAMERAS = (500, 2000, 5000, 10000, 20000), (500, 2000, 5000), 3
PF_FRAMES = 120  # frames of each particle row (the 20,000-particle row takes ~1 min)


class CpuTimed:
    """An associator with the CPU seconds of its calls counted in ``cpu`` (the tracker's stage
    timings are wall clock, which other load on the machine inflates); else the associator."""

    def __init__(self, inner):
        self.inner, self.cpu = inner, 0.0

    def associate(self, *args):
        t0 = time.process_time()
        out = self.inner.associate(*args)
        self.cpu += time.process_time() - t0
        return out

    def __getattr__(self, name):
        return getattr(self.__dict__["inner"], name)


def run_case(case, changes: dict) -> dict:
    """A row's figures: the tracker (TrackerConfig with ``changes``) on a simulated take, started
    from the true first state: CPU frames/s, the association's CPU, per-stage us per frame,
    accuracy."""
    config = TrackerConfig().replace(changes)
    assoc = CpuTimed(default_associator(config, case.module))
    tr = Tracker(case.module, case.cams, case.fps, config, associator=assoc)
    Q = case.Q_true
    t0, c0 = time.perf_counter(), time.process_time()   # Tracker.run limits BLAS to one thread
    res = tr.run(case.detections, init_state=(Q[0], (Q[1] - Q[0]) * case.fps))
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    r = score(case, res, wall, cpu)
    n = len(res.frames)
    row = {"frames": n, "cpu frames/s": r["cpu_fps"], "assoc cpu us": 1e6 * assoc.cpu / n,
           "assoc frames/s": n / max(assoc.cpu, 1e-12)}
    row.update({name: 1e6 * res.timings.get(key, 0.0) / n for name, key in STAGES})
    row.update({"assoc %": 100.0 * r["association_accuracy"], "RMSE mm": r["rmse_mm"],
                "swaps": r["swaps"], "lost": r["lost"]})
    return row


def _model_path(name: str) -> str:
    import gamodel
    return str(Path(gamodel.__file__).parent / "models" / f"{name}.yaml")


def _case(cameras: int, frames: int, model: str = "two_legs"):
    from gamodel.data.sim.detections import simulate_case
    extra = {} if model == "two_legs" else {"model": _model_path(model)}
    return simulate_case("walking", cameras=cameras, frames=frames, seed=0, **extra)


def marker_rows(frames: int) -> list:
    """The markers sweep: the EKF at MARKER_CAMERAS cameras on each of MARKER_MODELS."""
    out = []
    for name in MARKER_MODELS:
        row = run_case(_case(MARKER_CAMERAS, frames, name), {"filter.kind": "ekf"})
        out.append({**row, "section": "markers", "item": name, "cameras": MARKER_CAMERAS})
        print(f"bench scaling: {name} done", file=sys.stderr, flush=True)
    return out


def particle_rows(quick: bool) -> list:
    """The particles sweep: the PF at PF_CAMERAS cameras; "per particle" is the CPU time per
    frame per particle relative to the first row's (1.0: the cost linear in particles)."""
    frames = PF_FRAMES // 2 if quick else PF_FRAMES
    case, out = _case(PF_CAMERAS, frames), []
    for n in QUICK_PARTICLES if quick else PARTICLES:
        row = run_case(case, {"filter.kind": "pf", "filter.n_particles": n})
        out.append({**row, "section": "particles", "item": n, "cameras": PF_CAMERAS})
        print(f"bench scaling: {n} particles done", file=sys.stderr, flush=True)
    base = out[0]["cpu frames/s"] * out[0]["item"]
    for row in out:
        row["per particle"] = base / (row["cpu frames/s"] * row["item"])
    return out


def _best_us(f, repeats: int) -> float:
    """The fastest of a few rounds of ``repeats`` calls, us per call (the floor: no load)."""
    best = np.inf
    for _ in range(5):
        t0 = time.process_time()
        for _ in range(repeats):
            f()
        best = min(best, (time.process_time() - t0) / repeats)
    return best * 1e6


def floor_row(frame_cpu_fps: float | None, repeats: int = 2000) -> dict:
    """The floor at PF_CAMERAS (3) cameras, two_legs: H+J of every pair in generated C, plus
    an EKF predict and update with that H (m = 2 x markers x cameras rows); ``x floor`` is the
    tracker's whole frame (the camera sweep's 3-camera CPU frames/s) over that sum."""
    from gamodel.runtime.backend import packed_cameras
    from gamodel.track.filters.ekf import EKF
    from gamodel.track.tracker import TrackerConfig, process_model
    case = _case(PF_CAMERAS, 4)
    mod = case.module
    be, cams, p, q = getattr(mod, "c", None) or mod, packed_cameras(case.cams), \
        np.asarray(mod.DEFAULT_PARAMS, float), case.Q_true[1]
    hj = _best_us(lambda: be.measure(q, cams, None, p), repeats)
    y, H = be.measure(q, cams, None, p)
    pm = process_model(mod, case.fps, TrackerConfig())
    x0, P0 = pm.state(q, None), np.eye(pm.n_x) * 1e-4
    z = y + 0.5

    def kalman():
        f = EKF(x0, P0, pm.F, pm.Q)
        f.predict()
        f.update(z, y, H, 0.25)
    from threadpoolctl import threadpool_limits
    with threadpool_limits(1):  # as Tracker.run: BLAS threads only cost at these sizes
        kf = _best_us(kalman, repeats // 4)
    row = {"section": "floor", "item": f"two_legs, {PF_CAMERAS} cameras", "H+J us": hj,
           "kalman us": kf, "floor us": hj + kf, "rows m": len(y), "states n": pm.n_x}
    if frame_cpu_fps:
        row["frame us"] = 1e6 / frame_cpu_fps
        row["x floor"] = row["frame us"] / row["floor us"]
    return row


def sweep_targets(rows: list) -> list:
    """The issue's targets on the markers, particles and floor rows, PASS or FAIL."""
    def get(section, item):
        return next((r for r in rows if r.get("section") == section and r["item"] == item), None)
    checks = []
    full, pf = get("markers", "full_body"), get("particles", 500)
    if full:
        checks.append((">= 200 frames/s, full body at 12 cameras", full["cpu frames/s"], 200.0))
    if pf:
        checks.append((">= 600 frames/s, PF(500) at 3 cameras", pf["cpu frames/s"], 600.0))
    top = [r for r in rows if r.get("section") == "particles"]
    if len(top) > 1:  # linear: the largest row's cost per particle within 1.25x of the
        # cheapest row's (small clouds pay a fixed per-frame cost, so 500 is not the reference)
        ratio = top[-1]["per particle"] / min(r["per particle"] for r in top)
        name = (f"PF linear up to {top[-1]['item']:,} particles (cost per particle "
                "<= 1.25x the cheapest row's)")
        checks.append((name, ratio, -1.25))
    floor = next((r for r in rows if r.get("section") == "floor" and "x floor" in r), None)
    if floor:
        checks.append(("frame within 5x of the floor at 3 cameras", floor["x floor"], -5.0))
    return [{"section": "target", "item": name, "value": v,
             "note": "PASS" if (v >= t if t > 0 else v <= -t) else "FAIL"}
            for name, v, t in checks]
