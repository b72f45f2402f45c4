"""Render a real recording into cameras: what ``gamodel simulate`` does, with real 3D trajectories.

The recording's chosen markers are projected into each camera (a calibration or a ring around the
subject), dropped behind the camera or outside the image, hidden by limb capsules drawn between
chosen marker pairs, missed with 1 - P_D0, jittered by Gaussian pixel noise; the recording's other
markers (``clutter``) go through the same steps but are written unlabelled; Poisson false alarms
are added and close points merged, with the simulator's own code (gamodel.data.sim.detections).
Gaps in the recording (NaN) stay gaps: a marker missing in 3D is missing in every camera.

World frame: the rendering works Z up. A Y-up recording (``up="y"``) is turned Z-up by the
rotation (x, y, z) -> (x, -z, y) before anything else; a :class:`Placement` (rotation about Z,
then a shift) may then move the subject into a rig's volume. truth.csv is written in that final
world frame, which case.json records.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass, field

import numpy as np

from gamodel.errors import InputError
from gamodel.vision.geometry import occluded_batch
from gamodel.data.recording import Z_TO_Y
from gamodel.data.sim.detections import Take

Y_UP_TO_Z_UP = Z_TO_Y.T  # the inverse of gamodel.data.recording's z-up -> y-up rotation
DEFAULT_CAPSULE_RADIUS = 0.05  # metres


@dataclass(frozen=True)
class Placement:
    """Rigid move applied after the up-axis conversion: X' = R_z(rotate_z_deg) X + shift."""

    rotate_z_deg: float = 0.0
    shift: tuple = (0.0, 0.0, 0.0)

    def matrix(self) -> np.ndarray:
        c, s = np.cos(np.radians(self.rotate_z_deg)), np.sin(np.radians(self.rotate_z_deg))
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])

    def apply(self, X: np.ndarray) -> np.ndarray:
        return X @ self.matrix().T + np.asarray(self.shift, float)


def to_world(points: np.ndarray, up: str, placement: Placement | None = None) -> np.ndarray:
    """Recording points (..., 3) with the given up axis -> the rendering world (Z up, placed)."""
    if up not in ("z", "y"):
        raise InputError(f"must be z or y (got {up!r})", key="--up")
    X = np.asarray(points, float)
    X = X @ Y_UP_TO_Z_UP.T if up == "y" else X
    return placement.apply(X) if placement is not None else X


# ----------------------------------------------------------------------------- names and options

def _norm(label: str) -> str:
    return re.sub(r"[\s_]+", "_", label.split(":")[-1].strip().lower())


def resolve_label(labels, wanted: str) -> int:
    """Index of ``wanted`` among the recording's labels: exact, then without the subject prefix
    (``meinard:LKNE`` matches ``LKNE``), then ignoring case, spaces and underscores."""
    labels = list(labels)
    for key in (lambda s: s, lambda s: s.split(":")[-1], _norm):
        hits = [i for i, lab in enumerate(labels) if key(lab) == key(wanted)]
        if len(hits) == 1:
            return hits[0]
        if len(hits) > 1:
            raise InputError(f"matches several recording labels {[labels[i] for i in hits]}",
                             key=f"marker {wanted!r}")
    raise InputError(f"is not a label of the recording (labels: {', '.join(labels[:12])}"
                     f"{' ...' if len(labels) > 12 else ''})", key=f"marker {wanted!r}")


def parse_markers(text: str) -> list[tuple[str, str]]:
    """``L1,NAME=L2,...`` -> [(name written to truth.csv, recording label)]; a bare label is
    written without its subject prefix (``meinard:LKNE`` -> ``LKNE``)."""
    items = [x.strip() for x in str(text).split(",") if x.strip()]
    if not items:
        raise InputError(f"must list at least one marker label (got {text!r})", key="--markers")
    out = []
    for item in items:
        name, _, label = item.partition("=") if "=" in item else (item.split(":")[-1], "", item)
        if not name.strip() or not label.strip():
            raise InputError(f"must be LABEL or NAME=LABEL (got {item!r})", key="--markers")
        out.append((name.strip(), label.strip()))
    names = [n for n, _ in out]
    if len(set(names)) != len(names):
        raise InputError(f"lists a marker name twice (got {names})", key="--markers")
    return out


def parse_capsules(text: str) -> list[tuple[str, str, float]]:
    """``A-B,C-D:0.06`` -> [(label A, label B, radius m)] (default radius 0.05 m)."""
    out = []
    for item in [x.strip() for x in str(text or "").split(",") if x.strip()]:
        pair, _, radius = item.partition(":") if re.search(r":[0-9.]+$", item) else (item, "", "")
        a, sep, b = pair.partition("-")
        try:
            r = float(radius) if radius else DEFAULT_CAPSULE_RADIUS
        except ValueError:
            r = -1.0
        if not sep or not a.strip() or not b.strip() or not r > 0:
            raise InputError(f"must be A-B or A-B:RADIUS with RADIUS > 0 m (got {item!r})",
                             key="--capsules")
        out.append((a.strip(), b.strip(), r))
    return out


def parse_frames(text, n_frames: int) -> tuple[int, int]:
    """``A:B`` (Python slice bounds, either may be empty) -> (first, stop) within the recording."""
    if text is None:
        return 0, n_frames
    m = re.fullmatch(r"\s*(-?\d*)\s*:\s*(-?\d*)\s*", str(text))
    if not m:
        raise InputError(f"must be A:B, e.g. 100:600 (got {text!r})", key="--frames")
    a, b, _ = slice(int(m[1]) if m[1] else None, int(m[2]) if m[2] else None).indices(n_frames)
    if b <= a:
        raise InputError(f"selects no frames of the {n_frames} in the recording (got {text!r})",
                         key="--frames")
    return a, b


# ----------------------------------------------------------------------------- cameras

def auto_ring(X: np.ndarray, n: int, fov_deg: float = 60.0, size=(1280, 1024)):
    """A ring of ``n`` cameras seeing every finite point of X (..., 3) (world Z up): centred on
    the points' horizontal midrange, looking at mid height, far enough that the whole extent
    fits in 80 % of the vertical field of view, looking 20 degrees down. Returns (cameras, rig settings)."""
    from gamodel.vision.camera import ring_rig
    P = np.asarray(X, float).reshape(-1, 3)
    P = P[np.isfinite(P).all(axis=1)]
    if not len(P):
        raise InputError("the recording has no finite marker position to aim cameras at")
    lo, hi = P.min(axis=0), P.max(axis=0)
    centre = (lo + hi) / 2.0
    half = max(float(np.max(np.linalg.norm(P[:, :2] - centre[:2], axis=1))), (hi[2] - lo[2]) / 2, 0.3)
    vfov = 2 * np.arctan(np.tan(np.radians(fov_deg) / 2) * size[1] / size[0])
    radius = 1.15 * (half / np.tan(0.4 * vfov) + half)  # 1.15: room for the 20 degree tilt
    rig = dict(radius=float(radius), height=float(centre[2] + np.tan(np.radians(20)) * radius),
               look_at=centre.tolist(), cameras=int(n), fov_deg=fov_deg, source="auto ring")
    return ring_rig(int(n), rig["radius"], rig["height"], tuple(centre), size, fov_deg), rig


def hidden_by_capsules(centres, P, A, B, radii, chunk: int = 400) -> np.ndarray:
    """(T, M, K) bool: point P[t, k] hidden from camera m by a capsule A[t, s] - B[t, s] of
    radius radii[s] (gamodel.vision.geometry.occluded_batch: a capsule never hides a point inside it,
    so a limb's own markers are hidden only by the far side of it and by other limbs). A capsule
    with a missing end (NaN) hides nothing. P (T, K, 3), A/B (T, S, 3), centres (M, 3)."""
    T, K = P.shape[:2]
    out = np.zeros((T, len(centres), K), bool)
    if A.shape[1] == 0:
        return out
    with np.errstate(invalid="ignore"):
        for lo in range(0, T, chunk):
            sl = slice(lo, lo + chunk)
            out[sl] = occluded_batch(centres, P[sl], A[sl], B[sl], radii)
    return out


# ----------------------------------------------------------------------------- the recording

def load_recording(path, up: str | None = None):
    """Read a .c3d or .trc (gamodel.data.recording); returns (labels, points (T, N, 3) m with NaN
    gaps, fps, up axis). ``up`` declares the recording's up axis, overriding what the file says
    (rendering then turns a Y-up recording Z up, see :func:`to_world`)."""
    from gamodel.data.recording import read_recording
    rec = read_recording(path)
    axis = str(up or rec.up or "z").lower()
    return tuple(rec.labels), np.asarray(rec.points, float), float(rec.fps), axis


def select_clutter(labels, points, tracked: list[int], wanted) -> list[int]:
    """Indices of the clutter markers: ``wanted`` labels, or every other labelled marker for
    ``"rest"`` (skipping unnamed labels, markers never seen and exact copies of another label; labels
    starting with ``*``, a Vicon unlabelled trajectory, lose to the named copy)."""
    if wanted is None:
        return []
    if wanted != "rest":
        return [resolve_label(labels, w) for w in wanted]
    out: list[int] = []
    named_first = sorted(range(len(labels)), key=lambda i: str(labels[i]).startswith("*"))
    for i in named_first:
        lab = labels[i]
        if i in tracked or not str(lab).strip() or not np.isfinite(points[:, i]).any():
            continue
        if any(_same_track(points[:, i], points[:, j]) for j in list(tracked) + out):
            continue
        out.append(i)
    return out


def _same_track(a: np.ndarray, b: np.ndarray) -> bool:
    both = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    return bool(both.any()) and float(np.abs(a[both] - b[both]).max()) < 1e-6


# ----------------------------------------------------------------------------- rendering

@dataclass
class RenderCase(Take):
    """A rendered take, in memory: what ``gamodel render`` writes and the benchmarks use.
    ``markers_true`` (T, N, 3) and ``clutter_true`` (T, C, 3) are in the rendering world (m)."""

    source: str
    names: tuple
    labels: tuple
    clutter: tuple
    cams: list
    fps: float
    first_frame: int
    seed: int
    settings: object
    markers_true: np.ndarray
    clutter_true: np.ndarray
    capsules: list
    result: object
    rig: dict
    up: str
    placement: Placement = field(default_factory=Placement)

    @property
    def detections(self) -> list:
        return self.result.detections


def _point_slots(cams, X, hidden, s, rng, counts, n_marker):
    """Slots for every point (markers then clutter): uv (T, M, K, 2), valid (T, M, K)."""
    from gamodel.vision.projection import project
    from gamodel.data.sim.detections import FAR, behind_balls, inside_image, visible_mask
    with np.errstate(all="ignore"):
        uv = np.stack([project(X, c.packed()) for c in cams], axis=1)
    seen = visible_mask(cams, X).transpose(1, 0, 2)
    gap = ~np.isfinite(X).all(axis=2)[:, None, :] & np.ones(seen.shape, bool)
    detected = rng.random(seen.shape) < s.p_detect
    uv = uv + rng.normal(0.0, 1.0, uv.shape) * s.noise_px
    inside = inside_image(cams, uv.transpose(1, 0, 2, 3)).transpose(1, 0, 2)
    hidden = (hidden | behind_balls(cams, X, s)) if s.occlusion else np.zeros_like(seen)
    mk = np.arange(X.shape[1]) < n_marker
    counts["gaps"] = int(gap[..., mk].sum())
    counts["outside"] = int((~seen & ~gap)[..., mk].sum())
    counts["occluded"] = int((seen & hidden)[..., mk].sum())
    counts["dropped"] = int((seen & ~hidden & ~(detected & inside))[..., mk].sum())
    valid = seen & ~hidden & detected & inside
    return np.where(valid[..., None], uv, FAR), valid


def render_points(cams, X, n_marker: int, capsule_ends, radii, settings=None, seed: int = 0):
    """Detections of points X (T, K, 3) (the first ``n_marker`` labelled 0.., the rest clutter,
    written unlabelled) with capsules ``capsule_ends`` (T, S, 2, 3) of ``radii`` (S,).
    Returns the simulator's SimResult (labels -1 for clutter and false alarms) with extra
    counts ``clutter`` and ``false_alarms``."""
    from gamodel.data.sim.detections import (SimSettings, false_alarm_slots, member_bits,
                                        merge_close, shuffle_and_pack)
    s = settings or SimSettings()
    s.check()
    rng = np.random.default_rng([int(seed), 0x5E])
    T, counts = len(X), {}
    centres = np.array([c.centre for c in cams])
    hidden = hidden_by_capsules(centres, X, capsule_ends[:, :, 0], capsule_ends[:, :, 1], radii)
    uv_p, valid_p = _point_slots(cams, X, hidden, s, rng, counts, n_marker)
    uv_f, valid_f = false_alarm_slots(cams, T, s, rng)
    lab_p = np.where(np.arange(X.shape[1]) < n_marker, np.arange(X.shape[1]), -2)
    labels = np.concatenate([np.broadcast_to(lab_p, valid_p.shape),
                             np.full(valid_f.shape, -1)], axis=2).copy()
    uv, valid = np.concatenate([uv_p, uv_f], axis=2), np.concatenate([valid_p, valid_f], axis=2)
    labels[~valid] = -1
    bits = member_bits(labels)  # clutter (-2) carries no marker bit
    counts["merged"], counts["merged_markers"] = merge_close(uv, valid, labels, s.merge_px, bits)
    res = shuffle_and_pack(uv, valid, labels, rng, counts, bits)
    counts["clutter"] = int((res.label == -2).sum())
    counts["false_alarms"] = counts["false"] - counts["clutter"]
    res.label[res.label == -2] = -1
    for row in res.labels:
        for lab in row:
            lab[lab == -2] = -1
    return res


def render(labels, points, fps: float, markers, cams=None, ring: int | None = None,
           clutter=None, capsules=(), settings=None, seed: int = 0, frames=(0, None),
           up: str = "z", placement: Placement | None = None, source: str = "<memory>",
           ring_options: dict | None = None) -> RenderCase:
    """Render a recording (labels (N0,), points (T0, N0, 3) m, NaN gaps) into cameras.

    markers: [(name, label)] to track (see :func:`parse_markers`); cams: list of Camera, or
    ``ring`` cameras on an automatic ring (:func:`auto_ring`); clutter: labels, ``"rest"`` or
    None; capsules: [(A, B, radius)], A and B recording labels or tracked marker names; settings: SimSettings; frames: (first, stop).
    """
    from gamodel.data.sim.detections import SimSettings
    placement = placement or Placement()
    first, stop = frames[0], (frames[1] if frames[1] is not None else len(points))
    idx = [resolve_label(labels, lab) for _, lab in markers]
    cl = select_clutter(labels, points, idx, clutter)
    alias = dict(markers)  # capsule ends may name tracked markers by their written names
    cap = [(resolve_label(labels, alias.get(a, a)), resolve_label(labels, alias.get(b, b)), r)
           for a, b, r in capsules]
    W = to_world(np.asarray(points, float)[first:stop], up, placement)
    if cams is None:
        if not ring or ring < 1:
            raise InputError(f"needs a calibration or a ring of >= 1 cameras (got {ring})", key="--ring")
        cams, rig = auto_ring(W[:, idx], ring, **(ring_options or {}))
    else:
        cams, rig = list(cams), {"cameras": len(cams), "source": "calibration"}
    X = W[:, idx + cl]
    ends = W[:, [[a, b] for a, b, _ in cap]] if cap else np.zeros((len(W), 0, 2, 3))
    s = settings or SimSettings()
    res = render_points(cams, X, len(idx), ends, [r for _, _, r in cap], s, seed)
    return RenderCase(source, tuple(n for n, _ in markers), tuple(labels[i] for i in idx),
                      tuple(labels[i] for i in cl), cams, float(fps), int(first), int(seed), s,
                      W[:, idx], W[:, cl], [(labels[a], labels[b], r) for a, b, r in cap], res, rig,
                      up, placement)


# ----------------------------------------------------------------------------- writing

def case_json(case: RenderCase, extra: dict | None = None) -> dict:
    """The case.json document of a rendered take (same keys as ``gamodel simulate`` where they apply)."""
    doc = {"source": case.source, "kind": "render", "fps": case.fps, "frames": case.n_frames,
           "first_frame": case.first_frame, "seed": case.seed, "cameras": [c.name for c in case.cams],
           "rig": case.rig, "settings": asdict(case.settings), "counts": dict(case.counts),
           "markers": list(case.names), "recording_labels": dict(zip(case.names, case.labels)),
           "clutter": list(case.clutter),
           "capsules": [{"a": a, "b": b, "radius": r} for a, b, r in case.capsules],
           "world": {"recording_up": case.up, "y_up_to_z_up": case.up == "y",
                     "rotate_z_deg": case.placement.rotate_z_deg,
                     "shift": list(map(float, case.placement.shift)),
                     "note": "truth.csv = R_z(rotate_z_deg) @ (recording, turned Z-up) + shift, metres"}}
    doc.update(extra or {})
    return doc


def write_render(case: RenderCase, out, overwrite: bool = False, extra: dict | None = None) -> None:
    """Write calib.toml, detections.csv, truth.csv, truth_assoc.csv and case.json, atomically."""
    from gamodel import io
    from gamodel.vision.camera import save_calibration
    res, names = case.result, [c.name for c in case.cams]
    with io.output_dir(out, overwrite) as tmp:
        save_calibration(tmp / "calib.toml", case.cams, {"adjusted": False, "error": 0.0,
                                                         "source": f"gamodel render {case.source}"})
        det = io.Detections.from_arrays(res.frame, res.camera, res.uv, names, case.n_frames)
        io.write_detections(tmp / "detections.csv", det)
        io.write_markers(tmp / "truth.csv", np.arange(case.n_frames), case.names, case.markers_true)
        marker = [case.names[k] if k >= 0 else "" for k in res.label.tolist()]
        io.write_associations(tmp / "truth_assoc.csv", res.frame, [names[m] for m in res.camera],
                              res.det_index, marker)
        io.write_json(tmp / "case.json", case_json(case, extra))
