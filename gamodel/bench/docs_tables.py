"""The tables and lines of the docs' generated sections (gamodel.bench.docs), one function per
section name, each made from one suite's committed JSON."""

from __future__ import annotations

import math

from gamodel.bench.suites import TRACK_COLUMNS
from gamodel.bench.table import cell, format_markdown

__all__ = ["GENERATORS", "cell"]


def _fence(text: str, lang: str = "text") -> str:
    return f"```{lang}\n{text.rstrip()}\n```"


def _renamed(rows: list, names: dict) -> list:
    """Rows with some columns renamed (section -> motion, ...)."""
    return [{names.get(k, k): v for k, v in r.items()} for r in rows]


def machine(data) -> str:
    """The machine table, from the tracking suite's JSON."""
    m = data("tracking")["machine"]
    virtual = "; virtual machine" if m.get("virtual") else ""
    caches = ", ".join(f"{k} {v}" for k, v in m.get("caches", {}).items())
    cpu = (f"{m['cpu']} (family {m.get('family', '?')}, model {m.get('model', '?')}{virtual}), "
           f"{m['cores']} cores" + (f"; caches seen by one core: {caches}" if caches else ""))
    rows = [("CPU", cpu), ("OS", m["platform"]),
            ("Python / numpy", f"CPython {m['python']} / numpy {m['numpy']}"),
            ("C compiler", m.get("compiler") or "-")]
    return "\n".join(["| | |", "|---|---|"] + [f"| {k} | {v} |" for k, v in rows])


def _load(values) -> str:
    return f"{values[0]:.2f}" if values else "n/a"


def provenance(suite: str):
    """The line saying when, at which commit and under what load a suite's JSON was made."""
    def line(data) -> str:
        doc = data(suite)
        run = doc.get("runs", {}).get(suite, {})
        same = doc["machine"].get("cpu") == data("tracking")["machine"].get("cpu")
        dirty = " with uncommitted changes in the code" if doc.get("dirty") else ""
        mode = "`--quick`" if doc.get("quick") else "full run"
        return (f"Recorded {doc['date']} at commit {doc['commit']}{dirty} ({mode}, "
                f"{run.get('seconds', float('nan')):.0f} s; load average {_load(run.get('load_before'))} "
                f"before, {_load(run.get('load_after'))} after, on {doc['machine']['cores']} cores"
                f"{'' if same else ', another machine: ' + doc['machine']['cpu']}); "
                f"the rows are in `docs/data/bench_{suite}.json`.")
    return line


def tracking_table(data) -> str:
    rows = _renamed(data.rows("tracking"), {"section": "motion", "item": "method"})
    return format_markdown(rows, ["motion", "method"] + [c[0] for c in TRACK_COLUMNS])


def tracking_acceptance(data) -> str:
    return _fence(data("tracking")["printed"].get("tracking", ""))


def duration(ms) -> str:
    """A time in ms as the codegen table prints it (3 significant digits, s / ms / us)."""
    if ms is None:
        return "-"
    s = ms / 1e3
    for unit, k in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if s >= k or unit == "us":
            return f"{s / k:.3g} {unit}"
    return "-"


def codegen_table(data) -> str:
    rows = [{"section": r["section"], "item": r["item"],
             "time": f"{r['count']} operations" if "count" in r else duration(r.get("ms")),
             "x best": r.get("x best"), "note": r.get("note", "")} for r in data.rows("codegen")]
    return format_markdown(rows, ["section", "item", "time", "x best", "note"])


def association_murty(data) -> str:
    rows = _renamed(data.rows("association", section="Murty k = 10"), {"item": "matrix"})
    return format_markdown(rows, ["matrix", "textbook ms", "k_best ms"])


ASSOC_STAGES = {"independent ms": "tables ms", "kbest ms": "murty ms"}


def association_cases(data) -> str:
    rows = [r for r in data.rows("association") if "ms/frame" in r]
    rows = _renamed(rows, {"section": "case", "item": "method", **ASSOC_STAGES})
    return format_markdown(rows, ["case", "method", "ms/frame", "gate ms", "tables ms", "murty ms",
                                  "merge ms", "frames ok", "dets ok"])


SCALING_COLUMNS = ["cameras", "frames", "cpu frames/s", "assoc frames/s", "assoc cpu us", "pred us",
                   "occl us", "assoc us", "score us", "upd us", "assoc %", "RMSE mm", "swaps",
                   "lost"]


def scaling_table(section: str, item: str = "cameras"):
    """A section of the scaling suite's rows: the camera sweep ("cameras"), its comparison
    ("exhaustive") or the detections sweep ("false alarms", item: false alarms per camera)."""
    def table(data) -> str:
        rows = _renamed(data.rows("scaling", section=section), {"item": item})
        cols = SCALING_COLUMNS if item == "cameras" else [item] + SCALING_COLUMNS[1:]
        return format_markdown(rows, cols)
    return table


def scaling_particles(data) -> str:
    rows = _renamed(data.rows("scaling", section="particles"), {"item": "particles"})
    return format_markdown(rows, ["particles"] + SCALING_COLUMNS[1:3] + ["per particle"]
                           + SCALING_COLUMNS[5:])


def scaling_floor(data) -> str:
    rows = _renamed(data.rows("scaling", section="floor"), {"item": "case"})
    return format_markdown(rows, ["case", "rows m", "states n", "H+J us", "kalman us", "floor us",
                                  "frame us", "x floor"])


def scaling_targets(data) -> str:
    rows = _renamed(data.rows("scaling", section="target"), {"item": "target", "note": "result"})
    return format_markdown(rows, ["target", "value", "result"])


def reliability_long(data) -> str:
    rows = [r for r in data.rows("reliability", section="long run") if "RSS MiB" in r]
    rows = _renamed(rows, {"item": "after", "|P-P^T|": "max abs(P - P^T)"})
    return format_markdown(rows, ["after", "frames/s", "RSS MiB", "max abs(P - P^T)", "min eig P",
                                  "RMSE mm"])


def _realdata_results(data) -> list:
    """The real-data result rows, None (JSON's NaN) back to NaN."""
    return [{k: (math.nan if v is None else v) for k, v in r.items()}
            for r in data.rows("realdata", kind=None)]


def realdata_table(data) -> str:
    from gamodel.bench.realdata_report import format_table
    return _fence(format_table(_realdata_results(data)), "")


def realdata_targets(data) -> str:
    from gamodel.bench.realdata_report import format_targets
    return format_targets(_realdata_results(data))


GEN_AGGREGATE = ("set", "method", "takes", "not run", "crashed", "fully tracked", "RMSE mm", "p95 mm",
                 "oracle RMSE mm", "ratio", "ratio max", "refined RMSE mm", "refined ratio",
                 "coverage", "oracle coverage", "assoc %",
                 "takes with sustained swaps", "lost", "bad frames", "silent", "silent %",
                 "flagged good", "frames/s")
GEN_DRAW = ("take", "method", "heading deg", "path", "cameras", "up", "noise px", "scale min",
            "scale max", "RMSE mm", "oracle RMSE mm", "ratio", "refined RMSE mm", "refined ratio",
            "coverage", "oracle coverage", "assoc %", "sustained", "lost", "bad frames", "silent",
            "frames/s", "error")
GEN_NOT_RUN = ("take", "error")
GEN_REAL = ("take", "model", "window", "method", "heading deg", "cameras", "RMSE mm", "p95 mm",
            "oracle RMSE mm", "ratio", "refined RMSE mm", "refined ratio", "coverage",
            "oracle coverage", "assoc %", "sustained", "lost", "bad frames", "silent", "frames/s",
            "error")


def generalisation(kind: str, cols: tuple):
    """A table of the generalisation suite's rows of one ``kind``."""
    def table(data) -> str:
        return format_markdown(data.rows("generalisation", kind=kind), list(cols))
    return table


def _markersets_table(data) -> str:
    from gamodel.bench.markersets import table
    return table(data)


SUITES = ("tracking", "codegen", "association", "reliability", "realdata", "generalisation",
          "scaling", "markersets")
GENERATORS = {"machine": machine, "tracking.table": tracking_table,
              "tracking.acceptance": tracking_acceptance, "codegen.table": codegen_table,
              "association.murty": association_murty, "association.cases": association_cases,
              "reliability.long": reliability_long, "realdata.table": realdata_table,
              "realdata.targets": realdata_targets,
              "generalisation.aggregate": generalisation("aggregate", GEN_AGGREGATE),
              "generalisation.draws": generalisation("draw", GEN_DRAW),
              "generalisation.real": generalisation("real", GEN_REAL),
              "generalisation.not_run": generalisation("not run", GEN_NOT_RUN),
              "scaling.table": scaling_table("cameras"),
              "scaling.exhaustive": scaling_table("exhaustive"),
              "scaling.false_alarms": scaling_table("false alarms", "false alarms / camera"),
              "scaling.markers": scaling_table("markers", "model"),
              "scaling.particles": scaling_particles,
              "scaling.floor": scaling_floor,
              "scaling.targets": scaling_targets,
              "markersets.table": _markersets_table,
              **{f"{s}.provenance": provenance(s) for s in SUITES}}
