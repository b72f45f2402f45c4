"""Longer-span subject refit from the tracker's own 2D associations, and two-pass tracking.

The start-up (:mod:`gamodel.track.startup.init`, :mod:`gamodel.track.startup.window`) fits the subject
parameters p on a 10-frame window: too few poses to pin ~60 lengths and offsets of a real marker
set. After a first tracking pass this module takes the detections the tracker assigned to each
marker on ``n_frames`` frames spread over the first ``span`` tracked frames and fits p together
with those frames' poses by nonlinear least squares on the pixel residuals
(:func:`gamodel.fitting.fit.fit_2d`: the poses of the first pass are the initial values, robust
``soft_l1`` loss, a weak prior toward the YAML values, unobservable directions held). Then the
tracker runs a second time with the refitted p (:func:`track_two_pass`).

Frame choice (:func:`select_frames`): frames tracked (not lost) before ``span`` with at least
``min_marker_frac`` of the markers assigned in two or more cameras ("usable"); those are split
into ``n_frames`` runs of consecutive usable frames and from each run the frame with the most
assigned (camera, marker) pairs is taken, so the frames spread over the span (a walk's whole
gait cycle, several reaches) and each is well seen.

Wrong associations: the loss is ``soft_l1`` with ``f_scale`` 3 sigmas, then every observation
whose residual after that fit exceeds ``outlier_px`` is dropped and the fit repeated from its
result.

Fallback: with fewer than ``min_frames`` usable frames, or fewer than ``min_usable_frac`` (half)
of the span's frames (a short take; a first pass mostly lost, whose associations are not to be
trusted: a refit on them moves the offsets to fit the wrong labels), :func:`refit_params` raises :class:`RefitSkipped`; :func:`track_two_pass` then keeps the first
pass's parameters (``info["refit"] == "skipped"``, ``info["reason"]`` says why) and does not
run a second pass unless the first one stopped at ``span`` before the end of the take.

No sympy / codegen here: only the generated module's functions through :mod:`gamodel.fitting.fit`.
"""

from __future__ import annotations

import math
import time

import numpy as np

from gamodel.fitting import fit, lsq
from gamodel.runtime.backend import packed_cameras
from gamodel.track.post.config import RefitSettings


class RefitSkipped(RuntimeError):
    """Not enough tracked frames with assigned detections for a refit (the message says why)."""


def _getter(detections):
    return detections.per_camera if hasattr(detections, "per_camera") else detections.__getitem__


def select_frames(module, result, settings: RefitSettings | None = None) -> np.ndarray:
    """Frame indices (sorted) of a first-pass TrackResult to refit on (module docstring).
    Raises RefitSkipped with fewer than ``settings.min_frames`` usable frames."""
    from gamodel.track.post.outputs import LOST
    s = settings or RefitSettings()
    T = len(result.status)
    span = T if not s.span else min(int(s.span), T)
    assign = np.asarray(result.assign[:span])
    ok = (np.asarray(result.status[:span]) != LOST)
    ok &= np.isfinite(result.x[:span, :module.N_STATE]).all(axis=1)
    views = (assign >= 0).sum(axis=1)                       # (T, N) cameras per marker
    need = max(3, math.ceil(s.min_marker_frac * module.N_MARKER))
    usable = np.flatnonzero(ok & ((views >= 2).sum(axis=1) >= need))
    if len(usable) < max(s.min_frames, s.min_usable_frac * span):
        raise RefitSkipped(f"{len(usable)} of the first {span} frames are tracked with >= {need} "
                           f"markers assigned in >= 2 cameras; the refit needs "
                           f"{max(s.min_frames, math.ceil(s.min_usable_frac * span))}")
    pairs = views.sum(axis=1)
    picks = [run[np.argmax(pairs[run])] for run in np.array_split(usable, min(s.n_frames,
                                                                              len(usable)))]
    return np.array(sorted(picks), dtype=np.int64)


def observations(result, detections, frames) -> list:
    """gamodel.fitting.fit.Observations of ``frames``: each camera's detections the tracker assigned."""
    get = _getter(detections)
    out = []
    for t in frames:
        dets, a = get(int(t)), result.assign[t]
        m, n = np.nonzero(a >= 0)
        uv = np.array([dets[i][a[i, j]] for i, j in zip(m, n)], float).reshape(-1, 2)
        out.append(fit.Observations(np.stack([m, n], axis=1).astype(int).reshape(-1, 2), uv))
    return out


def _residuals(module, cams, obs, Q, p) -> list:
    """Per frame, the image distance (px) of every observation at poses Q and parameters p."""
    be = fit.FastBackend(module)
    out = []
    for o, q in zip(obs, Q):
        y, _ = be.measure(q, cams, o.pairs, p)
        out.append(np.linalg.norm(y.reshape(-1, 2) - o.uv, axis=1))
    return out


def refit_params(module, cams, detections, result, settings: RefitSettings | None = None,
                 p_prior=None):
    """Refit subject parameters p (and the chosen frames' poses) on a first-pass TrackResult's
    assigned detections; the prior pulls p toward ``p_prior`` (None: the YAML values; a fitted
    subject's parameters when refining that subject). Returns (p (N_PARAM,), info dict: frames, observations used and
    dropped, RMS pixel residual before / after, seconds). Raises RefitSkipped (too few frames)."""
    s = settings or RefitSettings()
    t0 = time.perf_counter()
    packed = packed_cameras(cams)
    frames = select_frames(module, result, s)
    obs = observations(result, detections, frames)
    Q0 = np.asarray(result.x[frames, :module.N_STATE], float)
    p0 = np.asarray(result.p, float)
    before = np.concatenate(_residuals(module, packed, obs, Q0, p0))
    prior = s.prior_sigma
    if p_prior is None and prior:  # toward the YAML values: a population's spread of lengths
        prior = lsq.prior_sigmas(module, prior, s.length_prior)
    kw = {"fit_params": True, "loss": s.loss, "f_scale": s.f_scale, "prior_sigma": prior,
          "max_nfev": s.max_nfev, "solver": "lm", "smooth_sigma": None, "hold": "auto",
          "pose_sigma": s.pose_sigma, "p_prior": p_prior}
    res = fit.fit_2d(module, packed, obs, Q0, p0, **kw)
    dropped = 0
    if s.outlier_px:
        r = _residuals(module, packed, obs, res.Q, res.p)
        keep = [ri <= s.outlier_px for ri in r]
        dropped = int(sum((~k).sum() for k in keep))
        if dropped:
            obs = [fit.Observations(o.pairs[k], o.uv[k]) for o, k in zip(obs, keep)]
            res = fit.fit_2d(module, packed, obs, res.Q, res.p, **kw)
    after = np.concatenate(_residuals(module, packed, obs, res.Q, res.p))
    info = {"refit": "done", "frames": frames.tolist(), "n_frames": len(frames),
            "observations": int(sum(len(o.pairs) for o in obs)), "dropped": dropped,
            "rms_px_before": float(np.sqrt(np.mean(before ** 2))),
            "rms_px_after": float(np.sqrt(np.mean(after ** 2))),
            "param_change_mm_max": float(np.max(np.abs(res.p - p0)) * 1e3) if len(p0) else 0.0,
            "seconds": time.perf_counter() - t0}
    return np.asarray(res.p, float), info


def track_two_pass(module, cams, detections, fps: float, config=None, settings=None,
                   associator=None, p=None, init_state=None, progress=None):
    """Track, refit p on the first pass's associations (:func:`refit_params`), track again.

    config: TrackerConfig of both passes (the second runs with ``startup.fit_lengths`` off and
    the refitted p; with ``config.startup.fit_lengths`` the first pass fits p at its start-up as
    usual); settings: RefitSettings, None: ``config.refit`` (``span``: the first pass stops
    there; ``rounds`` > 1: refit again on the span tracked with the refitted p, as often); associator: None (the tracker's
    default) or a callable returning a fresh associator for each pass; progress: as for
    Tracker.run, called by every pass (each with its own frame count); p, init_state: as for
    Tracker / Tracker.run (a given p, e.g. a subject fitted by ``gamodel fit-model`` on another
    take, is also the centre of the refit's prior: the refit refines that subject). Returns (TrackResult of the final pass, p, info): info holds the last
    refit's summary (or ``refit: "skipped"`` and ``reason``; ``history``: every round's),
    ``first`` (the first pass's TrackResult), ``p_first`` (its p), ``tracker`` (the final
    pass's Tracker, e.g. for its process model) and ``seconds`` per stage (first_pass, refit,
    second_pass: the passes after the first, summed).
    """
    from gamodel.track.tracker import Tracker, TrackerConfig
    cfg = config or TrackerConfig()
    s = settings or cfg.refit
    T = int(getattr(detections, "n_frames", None) or len(detections))
    n_first = T if not s.span else min(int(s.span), T)

    def tracker(c, p_):
        extra = {} if associator is None else {"associator": associator()}
        return Tracker(module, cams, fps, c, p=p_, **extra)

    t0 = time.perf_counter()
    tr = tracker(cfg, p)
    first = last = tr.run(detections, n_frames=n_first, init_state=init_state,
                          progress=progress)
    sec = {"first_pass": time.perf_counter() - t0, "refit": 0.0, "second_pass": 0.0}
    p_cur, history, info = np.asarray(first.p, float), [], {}
    rounds = max(1, int(s.rounds))
    for k in range(rounds):
        t1 = time.perf_counter()
        try:
            p_new, info = refit_params(module, cams, detections, last, s, p_prior=p)
        except RefitSkipped as err:
            info, p_new = {"refit": "skipped", "reason": str(err)}, p_cur
        sec["refit"] += time.perf_counter() - t1
        history.append({key: v for key, v in info.items() if key != "frames"})
        skipped = info["refit"] == "skipped"
        if skipped and k:  # a later round: keep the previous refit
            info = {**history[-2], "note": f"round {k + 1} skipped: {info['reason']}"}
        if skipped and len(last.x) == T:  # nothing new to track: the last pass covers the take
            break
        p_cur = np.asarray(p_new, float)
        final = skipped or k == rounds - 1
        t2 = time.perf_counter()
        tr = tracker(cfg.replace("startup.fit_lengths", False), p_cur)
        last = tr.run(detections, n_frames=T if final else n_first, init_state=init_state,
                      progress=progress)
        sec["second_pass"] += time.perf_counter() - t2
        if final:
            break
    info.update(first=first, tracker=tr, p_first=np.asarray(first.p, float), history=history,
                seconds=sec)
    return last, p_cur, info


__all__ = ["RefitSettings", "RefitSkipped", "observations", "refit_params", "select_frames",
           "track_two_pass"]
