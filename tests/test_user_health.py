"""A poor fit is reported: the wrong model for the data tracks every frame with exit 0, so
report.json's ``health`` and a warning on stderr (also with --quiet) say that the model explains
the detections poorly; the right model gets no warning."""

import json

import pytest

from gamodel.cli import main


def simulate(tmp_path_factory, motion: str, duration: str = "1.5"):
    """A simulated take of ``motion`` (seed 1) in a fresh folder."""
    d = tmp_path_factory.mktemp(motion) / "take"
    argv = ["simulate", motion, "--duration", duration, "--seed", "1", "--out", str(d), "--quiet"]
    assert main(argv) == 0
    return d


@pytest.fixture(scope="module")
def golf(tmp_path_factory):
    """A golf swing of the two_arms model (the walking take's simulator, another motion)."""
    return simulate(tmp_path_factory, "golf")


def _track(take, model, out) -> int:
    return main(["track", "--model", model, "--calib", str(take / "calib.toml"), "--detections",
                 str(take / "detections.csv"), "--fps", "60", "--refit-span", "0", "--out",
                 str(out), "--quiet"])


def test_wrong_model_warns(golf, tmp_path, capsys):
    assert _track(golf, "two_legs", tmp_path / "run") == 0
    err = capsys.readouterr().err
    assert "gamodel track: warning:" in err and "may not match the data" in err
    health = json.loads((tmp_path / "run" / "report.json").read_text())["health"]
    assert health["assigned_fraction"] < 0.75 and health["warnings"]


def test_right_model_does_not_warn(golf, tmp_path, capsys):
    assert _track(golf, "two_arms", tmp_path / "run") == 0
    assert "warning" not in capsys.readouterr().err
    health = json.loads((tmp_path / "run" / "report.json").read_text())["health"]
    assert health["assigned_fraction"] > 0.95 and health["nis_median"] < 3
    assert health["warnings"] == [] and health["lost_fraction"] == 0.0
