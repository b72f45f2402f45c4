"""The benchmark suites as rows: what ``gamodel bench`` runs and how it reads each suite.

Each suite ``gamodel.bench.<suite>`` gives its rows (dicts of column -> value) through, in this
order of preference: ``rows(quick)``; for the codegen suite its ``generation_rows`` /
``speed_rows``; for the tracking suite its ``run_method`` over ``MOTIONS`` x ``METHODS`` (then its
acceptance lines); else ``main(quick)`` returning the rows (a list, or a dict with ``rows``). A
suite whose ``main`` only prints is run with its output captured and shown under the table.
"""

from __future__ import annotations

import contextlib
import importlib
import io as _io
import sys
import time

from gamodel.bench import provenance
from gamodel.errors import InputError

SUITES = ("codegen", "tracking", "association", "reliability", "realdata", "generalisation",
          "batch", "scaling", "markerless", "markersets")
DEFAULT_SUITES = ("codegen", "tracking")  # the others only with --only (see docs/benchmarks.md)

TRACK_COLUMNS = (("frames/s", "fps", 1.0), ("cpu frames/s", "cpu_fps", 1.0),
                 ("assoc %", "association_accuracy", 100.0), ("RMSE mm", "rmse_mm", 1.0),
                 ("p95 mm", "p95_mm", 1.0), ("swaps", "swaps", None),
                 ("swaps>2f", "swaps_over_2_frames", None), ("lost", "lost", None),
                 ("pred us", "pred_us", 1.0), ("occl us", "occl_us", 1.0),
                 ("assoc us", "assoc_us", 1.0), ("comb us", "comb_us", 1.0), ("upd us", "upd_us", 1.0))


def rows_of(result, suite: str) -> list:
    """Normalise a suite's return value to a list of dicts, each tagged with its suite."""
    rows = result.get("rows", []) if isinstance(result, dict) else result
    if not isinstance(rows, (list, tuple)) or not all(isinstance(r, dict) for r in rows):
        raise InputError(f"benchmark suite {suite} returned {type(result).__name__}, not rows")
    return [{"suite": suite, **r} for r in rows]


def _ms(seconds):
    return None if seconds is None else 1e3 * seconds


def codegen_rows(module, quick: bool) -> list:
    """Rows from the codegen suite's generation_rows / speed_rows (times in ms)."""
    out = []
    for name, gen, comp, ops in module.generation_rows(quick):
        out.append({"section": "generation", "item": name, "ms": _ms(gen), "note": f"C ops: {ops}"})
        out.append({"section": "C compile (gcc)", "item": name, "ms": _ms(comp),
                    "note": "" if comp is not None else "skipped in quick mode"})
    single, batch, ops = module.speed_rows(quick)
    for section, rows in (("H+J single call", single), (f"H+J batch {getattr(module, 'BATCH', '')}", batch)):
        best = min((s for _, s, _ in rows if s is not None), default=None)
        for label, sec, note in rows:
            out.append({"section": section, "item": label, "ms": _ms(sec),
                        "x best": None if sec is None or not best else sec / best, "note": note})
    for key, value in ops.items():
        out.append({"section": "op count", "item": key, "count": value, "note": ""})
    return out


def _track_row(motion: str, label: str, r: dict | None, error: str = "") -> dict:
    row = {"section": motion, "item": label}
    for name, key, scale in TRACK_COLUMNS:
        v = None if r is None else r.get(key)
        row[name] = v if v is None or scale is None else float(v) * scale
    if error:
        row["note"] = f"FAILED: {error}"
    return row


def _run_method(module, case, method):
    """The suite's run_method(case, method) -> (result dict or None, error text)."""
    try:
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


def _has(module, *names) -> bool:
    return all(hasattr(module, n) for n in names)


def _suite_rows(module, suite: str, quick: bool):
    """(rows, captured text of a suite that only prints)."""
    if hasattr(module, "rows"):
        return rows_of(module.rows(quick=quick), suite), ""
    if suite == "codegen" and _has(module, "generation_rows", "speed_rows"):
        return rows_of(codegen_rows(module, quick), suite), ""
    if suite == "tracking" and _has(module, "MOTIONS", "METHODS", "run_method", "acceptance"):
        rows, text = tracking_rows(module, quick)
        return rows_of(rows, suite), text
    buf = _io.StringIO()
    with contextlib.redirect_stdout(buf):
        result = module.main(quick=quick)
    if isinstance(result, (list, tuple, dict)):
        return rows_of(result, suite), buf.getvalue()
    return [], buf.getvalue()


def _import(suite: str):
    try:
        return importlib.import_module(f"gamodel.bench.{suite}")
    except ModuleNotFoundError as err:
        if err.name not in (f"gamodel.bench.{suite}", "gamodel.bench"):
            raise
        raise InputError(f"benchmark suite {suite} (gamodel.bench.{suite}) is not in this build") from None


def run_suite(suite: str, quick: bool):
    """(rows, printed text, run record: seconds and the load average before and after)."""
    module = _import(suite)
    before, t0 = provenance.load_average(), time.perf_counter()
    rows, text = _suite_rows(module, suite, quick)
    seconds = time.perf_counter() - t0
    print(f"bench {suite}: {len(rows)} rows in {seconds:.1f} s", file=sys.stderr)
    return rows, text, {"seconds": round(seconds, 1), "load_before": before,
                        "load_after": provenance.load_average()}
