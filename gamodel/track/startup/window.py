"""Window stage of the start-up (:mod:`gamodel.track.startup.init`): gated 2D association of predicted
marker images and the joint 2D fit of all window frames.

With ``fit_lengths`` the window fit runs twice: a first association at ``first_gate_px`` (wide
enough for markers whose offsets are a few cm off the YAML values) and a fit of poses and
parameters, then a re-association with the fitted poses and parameters at ``gate_px`` and a
second fit. A single pass at ``gate_px`` leaves such markers unassociated, so their offsets stay
at the YAML values and the labelling drifts.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.optimize import linear_sum_assignment

from gamodel.fitting import fit
from gamodel.vision.projection import depth, project

_BIG = 1e9


def associate(module, cams, q, p, dets, gate_px: float):
    """Gated optimal assignment of predicted marker images to detections in each camera.

    cams packed (M, 21); q (N_STATE,); dets M arrays (n_m, 2). Returns (Observations, labels:
    per camera (n_m,) marker index or -1).
    """
    X = module.markers(q, p)
    pairs, uv, labels = [], [], []
    for m, cam in enumerate(cams):
        lab = np.full(len(dets[m]), -1)
        if len(dets[m]):
            d = np.linalg.norm(project(X, cam)[:, None] - dets[m][None], axis=2)
            d[~(depth(X, cam) > 0)] = _BIG
            r, c = linear_sum_assignment(np.where(d < gate_px, d, _BIG))
            hit = d[r, c] < gate_px
            lab[c[hit]] = r[hit]
            pairs += [(m, k) for k in r[hit]]
            uv.append(dets[m][c[hit]])
        labels.append(lab)
    uv = np.concatenate(uv) if uv else np.zeros((0, 2))
    return fit.Observations(np.array(pairs, int).reshape(-1, 2), uv.reshape(-1, 2)), labels


def _other_views(obs, labels, rows, dets):
    """obs of one frame plus the unlabelled views of each 3D candidate point (rows (P, M)
    detection indices) whose labelled views all name one marker seen in fewer than two cameras:
    such a marker is free along its one camera's ray, so its other views can lie far outside the
    tight gate."""
    pairs, uv = [obs.pairs], [obs.uv]
    n_cams = np.bincount(obs.pairs[:, 1], minlength=1) if len(obs.pairs) else np.zeros(1, int)
    for row in rows:
        views = [(m, d) for m, d in enumerate(row) if d >= 0]
        names = {int(labels[m][d]) for m, d in views if labels[m][d] >= 0}
        if len(names) != 1:
            continue
        k = names.pop()
        new = [(m, d) for m, d in views if labels[m][d] < 0]
        if new and (n_cams[k] if k < len(n_cams) else 0) < 2:
            pairs.append(np.array([(m, k) for m, _ in new], int))
            uv.append(np.array([dets[m][d] for m, d in new], float))
    return fit.Observations(np.concatenate(pairs).reshape(-1, 2),
                            np.concatenate(uv).reshape(-1, 2))


def window_fit(module, cams, window, Q, p, fit_lengths, s, rows=None, hold="auto"):
    """Joint 2D fit of all window frames (shared p when fit_lengths), on the gated associations
    completed by :func:`_other_views` (rows: per frame the candidate points' detection rows).
    With fit_lengths: a first pass at ``s.first_gate_px``, then a second from its poses and
    parameters at ``s.gate_px`` (module docstring); ``hold`` as in gamodel.fitting.fit.fit_3d.
    Returns FitResult, obs."""
    if fit_lengths and s.first_gate_px and s.first_gate_px > s.gate_px:
        res, _ = _one_pass(module, cams, window, Q, p, True, replace(s, gate_px=s.first_gate_px),
                           rows, hold)
        Q, p = res.Q, res.p
    return _one_pass(module, cams, window, Q, p, fit_lengths, s, rows, hold)


def _one_pass(module, cams, window, Q, p, fit_lengths, s, rows=None, hold="auto"):
    """Associate every frame at ``s.gate_px`` (plus :func:`_other_views`), fit jointly."""
    obs = []
    for t, (q, d) in enumerate(zip(Q, window)):
        o, labels = associate(module, cams, q, p, d, s.gate_px)
        obs.append(o if rows is None else _other_views(o, labels, rows[t], d))
    res = fit.fit_2d(module, cams, obs, Q, p, fit_params=fit_lengths, loss="soft_l1",
                     solver="lm", max_nfev=20, prior_sigma=param_prior(module, s), smooth_sigma=s.smooth,
                     pose_sigma=s.pose_sigma, hold=hold)
    return res, obs


def param_prior(module, s) -> np.ndarray:
    """(N_PARAM,) std of the start-up's prior on p toward the YAML values, metres
    (gamodel.fitting.lsq.prior_sigmas with ``prior_sigma`` and ``length_prior``)."""
    from gamodel.fitting.lsq import prior_sigmas
    return prior_sigmas(module, s.prior_sigma, s.length_prior)


def start_frame(module, Q, p, enough) -> int:
    """First window frame with enough markers whose fitted markers agree with the neighbouring
    frames' (midpoint, or linear extrapolation at the ends): a frame deviating by more than
    3 x the median deviation + 1 cm holds a local swap (e.g. two markers a few cm apart)."""
    X = module.markers_batch(Q, p)
    ok = enough.copy()
    if len(X) >= 3:
        pred = np.concatenate([2 * X[1:2] - X[2:3], 0.5 * (X[:-2] + X[2:]), 2 * X[-2:-1] - X[-3:-2]])
        dev = np.linalg.norm(X - pred, axis=2).max(1)
        ok &= dev <= 3 * np.median(dev) + 0.01
    return int(np.flatnonzero(ok)[0]) if ok.any() else int(np.flatnonzero(enough)[0])


def inlier_rms(res: fit.FitResult, gate_px: float) -> float:
    d = res.residuals[np.isfinite(res.residuals)]
    d = d[d < gate_px]
    return float(np.sqrt(np.mean(d ** 2))) if len(d) else np.inf


