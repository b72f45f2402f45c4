"""Issue 7: every command answers bad input with exit status 2, one line naming the file, the
line/row and key/column, and leaves no output behind."""

from __future__ import annotations

from pathlib import Path

import pytest

from gamodel import cli
from gamodel.kinematics.spec import standard_model_path

LEG = standard_model_path("leg").read_text()


def run(capsys, *argv):
    code = cli.main([str(a) for a in argv])
    err = capsys.readouterr().err.strip()
    return code, err


def assert_clean_failure(code, err, out: Path, *expected):
    assert code == 2, err
    assert len(err.splitlines()) == 1, err
    assert "Traceback" not in err
    for text in expected:
        assert text in err, err
    assert not out.exists() or not any(out.iterdir()), list(out.iterdir())
    leftovers = [p.name for p in out.parent.iterdir() if p.name.startswith(f".{out.name}")
                 or p.name.startswith(f"{out.name}.") or p.name.endswith(".tmp")]
    assert not leftovers, leftovers


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    folder = tmp_path_factory.mktemp("take") / "sim"
    assert cli.main(["simulate", "walking", "--cameras", "3", "--duration", "1", "--out", str(folder)]) == 0
    return folder


# ------------------------------------------------------------------ model YAML (gamodel generate)

MODEL_CASES = {
    "syntax": (LEG.replace("name: leg", "name: [leg"), ":4:", "invalid YAML"),
    "unknown_key": (LEG.replace("radius: 0.07", "radiuss: 0.07"), "segments[1].radiuss", "not a known key"),
    "wrong_type": (LEG.replace("{value: 0.43, estimate: true}", "'long'"), "segments[2].length", "must be a number"),
    "missing_parent": (LEG.replace("parent: l_thigh", "parent: nope"), "segments[2].parent", "'nope'"),
    "cycle": (LEG.replace("parent: l_hip", "parent: l_foot"), "segments[1].parent", "cycle"),
    "duplicate": (LEG.replace("name: l_shank", "name: l_thigh"), "segments[2].name", "unique"),
    "zero_length": (LEG.replace("{value: 0.43, estimate: true}", "0"), "segments[2].length", "> 0"),
    "negative_length": (LEG.replace("{value: 0.43, estimate: true}", "-0.4"), "segments[2].length", "(got -0.4)"),
    "nan_length": (LEG.replace("{value: 0.43, estimate: true}", ".nan"), "segments[2].length", "finite"),
    "limits": (LEG.replace("[0, 150]", "[150, 0]"), "segments[2].joint.limits[0]", "min must be < max"),
    "empty": ("", "bad.yaml", "is empty"),
    "python_tag": ("!!python/object/apply:os.system ['touch /tmp/gamodel-pwned']\n", "bad.yaml:1", "invalid YAML"),
}


@pytest.mark.parametrize("case", sorted(MODEL_CASES))
def test_generate_rejects_bad_models(tmp_path, capsys, case):
    text, *expected = MODEL_CASES[case]
    model = tmp_path / "bad.yaml"
    model.write_text(text)
    out = tmp_path / "gen"
    code, err = run(capsys, "generate", model, "--out", out)
    assert_clean_failure(code, err, out, *expected)
    assert not Path("/tmp/gamodel-pwned").exists()


def test_generate_rejects_a_10mb_model(tmp_path, capsys):
    model = tmp_path / "bad.yaml"
    model.write_text(LEG + "# " + "x" * 10_000_000 + "\n")
    out = tmp_path / "gen"
    code, err = run(capsys, "generate", model, "--out", out)
    assert_clean_failure(code, err, out, "bad.yaml", "too large")


# ------------------------------------------------------------------ calibration TOML (gamodel track)

def _calib_text(take):
    return (take / "calib.toml").read_text()


def _first_table_value(text, key, new):
    """Replace the first occurrence of `key = <value>` (possibly spanning lines) by `key = new`."""
    start = text.index(f"\n{key} = ") + 1
    depth, i = 0, start + len(key) + 3
    while True:
        ch = text[i]
        depth += ch == "["
        depth -= ch == "]"
        i += 1
        if depth == 0 and (ch == "]" or text[i] == "\n"):
            break
    return text[:start] + f"{key} = {new}" + text[i:]


CALIB_CASES = {
    "missing_key": (lambda t: t.replace("\nmatrix = ", "\nmatrixx = ", 1), "cam_1", "matrix"),
    "wrong_shape": (lambda t: _first_table_value(t, "matrix", "[[1.0, 0.0], [0.0, 1.0]]"), "cam_1", "matrix"),
    "non_finite": (lambda t: _first_table_value(t, "translation", "[nan, 0.0, 1.0]"), "translation", "finite"),
    "singular": (lambda t: _first_table_value(t, "matrix", "[[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]]"),
                 "matrix", "singular"),
    "rotation": (lambda t: _first_table_value(t, "rotation", "[0.1, 0.2]"), "rotation", "3"),
    "zero_cameras": (lambda t: "[metadata]\nadjusted = false\n", "calib.toml", "camera"),
    "duplicate": (lambda t: t.replace('name = "cam_2"', 'name = "cam_1"', 1), "cam_1", "duplicate"),
    "syntax": (lambda t: t + "\n[[[", "calib.toml", ""),
}


@pytest.mark.parametrize("case", sorted(CALIB_CASES))
def test_track_rejects_bad_calibrations(tmp_path, capsys, take, case):
    edit, *expected = CALIB_CASES[case]
    calib = tmp_path / "calib.toml"
    calib.write_text(edit(_calib_text(take)))
    out = tmp_path / "run"
    code, err = run(capsys, "track", "--model", "two_legs", "--calib", calib, "--detections",
                    take / "detections.csv", "--fps", 60, "--init-state", take / "truth_state.csv",
                    "--out", out, "--quiet")
    assert_clean_failure(code, err, out, *expected)


# ------------------------------------------------------------------ detections CSV (gamodel track)

def _dets(take):
    return (take / "detections.csv").read_text().splitlines()


DETECTION_CASES = {
    "no_header": (lambda rows: rows[1:], "detections.csv", "header"),
    "missing_column": (lambda rows: ["frame,camera,u"] + [r.rsplit(",", 1)[0] for r in rows[1:]], "v", ""),
    "non_numeric": (lambda rows: rows[:3] + ["0,cam_1,abc,10"] + rows[3:], ":4", "u"),
    "non_finite": (lambda rows: rows[:3] + ["0,cam_1,10,inf"] + rows[3:], ":4", "v"),
    "negative_frame": (lambda rows: rows[:3] + ["-1,cam_1,10,10"] + rows[3:], ":4", "frame"),
    "unknown_camera": (lambda rows: rows[:3] + ["0,cam_9,10,10"] + rows[3:], ":4", "cam_9"),
    "empty": (lambda rows: [], "detections.csv", "empty"),
}


@pytest.mark.parametrize("case", sorted(DETECTION_CASES))
def test_track_rejects_bad_detections(tmp_path, capsys, take, case):
    edit, *expected = DETECTION_CASES[case]
    dets = tmp_path / "detections.csv"
    rows = edit(_dets(take))
    dets.write_text("\n".join(rows) + ("\n" if rows else ""))
    out = tmp_path / "run"
    code, err = run(capsys, "track", "--model", "two_legs", "--calib", take / "calib.toml",
                    "--detections", dets, "--fps", 60, "--init-state", take / "truth_state.csv",
                    "--out", out, "--quiet")
    assert_clean_failure(code, err, out, *[e for e in expected if e])


def test_track_accepts_unsorted_duplicated_and_empty_frames(tmp_path, capsys, take):
    rows = _dets(take)
    body = rows[1:]
    frames = sorted({int(r.split(",")[0]) for r in body})
    keep = [r for r in body if int(r.split(",")[0]) not in frames[20:25]]  # five frames with nothing
    shuffled = keep[::-1] + keep[:50]  # reversed order, and 50 duplicated rows
    dets = tmp_path / "detections.csv"
    dets.write_text("\n".join([rows[0]] + shuffled) + "\n")
    out = tmp_path / "run"
    code, err = run(capsys, "track", "--model", "two_legs", "--calib", take / "calib.toml",
                    "--detections", dets, "--fps", 60, "--init-state", take / "truth_state.csv",
                    "--out", out, "--quiet")
    assert code == 0, err
    assert (out / "markers.csv").is_file() and (out / "report.json").is_file()


def test_track_stays_fast_with_a_10000_detection_frame(tmp_path, capsys, take):
    import numpy as np

    rng = np.random.default_rng(0)
    rows = _dets(take)
    burst = [f"10,cam_1,{u:.3f},{v:.3f}" for u, v in rng.uniform([0, 0], [1280, 1024], (10_000, 2))]
    dets = tmp_path / "detections.csv"
    dets.write_text("\n".join(rows + burst) + "\n")
    out = tmp_path / "run"
    code, err = run(capsys, "track", "--model", "two_legs", "--calib", take / "calib.toml",
                    "--detections", dets, "--fps", 60, "--init-state", take / "truth_state.csv",
                    "--out", out, "--quiet")
    assert code == 0, err
    import json
    report = json.loads((out / "report.json").read_text())
    assert report["frames_tracked"] == report["frames"] and not report["frames_lost"]


def test_existing_output_needs_overwrite(tmp_path, capsys, take):
    out = tmp_path / "sim"
    assert cli.main(["simulate", "walking", "--duration", "0.2", "--out", str(out)]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    capsys.readouterr()
    code, err = run(capsys, "simulate", "walking", "--duration", "0.2", "--seed", "3", "--out", out)
    assert code == 2 and "--overwrite" in err and len(err.splitlines()) == 1
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert cli.main(["simulate", "walking", "--duration", "0.2", "--seed", "3", "--out", str(out),
                     "--overwrite"]) == 0
    assert {p.name: p.read_bytes() for p in out.iterdir()} != before


def test_simulate_rejects_a_camera_that_sees_nothing(tmp_path, capsys, take):
    import dataclasses

    import numpy as np
    from scipy.spatial.transform import Rotation

    from gamodel.vision.camera import load_calibration, save_calibration

    cams = load_calibration(take / "calib.toml")
    turn = Rotation.from_euler("y", 180, degrees=True)  # camera 2 now faces away from the subject
    R = turn.as_matrix() @ cams[1].R
    cams[1] = dataclasses.replace(cams[1], rvec=Rotation.from_matrix(R).as_rotvec(),
                                  tvec=turn.as_matrix() @ np.asarray(cams[1].tvec))
    calib = tmp_path / "calib.toml"
    save_calibration(calib, cams)
    out = tmp_path / "sim"
    code, err = run(capsys, "simulate", "walking", "--duration", "0.5", "--calib", calib, "--out", out)
    assert_clean_failure(code, err, out, "calib.toml", "cam_2", "sees none")


# ------------------------------------------------------------------ recordings (gamodel render)

@pytest.fixture(scope="module")
def recording_files(tmp_path_factory):
    """A small synthetic walk-like recording written as C3D and TRC (no shared data needed)."""
    import numpy as np

    from gamodel.data.recording import Recording, write_c3d, write_trc

    folder = tmp_path_factory.mktemp("rec")
    t = np.arange(60) / 60.0
    base = np.array([[0.0, 0.1, 0.9], [0.0, 0.1, 0.5], [0.0, 0.1, 0.1]])
    pts = base[None] + np.stack([0.3 * t, 0 * t, 0.02 * np.sin(6 * t)], -1)[:, None]
    rec = Recording(("HIP", "KNE", "ANK"), pts, 60.0)
    write_c3d(folder / "walk.c3d", rec)
    write_trc(folder / "walk.trc", rec)
    return folder


def _render(capsys, path, out, *extra):
    return run(capsys, "render", path, "--markers", "HIP,KNE,ANK", "--ring", 3, "--out", out, *extra)


def test_render_accepts_the_good_recordings(tmp_path, capsys, recording_files):
    for name in ("walk.c3d", "walk.trc"):
        code, err = _render(capsys, recording_files / name, tmp_path / name)
        assert code == 0, err
        assert (tmp_path / name / "detections.csv").is_file()


@pytest.mark.parametrize("name", ["walk.c3d", "walk.trc"])
def test_render_rejects_truncated_recordings(tmp_path, capsys, recording_files, name):
    raw = (recording_files / name).read_bytes()
    bad = tmp_path / name
    bad.write_bytes(raw[: len(raw) // 2])
    out = tmp_path / "case"
    code, err = _render(capsys, bad, out)
    assert_clean_failure(code, err, out, name)


def test_render_rejects_unknown_units(tmp_path, capsys, recording_files):
    text = (recording_files / "walk.trc").read_text()
    lines = text.splitlines()
    head = lines[2].split("\t")
    assert "mm" in head or "m" in head, lines[:3]
    lines[2] = "\t".join("furlongs" if v in ("mm", "m") else v for v in head)
    bad = tmp_path / "walk.trc"
    bad.write_text("\n".join(lines) + "\n")
    out = tmp_path / "case"
    code, err = _render(capsys, bad, out)
    assert_clean_failure(code, err, out, "walk.trc", "furlongs")


def test_render_rejects_missing_labels(tmp_path, capsys, recording_files):
    out = tmp_path / "case"
    code, err = run(capsys, "render", recording_files / "walk.c3d", "--markers", "HIP,LKNE",
                    "--ring", 3, "--out", out)
    assert_clean_failure(code, err, out, "LKNE")
