"""The code blocks of docs/api.md run, top to bottom, as one script."""

from __future__ import annotations

import re
from pathlib import Path

DOC = Path(__file__).resolve().parents[1] / "docs" / "api.md"


def blocks() -> list:
    return re.findall(r"```python\n(.*?)```", DOC.read_text(), flags=re.S)


def test_api_example_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code = blocks()
    assert len(code) >= 5
    namespace: dict = {"__name__": "docs_api"}
    for i, block in enumerate(code):
        exec(compile(block, f"docs/api.md block {i + 1}", "exec"), namespace)
    out = capsys.readouterr().out
    assert "RMSE" in out and "association accuracy" in out
    assert (tmp_path / "run" / "markers.csv").is_file()
    assert (tmp_path / "figs" / "report.html").stat().st_size > 50_000
