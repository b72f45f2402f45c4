"""Emit generated/<model>.py and <model>.c from a Model (jinja2 templates in codegen/templates).

Output is deterministic (same model, byte-identical text): kernels are printed from one cse per
function with sorted terms, and every name taken from the YAML goes through the escaping helpers of
:mod:`codegen.printers`.
"""

from __future__ import annotations

import keyword
import hashlib
import math
import re
from dataclasses import dataclass
from pathlib import Path

import jinja2

from codegen import derive, measure, printers, projection
from codegen.sources import regen_command
from gamodel.kinematics import chain
from gamodel.errors import ModelError
from gamodel.kinematics.spec import Model

GENERATOR_VERSION = "0.2.0"
CHUNK_NODES = 1500  # expression-DAG nodes per emitted function (keeps gcc -O2 fast on big models)
PROJECTION_FILE = "projection_kernels.py"  # the Python projection kernels (gamodel/vision/ by default)
KINDS = ("markers", "markers_jacobian", "params_jacobian", "joints")
_ENV = jinja2.Environment(loader=jinja2.FileSystemLoader(str(Path(__file__).parent / "templates")),
                          keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                          undefined=jinja2.StrictUndefined, autoescape=False)


@dataclass
class Plan:
    """Kernels per kind (several when the model is split) and the Derivation they came from."""

    deriv: derive.Derivation
    kernels: dict  # kind -> list[derive.Kernel]
    groups: list  # marker index ranges, one per chunk


def safe_stem(name: str) -> str:
    """File/module stem for a model name: the name if it is a plain identifier, else a hashed stand-in."""
    if (re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]{0,63}", name) and not keyword.iskeyword(name)
            and not name.startswith("__")):  # __init__, __main__: a package's own files
        return name
    return "model_" + hashlib.sha256(name.encode("utf-8", "surrogatepass")).hexdigest()[:12]


def check_values(model: Model) -> None:
    """Every numeric value that reaches generated code must be finite, and every direction and
    axis a unit vector (ModelError otherwise): the last guard behind the parser's checks."""
    where = [(f"segments[{i}].length", s.length.value) for i, s in enumerate(model.segments)]
    where += [(f"segments[{i}].direction", v) for i, s in enumerate(model.segments) for v in s.direction]
    where += [(f"segments[{i}].joint.axis", v) for i, s in enumerate(model.segments) for v in (s.joint.axis or ())]
    where += [(f"markers[{i}].offset", c.value) for i, m in enumerate(model.markers) for c in m.offset]
    for key, value in where:
        if not math.isfinite(float(value)):
            raise ModelError(f"must be a finite number (got {value!r})", file=model.source, key=key)
    units = [(f"segments[{i}].direction", s.direction) for i, s in enumerate(model.segments)]
    units += [(f"segments[{i}].joint.axis", s.joint.axis) for i, s in enumerate(model.segments) if s.joint.axis]
    for key, vec in units:  # the parser normalises them; 1e308 components would overflow to 0
        if not abs(math.hypot(*vec) - 1.0) < 1e-6:
            raise ModelError(f"must be a unit vector (got {list(vec)})", file=model.source, key=key)


def make_plan(model: Model) -> Plan:
    """Derive, split markers into chunks by expression size, and run one cse per emitted function."""
    check_values(model)
    d = derive.derive(model)
    groups = _groups(d)
    kernels = {kind: [derive.kernel(f"{kind}_{g}", _items(d, kind, lo, hi))
                      for g, (lo, hi) in enumerate(groups)] for kind in KINDS[:3]}
    kernels["joints"] = [derive.kernel("joints_0", list(enumerate(d.joints)))]
    return Plan(d, kernels, groups)


def _items(d: derive.Derivation, kind: str, lo: int, hi: int) -> list:
    """[(flat output index, expr)] of markers lo..hi-1 for one kind (layouts as in gamodel.runtime.backend.Backend)."""
    n, m, npar = d.n_state, len(d.markers) // 3, d.n_param
    pos = [(i, d.markers[i]) for i in range(3 * lo, 3 * hi)]
    if kind == "markers":
        return pos
    if kind == "markers_jacobian":
        return pos + [(3 * m + i, d.dq[i]) for i in range(3 * lo * n, 3 * hi * n)]
    return [(i, d.dp[i]) for i in range(3 * lo * npar, 3 * hi * npar)]


def _groups(d: derive.Derivation) -> list:
    n, m = d.n_state, len(d.markers) // 3
    sizes = [derive.dag_size(d.markers[3 * k:3 * k + 3] + d.dq[3 * k * n:3 * (k + 1) * n]) for k in range(m)]
    groups, lo, acc = [], 0, 0
    for k, size in enumerate(sizes):
        if k > lo and acc + size > CHUNK_NODES:
            groups.append((lo, k))
            lo, acc = k, 0
        acc += size
    groups.append((lo, m))
    return groups if m else [(0, 0)]


# ---------------------------------------------------------------------------- rendering

def render_kernel(k: derive.Kernel, lang: str, out: str = "out") -> dict:
    """One kernel's body as printed statements (trig, temporaries, writes into ``out``) and the
    number of operations printed (a cos or sin counts one)."""
    pr = printers.Printer(lang)
    decl, end = ("const double ", ";") if lang == "c" else ("", "")
    lines = [f"{decl}{f}{i} = {fn}(q[{i}]){end}" for i in k.trig for f, fn in (("c", "cos"), ("s", "sin"))]
    lines += [f"{decl}{name} = {pr(e)}{end}" for name, e in k.temps]
    lines += [f"{out}[{i}] = {pr(e)}{end}" for i, e in k.outs]
    return {"name": k.name, "lines": lines, "zeros": k.zeros, "ops": pr.ops + 2 * len(k.trig)}


def context(model: Model, plan: Plan, lang: str, regen: str) -> dict:
    """Template variables (all user text already escaped for ``lang``)."""
    esc = printers.py_string if lang == "py" else printers.c_string
    kernels = {kind: [render_kernel(k, lang) for k in ks] for kind, ks in plan.kernels.items()}
    ops = {kind: sum(k["ops"] for k in ks) for kind, ks in kernels.items()}
    rows = chain.segment_rows(model)
    return {
        "name": esc(model.name), "name_comment": printers.comment(model.name),
        "source_comment": printers.comment(Path(model.source).name),
        "sha": printers.comment(model.source_sha256), "sha_literal": esc(model.source_sha256),
        "version": GENERATOR_VERSION, "regen": printers.comment(regen),
        "kernels": kernels, "ops": ops, "kinds": KINDS,
        "n_state": plan.deriv.n_state, "n_param": plan.deriv.n_param,
        "n_marker": len(model.markers), "n_segment": len(model.segments),
        "state_names": [esc(s) for s in model.state_names],
        "param_names": [esc(s) for s in model.param_names],
        "marker_names": [esc(s) for s in model.marker_names],
        "default_params": [_num(s.value) for s in model.params],
        "marker_segment": [model.segment_index(mk.segment) for mk in model.markers],
        "segments": [{"name": esc(s.name), "parent": esc(s.parent), "proximal": r[0], "distal": r[1],
                      "radius": _num(s.radius), "joint": esc(s.joint.type), "states": (sl.start, sl.stop)}
                     for s, r, sl in zip(model.segments, rows, chain.state_slices(model))],
        "limits": _limits(model), "noise": _noise(model), "gauge": _gauge(model),
        "gauge_sigma": _num(model.origin.gauge_sigma), "can_turn": model.can_turn,
        "measurement_noise": _num(model.measurement_noise),
    }


def _num(x) -> str:
    x = float(x)
    if math.isinf(x):
        return "_INF" if x > 0 else "-_INF"
    return repr(x)


def _limits(model: Model) -> list:
    rows = [("-_INF", "_INF")] * 3
    for joint in model.joints:
        lim = list(joint.limits) + [(-math.inf, math.inf)] * joint.dof
        rows += [(_num(lo), _num(hi)) for lo, hi in lim[:joint.dof]]
    return rows


def _gauge(model: Model) -> list:
    """The gauge row (N_STATE coefficients: the mean of the gauge angles), or none."""
    names = list(model.state_names)
    row = [0.0] * len(names)
    for g in model.origin.gauge:
        row[names.index(g)] += 1.0 / len(model.origin.gauge)
    return [[_num(c) for c in row]] if model.origin.gauge else []


def _noise(model: Model) -> list:
    out = [_num(model.origin.noise)] * 3
    for joint in model.joints:
        vals = list(joint.noise) + [1.0] * joint.dof
        out += [_num(v) for v in vals[:joint.dof]]
    return out


def emit(model: Model, backends=("python", "c"), regen: str | None = None, plan: Plan | None = None) -> dict:
    """{file name: text} for the requested backends (``<stem>.py`` always, ``<stem>.c`` with "c")."""
    plan = plan or make_plan(model)
    stem = safe_stem(model.name)
    regen = regen or regen_command(model.source)
    try:
        files = {f"{stem}.py": _ENV.get_template("module.py.j2").render(context(model, plan, "py", regen))}
        if "c" in backends:
            files[f"{stem}.c"] = _ENV.get_template("module.c.j2").render(c_context(model, plan, regen))
    except printers.NonFinite as err:  # the last guard: no nan/inf constant reaches a kernel
        raise ModelError(f"derives a constant that is not finite ({err}); are lengths, offsets or "
                         f"axes extreme?", file=model.source) from None
    return files


def c_context(model: Model, plan: Plan, regen: str) -> dict:
    """Template variables of the C module: the kernels, the projection and chain-rule kernels, op counts."""
    ctx = context(model, plan, "c", regen)
    ctx["projection"] = [render_kernel(k, "c") for k in measure.projection_kernels()]
    ctx["chains"] = [render_kernel(k, "c", "H") for k in measure.chain_kernels(plan.deriv)]
    ctx["proj_ops"] = ctx["projection"][1]["ops"]
    chain_ops = [k["ops"] for k in ctx["chains"]]
    ctx["measure_ops"] = [measure.measure_ops(ctx["ops"]["markers_jacobian"], ctx["proj_ops"], chain_ops,
                                              len(model.markers), n_cam) for n_cam in (1, 2, 3)]
    return ctx


def emit_projection(regen: str = "gamodel generate") -> dict:
    """{PROJECTION_FILE: text}: the projection kernels as Python, run by gamodel.vision.projection."""
    sha = projection.source_sha256()
    ctx = {"kernels": [render_kernel(k, "py") for k in measure.projection_kernels()],
           "sha": printers.comment(sha), "sha_literal": printers.py_string(sha),
           "version": GENERATOR_VERSION, "regen": printers.comment(regen), "n_packed": projection.N_PACKED}
    return {PROJECTION_FILE: _ENV.get_template("projection.py.j2").render(ctx)}
