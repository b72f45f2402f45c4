"""Shared look of every figure: marker colours, sizes, saving (atomic PNG, Agg backend)."""

from __future__ import annotations

import colorsys
import functools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gamodel.errors import InputError  # noqa: E402

DPI = 110
TRUTH_COLOUR = "#d95f02"
FALSE_ALARM_COLOUR = "#e41a1c"
REINIT_COLOUR = "#7b3294"
GAP_COLOUR = "#bbbbbb"

plt.rcParams.update({"font.size": 9, "axes.titlesize": 10, "figure.titlesize": 12,
                     "legend.fontsize": 8, "axes.grid": True, "grid.alpha": 0.3,
                     "svg.hashsalt": "gamodel"})


def marker_colours(n: int) -> list:
    """One RGB colour per marker, the same in every figure: tab10's for the first 10, then
    colours picked one by one as far (CIELAB distance) from every one before as a grid of hues,
    lightnesses and saturations allows. Any two of 40 differ by a CIELAB distance > 24 (tab20's
    closest pair: 17, its light and dark shades side by side)."""
    return [tuple(c) for c in _palette(max(int(n), 0)).tolist()]


@functools.lru_cache(maxsize=8)
def _palette(n: int) -> np.ndarray:
    base = np.array([plt.get_cmap("tab10")(i)[:3] for i in range(10)])
    if n <= 10:
        return base[:n]
    grid = np.array([colorsys.hls_to_rgb(h / 36, light, sat) for h in range(36)
                     for light in (0.3, 0.42, 0.55, 0.68) for sat in (0.55, 0.95)])
    lab = cielab(grid)
    far = np.min(np.linalg.norm(lab[:, None] - cielab(base)[None], axis=2), axis=1)
    chosen = list(base)
    while len(chosen) < n:
        i = int(np.argmax(far))
        chosen.append(grid[i])
        far = np.minimum(far, np.linalg.norm(lab - lab[i], axis=1))
    return np.array(chosen)


def cielab(rgb) -> np.ndarray:
    """sRGB (..., 3) in [0, 1] -> CIELAB (D65), where distances follow perceived differences."""
    rgb = np.asarray(rgb, dtype=float)
    lin = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    M = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
    xyz = lin @ M.T / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > 0.008856, np.cbrt(xyz), 7.787 * xyz + 16 / 116)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]),
                     200 * (f[..., 1] - f[..., 2])], axis=-1)


def save(fig, path) -> Path:
    """Write ``fig`` as PNG to ``path`` atomically and close it; returns the path."""
    from gamodel import io
    path = Path(path)
    if path.parent and not path.parent.is_dir():
        plt.close(fig)
        raise InputError("output folder does not exist", file=str(path.parent))
    try:
        with io.atomic_write(path, "wb") as fh:
            fig.savefig(fh, format="png", dpi=DPI, metadata={"Software": None})
    finally:
        plt.close(fig)
    return path


def need(value, what: str, hint: str = "") -> None:
    """InputError when a figure's input ``what`` is missing."""
    if value is None:
        raise InputError(f"this figure needs {what}{' (' + hint + ')' if hint else ''}")


def pick_frame(data, frame, name: str = "--frame") -> int:
    """Validate a requested frame (None = a sensible default chosen by the caller)."""
    if not 0 <= int(frame) < data.T:
        raise InputError(f"must be a frame in 0..{data.T - 1} (got {frame})", key=name)
    return int(frame)


def pick_camera(data, camera) -> int:
    """Camera index from an index or a name."""
    need(data.cams, "the calibration", "calib.toml in the run or --truth folder")
    names = [c.name for c in data.cams]
    if isinstance(camera, str) and camera in names:
        return names.index(camera)
    if isinstance(camera, (int, np.integer)) and 0 <= camera < len(names):
        return int(camera)
    raise InputError(f"must be a camera index 0..{len(names) - 1} or one of {', '.join(names)} "
                     f"(got {camera!r})", key="--camera")


def reinit_lines(ax, data, label: bool = True) -> None:
    """Vertical lines at re-initialisations (seconds)."""
    for i, f in enumerate(data.reinit):
        ax.axvline(f / data.fps, color=REINIT_COLOUR, lw=1.0, ls="--",
                   label="(re-)initialised" if label and i == 0 else None)


def gap_spans(mask: np.ndarray):
    """Runs of True in ``mask`` (T,) as (start, stop) index pairs (stop exclusive)."""
    m = np.concatenate([[False], np.asarray(mask, bool), [False]])
    d = np.diff(m.astype(np.int8))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))
