"""Independent reference for the spherical-Earth model (docs/physics.md, model 3).

Written from docs/physics.md's definitions only; nothing here uses ``rotframe.core``.

- The site: GM and the geocentric latitude ψ solve tan λ = tan ψ · g₀/(g₀ − k),
  g² = (g₀ − k)² cos²ψ + g₀² sin²ψ (g₀ = GM/R², k = ω²R), here with mpmath at
  40 digits (so the only rounding is the final conversion to float).
- The motion: DOP853 (scipy.integrate.solve_ivp) of the local-frame equation

      r̈ = −g ẑ + [a⃗(R⃗c + r) − a⃗(R⃗c)] − ω⃗ × (ω⃗ × r) − 2 ω⃗ × ṙ,

  integrating the deviation d = r − (r₀ + v₀t − ½gẑt²) from the flat parabola,
  so each component (a nanometre southward next to a 100 m drop) is controlled
  to its own relative precision. The bracket is evaluated as
  −(GM/R³)[r q + R⃗c (q − 1)], q = (R/|d|)³, q − 1 = expm1(−1.5 log1p(u)).
- The ground: the level surface Φ(R⃗c + r) = Φ(R⃗c), Φ(d) = −GM/|d| − ½ω²|n̂ × d|²;
  the landing is the first event of (Φ(R⃗c + r) − Φ(R⃗c))/g crossing zero downward,
  the apex the first event of v_z crossing zero downward.
- ``gradient=False`` drops the bracket and takes the plane z = 0 as the ground:
  the uniform model (docs/physics.md, model 2), for its first-landing tests.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

RTOL = 1e-12


@dataclass
class Earth:
    g: float
    omega: float
    radius: float
    gm: float
    eps: float  # plumb line minus geocentric latitude, rad
    n_hat: np.ndarray  # rotation axis in the local frame
    r_c: np.ndarray  # centre-to-F vector in the local frame


def earth(lat_deg, g, omega, radius):
    """The site's Earth: GM and ε = λ − ψ from (λ, g, R, ω), at 40 digits."""
    with mpmath.workdps(40):
        lam = mpmath.radians(mpmath.mpf(lat_deg))
        g_, k = mpmath.mpf(g), mpmath.mpf(omega) ** 2 * mpmath.mpf(radius)
        if abs(lat_deg) == 90:
            psi, g0 = lam, g_
        elif lat_deg == 0:
            psi, g0 = mpmath.mpf(0), g_ + k
        else:
            # g cos λ = (g₀ − k) cos ψ and g sin λ = g₀ sin ψ (the two components of g⃗_eff):
            # (g|cos λ|/(g₀ − k))² + (g sin λ/g₀)² = 1, decreasing in g₀ on (k + g|cos λ|, g + k),
            # so one root there, solved on that bracket. (Two unknowns from g₀ ≈ g + k cos²λ
            # converged to the other solution, g₀ < k, on a planet near break-up: at k/g₀ ≈ 0.8
            # and 60°, ψ = 112° instead of 18°.)
            gc, gs = g_ * abs(mpmath.cos(lam)), g_ * mpmath.sin(lam)
            g0 = mpmath.findroot(lambda x: (gc / (x - k)) ** 2 + (gs / x) ** 2 - 1, (k + gc, g_ + k),
                                 solver="anderson")
            psi = mpmath.atan2(gs / g0, g_ * mpmath.cos(lam) / (g0 - k))
        eps = float(lam - psi)
        gm = float(g0 * mpmath.mpf(radius) ** 2)
    c = 0.0 if abs(lat_deg) == 90 else math.cos(math.radians(lat_deg))
    s = math.sin(math.radians(lat_deg))
    n_hat = np.array([-c, 0.0, s])
    r_c = radius * np.array([math.sin(eps), 0.0, math.cos(eps)])
    return Earth(g, omega, radius, gm, eps, n_hat, r_c)


def gravity_difference(e: Earth, r):
    """a⃗(R⃗c + r) − a⃗(R⃗c) without cancellation."""
    radius = e.radius
    u = (2 * e.r_c @ r + r @ r) / radius**2
    qm1 = math.expm1(-1.5 * math.log1p(u))
    return -(e.gm / radius**3) * (r * (1 + qm1) + e.r_c * qm1)


def level_height(e: Earth, r):
    """(Φ(R⃗c + r) − Φ(R⃗c))/g."""
    radius = e.radius
    u = (2 * e.r_c @ r + r @ r) / radius**2
    grav = -(e.gm / radius) * math.expm1(-0.5 * math.log1p(u))
    n_rc, n_r = np.cross(e.n_hat, e.r_c), np.cross(e.n_hat, r)
    cent = -0.5 * e.omega**2 * (2 * n_rc @ n_r + n_r @ n_r)
    return (grav + cent) / e.g


@dataclass
class Event:
    time: float
    position: np.ndarray
    velocity: np.ndarray


@dataclass
class Flight:
    landing: Event | None
    apex: Event | None
    earth: Earth
    solution: object  # dense output of the deviation from the flat parabola
    r0: np.ndarray
    v0: np.ndarray

    def position(self, t):
        g = self.earth.g
        return self.r0 + self.v0 * t - 0.5 * g * np.array([0.0, 0.0, 1.0]) * t * t + self.solution.sol(t)[:3]


def fly(r0, v0, lat_deg, g, omega, radius=6.371e6, gradient=True, t_max=None, max_step=np.inf):
    """Integrate until the first landing (and record the first apex before it)."""
    r0, v0 = np.asarray(r0, float), np.asarray(v0, float)
    if gradient:
        e = earth(lat_deg, g, omega, radius)
    else:  # the uniform model needs the rotation axis only
        c = 0.0 if abs(lat_deg) == 90 else math.cos(math.radians(lat_deg))
        e = Earth(g, omega, radius, float("nan"), 0.0, np.array([-c, 0.0, math.sin(math.radians(lat_deg))]), None)
    w = omega * e.n_hat
    zhat = np.array([0.0, 0.0, 1.0])

    def flat(t):
        return r0 + v0 * t - 0.5 * g * zhat * t * t, v0 - g * zhat * t

    def rhs(t, y):
        rf, vf = flat(t)
        r, v = rf + y[:3], vf + y[3:]
        acc = -2 * np.cross(w, v) - np.cross(w, np.cross(w, r))
        if gradient:
            acc = acc + gravity_difference(e, r)
        return np.concatenate([y[3:], acc])

    def state(sol, t):
        y = sol(t)
        rf, vf = flat(t)
        return rf + y[:3], vf + y[3:]

    def ground(t, y):
        r = flat(t)[0] + y[:3]
        return level_height(e, r) if gradient else r[2]

    def top(t, y):
        return flat(t)[1][2] + y[5]

    ground.terminal, ground.direction = True, -1
    top.terminal, top.direction = False, -1
    descent = math.sqrt(v0[2] ** 2 + 2 * g * max(r0[2], 0.0))
    t_flat = (v0[2] + descent) / g
    if t_max is None:
        t_max = 50 * t_flat
    # Absolute tolerance far below the smallest deflection: each component is
    # then held to the relative tolerance.
    scale = np.linalg.norm(v0) * t_flat + g * t_flat**2 + np.linalg.norm(r0)
    atol = np.array([1e-30 * scale] * 3 + [1e-30 * scale / t_flat] * 3)
    sol = solve_ivp(rhs, (0.0, t_max), np.zeros(6), method="DOP853", rtol=RTOL, atol=atol, dense_output=True,
                    events=[ground, top], max_step=max_step)
    assert sol.status >= 0, sol.message

    def refine(fun, t_event):
        # Polish the event time on the dense output over the step that contains it.
        ts = sol.t
        j = np.searchsorted(ts, t_event)
        lo, hi = ts[max(j - 1, 0)], ts[min(j, len(ts) - 1)]
        f = lambda t: fun(t, sol.sol(t))  # noqa: E731
        if f(lo) * f(hi) < 0:
            return brentq(f, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
        return t_event

    landing = apex = None
    if sol.t_events[0].size:
        t = refine(ground, sol.t_events[0][0])
        landing = Event(t, *state(sol.sol, t))
    if sol.t_events[1].size:
        t = refine(top, sol.t_events[1][0])
        if landing is None or t <= landing.time:
            apex = Event(t, *state(sol.sol, t))
    return Flight(landing, apex, e, sol, r0, v0)


def launch_velocity(speed, elevation_deg, azimuth_deg):
    el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
    return np.array([-speed * math.cos(el) * math.cos(az), speed * math.cos(el) * math.sin(az),
                     speed * math.sin(el)])
