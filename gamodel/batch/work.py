"""What a Dask worker runs: one job, through the very code of its command (``gamodel track``'s
``run_track``, ``gamodel fit-model``'s and ``gamodel render``'s ``run``), returning its summary
row. A job's failure is
its row (``status`` failed, ``error`` the one-line message), never an exception: one bad trial
must not stop the batch (a worker that dies is the scheduler's to retry)."""

from __future__ import annotations

import math
import time

from gamodel.batch import jobs as J
from gamodel.errors import GamodelError

COLUMNS = ("name", "status", "error", "frames", "frames_tracked", "coverage", "rmse_mm",
           "reinitialisations", "frames_lost", "frames_uncertain", "seconds", "resumed")


def one_line(err: BaseException) -> str:
    """An exception as the one line the CLI would print."""
    if isinstance(err, GamodelError):
        text = str(err)
    elif isinstance(err, OSError) and err.strerror:
        text = f"{err.filename}: {err.strerror}" if err.filename else err.strerror
    else:
        text = f"{type(err).__name__}: {err}"
    return " ".join(text.split())


def row(name: str, seconds: float, error: str = "", **metrics) -> dict:
    """A summary row: every column present (None when unknown)."""
    out = dict.fromkeys(COLUMNS)
    out.update(metrics, name=name, status="failed" if error else "ok", error=error,
               seconds=round(seconds, 3), resumed=False)
    return out


def run_job(job: J.Job, needed=()) -> dict:
    """Run ``job`` (after ``needed``, the rows of the jobs it waits for) and return its row."""
    start = time.perf_counter()
    for before in needed:
        if before.get("status") != "ok":
            return row(job.name, 0.0, f"{step_word(before['name'])} {before['name']} failed: "
                                      f"{before['error']}")
    try:
        metrics = run_track(job) if job.is_trial else run_step(job)
    except Exception as err:  # any failure of one trial (bad input, a crash) is its row
        return row(job.name, time.perf_counter() - start, one_line(err))
    return row(job.name, time.perf_counter() - start, **metrics)


def step_word(name: str) -> str:
    """'subject calibration' for subjects/P1, 'rendering' for rendered/t1."""
    return next((w for folder, w in J.STEPS.values() if name.startswith(folder + "/")), "step")


def run_step(job: J.Job) -> dict:
    """``gamodel fit-model`` (the fitted YAML) or ``gamodel render`` (a take's folder) with the
    job's options."""
    import importlib
    module = importlib.import_module(f"gamodel.commands.{job.command.replace('-', '_')}")
    job.out.parent.mkdir(parents=True, exist_ok=True)  # DIR/subjects/, DIR/rendered/
    module.run(J.parse(job.command, job.full_argv()))
    return {}


def run_track(job: J.Job) -> dict:
    """``gamodel track`` with the job's options; the summary's metrics of its run."""
    from gamodel.commands import track
    report = track.run_track(J.parse("track", job.full_argv()))
    return {**report_metrics(report), "rmse_mm": rmse_mm(job)}


def report_metrics(report: dict) -> dict:
    """frames, frames tracked, their fraction, re-initialisations, frames lost and frames flagged
    uncertain (tracked, but not vouched for: markers.csv's health column)."""
    frames, tracked = int(report["frames"]), int(report["frames_tracked"])
    return {"frames": frames, "frames_tracked": tracked,
            "coverage": round(tracked / frames, 6) if frames else None,
            "reinitialisations": len(report.get("reinitialised_frames", [])),
            "frames_lost": int(report.get("frames_lost", 0)),
            "frames_uncertain": int(report.get("frames_uncertain", 0))}


def rmse_mm(job: J.Job) -> float | None:
    """Marker RMSE against the truth (gamodel evaluate's), when the trial has one."""
    if job.truth is None:
        return None
    from gamodel.evaluation import evaluate
    try:
        value = evaluate.evaluate(job.truth, job.out).get("rmse_mm")
    except GamodelError:  # a truth that does not fit the take: no RMSE, the trial still ran
        return None
    return round(value, 4) if value is not None and math.isfinite(value) else None
