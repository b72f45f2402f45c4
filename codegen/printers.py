"""Python and C printers for symengine expressions, with arithmetic operation counts.

Only generator-made symbols are ever printed as code: array entries (``q<k>`` -> ``q[k]``, likewise
``p``, the projection's ``X`` and ``cam``, the chain rule's ``D`` and ``J``) and the locals
``c<k>``/``s<k>``/``t<k>``. Names that come from a YAML file are data: they only ever
appear through :func:`py_string`, :func:`c_string` (escaped string literals) or
:func:`comment` (escaped comment text), so any name yields valid, harmless code.

Determinism: the terms of sums and the factors of products are printed in sorted order, so
output does not depend on the engine's internal hash order.
"""

from __future__ import annotations

import math
import re

ATOM, MUL, ADD = 3, 2, 1
_ARRAY = re.compile(r"(q|p|X|cam|D|J)([0-9]+)")
_LOCAL = re.compile(r"[cst][0-9]+")
_SAFE_COMMENT = re.compile(r"[A-Za-z0-9_.,:;=+()\[\] -]")


def py_string(text: str) -> str:
    """A Python string literal (ASCII only, every special character escaped)."""
    return ascii(str(text))


def c_string(text: str) -> str:
    """A C string literal: UTF-8 bytes, everything outside [A-Za-z0-9_ .-] as a 3-digit octal escape."""
    out = []
    for b in str(text).encode("utf-8", "surrogatepass"):
        ch = chr(b)
        out.append(ch if (ch.isascii() and (ch.isalnum() or ch in "_ .-")) else f"\\{b:03o}")
    return '"' + "".join(out) + '"'


def comment(text: str) -> str:
    """Text safe inside a ``#`` or ``/* */`` comment: one line, no ``*/``, no backslash-newline."""
    out = []
    for ch in str(text):
        out.append(ch if _SAFE_COMMENT.fullmatch(ch) else f"<U+{ord(ch):04X}>")
    return "".join(out)


class NonFinite(ValueError):
    """A kernel constant overflowed to inf or nan: the model is refused, never printed."""


class Printer:
    """Print symengine expressions as Python (``lang='py'``) or C (``lang='c'``) source.

    ``ops`` accumulates the arithmetic operations (+, -, *, /, negation, sqrt, pow) printed.
    """

    def __init__(self, lang: str):
        self.lang = lang
        self.ops = 0

    def number(self, x: float) -> str:
        x = float(x)
        if not math.isfinite(x):  # only reachable through overflow of extreme constants
            raise NonFinite(f"{x} in a {self.lang} kernel")
        text = repr(x)
        return text if self.lang == "py" or any(ch in text for ch in ".en") else text + ".0"

    def symbol(self, name: str) -> str:
        array = _ARRAY.fullmatch(name)
        if array:
            return f"{array[1]}[{array[2]}]"
        if _LOCAL.fullmatch(name):
            return name
        raise ValueError(f"unexpected symbol {name!r} in generated expression")

    def __call__(self, e) -> str:
        return self.expr(e)[0]

    def expr(self, e) -> tuple[str, int]:
        """(text, precedence) of one expression."""
        if e.is_Symbol:
            return self.symbol(str(e)), ATOM
        if e.is_Number:
            v = float(e)
            return (self.number(v), ATOM) if v >= 0 else ("-" + self.number(-v), ADD)
        if e.is_Add:
            return self.add(e.args), ADD
        if e.is_Mul:
            return self.mul(e.args)
        if e.is_Pow:
            return self.pow(e.args[0], e.args[1])
        raise ValueError(f"unsupported expression node {type(e).__name__}")

    def wrap(self, e, level: int) -> str:
        text, prec = self.expr(e)
        return text if prec >= level else f"({text})"

    def add(self, args) -> str:
        terms = sorted(self.signed(a) for a in args)
        terms.sort(key=lambda t: t[0])  # positive terms first (stable, then by text)
        self.ops += len(terms) - 1 + (1 if terms[0][0] else 0)
        text = ("-" if terms[0][0] else "") + terms[0][1]
        for neg, t in terms[1:]:
            text += (" - " if neg else " + ") + t
        return text

    def signed(self, e) -> tuple[bool, str]:
        """(is negative, text of |e|) for one term of a sum."""
        if e.is_Number and float(e) < 0:
            return True, self.number(-float(e))
        if e.is_Mul and e.args[0].is_Number and float(e.args[0]) < 0:
            text, prec = self.mul(e.args, negate=True)
            return True, text if prec >= MUL else f"({text})"
        text, prec = self.expr(e)
        return False, text if prec > ADD else f"({text})"

    def mul(self, args, negate: bool = False) -> tuple[str, int]:
        coeff, num, den = 1.0, [], []
        for a in args:
            if a.is_Number:
                coeff *= float(a)
            elif a.is_Pow and a.args[1].is_Number and float(a.args[1]) < 0:
                den.append(a.args[0] if float(a.args[1]) == -1 else a.args[0] ** (-a.args[1]))
            else:
                num.append(a)
        sign = coeff < 0
        if negate:
            coeff, sign = -coeff, False
        factors = sorted(self.wrap(a, MUL) for a in num)
        if abs(coeff) != 1:
            factors.insert(0, self.number(abs(coeff)))
        text = "*".join(factors) if factors else self.number(1.0)
        self.ops += max(len(factors) - 1, 0)
        if den:
            dens = sorted(self.expr(a) for a in den)
            self.ops += len(dens)
            if len(dens) == 1 and dens[0][1] >= ATOM:
                text += "/" + dens[0][0]
            else:
                text += "/(" + "*".join(t if p >= MUL else f"({t})" for t, p in dens) + ")"
        if sign:
            self.ops += 1
            return "-" + text, ADD
        return text, MUL

    def pow(self, base, expo) -> tuple[str, int]:
        k = float(expo)
        if k < 0:
            return self.mul([base ** expo])
        b = self.wrap(base, ATOM)
        if k.is_integer() and 2 <= k <= 3:
            self.ops += int(k) - 1
            return "*".join([b] * int(k)), MUL
        self.ops += 1
        if k == 0.5:
            return (f"sqrt({self(base)})"), ATOM
        if self.lang == "py":
            return f"{b}**{self.number(k)}", ATOM
        return f"pow({self(base)}, {self.number(k)})", ATOM
