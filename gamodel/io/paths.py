"""The paths a command names: the sha256 of an input it records, and its outputs checked for
writability before any work (so that a mistyped --out fails at once, not after the tracking)."""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

from gamodel.errors import InputError


def file_sha256(path) -> str:
    """Hex sha256 of a file's bytes (report.json's ``model_sha256``)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _existing_ancestor(path: Path) -> Path:
    """The nearest folder above ``path`` that exists (output_dir creates the ones between)."""
    parent = path.absolute().parent
    while not parent.exists():
        parent = parent.parent
    return parent


def _probe(folder: Path, path: Path) -> None:
    """Create and remove a temporary file in ``folder``: the only test that holds for root and
    for read-only mounts alike (os.access says yes to root everywhere)."""
    if not folder.is_dir():
        raise InputError(f"cannot write here ({folder} is not a folder)", file=str(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".gamodel-probe-", dir=folder)
    except OSError as err:
        raise InputError(f"cannot write here ({err.strerror or err})", file=str(path)) from None
    os.close(fd)
    os.unlink(tmp)


def check_output_dir(path, overwrite: bool = False) -> None:
    """InputError now, before any work, if gamodel.io.output_dir(path, overwrite) would refuse
    ``path`` at the end: a file in the way, a non-empty folder without ``overwrite``, a parent that
    cannot be created or written."""
    target = Path(path)
    refuse_existing(target, overwrite)
    _probe(_existing_ancestor(target), target)


def refuse_existing(target: Path, overwrite: bool) -> None:
    """InputError if a run folder may not go to ``target``: a file there, or a non-empty folder
    without ``overwrite``."""
    if target.exists() and not target.is_dir():
        raise InputError("output path exists and is not a folder", file=str(target))
    if target.is_dir() and any(target.iterdir()) and not overwrite:
        raise InputError(f"output folder {target} exists; use --overwrite")


def check_output_file(path, overwrite: bool = True) -> None:
    """InputError now if the file ``path`` could not be written at the end: a folder in the way,
    an existing file without ``overwrite``, a folder that does not exist or cannot be written."""
    target = Path(path)
    if target.is_dir():
        raise InputError("output path is a folder (expected a file)", file=str(target))
    if target.exists() and not overwrite:
        raise InputError("exists (use --overwrite to replace it)", file=str(target))
    parent = target.absolute().parent
    if not parent.exists():
        raise InputError(f"cannot write here (folder {parent} does not exist)", file=str(target))
    _probe(parent, target)
