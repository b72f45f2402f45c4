"""Symbolic derivation: Model + rotor chain on symbols -> marker positions, joints and Jacobians.

Engine: symengine, a compiled engine that builds and cse's these expressions far faster than
sympy (docs/codegen.md). The chain of :func:`gamodel.kinematics.chain.generic` runs on
:class:`Dual` numbers whose value and tangent entries are symengine expressions: this is the
forward-mode chain rule on the shared expression graph (no ``Matrix.jacobian``). Each joint angle
``q_k`` enters only through the symbols ``c_k = cos q_k`` and ``s_k = sin q_k`` (one cos and one
sin per angle, with ``dc_k = -s_k dq_k``, ``ds_k = c_k dq_k``); the emitted code computes them
first. Common subexpressions are eliminated once per emitted function (:func:`kernel`).
"""

from __future__ import annotations

from dataclasses import dataclass

import symengine as se

from gamodel.kinematics import chain
from gamodel.kinematics.spec import Model


class Dual:
    """Value + sparse tangent ``{variable index: derivative}`` over symengine expressions."""

    __slots__ = ("v", "d")

    def __init__(self, v, d=None):
        self.v, self.d = v, d or {}

    def __add__(self, o):
        if not isinstance(o, Dual):
            return Dual(self.v + o, self.d)
        d = dict(self.d)
        for k, x in o.d.items():
            d[k] = d[k] + x if k in d else x
        return Dual(self.v + o.v, d)

    __radd__ = __add__

    def __neg__(self):
        return Dual(-self.v, {k: -x for k, x in self.d.items()})

    def __sub__(self, o):
        return self + (-o)

    def __rsub__(self, o):
        return (-self) + o

    def __mul__(self, o):
        if not isinstance(o, Dual):
            return Dual(self.v * o, {k: x * o for k, x in self.d.items()})
        d = {k: x * o.v for k, x in self.d.items()}
        for k, x in o.d.items():
            d[k] = d[k] + self.v * x if k in d else self.v * x
        return Dual(self.v * o.v, d)

    __rmul__ = __mul__

    def __rtruediv__(self, o):
        inv = 1 / self.v
        minus_sq = -o * inv * inv
        return Dual(o * inv, {k: minus_sq * x for k, x in self.d.items()})

    def __truediv__(self, o):
        return self * (1 / o) if not isinstance(o, Dual) else self * o.__rtruediv__(1)


@dataclass
class Derivation:
    """Flat symbolic outputs of one model (row-major as the generated arrays).

    markers: (3 N_MARKER,); dq: (3 N_MARKER N_STATE,); dp: (3 N_MARKER N_PARAM,);
    joints: (3 (N_SEGMENT + 1),). Symbols: ``q<k>``, ``p<j>``, ``c<k>``/``s<k>`` (cos/sin of q_k).
    """

    model: Model
    n_state: int
    n_param: int
    markers: list
    dq: list
    dp: list
    joints: list


def derive(model: Model) -> Derivation:
    """Run the generic chain on dual symbols and flatten values and tangents."""
    n, m = len(model.state_names), len(model.param_names)
    q = [Dual(se.Symbol(f"q{k}"), {k: se.Integer(1)}) for k in range(n)]
    p = [Dual(se.Symbol(f"p{j}"), {n + j: se.Integer(1)}) for j in range(m)]
    trig = _trig_functions(q)
    points, marks = chain.generic(model, q, p, cos=trig[0], sin=trig[1])
    flat = [_as_dual(x) for row in marks for x in row]
    return Derivation(
        model, n, m,
        markers=[x.v for x in flat],
        dq=[x.d.get(k, se.Integer(0)) for x in flat for k in range(n)],
        dp=[x.d.get(n + j, se.Integer(0)) for x in flat for j in range(m)],
        joints=[_as_dual(x).v for row in points for x in row],
    )


def _trig_functions(q):
    """cos/sin callables mapping the dual of q_k to the duals of the symbols c_k, s_k."""
    index = {id(x): k for k, x in enumerate(q)}

    def cos(x):
        k = index[id(x)]
        return Dual(se.Symbol(f"c{k}"), {k: -se.Symbol(f"s{k}")})

    def sin(x):
        k = index[id(x)]
        return Dual(se.Symbol(f"s{k}"), {k: se.Symbol(f"c{k}")})

    return cos, sin


def _as_dual(x) -> Dual:
    return x if isinstance(x, Dual) else Dual(se.sympify(x))


# ---------------------------------------------------------------------------- kernels

@dataclass
class Kernel:
    """One straight-line function: temporaries and output assignments after one cse.

    temps: [(name, expr)] in evaluation order; outs: [(flat output index, expr)] non-zero entries;
    zeros: flat indices of structurally zero entries; trig: sorted angle indices whose cos/sin are used.
    """

    name: str
    temps: list
    outs: list
    zeros: list
    trig: list


def kernel(name: str, items: list) -> Kernel:
    """Common-subexpression elimination (once) over ``items`` [(flat index, expr)]; temporaries t0, t1, ..."""
    nz = [(i, e) for i, e in items if e != 0]
    reps, reduced = se.cse([e for _, e in nz]) if nz else ([], [])
    rename = {sym: se.Symbol(f"t{k}") for k, (sym, _) in enumerate(reps)}
    temps = [(f"t{k}", se.sympify(e).xreplace(rename)) for k, (_, e) in enumerate(reps)]
    outs = [(i, se.sympify(e).xreplace(rename)) for (i, _), e in zip(nz, reduced)]
    used = set()
    for _, e in temps + outs:
        used |= {str(s) for s in e.free_symbols}
    trig = sorted({int(s[1:]) for s in used if s[0] in "cs" and s[1:].isdigit()})
    return Kernel(name, temps, outs, [i for i, e in items if e == 0], trig)


def dag_size(exprs) -> int:
    """Number of distinct non-atomic nodes in the expression DAG (a proxy for the op count after cse)."""
    seen, stack = set(), list(exprs)
    while stack:
        e = stack.pop()
        if e in seen or not e.args:
            continue
        seen.add(e)
        stack.extend(e.args)
    return len(seen)
