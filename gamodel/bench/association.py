"""Association benchmark: speed and accuracy of the paper's multi-camera association.

    gamodel bench --only association [--quick] [--json FILE]
    python -m gamodel.bench.association [--frames 600] [--quick]

Rows:
1. Murty k-best per camera (8 markers x 23 options, k = 10): a textbook Murty on scipy versus
   gamodel.track.association.murty.k_best, on a fully gated (dense) matrix and on realistically
   gated ones;
2. gating a 10,000-detection frame;
3. per-frame association on simulated two_legs walking / tap_dance (gamodel.data.sim, 3 cameras,
   simulator defaults), with predictions made by perturbing the true state (std ``sigma_q`` rad /
   m on every state parameter) and S from the generated Jacobian: CPU time per frame (best of 3
   passes) with the per-stage breakdown, and accuracy (fraction of frames whose best joint
   hypothesis is the true one; fraction of true detections given the right marker) for the full
   method (per-marker tables + P_R), the paper's literal scheme (per-camera Murty B = 8, then the
   B^M combinations with P_R), the full method without P_R, and greedy nearest neighbour;
4. count_combinations(8, [7, 7, 7]), the paper's count of joint hypotheses.
Not a test: the times depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from gamodel.track.association.associator import (Associator, NearestNeighbourAssociator,
                                                  count_combinations)
from gamodel.track.association.config import AssociationConfig
from gamodel.track.association.gating import gate
from gamodel.track.association.murty import k_best, murty_plain
from gamodel.track.occlusion import detection_probability
from gamodel.vision.geometry import own_rods
from gamodel.vision.projection import project_jacobian
from gamodel.vision.triangulate import camera_centres

MOTIONS = ("walking", "tap_dance")
SIGMA_Q = 0.01     # rad / m: the prediction's error; the cases use it and 3x it
FRAMES, QUICK_FRAMES = 600, 120
STAGES = ("gate", "independent", "kbest", "merge")  # Associator.last_timings keys


def _best_of(fn, reps=3, number=200):
    """Best mean CPU seconds per call over ``reps`` passes of ``number`` calls."""
    best = np.inf
    for _ in range(reps):
        t0 = time.process_time()
        for _ in range(number):
            fn()
        best = min(best, (time.process_time() - t0) / number)
    return best


def murty_matrices(seed: int = 0):
    """[(name, cost matrix)]: 8 markers x (15 detections + 8 miss columns), dense and gated."""
    rng = np.random.default_rng(seed)
    N, Q = 8, 15
    dense = np.full((N, Q + N), np.inf)
    dense[:, :Q] = rng.uniform(-5, 5, (N, Q))
    dense[np.arange(N), Q + np.arange(N)] = 3.0
    cases = [("fully gated (dense)", dense)]
    for name, p in (("~3.5 gated / marker", 0.12), ("~1.5 gated / marker", 0.04)):
        gated = dense.copy()
        mask = rng.random((N, Q)) < p
        mask[np.arange(N), rng.permutation(Q)[:N]] = True     # every marker gates its own
        gated[:, :Q][~mask] = np.inf
        cases.append((name, gated))
    return cases


def murty_rows(quick: bool = False) -> list:
    """Textbook Murty against k_best, ms per camera (k = 10); checks they agree."""
    out, number = [], 50 if quick else 200
    for name, c in murty_matrices():
        ref, got = murty_plain(c, 10), k_best(c, 10)
        if not np.allclose([t for _, t in ref], [t for _, t in got]):
            raise AssertionError(f"k_best disagrees with the textbook Murty on {name}")
        out.append({"section": "Murty k = 10", "item": name,
                    "textbook ms": 1e3 * _best_of(lambda: murty_plain(c, 10), number=number),
                    "k_best ms": 1e3 * _best_of(lambda: k_best(c, 10), number=number)})
    return out


def gating_row(quick: bool = False) -> dict:
    """Gating 8 markers against 10,000 detections, ms."""
    rng = np.random.default_rng(1)
    uv = rng.uniform(0, 1280, (8, 2))
    A = rng.normal(0, 3, (8, 2, 2))
    S = A @ A.transpose(0, 2, 1) + np.eye(2)
    dets = rng.uniform(0, 1280, (10000, 2))
    t = _best_of(lambda: gate(uv, S, dets), number=10 if quick else 50)
    return {"section": "gating", "item": "8 markers x 10000 detections", "ms": 1e3 * t}


class _Predictor:
    """Predicted images, S, P_D and visibility from a perturbed true state (the tracker's job)."""

    def __init__(self, module, cams, sigma_q, rng):
        self.mod, self.cams, self.sigma_q, self.rng = module, cams, sigma_q, rng
        self.packed = np.array([c.packed() for c in cams])
        self.centres = camera_centres(self.packed)
        self.R = module.MEASUREMENT_NOISE_PX ** 2 * np.eye(2)

    def __call__(self, q_true):
        q = q_true + self.rng.normal(0, self.sigma_q, q_true.shape)
        X, JX = self.mod.markers(q), self.mod.markers_jacobian(q)      # (N, 3), (N, 3, n)
        P = self.sigma_q ** 2 * np.eye(q.size)
        uv, S, valid = [], [], []
        for cam, row in zip(self.cams, self.packed):
            u, J = project_jacobian(X, row)
            H = J @ JX                                                    # (N, 2, n)
            uv.append(u)
            S.append(H @ P @ H.transpose(0, 2, 1) + self.R)
            valid.append(cam.visible(X))
        return np.array(uv), np.array(S), self._pd(q, X), np.array(valid)

    def _pd(self, q, X):
        joints = self.mod.joints(q)
        ends = np.asarray(self.mod.SEGMENT_ENDS)
        excl = own_rods(X, joints, ends, self.mod.MARKER_SEGMENT)
        return detection_probability(self.centres, X, joints[ends[:, 0]], joints[ends[:, 1]],
                                     np.asarray(self.mod.SEGMENT_RADII), excl, 0.95)


def _truth(labels, N):
    """True assignment (M, N) from per-camera detection labels (marker index or -1)."""
    out = np.full((len(labels), N), -1)
    for m, lab in enumerate(labels):
        idx = np.flatnonzero(lab >= 0)
        out[m, lab[idx]] = idx
    return out


def methods():
    """[(label, associator)] compared on every case."""
    # the paper's model (no 3D clutter, every marker present) for every row, so that the rows
    # differ only in the search and the P_R term
    paper = AssociationConfig.paper(B=8, pr_sigma_px=1.0)
    return [("full (tables + P_R)", Associator(paper)),
            ("paper (Murty B=8+P_R)", Associator(paper, tables=False)),
            ("full, no P_R", Associator(paper, use_pr=False)),
            ("nearest neighbour", NearestNeighbourAssociator())]


def case_inputs(motion: str, frames: int, sigma_q: float, seed: int = 0):
    """(per-frame associate() inputs, true assignments, packed cameras, image sizes)."""
    from gamodel.data.sim.detections import simulate_case
    case = simulate_case(motion, cameras=3, frames=frames, seed=seed)
    pred = _Predictor(case.module, case.cams, sigma_q, np.random.default_rng(seed + 1))
    sizes = np.array([c.size for c in case.cams], dtype=float)
    inputs = [pred(q) + (case.detections[t],) for t, q in enumerate(case.Q_true)]
    truths = [_truth(case.labels[t], case.module.N_MARKER) for t in range(frames)]
    return inputs, truths, pred.packed, sizes


def _timed_pass(A, inputs, packed, sizes):
    """(best CPU seconds per frame over 3 passes, that pass's best hypotheses)."""
    best, chosen = np.inf, None
    for _ in range(3):
        t0 = time.process_time()
        hyps = [A.associate(uv, S, pd, va, d, packed, sizes)[0] for uv, S, pd, va, d in inputs]
        dt = (time.process_time() - t0) / len(inputs)
        if dt < best:
            best, chosen = dt, hyps
    return best, chosen


def _stage_means(A, inputs, packed, sizes) -> dict:
    """Mean per-stage seconds over the frames (from ``last_timings``)."""
    acc = dict.fromkeys(STAGES, 0.0)
    for uv, S, pd, va, d in inputs:
        A.associate(uv, S, pd, va, d, packed, sizes)
        for k in acc:
            acc[k] += A.last_timings.get(k, 0.0)
    return {k: v / len(inputs) for k, v in acc.items()}


def _accuracy(chosen, truths) -> tuple:
    """(frames whose best hypothesis is entirely right, true detections given the right marker)."""
    ok = np.mean([np.array_equal(h.assign, tr) for h, tr in zip(chosen, truths)])
    true_dets = sum(int((tr >= 0).sum()) for tr in truths)
    right = sum(int(((h.assign == tr) & (tr >= 0)).sum()) for h, tr in zip(chosen, truths))
    return float(ok), right / true_dets


def case_rows(motion: str, frames: int, sigma_q: float) -> list:
    """One row per method on one simulated take (ms per frame, per stage, accuracy)."""
    inputs, truths, packed, sizes = case_inputs(motion, frames, sigma_q)
    out = []
    for name, A in methods():
        best, chosen = _timed_pass(A, inputs, packed, sizes)
        stage = _stage_means(A, inputs, packed, sizes)
        ok, dets = _accuracy(chosen, truths)
        out.append({"section": f"{motion} sigma {sigma_q:g}", "item": name, "ms/frame": 1e3 * best,
                    **{f"{k} ms": 1e3 * stage[k] for k in STAGES},
                    "frames ok": ok, "dets ok": dets})
    return out


def rows(quick: bool = False, frames: int | None = None, sigma_q: float = SIGMA_Q) -> list:
    """Every row of the benchmark (``gamodel bench --only association``)."""
    frames = frames or (QUICK_FRAMES if quick else FRAMES)
    out = murty_rows(quick) + [gating_row(quick)]
    for motion in MOTIONS:
        for sq in (sigma_q, 3 * sigma_q):
            out += case_rows(motion, frames, sq)
    n = count_combinations(8, [7, 7, 7])
    out.append({"section": "count_combinations", "item": "8 markers, 7 detections x 3 cameras",
                "count": n, "note": f"{n:.3g}"})
    return out


def main(argv=None) -> int:
    from gamodel.bench.table import format_table
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=FRAMES)
    ap.add_argument("--sigma-q", type=float, default=SIGMA_Q)
    ap.add_argument("--quick", action="store_true", help=f"{QUICK_FRAMES} frames")
    args = ap.parse_args(argv)
    print(format_table(rows(args.quick, None if args.quick else args.frames, args.sigma_q)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
