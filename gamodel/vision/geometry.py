"""Self-occlusion geometry: closest points between lines of sight and body rods.

A line of sight is the segment from a camera centre ``C`` (s = 0) to a 3D point ``X`` (s = 1);
a rod is the segment ``A`` (t = 0) to ``B`` (t = 1) of a body segment, thickened into a capsule
of the segment's radius for occlusion. Everything is vectorised with numpy broadcasting and
robust for parallel and zero-length segments. Units: metres.
"""

from __future__ import annotations

import numpy as np

_EPS = 1e-12


def _dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return np.einsum("...k,...k->...", u, v)


def segment_closest(p0, p1, q0, q1):
    """Closest points between segments ``p0 -> p1`` and ``q0 -> q1`` (any broadcastable shapes
    ``(..., 3)``). Returns ``(d, s, t)`` of the broadcast shape without the last axis: the
    shortest distance (m) and the fractions ``s``, ``t`` in [0, 1] along each segment.

    Follows Ericson, *Real-Time Collision Detection* (2005), section 5.1.9, branch-free: parallel
    segments (zero denominator) start from ``s = 0``; a zero-length segment gets fraction 0.
    """
    p0, p1, q0, q1 = (np.asarray(x, dtype=float) for x in (p0, p1, q0, q1))
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, e = _dot(d1, d1), _dot(d2, d2)
    b, c, f = _dot(d1, d2), _dot(d1, r), _dot(d2, r)
    a, b, c, e, f = np.broadcast_arrays(a, b, c, e, f)
    s, t = _closest_params(a, b, c, e, f)
    gap = (p0 + s[..., None] * d1) - (q0 + t[..., None] * d2)
    return np.sqrt(_dot(gap, gap)), s, t


def _safe_div(num, den):
    return np.where(den > _EPS, num / np.where(den > _EPS, den, 1.0), 0.0)


def _closest_params(a, b, c, e, f):
    """Ericson's segment-segment parameters from the dot products (all the same shape)."""
    denom = a * e - b * b
    scale = np.maximum(a * e, _EPS)
    s = np.where(denom > 1e-12 * scale, np.clip(_safe_div(b * f - c * e, denom), 0.0, 1.0), 0.0)
    s = np.where(a > _EPS, s, 0.0)
    t = _safe_div(b * s + f, e)
    s_lo = np.clip(_safe_div(-c, a), 0.0, 1.0)       # t clamped to 0
    s_hi = np.clip(_safe_div(b - c, a), 0.0, 1.0)    # t clamped to 1
    s = np.where(t < 0.0, s_lo, np.where(t > 1.0, s_hi, s))
    t = np.clip(t, 0.0, 1.0)
    s = np.where(e > _EPS, s, s_lo)                   # point rod: project onto the sight
    t = np.where(e > _EPS, t, 0.0)
    return s, t


def sight_rod_closest(cam_centres, points, rod_a, rod_b):
    """Closest approach of every line of sight to every rod.

    cam_centres (M, 3), points (N, 3), rod_a (S, 3), rod_b (S, 3), metres.
    Returns ``(d, s, t)``, each (M, N, S): the shortest distance (m) between the sight segment
    camera m -> point n and rod s; ``s`` in [0, 1] the fraction along the sight segment from the
    camera (0) to the point (1); ``t`` in [0, 1] the fraction along the rod from ``rod_a``.
    """
    C = np.asarray(cam_centres, float)[:, None, None, :]
    X = np.asarray(points, float)[None, :, None, :]
    A = np.asarray(rod_a, float)[None, None, :, :]
    B = np.asarray(rod_b, float)[None, None, :, :]
    return segment_closest(C, X, A, B)


def occluded(cam_centres, markers, rod_a, rod_b, radii, exclude=None):
    """Which markers each camera cannot see because a body rod is in the way.

    cam_centres (M, 3), markers (N, 3), rod_a / rod_b (S, 3) metres, radii (S,) metres,
    exclude (N, S) bool (True: rod s is marker n's own and never hides it; None = nothing).
    Returns (M, N) bool. Marker n is hidden from camera m when some rod's capsule is in the
    way in front of it: the capsule (axis rod_a -> rod_b, radius r) meets the part of the
    sight segment that lies more than r in front of the marker (camera -> X - r u, u the unit
    viewing direction) and does not contain the marker itself. So a rod at or behind the
    marker never hides it, and neither does a neighbouring limb touching the marker (a skin
    marker inside another capsule, e.g. two hands on one club: the crude capsules overlap).
    """
    return occluded_batch(cam_centres, np.asarray(markers, float)[None],
                          np.asarray(rod_a, float)[None], np.asarray(rod_b, float)[None],
                          radii, exclude)[0]


def occluded_batch(cam_centres, markers, rod_a, rod_b, radii, exclude=None):
    """:func:`occluded` for T poses at once: markers (T, N, 3), rod_a / rod_b (T, S, 3);
    cam_centres (M, 3), radii (S,), exclude (N, S). Returns (T, M, N) bool."""
    C = np.asarray(cam_centres, float)[None, :, None, None, :]
    X = np.asarray(markers, float)[:, None, :, None, :]
    A = np.asarray(rod_a, float)[:, None, None, :, :]
    B = np.asarray(rod_b, float)[:, None, None, :, :]
    radii = np.asarray(radii, float)
    view = X - C                                                 # (T, M, N, 1, 3)
    dist = np.linalg.norm(view, axis=-1, keepdims=True)
    near = X - np.minimum(radii[:, None], dist) * view / np.maximum(dist, 1e-12)
    d, _, _ = segment_closest(C, near, A, B)                     # (T, M, N, S)
    inside, _, _ = segment_closest(X[:, :1], X[:, :1], A, B)     # (T, 1, N, S) marker to rod
    hit = (d < radii) & (inside >= radii)
    if exclude is not None:
        hit &= ~np.asarray(exclude, bool)[None, None]
    return hit.any(axis=-1)


def own_rods(marker_pos, joint_pos, segment_ends, marker_segment, tol: float = 1e-6):
    """Default ``exclude`` mask (N, S): a marker's own segment, plus every rod with an end at the
    marker (e.g. a knee marker is on both thigh and shank). marker_pos (N, 3) and joint_pos
    (J, 3) at any one pose, segment_ends (S, 2) int rows of joint_pos, marker_segment (N,) int."""
    marker_pos, joint_pos = np.asarray(marker_pos, float), np.asarray(joint_pos, float)
    ends = joint_pos[np.asarray(segment_ends, int)]              # (S, 2, 3)
    gap = np.linalg.norm(marker_pos[:, None, None, :] - ends[None], axis=-1).min(axis=-1)
    mask = gap <= tol
    mask[np.arange(len(marker_pos)), np.asarray(marker_segment, int)] = True
    return mask


def sight_ball_geometry(cam_centres, points):
    """Every point as a ball against every other point's line of sight, for T poses at once.

    cam_centres (M, 3), points (..., N, 3) metres. Returns (d2, along, length): d2 (..., M, N, N)
    the squared distance from point j to the line camera m -> point n, along (..., M, N, N) the
    distance from camera m to the foot of that perpendicular (j's depth along n's sight) and
    length (..., M, N, 1) the distance from camera m to point n. Point j lies in front of point n
    by ``length - along``; NaN points give NaN entries (every comparison false)."""
    C = np.asarray(cam_centres, float)[:, None, :]                       # (M, 1, 3)
    V = np.asarray(points, float)[..., None, :, :] - C                   # (..., M, N, 3)
    length = np.sqrt(np.einsum("...k,...k->...", V, V))[..., None]       # (..., M, N, 1)
    along = np.einsum("...nk,...jk->...nj", V, V) / np.maximum(length, _EPS)
    d2 = np.einsum("...jk,...jk->...j", V, V)[..., None, :] - along ** 2
    return np.maximum(d2, 0.0), along, length


def hidden_by_balls(cam_centres, points, radius: float) -> np.ndarray:
    """(..., M, N) bool: point n hidden from camera m behind another point's ball of ``radius``
    (m): the ball's centre within ``radius`` of the line of sight and nearer to the camera along
    it by more than ``radius`` (a ball beside the point, about as deep, covers part of its image
    at most: the images merge instead). points (..., N, 3), cam_centres (M, 3)."""
    d2, along, length = sight_ball_geometry(cam_centres, points)
    with np.errstate(invalid="ignore"):
        hit = (d2 < radius ** 2) & (along > 0.0) & (along < length - radius)
    return hit.any(axis=-1)
