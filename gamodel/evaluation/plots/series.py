"""Figures over time: each marker's x, y, z (tracked vs truth), the error, and per-marker
coverage (frames estimated, cameras used), with gaps and re-initialisations marked."""

from __future__ import annotations

import numpy as np

from gamodel.errors import InputError
from gamodel.evaluation.plots.style import (GAP_COLOUR, gap_spans, marker_colours, need, plt,
                                 reinit_lines, save)


def _gaps(ax, data, t, mask, label: bool) -> None:
    dt = 1.0 / data.fps
    for i, (a, b) in enumerate(gap_spans(mask)):
        ax.axvspan(t[a] - dt / 2, t[b - 1] + dt / 2, color=GAP_COLOUR, alpha=0.5, lw=0,
                   label="not estimated" if label and i == 0 else None)


def _need_est(data) -> None:
    need(data.est, "tracked markers", "markers.csv")
    if not np.isfinite(data.est).any():
        raise InputError("the run has no tracked frame to draw")


def marker_trajectories(data, path):
    """One row per marker, columns x, y, z (m) over time: tracked (marker colour) vs truth."""
    _need_est(data)
    N, t = data.module.N_MARKER, data.times
    colours = marker_colours(N)
    fig, axes = plt.subplots(N, 3, figsize=(12, 1.25 * N + 1.2), sharex=True, squeeze=False)
    for n, name in enumerate(data.marker_names):
        gap = ~np.isfinite(data.est[:, n]).all(axis=1)
        for c, ax in enumerate(axes[n]):
            if data.truth is not None:
                ax.plot(t, data.truth[:, n, c], color="0.2", lw=2.6, alpha=0.35,
                        label="truth" if n == 0 and c == 0 else None)
            ax.plot(t, data.est[:, n, c], color=colours[n], lw=1.1, label="tracked" if n == 0 and c == 0 else None)
            _gaps(ax, data, t, gap, n == 0 and c == 0)
            reinit_lines(ax, data, n == 0 and c == 0)
            ax.tick_params(labelsize=7)
        axes[n, 0].set_ylabel(f"{name}\n(m)", color=colours[n], fontsize=8)
    for c, axis in enumerate("xyz"):
        axes[0, c].set_title(f"{axis} (m)")
        axes[-1, c].set_xlabel("time (s)")
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="upper right", ncol=4, frameon=False)
    fig.suptitle(f"{data.module.MODEL_NAME}: marker positions over time", x=0.02, ha="left")
    top = 1.0 - 0.75 / fig.get_figheight()
    fig.subplots_adjust(left=0.08, right=0.99, top=top, bottom=0.45 / fig.get_figheight(),
                        hspace=0.3, wspace=0.2)
    return save(fig, path)


def marker_errors_mm(data) -> np.ndarray:
    """(T, N) tracked-vs-truth distance in mm (NaN where either is missing)."""
    _need_est(data)
    need(data.truth, "the truth", "pass --truth with truth.csv")
    return 1000.0 * np.linalg.norm(data.est - data.truth, axis=-1)


def error_bands(err: np.ndarray) -> dict:
    """Per frame over the markers of err (T, N) mm: ``median``, ``q25`` / ``q75`` and ``q05`` /
    ``q95`` (NaN in frames with no error known)."""
    ok = np.isfinite(err).any(axis=1)
    out = {k: np.full(len(err), np.nan) for k in ("median", "q25", "q75", "q05", "q95")}
    for key, q in (("median", 50), ("q25", 25), ("q75", 75), ("q05", 5), ("q95", 95)):
        out[key][ok] = np.nanpercentile(err[ok], q, axis=1)
    return out


def error_over_time(data, path):
    """The 3D marker error (mm) over time as the median over the markers with the bands their
    middle half and 90 % span (one line and two bands, however many markers), the worst marker
    named; lost frames and re-initialisations marked."""
    err = marker_errors_mm(data)
    t, b = data.times, error_bands(err)
    fig, ax = plt.subplots(figsize=(11, 4.2))
    ax.fill_between(t, b["q05"], b["q95"], color="#9ecae1", alpha=0.5, lw=0,
                    label="5-95 % of the markers")
    ax.fill_between(t, b["q25"], b["q75"], color="#3182bd", alpha=0.45, lw=0,
                    label="25-75 % of the markers")
    ax.plot(t, b["median"], color="k", lw=1.4, label="median over the markers")
    _gaps(ax, data, t, ~np.isfinite(err).any(axis=1), True)
    reinit_lines(ax, data)
    finite = err[np.isfinite(err)]
    rmse = float(np.sqrt(np.mean(finite**2))) if finite.size else float("nan")
    top = np.percentile(finite, 99.5) * 1.3 if finite.size else 1.0
    ax.set_ylim(0, max(top, 1.0))
    ax.set_xlim(t[0], t[-1] if len(t) > 1 else t[0] + 1)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("3D marker error (mm)")
    ax.set_title(f"tracking error: RMSE {rmse:.2f} mm, median {np.median(finite) if finite.size else float('nan'):.2f} mm, "
                 f"max {finite.max() if finite.size else float('nan'):.1f} mm{_worst(data, err)}\n"
                 "(axis clipped at the 99.5th percentile x 1.3)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False)
    fig.tight_layout()
    return save(fig, path)


def _worst(data, err: np.ndarray) -> str:
    """', worst marker NAME (RMSE x mm)' or ''."""
    seen = np.isfinite(err)
    if not seen.any():
        return ""
    rms = np.sqrt((np.where(seen, err, 0.0) ** 2).sum(axis=0) / np.maximum(seen.sum(axis=0), 1))
    n = int(np.argmax(rms))
    return f", worst marker {data.marker_names[n]} (RMSE {rms[n]:.1f} mm)"


def _cameras_used(data) -> np.ndarray:
    """(T, N) number of cameras whose detection the chosen hypothesis gave each marker."""
    if data.assign is None:
        return np.where(np.isfinite(data.est).all(axis=2), 1.0, 0.0)
    return (np.asarray(data.assign) >= 0).sum(axis=1).astype(float)


def coverage_timeline(data, path):
    """Per marker and frame: not estimated (grey), else the number of cameras used (colour)."""
    _need_est(data)
    used = _cameras_used(data)
    est = np.isfinite(data.est).all(axis=2)
    M = len(data.cams) if data.cams is not None else int(max(used.max(), 1))
    img = np.ma.masked_where(~est.T, used.T)
    cmap = plt.get_cmap("viridis", M + 1).with_extremes(bad=GAP_COLOUR)
    N, t = data.module.N_MARKER, data.times
    fig, ax = plt.subplots(figsize=(11, 0.35 * N + 1.8))
    dt = 1.0 / data.fps
    im = ax.imshow(img, aspect="auto", cmap=cmap, vmin=-0.5, vmax=M + 0.5, interpolation="nearest",
                   extent=(t[0] - dt / 2, t[-1] + dt / 2, N - 0.5, -0.5))
    ax.set_yticks(range(N), [f"{n}  {100 * est[:, i].mean():.0f} %" for i, n in enumerate(data.marker_names)])
    for tick, c in zip(ax.get_yticklabels(), marker_colours(N)):
        tick.set_color(c)
    for f in data.reinit:
        ax.axvline(f / data.fps, color="r", lw=2.0, ls="--")
    ax.grid(False)
    bar = fig.colorbar(im, ax=ax, ticks=range(M + 1), pad=0.01)
    bar.set_label("cameras used by the association" if data.assign is not None else "estimated")
    ax.set_xlabel("time (s)")
    ax.set_title("coverage per marker (label: % of frames estimated; grey = not estimated)")
    if data.reinit:
        ax.set_title(ax.get_title() + "; red dashed = (re-)initialised")
    fig.tight_layout()
    return save(fig, path)


def health_timeline(data, path):
    """Per frame: the markers with a detection assigned in some camera (of all the model's)
    and, for a run in memory, the normalised innovation against the poor-fit threshold
    (gamodel.track.post.health); lost frames shaded, re-initialisations marked."""
    from gamodel.track.post.health import MAX_NIS
    need(data.assign, "the associations", "associations.csv and detections.csv")
    t, lost = data.times, ~np.isfinite(data.est).all(axis=2).any(axis=1)
    seen = (np.asarray(data.assign) >= 0).any(axis=1).sum(axis=1).astype(float)
    seen[lost] = np.nan
    rows = 2 if data.nis is not None else 1
    fig, axes = plt.subplots(rows, 1, figsize=(11, 2.4 * rows + 0.6), sharex=True, squeeze=False)
    ax = axes[0, 0]
    ax.plot(t, seen, color="#3182bd", lw=1.2, label="markers with a detection")
    ax.set_ylim(0, data.module.N_MARKER + 0.5)
    ax.set_ylabel(f"markers (of {data.module.N_MARKER})")
    if data.nis is not None:
        axes[1, 0].plot(t, data.nis, color="k", lw=0.9, label="normalised innovation")
        axes[1, 0].axhline(MAX_NIS, color="#e6550d", ls=":", label="poor fit above (median)")
        axes[1, 0].set_yscale("log")
        axes[1, 0].set_ylabel("NIS per detection")
    for a in axes[:, 0]:
        _gaps(a, data, t, lost, a is ax)
        reinit_lines(a, data, a is ax)
        a.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("per-frame health: does the model explain the detections?")
    fig.tight_layout()
    return save(fig, path)
