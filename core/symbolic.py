"""Symbolic derivations with SymPy: the notes' Lagrangian problems, worked.

Each function returns a :class:`Derivation`: titled steps holding SymPy
objects (no printing here), and the checks the derivation carries out, each a
SymPy expression that must simplify to zero. Nothing here reads user text:
a potential arrives as a SymPy expression built by the caller.

- :func:`rotating_frame` (mex171): L̃(r, ṽ) and m ã = −∇V − 2m ω⃗×ṽ − m ω⃗×(ω⃗×r).
- :func:`meridian` (mln23): the recipe for a particle in the meridian plane y = 0.
- :func:`parabola` (mex172): a bead on z = A y² in the east–west vertical plane.
- :func:`fall_series`, :func:`launch_series`: the uniform model's perturbation
  series in ω, ending in the closed forms :mod:`rotframe.core` uses.
"""

from __future__ import annotations

import sympy as sp

t = sp.Symbol("t", real=True)
m = sp.Symbol("m", positive=True)
g = sp.Symbol("g", positive=True)
omega = sp.Symbol("omega", positive=True)
lam = sp.Symbol("lambda", real=True)
A = sp.Symbol("A", positive=True)
X, Y, Z = sp.symbols("x y z", real=True)  # coordinates a potential is written in


class Step:
    """One titled step: ``value`` is a SymPy object (expression, Eq, Matrix) or plain text."""

    __slots__ = ("title", "value")

    def __init__(self, title: str, value):
        self.title, self.value = title, value


class Derivation:
    """Steps, plus ``checks``: (what, expression that must simplify to 0)."""

    def __init__(self, system: str, title: str):
        self.system, self.title = system, title
        self.steps: list[Step] = []
        self.checks: list[tuple[str, object]] = []
        self.results: list[int] = []  # the steps numbers are put into

    def step(self, title: str, value, result: bool = False) -> None:
        self.steps.append(Step(title, value))
        if result:
            self.results.append(len(self.steps) - 1)

    def check(self, what: str, difference, exact: bool = True) -> bool:
        """Record whether ``difference`` is zero: simplified by SymPy, or (exact=False,
        for radicals SymPy cannot reduce) evaluated to 60 digits at rational points."""
        ok = _is_zero(difference) if exact else _vanishes_numerically(difference)
        self.checks.append((what, ok))
        return ok

    @property
    def verified(self) -> bool:
        return all(ok for _what, ok in self.checks)

    def substitute(self, values: dict, label: str) -> None:
        """Put numbers for symbols (e.g. {g: 9.81}) into the result steps, as new steps."""
        if not values:
            return
        for index in self.results or [len(self.steps) - 1]:
            step = self.steps[index]
            self.step(f"{step.title}, with {label}", _subs(step.value, values))


def _subs(value, values):
    if isinstance(value, (list, tuple)):
        return type(value)(_subs(v, values) for v in value)
    if isinstance(value, str):
        return value
    result = value.subs(values)
    return result if isinstance(result, sp.MatrixBase) else sp.simplify(result)


def _is_zero(expr) -> bool:
    if isinstance(expr, sp.MatrixBase):
        return all(_is_zero(e) for e in expr)
    return sp.simplify(sp.expand(expr)) == 0


def _vanishes_numerically(expr) -> bool:
    """Zero to 45 digits at three sets of rational values of its symbols."""
    if isinstance(expr, sp.MatrixBase):
        return all(_vanishes_numerically(e) for e in expr)
    symbols = sorted(expr.free_symbols, key=str)
    for trial in range(3):
        values = {s: sp.Rational(3 + 2 * trial + k, 7 + trial) for k, s in enumerate(symbols)}
        if abs(sp.N(expr.subs(values), 60)) > sp.Float("1e-45"):
            return False
    return True


def _lagrange(L, coordinates):
    """d/dt ∂L/∂q̇ − ∂L/∂q for each coordinate function q(t)."""
    return [sp.expand(sp.diff(sp.diff(L, q.diff(t)), t) - sp.diff(L, q)) for q in coordinates]


def _potential(potential, coords):
    """V at the path: the given expression in x, y, z, or a general V(x, y, z)."""
    if potential is None:
        return sp.Function("V")(*coords)
    return potential.subs(dict(zip((X, Y, Z), coords)), simultaneous=True)


def rotating_frame(potential=None) -> Derivation:
    """mex171: Lagrange equations in a frame rotating at constant ω⃗."""
    d = Derivation("rotating", "Lagrange equations in a rotating frame (mex171)")
    x, y, z = (sp.Function(n, real=True)(t) for n in "xyz")
    r = sp.Matrix([x, y, z])
    w = sp.Matrix(sp.symbols("omega_x omega_y omega_z", real=True))
    v_rot = r.diff(t)
    V = _potential(potential, (x, y, z))
    d.step("Inertial frame: L = ½ m v² − V(r)", sp.Eq(sp.Symbol("L"), m / 2 * sp.Symbol("v") ** 2 - V))
    v = v_rot + w.cross(r)
    d.step("Rotating coordinates: v = ṽ + ω⃗ × r", sp.Eq(sp.Symbol("v"), v, evaluate=False))
    L = sp.expand(m / 2 * v.dot(v) - V)
    d.step("L̃(r, ṽ) = ½ m (ṽ + ω⃗ × r)² − V(r)", sp.Eq(sp.Symbol("Ltilde"), L))
    equations = _lagrange(L, (x, y, z))
    d.step("Lagrange equations d/dt(∂L̃/∂q̇ᵢ) − ∂L̃/∂qᵢ = 0, i = x, y, z",
           [sp.Eq(sp.collect(e, m), 0) for e in equations])
    grad_V = sp.Matrix([sp.diff(V, q) for q in (x, y, z)])
    rhs = -grad_V - 2 * m * w.cross(v_rot) - m * w.cross(w.cross(r))
    a = r.diff(t, 2)
    d.step("Vector form: m ã = −∂V/∂r − 2m ω⃗ × ṽ − m ω⃗ × (ω⃗ × r)", sp.Eq(m * a, rhs, evaluate=False), result=True)
    d.check("the Lagrange equations are m ã − (−∂V/∂r − 2m ω⃗×ṽ − m ω⃗×(ω⃗×r)) = 0",
            sp.Matrix(equations) - (m * a - rhs))
    return d


def meridian(potential=None) -> Derivation:
    """mln23: particle in the vertical plane along the meridian (y = 0) at latitude λ."""
    d = Derivation("meridian", "Holonomic constraint in the rotating frame: the meridian plane (mln23)")
    x, y, z = (sp.Function(n, real=True)(t) for n in "xyz")
    xI, yI, zI = (sp.Function(n + "_I", real=True)(t) for n in "xyz")
    VI = _potential(potential, (xI, yI, zI))
    d.step("1. Inertial Lagrangian, no constraint yet",
           sp.Eq(sp.Symbol("L_I"), m / 2 * (xI.diff(t) ** 2 + yI.diff(t) ** 2 + zI.diff(t) ** 2) - VI))
    w = omega * sp.Matrix([-sp.cos(lam), 0, sp.sin(lam)])
    d.step("Earth's angular velocity in the local frame (x south, y east, z up)",
           sp.Eq(sp.Symbol("omegavec"), w, evaluate=False))
    r = sp.Matrix([x, y, z])
    v_I = r.diff(t) + w.cross(r)
    d.step("2. Transformation to the rotating frame: v_I = v + ω⃗ × r", sp.Eq(sp.Symbol("v_I"), v_I, evaluate=False))
    notes = sp.Matrix([x.diff(t) - omega * y * sp.sin(lam),
                       y.diff(t) + omega * x * sp.sin(lam) + omega * z * sp.cos(lam),
                       z.diff(t) - omega * y * sp.cos(lam)])
    d.check("v_I agrees with the notes (mln23)", v_I - notes)
    on_plane = {y: 0}
    v_c = v_I.subs(on_plane).doit()
    d.step("3. Constraint y = 0", sp.Eq(sp.Symbol("v_I"), v_c, evaluate=False))
    V = _potential(potential, (x, sp.Integer(0), z))
    L = sp.expand(m / 2 * v_c.dot(v_c) - V)
    d.step("4. L(x, z, ẋ, ż)", sp.Eq(sp.Symbol("L"), L))
    equations = _lagrange(L, (x, z))
    d.step("5. Lagrange equations for x and z", [sp.Eq(sp.collect(e, m), 0) for e in equations], result=True)
    return d


def parabola() -> Derivation:
    """mex172: bead on z = A y² in the east–west vertical plane at latitude λ."""
    d = Derivation("parabola", "Parabolic slide on the rotating Earth (mex172)")
    y = sp.Function("y", real=True)(t)
    r = sp.Matrix([0, y, A * y ** 2])
    d.step("Bead on the wire z = A y² in the plane x = 0 (east–west, vertical)", sp.Eq(sp.Symbol("r"), r,
                                                                                    evaluate=False))
    w = omega * sp.Matrix([-sp.cos(lam), 0, sp.sin(lam)])
    v_I = r.diff(t) + w.cross(r)
    d.step("Inertial velocity v_I = ṙ + ω⃗ × r", sp.Eq(sp.Symbol("v_I"), v_I, evaluate=False))
    L_full = sp.expand(m / 2 * v_I.dot(v_I) - m * g * r[2])
    d.step("(a) L(y, ẏ) = ½ m v_I² − m g z", sp.Eq(sp.Symbol("L"), L_full))
    ydot = y.diff(t)
    linear = sp.expand(L_full).coeff(ydot, 1)
    F = sp.integrate(linear.subs(y, sp.Symbol("Y")), sp.Symbol("Y")).subs(sp.Symbol("Y"), y)
    d.step("The term linear in ẏ (Coriolis) is a total time derivative", sp.Eq(linear * ydot, sp.Derivative(F, t)))
    d.check("that term equals d/dt of " + str(F), linear * ydot - F.diff(t))
    L = sp.simplify(L_full - linear * ydot)
    d.step("so it drops out of the Lagrange equation; what remains", sp.Eq(sp.Symbol("L"), sp.expand(L)))
    (equation,) = _lagrange(L, (y,))
    (equation_full,) = _lagrange(L_full, (y,))
    d.check("the full and the reduced Lagrangian give the same equation", equation - equation_full)
    d.step("(b) Lagrange equation", sp.Eq(sp.collect(sp.expand(equation / m), y.diff(t, 2)), 0))
    q = sp.Symbol("y", real=True)
    U = -L.subs(ydot, 0).subs(y, q)
    d.step("Effective potential U(y) = −L(ẏ = 0)", sp.Eq(sp.Symbol("U"), sp.expand(U)))
    d.step("Equilibrium at the bottom", [sp.Eq(sp.Symbol("U'"), sp.factor(sp.diff(U, q))),
                                         "U′(0) = 0: y = 0 is an equilibrium"])
    mass_term = sp.diff(L, ydot, 2).subs(y, 0)
    Omega2 = sp.simplify(sp.diff(U, q, 2).subs(q, 0) / mass_term)
    d.step("Small oscillations: Ω² = U″(0)/m", sp.Eq(sp.Symbol("Omega") ** 2, Omega2), result=True)
    d.check("Ω² = 2gA − ω²", Omega2 - (2 * g * A - omega ** 2))
    d.step("Stable when Ω² > 0", sp.Gt(2 * g * A, omega ** 2), result=True)
    return d


def _series_solution(r0, v0, order: int):
    """Orders 0…order of r(t) = Σ ωᵏ rₖ(t) for r̈ = −gẑ − 2ω n̂×ṙ − ω² n̂×(n̂×r)."""
    n = sp.Matrix([-sp.cos(lam), 0, sp.sin(lam)])
    s = sp.Symbol("s", positive=True)
    terms = [r0 + v0 * t + sp.Matrix([0, 0, -g * t ** 2 / 2])]
    for k in range(1, order + 1):
        force = -2 * n.cross(terms[k - 1].diff(t))
        if k >= 2:
            force += -n.cross(n.cross(terms[k - 2]))
        # r_k(0) = 0 and ṙ_k(0) = 0: integrate twice from 0.
        integrated = force.applyfunc(lambda f: sp.integrate(sp.integrate(f.subs(t, s), (s, 0, t)).subs(t, s),
                                                            (s, 0, t)))
        terms.append(integrated.applyfunc(sp.expand))
    return terms


def _landing(terms, T0, order: int):
    """Landing time T = T₀ + ω T₁ + ω² T₂ … and the landing point, order by order."""
    eps = sp.Symbol("epsilon")
    path = sum((eps ** k * terms[k] for k in range(len(terms))), sp.zeros(3, 1))
    shifts = sp.symbols(f"T1:{order + 1}")
    T = T0 + sum(eps ** (k + 1) * shifts[k] for k in range(order))

    def truncated(expr):
        # The path is a polynomial in t, so at t = T a polynomial in ε: expand
        # and keep the orders wanted (much faster than sp.series).
        expanded = sp.expand(expr)
        return sum((expanded.coeff(eps, k) * eps ** k for k in range(order + 1)), sp.Integer(0))

    z_series = truncated(path[2].subs(t, T))
    solution = {}
    for k in range(1, order + 1):
        coefficient = sp.expand(z_series.coeff(eps, k).subs(solution))
        solution[shifts[k - 1]] = sp.solve(coefficient, shifts[k - 1])[0]
    point = [truncated(truncated(path[i].subs(t, T)).subs(solution)) for i in range(2)]
    time = T.subs(solution)
    return [sp.expand(p) for p in point], sp.expand(time), eps


def _equation_of_motion():
    """r̈ = −g ẑ − 2ω n̂ × ṙ − ω² n̂ × (n̂ × r), component by component."""
    r = sp.Matrix([sp.Function(n, real=True)(t) for n in "xyz"])
    n = sp.Matrix([-sp.cos(lam), 0, sp.sin(lam)])
    rhs = sp.Matrix([0, 0, -g]) - 2 * omega * n.cross(r.diff(t)) - omega ** 2 * n.cross(n.cross(r))
    return sp.Eq(r.diff(t, 2), rhs.applyfunc(sp.expand), evaluate=False)


def fall_series() -> Derivation:
    """The uniform model's series in ω for a drop from rest at h, to second order (mex61, mex63)."""
    d = Derivation("fall", "Falling body: the perturbation series in ω (mex61, mex63)")
    h = sp.Symbol("h", positive=True)
    d.step("Uniform model, local frame (x south, y east, z up), n̂ = (−cos λ, 0, sin λ)", _equation_of_motion())
    terms = _series_solution(sp.Matrix([0, 0, h]), sp.zeros(3, 1), 2)
    for k, term in enumerate(terms):
        d.step(f"Order ω^{k}: r_{k}(t)", sp.Eq(sp.Symbol(f"r_{k}"), term, evaluate=False))
    T0 = sp.sqrt(2 * h / g)
    (south, east), time, eps = _landing(terms, T0, 2)
    south, east = (sp.simplify(v.subs(eps, omega)) for v in (south, east))
    d.step("Landing time T = T₀ + ω T₁ + ω² T₂, T₀ = √(2h/g)", sp.Eq(sp.Symbol("T"), sp.simplify(time.subs(eps, omega))))
    d.step("Deflection on landing, east (y) and south (x), to order ω²",
           [sp.Eq(sp.Symbol("d_y"), east), sp.Eq(sp.Symbol("d_x"), south)])
    core_east = omega * sp.cos(lam) * sp.sqrt(8 * h ** 3 / g) / 3
    core_south = sp.Rational(3, 2) * omega ** 2 * h ** 2 / g * sp.sin(lam) * sp.cos(lam)
    d.check("east deflection = (1/3) ω cos λ √(8h³/g), as in rotframe.core.fall (no ω² term)", east - core_east)
    d.check("south deflection = (3/2)(ω²h²/g) sin λ cos λ, as in rotframe.core.fall", south - core_south)
    d.step("Closed forms used by rotframe.core", [sp.Eq(sp.Symbol("d_y"), core_east),
                                                   sp.Eq(sp.Symbol("d_x"), core_south)], result=True)
    return d


def launch_series() -> Derivation:
    """First-order landing displacement of a projectile fired at any azimuth (mex65, mex66 and beyond)."""
    d = Derivation("launch", "Projectile: first-order perturbation in ω, any azimuth (mex65, mex66)")
    V, alpha, az = sp.symbols("v_0 alpha A_z", positive=True)
    v0 = V * sp.Matrix([-sp.cos(alpha) * sp.cos(az), sp.cos(alpha) * sp.sin(az), sp.sin(alpha)])
    d.step("Uniform model, local frame (x south, y east, z up)", _equation_of_motion())
    d.step("Launch velocity (azimuth A_z clockwise from north, elevation α)", sp.Eq(sp.Symbol("v_0"), v0,
                                                                                   evaluate=False))
    terms = _series_solution(sp.zeros(3, 1), v0, 1)
    d.step("Order ω: r_1(t)", sp.Eq(sp.Symbol("r_1"), terms[1], evaluate=False))
    T0 = 2 * V * sp.sin(alpha) / g
    (south, east), time, eps = _landing(terms, T0, 1)
    d.step("Flight time to first order", sp.Eq(sp.Symbol("T"), sp.simplify(time.subs(eps, omega))))
    dx = sp.simplify(south.coeff(eps, 1) * omega)
    dy = sp.simplify(east.coeff(eps, 1) * omega)
    d.step("Landing displacement, south and east, first order", [sp.Eq(sp.Symbol("Delta_x"), dx),
                                                                  sp.Eq(sp.Symbol("Delta_y"), dy)])
    s, c = sp.sin(lam), sp.cos(lam)
    vs, ve, vu = v0
    core_dx = omega * T0 ** 2 * (s * ve + c * vs * ve / vu)
    core_dy = omega * T0 ** 2 * (c * (ve ** 2 / vu - vu / 3) - s * vs)
    d.check("Δx = ωT₀²(s v_e + c v_s v_e/v_u), as in rotframe.core.launch", dx - core_dx)
    d.check("Δy = ωT₀²(c(v_e²/v_u − v_u/3) − s v_s), as in rotframe.core.launch", dy - core_dy)
    right = sp.simplify(dx * sp.sin(az) + dy * sp.cos(az))
    along = sp.simplify(-dx * sp.cos(az) + dy * sp.sin(az))
    d.step("Right of the track and along it", [sp.Eq(sp.Symbol("d_right"), right), sp.Eq(sp.Symbol("Delta_R"), along)],
           result=True)
    east_right = sp.simplify(right.subs(az, sp.pi / 2))
    east_along = along.subs(az, sp.pi / 2)
    d.check("due east, right = 4ωv₀³ sin λ sin²α cos α/g² (mex65)",
            east_right - 4 * omega * V ** 3 * s * sp.sin(alpha) ** 2 * sp.cos(alpha) / g ** 2)
    R = 2 * V ** 2 * sp.sin(alpha) * sp.cos(alpha) / g
    mex66 = sp.sqrt(2 * R ** 3 / g) * omega * c * (sp.sqrt(sp.cot(alpha)) - sp.tan(alpha) ** sp.Rational(3, 2) / 3)
    # SymPy will not take the half-integer powers apart, so this identity is
    # checked to 45 digits at rational values of every symbol.
    d.check("due east, ΔR = √(2R³/g) ω cos λ [cot^½ α − ⅓ tan^{3/2} α] (mex66)", east_along - mex66, exact=False)
    d.step("Due east (A_z = 90°): mex65 and mex66", [sp.Eq(sp.Symbol("d_right"), east_right),
                                                     sp.Eq(sp.Symbol("Delta_R"), east_along)])
    # Second order, due east: beyond the first order rotframe.core tabulates (its
    # exact solver has every order); tests check it against that solver.
    v_east = V * sp.Matrix([0, sp.cos(alpha), sp.sin(alpha)])
    (south2, east2), _time2, eps2 = _landing(_series_solution(sp.zeros(3, 1), v_east, 2), T0, 2)
    d.check("the second-order series repeats the first-order result due east",
            sp.Matrix([south2.coeff(eps2, 1) * omega - east_right, east2.coeff(eps2, 1) * omega - east_along]))
    d.step("Second order in ω, due east: the ω² terms of the deflection south and of the range",
           [sp.Eq(sp.Symbol("d_right^(2)"), sp.factor(sp.simplify(south2.coeff(eps2, 2))) * omega ** 2),
            sp.Eq(sp.Symbol("Delta_R^(2)"), sp.factor(sp.simplify(east2.coeff(eps2, 2))) * omega ** 2)],
           result=True)
    return d


SYSTEMS = {"rotating": rotating_frame, "meridian": meridian, "parabola": parabola, "fall": fall_series,
           "launch": launch_series}
