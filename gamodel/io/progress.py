"""Progress on stderr for every step that takes more than a second (tqdm): frames with their
rate and ETA, and timed steps (a code generation, a fit) with their elapsed time and, where
an estimate is known, the time left.

Shown when stderr is a terminal or in a Jupyter / IPython kernel (there tqdm.auto's notebook
widget when ipywidgets is installed, else tqdm's text bar, which the notebook shows), or with
``GAMODEL_PROGRESS=1`` (e.g. in a log or a test); never
after :func:`set_quiet` (the commands' ``--quiet``) or with ``GAMODEL_PROGRESS=0``. tqdm is
imported only when a bar is shown, so ``gamodel --help`` does not pay for it.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from contextlib import contextmanager

_QUIET = False


def set_quiet(quiet: bool = True) -> None:
    """Silence (or allow again) every bar of this process."""
    global _QUIET
    _QUIET = bool(quiet)


@contextmanager
def quieted(quiet: bool = True):
    """Silence the bars inside the block when ``quiet`` (the API's ``quiet=True``)."""
    before = _QUIET
    set_quiet(before or quiet)
    try:
        yield
    finally:
        set_quiet(before)


def enabled() -> bool:
    """Whether bars are shown: not quiet, and stderr a terminal unless GAMODEL_PROGRESS says."""
    forced = os.environ.get("GAMODEL_PROGRESS", "").strip()
    if _QUIET or forced == "0":
        return False
    return forced == "1" or sys.stderr.isatty() or in_notebook()


def in_notebook() -> bool:
    """Whether this process is a Jupyter / IPython kernel (its stderr is no terminal, yet its
    cells show what is written there)."""
    return "ipykernel" in sys.modules


def _tqdm(**kwargs):
    if in_notebook():
        from tqdm.auto import tqdm  # a widget where ipywidgets is installed, else text
        return tqdm(leave=True, **kwargs)
    from tqdm import tqdm
    return tqdm(file=sys.stderr, dynamic_ncols=True, leave=True, **kwargs)


class FrameBar:
    """``progress(k, T)`` callable for Tracker.run: one bar per pass over T frames, named
    ``desc`` or ``desc(i, T)`` for the i-th pass, updated every few frames; a pass is over at
    frame T - 1, and ``on_pass_end(i, T)`` then runs (e.g. to time what follows it)."""

    def __init__(self, desc, on_pass_end=None):
        self.desc, self.on_pass_end = desc, on_pass_end
        self.bar, self.passes, self.done, self.T = None, 0, 0, 0

    def __call__(self, k: int, T: int) -> None:
        if self.bar is not None and (T != self.T or k + 1 < self.done):
            self.close()  # a new pass although the last did not reach its end (it ended lost)
        if self.bar is None:
            self._open(T)
        if k + 1 - self.done >= max(1, T // 200) or k == T - 1:
            self.bar.update(k + 1 - self.done)
            self.done = k + 1
        if k == T - 1:
            self.close()

    def _open(self, T: int) -> None:
        desc = self.desc(self.passes, T) if callable(self.desc) else self.desc
        self.bar, self.done, self.T = _tqdm(total=T, desc=desc, unit="frame",
                                            disable=not enabled()), 0, T

    def close(self) -> None:
        """End the current pass's bar (if one is open)."""
        if self.bar is None:
            return
        self.bar.close()
        self.bar, self.passes = None, self.passes + 1
        if self.on_pass_end is not None:
            self.on_pass_end(self.passes - 1, self.T)


class Step:
    """A step without a count (a code generation, a least-squares fit): a bar of its elapsed
    time against ``seconds`` (an estimate: the bar shows the time left) or, without one, the
    elapsed time alone; refreshed by a background thread until :meth:`close`."""

    def __init__(self, desc: str, seconds: float | None = None):
        self.t0, self.seconds, self.stop = time.perf_counter(), seconds, threading.Event()
        self.bar, self.thread = None, None
        if enabled():
            self.bar = _tqdm(total=round(seconds, 1) if seconds else None, desc=desc,
                             bar_format=_step_format(seconds))
            self.thread = threading.Thread(target=self._tick, daemon=True)
            self.thread.start()

    def _tick(self) -> None:
        while not self.stop.wait(0.25):
            self._show()

    def _show(self) -> None:
        elapsed = time.perf_counter() - self.t0
        if self.seconds and elapsed > 0.95 * self.seconds:  # the estimate was short: no ETA
            self.bar.bar_format = "{desc}: {elapsed} elapsed"
        self.bar.n = round(min(elapsed, 0.95 * (self.seconds or elapsed)), 1)
        self.bar.refresh()

    def close(self) -> None:
        """Stop the clock and end the bar (full, when it had an estimate)."""
        if self.bar is None or self.stop.is_set():
            return
        self.stop.set()
        self.thread.join()
        if self.seconds:
            self.bar.n = self.bar.total
        self.bar.close()


def _step_format(seconds: float | None) -> str:
    if seconds:
        return "{desc}: {percentage:3.0f}%|{bar}| {elapsed} elapsed, about {remaining} left"
    return "{desc}: {elapsed} elapsed"


@contextmanager
def step(desc: str, seconds: float | None = None):
    """``with step("refitting the subject"):`` a :class:`Step` around the body."""
    s = Step(desc, seconds)
    try:
        yield s
    finally:
        s.close()


def frames(items, desc: str, unit: str = "frame"):
    """Iterate ``items`` (a sized iterable) with a bar of its count, rate and ETA."""
    if not enabled():
        return items
    return _tqdm(iterable=items, desc=desc, unit=unit)
