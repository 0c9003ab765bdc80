"""A restricted reader for ``--potential``: arithmetic in x, y, z and named constants.

User text never reaches ``eval``, ``exec``, ``sympify`` or ``parse_expr``. It
is read in three stages, each linear in the length of the text:

1. **tokens**: numbers, names, ``+ - * / ^ ** ( )`` (a regular expression
   without backtracking, applied once per token);
2. **tree**: a recursive-descent parser that builds plain tuples. Every kind of
   nesting counts against :data:`MAX_DEPTH`: parentheses, function calls,
   signs (``--x``) and the right-hand side of ``^`` (``x^x^x``), so no input
   can exhaust Python's stack;
3. **budget**: one pass over the tree, *before* SymPy sees anything, that does
   the numeric arithmetic exactly (fractions, with a bound on their size),
   bounds every number's magnitude, the exponents, the nesting of functions,
   and estimates how many terms SymPy's ``expand`` and the derivatives in the
   Lagrange equations will produce.

Only a tree that passes is turned into a SymPy expression (:func:`parse_potential`).
Refusals are :class:`~rotframe.errors.InputError` with one line saying what
is accepted.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

from .errors import InputError

SYMBOLS = ("x", "y", "z", "r", "m", "g", "k", "G", "M", "R", "a", "b", "c", "V0", "q", "E")
FUNCTIONS = ("sin", "cos", "tan", "exp", "log", "sqrt", "sinh", "cosh", "tanh", "atan")
CONSTANTS = ("pi",)

MAX_LENGTH = 400  # characters
MAX_DEPTH = 40  # nesting of every kind: ( ), f( ), signs, ^
MAX_FUNCTION_NESTING = 3  # sin(exp(log(x))) is as deep as functions go
MAX_EXPONENT = 100  # |n| in a^n for a number n
MAX_NUMBER = 1e50  # every number, and every part of the formula made of numbers only
MAX_DIGITS = 120  # digits of an exact fraction's numerator and denominator
MAX_TERMS = 1500  # estimated terms after expanding the potential or its derivatives

_MAX_BITS = int(MAX_DIGITS * math.log2(10)) + 1

_TOKEN = re.compile(r"\s*(?:(?P<number>\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)"
                    r"|(?P<name>[A-Za-z][A-Za-z0-9]*)|(?P<op>\*\*|[-+*/^()]))")

ACCEPTED = ("numbers, x y z (r = sqrt(x^2+y^2+z^2)), constants " + " ".join(s for s in SYMBOLS if s not in "xyzr")
            + ", pi, + - * / ^, parentheses and " + ", ".join(FUNCTIONS))
LIMITS = (f"at most {MAX_LENGTH} characters, nesting {MAX_DEPTH} deep (parentheses, calls, signs and ^ all "
          f"count), functions {MAX_FUNCTION_NESTING} deep, exponents from -{MAX_EXPONENT} to {MAX_EXPONENT}, "
          f"numbers up to {MAX_NUMBER:.0e} in size, and about {MAX_TERMS} terms once expanded")


def _quote(text: str) -> str:
    return repr(text if len(text) <= 40 else text[:37] + "...")


class Counter:
    """Work done by the reader: one step per token read and per grammar rule entered."""

    __slots__ = ("steps",)

    def __init__(self):
        self.steps = 0


def tokens(text: str, option: str = "--potential", counter: Counter | None = None):
    """``(kind, text)`` pairs; kind is ``number``, ``name`` or ``op``."""
    position, out = 0, []
    stripped = text.rstrip()
    while position < len(stripped):
        match = _TOKEN.match(stripped, position)
        if counter is not None:
            counter.steps += 1
        if not match or match.end() == position:
            raise InputError(option, f"unexpected {stripped[position:position + 12]!r}; accepted: {ACCEPTED}")
        kind = match.lastgroup
        out.append((kind, match[kind]))
        position = match.end()
    return out


def parse_tree(text: str, option: str = "--potential", counter: Counter | None = None,
               max_length: int = MAX_LENGTH):
    """The syntax tree of ``text`` as nested tuples (no SymPy):

    ``("num", Fraction)``, ``("name", str)``, ``("add", [(sign, node), ...])``,
    ``("mul", [(power, node), ...])`` with power +1 or −1 (division),
    ``("neg", node)``, ``("pow", base, exponent)``, ``("call", function, node)``.
    Sums and products are flat lists, so the tree is only as deep as the nesting.
    """
    if len(text) > max_length:
        raise InputError(option, f"longer than {max_length} characters; accepted: {LIMITS}")
    counter = counter if counter is not None else Counter()
    items = tokens(text, option, counter)
    if not items:
        raise InputError(option, f"empty; accepted: {ACCEPTED}")
    position = 0
    quoted = _quote(text)

    def peek():
        return items[position][1] if position < len(items) else None

    def take(expected=None):
        nonlocal position
        counter.steps += 1
        if position >= len(items):
            wanted = repr(expected) if expected else "more"
            raise InputError(option, f"expected {wanted} at the end of {quoted}")
        kind, value = items[position]
        if expected is not None and value != expected:
            raise InputError(option, f"expected {expected!r}, found {value!r} in {quoted}")
        position += 1
        return kind, value

    def expression(depth):
        counter.steps += 1
        parts = [(1, term(depth))]
        while peek() in ("+", "-"):
            sign = 1 if take()[1] == "+" else -1
            parts.append((sign, term(depth)))
        return parts[0][1] if len(parts) == 1 and parts[0][0] == 1 else ("add", parts)

    def term(depth):
        counter.steps += 1
        factors = [(1, unary(depth))]
        while peek() in ("*", "/"):
            power = 1 if take()[1] == "*" else -1
            factors.append((power, unary(depth)))
        return factors[0][1] if len(factors) == 1 else ("mul", factors)

    def unary(depth):
        counter.steps += 1
        if depth > MAX_DEPTH:
            raise InputError(option, f"nested more than {MAX_DEPTH} deep (parentheses, function calls, signs and ^ "
                                     f"all count); accepted: {LIMITS}")
        if peek() in ("+", "-"):
            sign = take()[1]
            operand = unary(depth + 1)
            return ("neg", operand) if sign == "-" else operand
        return power(depth)

    def power(depth):
        counter.steps += 1
        base = atom(depth)
        if peek() in ("^", "**"):
            take()
            return ("pow", base, unary(depth + 1))  # right-associative: x^y^z = x^(y^z)
        return base

    def atom(depth):
        counter.steps += 1
        kind, value = take()
        if kind == "number":
            return ("num", _exact_number(value, option))  # exact: 9.8 is 49/5
        if kind == "name":
            if value in FUNCTIONS:
                take("(")
                argument = expression(depth + 1)
                take(")")
                return ("call", value, argument)
            if value in SYMBOLS or value in CONSTANTS:
                return ("name", value)
            raise InputError(option, f"unknown name {value!r}; accepted: {ACCEPTED}")
        if value == "(":
            inner = expression(depth + 1)
            take(")")
            return inner
        raise InputError(option, f"unexpected {value!r} in {quoted}; accepted: {ACCEPTED}")

    tree = expression(0)
    if position != len(items):
        raise InputError(option, f"unexpected {items[position][1]!r} in {quoted}")
    return tree


def _exact_number(text: str, option: str) -> Fraction:
    """A number token as an exact Fraction, its size bounded *before* the Fraction is built
    (``Fraction('1e999999999')`` builds a billion-digit integer: minutes, gigabytes)."""
    import decimal

    number = decimal.Decimal(text)  # stores the exponent as written: cheap for any exponent
    if not number:
        return Fraction(0)  # 0e999999999 is zero
    if number.adjusted() > math.log10(MAX_NUMBER):
        raise InputError(option, f"a number larger than {MAX_NUMBER:.0e}; accepted: {LIMITS}")
    if number.adjusted() < -MAX_DIGITS:
        raise InputError(option, f"a number with more than {MAX_DIGITS} digits; accepted: {LIMITS}")
    return Fraction(number)


# ── budget ──────────────────────────────────────────────────────────────────


class _Info:
    """What the budget pass knows about a subtree.

    ``exact``: its value as a Fraction when it is a rational number; ``approx``:
    its value as a float when it is a number at all (else None); ``terms``: an
    upper estimate of its terms once expanded; ``base_terms``: the same when it
    is raised to a power (r counts as x² + y² + z²); ``functions``: nesting of
    function calls; ``work``: terms produced inside it (function arguments and
    denominators are expanded too).
    """

    __slots__ = ("exact", "approx", "terms", "base_terms", "functions", "work")

    def __init__(self, exact=None, approx=None, terms=1, base_terms=None, functions=0, work=0):
        self.exact, self.approx, self.terms = exact, approx, terms
        self.base_terms = terms if base_terms is None else base_terms
        self.functions, self.work = functions, work


def _multichoose(n: int, k: int) -> int:
    """Monomials of degree k in n terms: C(n + k − 1, k), capped (the budget only compares)."""
    if k == 0 or n <= 1:
        return 1
    return min(math.comb(n + k - 1, k), 10 ** 12)


_FLOAT_FUNCTIONS = {"sin": math.sin, "cos": math.cos, "tan": math.tan, "exp": math.exp, "log": math.log,
                    "sqrt": math.sqrt, "sinh": math.sinh, "cosh": math.cosh, "tanh": math.tanh, "atan": math.atan}


def check_budget(tree, option: str = "--potential", counter: Counter | None = None) -> _Info:
    """Refuse a tree SymPy could not handle in bounded time and memory; linear in its size."""

    def refuse(what):
        raise InputError(option, f"{what}; accepted: {LIMITS}")

    def number(exact, approx):
        if exact is not None:
            if exact.numerator.bit_length() > _MAX_BITS or exact.denominator.bit_length() > _MAX_BITS:
                refuse(f"a number with more than {MAX_DIGITS} digits")
            approx = exact.numerator / exact.denominator if exact else 0.0
        if approx is not None and not (math.isfinite(approx) and abs(approx) <= MAX_NUMBER):
            refuse(f"a number larger than {MAX_NUMBER:.0e}")
        return _Info(exact=exact, approx=approx)

    def visit(node) -> _Info:
        if counter is not None:
            counter.steps += 1
        kind = node[0]
        if kind == "num":
            return number(node[1], None)
        if kind == "name":
            if node[1] == "pi":
                return number(None, math.pi)
            return _Info(terms=1, base_terms=3 if node[1] == "r" else 1)
        if kind == "neg":
            inner = visit(node[1])
            if inner.approx is not None:
                return number(-inner.exact if inner.exact is not None else None, -inner.approx)
            return inner
        if kind == "add":
            parts = [(sign, visit(child)) for sign, child in node[1]]
            work = sum(p.work for _s, p in parts)
            if all(p.approx is not None for _s, p in parts):
                exact = None
                if all(p.exact is not None for _s, p in parts):
                    exact = sum((sign * p.exact for sign, p in parts), Fraction(0))
                return number(exact, sum(sign * p.approx for sign, p in parts))
            terms = sum(p.terms for _s, p in parts)
            return _Info(terms=terms, functions=max(p.functions for _s, p in parts), work=work + terms)
        if kind == "mul":
            factors = [(power, visit(child)) for power, child in node[1]]
            if all(f.approx is not None for _p, f in factors):
                exact, approx = Fraction(1), 1.0
                for power, f in factors:
                    if f.approx == 0 and power < 0:
                        refuse("a division by zero")
                    if exact is not None and f.exact is not None:
                        exact = exact * f.exact if power > 0 else exact / f.exact
                    else:
                        exact = None
                    approx = approx * f.approx if power > 0 else approx / f.approx
                    number(exact, approx)  # bounds every partial product
                return number(exact, approx)
            for power, f in factors:
                if power < 0 and f.approx == 0:
                    refuse("a division by zero")
            numerator = 1
            for power, f in factors:
                if power > 0:
                    numerator = min(numerator * f.terms, 10 ** 12)
            work = sum(f.work + (f.terms if power < 0 else 0) for power, f in factors) + numerator
            return _Info(terms=numerator, functions=max(f.functions for _p, f in factors), work=work)
        if kind == "pow":
            base, exponent = visit(node[1]), visit(node[2])
            if exponent.approx is not None:
                n = exponent.approx
                if abs(n) > MAX_EXPONENT:
                    refuse(f"an exponent of {n:g}")
                if base.approx is not None:
                    return _numeric_power(base, exponent, refuse, number)
                # SymPy's expand multiplies out base^k for k = floor(|n|) (also for n = 5/2).
                count = _multichoose(base.base_terms, int(abs(n)))
                if n > 0:
                    return _Info(terms=count, functions=base.functions, work=base.work + count)
                return _Info(terms=1, functions=base.functions, work=base.work + count)
            # a^b with a symbolic exponent stays a power; its derivative has log(a).
            return _Info(terms=1, functions=max(base.functions, exponent.functions) + 1,
                         work=base.work + exponent.work + base.terms + exponent.terms)
        if kind == "call":
            name, argument = node[1], visit(node[2])
            depth = argument.functions + 1
            if depth > MAX_FUNCTION_NESTING:
                refuse(f"functions nested more than {MAX_FUNCTION_NESTING} deep")
            if argument.approx is not None:
                return _numeric_call(name, argument, refuse, number)
            # expand() expands the argument, and exp(a + b) into exp(a)·exp(b): a
            # derivative then multiplies a sum by that product.
            work = argument.work + argument.terms * argument.terms
            return _Info(terms=1, functions=depth, work=work)
        raise AssertionError(kind)

    info = visit(tree)
    # ∂V/∂q of an expanded V has at most as many terms as V per factor it
    # differentiates; the Lagrange equations take one derivative per coordinate.
    estimate = max(info.terms * 3, info.work)
    if estimate > MAX_TERMS:
        refuse(f"it would expand to about {estimate} terms")
    return info


def _numeric_power(base: _Info, exponent: _Info, refuse, number) -> _Info:
    n = exponent.approx
    if base.approx == 0 and n <= 0:
        refuse("a division by zero (0 to a power <= 0)")
    if base.approx < 0 and not (exponent.exact is not None and exponent.exact.denominator == 1):
        refuse("a negative number to a fractional power (not real)")
    if base.approx != 0 and abs(n * math.log10(abs(base.approx))) > math.log10(MAX_NUMBER):
        refuse(f"a number beyond {MAX_NUMBER:.0e} (or below its inverse)")
    exact = None
    if base.exact is not None and exponent.exact is not None and exponent.exact.denominator == 1:
        exact = base.exact ** int(exponent.exact)  # bounded: |n| ≤ 100 and the base's digits are bounded
    try:
        approx = math.pow(base.approx, n)
    except (OverflowError, ValueError):
        refuse("a number that is not finite and real")
    return number(exact, approx)


def _numeric_call(name: str, argument: _Info, refuse, number) -> _Info:
    x = argument.approx
    if name in ("log",) and x <= 0:
        refuse("log of a number <= 0")
    if name == "sqrt" and x < 0:
        refuse("sqrt of a negative number (not real)")
    if name in ("exp", "sinh", "cosh") and abs(x) > math.log(MAX_NUMBER):
        refuse(f"{name} of a number beyond +-{math.log(MAX_NUMBER):.0f}")
    try:
        value = _FLOAT_FUNCTIONS[name](x)
    except (OverflowError, ValueError):
        refuse(f"{name} of {x:g} is not a finite real number")
    info = number(None, value)
    info.functions = argument.functions + 1
    return info


# ── SymPy ───────────────────────────────────────────────────────────────────


def parse_potential(text: str, option: str = "--potential"):
    """A SymPy expression in x, y, z from the whitelist grammar, within the budget above."""
    tree = parse_tree(text, option)
    check_budget(tree, option)
    import sympy as sp

    from rotframe.core.symbolic import X, Y, Z

    names = {"x": X, "y": Y, "z": Z, "r": sp.sqrt(X ** 2 + Y ** 2 + Z ** 2), "pi": sp.pi}
    names.update((s, sp.Symbol(s, positive=True)) for s in SYMBOLS if s not in names)
    functions = {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "exp": sp.exp, "log": sp.log, "sqrt": sp.sqrt,
                 "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh, "atan": sp.atan}

    def build(node):
        kind = node[0]
        if kind == "num":
            return sp.Rational(node[1].numerator, node[1].denominator)
        if kind == "name":
            return names[node[1]]
        if kind == "neg":
            return -build(node[1])
        if kind == "add":
            return sp.Add(*[build(child) if sign > 0 else -build(child) for sign, child in node[1]])
        if kind == "mul":
            return sp.Mul(*[build(child) if power > 0 else 1 / build(child) for power, child in node[1]])
        if kind == "pow":
            return build(node[1]) ** build(node[2])
        if kind == "call":
            return functions[node[1]](build(node[2]))
        raise AssertionError(kind)

    result = build(tree)
    # SymPy's atan of a division by zero (zoo) is the interval AccumBounds(-pi/2, pi/2): no value
    if result.has(sp.nan, sp.zoo, sp.oo, -sp.oo) or result.has(sp.AccumBounds):
        raise InputError(option, f"{_quote(text)} is not finite (a division by zero?)")
    return result
