"""Emission: deterministic, current (gamodel generate --check), headers, splitting, derivation, imports."""

import importlib.util
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import symengine as se

from codegen import derive, emit
from gamodel.kinematics import chain
from gamodel.kinematics.parse import load_model

ROOT = Path(__file__).resolve().parents[1]


def run_cli(*args, env=None):
    return subprocess.run([sys.executable, "-m", "gamodel.cli", *args], cwd=ROOT, capture_output=True,
                          text=True, check=False, env={**os.environ, **(env or {})})


def cli(capsys, *args):
    from gamodel.cli import main
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_committed_generated_files_are_current(capsys):
    code, out, err = cli(capsys, "generate", "--check")
    assert code == 0, out + err
    assert "up to date" in out


def test_check_reports_stale_and_missing_files(tmp_path, capsys):
    for name in ("leg.py", "leg.c"):
        (tmp_path / name).write_text((ROOT / "generated" / name).read_text())
    code, out, _ = cli(capsys, "generate", "leg", "two_legs", "--out", str(tmp_path), "--check")
    assert code == 1 and "two_legs.py: missing" in out and "leg.py:" not in out
    text = (tmp_path / "leg.py").read_text().replace("N_STATE = 11", "N_STATE = 12")
    (tmp_path / "leg.py").write_text(text)
    code, out, _ = cli(capsys, "generate", "leg", "--out", str(tmp_path), "--check")
    assert code == 1 and "leg.py: stale (+1 -1 lines" in out


def test_generate_writes_into_out_and_is_deterministic_across_hash_seeds(tmp_path, capsys):
    code, _, err = cli(capsys, "generate", "two_legs", "--out", str(tmp_path / "a"))
    assert code == 0, err
    res = run_cli("generate", "two_legs", "--out", str(tmp_path / "b"), env={"PYTHONHASHSEED": "12345"})
    assert res.returncode == 0, res.stderr
    outs = [{p.name: p.read_bytes() for p in (tmp_path / k).iterdir()} for k in "ab"]
    assert outs[0] == outs[1] and set(outs[0]) == {"two_legs.py", "two_legs.c"}
    assert outs[0]["two_legs.py"] == (ROOT / "generated" / "two_legs.py").read_bytes()
    assert outs[0]["two_legs.c"] == (ROOT / "generated" / "two_legs.c").read_bytes()


def test_bad_backend_is_a_one_line_error(capsys):
    code, _, err = cli(capsys, "generate", "leg", "--backend", "fortran", "--check")
    assert code == 2 and "--backend must be a comma-separated subset" in err and err.count("\n") == 1


def test_header_names_source_hash_version_and_command():
    model = load_model("two_legs")
    for name, text in emit.emit(model).items():
        head = "\n".join(text.splitlines()[:6])
        assert "generated, do not edit" in head and model.source_sha256 in head
        assert emit.GENERATOR_VERSION in head and "gamodel generate two_legs" in head
        assert "Operation counts" in head


def test_runtime_does_not_import_symbolic_packages():
    code = ("import sys, numpy as np; import gamodel.runtime.loader as m; g = m.load('two_legs'); "
            "q = np.zeros(g.N_STATE); q[2] = 1; g.measure(q, np.zeros((0, 21))); g.c.markers(q); "
            "bad = [k for k in ('sympy', 'symengine', 'jinja2', 'codegen') if k in sys.modules]; print(bad)")
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert res.stdout.strip() == "[]"


def test_small_chunks_split_functions_and_stay_correct(tmp_path, monkeypatch):
    monkeypatch.setattr(emit, "CHUNK_NODES", 50)
    model = load_model("two_legs")
    plan = emit.make_plan(model)
    assert len(plan.kernels["markers_jacobian"]) == len(model.markers)  # one function per marker
    path = tmp_path / "split.py"
    path.write_text(emit.emit(model, backends=("python",), plan=plan)["two_legs.py"])
    spec = importlib.util.spec_from_file_location("split_two_legs", path)
    g = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(g)
    q = np.random.default_rng(2).uniform(-1, 1, g.N_STATE)
    assert np.abs(g.markers(q) - chain.reference(model, q)[1]).max() < 1e-13
    fresh = importlib.import_module("generated.two_legs")
    assert np.abs(g.markers_jacobian(q) - fresh.markers_jacobian(q)).max() < 1e-13


def test_dual_numbers_follow_the_chain_rule():
    x, y = se.symbols("x y")
    a, b = derive.Dual(x, {0: se.Integer(1)}), derive.Dual(y, {1: se.Integer(1)})
    f = (a * b + 3) / (1 + a) - 2 * b
    vals = {x: 0.7, y: -1.3}
    expect = ((0.7 * -1.3 + 3) / 1.7 + 2.6)
    assert math.isclose(float(se.sympify(f.v).subs(vals)), expect)
    dfx = (-1.3 * 1.7 - (0.7 * -1.3 + 3)) / 1.7 ** 2
    assert math.isclose(float(se.sympify(f.d[0]).subs(vals)), dfx)
    assert math.isclose(float(se.sympify(f.d[1]).subs(vals)), 0.7 / 1.7 - 2)


def test_one_sin_and_one_cos_per_angle():
    model = load_model("full_body")
    text = (ROOT / "generated" / "full_body.py").read_text()  # current: see the --check test
    body = text[text.index("def _markers_jacobian_0"):text.index("def _markers_jacobian_1")]
    for k in range(3, len(model.state_names)):
        assert body.count(f"cos(q[{k}])") <= 1 and body.count(f"sin(q[{k}])") <= 1
    assert "cos(t" not in text and "sin(t" not in text and "**" not in text


def test_load_yaml_generates_into_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("GAMODEL_CACHE", str(tmp_path / "cache"))
    from gamodel.runtime import loader as runtime
    from gamodel.kinematics.spec import standard_model_path
    src = tmp_path / "myleg.yaml"
    src.write_text(standard_model_path("leg").read_text())
    g = runtime.load(src)
    ref = importlib.import_module("generated.leg")
    q = np.linspace(-0.5, 0.5, ref.N_STATE)
    assert np.array_equal(g.markers(q), ref.markers(q))
    assert runtime.load(src) is g
    with pytest.raises(Exception, match="packaged model name"):
        runtime.load(tmp_path / "nope.yaml")


def oblique_model():
    """Non-axis-aligned rods and hinge axes, another Euler order, a fixed joint, proximal markers."""
    from gamodel.kinematics.spec import Joint, Marker, Model, Origin, Scalar, Segment
    d1 = tuple(np.array([0.3, -0.2, -0.93]) / np.linalg.norm([0.3, -0.2, -0.93]))
    ax = tuple(np.array([0.2, 0.95, 0.1]) / np.linalg.norm([0.2, 0.95, 0.1]))
    segs = (
        Segment("rod", "o", Scalar(0.2, True, "rod.length"), (0.0, 0.6, 0.8),
                Joint("swing", "xz", None, ("rod_x", "rod_z")), 0.05),
        Segment("upper", "rod", Scalar(0.5), d1, Joint("ball", "zyx", None, ("u_z", "u_y", "u_x")), 0.05),
        Segment("lower", "upper", Scalar(0.4, True, "lower.length"), (0.6, 0.0, -0.8),
                Joint("hinge", "", ax, ("l_angle",)), 0.04),
        Segment("tip", "lower", Scalar(0.1), (1.0, 0.0, 0.0), Joint("fixed"), 0.02),
    )
    z = Scalar(0.0)
    marks = (Marker("m_tip", "tip"), Marker("m_low", "lower", "proximal", (Scalar(0.03, True, "m_low.offset_x"), z, Scalar(-0.01))),
             Marker("m_rod", "rod"))
    return Model("oblique", Origin("o"), segs, marks)


def test_oblique_model_generates_correct_code(tmp_path):
    model = oblique_model()
    files = emit.emit(model, backends=("python",))
    path = tmp_path / "oblique.py"
    path.write_text(files["oblique.py"])
    spec = importlib.util.spec_from_file_location("oblique_gen", path)
    g = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(g)
    rng = np.random.default_rng(4)
    for _ in range(100):
        q, p = rng.uniform(-1.5, 1.5, g.N_STATE), g.DEFAULT_PARAMS * rng.uniform(0.5, 1.5, g.N_PARAM)
        joints, marks = chain.reference(model, q, p)
        assert np.abs(g.markers(q, p) - marks).max() < 1e-13
        assert np.abs(g.joints(q, p) - joints).max() < 1e-13
    h = 1e-6
    fd = np.stack([(g.markers(q + h * e, p) - g.markers(q - h * e, p)) / (2 * h) for e in np.eye(g.N_STATE)], -1)
    assert np.abs(fd - g.markers_jacobian(q, p)).max() < 1e-7


def test_load_of_a_standard_yaml_path_uses_the_committed_module():
    from gamodel.runtime import loader as runtime
    from gamodel.kinematics.spec import standard_model_path
    assert runtime.load(standard_model_path("two_legs")) is importlib.import_module("generated.two_legs")
