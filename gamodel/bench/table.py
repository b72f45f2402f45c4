"""The rows of every suite as one table: plain text for the terminal, Markdown for the docs."""

from __future__ import annotations

import math


def cell(value) -> str:
    """A value as the tables print it: 4 significant digits, whole numbers from 100 up."""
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
    cells = [[cell(r.get(c)) for c in cols] for r in rows]
    width = [max([len(c)] + [len(row[i]) for row in cells]) for i, c in enumerate(cols)]
    numeric = [all(isinstance(r.get(c), (int, float)) or r.get(c) is None for r in rows) for c in cols]

    def line(vals):
        return "  ".join(v.rjust(w) if num else v.ljust(w)
                         for v, w, num in zip(vals, width, numeric)).rstrip()
    return "\n".join([line(cols), line(["-" * w for w in width])] + [line(r) for r in cells])


def format_markdown(rows: list, cols: list | None = None) -> str:
    """The same table in Markdown (docs/benchmarks.md); ``cols`` picks and orders the columns; a
    ``|`` inside a cell is escaped."""
    cols = columns(rows) if cols is None else cols
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    out += ["| " + " | ".join(cell(r.get(c)).replace("|", "\\|") for c in cols) + " |" for r in rows]
    return "\n".join(out)
