"""Run ezc3d on a C3D file in a child process with a memory and time limit.

Why a child: ezc3d is C++ and trusts the file, so a corrupt file can crash it (SIGSEGV), make it
allocate without bound, or loop. :mod:`gamodel.data.c3dcheck` refuses every such file we know
of before this runs, but a crash would still take the whole ``gamodel`` process down with no
message; in a child it becomes one line and exit 2. The cost is one interpreter start (about
0.3 s), small next to reading and rendering a take. The child writes the few arrays the reader
needs to an ``.npz`` (no pickles) that the parent loads.

Run as ``python -m gamodel.data.c3dread FILE.c3d OUT.npz``.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from gamodel.errors import InputError

MEMORY_BASE = 1 << 30  # bytes of address space for the interpreter, numpy and ezc3d themselves
MEMORY_PER_BYTE = 200  # ezc3d keeps every point as a C++ object: ~50x the file, with room to spare
MEMORY_CAP = 8 << 30
TIMEOUT_BASE, TIMEOUT_PER_MB = 30.0, 2.0  # seconds; ezc3d reads a 4 MB file in 0.15 s
POINT_KEYS = ("UNITS", "RATE", "Y_SCREEN")


def read_raw(path: Path) -> dict:
    """{points (4, N, T), residuals (N, T), labels, units, rate, y_screen, first_frame, frame_rate}
    of ``path`` as ezc3d reads it, or InputError when the reader fails, crashes or overruns."""
    size = path.stat().st_size
    limit = int(min(MEMORY_BASE + MEMORY_PER_BYTE * size, MEMORY_CAP))
    timeout = TIMEOUT_BASE + TIMEOUT_PER_MB * size / 1e6
    with tempfile.TemporaryDirectory(prefix="gamodel_c3d_") as tmp:
        out = Path(tmp) / "c3d.npz"
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", GAMODEL_C3D_MEMORY=str(limit))
        cmd = [sys.executable, "-m", "gamodel.data.c3dread", str(path), str(out)]
        try:
            res = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env, check=False)
        except subprocess.TimeoutExpired:
            raise _fail(path, f"the reader took more than {timeout:.0f} s") from None
        if res.returncode:
            raise _fail(path, _why(res, limit))
        with np.load(out, allow_pickle=False) as npz:
            return {k: npz[k] for k in npz.files}


def _fail(path: Path, why: str) -> InputError:
    return InputError(f"cannot read C3D ({why})", file=str(path))


def _why(res: subprocess.CompletedProcess, limit: int) -> str:
    """What the child's exit says: its one-line error, the signal, or running out of memory."""
    last = (res.stderr.strip().splitlines() or [""])[-1]
    if "MemoryError" in last or "bad_alloc" in res.stderr:
        return f"it needs more than {limit / 2**30:.1f} GB of memory; is the file corrupt?"
    if res.returncode < 0:
        name = signal.Signals(-res.returncode).name if -res.returncode in signal.valid_signals() else "?"
        return f"ezc3d crashed with {name}; the file is corrupt"
    return last[:300] or f"the reader exited with status {res.returncode}"


def _child(src: str, out: str) -> int:
    """In the child: limit the address space, read with ezc3d, save the arrays."""
    import resource

    limit = int(os.environ.get("GAMODEL_C3D_MEMORY", MEMORY_CAP))
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    import ezc3d

    try:
        arrays = _arrays(ezc3d.c3d(src))
    except MemoryError:
        print("MemoryError", file=sys.stderr)
        return 3
    except Exception as err:  # ezc3d raises bare RuntimeError / IOError subclasses
        print(" ".join(f"{type(err).__name__}: {err}".split()), file=sys.stderr)
        return 3
    np.savez(out, **arrays)
    return 0


def _arrays(c3d) -> dict:
    point, header = c3d["parameters"]["POINT"], c3d["header"]["points"]
    labels = []
    for key in ["LABELS"] + [f"LABELS{i}" for i in range(2, 100)]:
        if key not in point:
            break
        labels += [str(s) for s in point[key]["value"]]
    arrays = {"points": np.asarray(c3d["data"]["points"], dtype=float),
              "residuals": np.asarray(c3d["data"]["meta_points"]["residuals"], dtype=float)[0],
              "labels": np.array(labels, dtype=str),
              "first_frame": np.array(int(header["first_frame"])),
              "frame_rate": np.array(float(header["frame_rate"]))}
    for key in POINT_KEYS:
        values = list(point[key]["value"]) if key in point else []
        arrays[key.lower()] = np.array(values, dtype=float if key == "RATE" else str)
    return arrays


if __name__ == "__main__":
    sys.exit(_child(sys.argv[1], sys.argv[2]))
