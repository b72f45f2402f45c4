"""Shared look of every figure: marker colours, sizes, saving (atomic PNG, Agg backend)."""

from __future__ import annotations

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
    """One colour per marker, the same in every figure (tab10, tab20 beyond 10 markers)."""
    cmap = plt.get_cmap("tab10" if n <= 10 else "tab20")
    return [cmap(i % cmap.N) for i in range(n)]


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
