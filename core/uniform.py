"""Exact solution of the uniform model (docs/physics.md, model 2).

Equation of motion in the local rotating frame, uniform effective gravity:

    r̈ = −g ẑ − 2 ω⃗ × ṙ − ω⃗ × (ω⃗ × r)

With K the matrix of n̂ × (n̂ = ω⃗/ω) and θ = ωt, the solution is closed form
(no step-by-step integration). Seen from the inertial frame, gravity is a
vector rotating with the Earth; integrating it twice and rotating back gives

    r(t) = r₀ + t R(−θ) v₀ + t² [½ a₀ − A(θ) K a₀ + B(θ) K² a₀]
    v(t) = R(−θ) [(1 − θK) v₀ + t a₀]

where a₀ = −g ẑ − ω² K² r₀ is the acceleration at rest at r₀,
R(−θ) = 1 − sin θ K + (1 − cos θ) K² is the rotation by −θ about n̂, and

    A(θ) = (sin θ − θ cos θ)/θ²            = θ/3 − θ³/30 + …
    B(θ) = (θ²/2 + 1 − cos θ − θ sin θ)/θ² = θ²/8 − θ⁴/144 + …

Everything beyond the flat-Earth parabola r₀ + v₀t − ½gẑt² is written as
terms that are each small with θ, so a deflection of 10⁻¹⁵ m next to a drop of
1 mm keeps its full relative precision. The landing time (z = 0 on the way
down) is found as its shift from the flat-Earth time: for a small rotation by
Newton's method from the second-order series value, stopped by an a-priori
error bound; otherwise (and for the apex, v_z = 0) by a bracketed,
safeguarded Newton iteration. Both end at machine precision.
"""

from __future__ import annotations

import math

from collections import namedtuple

from functools import cached_property

from ._backend import EPS, ScalarMath, inputs, require, require_finite, require_latitude
from .constants import EARTH_ROTATION_RATE_RAD_S, STANDARD_GRAVITY_M_S2
from .frame import axis_cross, axis_cross2, is_zero, latitude_sincos, plus, times
from .series import OMC_COEFFS as _OMC_COEFFS
from .series import SIN_COEFFS as _SIN_COEFFS
from .series import horner as _horner
from .series import largest as _largest
from .series import take as _take

#: Status of an event search (landing or apex), the same codes in every model.
#: FOUND: the first event, to full precision.
FOUND = 0
#: NEVER: the event provably never happens (the body leaves for good); values NaN.
NEVER = 1
#: NOT_GUARANTEED: no first event could be guaranteed (search limits reached,
#: or the model's bounds do not hold there); values NaN.
NOT_GUARANTEED = 2
LANDED, NO_LANDING = FOUND, NEVER


# Taylor coefficients in u = θ² of sin θ/θ, (1 − cos θ)/θ², A(θ)/θ and B(θ)/θ²:
# twelve terms make each exact to rounding for |θ| < 1.
_A_COEFFS = [(-1) ** (k + 1) * 2 * k / math.factorial(2 * k + 1) for k in range(1, 13)]
_B_COEFFS = [(-1) ** m * (2 * m - 1) / math.factorial(2 * m) for m in range(2, 14)]
_SERIES = (_SIN_COEFFS, _OMC_COEFFS, _A_COEFFS, _B_COEFFS)


def _terms_needed(largest: float):
    """Series terms that make all four functions exact to rounding for |θ| ≤ largest;
    None when |θ| reaches 1 (then the closed forms are used)."""
    if not largest < 1.0:
        return None
    for n in range(1, 12):
        if all(abs(series[n] / series[0]) * largest ** (2 * n) < 0.5 * EPS for series in _SERIES):
            return n
    return 12


def rotation_integrals(xp, theta, terms=False):
    """A(θ) and B(θ) of the closed form, accurate to rounding for any θ."""
    if terms is False:
        terms = _terms_needed(_largest(xp, theta))
    u = theta * theta
    if terms is not None:  # the usual case: the series alone, only as long as needed
        return theta * _horner(_A_COEFFS[:terms], u), u * _horner(_B_COEFFS[:terms], u)
    small = abs(theta) < 1.0
    safe = xp.where(small, 1.0, theta)  # keeps 0/0 out of the unused branch
    a_series = theta * _horner(_A_COEFFS, u)
    b_series = u * _horner(_B_COEFFS, u)
    sin_t, cos_t = xp.sin(safe), xp.cos(safe)
    a_direct = (sin_t - safe * cos_t) / (safe * safe)
    b_direct = (0.5 * safe * safe + 1.0 - cos_t - safe * sin_t) / (safe * safe)
    return xp.where(small, a_series, a_direct), xp.where(small, b_series, b_direct)


class _Angles:
    """The t-dependent scalars of the closed form: θ = ωt, sin θ, 1 − cos θ, A(θ), B(θ).

    For |θ| < 1 all four come from short Taylor series (cheaper than sin and cos
    on large arrays, and exact to rounding); ``terms`` is their length.
    """

    __slots__ = ("theta", "sin", "one_minus_cos", "a", "b")

    def __init__(self, xp, omega, t, terms=False):
        theta = self.theta = omega * t
        if terms is False:
            terms = _terms_needed(_largest(xp, theta))
        if terms is None:
            self.sin = xp.sin(theta)
            half = xp.sin(0.5 * theta)
            self.one_minus_cos = 2.0 * half * half
            self.a, self.b = rotation_integrals(xp, theta, terms)
            return
        # Two series serve all four: with sin θ = θ(1 + u S₁) and 1 − cos θ =
        # u(½ + u O₁), u = θ², the integrals are A = θ(S₁ + ½ + u O₁) and
        # B = u(O₁ − S₁), sums of like-signed leading terms (no cancellation).
        u = theta * theta
        s1 = _horner(_SIN_COEFFS[1:terms + 1], u)
        o1 = _horner(_OMC_COEFFS[1:terms + 1], u)
        u_o1 = u * o1
        self.sin = theta * (1.0 + u * s1)
        self.one_minus_cos = u * (0.5 + u_o1)
        self.a = theta * (s1 + 0.5 + u_o1)
        self.b = u * (o1 - s1)


class _Problem:
    """Initial state and constants; the t-independent vectors of the closed form
    are computed on first use (a large problem solved in chunks never needs
    them whole)."""

    def __init__(self, xp, s, c, g, omega, r0, v0):
        self.xp, self.s, self.c, self.g, self.omega, self.r0, self.v0 = xp, s, c, g, omega, r0, v0
        self.terms = False  # series length for angles(); False: decide per call

    @cached_property
    def _k2r(self):
        return axis_cross2(self.s, self.c, self.r0)

    @cached_property
    def a0(self):
        """Acceleration at rest at r₀: −g ẑ − ω² n̂ × (n̂ × r₀)."""
        w2, k2r = self.omega * self.omega, self._k2r
        return (-times(w2, k2r[0]), -times(w2, k2r[1]), plus(-self.g, -times(w2, k2r[2])))

    @cached_property
    def centrifugal0(self):
        w2 = self.omega * self.omega
        return tuple(-times(0.5 * w2, k) for k in self._k2r)

    @cached_property
    def kv(self):
        return axis_cross(self.s, self.c, self.v0)

    @cached_property
    def k2v(self):
        return axis_cross(self.s, self.c, self.kv)

    @cached_property
    def ka(self):
        return axis_cross(self.s, self.c, self.a0)

    @cached_property
    def k2a(self):
        return axis_cross(self.s, self.c, self.ka)

    @cached_property
    def _b(self):
        """v(t) = R(−θ) u with u = v₀ + t b, b = a₀ − ω n̂ × v₀."""
        return tuple(plus(self.a0[i], -times(self.omega, self.kv[i])) for i in range(3))

    @cached_property
    def _vz(self):
        """The z row of R(−θ) u: v_z = u_z + sin θ · c u_y − (1 − cos θ) · c (c u_z + s u_x)."""
        s, c, v0, b = self.s, self.c, self.v0, self._b
        return (v0[2], b[2], times(c, v0[1]), times(c, b[1]), times(c, plus(times(c, v0[2]), times(s, v0[0]))),
                times(c, plus(times(c, b[2]), times(s, b[0]))))

    def angles(self, t) -> _Angles:
        return _Angles(self.xp, self.omega, t, self.terms)

    def deviation(self, t, axes=(0, 1, 2), angles=None):
        """r(t) minus the flat-Earth parabola r₀ + v₀t − ½gẑt², for the given axes."""
        q = angles or self.angles(t)
        t2 = t * t
        return tuple(
            plus(times(t, plus(times(q.one_minus_cos, self.k2v[i]), -times(q.sin, self.kv[i]))),
                 times(t2, plus(self.centrifugal0[i], plus(-times(q.a, self.ka[i]), times(q.b, self.k2a[i])))))
            for i in axes
        )

    def position(self, t, angles=None):
        dev = self.deviation(t, angles=angles)
        flat = (
            self.r0[0] + self.v0[0] * t,
            self.r0[1] + self.v0[1] * t,
            self.r0[2] + self.v0[2] * t - 0.5 * self.g * t * t,
        )
        return tuple(flat[i] + dev[i] for i in range(3))

    def velocity(self, t, angles=None):
        """v(t) = R(−θ)[(1 − θK)v₀ + t a₀]."""
        q = angles or self.angles(t)
        u = tuple(self.v0[i] + t * self._b[i] for i in range(3))
        ku = axis_cross(self.s, self.c, u)
        k2u = axis_cross(self.s, self.c, ku)
        return tuple(u[i] - q.sin * ku[i] + q.one_minus_cos * k2u[i] for i in range(3))

    def vertical_velocity(self, t, angles=None):
        """v_z(t) alone, from the precomputed z row of R(−θ)."""
        q = angles or self.angles(t)
        uz0, uz1, y0, y1, m0, m1 = self._vz
        return plus(plus(uz0, times(t, uz1)), plus(times(q.sin, plus(y0, times(t, y1))),
                                                   -times(q.one_minus_cos, plus(m0, times(t, m1)))))

    def acceleration(self, t):
        """The equation of motion evaluated on the solution (for Newton steps)."""
        q = self.angles(t)
        r, v = self.position(t, q), self.velocity(t, q)
        kv = axis_cross(self.s, self.c, v)
        k2r = axis_cross2(self.s, self.c, r)
        w, w2 = self.omega, self.omega * self.omega
        return (
            -2 * w * kv[0] - w2 * k2r[0],
            -2 * w * kv[1] - w2 * k2r[1],
            -self.g - 2 * w * kv[2] - w2 * k2r[2],
        )


    # -- interface of _first_event (safe steps) ------------------------------

    @property
    def shape(self):
        xp = self.xp
        return xp.broadcast_shapes(*(xp.shape(f) for f in (self.s, self.c, self.g, self.omega, *self.r0, *self.v0)))

    @property
    def size(self):
        shape = self.shape
        return int(self.xp.prod(shape)) if shape else 1

    def take(self, sel):
        """The cases ``sel`` (flat indices) as a 1-D problem."""
        xp, shape = self.xp, self.shape
        cases = shape if shape else (1,)

        def pick(v):
            if type(v) in (float, int) or (xp.ndim(v) == 0 and shape):
                return v  # plain zeros and values shared by all cases stay single
            return xp.broadcast_to(v, cases).ravel().take(sel)

        return _Problem(xp, pick(self.s), pick(self.c), pick(self.g), pick(self.omega),
                        tuple(map(pick, self.r0)), tuple(map(pick, self.v0)))

    @cached_property
    def extremes(self):
        """Bounds over all cases for _concave_until: (|v₀ + ω⃗ × r₀|, |r₀|, |ω|, g max, g min)."""
        xp = self.xp
        big = lambda v: _largest_abs(xp, v)  # noqa: E731
        w_big = big(self.omega)
        v, r = [big(u) for u in self.v0], [big(u) for u in self.r0]
        # x * x, not x ** 2: a float power raises OverflowError where a product gives inf
        r_norm = math.sqrt(sum(x * x for x in r))
        v_big = math.sqrt(sum(x * x for x in v)) + w_big * r_norm
        return v_big, r_norm, w_big, big(self.g), float(xp.min(self.g))

    @cached_property
    def scale(self):
        """A time scale (caps a step where nothing bounds it): twice the flat flight time."""
        xp, g = self.xp, self.g
        vz, z0 = self.v0[2], self.r0[2]
        return 2.0 * (vz + xp.sqrt(vz * vz + 2.0 * g * xp.maximum(z0, 0.0))) / g + 1e-300

    def _state(self, t):
        st = _UState()
        q = self.angles(t)
        st.t, st.r, st.v = t, self.position(t, q), self.velocity(t, q)
        w, w2 = self.omega, self.omega * self.omega
        kv = axis_cross(self.s, self.c, st.v)
        k2r = axis_cross2(self.s, self.c, st.r)
        st.acc = tuple(plus(-self.g if i == 2 else 0.0, -w2 * k2r[i] - 2.0 * w * kv[i]) for i in range(3))
        # ȧ_z = −ω²(K²v)_z − 2ω(Ka)_z with (Kv)_z = −c v_y, (K²v)_z = −c (Kv)_y
        st.jerk_z = w2 * self.c * kv[1] + 2.0 * w * self.c * st.acc[1]
        return st

    def start(self, kind):
        return self._state(0.0 * self.scale)

    def advance(self, st, tau, kind):
        return self._state(st.t + tau)

    def final(self, st, tau):
        t = st.t + tau
        return t, self.position(t)

    def values(self, st, kind):
        if kind == "landing":
            return st.r[2], st.v[2], st.acc[2]
        return st.v[2], st.acc[2], st.jerk_z

    def third_bound(self, st, tau, kind):
        """Bound on |ȧ_z| (landing) or |ä_z| (apex) over [t, t + τ].

        In the inertial frame (same origin, v_I = v + ω⃗ × r) gravity keeps its
        size g: |r| ≤ |r(t)| + |v_I(t)|τ + ½gτ², |v| ≤ |v_I(t)| + gτ + ω|r|,
        |a| ≤ g + ω²|r| + 2ω|v|, |ȧ| ≤ ω²|v| + 2ω|a|, |ä| ≤ ω²|a| + 2ω|ȧ|.
        """
        xp, g, w = self.xp, self.g, abs(self.omega)
        r, v = st.r, st.v
        kr = axis_cross(self.s, self.c, r)
        vi = tuple(v[i] + self.omega * kr[i] for i in range(3))
        vi_norm = xp.sqrt(vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2])
        r_max = xp.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) + vi_norm * tau + 0.5 * g * tau * tau
        v_max = vi_norm + g * tau + w * r_max
        a_max = g + w * w * r_max + 2.0 * w * v_max
        j_max = w * w * v_max + 2.0 * w * a_max
        return j_max if kind == "landing" else w * w * a_max + 2.0 * w * j_max

    def never(self, st, kind):
        return False if self.xp is ScalarMath else self.xp.zeros(self.xp.shape(st.t), dtype=bool)

    def invalid(self, st, kind):
        return False if self.xp is ScalarMath else self.xp.zeros(self.xp.shape(st.t), dtype=bool)

    def accept(self, st, kind):
        return True if self.xp is ScalarMath else self.xp.ones(self.xp.shape(st.t), dtype=bool)


class _UState:
    __slots__ = ("t", "r", "v", "acc", "jerk_z")


def _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, t_s=0.0):
    """The problem and the time ``t_s`` converted to the same back end."""
    xp, x0, y0, z0, vx, vy, vz, lat, g, w, t = inputs(*position_m, *velocity_m_s, lat_deg, g_m_s2, omega_rad_s, t_s)
    # Components given as plain zeros stay plain zeros: the closed form skips them.
    x0, y0, z0, vx, vy, vz = (0.0 if type(given) in (float, int) and given == 0 else value
                              for given, value in zip((*position_m, *velocity_m_s), (x0, y0, z0, vx, vy, vz)))
    require_latitude(xp, lat)
    require(xp, "g_m_s2", g, g > 0, "a finite number > 0")
    named = (("g_m_s2", g), ("omega_rad_s", w), ("position_m", x0), ("position_m", y0), ("position_m", z0),
             ("velocity_m_s", vx), ("velocity_m_s", vy), ("velocity_m_s", vz))
    # One pass over the sum first: it is finite when every term is (barring an
    # overflow, which only sends us to the check that names the culprit).
    if not xp.all(xp.isfinite(g + w + x0 + y0 + z0 + vx + vy + vz)):
        for name, value in named:
            require_finite(xp, name, value)
    s, c = latitude_sincos(xp, lat)
    return _Problem(xp, s, c, g, w, (x0, y0, z0), (vx, vy, vz)), t


def state_at(
    t_s,
    position_m,
    velocity_m_s,
    lat_deg,
    g_m_s2=STANDARD_GRAVITY_M_S2,
    omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
):
    """Exact position (m) and velocity (m/s) at time ``t_s`` (s), local frame.

    ``position_m`` and ``velocity_m_s`` are (south, east, up) tuples at t = 0.
    """
    problem, t = _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, t_s)
    require_finite(problem.xp, "t_s", t)
    return problem.position(t), problem.velocity(t)


class Landing(namedtuple("Landing", [
    "time_s", "flat_time_s", "time_shift_s", "position_m", "displacement_m", "status"
])):
    """Where and when a body first returns to z = 0 in the uniform model.

    ``flat_time_s`` is the flat-Earth (ω = 0) time; ``time_shift_s`` the exact
    change of it; ``displacement_m`` the landing point minus the flat-Earth
    landing point, each component to full relative precision; ``status`` is
    FOUND (= LANDED), or NOT_GUARANTEED with the values NaN.
    """

    __slots__ = ()

def _newton_small_rotation(xp, f_and_slope, curvature, start, max_iter=8):
    """Plain Newton from a series guess (see _second_order_shift), for a small rotation (|θ| < 0.1).

    There it converges quadratically, and the next error is bounded by
    ``curvature`` × step² (curvature ≥ |f''|/2|f'|), so the loop can stop as
    soon as that bound is below rounding, without a confirming evaluation.
    Returns the root and whether every element converged.
    """
    x = start
    for _ in range(max_iter):
        f, slope = f_and_slope(x)
        step = f / slope
        x = x - step
        if xp.all(curvature * (step * step) <= EPS * abs(x)):
            return x, True
    return x, False


def _safeguarded_newton(xp, f_and_slope, lo, hi, start, scale, max_iter=80):
    """Root of a bracketed function, Newton steps with bisection as the fallback.

    ``f_and_slope(x)`` returns (f, f'); f(lo) > 0 > f(hi) elementwise. Stops
    where a step is below rounding of x (relative) or of ``scale`` × 1e-300.
    """
    x = start
    done = 0.0 * x != 0.0 * x  # False everywhere, in the back end's type
    for _ in range(max_iter):
        f, slope = f_and_slope(x)
        root_hit = f == 0
        lo = xp.where(f > 0, x, lo)
        hi = xp.where(f < 0, x, hi)
        ok_slope = slope != 0
        newton = x - f / xp.where(ok_slope, slope, 1.0)
        inside = ok_slope & (newton > lo) & (newton < hi)
        new = xp.where(root_hit, x, xp.where(inside, newton, 0.5 * (lo + hi)))
        step = abs(new - x)
        converged = root_hit | (step <= 4 * EPS * abs(new)) | (step <= 1e-300 * scale) | (hi - lo <= 4 * EPS * abs(new))
        x = xp.where(done, x, new)
        done = done | converged
        if xp.all(done):
            break
    return x


def landing(
    position_m,
    velocity_m_s,
    lat_deg,
    g_m_s2=STANDARD_GRAVITY_M_S2,
    omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
) -> Landing:
    """Exact time, point and displacement from the flat-Earth landing of the
    FIRST return to the ground (z = 0 going down).

    The start must be on or above the ground (z₀ ≥ 0) and, on the ground, move
    upward. Off the equator the body always comes down (in the inertial frame
    the axial part of gravity, g sin λ, is constant); where the search cannot
    guarantee the first landing the status is NOT_GUARANTEED and the values NaN.
    """
    problem, _t = _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s)
    xp, z0, vz = problem.xp, problem.r0[2], problem.v0[2]
    require(xp, "position_m", z0, z0 >= 0, "on or above the ground (z >= 0)")
    require(xp, "velocity_m_s", vz, (z0 > 0) | (vz > 0), "upward when starting on the ground")
    if xp is ScalarMath:
        return _solve_landing(problem)
    result = _in_chunks(problem, _solve_landing, Landing)
    if type(result.status) is int:  # solved in one piece, every case landed
        shape = xp.shape(result.time_s)
        zeros = xp.zeros(shape)
        # The flat-Earth time depends on the start alone: an array of ω alone left it one value.
        result = result._replace(status=xp.zeros(shape, dtype=xp.int8), position_m=(*result.position_m[:2], zeros),
                                 displacement_m=(*result.displacement_m[:2], zeros),
                                 flat_time_s=result.flat_time_s + zeros)
    return result


_CHUNK = 16384  # elements per pass: a few hundred KiB per array, so the many small steps run in cache


def _in_chunks(problem, solve, result_type):
    """``solve`` on slices of a large problem (about twice as fast as on whole
    arrays, which spill out of the cache between the solver's many steps)."""
    xp = problem.xp
    fields = (problem.s, problem.c, problem.g, problem.omega, *problem.r0, *problem.v0)
    shape = xp.broadcast_shapes(*(xp.shape(f) for f in fields))
    size = int(xp.prod(shape)) if shape else 1
    if size <= 2 * _CHUNK:
        return solve(problem)
    # Arrays are cut into chunks; single values (and exact zeros) pass as they are.
    flat = [f if xp.ndim(f) == 0 else xp.broadcast_to(f, shape).ravel() for f in fields]
    extremes = problem.extremes  # one pass over the whole input, valid for every chunk
    parts = []
    for start in range(0, size, _CHUNK):
        s, c, g, w, x0, y0, z0, vx, vy, vz = (f if xp.ndim(f) == 0 else f[start:start + _CHUNK] for f in flat)
        part = _Problem(xp, s, c, g, w, (x0, y0, z0), (vx, vy, vz))
        part.extremes = extremes
        parts.append(solve(part))

    def joined(values):
        if isinstance(values[0], tuple):
            return tuple(joined([v[i] for v in values]) for i in range(len(values[0])))
        if all(type(v) is int and v == FOUND for v in values):  # a status, FOUND everywhere
            return xp.zeros(shape, dtype=xp.int8)
        if all(type(v) is float and v == 0.0 for v in values):  # landing heights, all exactly zero
            return xp.zeros(shape)
        out = xp.empty(size, dtype=xp.int8 if type(values[0]) is int else xp.asarray(values[0]).dtype)
        for k, value in enumerate(values):
            out[k * _CHUNK:(k + 1) * _CHUNK] = value
        return out.reshape(shape)

    return result_type(**{name: joined([getattr(part, name) for part in parts]) for name in result_type._fields})


def _solve_landing(problem) -> Landing:
    xp, g = problem.xp, problem.g
    z0, vz = problem.r0[2], problem.v0[2]
    # The flat-Earth speed of descent at z = 0, √(v_z² + 2g z₀), as a hypotenuse: v_z² underflows
    # below 1e-154 m/s (to 0 below 1e-162, where g/w would divide by zero).
    w_land = xp.hypot(vz, xp.sqrt(2 * g * z0))
    t_flat = (vz + w_land) / g

    def height_and_rate(delta):
        t = t_flat + delta
        q = problem.angles(t)
        dev_z = problem.deviation(t, axes=(2,), angles=q)[0]
        return dev_z - delta * (w_land + 0.5 * g * delta), problem.vertical_velocity(t, q)

    first = False
    largest_theta = _largest(xp, abs(problem.omega) * 1.5 * t_flat)
    if largest_theta < 0.1:
        problem.terms = _terms_needed(largest_theta)
        delta, converged = _newton_small_rotation(xp, height_and_rate, g / w_land,
                                                  _second_order_shift(problem, t_flat, w_land))
        if converged:
            # The root found is the first landing where z is provably concave
            # over the whole flight and the root lies inside it.
            first = _concave_until(problem, 1.5 * t_flat) & (abs(delta) < 0.5 * t_flat)
    if xp.all(first):
        # A plain FOUND for the whole set: the caller makes the array once.
        return _landing_result(problem, t_flat, delta, FOUND)
    # The rest by safe steps (always the first landing, or NOT_GUARANTEED).
    problem.terms = False
    if xp is ScalarMath:
        t, _r, status = _first_event(problem, "landing", _MAX_STEPS)
        return _landing_result(problem, t_flat, t - t_flat, status)
    shape = problem.shape
    t_flat = xp.broadcast_to(t_flat, shape)
    delta = xp.broadcast_to(delta, shape).copy() if largest_theta < 0.1 else xp.zeros(shape)
    rest = xp.flatnonzero(~xp.broadcast_to(first, shape))
    t, _r, status_rest = _first_event(problem.take(rest), "landing", _MAX_STEPS)
    delta.ravel()[rest] = t - t_flat.ravel().take(rest)
    status = xp.zeros(shape, dtype=xp.int8)
    status.ravel()[rest] = status_rest
    return _landing_result(problem, t_flat, delta, status)


def _landing_result(problem, t_flat, delta, status) -> Landing:
    t = t_flat + delta
    dev = problem.deviation(t, axes=(0, 1))
    v0 = problem.v0
    # z = 0 on landing: a plain zero where every case landed (the caller makes
    # one zero array for all), else 0 × t (NaN where no landing was found).
    zero = 0.0 if type(status) is int and status == FOUND and problem.xp is not ScalarMath else 0.0 * t
    displacement = (v0[0] * delta + dev[0], v0[1] * delta + dev[1], zero)
    position = (problem.r0[0] + v0[0] * t + dev[0], problem.r0[1] + v0[1] * t + dev[1], zero)
    return Landing(time_s=t, flat_time_s=t_flat, time_shift_s=delta, position_m=position, displacement_m=displacement,
                   status=status)


def _concave_until(problem, t_hi):
    """Whether a_z = −g − ω²(K²r)_z − 2ω(Kv)_z < 0 over [0, t_hi] (per case).

    In the inertial frame gravity keeps its size g (it only turns with the
    Earth), so |r| ≤ |r₀| + |v_I|t + ½gt² and |v| ≤ |v_I| + gt + ω|r|, v_I =
    v₀ + ω⃗ × r₀; then |a_z + g| ≤ ω²|r| + 2ω|v|. A concave z(t) with z(0) ≥ 0 has
    one zero in (0, t_hi] (besides t = 0 for a start on the ground), and v_z
    one zero. For arrays the bound is tried first with the extreme values of
    the inputs (a few reductions), then case by case if that fails.
    """
    xp = problem.xp
    s, c, g, w = problem.s, problem.c, problem.g, abs(problem.omega)
    kr = axis_cross(s, c, problem.r0)
    v_inertial = tuple(plus(problem.v0[i], times(problem.omega, kr[i])) for i in range(3))

    def holds(v_i, r_i, w, g_hi, g_lo, t):
        r_max = r_i + v_i * t + 0.5 * g_hi * t * t
        v_max = v_i + g_hi * t + w * r_max
        return w * w * r_max + 2.0 * w * v_max < g_lo

    if xp is ScalarMath:
        return holds(math.sqrt(_sum_squares(v_inertial)), math.sqrt(_sum_squares(problem.r0)), w, g, g, t_hi)
    v_big, r_big, w_big, g_hi, g_lo = problem.extremes
    if holds(v_big, r_big, w_big, g_hi, g_lo, _largest_abs(xp, t_hi)):
        return True
    return holds(xp.sqrt(_sum_squares(v_inertial)), xp.sqrt(_sum_squares(problem.r0)), w, g, g, t_hi)


def _largest_abs(xp, v):
    """max |v| by two reductions (no temporary array); 0 for a plain zero."""
    return 0.0 if is_zero(v) else max(float(xp.max(v)), -float(xp.min(v)))


def _sum_squares(v):
    return plus(plus(times(v[0], v[0]), times(v[1], v[1])), times(v[2], v[2]))


_MAX_STEPS = 2000  # safe steps before a search gives up (NOT_GUARANTEED); ωT = 50 needs ~120


def _second_order_shift(problem, t0, descent):
    """The landing-time shift to second order in ω, from the series of the closed
    form (sin θ ≈ θ, 1 − cos θ ≈ θ²/2, A ≈ θ/3, B ≈ θ²/8): two Newton steps from
    here reach rounding where three were needed from the flat-Earth time.

    With the deviation z(t) = ω D₁(t) + ω² D₂(t) + …, where
    D₁ = −t² (n̂×v₀)_z − t³ (n̂×a₀)_z/3 and
    D₂ = t³ (n̂×(n̂×v₀))_z/2 − t² (n̂×(n̂×r₀))_z/2 + t⁴ (n̂×(n̂×a₀))_z/8,
    the root of −Wδ − gδ²/2 + z(t₀ + δ) is δ₁ = ωD₁/W, then
    δ = δ₁ + (ω²D₂ + ωD₁′ δ₁ − gδ₁²/2)/W.
    """
    w, g = problem.omega, problem.g
    kv, k2v, ka, k2a, k2r = problem.kv[2], problem.k2v[2], problem.ka[2], problem.k2a[2], problem._k2r[2]
    t2 = t0 * t0
    first = w * t2 * (-kv - t0 * ka / 3)
    slope = w * t0 * (-2 * kv - t0 * ka)
    second = w * w * t2 * (t0 * k2v / 2 - k2r / 2 + t2 * k2a / 8)
    delta1 = first / descent
    return delta1 + (second + slope * delta1 - 0.5 * g * delta1 * delta1) / descent


class Apex(namedtuple("Apex", ["time_s", "position_m", "status"])):
    """First top (v_z = 0 going from up to down) of the exact path; ``status``
    FOUND, or NOT_GUARANTEED with the values NaN."""

    __slots__ = ()

def apex(
    position_m,
    velocity_m_s,
    lat_deg,
    g_m_s2=STANDARD_GRAVITY_M_S2,
    omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
) -> Apex:
    """Exact time and position of the first top of the path (requires v_z₀ > 0)."""
    problem, _t = _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s)
    xp, g, vz = problem.xp, problem.g, problem.v0[2]
    require(xp, "velocity_m_s", vz, vz > 0, "upward (v_z > 0) to have an apex")
    t_flat = vz / g

    def rate_and_slope(tau):
        t = t_flat + tau
        return problem.vertical_velocity(t), problem.acceleration(t)[2]

    # v_z > 0 at the start, < 0 once past the top (expand until it is); the top
    # is the first one where a_z < 0 throughout.
    lo = -t_flat
    hi = 0.0 * t_flat + t_flat
    for _ in range(4):
        v_hi = rate_and_slope(hi)[0]
        if xp.all(v_hi < 0):
            break
        hi = xp.where(v_hi < 0, hi, 2.0 * hi)
    first = _concave_until(problem, t_flat + hi) & (v_hi < 0)
    if xp.all(first):
        tau = _safeguarded_newton(xp, rate_and_slope, lo, hi, 0.0 * t_flat, t_flat)
        t = t_flat + tau
        status = FOUND if xp is ScalarMath else xp.zeros(problem.shape, dtype=xp.int8)
    elif xp is ScalarMath:
        t, _r, status = _first_event(problem, "apex", _MAX_STEPS)
    else:
        # Bracketed Newton where the top is certified unique, safe steps elsewhere.
        shape = problem.shape
        first = xp.broadcast_to(first, shape)
        t = xp.full(shape, xp.nan)
        status = xp.zeros(shape, dtype=xp.int8)
        good, rest = xp.flatnonzero(first), xp.flatnonzero(~first)
        if good.size:
            sub = problem.take(good)
            t_sub = xp.broadcast_to(t_flat, shape).ravel().take(good)
            hi_sub = xp.broadcast_to(hi, shape).ravel().take(good)

            def sub_rate(tau):
                return sub.vertical_velocity(t_sub + tau), sub.acceleration(t_sub + tau)[2]

            t.ravel()[good] = t_sub + _safeguarded_newton(xp, sub_rate, -t_sub, hi_sub, 0.0 * t_sub, t_sub)
        t.ravel()[rest], _r, status.ravel()[rest] = _first_event(problem.take(rest), "apex", _MAX_STEPS)
    return Apex(time_s=t, position_m=problem.position(t), status=status)


def first_order_path(t_s, position_m, velocity_m_s, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2,
                     omega_rad_s=EARTH_ROTATION_RATE_RAD_S):
    """Position (m) at ``t_s`` to first order in ω: the flat parabola plus
    ω r₁(t), r₁ = −n̂ × (v₀ t² − g ẑ t³/3) (the Coriolis force on the parabola)."""
    problem, t = _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, t_s)
    v0, g, w = problem.v0, problem.g, problem.omega
    t2 = t * t
    drive = (v0[0] * t2, v0[1] * t2, v0[2] * t2 - g * t2 * t / 3)
    r1 = axis_cross(problem.s, problem.c, drive)
    flat = (problem.r0[0] + v0[0] * t, problem.r0[1] + v0[1] * t, problem.r0[2] + v0[2] * t - 0.5 * g * t2)
    return tuple(flat[i] - w * r1[i] for i in range(3))


# ---------------------------------------------------------------------------
# The first event of any model, by safe steps (shared with rotframe.core.sphere)

def _take_state(state, sel):
    new = object.__new__(type(state))
    for name in type(state).__slots__:
        if hasattr(state, name):
            setattr(new, name, _take(getattr(state, name), sel))
    return new


def _minimum(xp, a, b):
    return (a if a <= b else b) if xp is ScalarMath else xp.minimum(a, b)


def _first_crossing(xp, f, f1, m):
    """Smallest τ > 0 where f + f₁τ − ½mτ² reaches zero (f ≥ 0); inf if it never does."""
    disc = f1 * f1 + 2.0 * m * f
    root_disc = xp.sqrt(xp.maximum(disc, 0.0))
    falling = f1 < 0
    # Falling: 2f/(√disc − f₁) (no cancellation); rising: (f₁ + √disc)/m.
    fall_den = xp.where(falling, root_disc - f1, 1.0)
    rise_den = xp.where(m > 0, m, 1.0)
    on_fall = xp.where(disc >= 0, 2.0 * f / fall_den, xp.inf)
    on_rise = xp.where(m > 0, (f1 + root_disc) / rise_den, xp.inf)
    return xp.where(falling, on_fall, on_rise)


def _first_event(problem, kind, max_steps):
    """First descending zero of the event function ``kind`` of ``problem``.

    From each point t the function f obeys |f(t + τ) − (f + f′τ + ½f″τ²)| ≤ ⅙Bτ³
    for τ ≤ τ_cap, B a rigorous bound on |f‴| over the step (the problem's
    business). The step goes to the first zero of the lower bound (as a
    quadratic, the cubic term folded in at τ_cap), so f > 0 is guaranteed up to
    there: the steps converge to the first zero from below, at a cubic rate
    once near it. When the lower and upper bounds' zeros agree to rounding
    (and the step is small enough for a quadratic extrapolation of the state
    to be exact to rounding), the zero of the middle model is the event; with
    a larger step the problem's ``final`` gives the exact position there.

    ``problem`` provides start(kind), advance(state, τ, kind),
    values(state, kind) → (f, f′, f″), third_bound(state, τ, kind),
    never(state, kind), invalid(state, kind), accept(state, kind),
    final(state, τ) → (t, r), scale, size and take(selection); states carry
    t, r, v and acc. Returns (time,
    position tuple, status) with NaN where the status is not FOUND.
    """
    xp = problem.xp
    state = problem.start(kind)
    if xp is ScalarMath:
        for _ in range(max_steps):
            status, tau, last = _event_step(xp, problem, state, kind)
            if status is not None:
                if status == FOUND:
                    return (*_finish(problem, state, last), FOUND)
                return xp.nan, (xp.nan, xp.nan, xp.nan), status
            state = problem.advance(state, tau, kind)
        return xp.nan, (xp.nan, xp.nan, xp.nan), NOT_GUARANTEED
    n = problem.size
    out_t = xp.full(n, xp.nan)
    out_r = [xp.full(n, xp.nan) for _ in range(3)]
    out_status = xp.full(n, NOT_GUARANTEED, dtype=xp.int8)
    index = xp.arange(n)  # the original case of each element being stepped
    live = xp.ones(n, dtype=bool)  # not finished yet (finished ones are dropped in batches)
    for _ in range(max_steps):
        status, tau, last = _event_step(xp, problem, state, kind)
        done_mask = (status >= 0) & live
        if xp.any(done_mask):
            done = xp.flatnonzero(done_mask)
            where = index.take(done)
            status_done = status.take(done)
            out_status[where] = status_done
            # Only found events are finished, as on the float path: a case that
            # never lands has no finishing step (τ₀ = ∞), its outputs stay NaN.
            found = xp.flatnonzero(status_done == FOUND)
            if found.size:
                t_hit, r_hit = _finish(problem, state, last, done.take(found))
                out_t[where.take(found)] = t_hit
                for i in range(3):
                    out_r[i][where.take(found)] = r_hit[i]
            live[done] = False
            left = int(xp.count_nonzero(live))
            if not left:
                break
            if left <= 0.75 * live.size:  # drop the finished cases
                keep = xp.flatnonzero(live)
                index, problem, state, tau = index.take(keep), problem.take(keep), _take_state(state, keep), tau.take(keep)
                live = xp.ones(left, dtype=bool)
        # Finished cases still in the arrays take a harmless step of zero.
        state = problem.advance(state, xp.where(live, tau, 0.0), kind)
    return out_t, tuple(out_r), out_status


def _finish(problem, state, tau, sel=None):
    """Time and position τ after the state (for the cases ``sel``, an index
    array): r + vτ + ½aτ² where τ is tiny (exact to rounding), else the
    problem's exact state there."""
    xp = problem.xp
    if xp is ScalarMath:
        if tau <= _FINISH * state.t:
            half = 0.5 * tau * tau
            return state.t + tau, tuple(state.r[i] + state.v[i] * tau + state.acc[i] * half for i in range(3))
        return problem.final(state, tau)
    tau = tau.take(sel)
    sub = _take_state(state, sel)
    half = 0.5 * tau * tau
    t_out = sub.t + tau
    r_out = [sub.r[i] + sub.v[i] * tau + sub.acc[i] * half for i in range(3)]
    far = xp.flatnonzero(tau > _FINISH * sub.t)
    if far.size:
        t_far, r_far = problem.take(sel.take(far)).final(_take_state(sub, far), tau.take(far))
        t_out[far] = t_far
        for i in range(3):
            r_out[i][far] = r_far[i]
    return t_out, tuple(r_out)


#: A finishing step τ ≤ this × t keeps the quadratic extrapolation's error,
#: relative (τ/t)³, below rounding.
_FINISH = 2.5e-6


def _safe_step(xp, problem, state, f, f1, f2, kind):
    """The longest step over which f provably stays positive: (τ, margin, τ₀),
    τ₀ the zero of the model without margin."""
    t = state.t
    tau0 = _first_crossing(xp, f, f1, -f2)
    cap = _minimum(xp, tau0, xp.maximum(t, problem.scale))
    margin = problem.third_bound(state, cap, kind) * cap / 3.0
    tau = _minimum(xp, _first_crossing(xp, f, f1, -f2 + margin), cap)
    if xp.any(tau < 0.125 * cap):
        # A step much shorter than its cap was limited by a bound that had to
        # hold over the whole cap; over a shorter cap the bound is tighter.
        # Try caps shrinking by 4 and keep the longest step (never shorter).
        trial = cap
        for _ in range(12):
            trial = 0.25 * trial
            margin_k = problem.third_bound(state, trial, kind) * trial / 3.0
            tau_k = _minimum(xp, _first_crossing(xp, f, f1, -f2 + margin_k), trial)
            better = tau_k > tau
            if not xp.any(better):
                break
            tau = xp.where(better, tau_k, tau)
            margin = xp.where(better, margin_k, margin)
    return tau, margin, tau0


def _event_step(xp, problem, state, kind):
    """(status or −1 per case, next safe step, finishing step).

    A problem whose bounds hold only while a second function stays positive
    (the sphere's height above the ground, for its apex) names it in
    ``guard(state, kind)``: steps then keep it positive too, and where it
    reaches zero first the event never comes (NEVER).
    """
    f, f1, f2 = problem.values(state, kind)
    t = state.t
    tau, margin, tau0 = _safe_step(xp, problem, state, f, f1, f2, kind)
    guard = problem.guard(state, kind) if hasattr(problem, "guard") else None
    grounded = False
    if guard is not None:
        g, g1, g2, guard_kind = guard
        tau_g = _safe_step(xp, problem, state, g, g1, g2, guard_kind)[0]
        grounded = ((g <= 0) & (t > 0)) | (tau_g <= 4 * EPS * t)
        guarded = tau_g < tau
        tau = xp.where(guarded, tau_g, tau)
    tau_up = _first_crossing(xp, f, f1, -f2 - margin)
    # Converged: the zero lies in [t + τ, t + τ_up], narrower than rounding.
    finished = tau_up - tau <= 2 * EPS * t
    on_ground = (f <= 0) & ((t > 0) | (f1 <= 0))
    last = xp.where(on_ground, 0.0, tau0)
    if xp is ScalarMath:
        if not (math.isfinite(tau) and math.isfinite(f)) or problem.invalid(state, kind):
            return NOT_GUARANTEED, tau, last
        if on_ground or finished:
            return (FOUND if problem.accept(state, kind) else NOT_GUARANTEED), tau, last
        if grounded or problem.never(state, kind):
            return NEVER, tau, last
        return None, tau, last
    hit = on_ground | finished
    bad = ~(xp.isfinite(tau) & xp.isfinite(f)) | problem.invalid(state, kind)
    never = problem.never(state, kind) | grounded
    accepted = problem.accept(state, kind)
    status = xp.where(bad, NOT_GUARANTEED, xp.where(hit, xp.where(accepted, FOUND, NOT_GUARANTEED),
                                                   xp.where(never, NEVER, -1)))
    return status, tau, last
