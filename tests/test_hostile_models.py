"""Issue 16, models and configuration: YAML bombs (aliases, self-reference, deep nesting, huge
integers), numeric extremes, hostile model names, and TOML nested 20,000 deep or with 1,000
cameras. Each through the real CLI where one reads the file: exit 2 and one line, quickly, or
a correct result; and a model YAML built by hypothesis from the schema is a Model or one line.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gamodel import cli
from gamodel.errors import GamodelError, InputError, ModelError
from gamodel.kinematics.parse import parse_model
from gamodel.kinematics.spec import standard_model_path
from gamodel.track.config import TrackerConfig
from gamodel.vision.camera import load_calibration, look_at_camera, save_calibration

LEG = standard_model_path("leg").read_text()
GENERATED = Path(__file__).resolve().parents[1] / "generated"


def run(capsys, *argv):
    code = cli.main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.err.strip(), captured.out


def one_line(code, err, *expected):
    assert code == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    for text in expected:
        assert text in err, err


def laughs(levels: int = 9, width: int = 9) -> str:
    """A "billion laughs": each level an anchored list of ``width`` aliases of the one before."""
    rows = ["name: lol", "segments: &l0 [x]"]
    rows += [f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * width)}]" for i in range(1, levels + 1)]
    return "\n".join(rows) + "\n"


BOMBS = {
    "laughs": (laughs(), ":2: must not use YAML anchors or aliases"),
    "self_reference": ("name: &a [*a]\n", ":1: must not use YAML anchors or aliases"),
    "merge_key": (LEG.replace("defaults:", "base: &b {x: 1}\nother: {<<: *b}\ndefaults:", 1), "anchors or aliases"),
    "deep_3000": ("name: x\nsegments: " + "[" * 3000 + "]" * 3000 + "\n", "is nested too deeply"),
    "deep_block": ("".join("  " * i + "a:\n" for i in range(200)) + "  " * 200 + "1\n", "is nested too deeply"),
    "int_400_digits": (LEG.replace("value: 0.45", "value: " + "9" * 400, 1), "must be a finite number (got an integer of"),
    "int_5000_digits": (LEG.replace("value: 0.45", "value: " + "9" * 5000, 1), "invalid YAML: ValueError: Exceeds the limit"),
    "axis_1e308": (LEG.replace("axis: [0, 1, 0]", "axis: [1.0e+308, 1.0e+308, 0]", 1), "joint.axis[0] must be within +-1e+06"),
    "length_1e300": (LEG.replace("value: 0.45", "value: 1.0e+300", 1), "length.value must be within"),
    "offset_inf": (LEG.replace("segments:", "segments:", 1).replace("- {name: l_toe, segment: l_foot}",
                                                                 "- {name: l_toe, segment: l_foot, offset: [.inf, 0, 0]}"),
                   "offset[0] must be a finite number (got inf)"),
    "python_tag": ("name: !!python/object/apply:os.system [echo hi]\n", "invalid YAML"),
}


@pytest.mark.parametrize("case", sorted(BOMBS))
def test_generate_refuses_yaml_bombs_quickly(case, tmp_path, capsys):
    text, expected = BOMBS[case]
    path = tmp_path / f"{case}.yaml"
    path.write_text(text)
    start = time.perf_counter()
    code, err, _ = run(capsys, "generate", path, "--out", tmp_path / "out", "--backend", "python")
    one_line(code, err, f"{path}", expected)
    assert time.perf_counter() - start < 10.0  # the first call imports symengine; a bomb never ended
    assert not (tmp_path / "out").exists()


@pytest.fixture()
def track_inputs(tmp_path):
    """(calibration, detections.csv) good enough to reach the model and config checks."""
    det = tmp_path / "detections.csv"
    det.write_text("frame,camera,u,v\n0,cam_1,10,10\n")
    return _calibration(tmp_path, 2), det


def _track(capsys, tmp_path, track_inputs, *extra):
    calib, det = track_inputs
    return run(capsys, "track", "--calib", calib, "--detections", det, "--fps", 60, "--out", tmp_path / "o", *extra)


def test_track_refuses_a_yaml_bomb_as_model_quickly(tmp_path, capsys, track_inputs):
    """``--model`` reads the YAML with the same loader (before any tracking)."""
    path = tmp_path / "lol.yaml"
    path.write_text(laughs())
    start = time.perf_counter()
    code, err, _ = _track(capsys, tmp_path, track_inputs, "--model", path)
    one_line(code, err, "lol.yaml:2: must not use YAML anchors or aliases")
    assert time.perf_counter() - start < 20.0


def test_track_names_a_bad_models_file_once(tmp_path, capsys, track_inputs):
    """The generator's error already names the file; the loader must not prefix it again."""
    path = tmp_path / "bad.yaml"
    path.write_text("name: bad\nsegments: 3\n")
    code, err, _ = _track(capsys, tmp_path, track_inputs, "--model", path)
    one_line(code, err, "bad.yaml:1:")
    assert err.count("bad.yaml") == 1, err


def test_track_refuses_a_config_nested_20000_deep(tmp_path, capsys, track_inputs):
    config = tmp_path / "config.toml"
    config.write_text("[filter]\nx = " + "[" * 20000 + "]" * 20000 + "\n")
    code, err, _ = _track(capsys, tmp_path, track_inputs, "--model", "leg", "--config", config)
    one_line(code, err, "config.toml: is not valid TOML (nested too deeply")


def test_track_refuses_a_detection_frame_of_1e12(tmp_path, capsys, track_inputs):
    calib, det = track_inputs
    det.write_text("frame,camera,u,v\n1000000000000,cam_1,10,10\n0,cam_1,10,10\n")
    code, err, _ = _track(capsys, tmp_path, track_inputs, "--model", "leg")
    one_line(code, err, "detections.csv:2: row 1 column 'frame' must be an integer >= 0 and <= 1000000")


# ------------------------------------------------------------------ names and output folders

def _named(tmp_path, name: str) -> Path:
    path = tmp_path / "mine.yaml"
    path.write_text(LEG.replace("name: leg", f"name: {name}", 1))
    return path


def test_a_user_model_named_like_a_packaged_one_never_writes_into_the_package(tmp_path, capsys, monkeypatch):
    committed = {p.name: p.read_bytes() for p in GENERATED.iterdir() if p.is_file()}
    monkeypatch.chdir(tmp_path)
    for name in ("two_legs", "__init__", "'../x'", "'a\"b''c'"):
        code, err, out = run(capsys, "generate", _named(tmp_path, name), "--backend", "python")
        assert code == 0, err
        assert f"in {tmp_path}" in out
    assert {p.name: p.read_bytes() for p in GENERATED.iterdir() if p.is_file()} == committed
    made = sorted(p.name for p in tmp_path.glob("*.py"))
    assert "two_legs.py" in made and "__init__.py" not in made and len(made) == 4, made
    assert all(n == "two_legs.py" or n.startswith("model_") for n in made)
    header = (tmp_path / "two_legs.py").read_text().splitlines()[3]
    assert header.startswith("# Regenerate with: gamodel generate mine.yaml --out FOLDER"), header


def test_a_user_model_cannot_be_written_into_the_package(tmp_path, capsys):
    code, err, _ = run(capsys, "generate", _named(tmp_path, "two_legs"), "--out", GENERATED)
    one_line(code, err, "--out must not be a folder of the gamodel package")


def test_out_a_symlink_with_overwrite_is_replaced_cleanly(tmp_path, capsys):
    """The link is replaced by the new run folder; the folder it pointed to is left alone, and no
    hidden temporary stays behind (rmtree used to refuse the symlink after the swap)."""
    real = tmp_path / "real"
    real.mkdir()
    (real / "old.txt").write_text("old")
    (tmp_path / "link").symlink_to(real)
    code, err, _ = run(capsys, "simulate", "walking", "--duration", "0.2", "--cameras", "2",
                       "--out", tmp_path / "link", "--overwrite")
    assert code == 0, err
    assert not (tmp_path / "link").is_symlink() and (tmp_path / "link" / "detections.csv").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link", "real"]
    assert [p.name for p in real.iterdir()] == ["old.txt"]


def test_the_packaged_models_still_regenerate_in_place(capsys):
    code, _, out = run(capsys, "generate", "leg", "two_legs", "--check")
    assert code == 0 and "up to date" in out
    assert (GENERATED / "two_legs.py").read_text().splitlines()[3] == "# Regenerate with: gamodel generate two_legs"


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")  # the zero axis, on purpose
def test_a_non_finite_derived_constant_is_refused_before_writing(monkeypatch):
    """The last guards in codegen, for a Model that bypassed the parser: an axis that is not a
    unit vector, and any kernel constant that is not finite, are ModelErrors, never
    ``float("nan")`` (or a hinge that silently does nothing) in a kernel."""
    import dataclasses

    from codegen import emit, printers

    with pytest.raises(printers.NonFinite):
        printers.Printer("py").number(float("inf"))
    model = parse_model(LEG.encode(), "leg.yaml")
    i = next(k for k, s in enumerate(model.segments) if s.joint.type == "hinge")
    seg = model.segments[i]
    joint = dataclasses.replace(seg.joint, axis=(1e308, 1e308, 0.0))
    segments = list(model.segments)
    segments[i] = dataclasses.replace(seg, joint=joint)
    with pytest.raises(ModelError, match=rf"segments\[{i}\]\.joint\.axis must be a unit vector"):
        emit.emit(dataclasses.replace(model, segments=tuple(segments)), backends=("python",))
    monkeypatch.setattr(emit, "check_values", lambda m: None)  # behind it, the printer's guard
    segments[i] = dataclasses.replace(seg, joint=dataclasses.replace(seg.joint, axis=(0.0, 0.0, 0.0)))
    with pytest.raises(ModelError, match="derives a constant that is not finite"):
        emit.emit(dataclasses.replace(model, segments=tuple(segments)), backends=("python",))


# ------------------------------------------------------------------ the schema, by hypothesis

LEAVES = st.one_of(st.none(), st.booleans(), st.integers(-10**30, 10**30), st.text(max_size=8),
                   st.floats(allow_nan=True, allow_infinity=True), st.just([1e308, 1e308, 0]))
PATHS = [("name",), ("origin", "position"), ("segments", 0, "length"), ("segments", 1, "direction"),
         ("segments", 2, "joint", "axis"), ("segments", 2, "joint", "limits"), ("segments", 0, "joint", "order"),
         ("markers", 0, "offset"), ("markers", 1, "segment"), ("measurement_noise",), ("defaults", "radius")]


def _set(tree, path, value):
    for key in path[:-1]:
        tree = tree[key]
    tree[path[-1]] = value


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(PATHS), LEAVES), min_size=1, max_size=3))
def test_schema_fuzz_is_a_model_or_one_line(edits):
    tree = yaml.safe_load(LEG)
    for path, value in edits:
        _set(tree, path, value)
    try:
        model = parse_model(yaml.safe_dump(tree).encode(), "fuzz.yaml")
    except ModelError as err:
        assert "\n" not in str(err) and str(err).startswith("fuzz.yaml"), str(err)
        return
    values = [s.length.value for s in model.segments] + [c.value for m in model.markers for c in m.offset]
    values += [v for s in model.segments for v in s.direction + (s.joint.axis or ())]
    assert np.isfinite(values).all() and np.abs(values).max() <= 1e6


# ------------------------------------------------------------------ TOML

def _calibration(tmp_path, n: int) -> Path:
    cams = [look_at_camera(f"cam_{i + 1}", [4 * np.cos(i), 4 * np.sin(i), 2.0], [0.0, 0.0, 1.0]) for i in range(n)]
    path = tmp_path / f"calib{n}.toml"
    save_calibration(path, cams)
    return path


@pytest.mark.parametrize("key, value, expected", [
    ("rotation", "[1e200, 0, 0]", "cam_1.rotation must be within +-100"),
    ("rotation", "[60.0, 60.0, 60.0]", "cam_1.rotation must be a rotation vector of norm <= 100"),
    ("translation", "[1e308, 0, 0]", "cam_1.translation must be within +-1e+06"),
    ("matrix", "[[1e300, 0, 640], [0, 1e300, 512], [0, 0, 1]]", "cam_1.matrix must be within"),
])
def test_extreme_calibration_numbers_name_the_camera_and_key(tmp_path, capsys, key, value, expected):
    path = _calibration(tmp_path, 2)
    lines = path.read_text().splitlines()
    i = next(i for i, line in enumerate(lines) if line.startswith(f"{key} ="))
    lines[i] = f"{key} = {value}"
    path.write_text("\n".join(lines) + "\n")
    code, err, _ = run(capsys, "simulate", "walking", "--duration", "0.2", "--calib", path, "--out", tmp_path / "o")
    one_line(code, err, f"{path}:{i + 1}: {expected}")


def test_toml_nested_20000_deep_is_one_line(tmp_path, capsys):
    deep = "[" * 20000 + "]" * 20000
    calib = tmp_path / "deep.toml"
    calib.write_text(f"[cam_1]\nsize = {deep}\n")
    code, err, _ = run(capsys, "simulate", "walking", "--duration", "0.2", "--calib", calib, "--out", tmp_path / "o")
    one_line(code, err, "deep.toml: is not valid TOML (nested too deeply")
    config = tmp_path / "config.toml"
    config.write_text(f"[filter]\nx = {deep}\n")
    with pytest.raises(InputError, match="nested too deeply") as info:
        TrackerConfig.from_toml(config)
    assert "\n" not in str(info.value)


def test_a_thousand_cameras_are_read(tmp_path):
    path = _calibration(tmp_path, 1000)
    start = time.perf_counter()
    cams = load_calibration(path)
    assert len(cams) == 1000 and cams[0].name == "cam_1" and cams[-1].name == "cam_1000"
    assert np.isfinite([c.R for c in cams]).all() and time.perf_counter() - start < 5.0


def test_errors_are_gamodel_errors():
    assert issubclass(ModelError, GamodelError) and issubclass(InputError, GamodelError)
