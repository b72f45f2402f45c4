"""``gamodel evaluate``: accuracy of a tracking run against truth (a simulated take).

Prints a table and writes metrics.json (default: into the --est folder); the metrics are
defined in gamodel/evaluation/evaluate.py and docs/tracking.md.
"""

from __future__ import annotations

from pathlib import Path

from gamodel.errors import InputError


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("evaluate", help="compare a tracking run with the truth",
                              description=__doc__.splitlines()[0])
    p.add_argument("--truth", type=Path, required=True, help="folder with truth.csv and truth_assoc.csv")
    p.add_argument("--est", type=Path, required=True, help="folder written by gamodel track")
    p.add_argument("--out", type=Path, default=None, help="metrics.json path (default EST/metrics.json)")
    p.add_argument("--quiet", action="store_true", help="do not print the table")
    p.set_defaults(run=run)


def run(args) -> int:
    from gamodel.evaluation import evaluate
    from gamodel import io

    for key in ("truth", "est"):
        if not getattr(args, key).is_dir():
            raise InputError("folder not found", file=str(getattr(args, key)))
    out = args.out or args.est / "metrics.json"
    io.check_output_file(out)  # before the evaluation
    metrics = evaluate.evaluate(args.truth, args.est)
    io.write_json(out, metrics)
    if not args.quiet:
        print(evaluate.format_table(metrics))
    return 0
