"""The batch's summary: ``DIR/summary.csv`` (one row per trial, the columns of
:data:`gamodel.batch.work.COLUMNS`), ``DIR/summary.parquet`` when pyarrow is installed, and
``DIR/summary.html``: the table and one bar chart per metric across the trials."""

from __future__ import annotations

import base64
import csv
import html
import io as stdio
from pathlib import Path

from gamodel.batch.work import COLUMNS

METRICS = (("coverage", "frames tracked / frames"), ("rmse_mm", "marker RMSE against truth, mm"),
           ("reinitialisations", "re-initialisations"), ("frames_lost", "frames lost"),
           ("frames_uncertain", "frames flagged uncertain"), ("seconds", "seconds"))


def _cell(value) -> str:
    return "" if value is None else str(value)


def write_csv(path: Path, rows: list) -> None:
    from gamodel.io import atomic_write
    with atomic_write(path, newline="") as fh:
        out = csv.writer(fh, lineterminator="\n")
        out.writerow(COLUMNS)
        out.writerows([_cell(r.get(c)) for c in COLUMNS] for r in rows)


def write_parquet(path: Path, rows: list) -> bool:
    """summary.parquet beside the CSV when pyarrow is installed; False when it is not."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return False
    from gamodel.io import atomic_path
    table = pa.Table.from_pylist([{c: r.get(c) for c in COLUMNS} for r in rows])
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)
    return True


def _figure(rows: list, key: str, label: str) -> str:
    """A bar chart of one metric across the trials, as an <img> with a PNG inside."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    named = [(r["name"], r[key]) for r in rows if r.get(key) is not None]
    if not named:
        return ""
    fig, ax = plt.subplots(figsize=(min(24.0, max(4.0, 0.35 * len(named) + 2)), 2.6))
    ax.bar(range(len(named)), [v for _, v in named], color="#4c72b0")
    if len(named) <= 80:  # beyond that the names would be ink: the table has them
        ax.set_xticks(range(len(named)), [n for n, _ in named], rotation=60, ha="right",
                      fontsize=7)
    ax.set_title(label, fontsize=9)
    fig.tight_layout()
    buf = stdio.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    data = base64.b64encode(buf.getvalue()).decode()
    return f'<img alt="{html.escape(label)}" src="data:image/png;base64,{data}">'


def html_text(rows: list) -> str:
    """summary.html: the table (failures in red) and one figure per metric."""
    head = "".join(f"<th>{c}</th>" for c in COLUMNS)
    body = "".join(
        f"<tr{' class=failed' if r['status'] != 'ok' else ''}>"
        + "".join(f"<td>{html.escape(_cell(r.get(c)))}</td>" for c in COLUMNS) + "</tr>"
        for r in rows)
    ok = sum(r["status"] == "ok" for r in rows)
    figs = "\n".join(f for f in (_figure(rows, k, lab) for k, lab in METRICS) if f)
    style = ("body{font-family:sans-serif}table{border-collapse:collapse;font-size:12px}"
             "td,th{border:1px solid #ccc;padding:2px 6px}tr.failed td{color:#b00}")
    return (f"<!doctype html><html><head><meta charset=utf-8><title>gamodel batch</title>"
            f"<style>{style}</style></head><body><h1>gamodel batch</h1>"
            f"<p>{ok} of {len(rows)} trials ok</p><table><tr>{head}</tr>{body}</table>"
            f"{figs}</body></html>\n")


def write(out: Path, rows: list) -> list[Path]:
    """Every summary file of the batch in ``out``; the paths written."""
    from gamodel.io import atomic_write
    written = [out / "summary.csv", out / "summary.html"]
    write_csv(written[0], rows)
    with atomic_write(written[1]) as fh:
        fh.write(html_text(rows))
    if write_parquet(out / "summary.parquet", rows):
        written.append(out / "summary.parquet")
    return written
