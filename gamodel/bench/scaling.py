"""Scaling benchmark: the tracker's cost against the number of cameras (issue 18).

    gamodel bench --only scaling [--quick] [--json FILE]
    python -m gamodel.bench.scaling [--frames 300] [--cameras 3,6,12] [--quick]

two_legs walking seen by ring rigs of 3, 6, 12, 24 and 40 cameras (simulator defaults: 0.5 px
noise, P_D0 0.95, 1 false alarm per camera per frame, self-occlusion), the EKF with the default
association (``gamodel track``'s) started from the true first state. One row per rig: CPU
frames/s of the whole frame and of the association alone (its CPU us per frame), the tracker's
wall-clock us per frame per stage (prediction, occlusion, association and its part after
gating, update), the association's accuracy (true detections given the right marker, as the
tracking benchmark) and the marker RMSE; then the issue's speed targets, each PASS or FAIL;
then, for comparison in the same run, the association without its consensus path
(``association.consensus = false``: the exhaustive per-marker tables, the Murty path above
their cap) on 3 to 24 cameras over the first 150 frames; and the detections sweep: 12 cameras
with 1, 4 and 16 false alarms per camera. ``Tracker.run`` limits BLAS to one thread, so the
process's CPU time is one core's; other load on the machine shows in the wall clock, less in
the CPU time. Not a test: the times depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import sys

from gamodel.bench import scaling_sweeps as sw
from gamodel.bench.scaling_sweeps import run_case
from gamodel.data.sim.detections import simulate_case

CAMERAS = (3, 6, 12, 24, 40)
FRAMES, QUICK_FRAMES = 600, 150
MOTION = "walking"
TARGETS = {3: 1500.0, 12: 500.0, 40: 250.0}   # issue 18: CPU frames/s of the whole frame
EXHAUSTIVE_CAMERAS, EXHAUSTIVE_FRAMES = (3, 6, 12, 24), 150   # the comparison rows (12: ~10 frames/s)
FALSE_ALARMS, FA_CAMERAS = (1.0, 4.0, 16.0), 12   # the detections sweep

def run_rig(cameras: int, frames: int, seed: int = 0, exhaustive: bool = False,
            false_alarms: float = 1.0) -> dict:
    """One row: the EKF tracking ``frames`` frames of walking seen by a ring of ``cameras``
    with ``false_alarms`` per camera per frame (``exhaustive``: the association without its
    consensus path, the tables and Murty)."""
    case = simulate_case(MOTION, cameras=cameras, frames=frames, seed=seed,
                         false_alarms=false_alarms)
    row = run_case(case, {"filter.kind": "ekf", "association.consensus": not exhaustive})
    return {"section": "exhaustive" if exhaustive else "cameras", "item": cameras, **row}


def target_rows(rows: list) -> list:
    """The issue's speed targets as rows, PASS or FAIL, and the accuracy never worse with more
    cameras (each rig's association accuracy at least the 3-camera one, 0.05 points slack)."""
    by = {r["item"]: r for r in rows}
    out = []
    for cams, fps in TARGETS.items():
        if cams in by:
            got = by[cams]["cpu frames/s"]
            out.append({"section": "target", "item": f">= {fps:,.0f} frames/s at {cams} cameras",
                        "value": got, "note": "PASS" if got >= fps else "FAIL"})
    if 3 in by:
        base = by[3]["assoc %"]
        worse = [c for c, r in by.items() if r["assoc %"] < base - 0.05]
        out.append({"section": "target", "item": "assoc % never below 3 cameras'",
                    "value": min(r["assoc %"] for r in by.values()),
                    "note": "PASS" if not worse else f"FAIL at {worse}"})
    return out


def rows(quick: bool = False, frames: int | None = None, cameras=CAMERAS) -> list:
    """Every row (``gamodel bench --only scaling``): the sweep with the default association,
    the issue's targets on it, then the exhaustive association (no consensus path) on the rigs
    of EXHAUSTIVE_CAMERAS over EXHAUSTIVE_FRAMES frames (the same take's start), for the
    comparison in the same run and load."""
    frames = frames or (QUICK_FRAMES if quick else FRAMES)
    out = []
    for m in cameras:
        out.append(run_rig(m, frames))
        print(f"bench scaling: {m} cameras done", file=sys.stderr, flush=True)
    old = [run_rig(m, min(frames, EXHAUSTIVE_FRAMES), exhaustive=True)
           for m in cameras if m in EXHAUSTIVE_CAMERAS]
    three = next((r["cpu frames/s"] for r in out if r["item"] == 3), None)
    sweeps = sw.marker_rows(frames) + sw.particle_rows(quick) + [sw.floor_row(three)]
    return out + target_rows(out) + sw.sweep_targets(sweeps) + old + false_alarm_rows(frames) + sweeps


def false_alarm_rows(frames: int) -> list:
    """The detections sweep: 12 cameras with FALSE_ALARMS false alarms per camera per frame."""
    out = []
    for fa in FALSE_ALARMS:
        row = run_rig(FA_CAMERAS, frames, false_alarms=fa)
        out.append({**row, "section": "false alarms", "item": fa, "cameras": FA_CAMERAS})
        print(f"bench scaling: {fa:g} false alarms done", file=sys.stderr, flush=True)
    return out


def main(argv=None) -> int:
    from gamodel.bench.table import format_table
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=None)
    ap.add_argument("--cameras", default=",".join(map(str, CAMERAS)))
    ap.add_argument("--quick", action="store_true", help=f"{QUICK_FRAMES} frames")
    args = ap.parse_args(argv)
    cams = tuple(int(c) for c in args.cameras.split(","))
    print(format_table(rows(args.quick, args.frames, cams)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
