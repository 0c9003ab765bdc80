"""Independent numerical reference: DOP853 integration of the equation of motion.

Nothing here uses ``rotframe.core``. The state integrated is the deviation
d = r − r_flat from the flat-Earth parabola, which obeys the *same* equation of
motion rewritten exactly (no approximation):

    d̈ = −2 ω⃗ × (v_flat + ḋ) − ω⃗ × (ω⃗ × (r_flat + d))

Integrating d rather than r keeps a 10⁻¹⁵ m deflection of a 1 mm drop at its
own relative precision (DOP853's rtol applies per component).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

RTOL = 1e-12


def omega_vector(lat_deg, omega):
    lat = np.radians(lat_deg)
    return np.array([-omega * np.cos(lat), 0.0, omega * np.sin(lat)])


@dataclass
class Reference:
    time: float  # landing time
    position: np.ndarray  # landing point
    displacement: np.ndarray  # landing point minus flat landing point
    solution: object  # dense output of d(t), ḋ(t)
    flat_time: float


def integrate(r0, v0, lat_deg, g, omega, t_end=None):
    r0 = np.asarray(r0, float)
    v0 = np.asarray(v0, float)
    w = omega_vector(lat_deg, omega)
    zhat = np.array([0.0, 0.0, 1.0])

    def flat(t):
        return r0 + v0 * t - 0.5 * g * zhat * t * t, v0 - g * zhat * t

    def rhs(t, y):
        d, dd = y[:3], y[3:]
        rf, vf = flat(t)
        r, v = rf + d, vf + dd
        acc = -2 * np.cross(w, v) - np.cross(w, np.cross(w, r))
        return np.concatenate([dd, acc])

    descent = np.sqrt(v0[2] ** 2 + 2 * g * r0[2])
    t_flat = (v0[2] + descent) / g
    if t_end is None:
        t_end = 3.0 * t_flat
    # Absolute tolerance far below the smallest (second-order) deflection, so the
    # relative tolerance governs every component that does not vanish.
    length = np.linalg.norm(v0) * t_flat + g * t_flat**2
    small = 1e-16 * length * max(omega * t_flat, 1e-30) ** 2
    atol = np.array([small] * 3 + [small / t_flat] * 3)
    sol = solve_ivp(rhs, (0.0, t_end), np.zeros(6), method="DOP853", rtol=RTOL, atol=atol, dense_output=True)
    assert sol.success, sol.message

    def height(delta):  # z(t_flat + δ), the flat part written exactly around t_flat
        return -descent * delta - 0.5 * g * delta * delta + sol.sol(t_flat + delta)[2]

    lo, hi = -0.9 * t_flat if r0[2] > 0 else v0[2] / g - t_flat, 0.5 * t_flat
    while height(hi) >= 0:  # a fast rotation can delay the landing a lot
        hi *= 1.5
        assert t_flat + hi <= t_end, "no landing within the integrated span"
    delta = brentq(height, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
    d = sol.sol(t_flat + delta)[:3]
    displacement = v0 * delta + d
    displacement[2] = 0.0
    position = r0 + v0 * (t_flat + delta) + d
    position[2] = 0.0
    return Reference(t_flat + delta, position, displacement, sol, t_flat)


def apex(r0, v0, lat_deg, g, omega):
    """Time and position where v_z = 0 (bracketed on the dense output)."""
    ref = integrate(r0, v0, lat_deg, g, omega)
    v0 = np.asarray(v0, float)
    r0 = np.asarray(r0, float)

    def vz(t):
        return v0[2] - g * t + ref.solution.sol(t)[5]

    t_top = brentq(vz, 0.0, ref.time, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
    d = ref.solution.sol(t_top)[:3]
    return t_top, r0 + v0 * t_top - 0.5 * g * np.array([0, 0, 1.0]) * t_top**2 + d


def foucault(x0, Omega, omega_z, times):
    """q̈ + 2iω_z q̇ + Ω²q = 0 with q(0) = x0, q̇(0) = 0, as a real 4-D system."""

    def rhs(t, y):
        x, yy, vx, vy = y
        # q̈ = −2iω_z q̇ − Ω² q ;  −2i ω_z (vx + i vy) = 2ω_z vy − 2iω_z vx
        return [vx, vy, 2 * omega_z * vy - Omega**2 * x, -2 * omega_z * vx - Omega**2 * yy]

    sol = solve_ivp(rhs, (0, float(np.max(times))), [x0, 0, 0, 0], method="DOP853", rtol=RTOL, atol=1e-14 * x0,
                    t_eval=times)
    return sol.y[0], sol.y[1]
