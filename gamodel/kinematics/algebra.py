"""The one geometric algebra in use: clifford's G3 (``clifford.Cl(3)``).

Two routes share the same algebra:

* **numeric** -- clifford ``MultiVector`` objects: :func:`rotor`, :func:`swing_rotor`,
  :func:`sandwich`, :func:`reverse`. This is the reference (the test oracle).
* **symbolic / generic** -- clifford refuses non-float coefficients (sympy, symengine), so the
  geometric product is re-applied from clifford's own multiplication table ``layout.gmt`` to plain
  coefficient sequences of *any* scalar type (:func:`gp`, :func:`rev`). A rotor's 3x3 rotation block
  (column ``i`` is ``R e_i ~R``) is a quadratic form in the rotor's four even coefficients; that
  form is read off the table once (:data:`ROTOR_QUADRATIC`) and evaluated generically by
  :func:`rotor_block`. For a rotor ``exp(-t/2 I n)`` whose coefficients are ``cos(t/2)`` and
  ``sin(t/2)`` the block is rewritten in ``cos t`` and ``sin t`` by the half-angle identities
  (:func:`axis_block`), so generated code needs one sin and one cos per angle.

Blade order (clifford's): ``1, e1, e2, e3, e12, e13, e23, e123``. Conventions: ``R = exp(-t/2 B)``
with ``B = I n`` rotates right-handedly by ``t`` about unit ``n``, applied as ``R X ~R``.
"""

from __future__ import annotations

import functools
import math

import clifford
import numpy as np

layout, blades = clifford.Cl(3)
e1, e2, e3 = blades["e1"], blades["e2"], blades["e3"]
I3 = blades["e123"]
ONE = layout.scalar * 1.0  # the unit scalar multivector (identity rotor)
NAMES = tuple(layout.names)  # ('', 'e1', 'e2', 'e3', 'e12', 'e13', 'e23', 'e123')
GRADES = tuple(int(g) for g in layout.gradeList)
EVEN = (0, 4, 5, 6)  # indices of the rotor (even) part: 1, e12, e13, e23
_REV_SIGN = tuple(1 if g % 4 in (0, 1) else -1 for g in GRADES)

# (a_index, b_index, result_index, sign) for every non-zero entry of the table
_GMT = tuple((int(i), int(k), int(j), int(s))
             for (i, j, k), s in zip(layout.gmt.coords.T, layout.gmt.data))


def rotor(axis, angle: float) -> clifford.MultiVector:
    """Numeric rotor ``exp(-angle/2 I n)`` for a right-handed rotation by ``angle`` (rad) about ``axis`` (3,)."""
    n = np.asarray(axis, dtype=float)
    if n.shape != (3,) or not np.linalg.norm(n) > 0:
        raise ValueError(f"rotor axis must be a non-zero 3-vector (got {axis!r})")
    bivector = _unit_bivector(tuple(n / np.linalg.norm(n)))
    value = -math.sin(angle / 2) * bivector
    value[0] = math.cos(angle / 2)
    return layout.MultiVector(value=value)


@functools.lru_cache(maxsize=256)
def _unit_bivector_cached(n: tuple) -> np.ndarray:
    return (I3 * vector(n)).value.copy()


def _unit_bivector(n: tuple) -> np.ndarray:
    """Coefficients (8,) of ``I n`` for unit n (cached: rotors about a few fixed axes recur)."""
    return _unit_bivector_cached(n).copy()


def swing_rotor(d, d2) -> clifford.MultiVector:
    """The minimal (twist-free) rotor taking unit ``d`` (3,) to unit ``d2`` (3,): ``(1 + d2 d) / |1 + d2 d|``."""
    r = 1 + vector(d2) * vector(d)
    return r / math.sqrt(float((r * ~r).value[0]))


def vector(x) -> clifford.MultiVector:
    """Grade-1 multivector from a (3,) array."""
    value = np.zeros(8)
    value[1:4] = x
    return layout.MultiVector(value=value)


def reverse(r: clifford.MultiVector) -> clifford.MultiVector:
    """The reverse ``~r``."""
    return ~r


def sandwich(r: clifford.MultiVector, x) -> np.ndarray:
    """``r x ~r`` for a (3,) vector ``x``; returns the (3,) vector part."""
    return (r * vector(x) * ~r).value[1:4].copy()


def rotor_matrix(r: clifford.MultiVector) -> np.ndarray:
    """(3, 3) rotation matrix of a numeric rotor, column i = ``r e_i ~r``."""
    return np.column_stack([sandwich(r, np.eye(3)[i]) for i in range(3)])


# ---------------------------------------------------------------------------- generic route

def gp(a, b) -> list:
    """Geometric product of two length-8 coefficient sequences of any scalar type (via ``layout.gmt``)."""
    out = [0] * 8
    for i, k, j, s in _GMT:
        if _nonzero(a[i]) and _nonzero(b[k]):
            out[j] = out[j] + s * (a[i] * b[k])
    return out


def rev(a) -> list:
    """Reverse of a length-8 coefficient sequence of any scalar type."""
    return [s * x if s > 0 else -x for s, x in zip(_REV_SIGN, a)]


def _nonzero(x) -> bool:
    return not (isinstance(x, (int, float)) and x == 0)


def _clean(x: float):
    """Exact small integers as ``int`` so symbolic engines drop ``0*x`` and ``1*x`` terms."""
    x = float(x)
    return int(x) if x.is_integer() else x


def _quadratic_form() -> tuple:
    """``T[i][j]`` = list of ``(a, b, coeff)`` with ``block[i][j] = sum coeff * r[EVEN[a]] * r[EVEN[b]]``."""
    table = [[[] for _ in range(3)] for _ in range(3)]
    for a in range(4):
        for b in range(a, 4):
            ra = [0] * 8
            rb = [0] * 8
            ra[EVEN[a]] = 1
            rb[EVEN[b]] = 1
            block = _bilinear_block(ra, rb)
            for i in range(3):
                for j in range(3):
                    c = block[i][j] if a == b else 2 * block[i][j]
                    if c:
                        table[i][j].append((a, b, _clean(c)))
    return tuple(tuple(tuple(t) for t in row) for row in table)


def _bilinear_block(ra, rb) -> list:
    """Symmetrised ``(ra e_j ~rb + rb e_j ~ra) / 2`` as a 3x3 list (row i, column j)."""
    cols = []
    for j in range(3):
        ej = [0] * 8
        ej[1 + j] = 1
        x = gp(gp(ra, ej), rev(rb))
        y = gp(gp(rb, ej), rev(ra))
        cols.append([(x[1 + i] + y[1 + i]) / 2 for i in range(3)])
    return [[cols[j][i] for j in range(3)] for i in range(3)]


ROTOR_QUADRATIC = _quadratic_form()


def rotor_block(r) -> list:
    """3x3 block (nested lists, any scalar type) of ``r X ~r`` for an even coefficient sequence ``r`` (8,).

    For a unit rotor this is the rotation matrix; for an unnormalised ``r`` it is ``|r|^2`` times it.
    """
    ev = [r[k] for k in EVEN]
    return [[_form(ROTOR_QUADRATIC[i][j], ev) for j in range(3)] for i in range(3)]


def _form(terms, ev):
    acc = 0
    for a, b, c in terms:
        if _nonzero(ev[a]) and _nonzero(ev[b]):
            acc = acc + c * (ev[a] * ev[b])
    return acc


def axis_block(axis, cos_t, sin_t) -> list:
    """3x3 rotation block of ``exp(-t/2 I n)`` written in ``cos t`` and ``sin t`` (any scalar type).

    The block of the rotor with half-angle coefficients ``(c, s)`` is ``A c^2 + B c s + D s^2``
    entrywise (``A, B, D`` from the multiplication table, evaluated at ``(1, 0)``, ``(0, 1)``,
    ``(1, 1)``); the half-angle identities give ``(A + D)/2 + (A - D)/2 cos t + B/2 sin t``.
    """
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    bivector = _bivector_of(n)
    at = lambda c, s: rotor_block([c] + [-s * x for x in bivector[1:]])  # noqa: E731
    A, D, S = at(1, 0), at(0, 1), at(1, 1)
    out = []
    for i in range(3):
        row = []
        for j in range(3):
            a, d = A[i][j], D[i][j]
            b = S[i][j] - a - d
            row.append(_lin(_clean((a + d) / 2), _clean((a - d) / 2), cos_t, _clean(b / 2), sin_t))
        out.append(row)
    return out


def _bivector_of(n) -> list:
    """Coefficients (8,) of ``I n`` for a numeric (3,) vector (index 0 unused, kept 0)."""
    pseudo = [0] * 7 + [1]
    return [_clean(x) for x in gp(pseudo, [0, *map(float, n), 0, 0, 0, 0])]


def _lin(k0, kc, c, ks, s):
    """``k0 + kc c + ks s`` skipping zero terms (keeps symbolic results small)."""
    acc = k0
    if kc:
        acc = acc + (c if kc == 1 else kc * c)
    if ks:
        acc = acc + (s if ks == 1 else (-s if ks == -1 else ks * s))
    return acc


def matmul(a, b) -> list:
    """Product of two 3x3 nested lists of any scalar type, skipping exact zeros."""
    return [[_dot3([a[i][k] for k in range(3)], [b[k][j] for k in range(3)]) for j in range(3)]
            for i in range(3)]


def matvec(a, x) -> list:
    """3x3 nested list times a length-3 sequence (any scalar type)."""
    return [_dot3(a[i], x) for i in range(3)]


def _dot3(u, v):
    acc = 0
    for x, y in zip(u, v):
        if _nonzero(x) and _nonzero(y):
            acc = acc + (y if _is_one(x) else (x if _is_one(y) else x * y))
    return acc


def _is_one(x) -> bool:
    return isinstance(x, (int, float)) and x == 1
