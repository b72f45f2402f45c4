"""codegen owns generation: ``python -m codegen`` is ``gamodel generate``; without the [codegen]
extra both it and loading an ungenerated YAML fail with one line naming the extra."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from gamodel.errors import ModelError

ROOT = Path(__file__).resolve().parents[1]
HINT = "pip install 'gamodel[codegen]'"


def run(args, env=None):
    return subprocess.run([sys.executable, *args], cwd=ROOT, capture_output=True, text=True, check=False,
                          env={**os.environ, **(env or {})})


def blocked_env(tmp_path) -> dict:
    """PYTHONPATH with a stand-in symengine that fails to import, as when the extra is missing."""
    fake = tmp_path / "blocked" / "symengine"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ModuleNotFoundError(\"No module named 'symengine'\", name='symengine')\n")
    return {"PYTHONPATH": os.pathsep.join([str(fake.parent), str(ROOT), os.environ.get("PYTHONPATH", "")])}


def test_python_m_codegen_is_gamodel_generate(tmp_path):
    a = run(["-m", "codegen", "leg", "--out", str(tmp_path / "a")])
    b = run(["-m", "gamodel.cli", "generate", "leg", "--out", str(tmp_path / "b")])
    assert a.returncode == b.returncode == 0, a.stderr + b.stderr
    files = [{p.name: p.read_bytes() for p in (tmp_path / k).iterdir()} for k in "ab"]
    assert files[0] == files[1] and set(files[0]) == {"leg.py", "leg.c"}
    check = [run(["-m", "codegen", "leg", "two_legs", "--out", str(tmp_path / "a"), "--check"]),
             run(["-m", "gamodel.cli", "generate", "leg", "two_legs", "--out", str(tmp_path / "a"), "--check"])]
    assert [c.returncode for c in check] == [1, 1]
    assert check[0].stdout == check[1].stdout and "two_legs.py: missing" in check[0].stdout


def test_python_m_codegen_errors_are_one_line_exit_2():
    for args in (["leg", "--backend", "fortran"], ["--no-such-flag"], ["no_such_model.yaml"]):
        res = run(["-m", "codegen", *args])
        assert res.returncode == 2 and res.stderr.count("\n") == 1, res.stderr
        assert res.stderr.startswith("python -m codegen: error: ")


def test_generate_without_the_extra_names_it(tmp_path):
    env = blocked_env(tmp_path)
    for cmd in (["-m", "gamodel.cli", "generate", "leg", "--check"], ["-m", "codegen", "leg", "--check"]):
        res = run(cmd, env)
        assert res.returncode == 2 and res.stderr.count("\n") == 1, res.stderr
        assert HINT in res.stderr and "missing: symengine" in res.stderr


def test_the_cli_still_lists_generate_without_the_extra(tmp_path):
    res = run(["-m", "gamodel.cli", "generate", "--help"], blocked_env(tmp_path))
    assert res.returncode == 0 and "--check" in res.stdout


def test_loading_an_ungenerated_yaml_without_the_extra_names_it(tmp_path, monkeypatch):
    from gamodel.kinematics.spec import standard_model_path
    from gamodel.runtime import loader
    for key, value in blocked_env(tmp_path).items():
        monkeypatch.setenv(key, value)
    monkeypatch.setenv("GAMODEL_CACHE", str(tmp_path / "cache"))
    src = tmp_path / "myleg.yaml"
    src.write_text(standard_model_path("leg").read_text())
    with pytest.raises(ModelError) as err:
        loader.load(src)
    assert HINT in str(err.value) and "\n" not in str(err.value)
    assert str(err.value).startswith(f"{src}: code generation needs")
