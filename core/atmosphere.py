"""The air a body flies through: ISA 1976 to 32 km (docs/physics.md, model 4).

Dry air of the U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562,
identical below 32 km to the ICAO Standard Atmosphere, Doc 7488/3, 1993, and to
ISO 2533:1975): temperature falls 6.5 K/km to 11 km, is constant to 20 km and
rises 1 K/km to 32 km; pressure follows the hydrostatic law of each layer
(g = 9.80665 m/s² in the exponents), density is pM/(R*T), the viscosity
Sutherland's law and the speed of sound √(γR*T/M).

A site may state its own temperature and pressure (a hot day, a low): the
profile is then ISA's shape through the site's values, T(h) = T_site +
[T_ISA(h) − T_ISA(h_site)], and the pressure the hydrostatic law from p_site.
Altitudes are used as the standard's geopotential altitudes (the difference
from geometric altitude is h²/R: 0.3 % at 20 km, below the standard's own
idealisation of the real air).

Above 32 km the standard changes layer; the model stops there: values NaN and
status ABOVE_CEILING, never a silent number.

Everything here is formula code for floats or NumPy arrays alike (the
:mod:`._backend` namespaces), so a call with plain floats imports no NumPy.
"""

from __future__ import annotations

import math
from collections import namedtuple

from ._backend import ScalarMath, inputs, require, require_finite
from .constants import (AIR_MOLAR_MASS_KG_MOL, AIR_RATIO_OF_SPECIFIC_HEATS, ISA_SEA_LEVEL_PRESSURE_PA,
                        ISA_SEA_LEVEL_TEMPERATURE_K, MOLAR_GAS_CONSTANT_J_MOL_K, STANDARD_GRAVITY_M_S2,
                        SUTHERLAND_CONSTANT_K, SUTHERLAND_REFERENCE_TEMPERATURE_K,
                        SUTHERLAND_REFERENCE_VISCOSITY_PA_S)

__all__ = ["INSIDE", "ABOVE_CEILING", "CEILING_M", "FLOOR_M", "Atmosphere", "isa", "Profile"]

#: Status codes: the altitude is inside the model (0), or above its 32 km ceiling.
INSIDE = 0
ABOVE_CEILING = 4

#: The model's top: ISA 1976's third layer ends at 32 km (geopotential).
CEILING_M = 32000.0
#: The lowest site altitude accepted: ISA 1976 tabulates from −5 km.
FLOOR_M = -5000.0

# Layer bases (m) and temperature gradients dT/dh (K/m) of ISA 1976 below 32 km.
_BASES = (0.0, 11000.0, 20000.0)
_LAPSE = (-0.0065, 0.0, 0.001)

#: g M / R* (K/m): the hydrostatic exponent's constant.
HYDROSTATIC_K_M = STANDARD_GRAVITY_M_S2 * AIR_MOLAR_MASS_KG_MOL / MOLAR_GAS_CONSTANT_J_MOL_K
_R_SPECIFIC = MOLAR_GAS_CONSTANT_J_MOL_K / AIR_MOLAR_MASS_KG_MOL  # J/(kg K)


def isa_temperature(xp, h):
    """T_ISA(h) (K) of the standard itself, for h ≤ 32 km (the first layer
    continued below sea level)."""
    t1 = ISA_SEA_LEVEL_TEMPERATURE_K + _LAPSE[0] * _BASES[1]  # 216.65 K
    return xp.where(h < _BASES[1], ISA_SEA_LEVEL_TEMPERATURE_K + _LAPSE[0] * h,
                    xp.where(h < _BASES[2], t1, t1 + _LAPSE[2] * (h - _BASES[2])))


def _exp(xp, x):
    """e^x; beyond a float's range inf for a plain number too, as NumPy gives (an absurd
    site, e.g. 12 K air at 32 km, extrapolated to sea level), not an OverflowError."""
    if xp is ScalarMath:
        return math.exp(x) if x < _EXP_MAX else math.inf
    return xp.exp(x)


_EXP_MAX = math.log(1.7976931348623157e308)  # the largest float's logarithm


def _log(xp, x):
    return math.log(x) if xp is ScalarMath else xp.log(x)


class Profile:
    """The air of one site (or of many: arrays broadcast), evaluated at any
    altitude: temperature, pressure, density, viscosity, speed of sound.

    ``offset`` = T_site − T_ISA(h_site); the pressure is written through the
    integral G(h) = ∫₀ʰ dh'/T(h'), p(h) = p_site exp(−(gM/R*)(G(h) − G(h_site))).
    """

    def __init__(self, xp, site_altitude_m, temperature_K, pressure_Pa):
        self.xp = xp
        h_s = site_altitude_m
        t_isa = isa_temperature(xp, h_s)
        given_t = ~xp.isnan(temperature_K) if xp is not ScalarMath else not math.isnan(temperature_K)
        self.offset = xp.where(given_t, temperature_K - t_isa, 0.0) if xp is not ScalarMath else (
            temperature_K - t_isa if given_t else 0.0)
        self.t_site = t_isa + self.offset
        # Temperatures at the layer bases, and G at them.
        self.t_base = tuple(isa_temperature(xp, b) + self.offset for b in _BASES)
        self.t_top = isa_temperature(xp, CEILING_M) + self.offset
        self.g_base = [0.0 * self.offset, 0.0, 0.0]
        self.g_base[1] = _log(xp, self.t_base[1] / self.t_base[0]) / _LAPSE[0]
        self.g_base[2] = self.g_base[1] + (_BASES[2] - _BASES[1]) / self.t_base[1]
        g_site = self.integral(h_s)
        if xp is ScalarMath:
            p_given = not math.isnan(pressure_Pa)
            p_isa = ISA_SEA_LEVEL_PRESSURE_PA * _exp(xp, -HYDROSTATIC_K_M * _isa_integral(xp, h_s))
            self.p_site = pressure_Pa if p_given else p_isa
        else:
            p_isa = ISA_SEA_LEVEL_PRESSURE_PA * xp.exp(-HYDROSTATIC_K_M * _isa_integral(xp, h_s))
            self.p_site = xp.where(xp.isnan(pressure_Pa), p_isa, pressure_Pa)
        # ln p(h) = ln p_site + K (G_site − G(h))
        self.log_p0 = _log(xp, self.p_site) + HYDROSTATIC_K_M * g_site

    def integral(self, h):
        """G(h) = ∫₀ʰ dh'/T(h') of this profile (h ≤ 32 km)."""
        xp = self.xp
        t0, t1, t2 = self.t_base
        low = min(h, _BASES[1]) if xp is ScalarMath else xp.minimum(h, _BASES[1])
        high = max(h, _BASES[2]) if xp is ScalarMath else xp.maximum(h, _BASES[2])
        lay0 = _log(xp, (t0 + _LAPSE[0] * low) / t0) / _LAPSE[0]
        lay1 = self.g_base[1] + (h - _BASES[1]) / t1
        lay2 = self.g_base[2] + _log(xp, (t2 + _LAPSE[2] * (high - _BASES[2])) / t2) / _LAPSE[2]
        if xp is ScalarMath:
            return lay0 if h < _BASES[1] else lay1 if h < _BASES[2] else lay2
        return xp.where(h < _BASES[1], lay0, xp.where(h < _BASES[2], lay1, lay2))

    def temperature(self, h):
        return isa_temperature(self.xp, h) + self.offset

    def state(self, h):
        """(T, p, ρ) at altitude h; NaN above the ceiling."""
        xp = self.xp
        temp = self.temperature(h)
        p = _exp(xp, self.log_p0 - HYDROSTATIC_K_M * self.integral(h))
        if xp is ScalarMath:
            if h > CEILING_M:
                return math.nan, math.nan, math.nan
        else:
            above = h > CEILING_M
            temp = xp.where(above, xp.nan, temp)
            p = xp.where(above, xp.nan, p)
        return temp, p, p / (_R_SPECIFIC * temp)


def _isa_integral(xp, h):
    """G(h) of the standard atmosphere itself (no offset)."""
    t0 = ISA_SEA_LEVEL_TEMPERATURE_K
    t1 = t0 + _LAPSE[0] * _BASES[1]
    g1 = math.log(t1 / t0) / _LAPSE[0]
    g2 = g1 + (_BASES[2] - _BASES[1]) / t1
    hh = xp.where(h < _BASES[1], h, _BASES[1]) if xp is not ScalarMath else min(h, _BASES[1])
    lay0 = _log(xp, (t0 + _LAPSE[0] * hh) / t0) / _LAPSE[0]
    lay1 = g1 + (h - _BASES[1]) / t1
    h2 = xp.where(h > _BASES[2], h, _BASES[2]) if xp is not ScalarMath else max(h, _BASES[2])
    lay2 = g2 + _log(xp, (t1 + _LAPSE[2] * (h2 - _BASES[2])) / t1) / _LAPSE[2]
    if xp is ScalarMath:
        return lay0 if h < _BASES[1] else lay1 if h < _BASES[2] else lay2
    return xp.where(h < _BASES[1], lay0, xp.where(h < _BASES[2], lay1, lay2))


def viscosity(xp, temperature_K):
    """Dynamic viscosity of air, Pa·s, Sutherland's law (docs/physics.md):
    μ = μ₀ (T/T₀)^1.5 (T₀ + S)/(T + S)."""
    t = temperature_K
    ratio = t / SUTHERLAND_REFERENCE_TEMPERATURE_K
    return (SUTHERLAND_REFERENCE_VISCOSITY_PA_S * ratio * xp.sqrt(ratio)
            * (SUTHERLAND_REFERENCE_TEMPERATURE_K + SUTHERLAND_CONSTANT_K) / (t + SUTHERLAND_CONSTANT_K))


def sound_speed(xp, temperature_K):
    """Speed of sound in dry air, m/s: √(γ R* T / M)."""
    return xp.sqrt(AIR_RATIO_OF_SPECIFIC_HEATS * _R_SPECIFIC * temperature_K)


class Atmosphere(namedtuple("Atmosphere", ["temperature_K", "pressure_Pa", "density_kg_m3", "viscosity_Pa_s",
                                           "sound_speed_m_s", "status"])):
    """The air at an altitude: SI values; status INSIDE or ABOVE_CEILING
    (then every value NaN)."""

    __slots__ = ()


def check_site(xp, site_altitude_m, temperature_K, pressure_Pa):
    """InvalidInput unless the site's air is physical (NaN temperature or
    pressure: ISA's at the altitude)."""
    require_finite(xp, "altitude_m", site_altitude_m)
    require(xp, "altitude_m", site_altitude_m, site_altitude_m >= FLOOR_M, f"at least {FLOOR_M:g} m (ISA's floor)")
    t_nan = xp.isnan(temperature_K)
    p_nan = xp.isnan(pressure_Pa)
    t_isa = isa_temperature(xp, xp.where(site_altitude_m > CEILING_M, CEILING_M, site_altitude_m)) if (
        xp is not ScalarMath) else isa_temperature(xp, min(site_altitude_m, CEILING_M))
    # The coldest point of the profile (the 11-20 km layer) must stay above 0 K: computed as
    # Profile computes it (T_ISA(11 km) + offset), so an accepted site never gives log(0) there.
    coldest = isa_temperature(xp, _BASES[1]) + (temperature_K - t_isa)
    require(xp, "temperature_K", temperature_K, t_nan | ((temperature_K > 0) & (coldest > 0) & (temperature_K < 1e4))
            if xp is not ScalarMath else (t_nan or (0 < temperature_K < 1e4 and coldest > 0)),
            "a temperature above 0 K whose ISA profile stays above 0 K up to 32 km (> T_ISA(site) − 216.65 K)")
    require(xp, "pressure_Pa", pressure_Pa, (p_nan | ((pressure_Pa > 0) & (pressure_Pa < 1e8)))
            if xp is not ScalarMath else (p_nan or 0 < pressure_Pa < 1e8), "a pressure > 0 Pa (and below 1e8 Pa)")


def isa(altitude_m, site_altitude_m=None, temperature_K=math.nan, pressure_Pa=math.nan) -> Atmosphere:
    """The air at ``altitude_m`` (m above sea level).

    Without a site: ISA 1976 itself. With ``site_altitude_m`` and the site's
    ``temperature_K`` / ``pressure_Pa`` (NaN: ISA's there), ISA's profile
    through those values. Above 32 km: NaN and status ABOVE_CEILING.
    """
    if site_altitude_m is None:
        # The site is the altitude itself when its air is given (arrays: always; where an
        # element's T and p are NaN that is ISA's air there, the same as from sea level).
        neither = all(isinstance(v, (int, float)) and math.isnan(v) for v in (temperature_K, pressure_Pa))
        site_altitude_m = 0.0 if neither else altitude_m
    xp, h, h_s, t_s, p_s = inputs(altitude_m, site_altitude_m, temperature_K, pressure_Pa)
    require_finite(xp, "altitude_m", h)
    require(xp, "altitude_m", h, h >= FLOOR_M, f"at least {FLOOR_M:g} m (ISA's floor)")
    check_site(xp, h_s, t_s, p_s)
    clip = (lambda v: min(v, CEILING_M)) if xp is ScalarMath else (lambda v: xp.minimum(v, CEILING_M))  # noqa: E731
    profile = Profile(xp, clip(h_s), t_s, p_s)
    temp, p, rho = profile.state(h)
    above = (h > CEILING_M) | (h_s > CEILING_M) if xp is not ScalarMath else (h > CEILING_M or h_s > CEILING_M)
    if xp is ScalarMath:
        if above:
            return Atmosphere(math.nan, math.nan, math.nan, math.nan, math.nan, ABOVE_CEILING)
        return Atmosphere(temp, p, rho, viscosity(xp, temp), sound_speed(xp, temp), INSIDE)
    nan = xp.nan
    temp, p, rho = (xp.where(above, nan, v) for v in (temp, p, rho))
    return Atmosphere(temp, p, rho, viscosity(xp, temp), sound_speed(xp, temp),
                      xp.where(above, ABOVE_CEILING, INSIDE).astype(xp.int8))
