"""The ``--potential`` reader: hostile text is refused quickly, with one line; the work is linear.

The observed cases (each once took minutes, hundreds of MB, or a RecursionError)
are regression tests. No wall-clock assertions: the reader counts its own
steps, and the budget is checked before SymPy is imported for the expression.
"""

import sys

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rotframe import expression
from rotframe.core.symbolic import X, Y, Z
from rotframe.errors import InputError
from rotframe.expression import Counter, check_budget, parse_potential, parse_tree

OBSERVED = {
    "(x+y+z)^100": "terms",  # > 110 s and 690 MB before
    "r^100": "terms",  # 43 s
    "exp(exp(exp(exp(100))))": "exp of a number",  # hung or overflowed
    "x" + "^x" * 80: "nested",  # RecursionError
    "-" * 60 + "x": "nested",  # RecursionError: only parentheses were counted
    "(" * 41 + "x" + ")" * 41: "nested",
    "sin(" * 41 + "x" + ")" * 41: "nested",
    "9^9^9^9": "exponent",
    "((1+1/10^9)^100)^100": "digits",
    "2^(-10^40)": "exponent",
    "x^1000": "exponent",
    "1" * 60: "number",
    "10^60": "number",
    "sin(sin(sin(sin(x))))": "functions",
    "log(-1)": "log",
    "sqrt(-2)": "sqrt",
    "(-8)^(1/3)": "not real",
    "x/(2-2)": "division by zero",
    "0^-1": "division by zero",
    "x" * 401: "longer than",
    "exp((x+y+z)^8)": "terms",
}


@pytest.mark.parametrize("text, reason", OBSERVED.items(), ids=[t[:30] for t in OBSERVED])
def test_observed_hostile_potentials_are_refused_in_one_line(text, reason):
    with pytest.raises(InputError) as caught:
        parse_potential(text)
    message = str(caught.value)
    assert message.startswith("--potential: ") and "\n" not in message
    assert reason in message
    assert "accepted" in message  # says what would be accepted
    assert len(message) < 400


@pytest.mark.parametrize("text", ["atan(1/(x-x))", "x*atan(1/(x-x))", "1/(atan(1/(x-x))+2)",
                                  "log(atan(1/(x-x))+pi/2)", "exp(-1/atan(1/(x-x))^2)"])
def test_atan_of_a_division_by_zero_is_refused(text):
    # SymPy reads atan(1/0) as the interval AccumBounds(-pi/2, pi/2); derive printed Lagrange
    # equations of intervals (and "CHECK FAILED" for x*atan(1/(x-x))) before this was refused.
    with pytest.raises(InputError) as caught:
        parse_potential(text)
    assert caught.value.option == "--potential"
    assert caught.value.message == f"{text!r} is not finite (a division by zero?)"
    assert parse_potential("atan(x)") == sp.atan(X)


def test_refusals_come_before_sympy_sees_the_text(monkeypatch):
    """The budget runs on the reader's own tree: building SymPy objects is never reached."""
    reached = []
    monkeypatch.setattr(sp, "Rational", lambda *a: reached.append(a))
    for text in OBSERVED:
        with pytest.raises(InputError):
            parse_potential(text)
    assert reached == []


@pytest.mark.parametrize("text, expected", [
    ("m*g*z", sp.Symbol("m", positive=True) * sp.Symbol("g", positive=True) * Z),
    ("k/2*(x^2+y^2+z^2)", sp.Symbol("k", positive=True) * (X ** 2 + Y ** 2 + Z ** 2) / 2),
    ("-G*M*m/r", -sp.Symbol("G", positive=True) * sp.Symbol("M", positive=True) * sp.Symbol("m", positive=True)
     / sp.sqrt(X ** 2 + Y ** 2 + Z ** 2)),
    ("9.8*z", sp.Rational(49, 5) * Z),  # exact
    ("x^-2", X ** -2),
    ("2^3^2", sp.Integer(512)),  # right-associative
    ("--x", X),
    ("x**2 - 1e3", X ** 2 - 1000),
    ("exp(-x^2)*cos(pi*y)", sp.exp(-X ** 2) * sp.cos(sp.pi * Y)),
    ("(x+y+z)^20", (X + Y + Z) ** 20),  # within the budget
    ("r^20", (X ** 2 + Y ** 2 + Z ** 2) ** 10),
    ("sin(cos(tan(x)))", sp.sin(sp.cos(sp.tan(X)))),
    ("-" * 39 + "x", -X),  # 39 signs: within the nesting limit
])
def test_ordinary_potentials_are_read_exactly(text, expected):
    assert sp.expand(parse_potential(text) - expected) == 0


def test_nesting_limit_is_the_same_for_every_kind_of_nesting():
    for make in (lambda n: "(" * n + "x" + ")" * n, lambda n: "-" * n + "x", lambda n: "x" + "^x" * n,
                 lambda n: "+" * n + "x"):
        parse_tree(make(expression.MAX_DEPTH))
        with pytest.raises(InputError, match="nested more than"):
            parse_tree(make(expression.MAX_DEPTH + 1))


def test_no_recursion_error_even_far_beyond_the_limits():
    limit = sys.getrecursionlimit()
    for text in ("-" * 5000 + "x", "(" * 5000 + "x", "x" + "^x" * 5000, "sin(" * 5000):
        with pytest.raises(InputError):
            parse_tree(text, max_length=10 ** 6)
    assert sys.getrecursionlimit() == limit


def steps(text: str) -> int:
    counter = Counter()
    try:
        tree = parse_tree(text, counter=counter, max_length=10 ** 6)
        check_budget(tree, counter=counter)
    except InputError:
        pass
    return counter.steps


# Pieces of potentials, valid and broken, long and nested.
PIECES = st.sampled_from(["x", "y", "z", "r", "m", "g", "2", "9.8", "1e3", "pi", "+", "-", "*", "/", "^", "**",
                          "(", ")", "sin(", "exp(", "sqrt(", " ", "x^2", "(x+y)", ")*(", "--", "^-"])


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(PIECES, min_size=1, max_size=300))
def test_work_is_linear_in_the_length_of_any_text(pieces):
    text = "".join(pieces)
    assert steps(text) <= 8 * len(text) + 8


@settings(max_examples=100, deadline=None)
@given(st.lists(PIECES, min_size=1, max_size=60), st.integers(min_value=1, max_value=400))
def test_repeating_a_text_four_times_costs_at_most_four_times_plus_a_constant(pieces, repeat):
    one = "".join(pieces)
    # as a sum of copies (valid stays valid) and as a run of the same characters (nesting grows)
    for joiner in ("+", ""):
        four = joiner.join([one] * 4)
        assert steps(four) <= 4 * steps(one) + 4 * len(joiner) * 4 + 16
    deep = "(" * repeat + "x" + ")" * repeat
    assert steps(deep * 4) <= 4 * steps(deep) + 16
    minus = "-" * repeat + "x"
    assert steps("-" * (4 * repeat) + "x") <= 4 * steps(minus) + 16


def test_nothing_typed_reaches_eval_or_sympify(monkeypatch):
    import builtins

    def forbidden(*_a, **_k):
        raise AssertionError("user text reached eval/exec/sympify")

    monkeypatch.setattr(builtins, "eval", forbidden)
    monkeypatch.setattr(builtins, "exec", forbidden)
    monkeypatch.setattr(sp, "sympify", forbidden)
    monkeypatch.setattr(sp, "parse_expr", forbidden, raising=False)
    import sympy.parsing.sympy_parser as sympy_parser

    monkeypatch.setattr(sympy_parser, "parse_expr", forbidden)
    assert parse_potential("k/2*(x^2+y^2+z^2) + m*g*z") != 0
    with pytest.raises(InputError):
        parse_potential("__import__('os')")
