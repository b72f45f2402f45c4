"""``gamodel bench``: the code-generation and tracking benchmarks as one table.

Runs ``gamodel.bench.codegen.main(quick)`` and ``gamodel.bench.tracking.main(quick)`` (each
returns its rows: dicts of column -> value, or a dict with a ``rows`` list) and prints their
rows in one table, with the machine it ran on. --quick runs the short versions (under a minute).
"""

from __future__ import annotations

import importlib
import math
import os
import platform
import sys
import time
from pathlib import Path

from gamodel.errors import InputError

SUITES = ("codegen", "tracking")


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("bench", help="run the codegen and tracking benchmarks, print one table",
                              description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="short runs (under a minute)")
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the rows to FILE")
    p.add_argument("--only", choices=SUITES, default=None, help="run one suite only")
    p.set_defaults(run=run)


def machine() -> dict:
    """Where the numbers came from: CPU, cores, Python, numpy."""
    import numpy as np
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            cpu = next((ln.split(":", 1)[1].strip() for ln in fh if ln.startswith("model name")), cpu)
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "platform": platform.platform()}


def rows_of(result, suite: str) -> list:
    """Normalise a suite's return value to a list of dicts, each tagged with its suite."""
    rows = result.get("rows", []) if isinstance(result, dict) else result
    if not isinstance(rows, (list, tuple)) or not all(isinstance(r, dict) for r in rows):
        raise InputError(f"benchmark suite {suite} returned {type(result).__name__}, not rows")
    return [{"suite": suite, **r} for r in rows]


def run_suite(suite: str, quick: bool) -> list:
    try:
        module = importlib.import_module(f"gamodel.bench.{suite}")
    except ModuleNotFoundError as err:
        if err.name not in (f"gamodel.bench.{suite}", "gamodel.bench"):
            raise
        raise InputError(f"benchmark suite {suite} (gamodel.bench.{suite}) is not in this build") from None
    t0 = time.perf_counter()
    rows = rows_of(module.main(quick=quick), suite)
    print(f"bench {suite}: {len(rows)} rows in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return rows


def _cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        if not math.isfinite(value):
            return "-"
        return f"{value:.3g}" if abs(value) < 100 else f"{value:.0f}"
    return str(value)


def format_table(rows: list) -> str:
    """One plain-text table: the union of the rows' columns, in order of first appearance."""
    cols = list(dict.fromkeys(k for r in rows for k in r))
    cells = [[_cell(r.get(c)) for c in cols] for r in rows]
    width = [max([len(c)] + [len(row[i]) for row in cells]) for i, c in enumerate(cols)]
    line = lambda vals: "  ".join(v.rjust(w) if i else v.ljust(w) for i, (v, w) in enumerate(zip(vals, width)))
    return "\n".join([line(cols), line(["-" * w for w in width])] + [line(r) for r in cells])


def format_markdown(rows: list) -> str:
    """The same table in Markdown (docs/benchmarks.md)."""
    cols = list(dict.fromkeys(k for r in rows for k in r))
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    out += ["| " + " | ".join(_cell(r.get(c)) for c in cols) + " |" for r in rows]
    return "\n".join(out)


def run(args) -> int:
    from gamodel import io
    suites = [args.only] if args.only else list(SUITES)
    rows = []
    for suite in suites:
        rows += run_suite(suite, args.quick)
    info = machine()
    print(f"machine: {info['cpu']}, {info['cores']} cores, Python {info['python']}, numpy {info['numpy']}")
    print(format_table(rows))
    if args.json is not None:
        io.write_json(args.json, {"quick": args.quick, "machine": info, "rows": rows})
    return 0
