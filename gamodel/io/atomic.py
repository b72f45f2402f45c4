"""Atomic output: files renamed into place, run folders built beside their target."""

from __future__ import annotations

import ctypes
import os
import shutil
import tempfile
from contextlib import contextmanager, suppress
from glob import escape as glob_escape
from pathlib import Path

from gamodel.errors import InputError
from gamodel.io.paths import refuse_existing


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _temp_beside(path: Path, suffix: str) -> tuple[int, str]:
    """(fd, name) of a new temporary file in ``path``'s folder, or a one-line InputError."""
    try:
        return tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=path.parent)
    except OSError as err:
        raise InputError(f"cannot write here ({err.strerror or err})", file=str(path)) from None


@contextmanager
def _renamed_onto(tmp: str, path: Path):
    """Run the body; then give ``tmp`` the usual permissions and rename it onto ``path``; on any
    exception (KeyboardInterrupt included) remove ``tmp``."""
    try:
        yield
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        with suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextmanager
def atomic_write(path, mode: str = "w", encoding: str = "utf-8", newline: str | None = None):
    """Open a temporary file beside ``path`` for writing; on success fsync it and rename it onto
    ``path`` (atomic on POSIX), on any exception (KeyboardInterrupt included) remove it."""
    if mode not in ("w", "wt", "wb"):
        raise ValueError(f"atomic_write mode must be 'w' or 'wb' (got {mode!r})")
    path = Path(path)
    fd, tmp = _temp_beside(path, ".tmp")
    binary = "b" in mode
    with _renamed_onto(tmp, path):
        with os.fdopen(fd, mode, encoding=None if binary else encoding,
                       newline=None if binary else newline) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())


@contextmanager
def atomic_path(path, suffix: str = ""):
    """Yield a temporary path beside ``path`` for libraries that write by file name (ezc3d);
    on success it is fsynced and renamed onto ``path``, on any exception removed."""
    path = Path(path)
    fd, tmp = _temp_beside(path, suffix or path.suffix)
    os.close(fd)
    with _renamed_onto(tmp, path):
        yield Path(tmp)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths with Linux renameat2(RENAME_EXCHANGE); False if unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    return fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


def _install(tmp: Path, target: Path, overwrite: bool) -> None:
    """Move the finished folder ``tmp`` onto ``target``, replacing an old one only if allowed."""
    if not target.exists() or (target.is_dir() and not any(target.iterdir())):
        os.replace(tmp, target)  # replaces an empty folder; fails if one appeared meanwhile
        return
    if not overwrite:
        raise InputError(f"output folder {target} exists; use --overwrite")
    if _exchange(tmp, target):
        _remove(tmp)  # tmp now holds the old run (or the old symlink: its target is left alone)
        return
    old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-{os.getpid()}-", dir=target.parent))
    os.replace(target, old / "run")
    try:
        os.replace(tmp, target)
    except BaseException:
        os.replace(old / "run", target)  # put the previous run back
        raise
    finally:
        shutil.rmtree(old, ignore_errors=True)


def _remove(path: Path) -> None:
    """Remove a folder, or a symlink without following it (rmtree refuses symlinks)."""
    if path.is_symlink():
        path.unlink()
    else:
        shutil.rmtree(path)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:
        return True  # exists, owned by someone else
    return True


def _remove_stale(target: Path) -> None:
    """Remove hidden siblings left by runs of ``target`` whose process died (kill -9)."""
    for kind in ("tmp", "old"):
        for p in target.parent.glob(f".{glob_escape(target.name)}.{kind}-*-*"):
            pid = p.name[len(target.name) + len(kind) + 3:].split("-", 1)[0]
            if pid.isdigit() and int(pid) != os.getpid() and not _pid_alive(int(pid)):
                shutil.rmtree(p, ignore_errors=True)


@contextmanager
def output_dir(path, overwrite: bool = False):
    """Build a run folder as a hidden temporary sibling of ``path`` and yield it (a Path).

    On success the folder is renamed into place (an existing run is replaced only with
    ``overwrite`` and only now); on any exception, KeyboardInterrupt included, the temporary
    folder is removed and ``path`` is left as it was. The temporary name carries the process id,
    so a later run removes what a killed one left (``.NAME.tmp-PID-XXXX``).
    """
    target = Path(path)
    refuse_existing(target, overwrite)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        _remove_stale(target)
        tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.tmp-{os.getpid()}-", dir=target.parent))
    except OSError as err:
        raise InputError(f"cannot create output folder ({err.strerror or err})", file=str(target)) from None
    try:
        os.chmod(tmp, 0o777 & ~_umask())
        yield tmp
        _install(tmp, target, overwrite)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
