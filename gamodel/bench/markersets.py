"""Benchmark suite ``markersets``: every shipped marker-set model fitted to every shared recording
that uses it, through ``gamodel fit-model`` as a user runs it, and which model the label matching
picks for each recording.

A row per (model, recording): the frames fitted (fit-model's subsample), the RMS and max marker
residual (mm), whether the RMS meets :data:`TARGET_MM`, the worst marker, how many parameters the
data left to the prior, the model that ``fit-model`` without ``--model`` picks for the recording
and the seconds the fit took. A row that misses the target is kept and says so. Needs
../shared/data (no rows without it). ``gamodel bench --only markersets --json
docs/data/bench_markersets.json`` writes what docs/models.md's table is rendered from.
"""

from __future__ import annotations

import json
import re
import sys
import tempfile
import time
from pathlib import Path

from gamodel.errors import InputError

SHARED = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "mocap"
TARGET_MM = 6.0  # fit RMS on skin markers (issue 17)
DOCS = Path(__file__).resolve().parents[2] / "docs" / "models.md"
GUIDE = "guide:"  # a model of CASES that is a YAML block of DOCS (its name: line), not shipped
# (model, recording, frame range A:B or "" for the whole take, why that range)
CASES = (
    ("bts_davis_lower", "BTS_gait_walk.c3d", "360:600", ("the window where the walkway's cameras "
     "saw the subject")),
    ("plugin_gait_lower", "ktk_tennis_serve.c3d", "", ""),
    ("plugin_gait_full", "ktk_tennis_serve.c3d", "", ""),
    ("hdm05_lower", "HDM05_mm_01-02_03_locomotion.c3d", "", ""),
    ("hdm05_full", "HDM05_mm_01-02_03_locomotion.c3d", "", ""),
    ("hdm05_full", "HDM05_bd_05-01_01_standing_arms.c3d", "", ""),
    ("hdm05_lower", "CMU_135_02_karate.c3d", "", ""),
    ("hdm05_full", "CMU_135_02_karate.c3d", "", ""),
    ("cluster_lower", "c3dorg_Sample01_Eb015pi_walk.c3d", "", ""),
    ("vicon_upper_limb", "ezc3d_Vicon_upperlimb.c3d", "", ""),
    (f"{GUIDE}trunk_arms", "HDM05_bd_05-01_01_standing_arms.c3d", "", ("the guide's worked "
     "example (docs/models.md), fitted as written there")),
)
COLUMNS = ("model", "recording", "frames", "RMS mm", "max mm", "target met", "worst marker",
           "prior only", "picked for it", "s")


def picked(recording: Path) -> str:
    """The shipped model ``fit-model`` without ``--model`` picks for the recording."""
    from gamodel.data.render import load_recording
    from gamodel.kinematics.labels import best_model
    return best_model(load_recording(recording)[0], str(recording))[0]


def guide_yaml(name: str) -> str:
    """The text of the YAML block of docs/models.md whose ``name:`` is ``name``."""
    for block in re.findall(r"```yaml\n(.*?)```", DOCS.read_text(), flags=re.DOTALL):
        if re.match(rf"name: {re.escape(name)}\s*$", block, flags=re.MULTILINE):
            return block
    raise InputError(f"{DOCS}: no ```yaml block with name: {name}")


def fit_case(model: str, recording: Path, frames: str, quick: bool) -> dict:
    """One fit-model run (its --json report) and its wall time in s."""
    from gamodel.cli import main
    with tempfile.TemporaryDirectory() as tmp:
        out, js = Path(tmp) / "subject.yaml", Path(tmp) / "fit.json"
        if model.startswith(GUIDE):
            model = str(Path(tmp) / f"{model[len(GUIDE):]}.yaml")
            Path(model).write_text(guide_yaml(Path(model).stem))
        argv = ["fit-model", "--model", model, "--c3d", str(recording), "--out", str(out),
                "--json", str(js), "--quiet", *(["--frames", frames] if frames else []),
                *(["--max-frames", "12", "--passes", "1"] if quick else [])]
        t0 = time.perf_counter()
        if main(argv) != 0:
            raise RuntimeError(f"fit-model failed on {recording.name}")
        report = json.loads(js.read_text())
    return {**report, "seconds": time.perf_counter() - t0}


def row(model: str, name: str, frames: str, quick: bool) -> dict:
    """The table row of one (model, recording)."""
    rec = SHARED / name
    r = fit_case(model, rec, frames, quick)
    per = {k: v for k, v in r["per_marker_mm"].items() if v is not None}
    worst = max(per, key=per.get)
    model = f"{model[len(GUIDE):]} (guide)" if model.startswith(GUIDE) else model
    return {"model": model, "recording": name, "window": frames or "all",
            "frames": r["frames"], "RMS mm": r["rms_mm"], "max mm": r["max_mm"],
            "target met": "yes" if r["rms_mm"] <= TARGET_MM else "NO",
            "worst marker": f"{worst} {per[worst]:.1f}",
            "prior only": sum(p["status"] == "prior" for p in r["params"]),
            "picked for it": picked(rec), "s": round(r["seconds"], 1)}


def rows(quick: bool = False) -> list:
    """A row per case of :data:`CASES` (none without the shared recordings)."""
    if not SHARED.is_dir():
        print(f"bench markersets: {SHARED} absent: no rows", file=sys.stderr)
        return []
    out = []
    for model, name, frames, _ in CASES:
        out.append(row(model, name, frames, quick))
        print(f"bench markersets: {model} on {name}: {out[-1]['RMS mm']} mm", file=sys.stderr,
              flush=True)
    return out


def table(data) -> str:
    """The docs table (gamodel.bench.docs generator ``markersets.table``) from the JSON."""
    from gamodel.bench.table import format_markdown
    return format_markdown(data.rows("markersets"), list(COLUMNS))
