"""The health flags' consistent leftovers, computed for every camera pair at once, count what the
pair-by-pair search counts (the reference below, the implementation it replaced), and count the
views of a marker the estimate left unexplained while clutter stays near zero."""

import numpy as np
import pytest

from gamodel.runtime.backend import packed_cameras
from gamodel.data.sim.detections import simulate_case
from gamodel.track.post import flags
from gamodel.vision.projection import project, undistort
from gamodel.vision.triangulate import (essential_matrix, normalised_projections,
                                        triangulate_normalised)


def reference(cams, dets, assign) -> int:
    """Pair by pair: each pair's epipolar candidates, triangulated, a third camera's support."""
    left = [np.delete(d, a[a >= 0], axis=0) for d, a in zip(dets, assign)]
    have = [m for m, lo in enumerate(left) if len(lo)]
    if len(have) < 3:
        return 0
    xy = {m: undistort(left[m], cams[m]) for m in have}
    used = {m: np.zeros(len(left[m]), bool) for m in have}
    P = normalised_projections(cams)
    for i, a in enumerate(have):
        for b in have[i + 1:]:
            E = essential_matrix(cams[a], cams[b])
            h1 = np.c_[xy[a], np.ones(len(xy[a]))]
            h2 = np.c_[xy[b], np.ones(len(xy[b]))]
            lines = h1 @ E.T
            d = np.abs(lines @ h2.T) / np.linalg.norm(lines[:, :2], axis=1)[:, None] * cams[b][0]
            ia, ib = np.nonzero(d < flags.EPIPOLAR_PX)
            if not len(ia):
                continue
            X = triangulate_normalised(np.stack([xy[a][ia], xy[b][ib]], axis=1), P[[a, b]])
            ok = np.zeros(len(X), bool)
            for c in [c for c in have if c not in (a, b)]:
                dist = np.linalg.norm(project(X, cams[c])[:, None] - left[c][None], axis=2)
                ok |= dist.min(axis=1) < flags.SUPPORT_PX
            used[a][ia[ok]], used[b][ib[ok]] = True, True
    return int(sum(u.sum() for u in used.values()))


@pytest.fixture(scope="module")
def take():
    case = simulate_case("walking", cameras=8, frames=12, seed=4, false_alarms=3.0)
    return case, packed_cameras(case.cams)


def _assign(case, k, rng, share):
    """(M, N) detection index per marker from the truth labels, a share of markers left out."""
    M, N = len(case.cams), case.module.N_MARKER
    out = np.full((M, N), -1)
    for m in range(M):
        for q, lab in enumerate(case.labels[k][m]):
            if lab >= 0 and rng.random() > share:
                out[m, lab] = q
    return out


def test_every_pair_at_once_counts_what_the_pair_by_pair_search_counts(take):
    case, cams = take
    rng = np.random.default_rng(0)
    counts = []
    for k in range(case.n_frames):
        for share in (0.0, 0.3, 1.0):
            a = _assign(case, k, rng, share)
            got = flags.consistent_leftovers(cams, case.detections[k], a)
            assert got == reference(cams, case.detections[k], a), (k, share)
            counts.append((share, got))
    full = [c for s, c in counts if s == 1.0]
    none = [c for s, c in counts if s == 0.0]
    assert min(full) >= 3 * case.module.N_MARKER  # unexplained markers: views in most cameras
    assert max(none) <= 3  # only clutter left: chance coincidences at most


def test_fewer_than_three_cameras_with_leftovers_count_nothing(take):
    case, cams = take
    dets = [d if m < 2 else d[:0] for m, d in enumerate(case.detections[0])]
    assert flags.consistent_leftovers(cams, dets, np.full((len(cams), 8), -1)) == 0
