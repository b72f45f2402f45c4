"""Stick figures in 3D: the paper's Figs. 3-5a (tracked poses at regular times, darker for later
times, truth faint behind) and drawings of a model at rest (docs/models.md)."""

from __future__ import annotations

import numpy as np

from gamodel.errors import InputError
from gamodel.evaluation.plots.style import TRUTH_COLOUR, marker_colours, plt, save


def _rods(module, q: np.ndarray, p) -> np.ndarray:
    """(S, 2, 3) rod end points of pose q from the generated ``joints`` and SEGMENT_ENDS."""
    J = np.asarray(module.joints(np.asarray(q, float), p))
    return J[np.asarray(module.SEGMENT_ENDS)]


def _marker_rods(module, X: np.ndarray) -> np.ndarray:
    """Rods between markers when no state is known: each marker to its parent segment's marker."""
    seg = list(module.MARKER_SEGMENT)
    names = [s["name"] for s in module.SEGMENTS]
    pairs = []
    for n, s in enumerate(seg):
        parent = module.SEGMENTS[s]["parent"]
        if parent in names and names.index(parent) in seg:
            pairs.append((seg.index(names.index(parent)), n))
    return X[np.array(pairs, dtype=int).reshape(-1, 2)] if pairs else np.zeros((0, 2, 3))


def _draw_pose(ax, rods, X, colour, lw, alpha, colours=None, z=2):
    for a, b in rods:
        ax.plot(*np.c_[a, b], color=colour, lw=lw, alpha=alpha, zorder=z, solid_capstyle="round")
    if X is not None and colours is not None:
        ax.scatter(*X.T, c=colours, s=10, alpha=alpha, depthshade=False, zorder=z + 1)


def _equal_axes(ax, pts: np.ndarray, zoom: float = 1.05) -> None:
    pts = pts[np.isfinite(pts).all(axis=1)]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = np.maximum(hi - lo, max(0.2, 0.4 * float((hi - lo).max())))
    mid = (lo + hi) / 2
    for set_lim, c, s in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid, span):
        set_lim(c - s / 2 - 0.05, c + s / 2 + 0.05)
    ax.set_box_aspect(tuple(span + 0.1), zoom=zoom)
    from matplotlib.ticker import MaxNLocator
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(4))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")


def _pose_frames(data, n_poses: int, window=None) -> np.ndarray:
    ok = np.isfinite(data.est).all(axis=(1, 2)) if data.est is not None else np.zeros(data.T, bool)
    if window is not None:
        t0, t1 = window
        if not t0 < t1:
            raise InputError(f"must be (start, stop) seconds with start < stop (got {window})", key="window")
        ok &= (data.times >= t0) & (data.times <= t1)
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        raise InputError("the run has no tracked frame to draw" + (" in that window" if window else ""))
    return idx[np.unique(np.linspace(0, idx.size - 1, min(n_poses, idx.size)).round().astype(int))]


def _draw_truth(ax, data, k: int, shift) -> list:
    """Faint truth of frame k: rods from the true state, else the true markers as dots."""
    if data.truth is None or not np.isfinite(data.truth[k]).any():
        return []
    X = data.truth[k][np.isfinite(data.truth[k]).all(axis=1)] + shift
    if data.truth_q is not None and np.isfinite(data.truth_q[k]).all():
        rods = _rods(data.module, data.truth_q[k], None) + shift
        _draw_pose(ax, rods, None, TRUTH_COLOUR, 4.0, 0.25, z=1)
        return [rods.reshape(-1, 3), X]
    ax.scatter(*X.T, s=40, color=TRUTH_COLOUR, alpha=0.3, depthshade=False, zorder=1)
    return [X]


def _spread_step(data, frames) -> float:
    """Offset (m, along x) between successive poses of a subject that stays in place (its mean
    marker travels less than one pose's width), so the poses do not pile up; else 0."""
    X = data.est[frames]
    travel = np.ptp(np.nanmean(X, axis=1)[:, :2], axis=0).max()
    width = float(np.nanmax(np.ptp(X[:, :, :2], axis=1)))
    if len(frames) < 2 or travel > width:
        return 0.0
    return round(max(0.4, 1.1 * width), 1)


def _travel_azimuth(data, frames) -> float:
    """View azimuth (deg) that shows the main horizontal direction of travel left to right."""
    c = np.nanmean(data.est[frames], axis=1)[:, :2]
    c = c[np.isfinite(c).all(axis=1)] - np.nanmean(c, axis=0)
    if len(c) < 2 or not np.abs(c).max() > 1e-6:
        return -65.0
    d = np.linalg.svd(c, full_matrices=False)[2][0]
    theta = np.degrees(np.arctan2(d[1], d[0]))
    theta = theta - 180.0 if theta > 90.0 else theta + 180.0 if theta < -90.0 else theta
    return float(theta - 65.0)


def stick_figure(data, path, n_poses: int = 8, window=None, elev: float = 18.0, azim=None):
    """Tracked stick figure at ``n_poses`` regular times in ``window`` = (start, stop) s, grey to
    black; truth faint behind. Default window: the whole run, or for a subject that stays in
    place (golf, tap dance) its first 2 s, the poses set side by side along x (a film strip).
    ``azim`` (deg): view azimuth; default: the direction of travel runs left to right."""
    if n_poses < 1:
        raise InputError(f"must be >= 1 (got {n_poses})", key="n_poses")
    frames = _pose_frames(data, n_poses, window)
    step = _spread_step(data, frames)
    if step and window is None:  # in place: a film strip of the first 2 s
        first = data.times[frames[0]]
        frames = _pose_frames(data, n_poses, (first, first + 2.0))
        step = _spread_step(data, frames) or step
    mod, colours = data.module, marker_colours(data.module.N_MARKER)
    fig = plt.figure(figsize=(10, 6))
    ax = fig.add_axes((0.0, 0.04, 0.80, 0.88), projection="3d")
    shades = plt.get_cmap("Greys")(np.linspace(0.35, 1.0, len(frames)))
    pts = []
    for i, (shade, k) in enumerate(zip(shades, frames)):
        shift = np.array([i * step, 0.0, 0.0])
        pts += _draw_truth(ax, data, k, shift)
        rods = (_rods(mod, data.q[k], data.params) if data.q is not None and np.isfinite(data.q[k]).all()
                else _marker_rods(mod, data.est[k]))
        _draw_pose(ax, rods + shift, data.est[k] + shift, shade, 2.0, 1.0, colours)
        pts += [rods.reshape(-1, 3) + shift, data.est[k] + shift]
    _equal_axes(ax, np.concatenate(pts))
    if azim is None:
        azim = -65.0 if step else _travel_azimuth(data, frames)
    ax.view_init(elev=elev, azim=azim)
    _pose_legend(fig, data, frames, shades)
    every = (frames[1] - frames[0]) / data.fps if len(frames) > 1 else 0.0
    note = f"; poses set {step:g} m apart along x" if step else ""
    fig.suptitle(f"{mod.MODEL_NAME}: tracked pose every {every:.2f} s ({frames[0] / data.fps:.2f}-"
                 f"{frames[-1] / data.fps:.2f} s), darker = later{note}")
    return save(fig, path)


def _pose_legend(fig, data, frames, shades) -> None:
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=shades[0], lw=2, label=f"tracked, t = {frames[0] / data.fps:.2f} s"),
               Line2D([], [], color=shades[-1], lw=2, label=f"tracked, t = {frames[-1] / data.fps:.2f} s")]
    if data.truth is not None:
        handles.append(Line2D([], [], color=TRUTH_COLOUR, lw=4, alpha=0.3, label="truth"))
    colours = marker_colours(data.module.N_MARKER)
    handles += [Line2D([], [], ls="", marker="o", color=c, label=n)
                for c, n in zip(colours, data.marker_names)]
    fig.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.81, 0.92), frameon=False)


def model_figure(module, path, q=None, p=None, elev: float = 15.0, azim: float = -60.0):
    """A model at pose q (default: rest, origin at 0): rods with their radii, markers, names."""
    if q is None:
        q = np.zeros(module.N_STATE)
        q[2] = -min(np.asarray(module.joints(q, p))[:, 2].min(), np.asarray(module.markers(q, p))[:, 2].min())
    q = np.asarray(q, dtype=float)
    if q.shape != (module.N_STATE,):
        raise InputError(f"q must have {module.N_STATE} values (got {q.size})")
    rods = _rods(module, q, p)
    X = np.asarray(module.markers(q, p))
    colours = marker_colours(module.N_MARKER)
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    for (a, b), r in zip(rods, module.SEGMENT_RADII):
        ax.plot(*np.c_[a, b], color="0.55", lw=max(1.5, 120 * r), alpha=0.45, solid_capstyle="round")
        ax.plot(*np.c_[a, b], color="k", lw=1.2)
    for x, c, name in zip(X, colours, module.MARKER_NAMES):
        ax.scatter(*x, color=c, s=28, depthshade=False)
        ax.text(*(x + [0.0, 0.0, 0.03]), name, fontsize=7, color=c)
    ax.scatter(*rods[0, 0], marker="s", color="k", s=30)
    _equal_axes(ax, np.concatenate([rods.reshape(-1, 3), X]), zoom=0.9)
    ax.view_init(elev=elev, azim=azim)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.04, top=0.90)
    fig.suptitle(f"model {module.MODEL_NAME}: {module.N_SEGMENT} segments, {module.N_MARKER} markers, "
                 f"{module.N_STATE} states\nrest pose, lowest point at z = 0; square = origin, grey = rod radius",
                 fontsize=10)
    return save(fig, path)
