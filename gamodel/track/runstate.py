"""The state of a tracking run: loss, probation and backfilling as one object (:class:`RunState`),
and the frame loop that drives a tracker through it (:class:`FrameLoop`).

The rules (docs/tracking.md, section 7):

* **loss**: a frame is bad when no detection was assigned, its median per-pair normalised
  innovation exceeds ``loss.nis``, or the health evidence of the frames since the start-up says
  lost (gamodel.track.post.flags.trailing_lost: most predicted-visible markers found no
  detection); ``loss.frames`` consecutive bad frames declare the track lost. The bad run is
  blanked (LOST) and the tracker tries to re-initialise from the next
  frame on, again every ``startup.retry_frames`` frames while that fails.
* **a body part lost** (gamodel.track.post.flags.trailing_part_lost: a limb's detections left
  over as consistent 3D points while the model's markers there find none, above the levels
  after the start-up): the start-up is tried on the next window while tracking goes on; on
  success the track restarts there, on failure the next try waits twice as long.
* **probation**: a start-up at frame s is on trial until its first good frame at least
  ``loss.frames - 1`` frames after s with the track not lost. A start lost while on trial is
  retracted: every frame since s is blanked, not only the bad run, because a start that never
  held was wrong from its first frame (a bad run just under the threshold can precede the one
  that declares the loss).
* **backfilling** (``startup.backfill``): the state of the forward filter at a start-up s is
  kept; at frame s + loss.frames - 1 (or the last frame) the start is checked: the track not
  lost and that frame good. Then the lost frames before s are tracked backwards from that state
  (gamodel.track.startup.backfill). A start that fails the check gives no backfill: its state at
  s is not trusted to reach further back.
"""

from __future__ import annotations

from gamodel.track.post.flags import trailing_lost, trailing_part_lost
from gamodel.track.post.outputs import LOST
from gamodel.track.startup import backfill


class LossCounter:
    """Consecutive bad frames of one filter pass; ``frames`` of them declare a loss."""

    def __init__(self, frames: int):
        self.frames, self.bad = int(frames), 0

    def count(self, bad: bool) -> bool:
        """Count one frame; True when the run of bad frames has reached a loss."""
        self.bad = self.bad + 1 if bad else 0
        return self.bad >= self.frames


class RunState:
    """Loss, probation and backfilling decisions of one run of T frames (module docstring).

    Attributes: ``counter`` (LossCounter of the forward filter), ``lost`` (no track: the loop
    re-initialises), ``next_try`` (first frame a (re-)initialisation may be tried at),
    ``first_start`` (the next start-up is the run's first: it may fit the subject's lengths),
    ``started`` (a start has happened: later ones are re-initialisations), ``on_trial`` (frame
    of the start-up on probation, or None), ``pending_fill`` ((s, reversed state at s) of the
    backward pass waiting for its check, or None).
    """

    def __init__(self, T: int, loss, startup, need_init: bool):
        """loss: LossConfig; startup: StartupConfig; need_init: no initial state was given."""
        self.T, self.loss_frames = int(T), int(loss.frames)
        self.retry_frames, self.backfill = int(startup.retry_frames), bool(startup.backfill)
        self.counter = LossCounter(loss.frames)
        self.lost, self.next_try = need_init, 0
        self.first_start, self.started = need_init, not need_init
        self.on_trial = None
        self.start = 0  # frame of the last start-up: the health evidence counts from there
        self.pending_fill = None
        self._fill_at = -1
        self.part_next, self.part_wait = 0, int(startup.retry_frames)

    def may_try(self, k: int) -> bool:
        """Whether a (re-)initialisation may be tried at frame k."""
        return k >= self.next_try

    def failed(self, k: int) -> None:
        """A (re-)initialisation tried at frame k failed: wait ``retry_frames``."""
        self.next_try = k + self.retry_frames

    def started_at(self, s: int) -> bool:
        """A start-up at frame s; returns whether it is a re-initialisation."""
        reinit = self.started
        self.lost, self.first_start, self.started = False, False, True
        self.counter.bad = 0
        self._fill_at = s if self.backfill else -1
        self.on_trial = self.start = s
        self.part_wait = self.retry_frames
        return reinit

    def part_retry_due(self, k: int) -> bool:
        """Whether frame k may try a re-initialisation for a body part lost (backing off after
        each failure: a start-up costs seconds)."""
        return k >= self.part_next

    def part_failed(self, k: int) -> None:
        """A body-part re-initialisation at frame k failed: the next waits twice as long."""
        self.part_wait = 2 * self.part_wait
        self.part_next = k + self.part_wait

    def keeps_state(self, k: int) -> bool:
        """Whether frame k's filtered state starts a backward pass (k is a start-up frame)."""
        return k == self._fill_at

    def keep_state(self, k: int, start) -> None:
        """Hold the backward pass's start ``start`` (reversed state at frame k) for its check."""
        self.pending_fill = (k, start)

    def count(self, k: int, bad: bool) -> bool:
        """Count frame k (good or bad) and settle probation; True when the track is now lost."""
        lost = self.counter.count(bad)
        s = self.on_trial
        if s is not None and k >= s + self.loss_frames - 1 and self.counter.bad == 0:
            self.on_trial = None
        return lost

    def lose(self, k: int) -> tuple[int, bool]:
        """Declare the track lost at frame k; returns (first frame to blank: the bad run's, or
        the start-up's when it was on trial, and whether that start-up is retracted)."""
        lo = k - self.counter.bad + 1
        retracted = self.on_trial is not None
        if retracted:
            lo, self.on_trial = min(lo, self.on_trial), None
        self.lost, self.next_try = True, k + 1
        return lo, retracted

    def due_fill(self, k: int):
        """After frame k: the pending backward pass (s, start) if its check is due now and
        passed; None otherwise (a failed check drops it)."""
        if self.pending_fill is None:
            return None
        s, start = self.pending_fill
        if not (self.lost or k >= s + self.loss_frames - 1 or k == self.T - 1):
            return None
        self.pending_fill = None
        return (s, start) if not self.lost and self.counter.bad == 0 else None


class FrameLoop:
    """Runs a Tracker over frames 0..T-1: tracking while there is a track, (re-)initialising
    while there is none, backfilling after a start passes its check; the outcome goes into an
    outputs.Recorder. get(k): frame k's detections (list over cameras of (Q, 2) pixel arrays);
    progress: optional callable(frame, T)."""

    def __init__(self, tracker, get, rec, state: RunState, progress=None):
        self.tr, self.get, self.rec, self.state, self.progress = tracker, get, rec, state, progress

    def run(self) -> None:
        k = 0
        while k < self.state.T:
            k = self._recover(k) if self.state.lost else self._track(k)
        if self.state.on_trial is not None and not self.state.lost:
            self.rec.unproven = self.state.on_trial  # the take ended before the start proved

    def _track(self, k: int) -> int:
        """Track frame k; returns the next frame (a re-initialisation's when a body part
        left the estimate and the start-up found the body again)."""
        tr, st, rec = self.tr, self.state, self.rec
        assign, nis, bad = tr.step(self.get(k))
        rec.frame(k, tr.stage, assign, nis)
        if st.part_retry_due(k) and trailing_part_lost(rec.features, k, st.start):
            s = self._restart(k + 1)
            if s is not None:
                return s
        bad = bad or trailing_lost(rec.features, k, st.start)
        if st.keeps_state(k):
            st.keep_state(k, backfill.reversed_start(tr.stage, tr.pm))
        if st.count(k, bad):
            lo, retracted = st.lose(k)
            if retracted:
                rec.retract_start()
            rec.blank(lo, k + 1)
        due = st.due_fill(k)
        if due is not None:
            s, start = due
            lo = backfill.previous_end(rec.status, s, LOST)
            backfill.fill_before(tr, self.get, rec, s, lo, start, LossCounter(st.loss_frames))
        if self.progress:
            self.progress(k, st.T)
        return k + 1

    def _recover(self, k: int) -> int:
        """Try to (re-)initialise on the window at frame k; returns the next frame to process
        (the start-up frame on success)."""
        st = self.state
        if not st.may_try(k):
            return k + 1
        s = self._start_on_window(k, first=st.first_start)
        if s is None:
            st.failed(k)
            return k + 1
        return s

    def _restart(self, k: int) -> int | None:
        """A body part left the estimate before frame k: the start-up on the window at k (the
        frames before its start-up frame s stay unprocessed: lost, or backfilled from s);
        returns s, or None when no start was found (the track goes on, flagged by the health
        evidence; the next try waits twice as long)."""
        s = self._start_on_window(k, first=False) if k < self.state.T else None
        if s is None:
            self.state.part_failed(k)
        return s

    def _start_on_window(self, k: int, first: bool) -> int | None:
        """The start-up on the window of frames from k: its start-up frame s (recorded), or
        None."""
        st = self.state
        W = min(self.tr.cfg.startup.window, st.T - k)
        got = self.tr.try_start([self.get(j) for j in range(k, k + W)], first=first)
        if got is None:
            return None
        s = k + got[0]
        self.rec.started(s, got[1], reinit=st.started_at(s))
        return s
