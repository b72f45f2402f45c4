"""The per-frame health flags: tracked / uncertain / lost, from what the tracker sees, never
from truth (issue 15, "no silent failure"; docs/formats.md, "The health column").

Evidence per processed frame (``frame_features``, forward or backward pass, after the update;
a (N_FEATURES,) vector indexed by the constants below): the (camera, marker) pairs the
prediction expects to be detected (inside the image, P_D > VISIBLE_PD) and how many found a
detection; the median per-pair NIS of the assigned detections; the markers expected in two or
more views that found none; the unassigned detections that triangulate into one point seen by
three or more cameras (a marker the estimate leaves unexplained; clutter and reflections,
independent per camera, rarely do); and, once after the run (``model_gaps_mm``), the gap
between each estimated marker and the point its assigned detections triangulate to.

Flags (``frame_levels``, after the run): the evidence pooled over a centred window of WINDOW
frames (``running``); lost when most predicted-visible pairs found nothing, uncertain when the
miss share, the NIS, the consistent leftovers or the unseen markers rise above the take's own
baseline (real labs have markers the model leaves out and markers hidden all take long), or the
model gap exceeds UNCERTAIN_GAP_MM (or twice a noisy detector's baseline gap); a flag spreads DILATE frames to
either side as uncertain. The forward loop also counts a frame as bad while the causal version
(``trailing_lost``) says lost, so a run of them re-initialises (gamodel.track.runstate).
"""

from __future__ import annotations

import warnings
from functools import lru_cache

import numpy as np

from gamodel.track.filters.stage import frame_pairs, pair_nis
from gamodel.vision.projection import project, undistort_rows
from gamodel.vision.triangulate import (essential_matrix, normalised_projections,
                                        triangulate_batch, triangulate_normalised)

PAIRS, NIS_MED, EXPECTED, FOUND, DETS, LEFT3D, GAP_MM, UNSEEN, N_FEATURES = range(9)
VISIBLE_PD = 0.5  # a (camera, marker) pair with P_D above this is expected to be detected
EPIPOLAR_PX = 4.0  # leftover pairs closer than this to each other's epipolar line may be one point
SUPPORT_PX = 6.0   # ... and a third camera's leftover this close to its reprojection confirms it
GAP_RESIDUAL_PX = 5.0  # a marker's assigned views agree when they triangulate within this


def frame_features(stage, uv, S, valid, pd, dets, assign) -> np.ndarray:
    """Evidence of one frame (N_FEATURES,): assigned pairs K; median per-pair prior NIS (chi^2
    with 2 dof for a right track); predicted-visible pairs (valid and P_D > VISIBLE_PD, in a
    camera with at least one detection in the frame while two cameras have one) and how
    many of them got a detection; detections in the frame; unassigned detections seen as one
    3D point by >= 3 cameras (``consistent_leftovers``: a marker the estimate does not explain);
    the markers predicted visible in >= 2 cameras that got no detection at all (a marker the
    estimate places where nothing is: its lengths or pose wrong, its views left over);
    the gap (mm) between the estimate and its triangulated detections (NaN here: filled in
    after the run by ``model_gaps_mm``). stage: the filter stage (its packed cameras
    ``cams``); uv (M, N, 2) and S (M, N, 2, 2) the predicted pixels and innovation covariances,
    valid and pd (M, N), dets list of M (Q_m, 2) pixels, assign (M, N) detection index or -1."""
    out = np.zeros(N_FEATURES)
    # a camera without any detection in the frame (dark, unplugged, blinded) says nothing of
    # where the body is: its pairs are not expected (gamodel.track.post.cameras names it) while
    # two others still work; with fewer the body cannot be triangulated and its misses count
    working = np.array([len(d) > 0 for d in dets])
    expected = valid & (pd > VISIBLE_PD)
    if working.sum() >= 2:
        expected &= working[:, None]
    out[EXPECTED], out[FOUND] = expected.sum(), (expected & (assign >= 0)).sum()
    out[UNSEEN] = ((expected.sum(axis=0) >= 2) & ~(assign >= 0).any(axis=0)).sum()
    out[DETS] = sum(len(d) for d in dets)
    out[LEFT3D] = consistent_leftovers(stage.cams, dets, assign)
    _, z, pairs = frame_pairs(assign, dets)
    out[PAIRS] = len(pairs)
    out[NIS_MED] = out[GAP_MM] = np.nan  # GAP_MM: model_gaps_mm, after the run
    if len(pairs):
        m, n = pairs[:, 0], pairs[:, 1]
        out[NIS_MED] = np.median(pair_nis(z.reshape(-1, 2) - uv[m, n], S[m, n]))
    return out


def model_gaps_mm(X: np.ndarray, assign: np.ndarray, get, cams: np.ndarray) -> np.ndarray:
    """(T,) per frame, the RMS over the markers with >= 2 assigned views of the distance (mm)
    between the estimate's marker and the point its assigned detections triangulate to, the
    views agreeing within GAP_RESIDUAL_PX: a direct, model-free look at the 3D error (a
    subject the model's lengths do not fit leaves a gap the innovations, spread over P, hide).
    NaN for a frame without such a marker. Run once after the run, all frames in one
    triangulation (per frame it cost as much as the filter). X (T, N, 3) metres, NaN where no
    estimate; assign (T, M, N); get(k): frame k's detections (list over M cameras of (Q, 2));
    cams (M, 21) packed."""
    T, M, N = assign.shape
    uv, mask = np.zeros((T, N, M, 2)), np.transpose(assign >= 0, (0, 2, 1)).copy()
    mask &= np.isfinite(X).all(axis=2)[:, :, None]
    for k in np.flatnonzero(mask.any(axis=(1, 2))):
        dets = get(int(k))
        for m in range(M):
            n = np.flatnonzero(mask[k, :, m])
            uv[k, n, m] = np.asarray(dets[m])[assign[k, m, n]]
    two = mask.sum(axis=2) >= 2  # (T, N)
    out = np.full(T, np.nan)
    if not two.any():
        return out
    P, res = triangulate_batch(uv[two], cams, mask[two])
    gap = np.where(np.nanmax(res, axis=1) < GAP_RESIDUAL_PX,
                   np.linalg.norm(P - X[two], axis=1) * 1e3, np.nan)
    sq = np.full((T, N), np.nan)
    sq[two] = gap ** 2
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # frames without a marker stay NaN
        return np.sqrt(np.nanmean(sq, axis=1))


def consistent_leftovers(cams: np.ndarray, dets: list, assign: np.ndarray) -> int:
    """Unassigned detections that are views of one 3D point seen by at least three cameras:
    two leftovers within EPIPOLAR_PX of each other's epipolar line, triangulated, and a third
    camera's leftover within SUPPORT_PX of its reprojection. Clutter and reflections (independent
    per camera) rarely pass; the views of a marker the estimate left unexplained do. cams (M, 21)
    packed, dets list of M (Q_m, 2) pixels, assign (M, N). Returns the count of such detections.
    Every camera pair at once (no loop over pairs: 40 cameras have 780 of them, which cost
    more than the rest of the frame), one projection per camera for the support."""
    left = [np.delete(d, a[a >= 0], axis=0) for d, a in zip(dets, assign)]
    have = [m for m, l in enumerate(left) if len(l)]
    if len(have) < 3:
        return 0
    cam = np.concatenate([np.full(len(left[m]), m) for m in have])
    xy = undistort_rows(np.concatenate([left[m] for m in have]), cams[cam])  # ideal normalised
    i, j = _epipolar_pairs(cams, cam, xy)
    if not len(i):
        return 0
    views = np.stack([cam[i], cam[j]], axis=1)
    X = triangulate_normalised(np.stack([xy[i], xy[j]], axis=1), normalised_projections(cams)[views])
    ok = _supported(X, cams, left, have, views)
    used = np.zeros(len(cam), bool)
    used[i[ok]], used[j[ok]] = True, True
    return int(used.sum())


def _epipolar_pairs(cams, cam: np.ndarray, xy: np.ndarray) -> tuple:
    """(i, j) indices of the leftovers of two cameras, cam[i] < cam[j], whose point j lies within
    EPIPOLAR_PX (pixels of camera j: its focal length) of point i's epipolar line x_j^T E x_i."""
    h = np.concatenate([xy, np.ones((len(xy), 1))], axis=1)
    E = _essentials(np.ascontiguousarray(cams, dtype=float).tobytes(), len(cams))
    lines = np.einsum("pqab,pb->pqa", E[cam[:, None], cam[None, :]], h)  # in image of q
    with np.errstate(invalid="ignore", divide="ignore"):
        d = np.abs(np.einsum("pqa,qa->pq", lines, h)) / np.linalg.norm(lines[..., :2], axis=2)
    near = (d * cams[cam, 0][None, :] < EPIPOLAR_PX) & (cam[:, None] < cam[None, :])
    return np.nonzero(near)


@lru_cache(maxsize=64)
def _essentials(cams: bytes, M: int) -> np.ndarray:
    """Essential matrices (M, M, 3, 3) of every ordered pair of packed cameras (as bytes: a rig
    asks for them every frame, so they are made once); the diagonal is unused (zero)."""
    rows = np.frombuffer(cams).reshape(M, -1)
    E = np.zeros((M, M, 3, 3))
    for a in range(M):
        for b in range(M):
            if a != b:
                E[a, b] = essential_matrix(rows[a], rows[b])
    return E


def _supported(X: np.ndarray, cams, left, have, views) -> np.ndarray:
    """(K,) whether points X (K, 3) have a leftover within SUPPORT_PX of their reprojection in
    a camera of ``have`` other than their own two ``views`` (K, 2)."""
    ok = np.zeros(len(X), bool)
    for c in have:
        d = np.linalg.norm(project(X, cams[c])[:, None] - left[c][None], axis=2)
        ok |= (d.min(axis=1) < SUPPORT_PX) & (views != c).all(axis=1)
    return ok


# ---------------------------------------------------------------------------- the flags

WINDOW = 9              # frames of the centred running evidence (0.15 s at 60 Hz)
BASE_QUANTILE = 0.25    # a take's baseline: this quantile of its running evidence
LOST_MISS = 0.6         # running share of predicted-visible pairs without a detection: lost above
UNCERTAIN_MISS = 0.1    # ... uncertain this far above the take's baseline
MAX_BASE_MISS = 0.25    # ... whose baseline is at most this
UNCERTAIN_NIS = 2.0     # running median per-pair NIS: uncertain above this times the baseline
MIN_UNCERTAIN_NIS = 3.0  # ... and never below this (a low-noise take's NIS is near 0.4)
MAX_BASE_NIS = 2.5      # ... whose baseline is at most this (chi^2 2 dof: median 1.4)
NO_PAIRS_NIS = 50.0     # the NIS of a frame without any assigned pair (no evidence for it)
UNCERTAIN_LEFT = 0.25   # running consistent leftovers per predicted-visible pair: uncertain this
                        # far above the take's baseline (a real lab's markers the model leaves
                        # out, e.g. a full-body set tracked with a lower body, are consistent
                        # 3D points in every frame: 0.7-0.95 per pair on HDM05, not a failure)
UNCERTAIN_GAP_MM = 25.0  # running median model gap: uncertain above (the benchmark's bad: 30),
UNCERTAIN_GAP_BASE = 2.0  # ... or above this times the take's baseline gap when larger
MAX_BASE_GAP_MM = 50.0   # ... whose baseline is at most this: a detector far noisier than
                         # markers (pose-estimator keypoints, ~10 px) leaves a 40 mm gap on a
                         # right track, which is its noise, not a failure
UNCERTAIN_UNSEEN = 1.0  # running median of markers expected in >= 2 views and found in none:
                        # uncertain at this many above the take's baseline, and at least this
MAX_BASE_UNSEEN = 1.0   # ... whose baseline is at most this (one marker hidden where the model
                        # expects it, or missing from the recording, all take long: the take's;
                        # more is failing)
DILATE = 3              # frames a flag spreads to either side as uncertain (the window lags)


def running(F: np.ndarray, window: int) -> np.ndarray:
    """Running evidence (T, 5) over a centred window of ``window`` frames, from features F
    (T, N_FEATURES): the pooled miss share (missed over predicted-visible pairs of the window:
    a per-frame share of ~20 pairs is too noisy to hold a 10 % baseline apart from a failure),
    pooled consistent leftovers (LEFT3D) per predicted-visible pair, the median per-pair NIS
    the median model gap (GAP_MM, mm; NaN where no frame of the window has one) and the median
    count of unseen markers (UNSEEN).
    Frames without features (never processed) add nothing; NaN where a window has none."""
    has = np.isfinite(F[:, EXPECTED])
    exp = np.where(has, F[:, EXPECTED], 0.0)
    miss = _window_sum(exp - np.where(has, F[:, FOUND], 0.0), window)
    left = _window_sum(np.where(has, F[:, LEFT3D], 0.0), window)
    n_exp, n_has = _window_sum(exp, window), _window_sum(has.astype(float), window)
    nis = np.where(F[:, PAIRS] > 0, F[:, NIS_MED], NO_PAIRS_NIS)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.stack([np.where(n_exp > 0, miss / n_exp, 1.0), left / np.maximum(n_exp, 1.0),
                        _running_median(np.where(has, nis, np.nan), window),
                        _running_median(np.where(has, F[:, GAP_MM], np.nan), window),
                        _running_median(np.where(has, F[:, UNSEEN], np.nan), window)], axis=1)
    out[n_has == 0] = np.nan
    return out


def _window_sum(x: np.ndarray, window: int) -> np.ndarray:
    """Centred running sum (T,) of x (T,) over ``window`` frames (shorter at the ends)."""
    h = window // 2
    c = np.concatenate([[0.0], np.cumsum(x)])
    k = np.arange(len(x))
    return c[np.minimum(k + h + 1, len(x))] - c[np.maximum(k - h, 0)]


def _running_median(x: np.ndarray, window: int) -> np.ndarray:
    """Centred running median (T,) of x (T,), NaN ignored; NaN where the whole window is."""
    h = window // 2
    win = np.lib.stride_tricks.sliding_window_view(np.pad(x, h, constant_values=np.nan), window)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN windows stay NaN
        return np.nanmedian(win, axis=1)


def levels(R: np.ndarray) -> np.ndarray:
    """(T,) 0 tracked, 1 uncertain, 2 lost from running evidence R (T, 5) (``running``). The
    miss share, the NIS, the consistent leftovers and the unseen markers are judged against the
    take's own baseline (``baseline``): how
    often a right track misses a marker (occlusion the model does not foresee, the detector's
    drops) and how large its innovations are (the detector's noise against the model's) vary
    from take to take by more than a failure moves them."""
    miss, left, nis, gap, unseen = R.T
    b_miss, b_nis = baseline(miss, MAX_BASE_MISS), baseline(nis, MAX_BASE_NIS)
    b_left, b_unseen = baseline(left, np.inf), baseline(unseen, MAX_BASE_UNSEEN)
    gap_limit = max(UNCERTAIN_GAP_MM, UNCERTAIN_GAP_BASE * baseline(gap, MAX_BASE_GAP_MM))
    with np.errstate(invalid="ignore"):  # NaN evidence compares False: no flag from it
        unc = ((miss > b_miss + UNCERTAIN_MISS) | (left > b_left + UNCERTAIN_LEFT)
               | (nis > max(b_nis * UNCERTAIN_NIS, MIN_UNCERTAIN_NIS)) | (gap > gap_limit)
               | (unseen >= max(UNCERTAIN_UNSEEN, b_unseen + UNCERTAIN_UNSEEN)))
        out = np.where(miss > LOST_MISS, 2, unc.astype(int))
    return np.where(np.isfinite(miss), out, 0)


def baseline(x: np.ndarray, cap: float) -> float:
    """A take's usual value of running evidence x (T,): its BASE_QUANTILE over the frames that
    have one, at most ``cap`` (a take worse than that everywhere is failing, not its baseline)."""
    x = x[np.isfinite(x)]
    return min(float(np.quantile(x, BASE_QUANTILE)), cap) if len(x) else cap


def dilate(level: np.ndarray, frames: int) -> np.ndarray:
    """Each frame's level raised to the highest within ``frames`` on either side, (T,)."""
    if frames <= 0 or len(level) == 0:
        return level
    pad = np.pad(level, frames, constant_values=0)
    return np.lib.stride_tricks.sliding_window_view(pad, 2 * frames + 1).max(axis=1)


def frame_levels(F: np.ndarray) -> np.ndarray:
    """(T,) 0 tracked, 1 uncertain, 2 lost per frame from features F (T, N_FEATURES); the
    frames next to a flagged one are uncertain at least (not lost: they have not shown it)."""
    level = levels(running(F, WINDOW))
    return np.maximum(level, np.minimum(dilate(level, DILATE), 1))


PART_WINDOW = 12      # frames of the trailing evidence of a limb lost (0.2 s at 60 Hz)
PART_LEFT = 6         # ... consistent leftovers in every one of them: a body-part's views
PART_LEFT_SHARE = 0.08  # ... and at least this share of the predicted-visible pairs
PART_UNSEEN = 1       # ... with a marker expected in two views and found in none


def trailing_part_lost(F: np.ndarray, k: int, lo: int) -> bool:
    """Whether a body part has left the estimate by frame k (the forward loop then tries a
    re-initialisation while still tracking). Against the baseline of the PART_WINDOW frames
    after the start-up at ``lo`` (their medians: a real lab's markers the model leaves out are
    consistent leftovers in every frame, a marker behind the body unseen all take long), in
    each of the PART_WINDOW frames up to k the unassigned detections hold more views of 3D
    points (at least PART_LEFT more, and PART_LEFT_SHARE of the predicted-visible pairs: a
    limb's markers seen where the model does not put them) and PART_UNSEEN more markers
    expected in two views found none (the model's limb where nothing is)."""
    W = PART_WINDOW
    if k - lo + 1 < 2 * W:
        return False
    base = F[lo: lo + W]
    left0, unseen0 = np.nanmedian(base[:, LEFT3D]), np.nanmedian(base[:, UNSEEN])
    f = F[k - W + 1: k + 1]
    left = f[:, LEFT3D] >= left0 + np.maximum(PART_LEFT, PART_LEFT_SHARE * f[:, EXPECTED])
    return bool(np.all(left & (f[:, UNSEEN] >= unseen0 + PART_UNSEEN)))


def trailing_lost(F: np.ndarray, k: int, lo: int) -> bool:
    """Whether the forward loop should count frame k as lost (gamodel.track.runstate): over the
    trailing window of WINDOW frames since the start-up at ``lo``, features F (T, N_FEATURES),
    more than LOST_MISS of the predicted-visible pairs found no detection (causal: the frames
    after k are not seen yet). No predicted-visible pair is no evidence (False)."""
    f = F[max(lo, k - WINDOW + 1): k + 1]
    f = f[np.isfinite(f[:, EXPECTED])]
    exp = f[:, EXPECTED].sum()
    return bool(exp > 0 and (exp - f[:, FOUND].sum()) > LOST_MISS * exp)
