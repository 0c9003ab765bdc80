"""`rotframe derive`: the derivations hold, match rotframe.core, and are safe with user text."""

import json
import math
import os
import re

import numpy as np
import pytest
import sympy as sp
from typer.testing import CliRunner

from rotframe.cli.app import app
from rotframe.core import fall, launch, symbolic
from rotframe.core.symbolic import A, g, lam, m, omega, t

runner = CliRunner()


@pytest.mark.parametrize("system", sorted(symbolic.SYSTEMS))
def test_every_derivation_verifies_itself(system):
    derivation = symbolic.SYSTEMS[system]()
    assert derivation.checks and derivation.verified, derivation.checks


def test_a_wrong_identity_is_caught():
    d = symbolic.Derivation("x", "x")
    assert d.check("wrong", sp.sin(lam) ** 2 + sp.cos(lam) ** 2 - 1) is True
    assert d.check("wrong", sp.sin(lam) - sp.cos(lam)) is False
    assert d.check("numeric", sp.sqrt(sp.cot(lam)) * sp.tan(lam) ** sp.Rational(1, 2) - 1, exact=False) is True
    assert d.check("numeric, wrong", sp.sqrt(sp.cot(lam)) - 1, exact=False) is False
    assert not d.verified


def test_rotating_frame_equation_in_the_textbook_form():
    derivation = symbolic.rotating_frame(potential=sp.Symbol("k") / 2 * (symbolic.X ** 2))
    x, y, z = (sp.Function(n, real=True)(t) for n in "xyz")
    wx, wy, wz = sp.symbols("omega_x omega_y omega_z", real=True)
    equations = [e.lhs for e in derivation.steps[3].value]
    # x row of m ẍ = −∂V/∂x − 2m (ω × ṽ)_x − m (ω × (ω × r))_x, written out by hand:
    coriolis_x = wy * z.diff(t) - wz * y.diff(t)
    centrifugal_x = wy * (wx * y - wy * x) - wz * (wz * x - wx * z)
    by_hand = m * x.diff(t, 2) - (-sp.Symbol("k") * x - 2 * m * coriolis_x - m * centrifugal_x)
    assert sp.simplify(equations[0] - by_hand) == 0


def test_parabola_lagrange_equation_by_hand():
    derivation = symbolic.parabola()
    y = sp.Function("y", real=True)(t)
    equation = next(s for s in derivation.steps if s.title.startswith("(b)")).value.lhs
    by_hand = ((1 + 4 * A ** 2 * y ** 2) * y.diff(t, 2) + 4 * A ** 2 * y * y.diff(t) ** 2 + 2 * g * A * y
               - omega ** 2 * (y + 2 * A ** 2 * sp.cos(lam) ** 2 * y ** 3))
    assert sp.simplify(equation - by_hand) == 0


def _result(derivation, title_start):
    return next(s for s in derivation.steps if s.title.startswith(title_start)).value


def test_fall_series_equals_core_on_random_inputs():
    east, south = (eq.rhs for eq in _result(symbolic.fall_series(), "Closed forms"))
    h = sp.Symbol("h", positive=True)
    f_east = sp.lambdify((h, lam, g, omega), east, "math")
    f_south = sp.lambdify((h, lam, g, omega), south, "math")
    rng = np.random.default_rng(3)
    for _ in range(20):
        height, lat, grav, w = 10 ** rng.uniform(-2, 4), rng.uniform(-89, 89), rng.uniform(1, 20), 7.292115e-5
        core = fall.fall_from_rest(height, lat, grav, w)
        assert f_east(height, math.radians(lat), grav, w) == pytest.approx(core.east_first_m, rel=1e-12)
        assert f_south(height, math.radians(lat), grav, w) == pytest.approx(core.south_second_m, rel=1e-12)


def test_launch_series_equals_core_on_random_inputs():
    right, along = (eq.rhs for eq in _result(symbolic.launch_series(), "Right of the track"))
    V, alpha, az = sp.symbols("v_0 alpha A_z", positive=True)
    args = (V, alpha, az, lam, g, omega)
    f_right, f_along = (sp.lambdify(args, e, "math") for e in (right, along))
    rng = np.random.default_rng(4)
    for _ in range(20):
        v, el, azimuth, lat = rng.uniform(1, 2000), rng.uniform(1, 89), rng.uniform(0, 360), rng.uniform(-89, 89)
        core = launch.launch(v, el, lat, azimuth, 9.81, 7.292115e-5)
        values = (v, math.radians(el), math.radians(azimuth), math.radians(lat), 9.81, 7.292115e-5)
        assert f_right(*values) == pytest.approx(core.right_first_m, rel=1e-9, abs=1e-12)
        assert f_along(*values) == pytest.approx(core.downrange_first_m, rel=1e-9, abs=1e-12)


def run(*args):
    return runner.invoke(app, ["derive", *args])


@pytest.mark.parametrize("system", ["rotating", "meridian", "parabola", "fall", "launch"])
def test_cli_panels_json_latex(system):
    panels = run(system)
    assert panels.exit_code == 0, panels.stderr
    assert "verified by SymPy" in panels.stdout and "✗" not in panels.stdout
    lines = [json.loads(line) for line in run(system, "--json").stdout.splitlines()]
    assert all(r["command"] == "derive" and r["system"] == system for r in lines)
    assert lines[-1]["verified"] is True and all("latex" in r and "text" in r for r in lines[:-1])
    latex = run(system, "--latex").stdout
    assert latex.isascii(), [ch for ch in latex if not ch.isascii()][:5]
    body = re.sub(r"%.*", "", latex)
    assert body.count("{") == body.count("}") and body.count(r"\[") == body.count(r"\]")
    depth = 0
    for ch in body:
        depth += {"{": 1, "}": -1}.get(ch, 0)
        assert depth >= 0


def test_substitution_of_numbers():
    out = run("parabola", "--lat", "45", "--g", "9.81", "-A", "0.5", "--json").stdout
    texts = [json.loads(line).get("text", "") for line in out.splitlines()]
    assert any("9.81 - omega**2" in text for text in texts)
    fall_text = run("fall", "--lat", "0", "--json").stdout
    assert "d_x, 0" in fall_text  # no southward deflection on the equator


def test_potential_reaches_the_equations():
    lines = [json.loads(x) for x in run("meridian", "--potential", "m*g*z", "--json").stdout.splitlines()]
    final = next(r for r in lines if r.get("title", "").startswith("5."))
    assert "m*(g - omega" in final["text"] and "V(" not in final["text"]


INJECTIONS = ["__import__('os').system('touch /tmp/rotframe_pwned')", "lambda: 0", "x.__class__", "().__class__",
              "exec('1')", "eval('1')", "open('/etc/passwd')", "x; import os", "x if 1 else 0", "[x for x in y]",
              "{}", "'a'", "x @ y", "sympify('x')", "Symbol('x')", "9**9**9**9", "x" * 500, "x\\ny", "$x", "x==y",
              "0/0", "x/0", "log(0)"]


@pytest.mark.parametrize("text", INJECTIONS)
def test_injection_attempts_are_refused(text):
    result = run("rotating", "--potential", text)
    assert result.exit_code == 2, (result.stdout, result.stderr)
    assert "--potential" in result.stderr and result.stdout == ""
    assert not os.path.exists("/tmp/rotframe_pwned")


def test_bad_system_and_misplaced_potential():
    assert run("pendulum").exit_code == 2
    result = run("parabola", "--potential", "m*g*z")
    assert result.exit_code == 2 and "--potential" in result.stderr


def test_second_order_launch_against_the_exact_solver():
    """First + second order approaches the exact solution with relative error O(ω²)."""
    derivation = symbolic.launch_series()
    right2, along2 = (eq.rhs for eq in _result(derivation, "Second order"))
    right1, along1 = (eq.rhs for eq in _result(derivation, "Due east"))
    V, alpha = sp.symbols("v_0 alpha", positive=True)
    args = (V, alpha, lam, g, omega)
    f = [sp.lambdify(args, e, "math") for e in (right1, along1, right2, along2)]
    speed, elevation, lat = 300.0, 40.0, 35.0
    errors_first, errors_second, omegas = [], [], 2e-3 / 2.0 ** np.arange(4)
    for w in omegas:
        exact = launch.launch(speed, elevation, lat, 90.0, 9.81, w)
        values = (speed, math.radians(elevation), math.radians(lat), 9.81, w)
        r1, a1, r2, a2 = (fn(*values) for fn in f)
        errors_first.append(abs((r1 / exact.right_exact_m) - 1) + abs((a1 / exact.downrange_exact_m) - 1))
        errors_second.append(abs(((r1 + r2) / exact.right_exact_m) - 1) + abs(((a1 + a2) / exact.downrange_exact_m) - 1))
    assert np.polyfit(np.log(omegas), np.log(errors_second), 1)[0] == pytest.approx(2.0, abs=0.1)
    assert all(e2 < e1 / 10 for e1, e2 in zip(errors_first, errors_second))
