"""``python -m gamodel.bench.batch``: trials per minute of ``gamodel batch`` with 1 and 2 local
workers on the same simulated takes, and the Dask scheduler's overhead per task.

Standalone (not a suite of ``gamodel bench``): it needs the ``[batch]`` extra and takes about a
minute with the defaults (8 trials of 300 frames). Each count of workers runs the whole command
(a fresh local cluster, fresh output folder), so its wall time includes the cluster's start.
"""

from __future__ import annotations

import argparse
import tempfile
import time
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


def time_batch(spec: Path, out: Path, workers: int) -> float:
    """Wall seconds of ``gamodel batch SPEC --workers N`` (every trial run: a fresh --out)."""
    start = time.perf_counter()
    rc = cli(["batch", str(spec), "--out", str(out), "--workers", str(workers), "--quiet"])
    if rc != 0:
        raise SystemExit(f"gamodel batch failed (exit {rc}); see {out / 'summary.csv'}")
    return time.perf_counter() - start


def _noop(x):
    return x


def scheduler_overhead(tasks: int = 200) -> float:
    """Seconds per trivial task, submitted and gathered one by one, on a one-worker cluster:
    what the scheduler adds to each trial."""
    import logging
    from dask.distributed import Client, LocalCluster
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                      dashboard_address=":0", silence_logs=logging.ERROR) as cluster:
        with Client(cluster) as client:
            client.submit(_noop, -1, pure=False).result()  # warm the worker
            start = time.perf_counter()
            for k in range(tasks):
                client.submit(_noop, k, pure=False).result()
            return (time.perf_counter() - start) / tasks


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m gamodel.bench.batch", description=__doc__)
    p.add_argument("--trials", type=int, default=8, help="simulated takes (default 8)")
    p.add_argument("--frames", type=int, default=300, help="frames per take (default 300)")
    p.add_argument("--workers", default="1,2", help="worker counts to time (default 1,2)")
    args = p.parse_args(argv)
    counts = [int(w) for w in args.workers.split(",")]
    with tempfile.TemporaryDirectory(prefix="gamodel-bench-batch-") as tmp:
        spec = make_takes(Path(tmp), args.trials, args.frames)
        seconds = {n: time_batch(spec, Path(tmp) / f"out{n}", n) for n in counts}
    print(f"gamodel batch: {args.trials} trials of {args.frames} frames (walking, 3 cameras)")
    print(f"{'workers':>8}{'seconds':>10}{'trials/min':>12}{'speed-up':>10}")
    for n in counts:
        print(f"{n:>8}{seconds[n]:>10.1f}{60 * args.trials / seconds[n]:>12.1f}"
              f"{seconds[counts[0]] / seconds[n]:>10.2f}")
    print(f"scheduler overhead: {1e3 * scheduler_overhead():.2f} ms per task")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
