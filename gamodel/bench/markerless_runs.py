"""The markerless benchmark's runs: gamodel's keypoint tracker (through its command) and
Pose2Sim (gamodel.bench.pose2sim_ref) on the same OpenPose JSON folders and calibration, each
returned as 3D keypoints (T, K, 3) in the calibration's world over one list of names, NaN where
the method gave nothing (for gamodel also the frames its report flags ``lost``)."""

from __future__ import annotations

import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gamodel.bench import pose2sim_ref

GAMODEL_TIMEOUT_S = 3600


@dataclass(frozen=True, eq=False)
class Estimate:
    """One method's 3D keypoints (T, K, 3) over ``names``, or why it has none (``note``)."""

    method: str
    X: np.ndarray | None
    note: str = ""
    seconds: float | None = None


def _place(names_have, X, names, T: int) -> np.ndarray:
    """(T, len(names), 3) from X (t, k, 3) over ``names_have`` (missing names / frames NaN)."""
    out = np.full((T, len(names), 3), np.nan)
    t = min(T, len(X))
    for i, n in enumerate(names):
        if n in names_have:
            out[:t, i] = X[:t, list(names_have).index(n)]
    return out


def subset_folder(json_dirs, calib: Path, cameras, root: Path) -> tuple[list[Path], Path]:
    """Links to the JSON folders of ``cameras`` (indices into json_dirs, which follow the
    calibration's camera order) and a calibration of only those cameras, in ``root``."""
    from gamodel.io.safeload import read_toml
    tables = [k for k in read_toml(calib, "calibration")[1] if k != "metadata"]
    (root / "json").mkdir(parents=True)
    dirs = []
    for i in cameras:
        link = root / "json" / Path(json_dirs[i]).name
        link.symlink_to(Path(json_dirs[i]).resolve())
        dirs.append(link)
    pose2sim_ref.subset_calibration(calib, [tables[i] for i in cameras], root / "calib.toml")
    return dirs, root / "calib.toml"


def pose2sim(json_dirs, calib: Path, fps: float, names, T: int) -> tuple[Estimate, Estimate]:
    """(filtered, triangulated) Pose2Sim estimates, or two rows saying why there are none."""
    import time
    if not pose2sim_ref.available():
        none = "not run: pose2sim not installed"
        return Estimate("Pose2Sim", None, none), Estimate("Pose2Sim unfiltered", None, none)
    t0 = time.perf_counter()
    r = pose2sim_ref.run(json_dirs, calib, fps)
    s = time.perf_counter() - t0
    return (Estimate("Pose2Sim", _place(r.names, r.filtered, names, T), seconds=s),
            Estimate("Pose2Sim unfiltered", _place(r.names, r.triangulated, names, T), seconds=s))


def gamodel(json_root: Path, calib: Path, fps: float, names, T: int,
            smooth: bool = False) -> Estimate:
    """``gamodel track --keypoints json_root --layout body_25b`` (with ``--smooth``: the RTS
    smoother, offline as Pose2Sim's zero-phase filter is) in a child process; its markers.csv
    (frames flagged lost blanked), or a row saying why it did not run."""
    import time
    method = "gamodel --smooth" if smooth else "gamodel"
    with tempfile.TemporaryDirectory(prefix="markerless_gamodel_") as tmp:
        out = Path(tmp) / "run"
        cmd = [sys.executable, "-c", "import sys; from gamodel.cli import main; sys.exit(main())",
               "track", "--keypoints", str(json_root), "--layout", "body_25b", "--calib",
               str(calib), "--fps", str(fps), "--out", str(out), "--quiet"]
        cmd += ["--smooth"] if smooth else []
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=GAMODEL_TIMEOUT_S,
                              check=False)
        s = time.perf_counter() - t0
        if proc.returncode != 0 or not (out / "markers.csv").is_file():
            return Estimate(method, None, _why(proc.stderr))
        return Estimate(method, _markers(out / "markers.csv", names, T), seconds=s)


def _why(stderr: str) -> str:
    """The note of a gamodel run that failed: 'core not landed' when track has no --keypoints."""
    last = (stderr.strip().splitlines() or ["no output"])[-1][:160]
    if "--keypoints" in stderr and ("unrecognized" in stderr or "invalid choice" in stderr):
        return "not run: core not landed (gamodel track has no --keypoints)"
    return f"FAILED: {last}"


def _markers(path: Path, names, T: int) -> np.ndarray:
    """markers.csv -> (T, K, 3), frames whose health column says lost blanked."""
    import pandas as pd

    from gamodel.io.tables import read_markers
    m = read_markers(path)
    X = np.full((T, len(names), 3), np.nan)
    keep = m.frames < T
    X[m.frames[keep]] = _place(m.names, m.xyz, names, len(m.frames))[keep]
    df = pd.read_csv(path)
    if "health" in df.columns:
        lost = df.loc[df["health"].astype(str) == "lost", "frame"].unique()
        X[lost[lost < T]] = np.nan
    return X
