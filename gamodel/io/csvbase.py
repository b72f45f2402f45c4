"""CSV helpers shared by the run-file readers: one-line errors naming file, line, row, column."""

from __future__ import annotations

import re

import csv
import math
from dataclasses import dataclass

import numpy as np

from gamodel.errors import InputError
from gamodel.io.atomic import atomic_write


@dataclass
class _Table:
    path: str
    columns: dict  # column name -> sequence of str
    lines: object  # file line of each data row (list or range)
    n: int

    def where(self, i: int, column: str) -> dict:
        return {"file": self.path, "line": self.lines[i], "key": f"row {i + 1} column '{column}'"}


def _read_csv(path, required: tuple[str, ...]) -> _Table:
    """Read a CSV with a header naming at least ``required``; blank lines are skipped."""
    path = str(path)
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            reader = csv.reader(fh)
            header = next(reader, None)
            if header is None:
                raise InputError(f"is empty; expected the header '{','.join(required)}'", file=path, line=1)
            header = [h.strip() for h in header]
            _check_header(path, header, required)
            rows, lines = _rows(path, reader, len(header))
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise InputError(f"cannot read CSV ({type(err).__name__}: {err})", file=path) from None
    cols = list(zip(*rows)) if rows else [()] * len(header)
    return _Table(path, dict(zip(header, cols)), lines, len(rows))


def _check_header(path: str, header: list, required: tuple[str, ...]) -> None:
    if len(set(header)) != len(header):
        raise InputError(f"header has a repeated column (got {','.join(header)})", file=path, line=1)
    for name in required:
        if name not in header:
            raise InputError(f"header is missing the column '{name}' (expected {','.join(required)}; "
                             f"got {','.join(header)[:80]})", file=path, line=1)


def _rows(path: str, reader, width: int):
    """Data rows (blank lines dropped) and their file lines (one record per line assumed)."""
    rows = list(reader)
    lines = range(2, len(rows) + 2)
    if set(map(len, rows)) <= {width}:
        return rows, lines
    keep = [i for i, r in enumerate(rows) if r and (len(r) > 1 or r[0].strip())]
    rows, lines = [rows[i] for i in keep], [i + 2 for i in keep]
    for i, r in enumerate(rows):
        if len(r) != width:
            raise InputError(f"row {i + 1} has {len(r)} fields (expected {width})", file=path, line=lines[i])
    return rows, lines


MAX_INDEX = 1_000_000  # frames (2.3 h at 120 Hz) or detections: arrays are sized by the largest


def _ints(t: _Table, column: str) -> np.ndarray:
    """Column as int64 (R,); each value must be an integer in 0..MAX_INDEX (a frame of 1e12
    is a corrupt row, and would size the tracker's per-frame arrays at terabytes)."""
    col = t.columns[column]
    try:
        arr = np.fromiter(map(int, col), np.int64, len(col))
        bad = np.flatnonzero((arr < 0) | (arr > MAX_INDEX))
    except (ValueError, OverflowError):
        bad = [next(i for i, c in enumerate(col) if not _is_int(c))]
    if len(bad):
        i = int(bad[0])
        upto = f" and <= {MAX_INDEX}" if col[i].strip().isdigit() else ""  # too large, not malformed
        raise InputError(f"must be an integer >= 0{upto} (got {col[i][:40]!r})", **t.where(i, column))
    return arr


def _is_int(text: str) -> bool:
    try:
        return 0 <= int(text) <= MAX_INDEX
    except (ValueError, OverflowError):
        return False


def _floats(t: _Table, column: str, allow_nan: bool = False) -> np.ndarray:
    """Column as float64 (R,); finite, or NaN (written 'nan' or empty) when ``allow_nan``."""
    col = t.columns[column]
    if allow_nan:
        col = [c if c.strip() else "nan" for c in col]
    try:
        arr = np.fromiter(map(float, col), float, len(col))
    except ValueError:
        arr = np.array([_to_float(c) for c in col]).reshape(len(col))
    bad = np.isinf(arr) if allow_nan else ~np.isfinite(arr)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        want = "a finite number or nan" if allow_nan else "a finite number"
        raise InputError(f"must be {want} (got {t.columns[column][i]!r})", **t.where(i, column))
    return arr


def _to_float(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.inf  # reported by the caller with its row


def _names(t: _Table, column: str, allowed=None) -> list:
    """Column of non-empty names (stripped); each must be in ``allowed`` when given."""
    col = [c.strip() for c in t.columns[column]]
    ok = set(allowed) if allowed is not None else None
    for i, name in enumerate(col):
        if not name or (ok is not None and name not in ok):
            want = f"one of {', '.join(list(allowed)[:8])}" if ok is not None else "a non-empty name"
            raise InputError(f"must be {want} (got {name!r})", **t.where(i, column))
    return col


def _write_lines(path, header, lines) -> None:
    with atomic_write(path, newline="") as fh:
        fh.write(",".join(header) + "\n")
        fh.writelines(lines)


def _csv_name(name: str) -> str:
    if any(ch in name for ch in ',"\n\r') or name != name.strip():
        raise InputError(f"names written to CSV must not contain commas, quotes, newlines or "
                         f"surrounding spaces (got {name!r})")
    return name


def natural_key(name: str) -> tuple:
    """Sort key ordering embedded integers numerically: cam_2 before cam_10."""
    parts = re.split(r"(\d+)", name)
    return tuple(int(p) if i % 2 else p for i, p in enumerate(parts)), name
