"""Progress of the long steps on stderr (gamodel.io.progress, tqdm): the start-up, the first
pass, the refit and the final pass of ``gamodel track``, the demo's steps, a first-use code
generation and compilation; nothing with --quiet. ``GAMODEL_PROGRESS=1`` shows the bars
without a terminal (pytest captures stderr)."""

import re

import pytest
from test_cli_track import simulate_walk

from gamodel.cli import main
from gamodel.io import progress
from gamodel.kinematics.spec import standard_model_path


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    return simulate_walk(tmp_path_factory, "2")


def _track(take, out, *extra) -> int:
    return main(["track", "--model", "two_legs", "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60", "--out", str(out),
                 "--refit-span", "60", *extra])


def _bars(text: str) -> dict:
    """The last state of every bar on stderr (tqdm redraws a line with carriage returns)."""
    lines = [part for line in text.split("\n") for part in line.split("\r") if part.strip()]
    return {line.split(":")[0]: line for line in lines if ":" in line}


def test_track_shows_start_up_passes_and_refit_with_rate_and_eta(take, tmp_path, capsys,
                                                                   monkeypatch):
    monkeypatch.setenv("GAMODEL_PROGRESS", "1")
    assert _track(take, tmp_path / "run") == 0
    bars = _bars(capsys.readouterr().err)
    assert "start-up" in " ".join(bars)
    first, final = bars["first pass (frames 0-59)"], bars["final pass"]
    assert re.search(r"60/60 \[\d\d:\d\d<00:00, +[\d.]+frame/s\]", first), first
    assert re.search(r"120/120 \[\d\d:\d\d<00:00, +[\d.]+frame/s\]", final), final
    assert "elapsed" in bars["refitting the subject on the first pass's detections"]


def test_quiet_is_silent(take, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("GAMODEL_PROGRESS", "1")
    assert _track(take, tmp_path / "run", "--quiet") == 0
    assert capsys.readouterr() == ("", "")


def test_no_bars_without_a_terminal(take, tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("GAMODEL_PROGRESS", raising=False)
    assert _track(take, tmp_path / "run") == 0
    assert "frame/s]" not in capsys.readouterr().err


def test_simulate_shows_its_time(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("GAMODEL_PROGRESS", "1")
    assert main(["simulate", "walking", "--duration", "0.5", "--out", str(tmp_path / "t")]) == 0
    assert "elapsed" in _bars(capsys.readouterr().err)["simulating walking"]


def test_demo_shows_each_step(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("GAMODEL_PROGRESS", "1")
    assert main(["demo", "--duration", "1", "--out", str(tmp_path / "demo")]) == 0
    bars = _bars(capsys.readouterr().err)
    assert "elapsed" in bars["simulating 1 s of walking"]
    assert "60/60" in bars["tracking"] and "frame/s" in bars["tracking"]
    assert re.search(r"\d+/\d+ \[.*figure", bars["drawing figures"])


def test_first_use_generation_and_compilation_show_their_time(tmp_path, capsys, monkeypatch):
    from gamodel.runtime import loader
    monkeypatch.setenv("GAMODEL_PROGRESS", "1")
    monkeypatch.setenv("GAMODEL_CACHE", str(tmp_path / "cache"))
    progress.set_quiet(False)
    yaml = tmp_path / "mine.yaml"
    yaml.write_text(standard_model_path("leg").read_text() + "# a user's copy\n")
    loader.load(yaml).c
    bars = _bars(capsys.readouterr().err)
    assert "elapsed" in bars["generating mine (about 5 s, once; compiled next)"]
    # the C file is named after the model (leg), the YAML after the user's file
    assert any(k.startswith("compiling leg (about") and "once" in k for k in bars), bars
    loader.load(yaml).c  # cached: nothing to show
    assert capsys.readouterr().err == ""


def test_step_without_terminal_or_quiet_starts_no_thread(monkeypatch):
    monkeypatch.setenv("GAMODEL_PROGRESS", "1")
    progress.set_quiet(True)
    try:
        with progress.step("nothing to see") as s:
            assert s.thread is None and s.bar is None
    finally:
        progress.set_quiet(False)


def test_bars_in_a_notebook_kernel(take, tmp_path, capsys, monkeypatch):
    """A Jupyter kernel's stderr is no terminal, yet the cell shows it: bars are on there."""
    import sys
    import types
    monkeypatch.delenv("GAMODEL_PROGRESS", raising=False)
    monkeypatch.setitem(sys.modules, "ipykernel", types.ModuleType("ipykernel"))
    assert progress.in_notebook() and progress.enabled()
    assert _track(take, tmp_path / "run") == 0
    assert "frame/s]" in capsys.readouterr().err
