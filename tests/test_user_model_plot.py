"""``gamodel plot`` of a run tracked with a user's model: report.json records the model file and
its sha256, plot draws with that file (never the packaged model of the same name), and asks for
--model when the file changed or vanished."""

import json

import pytest

from gamodel import io
from gamodel.cli import main
from gamodel.kinematics.spec import standard_model_path


@pytest.fixture(scope="module")
def user_run(tmp_path_factory):
    """A take tracked with subject.yaml: the packaged two_legs with l_toe renamed, its name
    still ``two_legs`` (as a fitted subject.yaml keeps its model's name)."""
    d = tmp_path_factory.mktemp("user")
    mp = pytest.MonkeyPatch()
    mp.setenv("GAMODEL_CACHE", str(d / "cache"))
    take = d / "take"
    assert main(["simulate", "walking", "--duration", "0.5", "--seed", "2", "--out", str(take),
                 "--quiet"]) == 0
    text = standard_model_path("two_legs").read_text()
    (d / "subject.yaml").write_text(text.replace("{name: l_toe,", "{name: l_toe_user,"))
    assert main(["track", "--model", str(d / "subject.yaml"), "--calib", str(take / "calib.toml"),
                 "--detections", str(take / "detections.csv"), "--fps", "60",
                 "--init-state", str(take / "truth_state.csv"), "--out", str(d / "run"),
                 "--quiet"]) == 0
    yield d
    mp.undo()


def test_report_records_the_model_file_and_its_sha256(user_run):
    rep = json.loads((user_run / "run" / "report.json").read_text())
    assert rep["model"] == "two_legs"
    assert rep["model_file"] == str((user_run / "subject.yaml").resolve())
    assert rep["model_sha256"] == io.file_sha256(user_run / "subject.yaml")


def test_packaged_model_name_records_the_packaged_yaml(tmp_path):
    from gamodel.commands.track import model_source
    src = model_source("two_legs")
    assert src["model_file"] == str(standard_model_path("two_legs").resolve())
    assert src["model_sha256"] == io.file_sha256(standard_model_path("two_legs"))
    assert model_source(str(tmp_path / "nothing.yaml")) == {}


def test_plot_draws_with_the_users_file_not_the_packaged_model(user_run, capsys):
    from gamodel.evaluation.plots import load_run
    data = load_run(user_run / "run")
    assert "l_toe_user" in data.marker_names
    assert data.module.SOURCE_SHA256 == io.file_sha256(user_run / "subject.yaml")
    out = user_run / "figures"
    assert main(["plot", str(user_run / "run"), "--out", str(out), "--no-report", "--quiet"]) == 0
    assert (out / "stick_figure.png").is_file()


def test_changed_model_file_asks_for_model_and_model_flag_draws(user_run, capsys, tmp_path):
    moved = tmp_path / "subject_moved.yaml"
    moved.write_text((user_run / "subject.yaml").read_text())
    (user_run / "subject.yaml").rename(tmp_path / "gone.yaml")
    try:
        assert main(["plot", str(user_run / "run"), "--out", str(tmp_path / "f1"), "--quiet"]) == 2
        err = capsys.readouterr().err
        assert "no longer exists" in err and "--model" in err and len(err.splitlines()) == 1
        assert not (tmp_path / "f1").exists()
        assert main(["plot", str(user_run / "run"), "--model", str(moved), "--no-report",
                     "--out", str(tmp_path / "f2"), "--quiet"]) == 0
        assert (tmp_path / "f2" / "markers_xyz.png").is_file()
    finally:
        (tmp_path / "gone.yaml").rename(user_run / "subject.yaml")


def test_model_flag_with_another_model_warns(user_run, capsys, tmp_path):
    edited = tmp_path / "edited.yaml"
    edited.write_text((user_run / "subject.yaml").read_text() + "# edited\n")
    assert main(["plot", str(user_run / "run"), "--model", str(edited), "--no-report",
                 "--out", str(tmp_path / "f")]) == 0
    assert "differs from the model the run was tracked with" in capsys.readouterr().err
