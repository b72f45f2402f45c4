"""``gamodel bench --only batch`` (or ``python -m gamodel.bench.batch``): trials per minute of
``gamodel batch`` with 1 and 2 local workers on the same simulated takes, and the Dask
scheduler's overhead per task.

It needs the ``[batch]`` extra and takes about a few minutes with the defaults (8 trials of 300
frames; ``--quick``: 4 of 120). Each count of workers gets a fresh local
cluster (its start timed apart) and a fresh output folder; trials/minute is the command's wall
time on it, every trial run.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

from gamodel.cli import main as cli

SPEC = ('[defaults]\nmodel = "two_legs"\nfps = 60\n'
        '[[glob]]\ndetections = "takes/*/detections.csv"\n')


def make_takes(root: Path, trials: int, frames: int) -> Path:
    """``trials`` simulated walking takes (seeds 1..) under root/takes, and the spec of them."""
    for seed in range(1, trials + 1):
        cli(["simulate", "walking", "--frames", str(frames), "--seed", str(seed), "--quiet",
             "--out", str(root / "takes" / f"t{seed:03d}")])
    (root / "batch.toml").write_text(SPEC)
    return root / "batch.toml"


@contextmanager
def local_cluster(workers: int):
    """A local cluster as gamodel batch starts one (single-threaded worker processes), and the
    seconds its start took."""
    import logging
    from dask.distributed import Client, LocalCluster
    start = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0", silence_logs=logging.ERROR) as cluster:
        with Client(cluster) as client:
            client.wait_for_workers(workers)
            yield client, time.perf_counter() - start


def time_batch(spec: Path, out: Path, workers: int) -> tuple[float, float]:
    """(seconds to start the cluster, seconds of ``gamodel batch SPEC --scheduler`` on it):
    every trial run (a fresh --out)."""
    with local_cluster(workers) as (client, started):
        start = time.perf_counter()
        rc = cli(["batch", str(spec), "--out", str(out), "--quiet", "--scheduler",
                  client.scheduler.address])
        seconds = time.perf_counter() - start
    if rc != 0:
        raise SystemExit(f"gamodel batch failed (exit {rc}); see {out / 'summary.csv'}")
    return started, seconds


def _noop(x):
    return x


def scheduler_overhead(tasks: int = 200) -> float:
    """Seconds per trivial task, submitted and gathered one by one, on a one-worker cluster:
    what the scheduler adds to each trial."""
    with local_cluster(1) as (client, _):
        client.submit(_noop, -1, pure=False).result()  # warm the worker
        start = time.perf_counter()
        for k in range(tasks):
            client.submit(_noop, k, pure=False).result()
        return (time.perf_counter() - start) / tasks


def measure(trials: int, frames: int, counts=(1, 2)) -> dict:
    """{workers: (cluster start s, batch wall s)} on the same fresh simulated takes."""
    with tempfile.TemporaryDirectory(prefix="gamodel-bench-batch-") as tmp:
        spec = make_takes(Path(tmp), trials, frames)
        return {n: time_batch(spec, Path(tmp) / f"out{n}", n) for n in counts}


def rows(quick: bool = False) -> list:
    """The suite's rows for ``gamodel bench``: one per worker count, then the overhead."""
    trials, frames = (4, 120) if quick else (8, 300)
    seconds = measure(trials, frames)
    base = seconds[1][1]
    out = [{"section": f"{trials} trials x {frames} frames", "item": f"{n} workers",
            "start s": start, "batch s": batch, "trials/min": 60 * trials / batch,
            "speed-up": base / batch} for n, (start, batch) in seconds.items()]
    out.append({"section": "scheduler", "item": "overhead per task",
                "ms": 1e3 * scheduler_overhead()})
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m gamodel.bench.batch", description=__doc__)
    p.add_argument("--trials", type=int, default=8, help="simulated takes (default 8)")
    p.add_argument("--frames", type=int, default=300, help="frames per take (default 300)")
    p.add_argument("--workers", default="1,2", help="worker counts to time (default 1,2)")
    args = p.parse_args(argv)
    counts = [int(w) for w in args.workers.split(",")]
    seconds = measure(args.trials, args.frames, counts)
    print(f"gamodel batch: {args.trials} trials of {args.frames} frames (walking, 3 cameras)")
    print(f"{'workers':>8}{'start s':>9}{'batch s':>9}{'trials/min':>12}{'speed-up':>10}")
    for n in counts:
        start, batch = seconds[n]
        print(f"{n:>8}{start:>9.1f}{batch:>9.1f}{60 * args.trials / batch:>12.1f}"
              f"{seconds[counts[0]][1] / batch:>10.2f}")
    print(f"scheduler overhead: {1e3 * scheduler_overhead():.2f} ms per task")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
