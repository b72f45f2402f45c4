"""Where a benchmark's numbers came from: the machine, its load, the code's commit, the date.

``gamodel bench --json`` stores this beside the rows, and docs/benchmarks.md quotes it, because
speed figures mean nothing without the machine and how busy it was.
"""

from __future__ import annotations

import datetime
import os
import platform
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CODE_PATHS = ("gamodel", "codegen", "generated")  # a change here can change a figure


def _cpu_name() -> str:
    """The CPU's model name (/proc/cpuinfo), else what platform knows."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            return next((ln.split(":", 1)[1].strip() for ln in fh if ln.startswith("model name")),
                        platform.processor() or platform.machine())
    except OSError:
        return platform.processor() or platform.machine()


def _cpuinfo() -> dict:
    """family / model of the CPU and whether it runs under a hypervisor (/proc/cpuinfo)."""
    keys = {"cpu family": "family", "model": "model"}
    out = {"family": "", "model": "", "virtual": False}
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for ln in fh:
                key, _, value = (x.strip() for x in ln.partition(":"))
                if key in keys and not out[keys[key]]:
                    out[keys[key]] = value
                out["virtual"] |= key == "flags" and "hypervisor" in value.split()
    except OSError:
        pass
    return out


def _caches() -> dict:
    """Cache sizes of the first CPU by level, e.g. {"L2": "1024K"} (Linux sysfs)."""
    out = {}
    for d in sorted(Path("/sys/devices/system/cpu/cpu0/cache").glob("index*")):
        try:
            level, kind = (d / "level").read_text().strip(), (d / "type").read_text().strip()
            size = (d / "size").read_text().strip()
        except OSError:
            continue
        if kind != "Instruction":
            out[f"L{level}"] = size
    return out


def _first_line(cmd: list) -> str:
    """The first line a command prints, or "" when it cannot run."""
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=10, cwd=REPO)
    except (OSError, subprocess.SubprocessError):
        return ""
    return out.stdout.strip().splitlines()[0] if out.returncode == 0 and out.stdout.strip() else ""


def load_average() -> list:
    """The 1, 5 and 15 minute load averages ([] where the OS has none)."""
    return [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else []


def machine() -> dict:
    """CPU, cores, OS, Python, numpy and the C compiler."""
    import numpy as np
    return {"cpu": _cpu_name(), **_cpuinfo(), "caches": _caches(), "cores": os.cpu_count(),
            "python": platform.python_version(),
            "numpy": np.__version__, "platform": platform.platform(),
            "compiler": _first_line(["cc", "--version"])}


def commit() -> dict:
    """The code's commit and whether its tracked code files differed from it."""
    dirty = _first_line(["git", "status", "--porcelain", "--untracked-files=no", "--", *CODE_PATHS])
    return {"commit": _first_line(["git", "rev-parse", "--short", "HEAD"]) or "unknown",
            "dirty": bool(dirty)}


def stamp() -> dict:
    """Machine, commit and the UTC date of a run (its load is recorded around each suite)."""
    now = datetime.datetime.now(datetime.timezone.utc)
    return {"machine": machine(), **commit(), "date": now.strftime("%Y-%m-%d")}
