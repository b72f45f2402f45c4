"""docs/benchmarks.md records a full run with its machine, in the columns gamodel bench prints."""

from __future__ import annotations

import re
from pathlib import Path

TEXT = (Path(__file__).resolve().parents[1] / "docs" / "benchmarks.md").read_text()


def test_machine_is_recorded():
    section = TEXT.split("## Machine", 1)[1].split("\n## ", 1)[0]
    for what in ("CPU", "Python / numpy", "C compiler"):
        assert f"| {what} |" in section


def test_tracking_table_has_the_command_columns():
    from gamodel.commands.bench import TRACK_COLUMNS
    from gamodel.bench.tracking import METHODS, MOTIONS
    header = next(ln for ln in TEXT.splitlines() if ln.startswith("| motion | method |"))
    assert [c.strip() for c in header.strip("|").split("|")][2:] == [c[0] for c in TRACK_COLUMNS]
    for motion in MOTIONS:
        for method in METHODS:
            assert re.search(rf"^\| {motion} \| {re.escape(method[0])} \| \d", TEXT, flags=re.M), (motion, method[0])


def test_codegen_table_present():
    assert "| H+J single call | ours C (cffi) |" in TEXT and "| op count | ours |" in TEXT
