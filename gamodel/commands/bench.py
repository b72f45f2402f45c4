"""``gamodel bench``: the benchmarks' rows as one table, with the machine they ran on.

The default run is the code-generation and tracking suites; ``--only SUITE`` runs one suite
(association, reliability, realdata, generalisation and batch run only when asked; realdata needs
../shared/data and prints no rows without it; generalisation tracks its real recordings only
with it; markerless compares the keypoint tracker with Pose2Sim, which it needs installed for
those rows; markersets fits every shipped marker-set model to the shared recordings that use
it). ``--json FILE`` keeps the rows with the machine, the load, the
commit and the date; ``--docs`` rewrites the generated sections of the docs from the committed
JSON (gamodel.bench.docs). The suites are read by gamodel.bench.suites.
"""

from __future__ import annotations

from pathlib import Path

from gamodel.bench.suites import DEFAULT_SUITES, SUITES, TRACK_COLUMNS, run_suite  # noqa: F401
from gamodel.bench.table import format_markdown, format_table  # noqa: F401


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("bench", help="run the benchmarks, print one table",
                              description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="short runs (under a minute per suite)")
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the rows to FILE")
    p.add_argument("--only", choices=SUITES, default=None,
                   help="run one suite only (association, reliability, realdata, "
                        "generalisation and batch run only when asked)")
    p.add_argument("--docs", action="store_true",
                   help="rewrite the docs' generated sections from docs/data/*.json; run nothing")
    p.set_defaults(run=run)


def _print(info: dict, rows: list, texts: dict) -> None:
    m = info["machine"]
    print(f"machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}, numpy {m['numpy']}; "
          f"commit {info['commit']}{' (modified)' if info['dirty'] else ''}, {info['date']}")
    if rows:
        print(format_table(rows))
    for suite, text in texts.items():
        print(f"\n[{suite}]\n{text.rstrip()}")


def run(args) -> int:
    from gamodel import io
    from gamodel.bench import provenance
    if args.docs:
        from gamodel.bench import docs
        return docs.main([])
    suites = [args.only] if args.only else list(DEFAULT_SUITES)
    rows, texts, runs = [], {}, {}
    for suite in suites:
        got, text, runs[suite] = run_suite(suite, args.quick)
        rows += got
        if text.strip():
            texts[suite] = text
    info = provenance.stamp()
    _print(info, rows, texts)
    if args.json is not None:
        io.write_json(args.json, {"quick": args.quick, **info, "runs": runs, "rows": rows,
                                  "printed": texts})
    return 0
