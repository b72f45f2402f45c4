"""The progress bars of ``gamodel track`` (gamodel.io.progress): the automatic start-up until
the first frame is tracked, each pass over the frames with its rate and ETA, and the refit of
the subject between the first pass and the final one."""

from __future__ import annotations

from gamodel.io import progress


class TrackProgress:
    """``progress(k, T)`` for gamodel.commands.track.track_take over a take of ``n_frames``;
    ``start_up``: the first pass starts automatically (no --init-state), which takes a while
    before its first frame; ``two_pass``: a refit follows the first pass (--refit-span). Call
    :meth:`close` at the end (also on an error)."""

    def __init__(self, n_frames: int, start_up: bool, two_pass: bool):
        self.n_frames, self.two_pass, self.step = n_frames, two_pass, None
        if start_up:
            self.step = progress.Step("start-up: initialising on the first frames")
        self.bar = progress.FrameBar(self._desc, on_pass_end=self._pass_end)

    def __call__(self, k: int, T: int) -> None:
        self._end_step()  # the first frame of a pass: its start-up (or the refit) is over
        self.bar(k, T)

    def _desc(self, i: int, T: int) -> str:
        if not self.two_pass:
            return "tracking"
        span = "" if T == self.n_frames else f" (frames 0-{T - 1})"
        return ("first pass" if i == 0 else "final pass" if not span else f"pass {i + 1}") + span

    def _pass_end(self, i: int, T: int) -> None:
        if self.two_pass and (i == 0 or T < self.n_frames):  # a refit, the next start-up
            self.step = progress.Step("refitting the subject on the first pass's detections")

    def _end_step(self) -> None:
        if self.step is not None:
            self.step.close()
            self.step = None

    def close(self) -> None:
        """End whatever bar is still open (an interrupted run, a take that ended lost)."""
        self._end_step()
        self.bar.close()
