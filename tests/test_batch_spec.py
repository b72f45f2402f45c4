"""gamodel batch's spec: levels, globs, and every mistake one line ``file:line: key.path: what``
(exit 2) before any work; no cluster is started here (tests/test_batch.py runs them)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from gamodel.batch import spec as S
from gamodel.cli import main
from gamodel.errors import InputError

HEAD = '[defaults]\nmodel = "two_legs"\nfps = 60\n'
TRIAL = '\n[[trial]]\nname = "{name}"\ndetections = "{det}"\ncalib = "{cal}"\n'


@pytest.fixture()
def folder(tmp_path: Path) -> Path:
    """Two takes' files; the spec only checks that they exist, it reads them on the workers."""
    for take in ("s1/P1/walk1", "s1/P1/walk2", "s1/P2/run1"):
        (tmp_path / take).mkdir(parents=True)
        (tmp_path / take / "detections.csv").write_text("frame,camera,u,v\n")
        (tmp_path / take / "calib.toml").write_text("")
    (tmp_path / "static.trc").write_text("")
    return tmp_path


def trial(name="a", det="s1/P1/walk1/detections.csv", cal="s1/P1/walk1/calib.toml", **extra):
    text = TRIAL.format(name=name, det=det, cal=cal)
    return text + "".join(f"{k} = {v}\n" for k, v in extra.items())


def write(folder: Path, text: str) -> Path:
    path = folder / "batch.toml"
    path.write_text(text)
    return path


def error(folder: Path, text: str) -> str:
    with pytest.raises(InputError) as info:
        S.load(write(folder, text), folder / "out")
    return str(info.value)


def test_levels_session_participant_trial(folder):
    text = (HEAD + 'seed = 1\n[participant.P1]\nseed = 2\nfilter = "pf"\n'
            + trial("a", participant='"P1"', seed=3) + trial("b", participant='"P1"')
            + trial("c"))
    jobs = {j.name: j for j in S.load(write(folder, text), folder / "out")}
    argv = {n: dict(zip(j.argv[::2], j.argv[1::2])) for n, j in jobs.items()}
    assert [argv[n]["--seed"] for n in "abc"] == ["3", "2", "1"]
    assert argv["b"]["--filter"] == "pf" and "--filter" not in argv["c"]
    assert argv["a"]["--calib"] == str(folder / "s1/P1/walk1/calib.toml")  # from the spec's folder
    assert jobs["a"].out == (folder / "out" / "a").resolve()


def test_glob_expands_with_the_calibration_beside_each_match(folder):
    text = HEAD + '[[glob]]\ndetections = "s1/*/*/detections.csv"\nname = "{parent}-{folder}"\n'
    jobs = S.load(write(folder, text), folder / "out")
    assert [j.name for j in jobs] == ["P1-walk1", "P1-walk2", "P2-run1"]
    argv = dict(zip(jobs[2].argv[::2], jobs[2].argv[1::2]))
    assert argv["--calib"] == str(folder / "s1/P2/run1/calib.toml")


def test_a_subject_calibration_is_a_job_the_trials_need(folder):
    text = (HEAD + '[participant.P1.fit]\nc3d = "static.trc"\nmax-frames = 20\n'
            + trial("a", participant='"P1"') + trial("b"))
    fit, a, b = S.load(write(folder, text), folder / "out")
    assert (fit.name, fit.command) == ("subjects/P1", "fit-model")
    assert (a.needs, b.needs) == ((fit.name,), ())
    assert dict(zip(a.argv[::2], a.argv[1::2]))["--model"] == str(fit.out)
    assert "--max-frames" in fit.argv and fit.out.name == "P1.yaml"


def test_a_recording_to_render_is_a_job_the_trial_needs(folder):
    text = (HEAD + '[[trial]]\nname = "r"\n'
            'render = { recording = "static.trc", markers = "two_legs", ring = 3 }\n')
    render, trial = S.load(write(folder, text), folder / "out")
    assert (render.name, render.command, trial.needs) == ("rendered/r", "render", ("rendered/r",))
    assert str(folder / "static.trc") in render.argv and "--ring" in render.argv
    argv = dict(zip(trial.argv[::2], trial.argv[1::2]))
    assert argv["--detections"] == str(render.out / "detections.csv")
    assert trial.truth == render.out and render.inputs == (folder / "static.trc",)


RENDER = '[[trial]]\nname = "r"\n[trial.render]\nmarkers = "two_legs"\n'


@pytest.mark.parametrize("text, expected", [
    (HEAD + RENDER + 'recording = "no.trc"\nring = 3\n',
     "batch.toml:8: trial[0].render.recording: file not found"),
    (HEAD + RENDER + 'recording = "static.trc"\n',
     "batch.toml:6: trial[0].render: one of the arguments --calib --ring is required"),
    (HEAD + '[[trial]]\nname = "r"\nrender = { recording = "static.trc", ring = "x" }\n',
     "batch.toml:6: trial[0].render.ring: invalid int value"),
    (HEAD + trial() + trial("b", cal="nope.toml"), "batch.toml:13: trial[1].calib: file not found"),
    (HEAD + trial(filtr='"pf"'), "batch.toml:9: trial[0].filtr: is not an option of gamodel track"),
    (HEAD.replace("60", '"fast"') + trial(), "batch.toml:3: defaults.fps: invalid float value"),
    (HEAD.replace("60", "-1") + trial(), "batch.toml:3: defaults.fps: must be a finite number > 0"),
    (HEAD + trial(smooth="true", filter='"pf"'), "batch.toml:9: trial[0].smooth: works with"),
    (HEAD + trial(smooth='"yes"'), "batch.toml:9: trial[0].smooth: must be true or false"),
    (HEAD + trial() + trial(), "batch.toml:11: trial[1].name: is also the name of trial[0]"),
    (HEAD + trial(participant='"P9"'), "batch.toml:9: trial[0].participant: is not a [participant"),
    (HEAD + trial(out='"x"'), "batch.toml:9: trial[0].out: is set by gamodel batch"),
    (HEAD + 'name = "x"\n' + trial(), "batch.toml:4: defaults.name: is not an option of gamodel"),
    (HEAD + trial(model='"no_such_model"'), "batch.toml:9: trial[0].model: is not a packaged"),
    (HEAD + trial(name="a/b"), "batch.toml:6: trial[0].name: must be a name of letters"),
    (HEAD + trial(name="subjects"), "batch.toml:6: trial[0].name: 'subjects' is the folder"),
    ('[defaults]\nfps = 60\n' + trial(), "batch.toml:4: trial[0]: the following arguments are "
                                         "required: --model"),
    (HEAD + '[[glob]]\ndetections = "none/*.csv"\n',
     "batch.toml:5: glob[0].detections: matches no"),
    (HEAD + '[[glob]]\ndetections = "s1/*/*/detections.csv"\nname = "{who}"\n',
     "batch.toml:6: glob[0].name: may name {folder}, {parent} and {stem} only"),
    (HEAD + '[[trials]]\nname = "a"\n', "batch.toml: spec.trials: is not a table of a batch spec"),
    (HEAD + '[[trial]\n', "batch.toml:4: is not valid TOML"),
    (HEAD + '[participant.P1.fit]\nc3d = "no.trc"\n' + trial(participant='"P1"'),
     "batch.toml:5: participant.P1.fit.c3d: file not found"),
])
def test_a_bad_spec_is_one_line_naming_file_line_and_key(folder, text, expected):
    message = error(folder, text)
    assert message.replace(str(folder) + "/", "").startswith(expected), message
    assert "\n" not in message


def test_the_cli_exits_2_before_any_work(folder, capsys):
    path = write(folder, HEAD + trial(cal="nope.toml"))
    assert main(["batch", str(path), "--out", str(folder / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "trial[0].calib: file not found" in err
    assert not (folder / "out").exists()


def test_an_output_taken_by_a_file_is_refused(folder, capsys):
    path = write(folder, HEAD + trial())
    (folder / "out").mkdir()
    (folder / "out" / "a").write_text("not a run folder")
    assert main(["batch", str(path), "--out", str(folder / "out")]) == 2
    assert "out/a: exists and is a file; it is a's output" in capsys.readouterr().err
    (folder / "taken").write_text("")
    assert main(["batch", str(path), "--out", str(folder / "taken")]) == 2


def test_without_the_extra_the_command_names_it(folder, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "dask.distributed", None)  # import fails as if absent
    assert main(["batch", str(write(folder, HEAD + trial())), "--out", str(folder / "o")]) == 2
    assert "pip install 'gamodel[batch]'" in capsys.readouterr().err
