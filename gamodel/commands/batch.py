"""``gamodel batch``: track many trials from a TOML spec on Dask (a local cluster, or --scheduler).

Each trial is a ``gamodel track`` run folder DIR/<name>/ (the same code, the same files); a
participant's subject calibration (``gamodel fit-model``) runs first, as a dependency of their
trials. A trial whose run folder exists and whose inputs and settings hash matches is skipped
(--force redoes it); a failed trial is recorded and the batch goes on; DIR/summary.csv and
summary.html list every trial. Exit status 0 only if every trial succeeded, else 1 (2: a bad
spec, found before any work). The spec and the cluster: docs/cli.md, ``gamodel batch``.
"""

from __future__ import annotations

import sys
from pathlib import Path

from gamodel.errors import InputError


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("batch", help="track many trials (a TOML spec) on a Dask cluster",
                              description=__doc__.splitlines()[0])
    p.add_argument("spec", type=Path, metavar="SPEC",
                   help="batch spec (TOML): [defaults], [participant.NAME] (with .fit), "
                        "[[trial]] and [[glob]] entries of gamodel track options")
    p.add_argument("--out", type=Path, required=True,
                   help="output folder: a run folder per trial, summary.csv, summary.html")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, metavar="N",
                       help="worker processes of the local Dask cluster (default one per core)")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="run on this Dask scheduler (e.g. tcp://host:8786) instead of a "
                            "local cluster; the workers must see the same paths")
    p.add_argument("--force", action="store_true",
                   help="redo every trial, also those already done with the same inputs")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    p.set_defaults(run=run)


def run(args) -> int:
    from gamodel.batch import cluster, spec, state, summary

    cluster.require_extra()
    if args.workers is not None and args.workers < 1:
        raise InputError(f"must be >= 1 (got {args.workers})", key="--workers")
    jobs = spec.load(args.spec, args.out)  # every check, before any work
    out = args.out.resolve()
    keys, todo, done = state.plan(jobs, out, args.force)
    rows = {**done, **(_execute(args, jobs, todo, done, keys, out) if todo else {})}
    trials = [rows[j.name] for j in jobs if j.is_trial]
    out.mkdir(parents=True, exist_ok=True)
    written = summary.write(out, trials)
    if not args.quiet:
        _print_summary(trials, written[0])
    return 0 if all(r["status"] == "ok" for r in trials) else 1


def _execute(args, jobs: list, todo: list, done: dict, keys: dict, out: Path) -> dict:
    """Run ``todo`` on the cluster; each finished job's row recorded (for resuming) at once."""
    from gamodel.batch import cluster, state
    rows = {}

    def record(job, row):
        rows[job.name] = row
        state.save(out, job, keys[job.name], row)

    total = sum(j.is_trial for j in jobs)
    with cluster.connect(args.workers, args.scheduler) as client:
        out.mkdir(parents=True, exist_ok=True)  # not before: an unreachable scheduler leaves none
        link = cluster.dashboard(client)
        if link and not args.quiet:
            print(f"dask dashboard: {link}", file=sys.stderr)
        bar = cluster.Bar(total, total - sum(j.is_trial for j in todo), args.quiet)
        try:
            futures = cluster.submit(client, todo, done)
            cluster.follow(client, futures, {j.name: j for j in todo}, bar, record)
        finally:
            bar.close()
    return rows


def _print_summary(trials: list, csv_path: Path) -> None:
    failed = [r for r in trials if r["status"] != "ok"]
    resumed = sum(bool(r.get("resumed")) for r in trials)
    print(f"batch: {len(trials) - len(failed)}/{len(trials)} trials ok ({resumed} already "
          f"done), {len(failed)} failed; wrote {csv_path}")
    for r in failed:
        print(f"  failed {r['name']}: {r['error']}")
