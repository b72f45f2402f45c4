"""The getting-started guide's commands name files that exist when run from the repository
root (the shared data folder beside it; skipped where it is absent)."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"


def _assignments(text: str) -> dict:
    """NAME=value lines of the guide's bash blocks."""
    return dict(re.findall(r"^([A-Z0-9_]+)=(\S+)", text, flags=re.M))


def test_getting_started_c3d_example_names_a_file_from_the_repo_root():
    c3d = _assignments((ROOT / "docs" / "getting_started.md").read_text())["C3D"]
    assert c3d.startswith("../shared/data/"), c3d  # a path from the root, not a bare name
    if not SHARED.is_dir():
        pytest.skip("no shared data folder beside the repository")
    assert (ROOT / c3d).is_file(), c3d
