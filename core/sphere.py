"""Exact solution of the spherical-Earth model (docs/physics.md, model 3).

Point-mass gravity GM/r² plus the rotation, seen in the local frame of a site
F on the ground (x south, y east, z up along F's plumb line):

    r̈ = −g ẑ + [a⃗(R⃗c + r) − a⃗(R⃗c)] − ω⃗ × (ω⃗ × r) − 2 ω⃗ × ṙ,   a⃗(d) = −GM d/|d|³

with the ground the level surface Φ(R⃗c + r) = Φ(R⃗c) through F,
Φ(d) = −GM/|d| − ½ω²|n̂ × d|². ``lat_deg`` is the plumb-line latitude λ,
``g_m_s2`` is |g⃗_eff(F)|, ``radius_m`` is |F − centre|; GM and the geocentric
latitude ψ = λ − ε follow from them (g cos λ = (g₀ − ω²R) cos ψ,
g sin λ = g₀ sin ψ, g₀ = GM/R²).

Method. In the inertial frame the body flies a Kepler orbit, solved in closed
form with universal variables (Stumpff functions: ellipse, parabola,
hyperbola and the radial orbit at the poles alike). The orbit is written as
the parabola of its initial inertial acceleration plus a remainder E(t) whose
coefficients (f − 1 + ½GMt²/ρ₀³ and g − t) are computed as sums of small
terms, and the rotation back to the Earth's frame is expanded the same way as
in :mod:`rotframe.core.uniform`:

    r(t) = r₀ + v₀t + ½a₀t² + t(θ − sin θ) K v₀ + t(1 − cos θ) K² v₀
           − (sin θ − θ cos θ) K d₀ + (θ²/2 + 1 − cos θ − θ sin θ) K² d₀
           + ½t² [−sin θ K a_I + (1 − cos θ) K² a_I] + R(−θ) E(t)

(θ = ωt, K = n̂×, d₀ = R⃗c + r₀, a_I the initial inertial acceleration, a₀ the
rotating-frame one from the equation above). No term is a geocentric
coordinate: each is of the size of the effect it describes, so a 1 m drop's
1 nm southward deflection keeps its full relative precision.

First event. The landing is the first time the height above the level
ground, ζ = (Φ − Φ_F)/g, reaches zero; the apex the first time v_z (along F's
plumb line) does. Both are found by safe steps: from each point a quadratic
lower bound of the function (its value, slope and curvature there, less a
rigorous bound on its third derivative over the step, from the Jacobi
integral and the size of gravity's derivatives) cannot vanish before the
step's end. The steps converge to the first root from below at a cubic rate.
Where no first root can be guaranteed the result is NaN with a status code:
FOUND = LANDED (0); NEVER = NO_LANDING (1): an unbound orbit receding past the
ground's largest radius, or any orbit whose periapsis lies above the ground (for
the apex: the ground comes first);
NOT_GUARANTEED (2): the step limit, or a zero of ζ on the level surface's
other sheet, beyond the synchronous radius (GM/ω²)^(1/3); OUTSIDE (3), below.

Validity: ω²R < g₀ (else nothing stays on the ground); an InvalidInput names
omega_rad_s, radius_m, g_m_s2 and lat_deg together, since g₀ depends on all.
"""

from __future__ import annotations

import math
from collections import namedtuple

from ._backend import EPS, ScalarMath, inputs, require, require_finite, require_latitude
from .constants import EARTH_MEAN_RADIUS_M, EARTH_ROTATION_RATE_RAD_S, STANDARD_GRAVITY_M_S2
from .frame import axis_cross, latitude_sincos, plus, times
from .series import OMC_COEFFS as _OMC_COEFFS
from .series import SIN_COEFFS as _SIN_COEFFS
from .series import horner as _horner
from .series import largest as _largest
from .uniform import FOUND, LANDED, NEVER, NO_LANDING, NOT_GUARANTEED

__all__ = ["FOUND", "LANDED", "NEVER", "NO_LANDING", "NOT_GUARANTEED", "OUTSIDE", "Site", "site", "state_at",
           "height", "Landing", "landing", "Apex", "apex"]

#: Status (besides uniform's FOUND = LANDED, NEVER = NO_LANDING and
#: NOT_GUARANTEED): the start is below the model's level ground (a rotation so
#: fast that ω²h² outgrows g h), so the model does not apply; values NaN. Only
#: with ``outside_ok=True``; otherwise that is an InvalidInput.
OUTSIDE = 3


# ---------------------------------------------------------------------------
# Series helpers (exact to rounding for small arguments)

# Stumpff functions C(z) = Σ(−z)^k/(2k+2)!, S(z) = Σ(−z)^k/(2k+3)! and
# H(z) = ½ − C(z) = z Σ(−z)^k/(2k+4)!, each to rounding for |z| < 1.
_C_COEFFS = [(-1) ** k / math.factorial(2 * k + 2) for k in range(12)]
_S_COEFFS = [(-1) ** k / math.factorial(2 * k + 3) for k in range(12)]
_H_COEFFS = [(-1) ** k / math.factorial(2 * k + 4) for k in range(12)]


def _series_terms(coeff_lists, largest: float):
    """Terms that make every series exact to rounding for |argument| ≤ largest
    (argument = θ² or z); None when it reaches 1."""
    if not largest < 1.0:
        return None
    for n in range(1, 12):
        if all(abs(cs[n] / cs[0]) * largest ** n < 0.25 * EPS for cs in coeff_lists):
            return n
    return 12


_ROT_SERIES = (_SIN_COEFFS[1:], _OMC_COEFFS[1:])


def _sinh_cosh(xp, x):
    if xp is ScalarMath:
        return math.sinh(x), math.cosh(x)
    return xp.sinh(x), xp.cosh(x)


class _Rotation:
    """The θ-dependent scalars: sin θ, 1 − cos θ, θ − sin θ,
    sin θ − θ cos θ (= θ²A) and θ²/2 + 1 − cos θ − θ sin θ (= θ²B)."""

    __slots__ = ("sin", "omc", "tms", "a2", "b2")

    def __init__(self, xp, theta):
        u = theta * theta
        terms = _series_terms(_ROT_SERIES, _largest(xp, u))
        if terms is not None:
            s1 = _horner(_SIN_COEFFS[1:terms + 2], u)
            o1 = _horner(_OMC_COEFFS[1:terms + 2], u)
            u_o1 = u * o1
            self.sin = theta * (1.0 + u * s1)
            self.omc = u * (0.5 + u_o1)
            self.tms = -theta * u * s1
            self.a2 = theta * u * (s1 + 0.5 + u_o1)
            self.b2 = u * u * (o1 - s1)
            return
        small = abs(theta) < 1.0
        safe = xp.where(small, 1.0, theta)
        s1 = _horner(_SIN_COEFFS[1:], u)
        o1 = _horner(_OMC_COEFFS[1:], u)
        sin_t, half = xp.sin(safe), xp.sin(0.5 * safe)
        omc = 2.0 * half * half
        cos_t = 1.0 - omc
        self.sin = xp.where(small, theta * (1.0 + u * s1), sin_t)
        self.omc = xp.where(small, u * (0.5 + u * o1), omc)
        self.tms = xp.where(small, -theta * u * s1, safe - sin_t)
        self.a2 = xp.where(small, theta * u * (s1 + 0.5 + u * o1), sin_t - safe * cos_t)
        self.b2 = xp.where(small, u * u * (o1 - s1), 0.5 * safe * safe + omc - safe * sin_t)


def _stumpff(xp, z):
    """C(z), S(z) and H(z) = ½ − C(z), to rounding for any z (ellipse z > 0,
    hyperbola z < 0). C comes from H (no cancellation: |H| < ½ there)."""
    terms = _series_terms((_S_COEFFS, _H_COEFFS), _largest(xp, z))
    if terms is not None:
        h = z * _horner(_H_COEFFS[:terms + 1], z)
        return 0.5 - h, _horner(_S_COEFFS[:terms + 1], z), h
    small = abs(z) < 1.0
    s_series = _horner(_S_COEFFS, z)
    h_series = z * _horner(_H_COEFFS, z)
    pos = z > 0
    x = xp.sqrt(xp.where(small, 1.0, abs(z)))
    zz = x * x
    half = xp.sin(0.5 * x)
    c_ell = 2.0 * half * half / zz
    s_ell = (x - xp.sin(x)) / (x * zz)
    sh = _sinh_cosh(xp, xp.where(pos, 0.0, x))[0]
    shh = _sinh_cosh(xp, xp.where(pos, 0.0, 0.5 * x))[0]
    c_hyp = 2.0 * shh * shh / zz
    s_hyp = (sh - x) / (x * zz)
    c_big = xp.where(pos, c_ell, c_hyp)
    h = xp.where(small, h_series, 0.5 - c_big)
    return 0.5 - h, xp.where(small, s_series, xp.where(pos, s_ell, s_hyp)), h


def _one_plus_pow_minus1(xp, u, power):
    """(1 + u)^power − 1 for power in {−1/2, −3/2}, without cancellation for small u."""
    sq = xp.sqrt(1.0 + u)
    sm1 = u / (1.0 + sq)  # √(1+u) − 1
    if power == -0.5:
        return -sm1 / sq
    # (1+u)^(−3/2) − 1 = −(s³ − 1)/s³, s³ − 1 = (s − 1)(s² + s + 1)
    cube = sq * sq * sq
    return -sm1 * (sq * sq + sq + 1.0) / cube


# ---------------------------------------------------------------------------
# The site: GM and the geocentric latitude from (λ, g, R, ω)

class Site(namedtuple("Site", ["gm_m3_s2", "g0_m_s2", "geocentric_lat_deg", "tilt_rad", "ground_potential_m2_s2"])):
    """The spherical Earth behind a site F (docs/physics.md, model 3).

    gm_m3_s2: GM; g0_m_s2: pure gravitation GM/R² at F; geocentric_lat_deg: ψ;
    tilt_rad: ε = λ − ψ, the plumb line's angle from the radial (positive:
    the radial direction at F leans south of the plumb line's top in the north);
    ground_potential_m2_s2: Φ at F.
    """

    __slots__ = ()

def _solve_g0(xp, s, c, g, k):
    """g₀ from g²c²/(g₀ − k)² + g²s²/g₀² = 1 (k = ω²R), the root above k.

    The series g + kc² + (3/2)(k²/g)s²c² is off by O(k³/g²) and Newton's
    next error is ≲ (error)²/g, so for k/g ≤ 10⁻² two steps reach rounding.
    Otherwise: the left side is convex and decreasing in g₀ > k, and Newton
    from a point where it is ≥ 1 climbs monotonically to the root.
    """
    kg = k / g

    def newton(u):
        p, q = g * c / (u - k), g * s / u
        f = p * p + q * q - 1.0
        return f, -f / (-2.0 * (p * p / (u - k) + q * q / u))

    u = g + k * c * c * (1.0 + 1.5 * kg * s * s)
    if _largest(xp, kg) <= 1e-2:
        u = u + newton(u)[1]
        return u + newton(u)[1]
    # For g < k the root is g₀ ≈ k + g c: below the rounding of k the site is at
    # break-up to the precision of the arithmetic; g₀ = k there fails the check
    # ω²R < g₀. (For g ≥ k the root lies above g, well clear of k, however small
    # c is: a site a hair from the pole of a fast-spinning planet is fine.)
    unresolved = (g * c <= 8 * EPS * k) & (g < k)
    if xp is ScalarMath and unresolved:
        return k
    c = xp.where(unresolved, 1.0, c)
    k_ = xp.where(unresolved, 0.0, k)
    k, kept = k_, k
    start = xp.maximum(g, k + g * c)
    u = xp.where((u > k) & (newton(xp.where(u > k, u, start))[0] >= 0), u, start)
    for _ in range(200):
        f, step = newton(u)
        u_new = u + xp.where(f > 0, step, 0.0)
        if xp.all(abs(u_new - u) <= 2 * EPS * u):
            break
        u = u_new
    return xp.where(unresolved, kept, u_new)


def _site_quantities(xp, s, c, g, w, radius):
    """k = ω²R, g₀ and (sin ε, cos ε) of the plumb line's tilt from the radial."""
    k = w * w * radius
    if xp is ScalarMath:
        g0 = g if c == 0 else _solve_g0(xp, s, c, g, k)
    elif _largest(xp, k / g) <= 1e-2:
        g0 = _solve_g0(xp, s, c, g, k)  # exact at the poles too
    else:
        at_pole = c == 0
        g0 = xp.where(at_pole, g, _solve_g0(xp, s, xp.where(at_pole, 1.0, c), g, k))
    # tan ε = k s c / (g₀ − k s²): no cancellation, exact 0 at the equator and poles.
    num, den = k * s * c, g0 - k * s * s
    norm = xp.hypot(num, den)
    return k, g0, num / norm, den / norm


def site(lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2, omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
         radius_m=EARTH_MEAN_RADIUS_M) -> Site:
    """GM, g₀, the geocentric latitude and the plumb-line tilt of the site."""
    xp, lat, g, w, radius = inputs(lat_deg, g_m_s2, omega_rad_s, radius_m)
    _check_site(xp, lat, g, w, radius)
    s, c = latitude_sincos(xp, lat)
    k, g0, sin_e, cos_e = _site_quantities(xp, s, c, g, w, radius)
    _check_rotation(xp, lat, g, w, radius, k, g0)
    eps = xp.arctan2(sin_e, cos_e)
    cos_psi = c * cos_e + s * sin_e
    return Site(gm_m3_s2=g0 * radius * radius, g0_m_s2=g0, geocentric_lat_deg=xp.degrees(xp.radians(lat) - eps),
                tilt_rad=eps, ground_potential_m2_s2=-radius * (g0 + 0.5 * k * cos_psi * cos_psi))


def _check_site(xp, lat, g, w, radius):
    require_latitude(xp, lat)
    require(xp, "g_m_s2", g, g > 0, "a finite number > 0")
    require_finite(xp, "g_m_s2", g)
    require_finite(xp, "omega_rad_s", w)
    require(xp, "radius_m", radius, radius > 0, "a finite number > 0")
    require_finite(xp, "radius_m", radius)


def _raise_first(xp, names, values, ok, accepted, offset=0, shape=None):
    """InvalidInput for the first case where ``ok`` fails; ``offset`` and
    ``shape`` turn an index into a chunk of the flattened inputs into the
    caller's index."""
    from ._backend import InvalidInput

    if xp is ScalarMath:
        raise InvalidInput(names, values if isinstance(names, tuple) else values[0], accepted)
    import numpy

    bad = int(numpy.argmax(~numpy.asarray(ok).ravel()))
    pick = lambda v: float(v) if numpy.ndim(v) == 0 else float(numpy.asarray(v).ravel()[bad])  # noqa: E731
    picked = tuple(pick(v) for v in values)
    index = numpy.unravel_index(offset + bad, shape) if shape else (bad,)
    raise InvalidInput(names, picked if isinstance(names, tuple) else picked[0], accepted,
                       tuple(int(i) for i in index))


_ROTATION_NAMES = ("omega_rad_s", "radius_m", "g_m_s2", "lat_deg")
_ROTATION_ACCEPTED = "such that ω²R < g₀ = GM/R² (else nothing stays on the ground)"


def _check_rotation(xp, lat, g, w, radius, k, g0, offset=0, shape=None):
    ok = k < g0
    if not xp.all(ok):
        _raise_first(xp, _ROTATION_NAMES, (w, radius, g, lat), ok, _ROTATION_ACCEPTED, offset, shape)


# ---------------------------------------------------------------------------
# The problem: per-case constants and the state along the orbit

_cross = axis_cross  # n̂ × v for n̂ = (−cos λ, 0, sin λ)


def _lin(*pairs):
    """Σ coefficient × value, skipping terms known to be exactly zero."""
    total = 0.0
    for coef, value in pairs:
        total = plus(total, times(coef, value))
    return total


class _State:
    """Everything the searches need at one point of the orbit."""

    __slots__ = ("chi", "t", "r", "v", "radius", "dr_dchi", "zeta", "zeta1", "zeta2", "grad_norm", "acc",
                 "jerk_z", "d_norm")


class _Problem:
    """One set of cases (floats, or 1-D arrays of equal length; values shared
    by all cases may stay single): the per-case constants of the orbit, the
    state at any χ, and what the first-event search of
    :func:`rotframe.core.uniform._first_event` asks of a model."""

    def __init__(self, xp, s, c, g, w, radius, r0, v0, site=None):
        self.xp, self.s, self.c, self.g, self.w, self.radius = xp, s, c, g, w, radius
        self.r0, self.v0 = r0, v0
        k, g0, sin_e, cos_e = site if site is not None else _site_quantities(xp, s, c, g, w, radius)
        self.k, self.g0, self.sin_e, self.cos_e = k, g0, sin_e, cos_e
        self._derive()

    def take(self, sel):
        """The sub-problem of the cases ``sel`` (a slice or an integer index array)."""
        from .series import take as _take

        new = object.__new__(_Problem)
        for name, value in self.__dict__.items():
            new.__dict__[name] = value if name == "xp" else _take(value, sel)
        return new

    def _derive(self):
        xp, s, c, g, w, radius = self.xp, self.s, self.c, self.g, self.w, self.radius
        g0, sin_e, cos_e = self.g0, self.sin_e, self.cos_e
        r0, v0 = self.r0, self.v0
        self.mu = g0 * radius * radius
        self.sqrt_mu = xp.sqrt(self.mu)
        self.inv_sqrt_mu = 1.0 / self.sqrt_mu
        self.rhat = (sin_e, 0.0, cos_e)
        cos_psi = c * cos_e + s * sin_e
        self.k_rhat = (0.0, cos_psi, 0.0)  # n̂ × r̂
        self.k2_rhat = (-s * cos_psi, 0.0, -c * cos_psi)  # n̂ × (n̂ × r̂)
        self.kr0, self.kv0 = _cross(s, c, r0), _cross(s, c, v0)
        self.k2r0, self.k2v0 = _cross(s, c, self.kr0), _cross(s, c, self.kv0)
        self.d0 = tuple(plus(times(radius, self.rhat[i]), r0[i]) for i in range(3))
        self.kd0 = tuple(plus(times(radius, self.k_rhat[i]), self.kr0[i]) for i in range(3))
        self.k2d0 = tuple(plus(times(radius, self.k2_rhat[i]), self.k2r0[i]) for i in range(3))
        self.vI = tuple(plus(v0[i], times(w, self.kd0[i])) for i in range(3))
        # Start: |d₀|² = R²(1 + u₀); q₀ = (R/|d₀|)³.
        rd0 = _lin((sin_e, r0[0]), (cos_e, r0[2]))
        rr0 = _lin((r0[0], r0[0]), (r0[1], r0[1]), (r0[2], r0[2]))
        u0 = (2.0 * radius * rd0 + rr0) / (radius * radius) + 0.0 * radius
        self.rho0 = radius * xp.sqrt(1.0 + u0)
        self.inv_rho0 = 1.0 / self.rho0
        q0m1 = _one_plus_pow_minus1(xp, u0, -1.5)
        q0 = 1.0 + q0m1
        gr = g0 / radius
        # b(r₀) = GM[(R⃗c + r₀)/|d₀|³ − R⃗c/R³], then the initial accelerations.
        b0 = tuple(plus(times(gr * q0, r0[i]), times(g0 * q0m1, self.rhat[i])) for i in range(3))
        w2 = w * w
        self.a0 = tuple(plus(plus(-g if i == 2 else 0.0, -b0[i]), plus(-times(w2, self.k2r0[i]),
                                                                        -times(2.0 * w, self.kv0[i])))
                        for i in range(3))
        self.aI = tuple(plus(times(-g0 * q0, self.rhat[i]), times(-gr * q0, r0[i])) for i in range(3))
        self.kaI = _cross(s, c, self.aI)
        self.k2aI = _cross(s, c, self.kaI)
        dv = plus(times(radius, _lin((sin_e, v0[0]), (cos_e, v0[2]))), _lin(*((r0[i], v0[i]) for i in range(3))))
        vI2 = _lin(*((self.vI[i], self.vI[i]) for i in range(3)))
        self.sigma = dv / self.sqrt_mu + 0.0 * radius
        self.alpha = 2.0 / self.rho0 - vI2 / self.mu
        self.beta = self.rho0 * vI2 / self.mu - 1.0  # 1 − α ρ₀
        self.energy = 0.5 * vI2 - self.mu / self.rho0
        # Height of the start above the level ground, and the Jacobi bound on the
        # speed while above it: |v|² ≤ |v₀|² + 2 g ζ₀.
        self.zeta0 = self.height(r0) + 0.0 * radius
        v02 = _lin(*((v0[i], v0[i]) for i in range(3)))
        self.speed_bound = xp.sqrt((v02 + 2.0 * g * xp.maximum(self.zeta0, 0.0)) * (1.0 + 1e-12)) + 0.0 * radius
        # Φ_F and the closest approach to the centre while above the ground.
        self.cos_psi = cos_psi
        self.sin_psi = s * cos_e - c * sin_e  # n̂ · r̂
        self.phi_f = -radius * (g0 + 0.5 * self.k * cos_psi * cos_psi)
        self.r_min = radius / (1.0 + 0.5 * (self.k / g0) * cos_psi * cos_psi) * (1.0 - 1e-12)
        # Where gravity and the centrifugal force balance in the equator plane,
        # (GM/ω²)^(1/3), and Φ there: beyond lies another sheet of the level
        # surface, which is not the ground.
        safe = xp.where(w2 > 0, w2, 1.0)
        self.r_saddle = xp.where(w2 > 0, (self.mu / safe) ** (1.0 / 3.0), xp.inf)
        self.phi_saddle = xp.where(w2 > 0, -1.5 * (self.mu * xp.sqrt(safe)) ** (2.0 / 3.0), 0.0)
        self.time_scale = 2.0 * (self.speed_bound + xp.sqrt(2.0 * g * xp.maximum(self.zeta0, 0.0))) / g + 1e-300
        # The Kepler orbit's periapsis, h²/(GM(1 + e)): never closer to the centre than that, so
        # where even there Φ exceeds Φ_F everywhere at that distance (or it lies beyond the
        # saddle radius), the orbit never comes down to the ground, bound or not.
        h2 = xp.maximum(self.rho0 * self.rho0 * vI2 - dv * dv, 0.0)
        ecc = xp.sqrt(xp.maximum(1.0 + 2.0 * self.energy * h2 / (self.mu * self.mu), 0.0))
        periapsis = h2 / (self.mu * (1.0 + ecc))
        safe_p = xp.where(periapsis > 0, periapsis, 1.0)
        phi_periapsis = xp.where(periapsis > 0, -self.mu / safe_p - 0.5 * w2 * safe_p * safe_p, -xp.inf)
        self.stays_up = (self.phi_f < self.phi_saddle) & (
            (periapsis >= self.r_saddle) | (phi_periapsis > self.phi_f + 1e-9 * abs(self.phi_f)))
        # Intermediates no step needs: dropped, so cutting out cases copies less.
        for name in ("rhat", "k_rhat", "k2_rhat", "kr0", "k2r0", "cos_psi", "k"):
            del self.__dict__[name]

    # -- the level surface -------------------------------------------------

    def _radial(self, r):
        """u = (|d|² − R²)/R² and |r|² for d = R⃗c + r."""
        rr = _lin((r[0], r[0]), (r[1], r[1]), (r[2], r[2]))
        rd = _lin((self.sin_e, r[0]), (self.cos_e, r[2]))
        radius = self.radius
        return (2.0 * radius * rd + rr) / (radius * radius), rr, rd

    def height(self, r):
        """ζ = (Φ(R⃗c + r) − Φ(R⃗c))/g, the height above the level ground (m)."""
        xp, radius, g0 = self.xp, self.radius, self.g0
        u, rr, _rd = self._radial(r)
        sq = xp.sqrt(1.0 + u)
        kr = _cross(self.s, self.c, r)
        kr2 = _lin((kr[0], kr[0]), (kr[1], kr[1]), (kr[2], kr[2]))
        # −GM(1/|d| − 1/R) = g₀ r̂·r + g₀|r|²/2R − g₀R(φ + u/2), φ + u/2 = u²(s+2)/(2s(1+s)²);
        # the linear part and the centrifugal one make g z (ẑ is along g⃗_eff).
        rest = g0 * rr / (2.0 * radius) - g0 * radius * u * u * (sq + 2.0) / (2.0 * sq * (1.0 + sq) ** 2)
        return r[2] + (rest - 0.5 * self.w * self.w * kr2) / self.g

    # -- the orbit ---------------------------------------------------------

    def time_at(self, chi):
        """t(χ) from the universal Kepler equation, and the pieces the state
        shares: (z, C, S, H, χ², W, U), U = |D| − ρ₀."""
        z = self.alpha * chi * chi
        cz, sz, hz = _stumpff(self.xp, z)
        chi2 = chi * chi
        w_ = chi2 * (self.sigma * cz + self.beta * chi * sz)
        # |D| = ρ₀ + σχ(1 − zS) + (1 − αρ₀)χ²C = ρ₀ + U
        u_ = self.sigma * chi * (1.0 - z * sz) + self.beta * chi2 * cz
        return (self.rho0 * chi + w_) * self.inv_sqrt_mu, (z, cz, sz, hz, chi2, w_, u_)

    def state(self, chi, need=("height",), parts=None, velocity=True):
        """Position and velocity at universal anomaly χ (and what ``need`` asks)."""
        xp = self.xp
        if parts is None:
            t, parts = self.time_at(chi)
        else:
            t = (self.rho0 * chi + parts[5]) * self.inv_sqrt_mu
        z, cz, sz, hz, chi2, w_, u_ = parts
        rho0, inv_rho0, sqrt_mu = self.rho0, self.inv_rho0, self.sqrt_mu
        dist = rho0 + u_
        # E = F₂ d₀ + G₁ v_I, F₂ = f − 1 + ½GMt²/ρ₀³ and G₁ = g − t as sums of small terms.
        w_r = w_ * inv_rho0
        f2 = (chi2 * hz + chi * w_r + 0.5 * w_r * w_r) * inv_rho0
        g1 = -chi2 * chi * sz * self.inv_sqrt_mu
        d0, vI = self.d0, self.vI
        e = tuple(plus(times(f2, d0[i]), times(g1, vI[i])) for i in range(3))
        s, c, w = self.s, self.c, self.w
        theta = w * t
        rot = _Rotation(xp, theta)
        ke = _cross(s, c, e)
        k2e = _cross(s, c, ke)
        t2h = 0.5 * t * t
        c_kv, c_k2v = t * rot.tms, t * rot.omc
        c_ka, c_k2a = t2h * rot.sin, t2h * rot.omc
        r = tuple(
            _lin((1.0, self.r0[i]), (t, self.v0[i]), (t2h, self.a0[i]), (c_kv, self.kv0[i]), (c_k2v, self.k2v0[i]),
                 (-rot.a2, self.kd0[i]), (rot.b2, self.k2d0[i]), (-c_ka, self.kaI[i]), (c_k2a, self.k2aI[i]),
                 (1.0, e[i]), (-rot.sin, ke[i]), (rot.omc, k2e[i]))
            for i in range(3))
        st = _State()
        st.chi, st.t, st.r, st.radius = chi, t, r, dist
        if not velocity:
            return st
        # Ė with Ḟ₂ = ḟ + GMt/ρ₀³ = √GM[ρ₀χU + ρ₀W + WU + ρ₀²χzS]/(ρ₀³|D|), Ġ₁ = −χ²C/|D|.
        inv_dist = 1.0 / dist
        f2dot = sqrt_mu * (chi * u_ * inv_rho0 + w_r * (1.0 + u_ * inv_rho0) + chi * z * sz) * inv_rho0 * inv_dist
        g1dot = -chi2 * cz * inv_dist
        edot = tuple(plus(times(f2dot, d0[i]), times(g1dot, vI[i])) for i in range(3))
        # v = R(−θ)[v₀ + t a₀ + θ K v₀ − ½θt K a_I + Ė − ω K E]
        half_theta_t = 0.5 * theta * t
        u_vec = tuple(_lin((1.0, self.v0[i]), (t, self.a0[i]), (theta, self.kv0[i]), (-half_theta_t, self.kaI[i]),
                           (1.0, edot[i]), (-w, ke[i])) for i in range(3))
        ku = _cross(s, c, u_vec)
        k2u = _cross(s, c, ku)
        st.v = tuple(_lin((1.0, u_vec[i]), (-rot.sin, ku[i]), (rot.omc, k2u[i])) for i in range(3))
        # d|D|/dχ = σ(1 − zC) + (1 − αρ₀) χ (1 − zS)
        st.dr_dchi = self.sigma * (1.0 - z * cz) + self.beta * chi * (1.0 - z * sz)
        if need:
            self._derivatives(st, need)
        return st

    def _derivatives(self, st, need):
        """ζ, ζ', ζ'' (landing) or a_z, ȧ_z (apex) at the state, with the
        acceleration and |∇Φ| the bounds use."""
        xp, s, c, w, g, g0, radius = self.xp, self.s, self.c, self.w, self.g, self.g0, self.radius
        r, v = st.r, st.v
        rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2]
        rd = self.sin_e * r[0] + self.cos_e * r[2]
        u = (2.0 * rd + rr / radius) / radius
        sq = xp.sqrt(1.0 + u)
        sm1 = u / (1.0 + sq)  # √(1+u) − 1
        q = 1.0 / (sq * sq * sq)  # (R/|d|)³
        qm1 = -sm1 * (sq * sq + sq + 1.0) * q
        gr_q = self.g0 / radius * q  # GM/|d|³
        kr = _cross(s, c, r)
        k2r = _cross(s, c, kr)
        w2 = w * w
        # ∇Φ(R⃗c + r) = g ẑ + b(r) + ω² K² r, b(r) = GM[(R⃗c + r)/|d|³ − R⃗c/R³]
        grad = (gr_q * r[0] + g0 * qm1 * self.sin_e + w2 * k2r[0], gr_q * r[1] + w2 * k2r[1],
                g + gr_q * r[2] + g0 * qm1 * self.cos_e + w2 * k2r[2])
        kv = _cross(s, c, v)
        acc = tuple(-grad[i] - 2.0 * w * kv[i] for i in range(3))
        st.acc = acc
        st.d_norm = radius * sq
        st.grad_norm = xp.sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2])
        # −GM(1/|d| − 1/R) = g₀ r̂·r + g₀|r|²/2R − g₀R(φ + u/2), φ + u/2 = u(s−1)(s+2)/(2s(1+s));
        # with the centrifugal part the linear terms make g z (ẑ is along g⃗_eff).
        kr2 = kr[0] * kr[0] + kr[1] * kr[1] + kr[2] * kr[2]
        rest = g0 * (0.5 * rr / radius - radius * u * sm1 * (sq + 2.0) / (2.0 * sq * (1.0 + sq))) - 0.5 * w2 * kr2
        st.zeta = r[2] + rest / g
        # d̂·v, for vᵀ(Hess Φ)v = (GM/|d|³)(|v|² − 3(d̂·v)²) − ω²|n̂ × v|²
        dv = (radius * (self.sin_e * v[0] + self.cos_e * v[2]) + r[0] * v[0] + r[1] * v[1] + r[2] * v[2]) / st.d_norm
        if "height" in need:
            st.zeta1 = (grad[0] * v[0] + grad[1] * v[1] + grad[2] * v[2]) / g
            vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
            kv2 = kv[0] * kv[0] + kv[1] * kv[1] + kv[2] * kv[2]
            vhv = gr_q * (vv - 3.0 * dv * dv) - w2 * kv2
            st.zeta2 = (vhv + grad[0] * acc[0] + grad[1] * acc[1] + grad[2] * acc[2]) / g
        if "apex" in need:
            dhat_z = (radius * self.cos_e + r[2]) / st.d_norm
            k2v_z = -c * kv[1]  # (n̂ × (n̂ × v))_z
            hv_z = gr_q * (v[2] - 3.0 * dv * dhat_z) + w2 * k2v_z
            st.jerk_z = -hv_z + 2.0 * w * c * acc[1]  # −(Hv)_z − 2ω(n̂ × a)_z, (n̂ × a)_z = −c a_y

    # -- rigorous bounds over a step ---------------------------------------

    def _step_bounds(self, st, tau):
        """Bounds over [t, t + τ] while above ground: (speed V, |d| ≥ r_lo,
        |∇Φ| ≤ G, ‖Hess Φ‖ ≤ h, |a| ≤ A)."""
        xp = self.xp
        speed = self.speed_bound
        r_lo = xp.maximum(self.r_min, st.d_norm - speed * tau)
        mu = self.mu
        w2 = self.w * self.w
        h = 2.0 * mu / (r_lo * r_lo * r_lo) + w2
        grad = st.grad_norm + h * speed * tau
        acc = grad + 2.0 * abs(self.w) * speed
        return speed, r_lo, grad, h, acc

    def height_third_bound(self, st, tau):
        """|ζ'''| ≤ [6GM V³/r⁴ + 3h V A + h V G + 2ω G A]/g over the step."""
        speed, r_lo, grad, h, acc = self._step_bounds(st, tau)
        r2 = r_lo * r_lo
        return (6.0 * self.mu * speed ** 3 / (r2 * r2) + 3.0 * h * speed * acc + h * speed * grad
                + 2.0 * abs(self.w) * grad * acc) / self.g

    def jerk_rate_bound(self, st, tau):
        """|ä| ≤ 6GM V²/r⁴ + h A + 2ω(h V + 2ω A) over the step (for the apex)."""
        speed, r_lo, grad, h, acc = self._step_bounds(st, tau)
        r2 = r_lo * r_lo
        w = abs(self.w)
        return 6.0 * self.mu * speed * speed / (r2 * r2) + h * acc + 2.0 * w * (h * speed + 2.0 * w * acc)

    def chi_rates(self, st):
        """dχ/dt and d²χ/dt² at the state."""
        rate = self.sqrt_mu / st.radius
        return rate, -self.mu * st.dr_dchi / st.radius ** 3

    # -- interface of uniform._first_event ---------------------------------

    @property
    def size(self):
        return max(int(self.xp.size(v)) for v in (self.s, self.g, self.w, self.radius, *self.r0, *self.v0))

    def start(self, kind):
        """The state at t = 0 (no orbit to evaluate)."""
        zero = 0.0 * self.rho0
        st = _State()
        st.chi, st.t, st.radius = zero, zero, self.rho0
        st.r = tuple(plus(self.r0[i], zero) for i in range(3))
        st.v = tuple(plus(self.v0[i], zero) for i in range(3))
        st.dr_dchi = self.sigma
        self._derivatives(st, _NEEDS[kind])
        return st

    def advance(self, st, tau, kind):
        """The state at a time in (t, t + τ], as close to t + τ as χ(t) allows.

        χ is stepped by its Taylor expansion in t and pulled back where that
        overshoots (then by the secant of t(χ), which converges at once)."""
        xp = self.xp
        rate, rate2 = self.chi_rates(st)
        step = tau * (rate + 0.5 * rate2 * tau)
        step = xp.where(step > 0, step, tau * rate)
        target = st.t + tau
        chi = st.chi + step
        for _ in range(60):
            t_new, parts = self.time_at(chi)
            over = t_new > target
            if not xp.any(over):
                break
            dt = t_new - st.t
            # The pull-back must beat the rounding of χ itself (its last bit is a
            # relative 1e-5 of a step of 1e-11 χ).
            dchi = chi - st.chi
            shrink = 1e-9 + 8 * EPS * abs(st.chi) / xp.where(dchi > 0, dchi, 1.0)
            chi = xp.where(over, st.chi + dchi * xp.where(over, tau / xp.where(over, dt, 1.0), 1.0) * (1.0 - shrink),
                           chi)
        else:
            chi = xp.where(over, st.chi, chi)
            parts = None
        return self.state(chi, need=_NEEDS[kind], parts=parts)

    def final(self, st, tau):
        """Time and position exactly τ after the state (Newton on Kepler's equation)."""
        rate, rate2 = self.chi_rates(st)
        target = st.t + tau
        chi = st.chi + tau * (rate + 0.5 * rate2 * tau)
        for _ in range(2):  # from the second-order start, two steps reach rounding
            t_chi, parts = self.time_at(chi)
            chi = chi - (t_chi - target) * self.sqrt_mu / (self.rho0 + parts[6])
        st_final = self.state(chi, need=(), velocity=False)
        return st_final.t, st_final.r

    def values(self, st, kind):
        if kind == "landing":
            return st.zeta, st.zeta1, st.zeta2
        return st.v[2], st.acc[2], st.jerk_z

    def third_bound(self, st, tau, kind):
        if kind == "landing":
            return self.height_third_bound(st, tau)
        return self.jerk_rate_bound(st, tau)

    @property
    def scale(self):
        """A time scale of the problem (caps a step where nothing bounds it)."""
        return self.time_scale

    def never(self, st, kind):
        if kind != "landing":
            return False if self.xp is ScalarMath else self.xp.zeros(self.xp.shape(st.t), dtype=bool)
        r_s, phi_s = self.r_saddle, self.phi_saddle
        dist = st.radius
        phi_axis = -self.mu / dist - 0.5 * self.w * self.w * dist * dist  # ≤ Φ anywhere at that distance
        closed = self.phi_f < phi_s
        beyond = (dist >= r_s) | (phi_axis > self.phi_f + 1e-9 * abs(self.phi_f))
        # An unbound orbit moving outward only recedes: past the ground's largest
        # radius it never comes back; an orbit whose periapsis is above the ground
        # never reaches it at all (decided at the start).
        return (closed & beyond & (self.energy >= 0) & (st.dr_dchi > 0)) | self.stays_up

    def guard(self, st, kind):
        """The apex search's bounds hold above the ground: its steps keep the
        height positive as well (and a landing first means no apex)."""
        return (st.zeta, st.zeta1, st.zeta2, "landing") if kind == "apex" else None

    def invalid(self, st, kind):
        return (~self.xp.isfinite(st.zeta2)) if self.xp is not ScalarMath else not math.isfinite(st.zeta2)

    def accept(self, st, kind):
        """Whether a zero of ζ is on the ground: the level surface's sheet through F.

        Closed (Φ_F below Φ at the saddle radius r_s): that sheet lies within
        r_s, the other one outside it. Open (a rotation near break-up): the
        level surface misses the equator plane and F's sheet is the one on F's
        side of it.
        """
        if kind != "landing":
            return True if self.xp is ScalarMath else self.xp.ones(self.xp.shape(st.t), dtype=bool)
        closed = self.phi_f < self.phi_saddle
        r = st.r
        axial = self.radius * self.sin_psi + (-self.c * r[0] + self.s * r[2])  # n̂ · (R⃗c + r)
        same_side = axial * self.sin_psi > 0
        return (closed & (st.radius < self.r_saddle)) | (~closed & same_side) if self.xp is not ScalarMath else (
            (st.radius < self.r_saddle) if closed else same_side)

    def chi_at(self, t):
        """χ(t) ≥ 0 for t ≥ 0: safeguarded Newton on the universal Kepler
        equation (t(χ) increases with slope |D|/√GM)."""
        xp = self.xp
        lo = 0.0 * t
        hi = self.sqrt_mu * t / self.rho0 + lo
        for _ in range(2000):  # t(hi) ≥ t brackets the root
            t_hi = self.time_at(hi)[0]
            if xp.all(t_hi >= t):
                break
            hi = xp.where(t_hi >= t, hi, 2.0 * hi + 1e-300)
        chi = hi
        for _ in range(200):
            t_chi, parts = self.time_at(chi)
            diff = t_chi - t
            lo = xp.where(diff <= 0, chi, lo)
            hi = xp.where(diff >= 0, chi, hi)
            newton = chi - diff * self.sqrt_mu / (self.rho0 + parts[6])
            inside = (newton > lo) & (newton < hi)
            new = xp.where(diff == 0, chi, xp.where(inside, newton, 0.5 * (lo + hi)))
            if xp.all(abs(new - chi) <= 4 * EPS * abs(new)):
                return new
            chi = new
        return chi


_NEEDS = {"landing": ("height",), "apex": ("apex", "height")}


# ---------------------------------------------------------------------------
# Public functions

class _Inputs:
    """Checked inputs, flattened to 1-D (values the same for every case, and
    components given as plain zeros, stay single values)."""

    def __init__(self, position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, radius_m):
        xp, x0, y0, z0, vx, vy, vz, lat, g, w, radius = inputs(*position_m, *velocity_m_s, lat_deg, g_m_s2,
                                                               omega_rad_s, radius_m)
        _check_site(xp, lat, g, w, radius)
        for name, value in (("position_m", x0), ("position_m", y0), ("position_m", z0), ("velocity_m_s", vx),
                            ("velocity_m_s", vy), ("velocity_m_s", vz)):
            require_finite(xp, name, value)
        self.xp = xp
        values = (x0, y0, z0, vx, vy, vz)
        if xp is ScalarMath:
            self.shape, self.size = None, 1
            self.lat, self.g, self.w, self.radius, self.state = lat, g, w, radius, values
            return
        shape = xp.broadcast_shapes(*(xp.shape(v) for v in (*values, lat, g, w, radius)))
        cases = shape if shape else (1,)
        self.shape, self.size = shape, int(xp.prod(cases))

        def flat(v, given=None):
            if type(given) in (float, int) and given == 0:
                return 0.0
            return v if xp.ndim(v) == 0 and shape and given is None else xp.broadcast_to(v, cases).ravel()

        self.lat, self.g, self.w, self.radius = (flat(v) for v in (lat, g, w, radius))
        self.state = tuple(flat(v, given) for v, given in zip(values, (*position_m, *velocity_m_s)))

    def problem(self, part=None, check=True):
        """The problem of the cases ``part`` (a slice; None: all), with the
        joint check ω²R < g₀."""
        xp = self.xp
        pick = (lambda v: v) if part is None else (lambda v: v if xp.ndim(v) == 0 else v[part])  # noqa: E731
        lat, g, w, radius = (pick(v) for v in (self.lat, self.g, self.w, self.radius))
        state = tuple(pick(v) for v in self.state)
        s, c = latitude_sincos(xp, lat)
        quantities = _site_quantities(xp, s, c, g, w, radius)
        if check:
            offset = 0 if part is None else part.start
            _check_rotation(xp, lat, g, w, radius, *quantities[:2], offset=offset, shape=self.shape)
        return _Problem(xp, s, c, g, w, radius, state[:3], state[3:], quantities)

    def shaped(self, value):
        if self.shape is None:
            return value
        if isinstance(value, tuple):
            return tuple(self.shaped(v) for v in value)
        return self.xp.reshape(value, self.shape)


_CHUNK = 16384  # cases per pass: the solver's many small steps then run in cache


def _start_ok(problem, kind):
    """Whether the start is above the level ground, or on it and moving up."""
    xp = problem.xp
    zeta0 = problem.zeta0
    if xp.all(zeta0 > 0):
        return True
    return (zeta0 > 0) | ((zeta0 == 0) & (problem.start(kind).zeta1 > 0))


def _check_upward(problem, offset, shape):
    """An apex needs v_z₀ > 0, with ``outside_ok`` too (a start below the ground is
    a status, a start moving down is no question)."""
    xp, vz = problem.xp, problem.v0[2]
    if not xp.all(vz > 0):
        _raise_first(xp, "velocity_m_s", (vz,), vz > 0, "upward (v_z > 0) to have an apex", offset, shape)


def _check_start(problem, kind, offset, shape):
    xp = problem.xp
    if kind == "apex":
        _check_upward(problem, offset, shape)
    zeta0 = problem.zeta0
    if not xp.all(zeta0 >= 0):
        _raise_first(xp, "position_m", (problem.r0[2],), zeta0 >= 0, "on or above the level ground", offset, shape)
    ok = _start_ok(problem, kind)
    if not xp.all(ok):
        _raise_first(xp, "velocity_m_s", (problem.v0[2],), ok, "upward when starting on the ground", offset, shape)


def _solve_part(problem, kind, outside_ok, offset, shape):
    """One chunk: checked (or, with ``outside_ok``, starts below the level
    ground marked OUTSIDE), then solved."""
    from .uniform import _first_event

    xp = problem.xp
    if not outside_ok:
        _check_start(problem, kind, offset, shape)
        return _first_event(problem, kind, _MAX_STEPS)
    if kind == "apex":
        _check_upward(problem, offset, shape)
    ok = _start_ok(problem, kind)
    if xp is ScalarMath:
        return _first_event(problem, kind, _MAX_STEPS) if ok else (xp.nan, (xp.nan,) * 3, OUTSIDE)
    if xp.all(ok):
        return _first_event(problem, kind, _MAX_STEPS)
    n = problem.size
    t, r = xp.full(n, xp.nan), [xp.full(n, xp.nan) for _ in range(3)]
    status = xp.full(n, OUTSIDE, dtype=xp.int8)
    inside = xp.flatnonzero(ok)
    if inside.size:
        t_in, r_in, status_in = _first_event(problem.take(inside), kind, _MAX_STEPS)
        t[inside], status[inside] = t_in, status_in
        for i in range(3):
            r[i][inside] = r_in[i]
    return t, tuple(r), status


def _run(given: _Inputs, kind, outside_ok=False):
    """The first event for every case, in cache-sized chunks."""
    xp = given.xp
    if xp is ScalarMath or given.size <= 2 * _CHUNK:
        t, r, status = _solve_part(given.problem(), kind, outside_ok, 0, given.shape)
        return given.shaped(t), given.shaped(r), given.shaped(status)
    n = given.size
    t_out = xp.empty(n)
    r_out = [xp.empty(n) for _ in range(3)]
    status_out = xp.empty(n, dtype=xp.int8)
    # Chunks are checked in order as they are solved, so an error still names
    # the first bad case.
    for start in range(0, n, _CHUNK):
        part = slice(start, min(start + _CHUNK, n))
        t, r, status = _solve_part(given.problem(part), kind, outside_ok, start, given.shape)
        t_out[part], status_out[part] = t, status
        for i in range(3):
            r_out[i][part] = r[i]
    return given.shaped(t_out), given.shaped(tuple(r_out)), given.shaped(status_out)


class Landing(namedtuple("Landing", ["time_s", "position_m", "status"])):
    """First landing on the level ground of the spherical model.

    time_s: flight time (s); position_m: landing point (south, east, up) in
    F's frame (m; "up" is the level ground's drop below F's horizontal plane,
    about −(x² + y²)/2R); status: FOUND (= LANDED), NEVER (= NO_LANDING) or
    NOT_GUARANTEED, the values NaN unless FOUND.
    """

    __slots__ = ()

class Apex(namedtuple("Apex", ["time_s", "position_m", "status"])):
    """First top of the path: v_z = 0 along F's plumb line, before the body
    reaches the ground. time_s (s), position_m (m, F's frame), status as in
    :class:`Landing` (NEVER: it reaches the ground first)."""

    __slots__ = ()

_MAX_STEPS = 2000


def landing(position_m, velocity_m_s, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2,
            omega_rad_s=EARTH_ROTATION_RATE_RAD_S, radius_m=EARTH_MEAN_RADIUS_M, *, outside_ok=False) -> Landing:
    """First landing of a body starting at ``position_m`` with ``velocity_m_s``
    (m, m/s, F's frame: south, east, up) on the level ground through F.

    The start must be above the ground, or on it and moving up; with
    ``outside_ok`` a start below it gives status OUTSIDE (values NaN) instead
    of an error.
    """
    t, r, status = _run(_Inputs(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, radius_m), "landing",
                        outside_ok)
    return Landing(time_s=t, position_m=r, status=status)


def apex(position_m, velocity_m_s, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2,
         omega_rad_s=EARTH_ROTATION_RATE_RAD_S, radius_m=EARTH_MEAN_RADIUS_M, *, outside_ok=False) -> Apex:
    """First top of the path (v_z = 0, z along F's plumb line) before the body
    reaches the ground; requires v_z₀ > 0 (``outside_ok`` as in :func:`landing`)."""
    t, r, status = _run(_Inputs(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, radius_m), "apex",
                        outside_ok)
    return Apex(time_s=t, position_m=r, status=status)


def state_at(t_s, position_m, velocity_m_s, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2,
             omega_rad_s=EARTH_ROTATION_RATE_RAD_S, radius_m=EARTH_MEAN_RADIUS_M):
    """Exact position (m) and velocity (m/s) at time ``t_s`` ≥ 0 (s), F's frame
    (the orbit continues below the ground after landing)."""
    xp, t = inputs(t_s)
    xp = inputs(t_s, *position_m, *velocity_m_s, lat_deg, g_m_s2, omega_rad_s, radius_m)[0]
    require(xp, "t_s", t, t >= 0, "a finite time >= 0")
    require_finite(xp, "t_s", t)
    if xp is not ScalarMath:
        shape = xp.broadcast_shapes(xp.shape(t), *(xp.shape(v) for v in (*position_m, *velocity_m_s, lat_deg,
                                                                         g_m_s2, omega_rad_s, radius_m)))
        wide = lambda v: xp.broadcast_to(xp.asarray(v, dtype=float), shape)  # noqa: E731
        position_m, velocity_m_s = tuple(map(wide, position_m)), tuple(map(wide, velocity_m_s))
        lat_deg, g_m_s2, omega_rad_s, radius_m, t = map(wide, (lat_deg, g_m_s2, omega_rad_s, radius_m, t))
        t = xp.ravel(t)
    given = _Inputs(position_m, velocity_m_s, lat_deg, g_m_s2, omega_rad_s, radius_m)
    problem = given.problem()
    st = problem.state(problem.chi_at(t), need=())
    return given.shaped(st.r), given.shaped(st.v)


def height(position_m, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2, omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
           radius_m=EARTH_MEAN_RADIUS_M):
    """Height (m) of a point given in F's frame above the level ground through
    F, (Φ − Φ_F)/g: the geometric height to first order."""
    given = _Inputs(position_m, (0.0, 0.0, 0.0), lat_deg, g_m_s2, omega_rad_s, radius_m)
    return given.shaped(given.problem().zeta0)
