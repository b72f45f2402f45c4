"""Figures in one camera's image: a chosen frame (detections, predicted markers with their
gates, the chosen association, false alarms, occluded markers) and the paper's Fig. 2 (the
predicted detection probability P_D of every marker, lowered behind the body's own rods)."""

from __future__ import annotations

import numpy as np

from gamodel.errors import InputError
from gamodel.evaluation.plots.style import (FALSE_ALARM_COLOUR, TRUTH_COLOUR, marker_colours, need,
                                 pick_camera, pick_frame, plt, save)

GATE_PROB = 0.9999  # the Associator's default chi-square gate


def _tracked(data, k: int) -> bool:
    return data.q is not None and np.isfinite(data.q[k]).all()


def predicted_state(data, k: int):
    """(q, P, kind) for frame k. kind "ekf": the EKF's own prediction and covariance (S, S)
    (a run that kept them); otherwise frame k - 1 moved on by its rates (state.csv's ``_dot``
    columns) with P the weighted covariance of its particles (kind "particles", a particle
    filter run that kept its samples) or diagonal from its std (kind "diagonal"); the estimate
    of frame k itself when frame k - 1 was not tracked."""
    if data.P_pred is not None and np.isfinite(data.P_pred[k]).all():
        return data.q_pred[k], data.P_pred[k], "ekf"
    j = k - 1 if k > 0 and _tracked(data, k - 1) else k
    rate = data.qdot[j] if data.qdot is not None and j < k else np.zeros(data.module.N_STATE)
    q = data.q[j] + np.nan_to_num(rate) / data.fps
    if data.samples and j < len(data.samples):
        X, w = (np.asarray(a, float) for a in data.samples[j])
        return q, np.cov(X[:, :data.module.N_STATE], rowvar=False, aweights=w / w.sum()), "particles"
    std = data.q_std[j] if data.q_std is not None else np.zeros(data.module.N_STATE)
    return q, np.diag(np.nan_to_num(std) ** 2), "diagonal"


GATE_NOTE = {"ekf": "", "particles": " (from the particles' covariance)",
             "diagonal": " (approx.: diagonal state covariance)"}


def gate_ellipses(module, cam, q, P, p, gate_prob: float = GATE_PROB):
    """Predicted pixels uv (N, 2) and gate ellipses (width, height, angle deg) (N, 3) from the
    innovation covariance S = H P H^T + R, P (S, S) the predicted state covariance."""
    from gamodel.track.association.gating import gate_threshold
    y, H = module.measure(np.asarray(q, float), [cam], None, p)
    uv, H = y.reshape(-1, 2), H.reshape(-1, 2, module.N_STATE)
    S = H @ np.asarray(P, float) @ H.transpose(0, 2, 1) + np.eye(2) * float(module.MEASUREMENT_NOISE_PX) ** 2
    w, V = np.linalg.eigh(S)
    gamma = gate_threshold(gate_prob)
    angle = np.degrees(np.arctan2(V[:, 1, 1], V[:, 0, 1]))
    return uv, np.c_[2 * np.sqrt(gamma * w[:, 1]), 2 * np.sqrt(gamma * w[:, 0]), angle]


def _image_axes(ax, cam, pts) -> None:
    pts = pts[np.isfinite(pts).all(axis=1)]
    w, h = cam.size
    lo, hi = (pts.min(axis=0), pts.max(axis=0)) if len(pts) else (np.zeros(2), np.array([w, h]))
    pad = max(40.0, 0.15 * float((hi - lo).max()))
    grow = np.maximum(0.7 * float((hi - lo).max()) - (hi - lo), 0.0) / 2
    lo, hi = lo - grow, hi + grow
    ax.set_xlim(max(lo[0] - pad, -0.5), min(hi[0] + pad, w - 0.5))
    ax.set_ylim(min(hi[1] + pad, h - 0.5), max(lo[1] - pad, -0.5))  # v down
    ax.set_aspect("equal")
    ax.set_xlabel("u (px)")
    ax.set_ylabel("v (px)")


def _project_rods(module, cam, q, p) -> np.ndarray:
    J = np.asarray(module.joints(np.asarray(q, float), p))
    return cam.project(J)[np.asarray(module.SEGMENT_ENDS)]


def _hidden(data, m: int, k: int) -> np.ndarray:
    """(N,) markers hidden by the body at the true pose of frame k in camera m."""
    if data.truth_q is None or not np.isfinite(data.truth_q[k]).all():
        return np.zeros(data.module.N_MARKER, bool)
    from gamodel.data.sim.detections import hidden_by_body
    return hidden_by_body(data.module, [data.cams[m]], data.truth_q[k:k + 1], data.truth[k:k + 1])[0, 0]


def interesting_frame(data, m: int) -> int:
    """A tracked frame with many missed markers and false alarms in camera m (truth known),
    else the middle tracked frame."""
    ok = np.array([_tracked(data, k) for k in range(data.T)])
    ok[0] = ok[0] and data.T == 1
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        raise InputError("the run has no tracked frame to draw")
    if data.truth_label is None:
        return int(idx[len(idx) // 2])
    N = data.module.N_MARKER
    score = [N - len(set(data.truth_label[k][m][data.truth_label[k][m] >= 0].tolist()))
             + 2 * int((data.truth_label[k][m] < 0).sum()) for k in idx]
    return int(idx[int(np.argmax(score))])


def _frame_inputs(data, camera, frame):
    need(data.detections, "the detections", "detections.csv in the run or --truth folder")
    need(data.q, "the tracked state", "state.csv")
    m = pick_camera(data, camera)
    k = interesting_frame(data, m) if frame is None else pick_frame(data, frame)
    if not _tracked(data, k):
        raise InputError(f"frame {k} was not tracked; choose another", key="--frame")
    return m, k


def _draw_frame(ax, data, m, k, q, P, kind) -> None:
    from matplotlib.patches import Ellipse
    mod, cam, colours = data.module, data.cams[m], marker_colours(data.module.N_MARKER)
    uv, ell = gate_ellipses(mod, cam, q, P, data.params)
    dets = np.asarray(data.detections.get(k, m))
    for a, b in _project_rods(mod, cam, q, data.params):
        ax.plot(*np.c_[a, b], color="0.8", lw=3, zorder=1)
    assign = data.assign[k, m] if data.assign is not None else np.full(mod.N_MARKER, -1)
    for n, name in enumerate(mod.MARKER_NAMES):
        ax.add_patch(Ellipse(uv[n], ell[n, 0], ell[n, 1], angle=ell[n, 2], facecolor="none",
                             edgecolor=colours[n], lw=1.0, ls="--" if kind == "diagonal" else "-", zorder=3))
        ax.plot(*uv[n], "+", color=colours[n], ms=9, mew=1.5, zorder=4, label=name)
        if 0 <= assign[n] < len(dets):
            ax.plot(*np.c_[uv[n], dets[assign[n]]], color=colours[n], lw=1.6, zorder=4)
    if len(dets):
        ax.scatter(*dets.T, s=16, color="k", zorder=5, label="detection")
    _mark_truth(ax, data, m, k, dets, assign, colours)
    return uv, ell


def camera_frame(data, path, camera=0, frame=None):
    """One camera and frame: the whole image (left) and the body zoomed (right) with the
    detections, predicted markers with their gates, association lines, false alarms and (when
    the truth is known) occluded and missed markers."""
    from matplotlib.patches import Rectangle
    m, k = _frame_inputs(data, camera, frame)
    cam = data.cams[m]
    q, P, kind = predicted_state(data, k)
    fig, (full, ax) = plt.subplots(1, 2, figsize=(13, 6.2), gridspec_kw={"width_ratios": [1, 1.15]})
    uv, ell = _draw_frame(ax, data, m, k, q, P, kind)
    _draw_frame(full, data, m, k, q, P, kind)
    reach = np.abs(ell[:, :2]).max(axis=1, keepdims=True) / 2
    _image_axes(ax, cam, np.concatenate([uv - reach, uv + reach]))
    w, h = cam.size
    full.set_xlim(-0.5, w - 0.5)
    full.set_ylim(h - 0.5, -0.5)
    full.set_aspect("equal")
    (x0, x1), (y1, y0) = ax.get_xlim(), ax.get_ylim()
    full.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, color="0.3", lw=1, ls=":"))
    full.set_title(f"whole image {w} x {h} px (dotted: zoomed area)")
    full.set_xlabel("u (px)")
    full.set_ylabel("v (px)")
    gate = f"{100 * GATE_PROB:.2f} % gate" + GATE_NOTE[kind]
    ax.set_title(f"zoom: + predicted marker, ellipse = {gate},\nline = chosen association", fontsize=9)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    fig.suptitle(f"{cam.name}, frame {k} (t = {k / data.fps:.2f} s): "
                 f"{len(data.detections.get(k, m))} detections")
    fig.tight_layout()
    return save(fig, path)


def _mark_truth(ax, data, m, k, dets, assign, colours) -> None:
    """False alarms (truth, else unassigned detections) and markers occluded or missed."""
    used = set(int(a) for a in assign if a >= 0)
    if data.truth_label is not None:
        labels = np.asarray(data.truth_label[k][m])
        fa = np.flatnonzero(labels < 0)
        fa_label = "false alarm / clutter (truth)"
    else:
        labels, fa = None, np.array([i for i in range(len(dets)) if i not in used], dtype=int)
        fa_label = "not associated (false alarm)"
    if fa.size:
        ax.scatter(*dets[fa].T, s=90, marker="x", color=FALSE_ALARM_COLOUR, lw=1.8, zorder=6, label=fa_label)
    if labels is None or data.truth is None:
        return
    hidden, seen = _hidden(data, m, k), set(labels[labels >= 0].tolist())
    true_uv = data.cams[m].project(data.truth[k])
    for kind, sel, mk in (("occluded by the body (truth)", hidden, "s"),
                          ("missed, not occluded (truth)", ~hidden, "D")):
        idx = [n for n in np.flatnonzero(sel) if n not in seen and data.cams[m].visible(data.truth[k][n:n + 1])[0]]
        if idx:
            ax.scatter(*true_uv[idx].T, s=110, marker=mk, facecolor="none", lw=1.8,
                       edgecolor=[colours[n] for n in idx], zorder=6, label=kind)


# ----------------------------------------------------------------------------- Fig. 2

def predicted_pd(data, m: int, k: int, pd0: float = 0.95) -> np.ndarray:
    """(N,) predicted P_D of every marker in camera m at frame k (gamodel.track.occlusion)."""
    from gamodel.vision.geometry import own_rods
    from gamodel.track.occlusion import detection_probability
    mod = data.module
    q = predicted_state(data, k)[0]
    X, J = np.asarray(mod.markers(q, data.params)), np.asarray(mod.joints(q, data.params))
    ends = np.asarray(mod.SEGMENT_ENDS)
    exclude = own_rods(X, J, ends, mod.MARKER_SEGMENT)
    centre = data.cams[m].centre[None]
    return detection_probability(centre, X, J[ends[:, 0]], J[ends[:, 1]], mod.SEGMENT_RADII,
                                 exclude, pd0)[0]


def _occluded_frame(data, cams, pd0: float) -> tuple[int, int]:
    """(camera, frame) among ``cams`` with the lowest predicted P_D of any marker."""
    idx = [k for k in range(data.T) if _tracked(data, k)]
    if not idx:
        raise InputError("the run has no tracked frame to draw")
    cand = idx[::max(1, len(idx) // 200)]
    best = min((predicted_pd(data, m, k, pd0).min(), m, k) for m in cams for k in cand)
    return int(best[1]), int(best[2])


def detection_probability_figure(data, path, camera=None, frame=None, pd0: float | None = None):
    """The paper's Fig. 2: predicted P_D per marker for one camera and frame (default: the
    camera and frame with the most occluded marker), beside that camera's view of the pose."""
    need(data.q, "the tracked state", "state.csv")
    pd0 = float(pd0 if pd0 is not None else (data.report.get("settings") or {}).get("pd0", 0.95))
    cams = range(len(data.cams or [])) if camera is None else [pick_camera(data, camera)]
    need(data.cams, "the calibration", "calib.toml in the run or --truth folder")
    if frame is None:
        m, k = _occluded_frame(data, cams, pd0)
    else:
        m, k = cams[0] if camera is not None else 0, pick_frame(data, frame)
    if not _tracked(data, k):
        raise InputError(f"frame {k} was not tracked; choose another", key="--frame")
    pd = predicted_pd(data, m, k, pd0)
    mod, cam, colours = data.module, data.cams[m], marker_colours(data.module.N_MARKER)
    q = predicted_state(data, k)[0]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5.2), gridspec_kw={"width_ratios": [1, 1.25]})
    _pd_view(ax, mod, cam, q, data.params, pd)
    _pd_bars(bx, data, m, k, pd, pd0, colours)
    fig.suptitle(f"predicted probability of detection P_D, {cam.name}, frame {k} (t = {k / data.fps:.2f} s)")
    fig.tight_layout()
    return save(fig, path)


def _rod_outline(a, b, half: float) -> np.ndarray:
    """(4, 2) corners of a band of half-width ``half`` px around the image segment a -> b."""
    d = b - a
    n = np.array([-d[1], d[0]]) / max(float(np.hypot(*d)), 1e-9) * half
    return np.array([a + n, b + n, b - n, a - n])


def _pd_view(ax, mod, cam, q, p, pd) -> None:
    from matplotlib.patches import Polygon
    depth = cam.to_camera(np.asarray(mod.joints(q, p)))[:, 2]
    f = float(cam.K[0, 0])
    for (a, b), r, s in zip(_project_rods(mod, cam, q, p), mod.SEGMENT_RADII, mod.SEGMENT_ENDS):
        half = r * f / max(float(depth[s].mean()), 1e-3)
        ax.add_patch(Polygon(_rod_outline(a, b, half), closed=True, color="0.55", alpha=0.3, lw=0))
        ax.plot(*np.c_[a, b], color="0.3", lw=0.8)
    uv = cam.project(np.asarray(mod.markers(q, p)))
    sc = ax.scatter(*uv.T, c=pd, cmap="RdYlGn", vmin=0, vmax=1, s=60, edgecolor="k", zorder=5)
    for (u, v), name in zip(uv, mod.MARKER_NAMES):
        ax.annotate(name, (u, v), xytext=(5, -5), textcoords="offset points", fontsize=7)
    ax.figure.colorbar(sc, ax=ax, label="P_D", fraction=0.05)
    _image_axes(ax, cam, uv)
    ax.set_title("camera view of the predicted pose (grey = rod width)")


def _pd_bars(bx, data, m, k, pd, pd0, colours) -> None:
    names = data.marker_names
    bx.bar(range(len(names)), pd, color=colours, edgecolor="k")
    bx.axhline(pd0, color="k", ls="--", lw=1, label=f"P_D0 = {pd0:.2f} (unoccluded)")
    if data.truth_label is not None:
        seen = set(np.asarray(data.truth_label[k][m])[np.asarray(data.truth_label[k][m]) >= 0].tolist())
        for n in range(len(names)):
            bx.text(n, min(pd[n], 1.0) + 0.02, "seen" if n in seen else "not seen", ha="center",
                    fontsize=7, color="k" if n in seen else TRUTH_COLOUR, rotation=90, va="bottom")
    bx.set_xticks(range(len(names)), names, rotation=45, ha="right")
    bx.set_ylim(0, 1.25)
    bx.set_ylabel("P_D")
    bx.set_title("per marker (label: truth detection in this frame)")
    bx.legend(loc="upper right", frameon=False)
