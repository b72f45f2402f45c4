"""Names from YAML are data: any name yields valid, harmless Python and C (hypothesis)."""

import io
import re
import shutil
import subprocess
import tokenize

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from codegen import emit, printers
from gamodel.kinematics.spec import Joint, Marker, Model, Origin, Scalar, Segment

HOSTILE = ["x); import os #", '"; system("rm -rf /"); "', "'''", '\\', "a\nb", "*/ int x; /*", "??/",
           "é😀\u2028", "\x00", "{{ name }}", "%s", "q[0]", "__import__('os')"]
names = st.one_of(st.sampled_from(HOSTILE), st.text(min_size=1, max_size=12))


def model_with(n):
    """A small model (ball + hinge + swing + estimated parameters) whose every name is derived from n."""
    n = [f"{x}#{i}" for i, x in enumerate(n)]  # unique, as the loader requires
    seg = [n[1], n[2] + "\u0001", n[3] + "\u0002"]
    segs = (
        Segment(seg[0], n[0], Scalar(0.4, True, n[4]), (0.0, 0.0, -1.0),
                Joint("ball", "yxz", None, (n[5], n[5] + "1", n[5] + "2"), ((-1.0, 1.0),) * 3, (1.0,) * 3), 0.05),
        Segment(seg[1], seg[0], Scalar(0.3), (1.0, 0.0, 0.0),
                Joint("hinge", "", (0.0, 0.0, 1.0), (n[6],), ((0.0, 2.0),), (2.0,)), 0.04),
        Segment(seg[2], n[0], Scalar(0.1), (0.0, 1.0, 0.0),
                Joint("swing", "xz", None, (n[7], n[7] + "1"), ((-0.5, 0.5),) * 2, (1.0, 1.0)), 0.04),
    )
    marks = (Marker(n[8], seg[1]), Marker(n[9], seg[0], "proximal", (Scalar(0.0), Scalar(0.02, True, n[10]), Scalar(0.0))),
             Marker(n[11], seg[2]))
    return Model(n[12], Origin(n[0]), segs, marks, source=n[13] + ".yaml", source_sha256=n[14])


BENIGN = model_with(["n"] * 15)


def py_skeleton(text):
    """The Python tokens that are code (strings and comments dropped)."""
    toks = tokenize.generate_tokens(io.StringIO(text).readline)
    return [t.string for t in toks if t.type not in (tokenize.STRING, tokenize.COMMENT, tokenize.NL)]


def c_skeleton(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r'"(?:\\.|[^"\\\n])*"', '""', text)


def test_escapes_are_plain():
    assert printers.c_string('a"b\\c\n*/') == '"a\\042b\\134c\\012\\052\\057"'
    assert "*/" not in printers.comment("x */ y") and "\n" not in printers.comment("a\nb")
    assert eval(printers.py_string("x'); import os #\u2028")) == "x'); import os #\u2028"
    assert emit.safe_stem("../../etc/passwd").startswith("model_") and emit.safe_stem("two_legs") == "two_legs"


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(names, min_size=15, max_size=15))
def test_hostile_names_give_valid_harmless_python(n):
    model = model_with(n)
    files = emit.emit(model, backends=("python",))
    (name, text), = files.items()
    assert re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*\.py", name)
    compile(text, name, "exec")
    benign = emit.emit(BENIGN, backends=("python",))[emit.safe_stem(BENIGN.name) + ".py"]
    assert py_skeleton(text) == py_skeleton(benign)  # names change only literals and comments
    ns = {"__name__": "hostile", "__file__": "/nonexistent/hostile.py"}
    exec(compile(text, name, "exec"), ns)
    assert ns["MODEL_NAME"] == model.name and ns["STATE_NAMES"] == model.state_names
    assert ns["MARKER_NAMES"] == model.marker_names and ns["SEGMENTS"][1]["name"] == model.segments[1].name


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no gcc")
@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(names, min_size=15, max_size=15))
def test_hostile_names_give_valid_harmless_c(tmp_path_factory, n):
    text = next(t for k, t in emit.emit(model_with(n)).items() if k.endswith(".c"))
    benign = emit.emit(BENIGN)[emit.safe_stem(BENIGN.name) + ".c"]
    assert c_skeleton(text) == c_skeleton(benign)
    path = tmp_path_factory.mktemp("c") / "m.c"
    path.write_text(text, encoding="utf-8")
    res = subprocess.run(["gcc", "-fsyntax-only", "-std=c99", "-Wall", "-Werror", str(path)],
                         capture_output=True, text=True, check=False)
    assert res.returncode == 0, res.stderr


values = st.floats(min_value=-1e300, max_value=1e300, allow_nan=False, allow_infinity=False)
positive = st.floats(min_value=1e-300, max_value=1e300)


def valued_model(v):
    """The benign model with hostile numbers: lengths, offsets, radii, limits, noise."""
    segs = list(BENIGN.segments)
    segs[0] = Segment(segs[0].name, segs[0].parent, Scalar(v[0], True, "len"), segs[0].direction,
                      Joint("ball", "yxz", None, ("a", "b", "c"), ((v[1], v[2]),) * 3, (v[3],) * 3), v[4])
    segs[1] = Segment(segs[1].name, segs[1].parent, Scalar(v[5]), segs[1].direction, segs[1].joint, v[6])
    marks = list(BENIGN.markers)
    marks[1] = Marker(marks[1].name, marks[1].segment, "distal", (Scalar(v[7]), Scalar(v[8], True, "off"), Scalar(v[9])))
    return Model("valued", Origin("o", noise=v[10]), tuple(segs), tuple(marks), measurement_noise=v[11])


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no gcc")
@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.tuples(positive, values, values, values, positive, positive, positive, values, values, values,
                 positive, positive))
def test_hostile_values_give_valid_code(tmp_path_factory, v):
    files = emit.emit(valued_model(v))
    ns = {"__name__": "valued", "__file__": "/nonexistent/valued.py"}
    exec(compile(files["valued.py"], "valued.py", "exec"), ns)
    assert ns["DEFAULT_PARAMS"][0] == v[0] and ns["DEFAULT_PARAMS"][1] == v[8]
    path = tmp_path_factory.mktemp("c") / "v.c"
    path.write_text(files["valued.c"], encoding="utf-8")
    res = subprocess.run(["gcc", "-fsyntax-only", "-std=c99", "-Wall", "-Werror", str(path)],
                         capture_output=True, text=True, check=False)
    assert res.returncode == 0, res.stderr


def test_non_finite_values_are_a_model_error():
    from gamodel.errors import ModelError
    bad = valued_model((1.0,) * 7 + (float("nan"),) + (1.0,) * 4)
    with pytest.raises(ModelError, match=r"markers\[1\]\.offset must be a finite number"):
        emit.emit(bad)
