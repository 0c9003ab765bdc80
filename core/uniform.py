"""Exact solution of the uniform model (physics.md, model 2).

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
1 mm keeps its full relative precision. Landing (z = 0 on the way down) and
apex (v_z = 0) times are found by safeguarded Newton iteration on the shift
from the flat-Earth time, to machine precision.
"""

from __future__ import annotations

from dataclasses import dataclass

from ._backend import inputs, require, require_finite, require_latitude
from .constants import EARTH_ROTATION_RATE_RAD_S, STANDARD_GRAVITY_M_S2
from .frame import axis_cross, axis_cross2, latitude_sincos

_EPS = 2.220446049250313e-16

# Taylor coefficients of A(θ)/θ and B(θ)/θ² in powers of u = θ²; enough terms
# that the series is exact to rounding for |θ| < 1.
_A_COEFFS = []
_B_COEFFS = []


def _factorial(n: int) -> int:
    out = 1
    for k in range(2, n + 1):
        out *= k
    return out


for _k in range(1, 13):
    _A_COEFFS.append((-1) ** (_k + 1) * 2 * _k / _factorial(2 * _k + 1))
for _m in range(2, 14):
    _B_COEFFS.append((-1) ** _m * (2 * _m - 1) / _factorial(2 * _m))


def _horner(coeffs, u):
    acc = 0.0 * u
    for c in reversed(coeffs):
        acc = acc * u + c
    return acc


def rotation_integrals(xp, theta):
    """A(θ) and B(θ) of the closed form, accurate to rounding for any θ."""
    small = abs(theta) < 1.0
    safe = xp.where(small, 1.0, theta)  # keeps 0/0 out of the unused branch
    u = theta * theta
    a_series = theta * _horner(_A_COEFFS, u)
    b_series = u * _horner(_B_COEFFS, u)
    sin_t, cos_t = xp.sin(safe), xp.cos(safe)
    a_direct = (sin_t - safe * cos_t) / (safe * safe)
    b_direct = (0.5 * safe * safe + 1.0 - cos_t - safe * sin_t) / (safe * safe)
    return xp.where(small, a_series, a_direct), xp.where(small, b_series, b_direct)


def _rotate_back(xp, s, c, theta, v):
    """R(−θ) v = v − sin θ (n̂ × v) + (1 − cos θ) n̂ × (n̂ × v)."""
    sin_t = xp.sin(theta)
    one_minus_cos = 2.0 * xp.sin(0.5 * theta) ** 2
    k1 = axis_cross(s, c, v)
    k2 = axis_cross(s, c, k1)
    return tuple(v[i] - sin_t * k1[i] + one_minus_cos * k2[i] for i in range(3))


@dataclass(frozen=True)
class _Problem:
    """Initial state and constants of one (possibly vectorized) uniform-model problem."""

    xp: object
    s: object
    c: object
    g: object
    omega: object
    r0: tuple
    v0: tuple

    @property
    def rest_acceleration(self):
        """a₀ = −g ẑ − ω² n̂ × (n̂ × r₀)."""
        k2r = axis_cross2(self.s, self.c, self.r0)
        w2 = self.omega * self.omega
        return (-w2 * k2r[0], -w2 * k2r[1], -self.g - w2 * k2r[2])

    def deviation(self, t):
        """r(t) minus the flat-Earth parabola r₀ + v₀t − ½gẑt²."""
        xp, s, c, w = self.xp, self.s, self.c, self.omega
        theta = w * t
        a_fn, b_fn = rotation_integrals(xp, theta)
        sin_t = xp.sin(theta)
        one_minus_cos = 2.0 * xp.sin(0.5 * theta) ** 2
        kv = axis_cross(s, c, self.v0)
        k2v = axis_cross(s, c, kv)
        a0 = self.rest_acceleration
        ka = axis_cross(s, c, a0)
        k2a = axis_cross(s, c, ka)
        w2 = w * w
        k2r = axis_cross2(s, c, self.r0)
        t2 = t * t
        return tuple(
            t * (-sin_t * kv[i] + one_minus_cos * k2v[i])
            + t2 * (-0.5 * w2 * k2r[i] - a_fn * ka[i] + b_fn * k2a[i])
            for i in range(3)
        )

    def position(self, t):
        dev = self.deviation(t)
        flat = (
            self.r0[0] + self.v0[0] * t,
            self.r0[1] + self.v0[1] * t,
            self.r0[2] + self.v0[2] * t - 0.5 * self.g * t * t,
        )
        return tuple(flat[i] + dev[i] for i in range(3))

    def velocity(self, t):
        theta = self.omega * t
        kv = axis_cross(self.s, self.c, self.v0)
        a0 = self.rest_acceleration
        inner = tuple(self.v0[i] - theta * kv[i] + t * a0[i] for i in range(3))
        return _rotate_back(self.xp, self.s, self.c, theta, inner)

    def acceleration(self, t):
        """The equation of motion evaluated on the solution (for Newton steps)."""
        r, v = self.position(t), self.velocity(t)
        kv = axis_cross(self.s, self.c, v)
        k2r = axis_cross2(self.s, self.c, r)
        w, w2 = self.omega, self.omega * self.omega
        return (
            -2 * w * kv[0] - w2 * k2r[0],
            -2 * w * kv[1] - w2 * k2r[1],
            -self.g - 2 * w * kv[2] - w2 * k2r[2],
        )


def _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, t_s=0.0):
    """The problem and the time ``t_s`` converted to the same back end."""
    xp, x0, y0, z0, vx, vy, vz, lat, g, w, t = inputs(*position_m, *velocity_m_s, lat_deg, g_m_s2, omega_rad_s, t_s)
    require_latitude(xp, lat)
    require(xp, "g_m_s2", g, g > 0, "a finite number > 0")
    for name, value in (("g_m_s2", g), ("omega_rad_s", w), ("position_m", x0), ("position_m", y0),
                        ("position_m", z0), ("velocity_m_s", vx), ("velocity_m_s", vy), ("velocity_m_s", vz)):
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


@dataclass(frozen=True)
class Landing:
    """Where and when a body returns to z = 0 in the uniform model.

    ``flat_time_s`` is the flat-Earth (ω = 0) time; ``time_shift_s`` the exact
    change of it; ``displacement_m`` the landing point minus the flat-Earth
    landing point, each component to full relative precision.
    """

    time_s: object
    flat_time_s: object
    time_shift_s: object
    position_m: tuple
    displacement_m: tuple
    velocity_m_s: tuple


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
        converged = root_hit | (step <= 4 * _EPS * abs(new)) | (step <= 1e-300 * scale) | (hi - lo <= 4 * _EPS * abs(new))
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
    """Exact landing time, point and displacement from the flat-Earth landing.

    The start must be on or above the ground (z₀ ≥ 0) and, on the ground, move
    upward. Where no landing exists (a very fast rotation can carry the body
    away) the result is NaN.
    """
    problem, _t = _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s)
    xp, g = problem.xp, problem.g
    z0, vz = problem.r0[2], problem.v0[2]
    require(xp, "position_m", z0, z0 >= 0, "on or above the ground (z >= 0)")
    require(xp, "velocity_m_s", vz, (z0 > 0) | (vz > 0), "upward when starting on the ground")
    w_land = xp.sqrt(vz * vz + 2 * g * z0)  # flat-Earth speed of descent at z = 0
    t_flat = (vz + w_land) / g

    def height_and_rate(delta):
        t = t_flat + delta
        dev_z = problem.deviation(t)[2]
        f = -w_land * delta - 0.5 * g * delta * delta + dev_z
        return f, problem.velocity(t)[2]

    # Bracket: before landing the body is above ground (at t = 0 when z₀ > 0,
    # else at the flat apex); after it, below (expand until it is).
    t_apex_flat = xp.maximum(vz / g, 0.0 * vz)
    lo = xp.where(z0 > 0, -t_flat, t_apex_flat - t_flat)
    hi = 0.5 * t_flat
    for _ in range(40):
        f_hi, _slope = height_and_rate(hi)
        if xp.all(f_hi < 0):
            break
        hi = xp.where(f_hi < 0, hi, 2.0 * hi)
    bracketed = (height_and_rate(lo)[0] > 0) & (f_hi < 0)
    delta = _safeguarded_newton(xp, height_and_rate, lo, hi, 0.0 * t_flat, t_flat)
    delta = xp.where(bracketed, delta, xp.nan)
    t = t_flat + delta
    dev = problem.deviation(t)
    v0 = problem.v0
    displacement = (v0[0] * delta + dev[0], v0[1] * delta + dev[1], 0.0 * delta)
    position = (problem.r0[0] + v0[0] * t + dev[0], problem.r0[1] + v0[1] * t + dev[1], 0.0 * t)
    return Landing(t, t_flat, delta, position, displacement, problem.velocity(t))


@dataclass(frozen=True)
class Apex:
    """Highest point (v_z = 0) of the exact path."""

    time_s: object
    position_m: tuple


def apex(
    position_m,
    velocity_m_s,
    lat_deg,
    g_m_s2=STANDARD_GRAVITY_M_S2,
    omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
) -> Apex:
    """Exact time and position of the top of the path (requires v_z₀ > 0)."""
    problem, _t = _problem(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s)
    xp, g, vz = problem.xp, problem.g, problem.v0[2]
    require(xp, "velocity_m_s", vz, vz > 0, "upward (v_z > 0) to have an apex")
    t_flat = vz / g

    def rate_and_slope(tau):
        t = t_flat + tau
        return problem.velocity(t)[2], problem.acceleration(t)[2]

    # v_z > 0 at the start, < 0 once past the top (expand until it is).
    lo = -t_flat
    hi = 0.0 * t_flat + t_flat
    for _ in range(40):
        v_hi = rate_and_slope(hi)[0]
        if xp.all(v_hi < 0):
            break
        hi = xp.where(v_hi < 0, hi, 2.0 * hi)
    tau = _safeguarded_newton(xp, rate_and_slope, lo, hi, 0.0 * t_flat, t_flat)
    t = t_flat + tau
    return Apex(t, problem.position(t))
