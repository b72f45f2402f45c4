"""Association benchmark: speed and accuracy of the paper's multi-camera association.

    python bench/association.py [--frames 600] [--quick]

Prints
1. Murty k-best per camera (8 markers x 23 options, k = 10): a textbook Murty on scipy versus
   gamodel.track.association.murty.k_best, on a fully gated (dense) matrix and on a realistically gated one;
2. gating a 10,000-detection frame;
3. per-frame association on simulated two_legs walking / tap_dance (gamodel.data.sim, 3 cameras,
   0.5 px noise, P_D0 0.95, 1 false alarm per camera per frame, self-occlusion on), with
   predictions made by perturbing the true state (std ``--sigma-q`` rad / m on every state
   parameter) and S from the generated Jacobian: time per frame (best of 3 passes) with the
   per-stage breakdown, and accuracy (fraction of frames whose best joint hypothesis is the
   true one; fraction of true detections given the right marker) for the full method
   (per-marker tables + P_R), the paper's literal scheme (per-camera Murty B = 8, then the
   B^M combinations with P_R), the full method without P_R, and greedy nearest neighbour;
4. count_combinations(8, [7, 7, 7]).
Not a test: figures depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gamodel.vision.geometry import own_rods  # noqa: E402
from gamodel.vision.projection import project_jacobian  # noqa: E402
from gamodel.track.association.associator import (Associator, NearestNeighbourAssociator,  # noqa: E402
                                       count_combinations)
from gamodel.track.association.gating import gate  # noqa: E402
from gamodel.track.association.murty import k_best, murty_plain  # noqa: E402
from gamodel.track.occlusion import detection_probability  # noqa: E402
from gamodel.vision.triangulate import camera_centres  # noqa: E402


def _best_of(fn, reps=3, number=200):
    """Best mean CPU seconds per call over ``reps`` passes of ``number`` calls."""
    best = np.inf
    for _ in range(reps):
        t0 = time.process_time()
        for _ in range(number):
            fn()
        best = min(best, (time.process_time() - t0) / number)
    return best


def bench_murty():
    rng = np.random.default_rng(0)
    N, Q = 8, 15                                   # 15 detections + 8 miss columns = 23 options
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
    print("Murty k-best, 8 markers x 23 options (15 detections + 8 misses), k = 10, "
          "ms per camera")
    print(f"{'matrix':<22}{'textbook Murty':>16}{'k_best':>10}")
    for name, c in cases:
        a, b = _best_of(lambda: murty_plain(c, 10)), _best_of(lambda: k_best(c, 10))
        ref, got = murty_plain(c, 10), k_best(c, 10)
        assert np.allclose([t for _, t in ref], [t for _, t in got])
        print(f"{name:<22}{a * 1e3:>16.3f}{b * 1e3:>10.3f}")


def bench_gating():
    rng = np.random.default_rng(1)
    uv = rng.uniform(0, 1280, (8, 2))
    A = rng.normal(0, 3, (8, 2, 2))
    S = A @ A.transpose(0, 2, 1) + np.eye(2)
    dets = rng.uniform(0, 1280, (10000, 2))
    t = _best_of(lambda: gate(uv, S, dets), number=50)
    print(f"\ngating 8 markers against 10,000 detections: {t * 1e3:.3f} ms")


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
        joints = self.mod.joints(q)
        ends = np.asarray(self.mod.SEGMENT_ENDS)
        excl = own_rods(X, joints, ends, self.mod.MARKER_SEGMENT)
        pd = detection_probability(self.centres, X, joints[ends[:, 0]], joints[ends[:, 1]],
                                   np.asarray(self.mod.SEGMENT_RADII), excl, 0.95)
        return np.array(uv), np.array(S), pd, np.array(valid)


def _truth(labels, N):
    """True assignment (M, N) from per-camera detection labels (marker index or -1)."""
    out = np.full((len(labels), N), -1)
    for m, lab in enumerate(labels):
        idx = np.flatnonzero(lab >= 0)
        out[m, lab[idx]] = idx
    return out


def bench_case(motion, frames, sigma_q, seed=0):
    from gamodel.data.sim.detections import simulate_case
    case = simulate_case(motion, cameras=3, frames=frames, seed=seed)
    mod, cams = case.module, case.cams
    pred = _Predictor(mod, cams, sigma_q, np.random.default_rng(seed + 1))
    packed = pred.packed
    sizes = np.array([c.size for c in cams], dtype=float)
    inputs = [pred(q) + (case.detections[t],) for t, q in enumerate(case.Q_true)]
    truths = [_truth(case.labels[t], mod.N_MARKER) for t in range(frames)]
    methods = [("full (tables + P_R)", Associator(B=8, pr_sigma_px=1.0)),
               ("paper (Murty B=8+P_R)", Associator(B=8, tables=False)),
               ("full, no P_R", Associator(B=8, use_pr=False)),
               ("nearest neighbour", NearestNeighbourAssociator())]
    print(f"\n{motion}: {frames} frames, 3 cameras, state perturbed by {sigma_q:g}")
    print("CPU ms per frame (best of 3 passes); mean per-stage wall ms: gate = gating and costs,"
          "\ntables = per-marker tuple tables, P_R and coupled groups, murty = per-camera Murty "
          "k-best\nand combinations; frames ok = best hypothesis entirely right; dets ok = true "
          "detections given\nthe right marker")
    print(f"{'method':<23}{'ms/frame':>9}{'gate':>7}{'tables':>7}{'murty':>7}{'merge':>7}"
          f"{'frames ok':>11}{'dets ok':>9}")
    for name, A in methods:
        best = np.inf
        for _ in range(3):
            t0 = time.process_time()
            hyps = [A.associate(uv, S, pd, va, d, packed, sizes)[0] for uv, S, pd, va, d in inputs]
            dt = (time.process_time() - t0) / frames
            if dt < best:
                best, chosen = dt, hyps
        stage = _stage_means(A, inputs, packed, sizes)
        ok = np.mean([np.array_equal(h.assign, tr) for h, tr in zip(chosen, truths)])
        true_dets = sum(int((tr >= 0).sum()) for tr in truths)
        right = sum(int(((h.assign == tr) & (tr >= 0)).sum()) for h, tr in zip(chosen, truths))
        print(f"{name:<23}{best * 1e3:>9.3f}" + "".join(f"{stage[k] * 1e3:>7.3f}" for k in
              ("gate", "independent", "kbest", "merge")) + f"{ok:>11.4f}{right / true_dets:>9.4f}")


def _stage_means(A, inputs, packed, sizes):
    """Mean per-stage seconds over the frames (from ``last_timings``)."""
    acc = {"gate": 0.0, "independent": 0.0, "kbest": 0.0, "merge": 0.0}
    for uv, S, pd, va, d in inputs:
        A.associate(uv, S, pd, va, d, packed, sizes)
        t = A.last_timings
        for k in acc:
            acc[k] += t.get(k, 0.0)
    return {k: v / len(inputs) for k, v in acc.items()}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=600)
    ap.add_argument("--sigma-q", type=float, default=0.01)
    ap.add_argument("--quick", action="store_true", help="fewer frames")
    args = ap.parse_args(argv)
    frames = 120 if args.quick else args.frames
    bench_murty()
    bench_gating()
    for motion in ("walking", "tap_dance"):
        for sq in (args.sigma_q, 3 * args.sigma_q):
            bench_case(motion, frames, sq)
    n = count_combinations(8, [7, 7, 7])
    print(f"\ncount_combinations(8, [7, 7, 7]) = {n} = {n:.3g} (paper: 6.13e16)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
