"""Benchmark of the codegen core: generation and compile times, H + Jacobian speed, op counts.

``gamodel bench --only codegen`` gives its rows; ``main(quick=False)`` (``python -m
gamodel.bench.codegen``) prints one table. Workload: two_legs, 3 distorted cameras, H (48 x 17)
and y (48,) per state, one state per call from Python and a batch of 500 states per call.
References: CasADi-generated C of the same chain (casadi is a benchmark-only extra),
jax.jit(jacfwd) when jax is installed, and sympy.lambdify of the unsimplified expressions.
Times are medians over repeats.

Like gamodel/commands/generate.py this module imports codegen (lazily): it is a tool, not runtime.
"""

from __future__ import annotations

import importlib
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from gamodel.kinematics import chain
from gamodel.runtime import loader as runtime
from gamodel.vision.camera import pack_cameras, ring_rig
from gamodel.kinematics.parse import load_model

MODELS = ("leg", "two_legs", "two_arms", "full_body")
BATCH = 500


BEST: dict = {}  # id of the last timed closure -> fastest repeat (a hint of unloaded speed)


def timeit(fn, calls: int, repeats: int) -> float:
    """Median seconds per call of ``fn()`` over ``repeats`` loops of ``calls`` calls."""
    fn()
    runs = []
    for _ in range(repeats):
        t = time.perf_counter()
        for _ in range(calls):
            fn()
        runs.append((time.perf_counter() - t) / calls)
    BEST["last"] = min(runs)
    return statistics.median(runs)


def timed(label: str, fn, calls: int, repeats: int, note: str = "") -> tuple:
    """A table row (label, median s, note with the fastest repeat)."""
    median = timeit(fn, calls, repeats)
    best = f"fastest repeat {_fmt_s(BEST['last'])}"
    return label, median, f"{best}; {note}" if note else best


def workload(n: int = BATCH):
    """(two_legs generated module, cameras (3, 21) with distortion, q (17,), Q (n, 17))."""
    g = importlib.import_module("generated.two_legs")
    cams = pack_cameras(ring_rig(3, 4.0, 1.2, look_at=(0.0, 0.0, 1.0)))
    cams[:, 4:9] = [-0.2, 0.07, 0.001, -0.0006, -0.01]
    rng = np.random.default_rng(0)
    Q = rng.uniform(-0.6, 0.6, (n, g.N_STATE))
    Q[:, :3] = [0.0, 0.0, 1.0]
    return g, cams, Q[0].copy(), Q


# ---------------------------------------------------------------------------- generation

def generation_rows(quick: bool) -> list:
    """[(model, generation s, C compile s or None, C op counts dict)]."""
    from codegen import emit
    from codegen.cbuild import compile_seconds
    rows = []
    for name in MODELS:
        model = load_model(name)
        gen = timeit(lambda: emit.emit(model), 1, 1 if quick else 3)
        files = emit.emit(model)
        source = files[f"{name}.c"]
        compile_s = None
        if not quick or name == "two_legs":
            compile_s = compile_seconds(source)
        rows.append((name, gen, compile_s, _op_line(source)))
    return rows


def _op_line(c_source: str) -> str:
    """The op-count header lines of a generated C file, joined."""
    lines = [ln.strip(" *") for ln in c_source.splitlines()[4:7]]
    return " ".join(lines[0].split(":", 1)[1].split()) + "; measure 1/2/3 cams " + \
        lines[1].split(":", 1)[1].split("operations")[0].strip()


# ---------------------------------------------------------------------------- references

def casadi_function(n_cam: int = 3):
    """CasADi SX function (q, p, cams (21, n_cam)) -> (y, dense H) built from the same chain."""
    import casadi as ca
    model = load_model("two_legs")
    n, m = len(model.state_names), len(model.param_names)
    q, p, cams = ca.SX.sym("q", n), ca.SX.sym("p", m), ca.SX.sym("cams", 21, n_cam)
    _, X = chain.generic(model, [q[i] for i in range(n)], [p[j] for j in range(m)], cos=ca.cos, sin=ca.sin)
    ys = [uv for c in range(n_cam) for mk in X for uv in _sx_project(cams[:, c], mk)]
    y = ca.vertcat(*ys)
    H = ca.densify(ca.jacobian(y, q))
    return ca.Function("hfun", [q, p, cams], [y, H], {"cse": True})


def _sx_project(cam, X):
    R = [[cam[9 + 3 * i + j] for j in range(3)] for i in range(3)]
    xc = [R[i][0] * X[0] + R[i][1] * X[1] + R[i][2] * X[2] + cam[18 + i] for i in range(3)]
    x, y = xc[0] / xc[2], xc[1] / xc[2]
    k1, k2, p1, p2, k3 = (cam[4 + i] for i in range(5))
    r2 = x * x + y * y
    radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    return cam[0] * xd + cam[2], cam[1] * yd + cam[3]


def casadi_ops(f) -> int:
    """Arithmetic instructions of a CasADi function (inputs, outputs and constants excluded)."""
    import casadi as ca
    skip = {ca.OP_CONST, ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_PARAMETER}
    return sum(1 for k in range(f.n_instructions()) if f.instruction_id(k) not in skip)


_WRAP = """
static casadi_real w_{0}[{1}];
static casadi_int iw_{0}[{2}];
static const casadi_real *arg_{0}[{3}];
static casadi_real *res_{0}[{4}];
void call_{0}(const double *q, const double *p, const double *cams, double *y, double *H)
{{
    arg_{0}[0] = q;
    arg_{0}[1] = p;
    arg_{0}[2] = cams;
    res_{0}[0] = y;
    res_{0}[1] = H;
    {0}(arg_{0}, res_{0}, iw_{0}, w_{0}, 0);
}}
"""


def casadi_c(f, batch: int = BATCH):
    """Compile CasADi's generated C for ``f`` and ``f.map(batch)`` with a cffi API-mode wrapper."""
    import cffi
    fmap = f.map("hmap", "serial", batch, [1, 2], [])
    with tempfile.TemporaryDirectory() as tmp:
        import casadi as ca
        cg = ca.CodeGenerator("cas_h.c", {"with_header": False})
        cg.add(f)
        cg.add(fmap)
        cg.generate(tmp + "/")
        source = Path(tmp, "cas_h.c").read_text()
    for fn in (f, fmap):
        source += _WRAP.format(fn.name(), max(fn.sz_w(), 1), max(fn.sz_iw(), 1), max(fn.sz_arg(), 3),
                               max(fn.sz_res(), 2))
    ffi = cffi.FFI()
    ffi.cdef("void call_hfun(const double *, const double *, const double *, double *, double *);"
             "void call_hmap(const double *, const double *, const double *, double *, double *);")
    import hashlib
    name = "_gamodel_casadi_" + hashlib.sha256(source.encode()).hexdigest()[:16]
    ffi.set_source(name, source, extra_compile_args=["-O2"], libraries=["m"])
    folder = runtime.cache_dir() / "bench"
    folder.mkdir(parents=True, exist_ok=True)
    spec = importlib.util.spec_from_file_location(name, ffi.compile(tmpdir=str(folder)))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def casadi_callers(g, cams, mod):
    """(single(q), batch(Q)) closures calling CasADi's C like our lean path (fresh outputs)."""
    fb, lib = mod.ffi.from_buffer, mod.lib
    pd, cp = fb("double[]", g.DEFAULT_PARAMS), fb("double[]", cams)
    k = 2 * len(cams) * g.N_MARKER

    def single(q):
        y, H = np.empty(k), np.empty((g.N_STATE, k))  # CasADi writes H column-major
        lib.call_hfun(fb("double[]", q), pd, cp, fb("double[]", y), fb("double[]", H))
        return y, H.T

    def batch(Q):
        Y, H = np.empty((len(Q), k)), np.empty((len(Q), g.N_STATE, k))
        lib.call_hmap(fb("double[]", Q), pd, cp, fb("double[]", Y), fb("double[]", H))
        return Y, H.transpose(0, 2, 1)

    return single, batch


def sympy_lambdify(g, cams):
    """sympy.lambdify (numpy) of unsimplified y and Matrix.jacobian for the workload's cameras."""
    import sympy as sp
    model = load_model("two_legs")
    q = sp.symbols(f"q0:{g.N_STATE}")
    _, X = chain.generic(model, list(q), [float(v) for v in g.DEFAULT_PARAMS], cos=sp.cos, sin=sp.sin)
    ys = [uv for cam in cams for mk in X for uv in _sx_project([sp.Float(v) for v in cam], mk)]
    y = sp.Matrix(ys)
    f = sp.lambdify([q], [y, y.jacobian(q)], "numpy")
    return lambda x: f(x)


SYMPY_BUDGET = 240.0  # seconds allowed for building the sympy reference (Matrix.jacobian + lambdify)


def _sympy_row(budget: float) -> tuple:
    """Build and time the sympy.lambdify reference in a child process with a time budget."""
    import subprocess
    import sys
    cmd = [sys.executable, "-m", "gamodel.bench.codegen", "--sympy-child"]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=budget, check=True)
    except subprocess.TimeoutExpired:
        return ("sympy.lambdify (unsimplified)", None, f"Matrix.jacobian + lambdify did not finish in {budget:.0f} s")
    seconds, err, build = res.stdout.split()
    return ("sympy.lambdify (unsimplified)", float(seconds), f"build {float(build):.0f} s, max |H - ours| {float(err):.1e}")


def _sympy_child() -> None:
    g, cams, q, _ = workload()
    start = time.perf_counter()
    f = sympy_lambdify(g, cams)
    build = time.perf_counter() - start
    err = np.abs(np.asarray(f(q)[1], dtype=float) - g.c.measure(q, cams)[1]).max()
    print(timeit(lambda: f(q), 3, 3), err, build)


def jax_function(g, cams):
    """jax.jit(jacfwd) of the same model, or None when jax is not installed."""
    try:
        import jax
        import jax.numpy as jnp
    except ImportError:
        return None
    jax.config.update("jax_enable_x64", True)
    model = load_model("two_legs")
    p = [float(v) for v in g.DEFAULT_PARAMS]

    def ys(qv):
        _, X = chain.generic(model, [qv[i] for i in range(g.N_STATE)], p, cos=jnp.cos, sin=jnp.sin)
        return jnp.stack([uv for cam in cams for mk in X for uv in _sx_project(list(cam), mk)])

    both = jax.jit(lambda qv: (ys(qv), jax.jacfwd(ys)(qv)))
    return both, jax.jit(jax.vmap(lambda qv: (ys(qv), jax.jacfwd(ys)(qv))))


# ---------------------------------------------------------------------------- table

def speed_rows(quick: bool) -> tuple[list, list, dict]:
    """(single rows, batch rows, op counts): rows are (label, seconds or None, note)."""
    g, cams, q, Q = workload()
    reps, calls = (3, 300) if quick else (7, 3000)
    ref_y, ref_H = g.c.measure(q, cams)
    single = [timed("ours C (cffi)", lambda: g.c.measure(q, cams), calls, reps),
              timed("ours numpy", lambda: g.measure(q, cams), max(calls // 30, 10), reps)]
    batch = [timed("ours C", lambda: g.c.measure_jacobian_batch(Q, cams), 10, reps),
             timed("ours numpy", lambda: g.measure_jacobian_batch(Q, cams), 3, reps)]
    f = casadi_function()
    ops = {"ours": int(g.c and _measure_ops()), "casadi": casadi_ops(f)}
    cs, cb = casadi_callers(g, cams, casadi_c(f))
    note = f"max |H - ours| {np.abs(cs(q)[1] - ref_H).max():.1e}"
    single.append(timed("CasADi C (cffi, cse)", lambda: cs(q), calls, reps, note))
    batch.append(timed("CasADi C (map serial)", lambda: cb(Q), 10, reps,
                       f"max |H - ours| {np.abs(cb(Q)[1] - g.c.measure_jacobian_batch(Q, cams)[1]).max():.1e}"))
    _add_jax(single, batch, g, cams, q, Q, reps, ref_H)
    if quick:
        single.append(("sympy.lambdify (unsimplified)", None, "skipped in quick mode"))
    else:
        single.append(_sympy_row(SYMPY_BUDGET))
    batch.append(("sympy.lambdify", None, "not vectorisable (constant entries)"))
    return single, batch, ops


def _add_jax(single, batch, g, cams, q, Q, reps, ref_H) -> None:
    jx = jax_function(g, cams)
    if jx is None:
        single.append(("jax.jit(jacfwd)", None, "jax not installed"))
        batch.append(("jax.jit(vmap(jacfwd))", None, "jax not installed"))
        return
    one, many = jx
    single.append(("jax.jit(jacfwd)", timeit(lambda: [a.block_until_ready() for a in one(q)], 100, reps),
                   f"max |H - ours| {np.abs(np.asarray(one(q)[1]) - ref_H).max():.1e}"))
    batch.append(("jax.jit(vmap(jacfwd))", timeit(lambda: [a.block_until_ready() for a in many(Q)], 5, reps), ""))


def _measure_ops() -> int:
    text = Path(importlib.import_module("generated.two_legs").__file__).with_suffix(".c").read_text()
    line = next(ln for ln in text.splitlines()[:8] if "gam_measure_all" in ln)
    return int(line.split(":", 1)[1].split("/")[2].split()[0])


def _fmt_s(s) -> str:
    if s is None:
        return "-"
    for unit, k in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if s >= k or unit == "us":
            return f"{s / k:.3g} {unit}"
    return f"{s:.3g} s"


def table(gen_rows, single, batch, ops) -> str:
    import os
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "n/a"
    out = ["gamodel codegen benchmark: two_legs, 3 cameras with distortion, y (48,) + H (48 x 17); "
           f"batch {BATCH} states; medians over repeats; load average {load} on {os.cpu_count()} cpus",
           f"{'section':<18} {'item':<32} {'value':>12} {'x best':>8}  note", "-" * 110]
    for name, gen, comp, opline in gen_rows:
        out.append(f"{'generation':<18} {name:<32} {_fmt_s(gen):>12} {'':>8}  C ops: {opline}")
    for name, gen, comp, _ in gen_rows:
        out.append(f"{'C compile (gcc)':<18} {name:<32} {_fmt_s(comp):>12} {'':>8}  "
                   f"{'' if comp is not None else 'skipped in quick mode'}")
    for title, rows in (("H+J single call", single), (f"H+J batch {BATCH}", batch)):
        best = min(s for _, s, _ in rows if s is not None)
        for label, s, note in rows:
            ratio = f"{s / best:.2f}" if s is not None else "-"
            out.append(f"{title:<18} {label:<32} {_fmt_s(s):>12} {ratio:>8}  {note}")
    best = min(ops.values())
    for label, key in (("ours: gam_measure_all (3 cams)", "ours"), ("CasADi (cse) y + H", "casadi")):
        out.append(f"{'op count':<18} {label:<32} {ops[key]:>12} {ops[key] / best:>8.2f}")
    return "\n".join(out)


def main(quick: bool = False) -> int:
    """Run everything and print one table."""
    gen_rows = generation_rows(quick)
    single, batch, ops = speed_rows(quick)
    print(table(gen_rows, single, batch, ops))
    return 0


if __name__ == "__main__":
    import sys
    if "--sympy-child" in sys.argv[1:]:
        _sympy_child()
        raise SystemExit(0)
    raise SystemExit(main(quick="--quick" in sys.argv[1:]))
