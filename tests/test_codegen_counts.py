"""The measurement is printed, not hand-written: the C template holds no arithmetic, the projection
kernels are one derivation printed for C and Python, and every op count is the printer's count of
what it printed."""

import hashlib
import re
from pathlib import Path

import numpy as np
import pytest

from codegen import emit, projection
from gamodel.kinematics.parse import load_model
from gamodel.vision import projection_kernels

ROOT = Path(__file__).resolve().parents[1]
TEMPLATES = ROOT / "codegen" / "templates"
_NUMBER = re.compile(r"(?<![A-Za-z_\d])\d+(\.\d*)?(e[+-]?\d+)?")


def printed_ops(lines) -> int:
    """Arithmetic operations in printed statements, counted from the text alone: operators on the
    right-hand sides (numbers and array indices removed first) plus one per cos, sin, sqrt, pow."""
    total = 0
    for line in lines:
        rhs = re.sub(r"\[\d+\]", "", line.split("=", 1)[1])
        rhs = _NUMBER.sub("N", rhs)
        total += sum(rhs.count(ch) for ch in "+-*/") + len(re.findall(r"\b(cos|sin|sqrt|pow)\(", rhs))
    return total


def c_functions(text: str) -> list:
    """[(reported ops, body statements)] of every C function preceded by an ``N operations`` comment."""
    pattern = re.compile(r"/\* (\d+) operations \*/\nstatic void \w+\([^)]*\)\n\{\n(.*?)\n\}", re.S)
    out = []
    for m in pattern.finditer(text):
        body = [ln.strip() for ln in m[2].splitlines()]
        out.append((int(m[1]), [ln for ln in body if "=" in ln and not ln.startswith(("memset", "(void)"))]))
    return out


@pytest.mark.parametrize("name", ["leg", "two_legs"])
def test_c_op_counts_are_what_was_printed(name):
    text = (ROOT / "generated" / f"{name}.c").read_text()
    funcs = c_functions(text)
    assert len(funcs) > 4
    for reported, body in funcs:
        assert reported == printed_ops(body)


def test_measure_op_count_in_the_header_adds_up():
    text = (ROOT / "generated" / "two_legs.c").read_text()
    head = "\n".join(text.splitlines()[:8])
    per_cam = re.search(r"cameras\): (\d+) / (\d+) / (\d+) operations", head).groups()
    proj = int(re.search(r"markers_jacobian \+ (\d+) per projection", head)[1])
    mj = int(re.search(r"markers_jacobian (\d+)", head)[1])
    counts = {m[2]: int(m[1]) for m in re.finditer(r"/\* (\d+) operations \*/\nstatic void (\w+)", text)}
    chains = sum(v for k, v in counts.items() if k.startswith("chain_m"))
    n_marker = len(load_model("two_legs").markers)
    assert proj == counts["project_jacobian"]
    assert [int(x) for x in per_cam] == [mj + k * (n_marker * proj + chains) for k in (1, 2, 3)]


def test_python_projection_counts_are_what_was_printed():
    text = (ROOT / "gamodel" / "vision" / "projection_kernels.py").read_text()
    for name, reported in projection_kernels.OP_COUNTS.items():
        body = text.split(f"def {name}(")[1].split("\n\n")[0].splitlines()[1:]
        assert reported == printed_ops(body)


def test_the_c_template_holds_no_math():
    text = (TEMPLATES / "module.c.j2").read_text()
    code = re.sub(r"/\*.*?\*/", "", re.sub(r"\{[{%#].*?[}%#]\}", "", text, flags=re.S), flags=re.S)
    assert not re.search(r"\d\.\d|\b(cos|sin|sqrt|pow|fabs)\(", code)
    assert not re.search(r"\b(double|const double)\s+\w+\s*=", code)  # no computed locals


def test_c_and_python_print_the_same_projection():
    c = (ROOT / "generated" / "leg.c").read_text()
    c_body = [b for _, b in c_functions(c)]
    py = (ROOT / "gamodel" / "vision" / "projection_kernels.py").read_text()
    for name in ("project", "project_jacobian"):
        lines = py.split(f"def {name}(")[1].split("\n\n")[0].splitlines()[1:]
        as_c = [f"const double {ln.strip()};" if ln.strip().startswith("t") else f"{ln.strip()};" for ln in lines]
        assert as_c in c_body


def test_projection_kernels_header_and_currency():
    sha = hashlib.sha256((ROOT / "codegen" / "projection.py").read_bytes()).hexdigest()
    text = (ROOT / "gamodel" / "vision" / "projection_kernels.py").read_text()
    head = "\n".join(text.splitlines()[:6])
    assert "generated, do not edit" in head and sha in head and emit.GENERATOR_VERSION in head
    assert "gamodel generate" in head and projection_kernels.SOURCE_SHA256 == sha
    assert emit.emit_projection()[emit.PROJECTION_FILE] == text


def test_projection_jacobian_equals_central_differences():
    from gamodel.vision.camera import pack_cameras, ring_rig
    from gamodel.vision.projection import project, project_jacobian
    cam = pack_cameras(ring_rig(1, 3.0, 1.0, look_at=(0.0, 0.0, 1.0)))[0]
    cam[4:9] = [-0.25, 0.09, 0.0015, -0.0008, -0.02]
    X = np.random.default_rng(7).uniform([-0.5, -0.5, 0.5], [0.5, 0.5, 1.5], (20, 3))
    uv, D = project_jacobian(X, cam)
    h = 1e-6
    fd = np.stack([(project(X + h * e, cam) - project(X - h * e, cam)) / (2 * h) for e in np.eye(3)], -1)
    assert np.abs(uv - project(X, cam)).max() < 1e-9 and np.abs(D - fd).max() < 1e-4  # other kernel, other cse


def test_derivation_inputs_are_the_packed_camera_and_the_point():
    names = {str(s) for k in projection.kernels().values() for _, e in k.temps + k.outs for s in e.free_symbols}
    assert names <= {f"cam{i}" for i in range(21)} | {f"X{j}" for j in range(3)} | {f"t{i}" for i in range(99)}


def test_projection_kernels_are_deterministic_across_hash_seeds():
    import os
    import subprocess
    import sys
    code = "from codegen import emit; print(emit.emit_projection()[emit.PROJECTION_FILE], end='')"
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONHASHSEED": "4242"})
    assert res.stdout == (ROOT / "gamodel" / "vision" / "projection_kernels.py").read_text()
