"""Foucault pendulum (mex64) and the real pendulum's corrections.

Linearized, with q = x + iy (x south, y east) and Ω = √(g/L), ω_z = ω sin λ:

    q̈ + 2iω_z q̇ + Ω² q = 0.

Released at rest from q = x₀ the exact solution is

    q(t) = e^{−iω_z t} [x₀ cos Ω′t + i (ω_z x₀/Ω′) sin Ω′t],   Ω′ = √(Ω² + ω_z²),

and for ω_z ≪ Ω, q ≈ x₀ cos Ωt e^{−iω_z t}: the swing plane turns at the rate
ω_z, clockwise seen from above in the north, counter-clockwise in the south,
not at all on the equator. Angles of the plane here are positive clockwise.

Beyond the linear equation (a real pendulum, amplitude not small)
---------------------------------------------------------------------
Amplitude: the bob is released at the horizontal distance x₀ from the point
below the suspension, so the amplitude angle is θ₀ = asin(x₀/L) (x₀ < L), and
m = sin²(θ₀/2). The swing period is 4√(L/g) K(m) (complete elliptic integral,
computed with the arithmetic–geometric mean).

The swing ellipse: in the non-rotating frame the bob traces a thin ellipse of
half-axes a = x₀ and b = h/(Ω a), where h is the swing-mean angular momentum
about the vertical per unit mass (counter-clockwise positive). Released at
rest on the rotating Earth, h = ω_z x₀²: the Coriolis-made ellipse
b = ω_z x₀/Ω, traversed counter-clockwise in the north.

Airy's precession: a finite ellipse precesses in the sense in which it is
traversed, at Ω_A = (3/8) Ω a b/L² = (3/8) h/L² for small a, b. Exactly in the
amplitude for a thin ellipse (first order in h): Ω_A = F(θ₀) h/L² with

    F = [m + S − 2mS] / [4m(1 − m)],   S = 1 − E(m)/K(m),   F → 3/8.

Derivation: the out-of-plane deviation η of a nearly planar swing θ(t) obeys
η̈ + (θ̇² + (g/L) cos θ) η = 0; η₁ = sin θ (a turn of the plane) solves it,
η₂ = η₁ ∫dt/η₁² is the second solution, h = L² W(η₁, η), and over one swing
η₂ gains C η₁ with C = f.p.∫ dt/sin²θ (Hadamard finite part), i.e. the plane
turns by (h/L²) C per period T. With sin(θ/2) = k sn(Ωt), 1/(sn² dn²) =
1/sn² + k²/dn² integrates to F = C/T above.

Released from rest the Airy precession opposes the Foucault one, and the net
rate is exactly (in the amplitude, to first order in ω_z/Ω)

    ω_z P(θ₀),   P = 1 − sin²θ₀ F = [(1 − 2m) E + m K]/K ≈ 1 − (3/8) x₀²/L².

The horizontal component ω_h = ω cos λ of the rotation adds two much smaller
effects (the uniform model, docs/physics.md, keeps both):
- its Coriolis force 2ω_h ż on a bob that rises as it swings out exerts the
  torque −2ω_h x ż about the vertical, so the swing-mean h is not the value at
  release: h gains ω_h L² (θ₀ − sin θ₀ cos θ₀) ≈ (2/3) ω_h x₀³/L (release on the
  south side, x₀ > 0); relative effect ≈ −(1/4)(x₀/L)³ cot λ;
- the centrifugal term is stiffer north–south than east–west by ω_h², which
  pumps h at dh/dt = (ω_h²/2)⟨s²⟩ sin 2α (α the swing direction,
  counter-clockwise from south, ⟨s²⟩ = (4/3) F x₀² the mean square swing).
  With u = dα/dt = −ω_z + F h/L² this is a pendulum equation,
  u² = u₀² + 2κ sin²α, κ = (2/3) F² ω_h² x₀²/L² (released along the meridian,
  α₀ = 0), solved by Jacobi's amplitude: α(t) = sgn(u₀)[π/2 − am(K(μ) − R t | μ)],
  R = √(u₀² + 2κ), μ = 2κ/R². Over one sidereal day at the Panthéon it makes the
  plane turn ≈ 0.009 % faster; close to a standstill (a push that cancels the
  Foucault rate) the plane lingers near the meridian for years.
The totals here are therefore the turn after ``duration_s`` and that turn
divided by the duration (what one sees over that time), not a long-run mean.
The nonlinear integration (rotframe.core.pendulum) checks all of this.
"""

from __future__ import annotations

from collections import namedtuple

import math

from ._backend import (inputs, require, require_finite, require_joint, require_latitude, require_positive)
from .constants import DEG_PER_RAD as _DEG_PER_RAD
from .constants import EARTH_ROTATION_RATE_RAD_S, MEAN_SOLAR_DAY_S, SECONDS_PER_HOUR, STANDARD_GRAVITY_M_S2
from .frame import latitude_sincos

_DEG_H_PER_RAD_S = _DEG_PER_RAD * SECONDS_PER_HOUR
_AGM_STEPS = 60  # never reached: the AGM doubles its digits per step


class FoucaultResult(namedtuple("FoucaultResult", [
    "swing_frequency_rad_s", "swing_period_s", "shifted_frequency_rad_s", "precession_rate_rad_s",
    "precession_rate_deg_h", "precession_period_h", "sense", "plane_rotation_deg", "minor_axis_m",
    "duration_s", "perturbation", "amplitude_angle_deg", "swing_period_finite_s", "period_effect",
    "precession_rate_rest_first_deg_h", "precession_rate_rest_deg_h", "minor_m", "ellipse_minor_m",
    "airy_rate_deg_h", "airy_sense", "precession_rate_total_deg_h", "sense_total",
    "precession_period_total_h", "plane_rotation_total_deg", "precession_period_solar_day_h",
    "amplitude_effect", "ellipse_effect", "horizontal_rotation_effect", "anisotropy_effect",
    "max_minor_axis_1pct_m", "max_minor_axis_10pct_m"
])):
    """Ω = swing_frequency_rad_s, Ω′ = shifted_frequency_rad_s = √(Ω² + ω_z²);
    precession_rate_rad_s is ω_z, positive = clockwise seen from above;
    precession_period_h is 2π/|ω_z| (inf on the equator); sense is +1
    clockwise, −1 counter-clockwise, 0 none; plane_rotation_deg is the turn
    after duration_s (clockwise +); minor_axis_m the signed half-width
    (ω_z x₀ + B Ω)/Ω′ of the linearised swing's ellipse in the frame turning
    with it (+ = traversed counter-clockwise, as ellipse_minor_m; B the push
    minor_m, 0 released at rest: ω_z x₀/Ω′); perturbation is |ω_z|/Ω.

    The real pendulum (module docstring; all rates clockwise-positive seen from
    above, like precession_rate_deg_h; "relative" = change of the rate divided
    by ω_z, so negative means slower in either hemisphere):

    - amplitude_angle_deg: θ₀ = asin(x₀/L), x₀ the horizontal release distance.
    - swing_period_finite_s: 4√(L/g) K(sin²(θ₀/2)); period_effect its relative
      change against swing_period_s.
    - precession_rate_rest_first_deg_h: released at rest, first order in x₀²/L²:
      ω_z (1 − 3x₀²/(8L²)).
    - precession_rate_rest_deg_h: released at rest, exact in the amplitude
      (vertical component of the rotation): ω_z P(θ₀).
    - minor_m: the sideways push B (0 = released at rest): the bob leaves x₀
      with the velocity B Ω due east; B > 0 makes it go round counter-clockwise
      seen from above, B < 0 clockwise.
    - ellipse_minor_m: minor half-axis b of the swing ellipse in the
      non-rotating frame, signed (+ = traversed counter-clockwise): the push,
      the Coriolis-made ω_z x₀/Ω and the horizontal-rotation part together.
    - airy_rate_deg_h: Airy's precession of that ellipse, −F(θ₀) h/L²
      (≈ −(3/8) Ω a b/L²): negative (counter-clockwise) for b > 0, because an
      ellipse precesses in the sense it is traversed; airy_sense its sign
      (+1 clockwise, −1 counter-clockwise, 0 none).
    - plane_rotation_total_deg: the turn of the real swing's plane after
      duration_s (Foucault, Airy and the centrifugal anisotropy together;
      Jacobi's amplitude, not rate × time); precession_rate_total_deg_h that
      turn divided by duration_s (the rate right after release if it is 0);
      sense_total its sign; precession_period_total_h = 360°/|rate| in hours.
    - precession_period_solar_day_h: the solar day over |sin λ|, the figure
      most museums publish (24 h/|sin λ| on the Earth); precession_period_h
      uses the sidereal ω. The solar day follows ``omega_rad_s``: 24 h ×
      ω_Earth/|ω|, the mean solar day in the same ratio to the sidereal day
      2π/|ω| as on the Earth (a sped-up Earth has a shorter day; ∞ for ω = 0).
    - amplitude_effect, ellipse_effect, horizontal_rotation_effect,
      anisotropy_effect: the relative changes of the rate that add up to
      precession_rate_total/ω_z − 1 (finite amplitude at rest, the push B, the
      Coriolis of ω cos λ, the centrifugal anisotropy). amplitude_effect does
      not depend on ω; the others are ±inf on the equator when not 0.
    - max_minor_axis_1pct_m, max_minor_axis_10pct_m: the largest |B|, either
      sense, for which the total stays within 1 % (10 %) of ω_z at this
      amplitude (0 when the amplitude alone exceeds that; the Airy term is
      linear in B, the anisotropy is taken at its B = 0 value).
    """

    __slots__ = ()

# -- elliptic integrals and Jacobi's amplitude by the arithmetic–geometric mean -------------


def _agm(xp, b0, c0=None):
    """AGM(1, b₀) for 0 < b₀ ≤ 1, and the lists a_n, c_n of its steps
    (c₀ = √(1 − b₀²), c_{n+1} = c_n²/(4a_{n+1}): no cancellation). ``c0``: √(1 − b₀²)
    if known more accurately than from b₀ (for b₀ near 1, 1 − b₀ keeps only the digits
    of b₀'s last place: c₀ = √m from m itself keeps them all)."""
    one = b0 * 0.0 + 1.0
    a, b = one, b0
    c = xp.sqrt(xp.maximum(0.0, (1.0 - b0) * (1.0 + b0))) if c0 is None else c0
    a_list, c_list = [a], [c]
    for step in range(_AGM_STEPS):
        # At least one step: c₁ = c₀²/4a₁ is the leading term of 1 − AGM = Σ_{n≥1} c_n even
        # when c₀ itself is below the stop (a tiny amplitude: 2K/π − 1 ≈ m/4, not 0).
        if step and not xp.any(c > 1e-17 * a):
            break
        a, b = 0.5 * (a + b), xp.sqrt(a * b)
        c = c * c / (4.0 * a)
        a_list.append(a)
        c_list.append(c)
    return a, a_list, c_list


def elliptic_k_e(xp, m, b0=None):
    """(K(m), 1 − E(m)/K(m)) for 0 ≤ m < 1; ``b0`` = √(1 − m) if known more
    accurately than from m. 1 − E/K = Σ 2^{n−1} c_n², free of cancellation."""
    if b0 is None:
        b0 = xp.sqrt(1.0 - m)
    agm, _a, c_list = _agm(xp, b0, xp.sqrt(m))
    s = 0.0
    for n, c in enumerate(c_list):
        s = s + 2.0 ** (n - 1) * c * c
    return xp.pi / (2.0 * agm), s


def jacobi_am(xp, u, b0, steps=None):
    """Jacobi's amplitude am(u | m), m = 1 − b₀², for any real u (AGM method,
    Abramowitz & Stegun 16.4; u is first reduced by am(u + 2K) = am(u) + π).
    ``steps``: the AGM of b₀ if already computed (``_agm``)."""
    agm, a_list, c_list = _agm(xp, b0) if steps is None else steps
    k_full = xp.pi / (2.0 * agm)
    turns = xp.floor(u / (2.0 * k_full) + 0.5)
    rest = u - 2.0 * k_full * turns
    n = len(a_list) - 1
    phi = 2.0 ** n * a_list[n] * rest
    for i in range(n, 0, -1):
        x = c_list[i] / a_list[i] * xp.sin(phi)
        phi = 0.5 * (phi + xp.arctan2(x, xp.sqrt(1.0 - x * x)))
    return phi + xp.pi * turns


# -- the real pendulum -------------------------------------------------------------------


def _x_minus_sin(x, xp):
    """x − sin x without cancellation (series below 0.5)."""
    x2 = x * x
    series = x * x2 / 6.0 * (1 - x2 / 20.0 * (1 - x2 / 42.0 * (1 - x2 / 72.0 * (1 - x2 / 110.0 * (1 - x2 / 156.0)))))
    return xp.where(abs(x) < 0.5, series, x - xp.sin(x))


def amplitude_functions(xp, ratio):
    """For s₀ = x₀/L: (θ₀, K(m), 2K/π − 1, F, 1 − P, θ₀ − sin θ₀ cos θ₀),
    m = sin²(θ₀/2). See the module docstring. 1 − AGM = Σ_{n≥1} c_n, so the
    period's relative change 2K/π − 1 = (1 − AGM)/AGM keeps its digits."""
    cos0 = xp.sqrt((1.0 - ratio) * (1.0 + ratio))
    theta0 = xp.arctan2(ratio, cos0)
    m = ratio * ratio / (2.0 * (1.0 + cos0))  # sin²(θ₀/2)
    agm, _a, c_list = _agm(xp, xp.sqrt(0.5 * (1.0 + cos0)), xp.sqrt(m))  # b₀ = cos(θ₀/2), c₀ = sin(θ₀/2)
    s = 0.0
    for n, c in enumerate(c_list):
        s = s + 2.0 ** (n - 1) * c * c
    deficit = sum(c_list[1:], 0.0 * m)
    one_minus_p = m + s - 2.0 * m * s
    # F = 3/8 + (9/64) m + O(m²): below m = 1e-17 that is 3/8 to rounding, and the quotient
    # would lose its digits (m subnormal for x₀/L < 1e-154) or be 0/0 (m = 0 below 1e-162).
    small = m < 1e-17
    safe_m = xp.where(small, 0.5, m)
    f = xp.where(small, 0.375 + 0.140625 * m, one_minus_p / (4.0 * safe_m * (1.0 - safe_m)))
    return theta0, xp.pi / (2.0 * agm), deficit / agm, f, one_minus_p, 0.5 * _x_minus_sin(2.0 * theta0, xp)


def airy_rate(length_m, major_m, minor_m, g_m_s2=STANDARD_GRAVITY_M_S2):
    """Airy's precession (3/8) Ω a b/L² of a swing ellipse with half-axes a =
    ``major_m`` and b = ``minor_m`` (signed: b > 0 traversed counter-clockwise),
    in rad/s, clockwise positive like the Foucault rate: −(3/8) Ω a b/L²."""
    xp, length, a, b, g = inputs(length_m, major_m, minor_m, g_m_s2)
    require_positive(xp, "length_m", length)
    require_positive(xp, "major_m", a)
    require_finite(xp, "minor_m", b)
    require_positive(xp, "g_m_s2", g)
    return -0.375 * xp.sqrt(g / length) * a * b / (length * length)


def _relative(xp, change, omega_z):
    """change/ω_z; on the equator ±inf (0 when there is no change)."""
    safe = xp.where(omega_z != 0, omega_z, 1.0)
    at_equator = xp.where(change > 0, xp.inf, xp.where(change < 0, -xp.inf, 0.0))
    return xp.where(omega_z != 0, change / safe, at_equator)


def _sign(xp, x):
    return xp.where(x > 0, 1.0, xp.where(x < 0, -1.0, 0.0))


def _plane_turn(xp, u0, kappa, t):
    """Turn α(t) (counter-clockwise +) of the apsis line under dα/dt = u,
    u² = u₀² + 2κ sin²α, α(0) = 0, and its mean rate α(t)/t (u₀ at t = 0)."""
    radius = xp.sqrt(u0 * u0 + 2.0 * kappa)
    safe = xp.where(radius > 0, radius, 1.0)
    b0 = abs(u0) / safe  # √(1 − μ)
    moving = b0 > 0
    b0 = xp.where(moving, b0, 1.0)
    steps = _agm(xp, b0)
    k_mu = xp.pi / (2.0 * steps[0])
    turn = xp.where(moving, _sign(xp, u0) * (0.5 * xp.pi - jacobi_am(xp, k_mu - radius * t, b0, steps)), 0.0)
    return turn, xp.where(t > 0, turn / xp.where(t > 0, t, 1.0), u0)


def foucault(
    length_m,
    lat_deg,
    amplitude_m=1.0,
    duration_s=None,
    g_m_s2=STANDARD_GRAVITY_M_S2,
    omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
    minor_m=None,
) -> FoucaultResult:
    """Swing, precession and turn of the swing plane after ``duration_s``
    (default: one sidereal day, 2π/ω), linear (mex64) and for the real
    pendulum released at ``amplitude_m`` (horizontal distance x₀ < L) with the
    sideways push ``minor_m`` (None: released at rest). See FoucaultResult."""
    given = 0.0 if duration_s is None else duration_s
    push = 0.0 if minor_m is None else minor_m
    xp, length, lat, x0, duration, g, w, push = inputs(length_m, lat_deg, amplitude_m, given, g_m_s2,
                                                       omega_rad_s, push)
    if duration_s is None:
        require(xp, "duration_s", w, w != 0, "given when omega_rad_s is 0 (there is no sidereal day)")
        duration = 2 * math.pi / abs(w)
    require_positive(xp, "length_m", length)
    require_latitude(xp, lat)
    require_positive(xp, "amplitude_m", x0)
    require(xp, "amplitude_m", x0, x0 < length, "less than the length (x₀ < L)")
    require(xp, "duration_s", duration, duration >= 0, "a finite number >= 0")
    require_finite(xp, "duration_s", duration)
    require_positive(xp, "g_m_s2", g)
    require_finite(xp, "omega_rad_s", w)
    require_finite(xp, "minor_m", push)
    require_joint(xp, ("minor_m", "amplitude_m"), (push, x0), abs(push) <= x0,
                   "a minor half-axis: |minor_m| at most amplitude_m")
    s, c = latitude_sincos(xp, lat)
    big_omega = xp.sqrt(g / length)
    omega_z = w * s
    shifted = xp.sqrt(big_omega * big_omega + omega_z * omega_z)
    rate_abs = abs(omega_z)
    sense = xp.where(omega_z > 0, 1, xp.where(omega_z < 0, -1, 0))
    period_h = xp.where(rate_abs > 0, 2 * xp.pi / xp.where(rate_abs > 0, rate_abs, 1.0), xp.inf) / SECONDS_PER_HOUR
    abs_s = abs(s)
    # The solar day of an Earth turning at ω: 24 h at the Earth's rate (exactly), in proportion otherwise.
    day_h = xp.where(w == EARTH_ROTATION_RATE_RAD_S, MEAN_SOLAR_DAY_S / SECONDS_PER_HOUR,
                     MEAN_SOLAR_DAY_S / SECONDS_PER_HOUR * EARTH_ROTATION_RATE_RAD_S / xp.where(w != 0, abs(w), 1.0))
    solar_h = xp.where((abs_s > 0) & (w != 0), day_h / xp.where(abs_s > 0, abs_s, 1.0), xp.inf)

    ratio = x0 / length
    theta0, k_full, period_effect, f, one_minus_p, tilt_area = amplitude_functions(xp, ratio)
    omega_h = w * c  # ≥ 0 for ω > 0: the horizontal (northward) component
    l2 = length * length
    h_rest = omega_z * x0 * x0
    h_push = x0 * push * big_omega
    h_tilt = omega_h * l2 * tilt_area
    h = h_rest + h_push + h_tilt
    airy = -f * h / l2  # clockwise +
    u0 = -omega_z + f * h / l2  # counter-clockwise +
    kappa = (2.0 / 3.0) * f * f * omega_h * omega_h * ratio * ratio
    turn_ccw, mean_ccw = _plane_turn(xp, u0, kappa, duration)
    total = -mean_ccw
    u0_rest = -omega_z + f * (h_rest + h_tilt) / l2
    total_rest = -_plane_turn(xp, u0_rest, kappa, duration)[1]
    budget = f * big_omega * x0 / l2  # |d total / d B|
    total_abs = abs(total)
    period_total_h = xp.where(total_abs > 0, 2 * xp.pi / xp.where(total_abs > 0, total_abs, 1.0),
                              xp.inf) / SECONDS_PER_HOUR
    rest_effect = abs(_relative(xp, total_rest - omega_z, omega_z))

    def max_minor(fraction):
        room = fraction - rest_effect
        return xp.where(room > 0, xp.where(room > 0, room, 0.0) * rate_abs / budget, 0.0)

    return FoucaultResult(
        swing_frequency_rad_s=big_omega,
        swing_period_s=2 * xp.pi / big_omega,
        shifted_frequency_rad_s=shifted,
        precession_rate_rad_s=omega_z,
        precession_rate_deg_h=omega_z * _DEG_H_PER_RAD_S,
        precession_period_h=period_h,
        sense=sense,
        plane_rotation_deg=omega_z * duration * _DEG_PER_RAD,
        minor_axis_m=(omega_z * x0 + push * big_omega) / shifted,
        duration_s=duration,
        perturbation=rate_abs / big_omega,
        amplitude_angle_deg=theta0 * _DEG_PER_RAD,
        swing_period_finite_s=4.0 * k_full / big_omega,
        period_effect=period_effect,
        precession_rate_rest_first_deg_h=omega_z * (1.0 - 0.375 * ratio * ratio) * _DEG_H_PER_RAD_S,
        precession_rate_rest_deg_h=omega_z * (1.0 - one_minus_p) * _DEG_H_PER_RAD_S,
        minor_m=push,
        ellipse_minor_m=h / (big_omega * x0),
        airy_rate_deg_h=airy * _DEG_H_PER_RAD_S,
        airy_sense=_sign(xp, airy),
        precession_rate_total_deg_h=total * _DEG_H_PER_RAD_S,
        sense_total=_sign(xp, total),
        precession_period_total_h=period_total_h,
        plane_rotation_total_deg=-turn_ccw * _DEG_PER_RAD,
        precession_period_solar_day_h=solar_h,
        amplitude_effect=-one_minus_p,
        ellipse_effect=_relative(xp, 0.0 - f * h_push / l2, omega_z),
        horizontal_rotation_effect=_relative(xp, 0.0 - f * h_tilt / l2, omega_z),
        anisotropy_effect=_relative(xp, total - (omega_z + airy), omega_z),
        max_minor_axis_1pct_m=max_minor(0.01),
        max_minor_axis_10pct_m=max_minor(0.10),
    )


def _swing(t_s, length_m, lat_deg, amplitude_m, g_m_s2, omega_rad_s):
    """Back end, t, x₀, Ω and ω_z for the path functions."""
    xp, t, length, lat, x0, g, w = inputs(t_s, length_m, lat_deg, amplitude_m, g_m_s2, omega_rad_s)
    require_positive(xp, "length_m", length)
    require_latitude(xp, lat)
    require_positive(xp, "g_m_s2", g)
    s, _c = latitude_sincos(xp, lat)
    return xp, t, x0, xp.sqrt(g / length), w * s


def path_exact(t_s, length_m, lat_deg, amplitude_m=1.0, g_m_s2=STANDARD_GRAVITY_M_S2,
               omega_rad_s=EARTH_ROTATION_RATE_RAD_S, minor_m=0.0):
    """Bob position (south, east) in m at ``t_s``: the exact solution above; with
    ``minor_m`` = B the bob leaves x₀ at B Ω due east (the push of :func:`foucault`):
    q = e^(−iω_z t) [x₀ cos Ω′t + i (ω_z x₀ + B Ω)/Ω′ sin Ω′t]."""
    xp, t, x0, big_omega, omega_z = _swing(t_s, length_m, lat_deg, amplitude_m, g_m_s2, omega_rad_s)
    require_finite(xp, "minor_m", minor_m)
    shifted = xp.sqrt(big_omega * big_omega + omega_z * omega_z)
    re = x0 * xp.cos(shifted * t)
    im = (omega_z * x0 + minor_m * big_omega) / shifted * xp.sin(shifted * t)
    cos_p, sin_p = xp.cos(omega_z * t), xp.sin(omega_z * t)
    return re * cos_p + im * sin_p, im * cos_p - re * sin_p  # e^{−iω_z t}(re + i im)


def path_approx(t_s, length_m, lat_deg, amplitude_m=1.0, g_m_s2=STANDARD_GRAVITY_M_S2,
                omega_rad_s=EARTH_ROTATION_RATE_RAD_S):
    """Bob position (south, east) in m for ω_z ≪ Ω: x₀ cos Ωt e^{−iω_z t}."""
    xp, t, x0, big_omega, omega_z = _swing(t_s, length_m, lat_deg, amplitude_m, g_m_s2, omega_rad_s)
    swing = x0 * xp.cos(big_omega * t)
    return swing * xp.cos(omega_z * t), -swing * xp.sin(omega_z * t)


def path_difference(t_s, length_m, lat_deg, amplitude_m=1.0, g_m_s2=STANDARD_GRAVITY_M_S2,
                    omega_rad_s=EARTH_ROTATION_RATE_RAD_S):
    """|q_exact − q_approx| in m at ``t_s``."""
    ex, ey = path_exact(t_s, length_m, lat_deg, amplitude_m, g_m_s2, omega_rad_s)
    ax, ay = path_approx(t_s, length_m, lat_deg, amplitude_m, g_m_s2, omega_rad_s)
    dx, dy = ex - ax, ey - ay
    return (dx * dx + dy * dy) ** 0.5
