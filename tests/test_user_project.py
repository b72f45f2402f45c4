"""Project files (gamodel.toml) at the session, participant and trial levels: each level
overrides the one above, the flags override them all, relative paths are the file's; a key that
is no flag is a one-line error; ``gamodel init`` writes a commented, loadable one."""

import json
import tomllib

import pytest
from test_cli_track import simulate_walk

from gamodel.cli import main


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    return simulate_walk(tmp_path_factory, "1")


@pytest.fixture
def trial(tmp_path, take, monkeypatch):
    """session/P01/T01 with a project file at each level; the current folder is the trial's."""
    session = tmp_path / "session"
    folder = session / "P01" / "T01"
    folder.mkdir(parents=True)
    (session / "gamodel.toml").write_text(
        f'[track]\nmodel = "two_legs"\nfps = 50\ncalib = "{take / "calib.toml"}"\nquiet = true\n'
        'filter = "pf"\n')
    (session / "P01" / "gamodel.toml").write_text('[track]\nfps = 60\nfilter = "ekf"\n')
    (folder / "gamodel.toml").write_text('[track]\nrefit-span = 0\ninit_state = "truth.csv"\n')
    (folder / "truth.csv").write_text((take / "truth_state.csv").read_text())
    monkeypatch.chdir(folder)
    return folder


def test_levels_override_and_flags_override_them(trial, take):
    argv = ["track", "--detections", str(take / "detections.csv"), "--out", "run"]
    assert main(argv) == 0
    s = json.loads((trial / "run" / "report.json").read_text())["settings"]
    assert (s["fps"], s["filter"], s["refit_span"]) == (60.0, "ekf", 0)
    assert s["init_state"] == str(trial / "truth.csv")  # relative to its file's folder
    assert main(argv[:-1] + ["run2", "--fps", "30"]) == 0
    assert json.loads((trial / "run2" / "report.json").read_text())["settings"]["fps"] == 30.0


@pytest.mark.parametrize("line, needle", [("smoth = true", "track.smoth is not a flag"),
                                          ('filter = "kalman"', "track.filter must be one of"),
                                          ('smooth = "yes"', "must be true or false")])
def test_a_bad_key_or_value_is_one_line(trial, take, capsys, line, needle):
    (trial / "gamodel.toml").write_text(f"[track]\n{line}\n")
    assert main(["track", "--detections", str(take / "detections.csv"), "--out", "r"]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and "gamodel.toml" in err and len(err.splitlines()) == 1


def test_init_writes_a_commented_loadable_file(tmp_path, capsys):
    assert main(["init", str(tmp_path)]) == 0
    text = (tmp_path / "gamodel.toml").read_text()
    tables = tomllib.loads(text)
    assert set(tables) >= {"track", "plot", "simulate"} and all(v == {} for v in tables.values())
    assert "# soft_tissue = " in text and "# filter = " in text
    assert main(["init", str(tmp_path)]) == 2  # exists
    uncommented = text.replace("# smooth = false", "smooth = true")
    assert tomllib.loads(uncommented)["track"] == {"smooth": True}


def test_global_config_file_is_read_after_the_folders_and_flags_still_win(trial, take, capsys):
    """``gamodel --config FILE track ...``: a project file from anywhere, over the folders' ones;
    track's own ``--config`` (after the command) is still the tracker settings."""
    extra = trial.parent.parent.parent / "elsewhere.toml"
    extra.write_text('[track]\nfps = 40\nsmooth = true\n')
    argv = ["track", "--detections", str(take / "detections.csv"), "--out", "run"]
    assert main(["--config", str(extra), *argv]) == 0
    s = json.loads((trial / "run" / "report.json").read_text())["settings"]
    assert (s["fps"], s["smooth"], s["filter"]) == (40.0, True, "ekf")
    assert main([f"--config={extra}", *argv[:-1], "run2", "--fps", "30"]) == 0
    assert json.loads((trial / "run2" / "report.json").read_text())["settings"]["fps"] == 30.0
    capsys.readouterr()
    assert main(["--config", str(extra.with_name("missing.toml")), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert "missing.toml" in err and "--config" in err and len(err.splitlines()) == 1
