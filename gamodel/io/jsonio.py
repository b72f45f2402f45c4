"""Deterministic JSON for case.json, report.json and metrics.json."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from gamodel.errors import InputError
from gamodel.io.atomic import atomic_write


def _jsonable(obj, digits: int | None):
    if isinstance(obj, dict):
        return {str(k): _jsonable(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, np.ndarray)):
        return [_jsonable(v, digits) for v in (obj.tolist() if isinstance(obj, np.ndarray) else obj)]
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        x = float(obj)
        if not math.isfinite(x):
            return None
        return float(f"{x:.{digits}g}") if digits else x
    if isinstance(obj, Path):
        return str(obj)
    if obj is None or isinstance(obj, str):
        return obj
    raise TypeError(f"cannot write {type(obj).__name__} to JSON")


def json_text(obj, digits: int | None = None) -> str:
    """Deterministic JSON: sorted keys, 2-space indent, ASCII, shortest round-trip floats
    (or ``digits`` significant digits), NaN/inf as null, numpy scalars and arrays as numbers."""
    return json.dumps(_jsonable(obj, digits), sort_keys=True, indent=2, ensure_ascii=True,
                      allow_nan=False) + "\n"


def write_json(path, obj, digits: int | None = None) -> None:
    """Write case.json / report.json / metrics.json atomically (see :func:`json_text`)."""
    text = json_text(obj, digits)
    with atomic_write(path) as fh:
        fh.write(text)


def read_json(path) -> dict:
    """Read a JSON object; syntax errors name the line."""
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except json.JSONDecodeError as err:
        raise InputError(f"is not valid JSON ({err.msg})", file=str(path), line=err.lineno) from None
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"cannot read JSON ({type(err).__name__}: {err})", file=str(path)) from None
    if not isinstance(data, dict):
        raise InputError(f"must hold a JSON object (got {type(data).__name__})", file=str(path), line=1)
    return data
