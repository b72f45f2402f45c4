"""gamodel bench combines the suites' rows into one table (suites replaced by fakes here; the
real suites are exercised by their own tests and by `gamodel bench --quick`)."""

from __future__ import annotations

import json
import sys
import types

import pytest

from gamodel.cli import main


@pytest.fixture
def fake_suites(monkeypatch):
    calls = []
    cg = types.ModuleType("gamodel.bench.codegen")
    cg.rows = lambda quick: calls.append(("codegen", quick)) or [
        {"section": "generation", "item": "two_legs", "ms": 512.0, "note": "C ops 5606"}]
    tr = types.ModuleType("gamodel.bench.tracking")

    def tracking_main(quick=False):
        calls.append(("tracking", quick))
        print("legacy text table")
        return {"rows": [{"section": "EKF", "item": "walking", "frames/s": 1234.5, "rmse mm": 2.1}]}
    tr.main = tracking_main
    monkeypatch.setitem(sys.modules, "gamodel.bench.codegen", cg)
    monkeypatch.setitem(sys.modules, "gamodel.bench.tracking", tr)
    return calls


def test_bench_combines_rows(fake_suites, tmp_path, capsys):
    out = tmp_path / "bench.json"
    assert main(["bench", "--quick", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert fake_suites == [("codegen", True), ("tracking", True)]
    header = next(ln for ln in text.splitlines() if ln.startswith("suite"))
    assert header.split() == ["suite", "section", "item", "ms", "frames/s", "rmse", "mm", "note"]
    assert "1234" in text and "512" in text and "legacy text table" in text and "machine:" in text
    doc = json.loads(out.read_text())
    assert [r["suite"] for r in doc["rows"]] == ["codegen", "tracking"] and doc["quick"] is True


def test_bench_only_one_suite(fake_suites, capsys):
    assert main(["bench", "--only", "tracking"]) == 0
    assert fake_suites == [("tracking", False)]


def test_bench_rejects_a_suite_without_rows(monkeypatch, capsys):
    bad = types.ModuleType("gamodel.bench.codegen")
    bad.rows = lambda quick: "not rows"
    monkeypatch.setitem(sys.modules, "gamodel.bench.codegen", bad)
    assert main(["bench", "--only", "codegen"]) == 2
    assert "returned str" in capsys.readouterr().err


def test_markdown_table():
    from gamodel.commands.bench import format_markdown
    md = format_markdown([{"suite": "a", "x": 1.23456, "note": "n"}, {"suite": "b", "y": None}])
    assert md.splitlines()[0] == "| suite | x | y | note |"
    assert md.splitlines()[2] == "| a | 1.235 | - | n |"


def test_tracking_suite_adapter(monkeypatch, capsys):
    """A suite exposing MOTIONS / METHODS / run_method / acceptance becomes table rows."""
    seen = []
    tr = types.ModuleType("gamodel.bench.tracking")
    tr.MOTIONS = ("walking",)
    tr.METHODS = (("EKF", {}, "full", False), ("NN+EKF", {}, "nn", False))

    def run_method(case, method):
        seen.append((case.n_frames, method[0]))
        if method[0] == "NN+EKF":
            return {"fps": 1500.0, "association_accuracy": 0.998, "rmse_mm": 2.5, "swaps": 0, "lost": 0}
        raise RuntimeError("filter diverged")
    tr.run_method = run_method
    tr.acceptance = lambda results: [f"{m}: {sorted(r)}" for m, r in results.items()]
    monkeypatch.setitem(sys.modules, "gamodel.bench.tracking", tr)
    assert main(["bench", "--quick", "--only", "tracking"]) == 0
    out = capsys.readouterr().out
    assert seen == [(180, "EKF"), (180, "NN+EKF")]  # 3 s at 60 fps in quick mode
    row = next(ln for ln in out.splitlines() if "NN+EKF" in ln and "walking" in ln)
    assert "99.8" in row and "1500" in row and "2.5" in row
    assert "walking: ['EKF', 'NN+EKF']" in out
    failed = next(ln for ln in out.splitlines() if "walking" in ln and "FAILED" in ln)
    assert "RuntimeError: filter diverged" in failed


def test_bench_realdata_runs_only_when_asked(monkeypatch, tmp_path, capsys, fake_suites):
    """The real-data suite is not in the default run (it needs ../shared/data and takes long);
    --only realdata runs it, and without the data it has no rows and says so."""
    from gamodel.bench import realdata
    monkeypatch.setattr(realdata, "SHARED", tmp_path / "absent")
    assert main(["bench", "--quick"]) == 0
    assert [s for s, _ in fake_suites] == ["codegen", "tracking"]
    capsys.readouterr()
    assert main(["bench", "--quick", "--only", "realdata"]) == 0
    assert "bench realdata: 0 rows" in capsys.readouterr().err


def test_bench_docs_without_the_json_is_a_one_line_error(monkeypatch, tmp_path, capsys):
    """gamodel bench --docs rewrites the docs from docs/data/*.json; a missing file exits 2."""
    from gamodel.bench import docs
    (tmp_path / "benchmarks.md").write_text("<!-- bench:tracking.table -->\n<!-- /bench -->\n")
    (tmp_path / "realdata.md").write_text("no generated section\n")
    monkeypatch.setattr(docs, "DOCS", tmp_path)
    assert main(["bench", "--docs"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "bench_tracking.json is missing" in err
