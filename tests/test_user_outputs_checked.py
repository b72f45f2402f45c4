"""Every command refuses an output path it could not write BEFORE any work: the step that would
do the work is replaced by one that fails the test, and the command must still exit 2 with one
line naming the path (an --out under a regular file, which even root cannot write)."""

import pytest

from gamodel.cli import main


def _boom(*args, **kwargs):
    raise AssertionError("the command started working before checking its output path")


@pytest.fixture
def inputs(tmp_path):
    """Empty input files (never read: the output check comes first) and a file in the way."""
    for name in ("calib.toml", "detections.csv", "take.c3d", "subject.yaml"):
        (tmp_path / name).write_text("")
    (tmp_path / "est").mkdir()
    (tmp_path / "est" / "markers.csv").write_text("")
    (tmp_path / "blocker").write_text("a file, not a folder")
    return tmp_path


def _cases(d):
    """(argv, the module attribute that does the work) per command."""
    bad = str(d / "blocker" / "out")
    return {
        "track": (["track", "--model", "two_legs", "--calib", str(d / "calib.toml"),
                   "--detections", str(d / "detections.csv"), "--fps", "60", "--out", bad],
                  "gamodel.runtime.loader.load"),
        "plot": (["plot", str(d / "est"), "--out", bad], "gamodel.evaluation.plots.load_run"),
        "demo": (["demo", "--out", bad], "gamodel.data.sim.detections.simulate_case"),
        "simulate": (["simulate", "walking", "--out", bad], "gamodel.commands.simulate.case_from_args"),
        "render": (["render", str(d / "take.c3d"), "--markers", "two_legs", "--ring", "3",
                    "--out", bad], "gamodel.data.render.load_recording"),
        "fit-model": (["fit-model", "--model", "two_legs", "--c3d", str(d / "take.c3d"),
                       "--out", bad + ".yaml"], "gamodel.kinematics.parse.load_model"),
        "evaluate": (["evaluate", "--truth", str(d), "--est", str(d / "est"), "--out",
                      bad + ".json"], "gamodel.evaluation.evaluate.evaluate"),
    }


@pytest.mark.parametrize("command", ["track", "plot", "demo", "simulate", "render", "fit-model",
                                     "evaluate"])
def test_unwritable_output_fails_before_any_work(inputs, command, monkeypatch, capsys):
    argv, work = _cases(inputs)[command]
    monkeypatch.setattr(work, _boom)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "blocker" in err and "cannot write" in err, err


@pytest.mark.parametrize("command", ["track", "demo", "simulate", "render", "plot"])
def test_existing_output_folder_fails_before_any_work(inputs, command, monkeypatch, capsys):
    argv, work = _cases(inputs)[command]
    full = inputs / "full"
    full.mkdir()
    (full / "old.txt").write_text("a previous run")
    argv[argv.index("--out") + 1] = str(full)
    monkeypatch.setattr(work, _boom)
    assert main(argv) == 2
    assert "exists; use --overwrite" in capsys.readouterr().err


def test_fit_model_existing_file_needs_overwrite(inputs, monkeypatch, capsys):
    argv, work = _cases(inputs)["fit-model"]
    argv[-1] = str(inputs / "subject.yaml")
    monkeypatch.setattr(work, _boom)
    assert main(argv) == 2
    assert "use --overwrite" in capsys.readouterr().err
