"""``gamodel bench``: the code-generation and tracking benchmarks as one table.

``--only realdata`` runs the real-data benchmark instead (gamodel.bench.realdata: needs
../shared/data, prints no rows without it).

Each suite ``gamodel.bench.<suite>`` gives its rows (dicts of column -> value) through, in this
order of preference: ``rows(quick)``; ``main(quick)`` returning the rows (a list, or a dict
with ``rows``); for the codegen suite its ``generation_rows`` / ``speed_rows``, for the tracking
suite its ``run_method`` over ``MOTIONS`` x ``METHODS`` (then its acceptance lines). A suite whose
``main`` only prints is run with its output captured and shown under the table. The rows of all
suites are printed as one table with the machine it ran on. --quick: short runs (< 1 minute).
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

SUITES = ("codegen", "tracking", "realdata")
DEFAULT_SUITES = ("codegen", "tracking")  # realdata: ../shared/data and ~15 min, only with --only


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("bench", help="run the codegen and tracking benchmarks, print one table",
                              description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="short runs (under a minute)")
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="also write the rows to FILE")
    p.add_argument("--only", choices=SUITES, default=None,
                   help="run one suite only (realdata, the real recordings of ../shared/data, "
                        "runs only when asked: about 15 min, 4 with --quick)")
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


def codegen_rows(module, quick: bool) -> list:
    """Rows from the codegen suite's generation_rows / speed_rows (times in ms)."""
    out = []
    for name, gen, comp, ops in module.generation_rows(quick):
        out.append({"section": "generation", "item": name, "ms": 1e3 * gen, "note": f"C ops: {ops}"})
        out.append({"section": "C compile (gcc)", "item": name, "ms": None if comp is None else 1e3 * comp,
                    "note": "" if comp is not None else "skipped in quick mode"})
    single, batch, ops = module.speed_rows(quick)
    for section, rows in (("H+J single call", single), (f"H+J batch {getattr(module, 'BATCH', '')}", batch)):
        best = min((s for _, s, _ in rows if s is not None), default=None)
        for label, sec, note in rows:
            out.append({"section": section, "item": label, "ms": None if sec is None else 1e3 * sec,
                        "x best": None if sec is None or not best else sec / best, "note": note})
    for key, value in ops.items():
        out.append({"section": "op count", "item": key, "count": value, "note": ""})
    return out


TRACK_COLUMNS = (("frames/s", "fps", 1.0), ("cpu frames/s", "cpu_fps", 1.0),
                 ("assoc %", "association_accuracy", 100.0), ("RMSE mm", "rmse_mm", 1.0),
                 ("p95 mm", "p95_mm", 1.0), ("swaps", "swaps", None),
                 ("swaps>2f", "swaps_over_2_frames", None), ("lost", "lost", None),
                 ("pred us", "pred_us", 1.0), ("occl us", "occl_us", 1.0),
                 ("assoc us", "assoc_us", 1.0), ("comb us", "comb_us", 1.0), ("upd us", "upd_us", 1.0))


def _track_row(motion: str, label: str, r: dict | None, error: str = "") -> dict:
    row = {"section": motion, "item": label}
    for name, key, scale in TRACK_COLUMNS:
        v = None if r is None else r.get(key)
        row[name] = v if v is None or scale is None else float(v) * scale
    if error:
        row["note"] = f"FAILED: {error}"
    return row


def _run_method(module, case, method):
    """The suite's run_method(case, method[, init]) -> (result dict or None, error text)."""
    import inspect
    try:
        if len(inspect.signature(module.run_method).parameters) >= 3:
            init = module._initial_state(case)
            return module.run_method(case, method, init[0] if isinstance(init[1], str) else init), ""
        return module.run_method(case, method), ""
    except Exception as err:  # a crashing method is a result too: report it, run the rest
        return None, f"{type(err).__name__}: {err}"[:120]


def tracking_rows(module, quick: bool):
    """(rows, acceptance text) from the tracking suite's MOTIONS x METHODS and run_method."""
    from gamodel.data.sim.detections import simulate_case
    results, rows = {}, []
    for motion in module.MOTIONS:
        case = simulate_case(motion, duration=3.0 if quick else 20.0, seed=0)
        results[motion] = {}
        for method in module.METHODS:
            r, error = _run_method(module, case, method)
            results[motion][method[0]] = r
            rows.append(_track_row(motion, method[0], r, error))
            print(f"bench tracking: {motion} {method[0]} done", file=sys.stderr, flush=True)
    return rows, "\n".join(module.acceptance(results))


def _suite_rows(module, suite: str, quick: bool):
    """(rows, captured text of a suite that only prints)."""
    import contextlib
    import io as _io
    if hasattr(module, "rows"):
        return rows_of(module.rows(quick=quick), suite), ""
    if suite == "codegen" and hasattr(module, "generation_rows") and hasattr(module, "speed_rows"):
        return rows_of(codegen_rows(module, quick), suite), ""
    if suite == "tracking" and all(hasattr(module, a) for a in ("MOTIONS", "METHODS", "run_method",
                                                                 "acceptance")):
        rows, text = tracking_rows(module, quick)
        return rows_of(rows, suite), text
    buf = _io.StringIO()
    with contextlib.redirect_stdout(buf):
        result = module.main(quick=quick)
    if isinstance(result, (list, tuple, dict)):
        return rows_of(result, suite), buf.getvalue()
    return [], buf.getvalue()


def run_suite(suite: str, quick: bool):
    """(rows, printed text) of one suite."""
    try:
        module = importlib.import_module(f"gamodel.bench.{suite}")
    except ModuleNotFoundError as err:
        if err.name not in (f"gamodel.bench.{suite}", "gamodel.bench"):
            raise
        raise InputError(f"benchmark suite {suite} (gamodel.bench.{suite}) is not in this build") from None
    t0 = time.perf_counter()
    rows, text = _suite_rows(module, suite, quick)
    print(f"bench {suite}: {len(rows)} rows in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return rows, text


def _cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        if not math.isfinite(value):
            return "-"
        return f"{value:.4g}" if abs(value) < 100 else f"{value:.0f}"
    return str(value)


def columns(rows: list) -> list:
    """The union of the rows' columns in order of first appearance, ``note`` last."""
    cols = list(dict.fromkeys(k for r in rows for k in r))
    return [c for c in cols if c != "note"] + (["note"] if "note" in cols else [])


def format_table(rows: list) -> str:
    """One plain-text table of every row: numbers right-aligned, text left-aligned."""
    cols = columns(rows)
    cells = [[_cell(r.get(c)) for c in cols] for r in rows]
    width = [max([len(c)] + [len(row[i]) for row in cells]) for i, c in enumerate(cols)]
    numeric = [all(isinstance(r.get(c), (int, float)) or r.get(c) is None for r in rows) for c in cols]

    def line(vals):
        return "  ".join(v.rjust(w) if num else v.ljust(w)
                         for v, w, num in zip(vals, width, numeric)).rstrip()
    return "\n".join([line(cols), line(["-" * w for w in width])] + [line(r) for r in cells])


def format_markdown(rows: list) -> str:
    """The same table in Markdown (docs/benchmarks.md)."""
    cols = columns(rows)
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    out += ["| " + " | ".join(_cell(r.get(c)) for c in cols) + " |" for r in rows]
    return "\n".join(out)


def run(args) -> int:
    from gamodel import io
    suites = [args.only] if args.only else list(DEFAULT_SUITES)
    rows, texts = [], {}
    for suite in suites:
        got, text = run_suite(suite, args.quick)
        rows += got
        if text.strip():
            texts[suite] = text
    info = machine()
    print(f"machine: {info['cpu']}, {info['cores']} cores, Python {info['python']}, numpy {info['numpy']}")
    if rows:
        print(format_table(rows))
    for suite, text in texts.items():
        print(f"\n[{suite}]\n{text.rstrip()}")
    if args.json is not None:
        io.write_json(args.json, {"quick": args.quick, "machine": info, "rows": rows, "printed": texts})
    return 0
