"""``gamodel fit-model``: labelled 3D data (simulated TRC, shared real C3D) -> fitted YAML model."""

from pathlib import Path

import numpy as np
import pytest

import gamodel.runtime.loader as gm
from gamodel.cli import main
from gamodel.data.recording import Recording, write_trc
from gamodel.fitting import fit
from gamodel.kinematics.parse import load_model

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="module")
def trc(tmp_path_factory):
    """A two_legs subject with longer thighs and shorter shanks, 2 mm noise, gaps, as TRC (mm);
    labels differ from the model's for l_toe (given through --map)."""
    m = gm.load("two_legs")
    rng = np.random.default_rng(11)
    Q = fit.neutral_pose(m) + 0.5 * (fit.random_poses(m, 40, rng) - fit.neutral_pose(m))
    Q[:, :3] = [0.3, 0.2, 0.95]
    p_true = m.DEFAULT_PARAMS * np.array([1.0, 1.07, 0.95, 1.1, 1.0, 1.07, 0.95, 1.1])
    X = m.markers_batch(Q, p_true) + rng.normal(0, 0.002, (40, m.N_MARKER, 3))
    X[rng.random(X.shape[:2]) < 0.05] = np.nan
    labels = [n if n != "l_toe" else "LTOE" for n in m.MARKER_NAMES]
    path = tmp_path_factory.mktemp("rec") / "subject.trc"
    write_trc(path, Recording(labels, X, 100.0))
    return path, p_true


def test_fit_model_writes_a_loadable_fitted_yaml(trc, tmp_path, capsys):
    path, p_true = trc
    out = tmp_path / "subject.yaml"
    rc = main(["fit-model", "--model", "two_legs", "--c3d", str(path), "--map", "l_toe=LTOE",
               "--frames", "0:40", "--out", str(out)])
    assert rc == 0
    text = capsys.readouterr().out
    assert "l_toe" in text and "rms mm" in text and "l_thigh.length" in text
    model = load_model(out)
    fitted = np.array([s.value for s in model.params])
    assert model.param_names == gm.load("two_legs").PARAM_NAMES  # still estimated, same order
    limb = [i for i, n in enumerate(model.param_names) if "hip" not in n]
    assert np.abs(fitted - p_true)[limb].max() < 0.004
    assert "Subject fit to subject.trc" in model.description


def test_fit_model_refuses_to_overwrite(trc, tmp_path, capsys):
    path, _ = trc
    out = tmp_path / "subject.yaml"
    out.write_text("keep me")
    args = ["fit-model", "--model", "two_legs", "--c3d", str(path), "--map", "l_toe=LTOE",
            "--out", str(out), "--max-frames", "5", "--quiet"]
    assert main(args) == 2
    assert "exists" in capsys.readouterr().err and out.read_text() == "keep me"
    assert main(args + ["--overwrite"]) == 0
    assert load_model(out).name == "two_legs"


@pytest.mark.parametrize("extra,message", [
    (["--map", "l_toe=LTOE", "--frames", "30:10"], "--frames"),
    (["--map", "l_toe=LTOE", "--frames", "a:b"], "--frames"),
    (["--map", "l_toe=LTOE", "--max-frames", "0"], "--max-frames"),
    (["--map", "nope=X"], "--map"),
    (["--map", "l_toe"], "--map"),
    ([], "l_toe"),  # the recording calls it LTOE and no --map says so
])
def test_fit_model_bad_input_is_one_line_exit_2(trc, tmp_path, capsys, extra, message):
    path, _ = trc
    out = tmp_path / "x.yaml"
    rc = main(["fit-model", "--model", "two_legs", "--c3d", str(path), "--out", str(out)] + extra)
    err = capsys.readouterr().err
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


@pytest.mark.skipif(not (SHARED / "mocap").is_dir(), reason="../shared/data absent")
def test_fit_model_on_real_hdm05_walking(tmp_path, capsys):
    out = tmp_path / "hdm05_subject.yaml"
    rc = main(["fit-model", "--model", "hdm05_lower", "--c3d",
               str(SHARED / "mocap" / "HDM05_mm_01-02_03_locomotion.c3d"), "--frames", "3240:3990",
               "--max-frames", "40", "--passes", "1", "--out", str(out)])
    assert rc == 0
    text = capsys.readouterr().out
    rms = float(text.split("RMS residual ")[1].split()[0])
    assert rms < 8.0  # skin markers on a rigid-rod model: a few mm
    model = load_model(out)
    lengths = {s.name: s.length.value for s in model.segments if s.length.estimate}
    assert 0.35 < lengths["l_thigh"] < 0.55 and 0.35 < lengths["r_shank"] < 0.55


def test_fit_model_without_model_picks_the_best_match_and_reports_it(trc, tmp_path, capsys):
    path, _ = trc
    out, js = tmp_path / "subject.yaml", tmp_path / "fit.json"
    rc = main(["fit-model", "--c3d", str(path), "--max-frames", "20", "--out", str(out),
               "--json", str(js), "--warn-change", "0.02"])
    text = capsys.readouterr()
    assert rc == 0 and load_model(out).name == "two_legs"
    assert "model: two_legs (matches 7 of its 8 markers; runners-up: leg (3 of 4), full_body (7 of 22)" in text.out
    assert "missing (no label in the recording): l_toe" in text.out
    assert "extra (recording labels not in the model): LTOE" in text.out
    import json
    report = json.loads(js.read_text())
    assert report["missing"] == ["l_toe"] and report["per_marker_mm"]["l_toe"] is None
    # the simulated limbs are within 10 % of the YAML: inside the 20 % a length may move
    assert not any(p["moved"] for p in report["params"]) and not report["warnings"]
    assert report["rms_mm"] < 4.0  # 2 mm noise per coordinate


def test_a_value_moved_beyond_its_range_warns_on_stderr(trc, tmp_path, capsys):
    path, p_true = trc
    start = tmp_path / "short.yaml"  # the YAML shank 30 % shorter than the subject's
    from gamodel.kinematics.spec import dump_model, with_params
    spec = load_model("two_legs")
    start.write_text(dump_model(with_params(spec, {"l_shank.length": 0.7 * p_true[2]})))
    rc = main(["fit-model", "--model", str(start), "--c3d", str(path), "--map", "l_toe=LTOE",
               "--out", str(tmp_path / "s.yaml"), "--quiet", "--max-frames", "20", "--passes", "1"])
    err = capsys.readouterr().err
    assert rc == 0 and "warning: l_shank.length moved" in err and "range" in err


def test_fit_model_classes_the_hip_rods_held_and_the_limbs_well_determined(trc, tmp_path):
    import json
    path, _ = trc
    js = tmp_path / "fit.json"
    main(["fit-model", "--model", "two_legs", "--c3d", str(path), "--map", "l_toe=LTOE",
          "--out", str(tmp_path / "s.yaml"), "--json", str(js), "--quiet", "--passes", "1"])
    status = {p["name"]: p["status"] for p in json.loads(js.read_text())["params"]}
    # no marker on the origin: the hip rods' split is unobservable (fit.unobservable_params)
    assert status["l_hip.length"] == "held" and status["r_hip.length"] == "held"
    assert status["l_thigh.length"] == "well" and status["r_shank.length"] == "well"


def test_repose_recovers_a_frame_started_in_a_wrong_pose(trc):
    from gamodel.data.recording import read_recording
    m = gm.load("two_legs")
    rec = read_recording(trc[0])
    X = np.asarray(rec.points, float)[:8, [list(rec.labels).index("LTOE" if n == "l_toe" else n)
                                           for n in m.MARKER_NAMES]]
    good = fit.fit_3d(m, X, fit_params=False)
    wrong = good.Q.copy()
    wrong[3, 3:] = fit.random_poses(m, 1, np.random.default_rng(5))[0, 3:]  # one frame lost
    Q = fit.repose_3d(m, X, m.DEFAULT_PARAMS, wrong)
    r = np.linalg.norm(m.markers_batch(Q, m.DEFAULT_PARAMS) - X, axis=2)
    assert np.nanmax(r[3]) < 0.03  # the YAML subject is within 10 % of the simulated one
    assert np.nanmax(np.linalg.norm(m.markers_batch(wrong, m.DEFAULT_PARAMS) - X, axis=2)[3]) > 0.05
