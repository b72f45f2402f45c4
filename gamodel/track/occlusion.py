"""Detection probability P_D per (camera, marker) from the predicted pose: self-occlusion by rods.

The paper (eq. 9) lowers a marker's probability of detection when its line of projection passes
behind one of the body's own rods, using the distance ``d2`` between the rod and the line of
sight (along their common perpendicular, which with the rod spans the plane the paper draws)
and the rod width ``sigma``. What is implemented, exactly:

    P_D[m, n] = pd0 * prod_{s in front} (1 - exp(-d2[m, n, s]^2 / (2 sigma_s^2)))

* ``d2[m, n, s]``: shortest distance between the *segment* camera m -> marker n and the
  *segment* rod s (:func:`gamodel.vision.geometry.sight_rod_closest`). Using segments, not infinite
  lines, means a rod that ends short of the line of sight, or that lies beyond the marker, does
  not count.
* "in front": the closest approach lies strictly between camera and marker (sight fraction
  ``s < 1``); a rod whose nearest point to the sight is the marker itself (``s = 1``, i.e.
  beside or behind the marker) never hides it. The same rule as :func:`gamodel.vision.geometry.occluded`.
* rods with ``exclude[n, s]`` (the marker's own segment and rods that end at it) are skipped:
  the marker sits on their surface, so ``d2`` would be ~0 without any occlusion.
* ``sigma_s`` = the rod's radius (m): a line of sight through the rod's axis gives factor 0,
  one grazing the silhouette (d2 = radius) 0.39, and at 3 radii the rod no longer matters
  (0.99). The smooth fall-off stands in for the uncertainty of the predicted pose, so a marker
  predicted just at the edge keeps a usable P_D rather than flipping between pd0 and 0.
* independent rods multiply, as independent chances of not being blocked.

The tracker clips the result away from 0 and 1 before taking logarithms.

Markers hide markers too (:func:`marker_occlusion`): a marker ball nearer to the camera, close
to another marker's line of sight, covers it. The tracker multiplies the rods' P_D by that
factor (``TrackerConfig``'s ``occlusion.marker_radius``).
"""

from __future__ import annotations

import numpy as np

from gamodel.vision.geometry import sight_ball_geometry, sight_rod_closest

__all__ = ["detection_probability", "marker_occlusion"]

_EPS = 1e-12  # as gamodel.vision.geometry: below this a squared length counts as zero


def detection_probability(cam_centres: np.ndarray, markers: np.ndarray, rod_a: np.ndarray,
                          rod_b: np.ndarray, radii: np.ndarray, exclude: np.ndarray | None = None,
                          pd0: float = 0.95) -> np.ndarray:
    """P_D (M, N) of every marker in every camera.

    cam_centres (M, 3), markers (N, 3), rod_a / rod_b (S, 3) rod end points, radii (S,) rod
    radii, all metres; exclude (N, S) bool (True: rod never hides that marker; None = none);
    pd0 the unoccluded detection probability.
    """
    radii = np.asarray(radii, dtype=float)
    if radii.size == 0:
        return np.full((np.shape(cam_centres)[0], np.shape(markers)[0]), float(pd0))
    got = _closest_fast(cam_centres, markers, rod_a, rod_b)
    if got is None:  # a degenerate sight line or rod: the general (branch-free) geometry
        d, s, _ = sight_rod_closest(cam_centres, markers, rod_a, rod_b)      # (M, N, S)
        dd = d * d
    else:
        dd, s = got
    factor = -np.expm1(dd / (-2.0 * np.maximum(radii, 1e-9) ** 2))
    counts = s < 1.0 - 1e-9
    if exclude is not None:
        counts &= ~np.asarray(exclude, dtype=bool)
    factor[~counts] = 1.0
    return pd0 * factor.prod(axis=-1)


def _closest_fast(cam_centres, markers, rod_a, rod_b):
    """Squared distances and sight fractions (M, N, S) of :func:`gamodel.vision.geometry.
    sight_rod_closest` (Ericson's segment-segment closest points, the same expressions) in a
    few whole-array operations, or None when some sight line or rod has (near) zero length or
    a sight line is parallel to a rod (the general code handles those)."""
    C = np.asarray(cam_centres, dtype=float)
    A = np.asarray(rod_a, dtype=float)
    d1 = np.asarray(markers, dtype=float)[None] - C[:, None]             # (M, N, 3) sights
    d2 = np.asarray(rod_b, dtype=float) - A                              # (S, 3) rods
    r = C[:, None] - A[None]                                             # (M, S, 3)
    a = np.einsum("mnk,mnk->mn", d1, d1)[..., None]                      # (M, N, 1)
    e = np.einsum("sk,sk->s", d2, d2)                                    # (S,)
    b = d1 @ d2.T                                                        # (M, N, S)
    c = d1 @ r.transpose(0, 2, 1)                                        # (M, N, S)
    f = np.einsum("msk,sk->ms", r, d2)[:, None]                          # (M, 1, S)
    ae = a * e
    denom = ae - b * b
    if min(a.min(), e.min(), ae.min()) <= _EPS or (denom <= 1e-12 * ae).any():
        return None
    s = np.minimum(np.maximum((b * f - c * e) / denom, 0.0), 1.0)
    t = (b * s + f) / e
    hi = t > 1.0
    out = hi | (t < 0.0)
    if out.any():  # t clamped to 1: s = (b - c) / a, to 0: s = -c / a, clamped
        s_out = np.minimum(np.maximum((np.where(hi, b, 0.0) - c) / a, 0.0), 1.0)
        s = np.where(out, s_out, s)
    t = np.minimum(np.maximum(t, 0.0), 1.0)
    gap = s[..., None] * d1[:, :, None] - t[..., None] * d2
    gap += r[:, None]
    return np.einsum("mnsk,mnsk->mns", gap, gap), s


def marker_occlusion(cam_centres: np.ndarray, markers: np.ndarray, radius: float) -> np.ndarray:
    """Factor (M, N) on P_D for markers hidden behind other markers (spheres of ``radius`` m).

    A marker ball is not a rod, but it hides whatever lies behind it: where two markers' images
    nearly coincide in a camera, the nearer one covers the farther (a finger marker in front of
    a back-of-hand marker hides it; told it is visible, the tracker would give it the finger's
    image).
    Marker j counts against marker n in camera m when its centre is nearer to the camera along
    the sight than n's by more than one radius, with the rods' fall-off:
    ``prod_j (1 - exp(-d_j^2 / (2 radius^2)))``, d_j the distance from X_j to the sight line.
    cam_centres (M, 3), markers (N, 3) metres (NaN rows never hide anything)."""
    d2, along, length = sight_ball_geometry(cam_centres, markers)
    with np.errstate(invalid="ignore"):
        front = (along > 0.0) & (along < length - radius)
        factor = np.where(front, -np.expm1(-d2 / (2.0 * radius ** 2)), 1.0)
    factor = np.where(np.isfinite(factor), factor, 1.0)
    return factor.prod(axis=2)
