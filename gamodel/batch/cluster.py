"""The batch on Dask's distributed scheduler: a local cluster (one single-threaded worker
process per core) or an existing one (``--scheduler ADDRESS``), the jobs submitted as a task
graph (a trial's future takes its subject calibration's future as an argument, so the scheduler
runs it after), followed with one progress bar over the trials.

Dask keeps a task whose worker died and runs it again elsewhere (up to its
``distributed.scheduler.allowed-failures``, then KilledWorker, which becomes the trial's row).
"""

from __future__ import annotations

import logging
import os
import sys
import uuid
from contextlib import contextmanager

from gamodel.batch import work
from gamodel.errors import InputError

EXTRA = "needs the [batch] extra (Dask, tqdm): pip install 'gamodel[batch]'"


def require_extra() -> None:
    """A one-line InputError when Dask's distributed scheduler or tqdm is not installed."""
    try:
        import dask.distributed  # noqa: F401
        import tqdm  # noqa: F401
    except ImportError:
        raise InputError(EXTRA) from None


@contextmanager
def connect(workers: int | None, scheduler: str | None):
    """A Dask Client: of the cluster at ``scheduler``, else of a local cluster of ``workers``
    processes (default one per core), shut down on the way out."""
    from dask.distributed import Client, LocalCluster
    if scheduler:
        with _reach(scheduler) as client:
            yield client
        return
    # one thread per worker: tracking is CPU-bound numpy, the processes are the parallelism;
    # dashboard on a free port (others may hold 8787 on a shared machine)
    with LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                      processes=True, dashboard_address=":0", silence_logs=logging.ERROR) as cl:
        with Client(cl) as client:
            yield client


@contextmanager
def _reach(address: str):
    from dask.distributed import Client
    try:
        client = Client(address, timeout="20s")
    except (OSError, TimeoutError) as err:
        raise InputError(f"cannot reach a Dask scheduler there ({work.one_line(err)})",
                         key="--scheduler") from None
    with client:
        yield client


def dashboard(client) -> str | None:
    """The dashboard's link when the scheduler serves one (it needs bokeh)."""
    try:
        if "dashboard" in client.scheduler_info().get("services", {}):
            return client.dashboard_link
    except Exception:  # a link is a convenience: never a reason to fail the batch
        return None
    return None


def submit(client, todo: list, done: dict) -> dict:
    """Future by job name; a job needing others gets their futures (or stored rows): Dask
    runs it once they are done, with their rows."""
    futures = {}
    for job in todo:
        need = [futures.get(n) or done.get(n) for n in job.needs]
        key = f"gamodel-{job.name}-{uuid.uuid4().hex[:8]}"
        futures[job.name] = client.submit(work.run_job, job, need, key=key, pure=False)
    return futures


def outcome(name: str, future) -> dict:
    """The future's row; a lost task (KilledWorker after the retries, cancelled) is a failure."""
    try:
        return future.result()
    except (KeyboardInterrupt, SystemExit):
        raise
    except BaseException as err:  # the scheduler's own errors (CancelledError is a BaseException)
        return work.row(name, 0.0, f"the task was lost ({work.one_line(err)})")


class Bar:
    """One tqdm bar over the trials: done / failed / running, with tqdm's ETA."""

    def __init__(self, total: int, resumed: int, quiet: bool):
        from tqdm import tqdm
        self.ok, self.failed = resumed, 0
        self.bar = tqdm(total=total, initial=resumed, unit="trial", disable=quiet,
                        file=sys.stderr, dynamic_ncols=True)

    def update(self, status: str, running: int) -> None:
        self.ok += status == "ok"
        self.failed += status != "ok"
        self.bar.set_postfix_str(f"ok {self.ok}, failed {self.failed}, running {running}",
                                 refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


def _slots(client) -> int:
    """Tasks the cluster runs at once (its worker threads), for the bar's running count."""
    try:
        return max(1, sum(client.nthreads().values()))
    except Exception:  # a count for the bar only
        return 1


def follow(client, futures: dict, jobs: dict, bar: Bar, on_row) -> None:
    """Hand each finished job's row to ``on_row``, as they finish; trials move the bar."""
    from dask.distributed import as_completed
    names = {f.key: n for n, f in futures.items()}
    left, slots = len(futures), _slots(client)
    for future in as_completed(list(futures.values())):
        name, left = names[future.key], left - 1
        result = outcome(name, future)
        on_row(jobs[name], result)
        if jobs[name].is_trial:  # running: as many as the workers hold of those left
            bar.update(result["status"], min(left, slots))
