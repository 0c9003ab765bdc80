"""`rotframe derive`: the derivations hold, match rotframe.core and integration, print well everywhere,
and are safe with user text."""

import io
import json
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from typer.testing import CliRunner

from rotframe.cli import derive as cli_derive
from rotframe.cli.app import app
from rotframe.core import fall, launch, symbolic
from rotframe.core.symbolic import A, g, h, lam, m, omega, t
from rotframe.derivations import SYSTEMS, derive
from rotframe.errors import InputError

runner = CliRunner()


def run(*args, env=None):
    return runner.invoke(app, ["derive", *args], env=env)


def _result(derivation, title_start):
    step = next(s for s in derivation.steps if s.title.startswith(title_start))
    return [v for v in step.value if not isinstance(v, str)] if isinstance(step.value, list) else step.value


# ── the derivations ─────────────────────────────────────────────────────────


@pytest.mark.parametrize("system", sorted(symbolic.SYSTEMS))
def test_every_derivation_verifies_itself(system):
    derivation = symbolic.SYSTEMS[system]()
    assert derivation.checks and derivation.verified, derivation.checks
    assert all(c.method in ("expand", "sin/cos normal form", "simplify", "60 digits at 3 rational points")
               for c in derivation.checks)


def test_a_wrong_identity_is_caught():
    d = symbolic.Derivation("x", "x")
    assert d.check("right", sp.sin(lam) ** 2 + sp.cos(lam) ** 2 - 1) is True
    assert d.check("wrong", sp.sin(lam) - sp.cos(lam)) is False
    assert d.check("numeric", sp.sqrt(sp.cot(lam)) * sp.tan(lam) ** sp.Rational(1, 2) - 1, exact=False) is True
    assert d.check("numeric, wrong", sp.sqrt(sp.cot(lam)) - 1, exact=False) is False
    assert d.check("wrong by a hair", sp.Rational(5, 2) - sp.Rational(250001, 100000)) is False
    assert not d.verified
    assert [c.ok for c in d.checks] == [True, False, True, False, False]


def test_a_failed_check_is_exit_status_1(monkeypatch):
    real = symbolic.SYSTEMS["parabola"]

    def broken():
        d = real()
        d.check("a claim that is false", sp.sin(lam))
        return d

    monkeypatch.setitem(symbolic.SYSTEMS, "parabola", broken)
    out = io.StringIO()
    assert cli_derive.main("parabola", out=out) == 1
    assert "CHECK FAILED" in out.getvalue() and "✗ a claim that is false" in out.getvalue()
    assert run("parabola", "--json").exit_code == 1


def test_rotating_frame_equation_in_the_textbook_form():
    derivation = symbolic.rotating_frame(potential=sp.Symbol("k") / 2 * (symbolic.X ** 2))
    x, y, z = (sp.Function(n, real=True)(t) for n in "xyz")
    wx, wy, wz = symbolic.OMEGA_COMPONENTS
    equations = [e.lhs for e in derivation.steps[3].value]
    # x row of m ẍ = −∂V/∂x − 2m (ω × ṽ)_x − m (ω × (ω × r))_x, written out by hand:
    coriolis_x = wy * z.diff(t) - wz * y.diff(t)
    centrifugal_x = wy * (wx * y - wy * x) - wz * (wz * x - wx * z)
    by_hand = m * x.diff(t, 2) - (-sp.Symbol("k") * x - 2 * m * coriolis_x - m * centrifugal_x)
    assert sp.simplify(equations[0] - by_hand) == 0


def test_parabola_lagrange_equation_by_hand():
    equation = _result(symbolic.parabola(), "(b)").lhs
    y = sp.Function("y", real=True)(t)
    by_hand = ((1 + 4 * A ** 2 * y ** 2) * y.diff(t, 2) + 4 * A ** 2 * y * y.diff(t) ** 2 + 2 * g * A * y
               - omega ** 2 * (y + 2 * A ** 2 * sp.cos(lam) ** 2 * y ** 3))
    assert sp.simplify(equation - by_hand) == 0


def test_fall_series_equals_core_on_random_inputs():
    east, south = (eq.rhs for eq in _result(symbolic.fall_series(), "Closed forms"))
    f_east = sp.lambdify((h, lam, g, omega), east, "math")
    f_south = sp.lambdify((h, lam, g, omega), south, "math")
    rng = np.random.default_rng(3)
    for _ in range(20):
        height, lat, grav, w = 10 ** rng.uniform(-2, 4), rng.uniform(-89, 89), rng.uniform(1, 20), 7.292115e-5
        core = fall.fall_from_rest(height, lat, grav, w)
        assert f_east(height, math.radians(lat), grav, w) == pytest.approx(core.east_first_m, rel=1e-12, abs=0)
        assert f_south(height, math.radians(lat), grav, w) == pytest.approx(core.south_second_m, rel=1e-12, abs=0)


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


# ── the spherical Earth's gravity gradient (docs/physics.md, Model 3) ────────────


def test_fall_shows_each_part_of_the_south_coefficient():
    derivation = symbolic.fall_series()
    unit = omega ** 2 * h ** 2 * sp.sin(lam) * sp.cos(lam) / g
    parts = {str(eq.lhs): sp.cancel(eq.rhs / unit) for eq in _result(derivation, "South deflection by cause")}
    assert parts == {"d_x_Coriolis": sp.Rational(2, 3), "d_x_centrifugal": sp.Rational(5, 6),
                     "d_x_gradient": sp.Rational(5, 2)}
    south, east = _result(derivation, "Spherical Earth: the deflection on landing")
    assert sp.cancel(south.rhs / unit) == 4
    uniform_east, uniform_south = _result(derivation, "Closed forms")
    assert sp.cancel(uniform_south.rhs / unit) == sp.Rational(3, 2)  # the course notes' idealisation stays visible
    assert sp.simplify(east.rhs - uniform_east.rhs) == 0
    references = {str(eq.lhs): sp.cancel(eq.rhs / unit) for eq in _result(derivation, "Which line")}
    assert references == {"d_x_plumb": 4, "d_x_line_of_force": 2, "d_x_vertical": 0}
    texts = " ".join(v for s in derivation for v in (s.value if isinstance(s.value, list) else [])
                     if isinstance(v, str))
    assert "plumb line through the release point with its bob at the ground" in texts
    assert "famous source of disagreement" in texts
    claims = [c.what for c in derivation.checks]
    for claim in ("gravity gradient: 5/2", "2/3 + 5/6 + 5/2 = 4", "line of force through the release point: 2",
                  "vertical at the release point: 0", "Jacobian"):
        assert any(claim in what for what in claims), claim


def _sphere_drop(height, lat_deg, grav, w, radius=6.371e6):
    """Integrate docs/physics.md's Model 3 as defined there (DOP853): the landing point (south, east) and time."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import brentq

    la = math.radians(lat_deg)
    s, c, k = math.sin(la), math.cos(la), w ** 2 * radius

    def tilt(g0):
        return math.atan2(k * s * c, g0 - k * s * s)

    def g_of(g0):  # |g_eff(F)| from tan λ = tan ψ g₀/(g₀ − k), g² = (g₀ − k)² cos²ψ + g₀² sin²ψ
        psi = la - tilt(g0)
        return math.hypot((g0 - k) * math.cos(psi), g0 * math.sin(psi))

    g0 = brentq(lambda x: g_of(x) - grav, grav, grav + 3 * k + 1, xtol=1e-15, rtol=1e-15)
    eps = tilt(g0)
    Rc = radius * np.array([math.sin(eps), 0.0, math.cos(eps)])
    GM, wv, zhat = g0 * radius ** 2, w * np.array([-c, 0.0, s]), np.array([0.0, 0.0, 1.0])

    def a(d):
        return -GM * d / np.linalg.norm(d) ** 3

    aRc = a(Rc)
    assert np.allclose(aRc - np.cross(wv, np.cross(wv, Rc)), -grav * zhat, rtol=0, atol=1e-13)

    def rhs(_t, y):
        r, v = y[:3], y[3:]
        acc = -grav * zhat + (a(Rc + r) - aRc) - np.cross(wv, np.cross(wv, r)) - 2 * np.cross(wv, v)
        return np.concatenate([v, acc])

    def phi(d):
        return -GM / np.linalg.norm(d) - 0.5 * np.linalg.norm(np.cross(wv, d)) ** 2

    def ground(_t, y):  # the level surface through F
        return phi(Rc + y[:3]) - phi(Rc)

    ground.terminal, ground.direction = True, -1
    T = math.sqrt(2 * height / grav)
    sol = solve_ivp(rhs, (0, 2 * T), [0, 0, height, 0, 0, 0], method="DOP853", rtol=1e-12, atol=1e-15,
                    events=ground)
    landing = sol.y_events[0][0]
    return landing[0], landing[1], sol.t_events[0][0]


def test_spherical_south_coefficient_against_integration_of_model_3():
    south, east = _result(symbolic.fall_series(), "Spherical Earth: the deflection on landing")
    f_south = sp.lambdify((h, lam, g, omega), south.rhs, "math")
    f_east = sp.lambdify((h, lam, g, omega), east.rhs, "math")
    # docs/physics.md's reference values first: the integrator itself is right
    x, y, time = _sphere_drop(100.0, 45.0, 9.8, 7.292115e-5)
    assert x == pytest.approx(10.864e-6, rel=1e-4) and y == pytest.approx(15.5293e-3, rel=1e-5)
    assert time == pytest.approx(4.517599, rel=1e-6)
    assert x == pytest.approx(f_south(100.0, math.radians(45), 9.8, 7.292115e-5), rel=5e-3)
    assert y == pytest.approx(f_east(100.0, math.radians(45), 9.8, 7.292115e-5), rel=1e-3)
    # and the derived 4 is the limit: the difference shrinks with ω²R/g (no other small number is fixed)
    differences = []
    for w in 7.292115e-5 / np.array([1.0, 4.0, 16.0]):
        for lat in (30.0, -60.0):
            x, _y, _time = _sphere_drop(100.0, lat, 9.8, w)
            differences.append(abs(x / f_south(100.0, math.radians(lat), 9.8, w) - 1))
    assert differences[-1] < 2e-5 and differences[-2] < 2e-5
    assert differences[0] > differences[2] > differences[4]
    x, y, _time = _sphere_drop(158.5, 50 + 53 / 60 + 12.5 / 3600, 9.8, 7.292115e-5)  # Reich 1831
    assert x == pytest.approx(26.72e-6, rel=1e-3) and y == pytest.approx(27.647e-3, rel=1e-4)


# ── the command line and the Python interface ───────────────────────────────


@pytest.mark.parametrize("system", SYSTEMS)
def test_cli_panels_json_latex(system):
    panels = run(system)
    assert panels.exit_code == 0, panels.stderr
    assert "verified by SymPy" in panels.stdout and "✗" not in panels.stdout
    lines = [json.loads(line) for line in run(system, "--json").stdout.splitlines()]
    assert all(r["command"] == "derive" and r["system"] == system for r in lines)
    assert lines[-1]["verified"] is True and all("latex" in r and "text" in r for r in lines[:-1])
    assert all("method" in c for c in lines[-1]["checks"])
    latex = run(system, "--latex").stdout
    assert latex.isascii(), [ch for ch in latex if not ch.isascii()][:5]
    body = re.sub(r"(?<!\\)%.*", "", latex)
    assert body.count("{") - body.count(r"\{") == body.count("}") - body.count(r"\}")
    assert body.count(r"\[") == body.count(r"\]")
    depth = 0
    for ch in re.sub(r"\\[{}]", "", body):
        depth += {"{": 1, "}": -1}.get(ch, 0)
        assert depth >= 0


@pytest.mark.parametrize("system", SYSTEMS)
def test_panels_are_numbered_once(system):
    """No '3. 2. Transformation…': titles carry no numbers of their own."""
    titles = re.findall(r"─ (\d+)\. (.*?) ─", run(system).stdout)
    assert titles and [int(n) for n, _ in titles] == list(range(1, len(titles) + 1))
    assert not any(re.match(r"\d+\.", title) for _n, title in titles)
    for step in symbolic.SYSTEMS[system]():
        assert not re.match(r"\s*\d+\.", step.title), step.title


@pytest.mark.parametrize("system", SYSTEMS)
def test_titles_spell_indices_one_way(system):
    """ω⁰ and r₀, never ω^0 or r_0 (the Unicode title; LaTeX and ASCII spell it from there)."""
    derivation = derive(system, **({"potential": "m*g*z"} if system in ("rotating", "meridian") else {}))
    for text in [derivation.title] + [s.title for s in derivation] + [c.what for c in derivation.checks]:
        assert not re.search(r"\^\d|[A-Za-zωλα]_\d|\*\*|\w\*\w", text), text


def test_parabola_numbers_exact_and_readable():
    out = run("parabola", "-A", "0.5", "--omega", "1", "--g", "9.8").stdout
    assert "1.0⋅Ω" not in out and not re.search(r"│ True\s", out)
    assert re.search(r"Ω\s*= 8\.8\b", out.replace("\n", " ")) or "8.8" in out
    assert "9.8 > 1" in out and "true: the bottom is stable" in out
    assert "**" not in out and "omega*y" not in out  # no check line in Python syntax
    unstable = run("parabola", "-A", "0.01", "--omega", "1", "--g", "9.8").stdout
    assert "false: the bottom is unstable" in unstable


def test_numbers_are_exact_or_rounded():
    out = run("fall", "--lat", "45", "--g", "9.8").stdout
    assert not re.search(r"\d\.\d{8,}", out), re.findall(r"\d\.\d{8,}", out)
    lines = [json.loads(line) for line in run("fall", "--lat", "45", "--g", "9.8", "--json").stdout.splitlines()]
    closed = next(r for r in lines if r.get("title", "").startswith("Step") and "Closed forms" in r["title"])
    assert "15*h**2*omega**2/196" in closed["text"] and "0.0765306" in closed["text"]  # 3/2·½/(49/5)
    assert "2*sqrt(5)*h**(3/2)*omega/21" in closed["text"]
    d = derive("parabola", g="9.81", A=0.5)
    (_label, omega2), = [s.value for s in d if s.title.startswith("Step") and "Small oscillations" in s.title]
    assert omega2.rhs == sp.Float("9.81", 3) - omega ** 2 and "9.81 - omega**2" in sp.sstr(omega2)
    fall_text = run("fall", "--lat", "0", "--json").stdout
    assert "Eq(d_x, 0)" in fall_text  # no southward deflection on the equator


def test_pretty_names_print_well():
    out = run("launch").stdout
    assert "d_right⁽²⁾" in out and "ΔR⁽²⁾" in out and "__" not in out
    latex = run("launch", "--latex").stdout
    assert r"d_{\mathrm{right}}^{(2)}" in latex and r"\Delta R^{(2)}" in latex


def test_heights_speeds_and_angles_go_into_the_results():
    d = derive("fall", lat=45, g="9.8", height="100")
    (east,) = [v for s in d if s.title.startswith("Step") and "Closed forms" in s.title for v in s.value
               if isinstance(v, symbolic.Approx) and str(v.lhs) == "d_y"]
    # every number but ω given: the default ω goes in (it ended '≈ 212.959⋅ω', issue 23)
    assert east.exact == (2000 * sp.sqrt(5) * omega / 21).subs(omega, sp.Rational("7.292115e-5"))
    assert float(east.rounded) == pytest.approx(212.959 * 7.292115e-5, rel=1e-5)
    d = derive("fall", lat="45", g="9.8", height="100", omega="7.292115e-5")
    values = [v for s in d if s.title.startswith("Step") for v in s.value if isinstance(v, symbolic.Approx)]
    south_sphere = [v for v in values if str(v.lhs) == "d_x"][-1]
    assert float(south_sphere.rounded) == pytest.approx(4 * 7.292115e-5 ** 2 * 100 ** 2 * 0.5 / 9.8, rel=1e-5)
    feet = derive("fall", height="100ft")
    assert any("h = 100ft = 30.48 m" in v for s in feet if isinstance(s.value, list) for v in s.value
               if isinstance(v, str))
    shot = derive("launch", speed="100", angle="45", lat="45", g="9.8")
    due_east = [s for s in shot if s.title.startswith("Step") and "Due east" in s.title][0]
    right = [v for v in due_east.value if not isinstance(v, str)][0]
    expected = 4 * 100 ** 3 * math.sin(math.radians(45)) ** 4 / 9.8 ** 2  # 4v₀³ sin λ sin²α cos α / g², per ω
    assert float(right.rounded) == pytest.approx(expected * 7.292115e-5, rel=1e-5)  # the default ω put in
    out = run("launch", "--speed", "300km/h", "--angle", "30").stdout
    assert "v₀ = 300km/h = 83.33333333 m/s" in out and "α = 30°" in out


def test_python_interface():
    d = derive("fall", lat="48°51'24\"N", g=9.8, height="100ft")
    assert d.verified and len(d) == len(list(d)) and d[0] is d.steps[0]
    assert all(isinstance(s.value, (sp.Basic, sp.MatrixBase, list, str)) for s in d)
    latex = d._repr_latex_()
    assert latex.startswith("$$") and latex.endswith("$$") and r"\textbf{1. " in latex
    assert r"\textbf{Falling body" in latex and "Checks" in latex and latex.count(r"\checkmark") == len(d.checks)
    assert d.steps[1]._repr_latex_().startswith("$$")
    assert set(SYSTEMS) == set(symbolic.SYSTEMS)
    # plain numbers are SI (degrees for angles), as a user would give them
    assert derive("parabola", A=0.5, g=9.8, omega=1).verified


@pytest.mark.parametrize("call, option", [
    (dict(system="fall", lat="95"), "--lat"),
    (dict(system="fall", lat="45E"), "--lat"),
    (dict(system="fall", height="-1"), "--height"),
    (dict(system="fall", height="3 s"), "--height"),
    (dict(system="fall", height=float("nan")), "--height"),
    (dict(system="launch", angle="91"), "--angle"),
    (dict(system="launch", speed="fast"), "--speed"),
    (dict(system="parabola", A="0"), "-A"),
    (dict(system="parabola", g="0"), "--g"),
    (dict(system="parabola", omega="1000"), "--omega"),
    (dict(system="parabola", height="10"), "--height"),  # not a parabola's input
    (dict(system="fall", potential="m*g*z"), "--potential"),
    (dict(system="meridian", g="9.8"), "--g"),  # no potential with a g in it
    (dict(system="meridian", potential="1/y"), "--potential"),  # the particle is kept at y = 0
    (dict(system="meridian", potential="m*g*z + atan(x/y)"), "--potential"),
    (dict(system="meridian", potential="log(y)"), "--potential"),
    (dict(system="pendulum"), "SYSTEM"),
    (dict(system="fall", lat=True), "--lat"),
])
def test_bad_input_names_the_option(call, option):
    with pytest.raises(InputError) as caught:
        derive(**call)
    assert caught.value.option == option and "\n" not in str(caught.value)


def test_a_potential_singular_off_the_meridian_plane_is_still_derived():
    """1/y is refused for 'meridian' (y = 0 is where the particle is), not for 'rotating'."""
    assert derive("rotating", potential="1/y").verified
    assert derive("meridian", potential="m*g*z*exp(y) + 1/r").verified


def test_potential_reaches_the_equations():
    lines = [json.loads(x) for x in run("meridian", "--potential", "m*g*z", "--json").stdout.splitlines()]
    final = next(r for r in lines if r.get("title", "").startswith("Lagrange equations"))
    assert "m*(g - omega" in final["text"] and "V(" not in final["text"]
    with_g = [json.loads(x) for x in run("meridian", "--potential", "m*g*z", "--g", "9.8", "--json").stdout
              .splitlines()]
    assert any("9.8" in r.get("text", "") for r in with_g if r.get("title", "").startswith("Step"))


INJECTIONS = ["__import__('os').system('touch /tmp/rotframe_pwned')", "lambda: 0", "x.__class__", "().__class__",
              "exec('1')", "eval('1')", "open('/etc/passwd')", "x; import os", "x if 1 else 0", "[x for x in y]",
              "{}", "'a'", "x @ y", "sympify('x')", "Symbol('x')", "9**9**9**9", "x" * 500, "x\\ny", "$x", "x==y",
              "0/0", "x/0", "log(0)",
              # observed: minutes, hundreds of MB or a RecursionError before the budget
              "(x+y+z)^100", "r^100", "exp(exp(exp(exp(100))))", "x" + "^x" * 80, "-" * 60 + "x"]


@pytest.mark.parametrize("text", INJECTIONS, ids=[t[:30] for t in INJECTIONS])
def test_injection_attempts_are_refused(text):
    result = run("rotating", "--potential", text)
    assert result.exit_code == 2, (result.stdout, result.stderr)
    assert "--potential" in result.stderr and result.stdout == ""
    assert len(result.stderr.strip().splitlines()) == 1
    assert not os.path.exists("/tmp/rotframe_pwned")


def test_bad_system_and_misplaced_potential():
    assert run("pendulum").exit_code == 2
    result = run("parabola", "--potential", "m*g*z")
    assert result.exit_code == 2 and "--potential" in result.stderr
    result = run("fall", "--latex", "--json")
    assert result.exit_code == 2 and result.stdout == ""


# ── LaTeX for slides, and a document that compiles ──────────────────────────


@pytest.mark.parametrize("system", SYSTEMS)
def test_latex_fragments_show_titles_visibly(system):
    derivation = derive(system)
    latex = cli_derive.latex_fragments(derivation)
    comments = [line for line in latex.splitlines() if line.lstrip().startswith("%")]
    assert len(comments) == 1  # one line saying where it came from; no title hides in a comment
    for number in range(1, len(derivation) + 1):
        assert rf"\textbf{{{number}.~" in latex
    assert r"\begin{itemize}" in latex and latex.count(r"\item passed") == len(derivation.checks)


def _pdflatex(tex: str, tmp_path, name: str):
    (tmp_path / f"{name}.tex").write_text(tex, encoding="ascii")
    done = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", f"{name}.tex"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout[-3000:]
    assert (tmp_path / f"{name}.pdf").stat().st_size > 1000


NUMBERS = {"rotating": dict(potential="-G*M*m/r", lat="45"), "meridian": dict(potential="k/2*(x^2+z^2)"),
           "parabola": dict(a="0.5", g="9.8", omega="1"), "fall": dict(lat="48°51'24\"N", height="100ft", g="9.8"),
           "launch": dict(speed="100", angle="45", lat="45")}


@pytest.mark.skipif(shutil.which("pdflatex") is None and not os.environ.get("CI"),
                    reason="pdflatex not installed (apt-get install texlive-latex-base); .ci/run installs it, and "
                           "there a missing pdflatex fails")
@pytest.mark.parametrize("system", SYSTEMS)
def test_document_and_fragments_compile_with_pdflatex(system, tmp_path):
    out = io.StringIO()
    assert cli_derive.main(system, output="document", out=out, **NUMBERS[system]) == 0
    document = out.getvalue()
    assert document.isascii() and document.startswith(r"\documentclass") and r"\usepackage{amsmath" in document
    assert r"\maketitle" in document and r"\section*{Checks" in document
    _pdflatex(document, tmp_path, "document")
    # the fragments paste into a document too (the slides' case)
    fragments = io.StringIO()
    cli_derive.main(system, output="latex", out=fragments, **NUMBERS[system])
    wrapper = (r"\documentclass{article}\usepackage{amsmath,amssymb}\begin{document}" + "\n"
               + fragments.getvalue() + r"\end{document}" + "\n")
    _pdflatex(wrapper, tmp_path, "fragments")
    # and what Jupyter shows (MathJax reads the same LaTeX)
    derivation = derive(system, **{("A" if k == "a" else k): v for k, v in NUMBERS[system].items()})
    jupyter = (r"\documentclass{article}\usepackage{amsmath,amssymb}\begin{document}" + "\n"
               + derivation._repr_latex_() + "\n" + derivation.steps[0]._repr_latex_() + "\n\\end{document}\n")
    _pdflatex(jupyter, tmp_path, "jupyter")


# ── streams that cannot take Unicode ────────────────────────────────────────


class Stream(io.TextIOWrapper):
    """A text stream with a given encoding that raises on what it cannot encode (like a real stdout)."""

    def __init__(self, encoding):
        super().__init__(io.BytesIO(), encoding=encoding, errors="strict")

    def text(self):
        self.flush()
        return self.buffer.getvalue().decode(self.encoding)


@pytest.mark.parametrize("encoding", ["ascii", "latin-1", "cp1252"])
@pytest.mark.parametrize("output", cli_derive.OUTPUTS)
@pytest.mark.parametrize("system", SYSTEMS)
def test_streams_without_unicode(system, output, encoding):
    stream = Stream(encoding)
    assert cli_derive.main(system, output=output, out=stream, **NUMBERS[system]) == 0
    text = stream.text()
    assert text.isascii()  # none of these encodes ω, so everything is spelled in ASCII
    if output == "panels":
        assert "verified by SymPy" in text and "omega" in text and "+-" in text  # ASCII boxes


def test_ascii_pretty_printing_not_just_replacement():
    stream = Stream("ascii")
    cli_derive.main("parabola", out=stream)
    text = stream.text()
    assert "?" not in text.replace("(?)", "")  # nothing left unspelled
    assert "omega" in text and "lambda" in text and "/" in text


@pytest.mark.parametrize("encoding", ["ascii", "latin-1", "cp1252"])
def test_pythonioencoding_subprocess(encoding):
    env = dict(os.environ, PYTHONIOENCODING=encoding, NO_COLOR="1")
    script = os.path.join(os.path.dirname(sys.executable), "rotframe")
    done = subprocess.run([script, "derive", "fall", "--lat", "45"], capture_output=True, env=env, timeout=900)
    assert done.returncode == 0, done.stderr.decode(errors="replace")
    assert b"Traceback" not in done.stderr
    done.stdout.decode(encoding)  # it is what the stream said it takes


def test_option_help_covers_the_interface():
    import inspect

    parameters = set(inspect.signature(cli_derive.main).parameters) - {"output", "out"}
    assert parameters <= set(cli_derive.OPTION_HELP)
    assert {"latex", "document", "json"} <= set(cli_derive.OPTION_HELP)
    assert cli_derive.EXAMPLE.startswith("rotframe derive ")
    assert run(*cli_derive.EXAMPLE.split()[2:]).exit_code == 0


# ── issue 23: numbers given, the default ω put in ──────────────────────────────────────────


def _approx(text, symbol, **at):
    """The rounded value of ``symbol`` in a step's JSON text (with ``at`` put into what stays symbolic)."""
    import sympy

    found = re.search(rf"Approx\({symbol}, [^,]+, (.+?)\)(?:;|$)", text)
    return float(sympy.sympify(found.group(1)).subs(at))


def test_the_helps_example_ends_in_metres_with_the_default_omega():
    """`derive fall --lat 45 --g 9.8 --height 100` ended '2000⋅√5⋅ω/21 ≈ 212.959⋅ω'."""
    from rotframe.core import fall

    lines = [json.loads(line) for line in run("fall", "--lat", "45", "--g", "9.8", "--height", "100",
                                               "--json").stdout.splitlines()]
    sphere = next(r for r in lines if r.get("title", "").startswith("Step") and "Spherical Earth: the deflection"
                  in r["title"])
    assert "ω = 7.292115e-05 rad/s (default)" in sphere["text"] and "omega" not in sphere["text"]
    core = fall.fall_from_rest(100.0, 45.0, 9.8)  # the series against the core's own first and second order
    assert _approx(sphere["text"], "d_y") == pytest.approx(core.east_first_m, rel=1e-5)
    assert _approx(sphere["text"], "d_x") == pytest.approx(core.south_second_sphere_m, rel=1e-4)


def test_the_default_omega_and_g_where_every_other_number_is_given():
    from rotframe.core import launch

    lines = [json.loads(line) for line in run("launch", "--lat", "45", "--speed", "100", "--angle", "45",
                                               "--json").stdout.splitlines()]
    texts = [r["text"] for r in lines if r.get("title", "").startswith("Step")]
    assert texts and all("ω = 7.292115e-05 rad/s (default), g = 9.80665 m/s² (default)" in t for t in texts)
    assert not any("omega" in t or re.search(r"\bg\b\*\*|/g\b", t) for t in texts)
    import sympy

    core = launch.launch(100.0, 45.0, 45.0, 90.0)  # due east: azimuth A_z = 90°
    first = next(t for t in texts if "Approx(d_right," in t)
    assert _approx(first, "d_right", A_z=sympy.pi / 2) == pytest.approx(core.right_first_m, rel=1e-5)


def test_omega_stays_a_symbol_and_says_why_while_a_number_is_missing():
    out = run("fall", "--lat", "45", "--g", "9.8").stdout
    assert "ω stays a symbol while --height is not given" in out
    given = run("fall", "--lat", "45", "--g", "9.8", "--height", "100", "--omega", "1e-4").stdout
    assert "(default)" not in given and "ω = 1e-4 rad/s" in given
