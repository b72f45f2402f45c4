"""Detection simulator: unlabelled bright points per frame and camera from a true motion.

Per frame and camera (vectorised over frames): project every marker (gamodel.vision.projection), drop
markers behind the camera or outside the image, drop markers hidden by the body's own rods
(capsules of the model's SEGMENT_RADII at the true pose, gamodel.vision.geometry) and, with
``marker_diameter_mm`` > 0, markers behind another marker's ball (``behind_balls``), drop the rest with
probability 1 - p_detect, add Gaussian pixel noise, add Poisson false alarms uniform over the
image and optional persistent reflections (fixed spots per camera, seen with p_detect, jittered
by the pixel noise), merge points closer than ``merge_px`` (single linkage) into one at their
mean, and shuffle the order. With ``outlier_rate`` > 0 that fraction of the marker detections is
moved, after the noise, by a distance uniform in ``outlier_px`` in a uniform direction (counted
as ``outliers``).

Merge rule (what truth_assoc.csv records): a merged point keeps the label of the marker member
nearest to the merged position (ties: the lower marker index); a merge of only false alarms or
reflections stays a false alarm. Labels are marker indices, -1 for false alarms/reflections.

Counts: ``true`` marker rows emitted, ``outside`` (behind / outside the image), ``occluded``,
``dropped`` (missed with 1 - p_detect, or pushed out of the image by the noise), ``false``
false-alarm and reflection rows emitted, ``merged`` rows removed by merging (of which
``merged_markers`` were marker detections); true + merged_markers + occluded + dropped +
outside = frames x cameras x markers. Random draws use numpy's default_rng([seed, 0x5D]) in a
fixed order, so a seed fixes the whole take.

Building blocks reused by gamodel.data.render (recordings rendered into cameras): ``visible_mask``,
``inside_image``, ``hidden_by_body``, ``behind_balls``, ``false_alarm_slots``, ``merge_close``,
``shuffle_and_pack`` and ``FAR`` (the pixel position of empty padding slots).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from gamodel.data.sim.scene import RIGS, default_rig  # noqa: F401  (here since before scenes)
from gamodel.vision.geometry import hidden_by_balls, occluded_batch, own_rods
from gamodel.vision.projection import project

FAR = 1e9  # pixel position of padding (empty) slots in the (T, M, K, 2) slot arrays


@dataclass(frozen=True)
class SimSettings:
    """Simulator knobs (pixels, probabilities, per camera per frame rates)."""

    noise_px: float = 0.5
    p_detect: float = 0.95
    false_alarms: float = 1.0
    reflections: int = 0
    merge_px: float = 2.0
    occlusion: bool = True
    marker_diameter_mm: float = 0.0  # > 0: a marker ball hides the markers behind it (occlusion on)
    outlier_rate: float = 0.0        # fraction of marker detections displaced by outlier_px
    outlier_px: tuple = (3.0, 10.0)  # (lo, hi) px: uniform size, uniform direction

    def check(self) -> None:
        """Raise InputError naming the CLI flag of the first out-of-range knob."""
        from gamodel.errors import InputError
        rules = (("--noise", self.noise_px, self.noise_px >= 0, ">= 0 px"),
                 ("--pd", self.p_detect, 0 <= self.p_detect <= 1, "in [0, 1]"),
                 ("--false-alarms", self.false_alarms, self.false_alarms >= 0, ">= 0 per frame"),
                 ("--reflections", self.reflections, self.reflections >= 0, ">= 0"),
                 ("--merge-px", self.merge_px, self.merge_px >= 0, ">= 0 px"),
                 ("--marker-diameter", self.marker_diameter_mm,
                  0 <= self.marker_diameter_mm <= 100, "a diameter in [0, 100] mm"),
                 ("--outliers", self.outlier_rate, 0 <= self.outlier_rate <= 1, "a rate in [0, 1]"))
        for key, value, ok, expected in rules:
            if not (ok and np.isfinite(value)):
                raise InputError(f"must be {expected} (got {value})", key=key)
        lo, hi = (tuple(self.outlier_px) + (np.nan, np.nan))[:2]
        if len(self.outlier_px) != 2 or not (np.isfinite([lo, hi]).all() and 0 <= lo <= hi):
            raise InputError(f"must be LO,HI px with 0 <= LO <= HI (got {self.outlier_px})", key="--outlier-px")


@dataclass
class SimResult:
    """Per-frame, per-camera detections: ``detections[t][m]`` (Q, 2) pixels in row order,
    ``labels[t][m]`` (Q,) marker index or -1; plus flat arrays for the files (one row per
    detection, sorted by frame, camera, det_index) and ``counts``."""

    detections: list
    labels: list
    frame: np.ndarray
    camera: np.ndarray
    det_index: np.ndarray
    uv: np.ndarray
    label: np.ndarray
    counts: dict = field(default_factory=dict)
    members: np.ndarray | None = None  # (rows,) int64 bit mask of the markers each row images


def member_bits(labels: np.ndarray) -> np.ndarray:
    """Bit masks (same shape) of marker labels: ``1 << label``, 0 for labels < 0 (false alarms,
    clutter). After :func:`merge_close` a merged row carries every member's bit; a model of
    more than 62 markers gets no masks (None)."""
    lab = np.asarray(labels)
    if lab.size and lab.max(initial=-1) > 62:
        return None
    return np.where(lab >= 0, np.left_shift(1, np.maximum(lab, 0), dtype=np.int64), 0)


def visible_mask(cams, X):
    """Which points each camera sees before noise and occlusion: (M, T, N) bool, in front of
    camera m and projecting inside its image (Camera.visible), for world points X (T, N, 3)."""
    flat = X.reshape(-1, 3)
    return np.stack([c.visible(flat).reshape(X.shape[:2]) for c in cams])


def inside_image(cams, uv):
    """(M, ...) bool: pixel positions uv (M, ..., 2) (camera-major) inside each camera's image,
    pixel centres from 0 to size - 1, so the border is at -0.5 and size - 0.5."""
    out = []
    for c, p in zip(cams, uv):
        w, h = c.size
        out.append((p[..., 0] >= -0.5) & (p[..., 0] <= w - 0.5) & (p[..., 1] >= -0.5) & (p[..., 1] <= h - 0.5))
    return np.stack(out)


def hidden_by_body(module, cams, Q, X, chunk: int = 2000, J=None):
    """(T, M, N) bool: marker hidden by one of the body's rods (not its own) at the true pose;
    the rods of module (SEGMENT_ENDS, SEGMENT_RADII) between the joints J (T, N_SEG + 1, 3)
    (default: module.joints_batch(Q); pass them when the world is not the module's frame)."""
    J = module.joints_batch(Q) if J is None else J
    ends = np.asarray(module.SEGMENT_ENDS)
    exclude = own_rods(X[0], J[0], ends, module.MARKER_SEGMENT)
    centres = np.array([c.centre for c in cams])
    parts = [occluded_batch(centres, X[i:i + chunk], J[i:i + chunk, ends[:, 0]],
                            J[i:i + chunk, ends[:, 1]], module.SEGMENT_RADII, exclude)
             for i in range(0, len(Q), chunk)]
    return np.concatenate(parts) if parts else np.zeros((0, len(cams), X.shape[1]), bool)


def behind_balls(cams, X, s: SimSettings, chunk: int = 256) -> np.ndarray:
    """(T, M, K) bool: point k hidden behind another point's marker ball (gamodel.vision.geometry.
    hidden_by_balls, diameter ``s.marker_diameter_mm``; none when 0 or occlusion is off).
    X (T, K, 3) metres, NaN for gaps."""
    T, K = X.shape[:2]
    out = np.zeros((T, len(cams), K), bool)
    if not (s.occlusion and s.marker_diameter_mm > 0):
        return out
    centres, r = np.array([c.centre for c in cams]), s.marker_diameter_mm / 2000.0
    for lo in range(0, T, chunk):
        out[lo:lo + chunk] = hidden_by_balls(centres, X[lo:lo + chunk], r)
    return out


def _outliers(uv, s: SimSettings, rng):
    """uv (..., 2) with a fraction s.outlier_rate of the points moved by a size uniform in
    s.outlier_px in a uniform direction; also the (...) bool mask of the moved ones. Draws
    nothing when the rate is 0 (the stream of a take without outliers is unchanged)."""
    if s.outlier_rate <= 0:
        return uv, np.zeros(uv.shape[:-1], bool)
    hit = rng.random(uv.shape[:-1]) < s.outlier_rate
    angle = rng.uniform(0.0, 2 * np.pi, hit.shape)
    size = rng.uniform(s.outlier_px[0], s.outlier_px[1], hit.shape) * hit
    return uv + np.stack([np.cos(angle), np.sin(angle)], axis=-1) * size[..., None], hit


def _marker_slots(module, cams, Q, X, s: SimSettings, rng, counts, J=None):
    """Marker detections as padded slots: uv (T, M, N, 2), valid (T, M, N), labels (N,)."""
    T, N = X.shape[:2]
    packed = np.array([c.packed() for c in cams])
    with np.errstate(all="ignore"):
        uv = np.stack([project(X, p) for p in packed], axis=1)          # (T, M, N, 2)
    seen = visible_mask(cams, X).transpose(1, 0, 2)                     # (T, M, N)
    hidden = hidden_by_body(module, cams, Q, X, J=J) if s.occlusion else np.zeros_like(seen)
    hidden |= behind_balls(cams, X, s)
    detected = rng.random(seen.shape) < s.p_detect
    uv = uv + rng.normal(0.0, 1.0, uv.shape) * s.noise_px
    uv, moved = _outliers(uv, s, rng)
    inside = inside_image(cams, uv.transpose(1, 0, 2, 3)).transpose(1, 0, 2)
    counts["outside"] = int((~seen).sum())
    counts["occluded"] = int((seen & hidden).sum())
    counts["dropped"] = int((seen & ~hidden & ~(detected & inside)).sum())
    valid = seen & ~hidden & detected & inside
    if s.outlier_rate > 0:
        counts["outliers"] = int((valid & moved).sum())
    return np.where(valid[..., None], uv, FAR), valid, np.arange(N)


def false_alarm_slots(cams, T: int, s: SimSettings, rng):
    """Clutter of T frames as padded slots: Poisson false alarms (mean s.false_alarms per frame
    and camera, uniform over the image) then s.reflections persistent spots per camera (seen
    with s.p_detect, jittered by s.noise_px). Returns uv (T, M, K, 2) (FAR where empty) and
    valid (T, M, K)."""
    M = len(cams)
    n = rng.poisson(s.false_alarms, (T, M)) if s.false_alarms > 0 else np.zeros((T, M), int)
    K = int(n.max()) if n.size else 0
    size = np.array([c.size for c in cams], float)[None, :, None, :]    # (1, M, 1, 2)
    fa = rng.random((T, M, K, 2)) * size - 0.5
    valid_fa = np.arange(K)[None, None, :] < n[..., None]
    R = int(s.reflections)
    spots = rng.random((1, M, R, 2)) * (size - 1.0)
    refl = spots + rng.normal(0.0, 1.0, (T, M, R, 2)) * s.noise_px
    valid_refl = rng.random((T, M, R)) < s.p_detect
    uv = np.concatenate([fa, refl], axis=2)
    valid = np.concatenate([valid_fa, valid_refl], axis=2)
    return np.where(valid[..., None], uv, FAR), valid


def _merge_group(uv, lab, members, bits=None):
    """Merge one single-linkage group in place: mean position; label per the module rule;
    ``bits`` (K,) member masks: the kept row gets every member's."""
    centre = uv[members].mean(axis=0)
    marks = [k for k in members if lab[k] >= 0]
    keep = members[0]
    if marks:
        dist = [np.linalg.norm(uv[k] - centre) for k in marks]
        keep = min(zip(dist, [lab[k] for k in marks], marks))[2]
    uv[members] = FAR
    uv[keep] = centre
    if bits is not None:
        bits[keep] = np.bitwise_or.reduce(bits[members])
    return keep


def _components(close):
    """Connected components of a boolean adjacency matrix (K, K) -> list of index arrays."""
    K, seen, groups = len(close), np.zeros(len(close), bool), []
    for i in range(K):
        if seen[i]:
            continue
        group, frontier = {i}, [i]
        while frontier:
            nxt = np.flatnonzero(close[frontier.pop()])
            new = [j for j in nxt if j not in group]
            group.update(new)
            frontier.extend(new)
        seen[list(group)] = True
        groups.append(np.array(sorted(group)))
    return groups


def merge_close(uv, valid, labels, merge_px: float, bits=None):
    """Merge detections closer than merge_px within each frame and camera (in place).

    uv (T, M, K, 2), valid (T, M, K), labels (T, M, K) int (-1 false alarm); bits (T, M, K)
    optional member masks (:func:`member_bits`), OR-ed into the kept row of a merge. Returns the
    number of rows removed and how many of those were marker detections."""
    if merge_px <= 0 or uv.shape[2] < 2:
        return 0, 0
    removed = removed_marks = 0
    for lo in range(0, len(uv), 2000):
        a, b = _merge_chunk(uv[lo:lo + 2000], valid[lo:lo + 2000], labels[lo:lo + 2000], merge_px,
                            None if bits is None else bits[lo:lo + 2000])
        removed, removed_marks = removed + a, removed_marks + b
    return removed, removed_marks


def _merge_chunk(uv, valid, labels, merge_px: float, bits=None):
    """merge_close on a block of frames (bounded memory for the (T, M, K, K) distances)."""
    d = np.linalg.norm(uv[:, :, :, None] - uv[:, :, None, :], axis=-1)
    close = (d < merge_px) & valid[..., None] & valid[..., None, :]
    close |= np.eye(uv.shape[2], dtype=bool)
    removed = removed_marks = 0
    for t, m in zip(*np.nonzero(close.sum(axis=(-1, -2)) > uv.shape[2])):
        for members in _components(close[t, m]):
            if len(members) > 1:
                keep = _merge_group(uv[t, m], labels[t, m], members,
                                    None if bits is None else bits[t, m])
                gone = members[members != keep]
                removed += len(gone)
                removed_marks += int((labels[t, m][gone] >= 0).sum())
                valid[t, m, gone] = False
                labels[t, m, gone] = -1
    return removed, removed_marks


def simulate_detections(module, cams, Q, settings: SimSettings | None = None, seed: int = 0,
                        X=None, J=None) -> SimResult:
    """Detections of the true states Q (T, N_STATE) in cameras ``cams`` (list of Camera).
    X (T, N_MARKER, 3) true markers and J (T, N_SEG + 1, 3) true joints in the cameras' world
    (computed by module from Q when None). Deterministic for a seed."""
    s = settings or SimSettings()
    s.check()
    rng = np.random.default_rng([int(seed), 0x5D])
    X = module.markers_batch(Q) if X is None else X
    T, counts = len(Q), {}
    uv_m, valid_m, lab_m = _marker_slots(module, cams, Q, X, s, rng, counts, J)
    uv_f, valid_f = false_alarm_slots(cams, T, s, rng)
    uv = np.concatenate([uv_m, uv_f], axis=2)
    valid = np.concatenate([valid_m, valid_f], axis=2)
    labels = np.concatenate([np.broadcast_to(lab_m, valid_m.shape),
                             np.full(valid_f.shape, -1)], axis=2).copy()
    labels[~valid] = -1
    bits = member_bits(labels)
    counts["merged"], counts["merged_markers"] = merge_close(uv, valid, labels, s.merge_px, bits)
    return shuffle_and_pack(uv, valid, labels, rng, counts, bits)


def shuffle_and_pack(uv, valid, labels, rng, counts, bits=None) -> SimResult:
    """Random order of the valid slots per frame and camera (uv (T, M, K, 2), valid and labels
    (T, M, K), rng a numpy Generator; bits optional member masks) -> SimResult with per-frame
    lists, flat rows, and ``counts`` (updated in place) given its ``true`` and ``false`` row
    counts."""
    keys = np.where(valid, rng.random(valid.shape), np.inf)
    order = np.argsort(keys, axis=-1, kind="stable")
    uv = np.take_along_axis(uv, order[..., None], axis=2)
    labels = np.take_along_axis(labels, order, axis=2)
    bits = None if bits is None else np.take_along_axis(bits, order, axis=2)
    n = valid.sum(axis=-1)                                              # (T, M)
    ok = np.arange(valid.shape[2])[None, None, :] < n[..., None]
    t, m, k = np.nonzero(ok)
    dets = [[uv[i, j, :n[i, j]].copy() for j in range(n.shape[1])] for i in range(n.shape[0])]
    labs = [[labels[i, j, :n[i, j]].copy() for j in range(n.shape[1])] for i in range(n.shape[0])]
    counts["true"] = int((labels[t, m, k] >= 0).sum())
    counts["false"] = int((labels[t, m, k] < 0).sum())
    return SimResult(dets, labs, t, m, k, uv[t, m, k], labels[t, m, k], counts,
                     None if bits is None else bits[t, m, k])


# ----------------------------------------------------------------------------- whole cases

class Take:
    """What a simulated or rendered take reports besides its fields: the detection counts of its
    ``result`` and its length (frames of ``markers_true``)."""

    @property
    def counts(self) -> dict:
        return self.result.counts

    @property
    def n_frames(self) -> int:
        return len(self.markers_true)


@dataclass
class SimCase(Take):
    """A simulated take, in memory: what the simulate command writes and the benchmarks use.
    ``module`` is the tracker's model (the generated module at its defaults), ``Q_true`` the
    states in the subject's own frame, ``markers_true`` the world truth (truth.csv), ``cams`` in
    that world; ``draw`` every value the scene drew (gamodel.data.sim.scene.stage), ``heading``
    (T,) rad about the world's up axis when a heading or path was applied (else None)."""

    motion: str
    model: str
    module: object
    cams: list
    fps: float
    seed: int
    settings: SimSettings
    Q_true: np.ndarray        # (T, N_STATE)
    markers_true: np.ndarray  # (T, N_MARKER, 3) m
    detections: list          # [t][m] -> (Q, 2) pixels
    labels: list              # [t][m] -> (Q,) marker index, -1 false alarm
    result: SimResult
    rig: dict
    draw: dict = field(default_factory=dict)
    heading: np.ndarray | None = None


def simulate_case(motion: str, cameras=3, duration: float = 20.0, fps: float = 60.0,
                  seed: int = 0, frames: int | None = None, radius=None, height=None, *,
                  subject=None, heading=None, path=None, rig=None, up: str = "z", detector=None,
                  model=None, states=None, **knobs) -> SimCase:
    """Simulate ``motion`` (a key of gamodel.data.sim.motions.MOTIONS) seen by ``cameras`` (a count
    for the default ring, or a list of Camera). ``frames`` overrides ``duration``; ``knobs``
    are SimSettings fields (noise_px, p_detect, false_alarms, reflections, merge_px, occlusion,
    marker_diameter_mm, outlier_rate, outlier_px). The scene (gamodel.data.sim.scene, drawn
    from streams of its own, so with every option at its default the take is the old one bit
    for bit): ``subject`` None/"default"/"random"; ``heading`` None (facing +X), "random" or
    degrees; ``path`` None/"line"/"circle"/"figure8" (walking; a random heading without a path
    picks circle or figure8); ``rig`` None (the motion's ring) or "random"; ``up`` "z", "y" or
    "random"; ``detector`` None (the knobs) or "random" (the profile overrides them, but for
    p_detect and occlusion); ``model`` a model YAML to drive instead of the motion's;
    ``states`` a joint-angle CSV (truth_state.csv layout) driving it instead of the motion."""
    from gamodel.errors import InputError
    from gamodel.data.sim.motions import MOTIONS
    from gamodel.data.sim.scene import SceneOptions, stage
    if motion not in MOTIONS:
        raise InputError(f"motion must be one of {sorted(MOTIONS)} (got {motion!r})")
    opts = SceneOptions(subject, heading, path, rig, up, detector, model, states)
    duration = frames / fps if frames is not None else duration
    st = stage(motion, cameras, fps, duration, seed, frames if states is not None else None,
               radius, height, opts, knobs)
    settings = SimSettings(**st.knobs)
    res = simulate_detections(st.body, st.cams, st.Q, settings, seed, X=st.X, J=st.J)
    return SimCase(motion, st.model_name, st.module, st.cams, float(fps), int(seed), settings,
                   st.Q, st.X, res.detections, res.labels, res, st.rig, st.draw, st.heading)


def settings_dict(s: SimSettings) -> dict:
    """SimSettings -> plain dict (for case.json); the outlier fields only when outliers are
    on, so the case.json of a take without them is what it was before they existed."""
    out = asdict(s)
    if s.outlier_rate == 0:
        del out["outlier_rate"], out["outlier_px"]
    return out
