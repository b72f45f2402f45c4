"""Pose2Sim as the markerless benchmark's reference: its own person association, triangulation
and filtering on the same OpenPose JSON and calibration the tracker gets.

Nothing of Pose2Sim is copied here: the installed ``pose2sim`` package (``pip install --no-deps
pose2sim`` plus rtoml, anytree, c3d, statsmodels, filterpy, which its triangulation and filtering
import) runs in a child process on a temporary Pose2Sim project (Config.toml = the package's own
Demo_SinglePerson/Config.toml, with :data:`OVERRIDES`; calibration/; pose/<camera>_json links to
the JSON folders), and its TRC output is read back with Pose2Sim's own reader. The child keeps
Pose2Sim's logging and plotting setup out of this process.

Settings: Pose2Sim's defaults except where noted in :data:`OVERRIDES`: no figures or C3D files,
and gaps longer than its interpolation limit (20 frames) left as NaN instead of "last value", so
that a joint Pose2Sim could not triangulate counts as missing, not as a frozen stale position.

Pose2Sim writes its TRC Y-up by the column permutation (X, Y, Z)_trc = (y, z, x)_world
(Pose2Sim.common.zup2yup); :func:`run` undoes it, so the result is in the calibration's world.
"""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

OVERRIDES = {
    "triangulation": {"fill_large_gaps_with": "nan", "make_c3d": False,
                      "show_interp_indices": False},
    "filtering": {"display_figures": False, "save_filt_plots": False, "make_c3d": False},
}
TIMEOUT_S = 1800
_CHILD = """
import json, sys
import numpy as np
from pathlib import Path
from Pose2Sim import Pose2Sim
from Pose2Sim.common import read_trc
cfg = json.loads(sys.argv[1])
Pose2Sim.personAssociation(cfg)
Pose2Sim.triangulation(cfg)
Pose2Sim.filtering(cfg)
out = {}
for trc in sorted(Path(cfg["project"]["project_dir"], "pose-3d").glob("*.trc")):
    data, frames, _, names, _ = read_trc(trc)
    key = "filtered" if "_filt_" in trc.name else "triangulated"
    out[key] = data.to_numpy(float).reshape(len(data), len(names), 3)
    out[key + "_frames"] = frames.to_numpy(int)
    out["names"] = np.array(names)
np.savez(sys.argv[2], **out)
"""


def available() -> bool:
    """True where the pose2sim package (and what its triangulation and filtering import) is
    installed."""
    return all(importlib.util.find_spec(m) is not None
               for m in ("Pose2Sim", "rtoml", "anytree", "c3d", "statsmodels", "filterpy"))


def version() -> str:
    from importlib.metadata import version as v
    return v("pose2sim")


@dataclass(frozen=True, eq=False)
class Pose2SimRun:
    """Pose2Sim's 3D keypoints in the calibration's world (Z up, metres) per input frame 0 .. T-1,
    NaN where it has none (pose2sim 0.10.49's filter_all ends its range one frame early, so the
    filtered take has no last frame): names (K,),
    filtered (T, K, 3) (its final output), triangulated (T, K, 3) (before filtering); log: the
    tail of its output."""

    names: tuple
    filtered: np.ndarray
    triangulated: np.ndarray
    log: str


def from_trc_axes(Q: np.ndarray) -> np.ndarray:
    """Pose2Sim TRC coordinates (..., 3) -> the calibration world: x = Z, y = X, z = Y."""
    Q = np.asarray(Q, float)
    return np.stack([Q[..., 2], Q[..., 0], Q[..., 1]], axis=-1)


def subset_calibration(calib: Path, cameras, out: Path) -> None:
    """Write the calibration TOML with only ``cameras`` (table names, in that order)."""
    import tomli_w

    from gamodel.io.safeload import read_toml
    doc = read_toml(calib, "calibration")[1]
    missing = [c for c in cameras if c not in doc]
    if missing:
        raise ValueError(f"{calib}: no camera table {missing} (tables: {list(doc)})")
    keep = {c: doc[c] for c in cameras}
    if "metadata" in doc:
        keep["metadata"] = doc["metadata"]
    out.write_text(tomli_w.dumps(keep))


def _project(root: Path, json_dirs, calib: Path, cameras) -> Path:
    """The temporary Pose2Sim project: Config.toml, calibration/, pose/<name>_json links."""
    import Pose2Sim
    proj = root / "trial"
    (proj / "calibration").mkdir(parents=True)
    (proj / "pose").mkdir()
    shutil.copy(Path(Pose2Sim.__file__).parent / "Demo_SinglePerson" / "Config.toml", proj)
    if cameras is None:
        shutil.copy(calib, proj / "calibration" / "Calib.toml")
    else:
        subset_calibration(calib, cameras, proj / "calibration" / "Calib.toml")
    for i, d in enumerate(json_dirs):
        # Pose2Sim pairs folders with calibration tables by the folders' last number, in order
        (proj / "pose" / f"cam{i + 1:02d}_json").symlink_to(Path(d).resolve())
    return proj


def config(proj: Path, fps: float, pose_model: str) -> dict:
    """The configuration dictionary Pose2Sim merges over the project's Config.toml."""
    cfg = {"project": {"project_dir": str(proj), "frame_rate": float(fps), "multi_person": False,
                       "frame_range": "all"},
           "pose": {"pose_model": pose_model}}
    return {**cfg, **json.loads(json.dumps(OVERRIDES))}


def run(json_dirs, calib, fps: float, pose_model: str = "BODY_25B", cameras=None) -> Pose2SimRun:
    """Pose2Sim's person association, triangulation and filtering on OpenPose JSON folders (one
    per camera, in the calibration's camera order, or in the order of ``cameras``: the table
    names of the calibration to keep); raises RuntimeError with Pose2Sim's last lines if it fails."""
    with tempfile.TemporaryDirectory(prefix="pose2sim_ref_") as tmp:
        proj = _project(Path(tmp), json_dirs, Path(calib), cameras)
        out = Path(tmp) / "out.npz"
        proc = subprocess.run([sys.executable, "-c", _CHILD, json.dumps(config(proj, fps, pose_model)),
                               str(out)], capture_output=True, text=True, timeout=TIMEOUT_S,
                              check=False)
        log = (proc.stdout + proc.stderr)[-4000:]
        if proc.returncode != 0 or not out.is_file():
            raise RuntimeError(f"Pose2Sim failed (exit {proc.returncode}): {log[-800:]}")
        z = np.load(out)
        T = int(z["triangulated_frames"].max()) + 1
        return Pose2SimRun(tuple(str(n) for n in z["names"]), _by_frame(z, "filtered", T),
                           _by_frame(z, "triangulated", T), log)


def _by_frame(z, key: str, T: int) -> np.ndarray:
    """(T, K, 3) world coordinates of a TRC's rows placed at their frame numbers."""
    full = np.full((T,) + z[key].shape[1:], np.nan)
    full[z[key + "_frames"]] = from_trc_axes(z[key])
    return full
