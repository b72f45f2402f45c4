"""What each camera did during a run: spans when a camera went dark and bursts of false alarms.

A dark camera or a flood of reflections does not stop the tracker (the other views carry the
body), so the per-frame flags (gamodel.track.post.flags) need not mark those frames; but the user
must hear about them, since the same symptoms mean a cable, a lamp or a reflective surface in the
lab. This module reads only the detections and the run's assignments, so it is independent of the
filter's own judgement. report.json's ``health.cameras`` lists the events, the warnings name them,
and :func:`per_frame` gives the frame-by-frame view (the API's ``run.health["cameras"]``).

Rules (stated so a user can check them):
- **dark**: a run of at least ``min_frames`` frames in which a camera has no detection at all
  while it has detections elsewhere in the take (a camera that never sees anything is one event
  covering the whole take);
- **false alarms**: a run of at least ``min_frames`` frames in which a camera's unassigned
  detections (detections minus those assigned to a marker) exceed its own typical level by far:
  more than median + max(BURST_MIN_EXCESS, BURST_MADS x 1.4826 MAD) of that camera over the take.
  A camera with steady clutter is not a burst; its level is its median.
Gaps of up to ``MERGE_GAP`` frames inside a run are bridged (a detector flickering back on for a
frame is still a dark camera).
"""

from __future__ import annotations

import numpy as np

MIN_SECONDS = 0.1      # shortest event reported, in seconds (and at least MIN_FRAMES frames)
MIN_FRAMES = 3
MERGE_GAP = 2          # frames
BURST_MIN_EXCESS = 10  # false alarms per frame above the camera's median, at least
BURST_MADS = 8.0


def counts(result, det) -> tuple[np.ndarray, np.ndarray]:
    """(T, C) detections and assigned detections per run frame and camera."""
    frames = np.asarray(result.frames)
    C = len(det.cameras)
    n = np.zeros((len(frames), C), dtype=np.int64)
    k = np.searchsorted(frames, det.frame)
    ok = (k < len(frames)) & (frames[np.minimum(k, len(frames) - 1)] == det.frame)
    np.add.at(n, (k[ok], np.asarray(det.camera)[ok]), 1)
    assigned = (np.asarray(result.assign) >= 0).sum(axis=2) if len(frames) else n * 0
    return n, assigned


def events(result, det, fps: float) -> list[dict]:
    """The dark spans and false-alarm bursts of every camera, in frame order: dicts with
    ``camera``, ``kind`` ("dark" or "false alarms"), ``frames`` [first, last] (frame numbers,
    inclusive), ``seconds`` and, for bursts, ``false_alarms_per_frame`` (peak) and
    ``usual_per_frame`` (the camera's median)."""
    frames = np.asarray(result.frames)
    if not len(frames):
        return []
    n, assigned = counts(result, det)
    shortest = max(MIN_FRAMES, int(np.ceil(MIN_SECONDS * fps)))
    out = []
    for c, name in enumerate(det.cameras):
        out += _dark(name, n[:, c], frames, shortest, fps)
        out += _bursts(name, n[:, c] - assigned[:, c], frames, shortest, fps)
    return sorted(out, key=lambda e: (e["frames"][0], e["camera"]))


def _dark(name, n, frames, shortest, fps) -> list[dict]:
    if not n.any():
        return [_event(name, "dark", frames, (0, len(frames)), fps)]
    return [_event(name, "dark", frames, r, fps) for r in _runs(n == 0, shortest)]


def _bursts(name, fa, frames, shortest, fps) -> list[dict]:
    usual = float(np.median(fa))
    mad = 1.4826 * float(np.median(np.abs(fa - usual)))
    high = fa > usual + max(BURST_MIN_EXCESS, BURST_MADS * mad)
    out = []
    for r in _runs(high, shortest):
        e = _event(name, "false alarms", frames, r, fps)
        e.update(false_alarms_per_frame=int(fa[r[0]:r[1]].max()), usual_per_frame=usual)
        out.append(e)
    return out


def _event(name, kind, frames, run, fps) -> dict:
    lo, hi = run
    return {"camera": name, "kind": kind, "frames": [int(frames[lo]), int(frames[hi - 1])],
            "seconds": round((hi - lo) / fps, 3)}


def _runs(mask: np.ndarray, shortest: int) -> list[tuple[int, int]]:
    """Runs [lo, hi) of True after bridging gaps of <= MERGE_GAP frames, at least ``shortest``."""
    from gamodel.track.post.outputs import true_runs
    runs = true_runs(mask)
    merged: list[list[int]] = []
    for lo, hi in runs:
        if merged and lo - merged[-1][1] <= MERGE_GAP:
            merged[-1][1] = hi
        else:
            merged.append([lo, hi])
    return [(lo, hi) for lo, hi in merged if hi - lo >= shortest]


def warnings(evts: list[dict]) -> list[str]:
    """One sentence per event for report.json's health warnings and the command's output."""
    out = []
    for e in evts:
        span = f"frames {e['frames'][0]}-{e['frames'][1]} ({e['seconds']:g} s)"
        if e["kind"] == "dark":
            out.append(f"camera {e['camera']} saw nothing in {span}: check its cable, power "
                       f"or exposure; the other cameras carried the track")
        else:
            out.append(f"camera {e['camera']}: a burst of false alarms in {span}, up to "
                       f"{e['false_alarms_per_frame']} per frame (usually "
                       f"{e['usual_per_frame']:g}): a reflection or stray light in its view")
    return out


def per_frame(evts: list[dict], frames: np.ndarray) -> np.ndarray:
    """(T,) object array: per run frame, the events covering it ("cam_2 dark; cam_3 false
    alarms"), or "" when every camera behaved."""
    frames = np.asarray(frames)
    out = np.full(len(frames), "", dtype=object)
    for e in evts:
        inside = (frames >= e["frames"][0]) & (frames <= e["frames"][1])
        text = f"{e['camera']} {e['kind']}"
        out[inside] = [f"{t}; {text}" if t else text for t in out[inside]]
    return out
