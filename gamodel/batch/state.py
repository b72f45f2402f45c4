"""Resuming a batch: each job's key (a hash of its command, options and input files' bytes, and
of the key of the job it needs), stored with its summary row in ``DIR/.batch/<name>.json`` once
it succeeded. A job whose output exists and whose stored key matches is skipped.

The key lives outside the run folder so that the folder stays exactly what ``gamodel track``
writes.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

STATE = ".batch"


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _version() -> str:
    """gamodel's installed version: a new release redoes every trial."""
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("gamodel")
    except PackageNotFoundError:
        return "unknown"


def job_key(job, keys: dict) -> str:
    """The job's resume key; ``keys`` holds those of the jobs before it (the one it needs)."""
    doc = {"command": job.command, "argv": list(job.argv), "version": _version(),
           "inputs": [[str(p), _sha256(p)] for p in job.inputs],
           "needs": [keys.get(n) for n in job.needs]}
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


def state_path(out: Path, job) -> Path:
    return Path(out) / STATE / f"{job.name}.json"


def stored_row(out: Path, job, key: str) -> dict | None:
    """The summary row of an earlier success of this very job, else None."""
    path = state_path(out, job)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if doc.get("key") != key or doc.get("row", {}).get("status") != "ok":
        return None
    return doc["row"] if job.output_whole() else None


def save(out: Path, job, key: str, row: dict) -> None:
    """Record a finished job (a failure too, for the record: only an ``ok`` row is skipped)."""
    from gamodel.io import write_json
    path = state_path(out, job)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json(path, {"key": key, "row": row})


def plan(jobs: list, out: Path, force: bool) -> tuple[dict, list, dict]:
    """(key by job name, the jobs to run, the stored rows of those skipped)."""
    keys, todo, done = {}, [], {}
    for job in jobs:
        keys[job.name] = job_key(job, keys)
        redo = force or any(n in {j.name for j in todo} for n in job.needs)
        row = None if redo else stored_row(out, job, keys[job.name])
        if row is None:
            todo.append(job)
        else:
            done[job.name] = {**row, "resumed": True}
    return keys, todo, done
