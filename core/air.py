"""Flight through the air on the rotating spherical Earth (docs/physics.md, model 4).

Model 3 (site frame F: x south, y east, z up along F's plumb line; point-mass
gravity GM/r²; the level ground through F) plus drag:

    r̈ = −g ẑ + [a⃗(R⃗c + r) − a⃗(R⃗c)] − ω⃗ × (ω⃗ × r) − 2 ω⃗ × ṙ − D |u| u,   u = ṙ − w

with w the wind (constant in F's frame: the air turns with the Earth) and D
the body's drag factor at the body's altitude h = h_site + (|R⃗c + r| − R):

- a sphere (SPHERE): D = ρ C_D(Re) π d²/(8m), Re = ρ|u|d/μ, Morrison's C_D;
- a constant coefficient (CONSTANT_CD): D = ρ C π d²/(8m);
- a bullet or shell (G1, G7): D = ρ π C_G(Mach)/(8 BC), BC in kg/m².

Method. An embedded Runge–Kutta pair of order 5(4) (Dormand & Prince, J. Comp.
Appl. Math. 6, 19 (1980)), NumPy only, vectorized over the cases with a step
size per case. The state is the position and velocity relative to F (no
geocentric coordinate: a 1 m drop's nanometre south deflection keeps its
relative precision). The flights of one case (rotating; without rotation; the
budget's two, each with one component of ω in the Coriolis term) are advanced
together with the SAME steps, the step chosen for the worst of them, so the
differences between them (the deflections, the change of range) keep the
precision of each. The landing is the first crossing of the level ground:
found in the step where the height changes sign, by root-finding on the
quintic Hermite interpolant of the positions (positions, velocities and
accelerations at both ends: the dense output), then re-stepped exactly to that
instant by the same Runge–Kutta formula and corrected by one Newton step.

Results are NaN where a case did not land: status ABOVE_CEILING (it rose above
ISA's 32 km ceiling, or the site is above it) or NOT_LANDED (the step budget
ran out).
"""

from __future__ import annotations

import math
from bisect import bisect_right
from collections import namedtuple

from ._backend import InvalidInput, ScalarMath
# At module level, not in the functions: the derivatives run thousands of times a flight, and
# an import statement there cost a single shot a quarter of its time.
from .atmosphere import (_BASES, _LAPSE, _R_SPECIFIC, CEILING_M, HYDROSTATIC_K_M, Profile, check_site, sound_speed,
                         viscosity)
from .constants import EARTH_MEAN_RADIUS_M, EARTH_ROTATION_RATE_RAD_S, STANDARD_GRAVITY_M_S2
from .drag import G1_TABLE, G7_TABLE, morrison_cd_times_speed

__all__ = ["SPHERE", "CONSTANT_CD", "G1", "G7", "LANDED", "NOT_LANDED", "ABOVE_CEILING", "OUT_OF_REACH", "Body",
           "Air", "sphere_body", "DropInAir", "LaunchInAir", "AirTrajectory", "drop_in_air", "launch_in_air",
           "elevation_for_distance", "trajectory_in_air", "terminal_speed"]

#: Drag laws (a per-case code; arrays allowed).
SPHERE, CONSTANT_CD, G1, G7 = 1, 2, 3, 4
_LAWS = (SPHERE, CONSTANT_CD, G1, G7)

#: Status codes. LANDED = 0 as in :mod:`.sphere`; NOT_LANDED: no landing within
#: the step budget; ABOVE_CEILING: above ISA's 32 km (the model's air ends);
#: OUT_OF_REACH: no elevation lands at the asked distance.
LANDED = 0
NOT_LANDED = 2
ABOVE_CEILING = 4
OUT_OF_REACH = 5

_NAN = float("nan")

#: Work bound: accepted plus rejected steps per case.
MAX_STEPS = 20000
#: Relative tolerance of the step control. With the steps ended at the drag
#: tables' knots (only C¹ there) the results reach ~1e-11 relative (tests:
#: 1e-6 on deflections, 1e-9 of the range on changes of range, against DOP853).
RTOL = 1e-10


class Body(namedtuple("Body", ["drag_law", "diameter_m", "mass_kg", "cd", "bc_kg_m2"],
                      defaults=(_NAN, _NAN, _NAN, _NAN))):
    """What flies. ``drag_law``: SPHERE (diameter, mass), CONSTANT_CD (diameter,
    mass, cd) or G1/G7 (bc_kg_m2); fields a law does not use are NaN. Every
    field a float or an array (per case)."""

    __slots__ = ()


class Air(namedtuple("Air", ["altitude_m", "temperature_K", "pressure_Pa", "wind_speed_m_s", "wind_from_deg"],
                     defaults=(0.0, _NAN, _NAN, 0.0, 0.0))):
    """The site's air: ``altitude_m`` above sea level; ``temperature_K`` and
    ``pressure_Pa`` at the site (NaN: ISA's at that altitude); a uniform
    horizontal wind of ``wind_speed_m_s`` blowing FROM ``wind_from_deg``
    (meteorological: degrees clockwise from north)."""

    __slots__ = ()


def sphere_body(diameter_m, mass_kg=None, density_kg_m3=None) -> Body:
    """A sphere of the given diameter and mass, or of a material's density."""
    if mass_kg is None:
        if density_kg_m3 is None:
            raise InvalidInput("mass_kg", None, "given, or a density")
        import numpy

        d = numpy.asarray(diameter_m, dtype=float)
        mass_kg = math.pi / 6.0 * d ** 3 * numpy.asarray(density_kg_m3, dtype=float)
        if mass_kg.ndim == 0:
            mass_kg = float(mass_kg)
    return Body(SPHERE, diameter_m, mass_kg)


class DropInAir(namedtuple("DropInAir", ["east_air_m", "south_air_m", "fall_time_air_s", "impact_speed_air_m_s",
                                         "status", "max_reynolds", "max_mach", "top_altitude_m",
                                         "terminal_fraction"])):
    """A body released at rest from ``height_m`` on F's plumb line: its landing
    point (east, south, m) from the foot of that plumb line, the fall time (s),
    the impact speed (m/s, against the ground), status (LANDED, ...), the
    largest Reynolds and Mach numbers met (against the air), the highest
    altitude above sea level (m), and impact speed / terminal speed at the
    ground (near 1: the body reached its terminal speed)."""

    __slots__ = ()


class LaunchInAir(namedtuple("LaunchInAir", [
        "right_air_m", "downrange_air_m", "range_air_m", "flight_time_air_s", "east_air_m", "south_air_m",
        "impact_speed_air_m_s", "apex_air_m", "right_air_vertical_rotation_m", "right_air_horizontal_rotation_m",
        "downrange_air_vertical_rotation_m", "downrange_air_horizontal_rotation_m", "status", "max_reynolds",
        "max_mach", "top_altitude_m"])):
    """A launch from F (speed, elevation, azimuth in F's frame).

    right_air_m / downrange_air_m: the rotation's lateral deflection (+ right of
    the track) and change of range, against the same flight in the same air
    without rotation (ω = 0, GM = gR²); range_air_m: that flight's landing
    distance along the azimuth; flight_time_air_s, east/south_air_m (landing
    point in F's horizontal plane), impact_speed_air_m_s: the rotating flight;
    apex_air_m: its greatest height above the level ground. The budget
    (``*_vertical_rotation_m``: only ω sin λ in the Coriolis term;
    ``*_horizontal_rotation_m``: only ω cos λ; no centrifugal term, GM = gR²),
    each minus the flight without rotation: the two add up to the total to
    first order in ω. NaN (budget fields) when ``budget=False``.
    """

    __slots__ = ()


class AirTrajectory(namedtuple("AirTrajectory", ["t_s", "position_m", "t_no_rotation_s", "position_no_rotation_m",
                                                 "status"])):
    """Sampled paths of one case, each from its start to its landing: times
    (s, shape (n,)) and positions (m, shape (3, n): south, east, up in F's
    frame) of the rotating flight and of the flight without rotation."""

    __slots__ = ()


# ---------------------------------------------------------------------------
# Dormand–Prince 5(4) (the 7-stage FSAL pair)

_C = (0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0)
_A = (
    (),
    (1 / 5,),
    (3 / 40, 9 / 40),
    (44 / 45, -56 / 15, 32 / 9),
    (19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729),
    (9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656),
    (35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84),
)
_B = _A[6] + (0.0,)
#: b − b̂ (fifth- minus fourth-order weights): the error estimate.
_E = (71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40)


# ---------------------------------------------------------------------------
# Flights

_ROT, _NOROT, _VERT, _HORIZ = 0, 1, 2, 3


class _Setup:
    """Per (flight, case) constants, every one an array of shape (F, n)."""

    def take(self, sel):
        new = object.__new__(_Setup)
        for name, value in self.__dict__.items():
            if name in ("law", "table", "np", "kinds"):
                new.__dict__[name] = value
            elif name == "atm":
                new.atm = value.take(sel)
            else:
                new.__dict__[name] = value[sel]
        return new


class _Atm:
    """The profile's constants as arrays of the flights' shape (see
    :class:`rotframe.core.atmosphere.Profile`)."""

    def __init__(self, profile, shape, np):
        self.offset = np.broadcast_to(profile.offset, shape).copy()
        self.t0, self.t1, self.t2 = (np.broadcast_to(t, shape).copy() for t in profile.t_base)
        self.g1 = np.broadcast_to(profile.g_base[1], shape).copy()
        self.g2 = np.broadcast_to(profile.g_base[2], shape).copy()
        self.log_p0 = np.broadcast_to(profile.log_p0, shape).copy()

    def take(self, sel):
        new = object.__new__(_Atm)
        for name, value in self.__dict__.items():
            new.__dict__[name] = value[sel]
        return new


def _broadcast_inputs(np, values):
    arrays = [np.asarray(v, dtype=float) for v in values]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    return shape, [np.broadcast_to(a, shape).ravel() for a in arrays]


def _check(np, name, value, ok, accepted, shape):
    ok = np.asarray(ok)
    if bool(ok.all()):
        return
    bad = int(np.argmax(~ok.ravel()))
    index = np.unravel_index(bad, shape) if shape else None
    shown = float(np.asarray(value).ravel()[bad]) if np.ndim(value) else float(value)
    raise InvalidInput(name, shown, accepted, None if index is None else tuple(int(i) for i in index))


def _check_body_air(np, shape, law, d, m, cd, bc, alt, temp, pres, wind, wind_from):
    known = np.isin(law, _LAWS)
    _check(np, "drag_law", law, known, "SPHERE (1), CONSTANT_CD (2), G1 (3) or G7 (4)", shape)
    needs_dm = (law == SPHERE) | (law == CONSTANT_CD)
    _check(np, "diameter_m", d, ~needs_dm | ((d > 0) & (d < 1e3)), "a diameter > 0 m (below 1000 m)", shape)
    _check(np, "mass_kg", m, ~needs_dm | ((m > 0) & np.isfinite(m)), "a mass > 0 kg", shape)
    _check(np, "cd", cd, (law != CONSTANT_CD) | ((cd > 0) & (cd < 1e3)), "a drag coefficient > 0 (below 1000)", shape)
    is_g = (law == G1) | (law == G7)
    _check(np, "bc_kg_m2", bc, ~is_g | ((bc > 0) & (bc < 1e7)), "a ballistic coefficient > 0 kg/m²", shape)
    _check(np, "wind_speed_m_s", wind, (wind >= 0) & (wind < 1e3), "a wind speed >= 0 m/s (below 1000 m/s)", shape)
    _check(np, "wind_from_deg", wind_from, np.isfinite(wind_from), "a finite azimuth in degrees", shape)
    try:
        check_site(np, alt, temp, pres)
    except InvalidInput as err:
        if err.index is not None and shape:
            err.index = tuple(int(i) for i in np.unravel_index(err.index[0], shape))
        raise


class _Problem:
    """A set of cases (1-D arrays of length n) and their flights."""

    def __init__(self, np, lat, g, w, radius, r0, v0, law, d, m, cd, bc, alt, temp, pres, wind, wind_from,
                 kinds, shape):
        from . import sphere
        from .frame import latitude_sincos

        self.np = np
        n = lat.size
        self.n = n
        self.kinds = kinds
        f = len(kinds)
        fs = (f, n)
        s, c = latitude_sincos(np, lat)
        try:
            site = sphere.site(lat, g, w, radius)
        except InvalidInput as err:
            if err.index is not None and shape:
                err.index = tuple(int(i) for i in np.unravel_index(err.index[0], shape))
            raise
        eps = site.tilt_rad
        full = lambda v: np.broadcast_to(v, fs).copy()  # noqa: E731
        rows = lambda per_kind: np.stack([np.broadcast_to(per_kind(k), (n,)) for k in kinds])  # noqa: E731
        st = _Setup()
        st.kinds = kinds
        st.R = full(radius)
        st.g = full(g)
        st.g0 = rows(lambda k: site.g0_m_s2 if k == _ROT else g)
        st.sin_e = rows(lambda k: np.sin(eps) if k == _ROT else 0.0 * g)
        st.cos_e = rows(lambda k: np.cos(eps) if k == _ROT else 1.0 + 0.0 * g)
        st.s, st.c = full(s), full(c)
        st.wf2 = rows(lambda k: w * w if k == _ROT else 0.0 * w)
        st.ox = rows(lambda k: -w * c if k in (_ROT, _HORIZ) else 0.0 * w)
        st.oz = rows(lambda k: w * s if k in (_ROT, _VERT) else 0.0 * w)
        sin_w, cos_w = np.sin(np.radians(wind_from)), np.cos(np.radians(wind_from))
        # Blowing FROM azimuth A: toward −(−cos A, sin A) = (cos A, −sin A) in (south, east).
        st.wx, st.wy = full(wind * cos_w), full(-wind * sin_w)
        st.h_site = full(alt)
        ceiling = alt > CEILING_M
        profile = Profile(np, np.minimum(alt, CEILING_M), temp, pres)
        st.atm = _Atm(profile, fs, np)
        st.law = law
        if law in (SPHERE, CONSTANT_CD):
            area = np.pi * d * d / (8.0 * m)
            st.k = full(area * (cd if law == CONSTANT_CD else 1.0))
            st.d = full(d)
        else:
            st.k = full(np.pi / (8.0 * bc))
            st.d = full(0.0 * bc)
            st.table = G1_TABLE if law == G1 else G7_TABLE
        self.setup = st
        self.r0 = tuple(full(v) for v in r0)
        self.v0 = tuple(full(v) for v in v0)
        self.ceiling = ceiling

    def take(self, index):
        """The problem of the cases ``index`` only."""
        new = object.__new__(_Problem)
        new.__dict__.update(self.__dict__)
        new.n = index.size
        new.setup = self.setup.take((slice(None), index))
        new.r0 = tuple(v[:, index] for v in self.r0)
        new.v0 = tuple(v[:, index] for v in self.v0)
        new.ceiling = self.ceiling[index]
        return new

    # -- physics -----------------------------------------------------------

    def rhs(self, st, y, aux=False, out=None):
        """dy/dt for y = (x, y, z, vx, vy, vz) stacked on axis 0 (into
        ``out`` when given)."""
        ax, ay, az, alt, re_, mach = _accel(self.np, st, *y)
        if out is None:
            out = self.np.empty_like(y)
        out[:3] = y[3:]
        out[3], out[4], out[5] = ax, ay, az
        if aux:
            return out, (alt, re_, mach)
        return out

    def height(self, st, r):
        return _height(self.np, st, *r)

    def height_rate(self, st, r, v):
        return _height_rate(self.np, st, *r, *v)


# ---------------------------------------------------------------------------
# The physics, one formula for NumPy arrays (a sweep) and for floats (one case)

def _gravity(xp, st, x, y, z):
    """∇Φ at r, the gradient of the potential of gravity and the centrifugal force (minus
    their acceleration), in F's frame, written as differences from the site so a small r
    keeps its precision; and the body's height above the site's sphere, |R⃗c + r| − R."""
    radius = st.R
    rr = x * x + y * y + z * z
    rd = st.sin_e * x + st.cos_e * z
    u = (2.0 * rd + rr / radius) / radius
    sq = xp.sqrt(1.0 + u)
    sm1 = u / (1.0 + sq)
    q = 1.0 / (sq * sq * sq)
    qm1 = -sm1 * (sq * sq + sq + 1.0) * q
    gq = st.g0 / radius * q
    nr = -st.c * x + st.s * z
    gx = gq * x + st.g0 * qm1 * st.sin_e - st.wf2 * (x + st.c * nr)
    gy = gq * y - st.wf2 * y
    gz = st.g + gq * z + st.g0 * qm1 * st.cos_e - st.wf2 * (z - st.s * nr)
    return gx, gy, gz, radius * sm1


def _accel(xp, st, x, yy, z, vx, vy, vz):
    """The acceleration, and the altitude, Reynolds and Mach numbers there."""
    gx, gy, gz, above = _gravity(xp, st, x, yy, z)
    ax = -gx + 2.0 * st.oz * vy
    ay = -gy - 2.0 * (st.oz * vx - st.ox * vz)
    az = -gz - 2.0 * st.ox * vy
    ux, uy = vx - st.wx, vy - st.wy
    speed = xp.sqrt(ux * ux + uy * uy + vz * vz)
    alt = st.h_site + above
    law = st.law
    need_mu = law in (SPHERE, CONSTANT_CD)
    _temp, rho, mu, a_sound = _air_state(xp, st.atm, alt, need_mu)
    if law == SPHERE:
        dd = st.k * rho * morrison_cd_times_speed(xp, speed, mu / (rho * st.d))
    elif law == CONSTANT_CD:
        dd = st.k * rho * speed
    else:
        dd = st.k * rho * st.table(xp, speed / a_sound) * speed
    mach = speed / a_sound
    if law == CONSTANT_CD or law == SPHERE:
        re_ = rho * speed * st.d / mu
    else:
        re_ = 0.0 if xp is ScalarMath else None  # no Reynolds number for a drag table
    return ax - dd * ux, ay - dd * uy, az - dd * vz, alt, re_, mach


def _air_state(xp, atm, h, need_mu=True):
    """(T, ρ, μ, a) at altitude h (the third layer continued above 32 km: the
    caller stops a case there); μ is None unless ``need_mu``."""
    if xp is ScalarMath:
        if h < _BASES[1]:
            temp = atm.t0 + _LAPSE[0] * h
            g = math.log(temp / atm.t0) / _LAPSE[0]
        elif h < _BASES[2]:
            temp = atm.t1
            g = atm.g1 + (h - _BASES[1]) / atm.t1
        else:
            temp = atm.t2 + _LAPSE[2] * (h - _BASES[2])
            g = atm.g2 + math.log(temp / atm.t2) / _LAPSE[2]
        p = math.exp(atm.log_p0 - HYDROSTATIC_K_M * g)
    elif float(h.max()) < _BASES[1]:
        # Every point in the troposphere (a rifle's whole flight): the first
        # layer's terms alone, the same numbers as the general sum below (whose
        # other terms are then exactly zero) for half its operations.
        temp = atm.t0 + _LAPSE[0] * h
        p = xp.exp(atm.log_p0 - HYDROSTATIC_K_M * (xp.log(temp / atm.t0) / _LAPSE[0]))
    else:
        low = xp.minimum(h, _BASES[1])
        mid = xp.clip(h, _BASES[1], _BASES[2])
        high = xp.maximum(h, _BASES[2])
        temp0 = atm.t0 + _LAPSE[0] * low
        temp2 = atm.t2 + _LAPSE[2] * (high - _BASES[2])
        # G(h) = ∫₀ʰ dh/T: each layer's share, summed (zero beyond a layer's span).
        g = (xp.log(temp0 / atm.t0) / _LAPSE[0] + (mid - _BASES[1]) / atm.t1
             + xp.log(temp2 / atm.t2) / _LAPSE[2])
        temp = xp.where(h < _BASES[1], temp0, xp.where(h < _BASES[2], atm.t1, temp2))
        p = xp.exp(atm.log_p0 - HYDROSTATIC_K_M * g)
    rho = p / (_R_SPECIFIC * temp)
    return temp, rho, viscosity(xp, temp) if need_mu else None, sound_speed(xp, temp)


def _height(xp, st, x, y, z):
    """ζ: height above the flight's level ground, (Φ − Φ_F)/g."""
    radius = st.R
    rr = x * x + y * y + z * z
    rd = st.sin_e * x + st.cos_e * z
    u = (2.0 * rd + rr / radius) / radius
    sq = xp.sqrt(1.0 + u)
    sm1 = u / (1.0 + sq)
    nr = -st.c * x + st.s * z
    kr2 = rr - nr * nr
    rest = st.g0 * (0.5 * rr / radius - radius * u * sm1 * (sq + 2.0) / (2.0 * sq * (1.0 + sq))) - 0.5 * st.wf2 * kr2
    return z + rest / st.g


def _height_rate(xp, st, x, y, z, vx, vy, vz):
    """dζ/dt = ∇Φ·v/g."""
    gx, gy, gz, _above = _gravity(xp, st, x, y, z)
    return (gx * vx + gy * vy + gz * vz) / st.g


def _altitude(xp, st, x, y, z):
    """The body's altitude above sea level, h_site + |R⃗c + r| − R (as :func:`_accel`)."""
    radius = st.R
    u = (2.0 * (st.sin_e * x + st.cos_e * z) + (x * x + y * y + z * z) / radius) / radius
    return st.h_site + radius * (u / (1.0 + xp.sqrt(1.0 + u)))


def _level_height(xp, st, x, y, z):
    """The height above the level ground in metres: the distance down the line of force to
    the level surface through F (ζ = (Φ − Φ_F)/g is lower by about ζ²/R: 7 m at 6.7 km)."""
    def grad(px, py, pz):  # ∇Φ, from dζ/dt = ∇Φ·v/g
        return [st.g * _height_rate(xp, st, px, py, pz, *e) for e in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0),
                                                                        (0.0, 0.0, 1.0))]

    gx, gy, gz = grad(x, y, z)
    norm = xp.sqrt(gx * gx + gy * gy + gz * gz)
    nx, ny, nz = gx / norm, gy / norm, gz / norm
    height = _height(xp, st, x, y, z)
    slope = st.g / norm
    for _ in range(5):  # each turn shrinks the error by about 2 height/R (|∇Φ| taken at the point)
        height = height + _height(xp, st, x - height * nx, y - height * ny, z - height * nz) * slope
    return height


def _climbing(sin_e, cos_e, radius, y):
    """> 0 while the distance from the Earth's centre grows ((R⃗c + r)·v / R)."""
    return sin_e * y[3] + cos_e * y[5] + (y[0] * y[3] + y[1] * y[4] + y[2] * y[5]) / radius


def _step(problem, st, y, f0, h):
    """One Dormand–Prince step of size h (shape (n,) or (F, n)) from y with
    f0 = f(y): (y_new, f_new, error estimate, aux at y_new).

    The stages live in one array (7, 6, F, n): each stage's increment and the
    error estimate are one matrix-vector product over the stages (BLAS), with
    no temporaries per coefficient."""
    np = problem.np
    rows, e_row = _STAGE_ROWS or _stage_rows()
    hb = h if np.ndim(h) == 2 else h[None, :]
    shape = y.shape
    ks = np.empty((7, *shape))
    ks[0] = f0
    flat = ks.reshape(7, -1)
    for i in range(1, 7):
        yi = (rows[i] @ flat[:i]).reshape(shape)
        yi *= hb
        yi += y
        if i == 6:
            _out, aux = problem.rhs(st, yi, aux=True, out=ks[6])
            y_new = yi  # the 7th stage's point is the fifth-order solution (FSAL)
        else:
            problem.rhs(st, yi, out=ks[i])
    err = (e_row @ flat).reshape(shape)
    err *= hb
    return y_new, ks[6], err, aux


_STAGE_ROWS = None


def _stage_rows():
    """The tableau's rows and error weights as NumPy arrays (made on first use:
    the scalar path never imports NumPy)."""
    import numpy

    global _STAGE_ROWS
    _STAGE_ROWS = ([numpy.asarray(row, dtype=float) for row in _A], numpy.asarray(_E, dtype=float))
    return _STAGE_ROWS


def _hermite(np, theta, h, y0, f0, y1, f1):
    """Quintic Hermite position at θ ∈ [0, 1] of a step of size h, from the
    positions, velocities (y[3:]) and accelerations (f[3:]) at both ends."""
    t = theta
    t2 = t * t
    t3 = t2 * t
    t4 = t3 * t
    t5 = t4 * t
    h00 = 1 - 10 * t3 + 15 * t4 - 6 * t5
    h10 = t - 6 * t3 + 8 * t4 - 3 * t5
    h20 = 0.5 * t2 - 1.5 * t3 + 1.5 * t4 - 0.5 * t5
    h01 = 10 * t3 - 15 * t4 + 6 * t5
    h11 = -4 * t3 + 7 * t4 - 3 * t5
    h21 = 0.5 * t3 - t4 + 0.5 * t5
    hh = h * h
    return tuple(h00 * y0[i] + h10 * h * y0[3 + i] + h20 * hh * f0[3 + i] + h01 * y1[i] + h11 * h * y1[3 + i]
                 + h21 * hh * f1[3 + i] for i in range(3))


def _run(problem, max_steps=None, record=False, apex=False, rtol=None):
    """Integrate every case until each of its flights has landed.

    Returns per (flight, case): landing time, landing state (6,), status per
    case, and per case the rotating flight's max altitude, Reynolds, Mach and
    apex height."""
    np = problem.np
    rtol = RTOL if rtol is None else rtol
    max_steps = MAX_STEPS if max_steps is None else max_steps
    st_all = problem.setup
    f, n = len(problem.kinds), problem.n
    y = np.stack((*problem.r0, *problem.v0))  # (6, F, n)
    t = np.zeros(n)
    # Scales: a length and a speed of each case (for the error norm's floor).
    speed0 = np.sqrt(sum(v[0] ** 2 for v in problem.v0))
    z0 = np.abs(problem.r0[2][0])
    g = st_all.g[0]
    length = np.maximum(np.maximum(z0, speed0 * speed0 / g), 1e-3)
    vscale = np.maximum(np.maximum(speed0, np.sqrt(2.0 * g * z0)), 1e-3)
    t_scale = np.maximum(np.sqrt(2.0 * length / g), 2.0 * speed0 / g)
    h = 1e-3 * t_scale
    f_y = problem.rhs(st_all, y)
    zeta = problem.height(st_all, y[:3])
    landed = np.zeros((f, n), dtype=bool)
    t_land = np.full((f, n), np.nan)
    y_land = np.full((6, f, n), np.nan)
    status = np.full(n, LANDED, dtype=np.int8)
    status[problem.ceiling] = ABOVE_CEILING
    done = problem.ceiling.copy()
    steps = np.zeros(n, dtype=np.int64)
    top_alt = st_all.h_site[0] + np.zeros(n)
    max_re = np.zeros(n)
    max_mach = np.zeros(n)
    apex_h = np.maximum(zeta[0], 0.0)
    apex_found = np.zeros(n, dtype=bool)
    rate = problem.height_rate(st_all, y[:3], y[3:]) if apex else None

    records = [(t.copy(), y.copy(), f_y.copy())] if record else None
    # The steps holding each flight's landing and each case's apex (y0, f0, y1, f1, h).
    land_step = [np.zeros((6, f, n)) for _ in range(4)] + [np.zeros((f, n))]
    apex_step = [np.zeros((6, n)) for _ in range(4)] + [np.zeros(n)]
    # The steps holding each flight's highest altitude, and whether it was seen.
    alt_step = [np.zeros((6, f, n)) for _ in range(4)] + [np.zeros((f, n))]
    alt_found = np.zeros((f, n), dtype=bool)
    active = np.flatnonzero(~done)
    st = st_all.take((slice(None), active))
    ya, fa, za, ta, ha = y[:, :, active], f_y[:, :, active], zeta[:, active], t[active], h[active]
    rate_a = rate[:, active] if apex else None
    up_a = _climbing(st.sin_e, st.cos_e, st.R, ya)  # each flight's, at each active case's last step
    knots = np.asarray(st_all.table.mach) if st_all.law in (G1, G7) else None
    if knots is not None:
        mach_prev = problem.rhs(st_all, y, aux=True)[1][2][0]  # the rotating flight's Mach, per case
        mach_rate = np.zeros(n)
    # Finished cases stay in the arrays (frozen: never accepted) until a quarter
    # of them is finished: each compaction copies every per-case array.
    live = np.ones(active.size, dtype=bool)
    while active.size:
        y_new, f_new, err, aux = _step(problem, st, ya, fa, ha)
        steps[active] += live
        # Error norm: the worst flight of each case, positions and velocities.
        sc_r = rtol * (np.maximum(np.sqrt((ya[:3] ** 2).sum(0)), np.sqrt((y_new[:3] ** 2).sum(0)))
                       + 1e-3 * length[active])
        sc_v = rtol * (np.maximum(np.sqrt((ya[3:] ** 2).sum(0)), np.sqrt((y_new[3:] ** 2).sum(0)))
                       + 1e-3 * vscale[active])
        e = np.maximum(np.sqrt((err[:3] ** 2).sum(0)) / sc_r, np.sqrt((err[3:] ** 2).sum(0)) / sc_v).max(0)
        z_new = problem.height(st, y_new[:3])
        # A start on the ground: the first step must leave it (else it is too long).
        bad_first = (ta == 0) & ((z_new <= 0) & (za <= 0) & ~landed[:, active]).any(0)
        ok = (e <= 1.0) & ~bad_first & live
        e_safe = np.where(np.isfinite(e), e, 1e10)
        factor = np.clip(0.9 * np.maximum(e_safe, 1e-12) ** -0.2, 0.2, 5.0)
        factor = np.where(bad_first, 0.1, np.where(ok, factor, np.minimum(factor, 0.9)))
        if knots is not None:
            # As the scalar path: a step across a table knot is retaken to end there.
            frac = _knot_fractions(np, knots, mach_prev[active], aux[2][0])
            retake = ok & (frac > _KNOT_AT_START) & (frac < _KNOT_AT_END)
            ok = ok & ~retake
            factor = np.where(retake, frac * _KNOT_PAST, factor)
        acc = np.flatnonzero(ok)
        if acc.size:
            idx = active[acc]
            h_acc = ha[acc]
            y0, f0, y1, f1 = ya[:, :, acc], fa[:, :, acc], y_new[:, :, acc], f_new[:, :, acc]
            z0_, z1_ = za[:, acc], z_new[:, acc]
            alt, re_, mach = aux
            top_alt[idx] = np.maximum(top_alt[idx], alt[0, acc])
            # The altitude tops out inside a step, not at its ends: keep that step, to refine
            # the peak after the run (else a flight could top the 32 km ceiling unnoticed).
            up1 = _climbing(st.sin_e, st.cos_e, st.R, y_new)[:, acc]
            top = (up_a[:, acc] > 0) & (up1 <= 0) & ~alt_found[:, idx]
            up_a[:, acc] = up1
            if top.any():
                pf, pc = np.nonzero(top)
                cases = idx[pc]
                alt_step[0][:, pf, cases], alt_step[1][:, pf, cases] = y0[:, pf, pc], f0[:, pf, pc]
                alt_step[2][:, pf, cases], alt_step[3][:, pf, cases] = y1[:, pf, pc], f1[:, pf, pc]
                alt_step[4][pf, cases] = h_acc[pc]
                alt_found[pf, cases] = True
            if re_ is not None:
                max_re[idx] = np.maximum(max_re[idx], np.where(np.isfinite(re_[0, acc]), re_[0, acc], 0.0))
            max_mach[idx] = np.maximum(max_mach[idx], mach[0, acc])
            apex_h[idx] = np.where(apex_found[idx], apex_h[idx], np.maximum(apex_h[idx], z1_[0]))
            if apex:
                # The rotating flight's alone, on views of its constants (no copies).
                r1 = problem.height_rate(st.take((slice(0, 1), slice(None))), y_new[:3, 0:1],
                                         y_new[3:, 0:1])[:, acc]
                r0_ = rate_a[:, acc]
                peak = (r0_[0] > 0) & (r1[0] <= 0) & ~apex_found[idx]
                if peak.any():
                    # Kept; the apexes of all cases are refined together after the run.
                    pk = np.flatnonzero(peak)
                    cases = idx[pk]
                    apex_step[0][:, cases], apex_step[1][:, cases] = y0[:, 0, pk], f0[:, 0, pk]
                    apex_step[2][:, cases], apex_step[3][:, cases] = y1[:, 0, pk], f1[:, 0, pk]
                    apex_step[4][cases] = h_acc[pk]
                    apex_found[cases] = True
                rate_a[:, acc] = r1
            # Landings in this step: first crossing of ζ = 0 by a flight not yet landed.
            cross = (z0_ > 0) & (z1_ <= 0) & ~landed[:, idx]
            if cross.any():
                # Kept; the landings of all flights are solved together after the run.
                fi, ci = np.nonzero(cross)
                cases = idx[ci]
                land_step[0][:, fi, cases] = ya[:, fi, acc[ci]]
                land_step[1][:, fi, cases] = fa[:, fi, acc[ci]]
                land_step[2][:, fi, cases] = y_new[:, fi, acc[ci]]
                land_step[3][:, fi, cases] = f_new[:, fi, acc[ci]]
                land_step[4][fi, cases] = ha[acc][ci]
                t_land[fi, cases] = ta[acc][ci]
                landed[fi, cases] = True
            ya[:, :, acc] = y1
            fa[:, :, acc] = f1
            za[:, acc] = z1_
            ta[acc] = ta[acc] + h_acc
            # The air ends at 32 km: such a case is not computed.
            high = (alt[:, acc] > CEILING_M).any(0)
            if high.any():
                status[idx[high]] = ABOVE_CEILING
                done[idx[high]] = True
            if record:
                records.append((ta.copy(), ya.copy(), fa.copy()))
        if knots is not None and acc.size:
            idx_acc = active[acc]
            mach_rate[idx_acc] = (aux[2][0, acc] - mach_prev[idx_acc]) / ha[acc]
            mach_prev[idx_acc] = aux[2][0, acc]
        ha = ha * factor
        if knots is not None and acc.size:
            # Aim the next step at the next knot (Mach's present rate).
            idx_acc = active[acc]
            frac = _knot_fractions(np, knots, mach_prev[idx_acc], mach_prev[idx_acc] + mach_rate[idx_acc] * ha[acc])
            ha[acc] = np.where((frac > 0.01) & (frac < 1.0), ha[acc] * frac * _KNOT_PAST, ha[acc])
        finished = landed[:, active].all(0) | done[active]
        over = steps[active] >= max_steps
        status[active[over & ~finished]] = NOT_LANDED
        keep = ~(finished | over)
        if not keep.all():
            done[active[~keep]] = True
            live = keep
            if 4 * (~keep).sum() >= keep.size:
                kk = np.flatnonzero(keep)
                active = active[kk]
                live = live[kk]
                st = st.take((slice(None), kk))
                ya, fa, za, ta, ha = ya[:, :, kk], fa[:, :, kk], za[:, kk], ta[kk], ha[kk]
                up_a = up_a[:, kk]
                if apex:
                    rate_a = rate_a[:, kk]
    fi, ci = np.nonzero(alt_found & (status == LANDED)[None, :])
    if fi.size:
        peak = np.full((f, n), -np.inf)
        peak[fi, ci] = _peak_in_step(np, st_all.take((fi, ci)), alt_step[4][fi, ci],
                                     *(v[:, fi, ci] for v in alt_step[:4]), _altitude)
        status[(peak > CEILING_M).any(0)] = ABOVE_CEILING
        top_alt = np.maximum(top_alt, peak[0])
    fi, ci = np.nonzero(landed)
    if fi.size:
        sub = st_all.take((fi, ci))
        tl, yl = _land(problem, sub, land_step[4][fi, ci], *(v[:, fi, ci] for v in land_step[:4]))
        t_land[fi, ci] = t_land[fi, ci] + tl
        y_land[:, fi, ci] = yl
    if apex:
        pk = np.flatnonzero(apex_found & (status == LANDED))
        if pk.size:
            apex_h[pk] = _peak_in_step(np, st_all.take((np.zeros_like(pk), pk)), apex_step[4][pk],
                                       *(v[:, pk] for v in apex_step[:4]), _level_height)
    bad = status != LANDED
    t_land[:, bad] = np.nan
    y_land[:, :, bad] = np.nan
    for arr in (top_alt, max_re, max_mach, apex_h):
        arr[bad] = np.nan
    return t_land, y_land, status, top_alt, max_re, max_mach, apex_h, records


class _Scalars:
    """One flight's constants as plain floats (the scalar path)."""


def _flight_scalars(st, f, case):
    one = _Scalars()
    for name, value in st.__dict__.items():
        if name in ("law", "table", "kinds"):
            one.__dict__[name] = value
        elif name == "atm":
            atm = _Scalars()
            for key, arr in value.__dict__.items():
                atm.__dict__[key] = float(arr[f, case])
            one.atm = atm
        else:
            one.__dict__[name] = float(value[f, case])
    return one


def _derivs_scalar(p, y):
    ax, ay, az, alt, re_, mach = _accel(ScalarMath, p, *y)
    return (y[3], y[4], y[5], ax, ay, az), alt, re_, mach


_A21, = _A[1]
_A31, _A32 = _A[2]
_A41, _A42, _A43 = _A[3]
_A51, _A52, _A53, _A54 = _A[4]
_A61, _A62, _A63, _A64, _A65 = _A[5]
_A71, _A72, _A73, _A74, _A75, _A76 = _A[6]
_E1, _E2, _E3, _E4, _E5, _E6, _E7 = _E


def _step_scalar(flights, ys, fs, h):
    """One Dormand–Prince step of every flight of a case (plain floats; the
    stages written out: a generic loop costs twice as much here)."""
    out = []
    d = _derivs_scalar
    for p, y, k1 in zip(flights, ys, fs):
        k2 = d(p, [a + h * _A21 * b for a, b in zip(y, k1)])[0]
        k3 = d(p, [a + h * (_A31 * b + _A32 * c) for a, b, c in zip(y, k1, k2)])[0]
        k4 = d(p, [a + h * (_A41 * b + _A42 * c + _A43 * e) for a, b, c, e in zip(y, k1, k2, k3)])[0]
        k5 = d(p, [a + h * (_A51 * b + _A52 * c + _A53 * e + _A54 * f) for a, b, c, e, f in zip(y, k1, k2, k3, k4)])[0]
        k6 = d(p, [a + h * (_A61 * b + _A62 * c + _A63 * e + _A64 * f + _A65 * g)
                   for a, b, c, e, f, g in zip(y, k1, k2, k3, k4, k5)])[0]
        y1 = [a + h * (_A71 * b + _A73 * e + _A74 * f + _A75 * g + _A76 * q)
              for a, b, e, f, g, q in zip(y, k1, k3, k4, k5, k6)]
        k7, alt, re_, mach = d(p, y1)
        err = [h * (_E1 * b + _E3 * e + _E4 * f + _E5 * g + _E6 * q + _E7 * r)
               for b, e, f, g, q, r in zip(k1, k3, k4, k5, k6, k7)]
        out.append((y1, k7, err, alt, re_, mach))
    return out


def _hermite_scalar(theta, h, y0, f0, y1, f1):
    """:func:`_hermite` for one case's floats (the formula uses no NumPy)."""
    return list(_hermite(None, theta, h, y0, f0, y1, f1))


def _land_scalar(p, h, y0, f0, y1, f1):
    """The scalar path's :func:`_land`."""
    height = lambda r: _height(ScalarMath, p, *r)  # noqa: E731
    lo, hi = 0.0, 1.0
    z_lo, z_hi = height(y0[:3]), height(y1[:3])
    side = 0
    for _ in range(100):
        theta = (lo * z_hi - hi * z_lo) / (z_hi - z_lo) if z_hi != z_lo else 0.5 * (lo + hi)
        theta = min(max(theta, lo), hi)
        z = height(_hermite_scalar(theta, h, y0, f0, y1, f1))
        if z > 0:
            if side == 1:
                z_hi *= 0.5
            lo, z_lo, side = theta, z, 1
        else:
            if side == -1:
                z_lo *= 0.5
            hi, z_hi, side = theta, z, -1
        if hi - lo <= 1e-9 or z == 0:
            break
    theta = lo if abs(z_lo) < abs(z_hi) else hi
    tau = theta * h
    y_t, f_t = _step_scalar([p], [y0], [f0], tau)[0][:2]
    for _ in range(2):
        zt = height(y_t[:3])
        rate = _height_rate(ScalarMath, p, *y_t)
        dt = -zt / rate
        y_t = [y_t[i] + dt * y_t[3 + i] + 0.5 * dt * dt * f_t[3 + i] for i in range(3)] + \
              [y_t[3 + i] + dt * f_t[3 + i] for i in range(3)]
        tau += dt
        f_t = _derivs_scalar(p, y_t)[0]
    return tau, y_t


#: Golden-section iterations for a top inside a step: the bracket shrinks to
#: 0.618³² = 2e-7 of the step, and a smooth maximum's value is then off by
#: ½|z''|(2e-7 h)² ≈ 2e-13 h² m (|z''| ≈ g): 2e-9 m for a 100 s step. The 60
#: used before (0.618⁶⁰ = 3e-13) cost a single G7 shot 2 % of its time.
_PEAK_ITERATIONS = 32


def _peak_scalar(p, h, y0, f0, y1, f1, measure):
    """:func:`_peak_in_step` for one flight's step, in plain floats."""
    golden = (math.sqrt(5.0) - 1.0) / 2.0
    at = lambda th: measure(ScalarMath, p, *_hermite_scalar(th, h, y0, f0, y1, f1))  # noqa: E731
    lo, hi = 0.0, 1.0
    a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
    fa_, fb_ = at(a), at(b)
    for _ in range(_PEAK_ITERATIONS):
        if fa_ >= fb_:
            hi, b, fb_ = b, a, fa_
            a = hi - golden * (hi - lo)
            fa_ = at(a)
        else:
            lo, a, fa_ = a, b, fb_
            b = lo + golden * (hi - lo)
            fb_ = at(b)
    return max(fa_, fb_)


#: A step cut at a drag table's knot is aimed a little past it. Mach is not
#: exactly linear in a step: aimed AT the knot, a step often ends just short of
#: it, the next one crosses it at its very start and is retaken tiny, and the
#: steps then take several more to grow back (twice the steps in all). Aimed
#: 3 % past, the knot falls in the step's last 3 % (a crossing beyond 90 % of a
#: step is accepted anyway): the same precision against DOP853 (tests, and
#: 3e-10 s on flight times against a run at rtol 1e-13), half the steps.
_KNOT_PAST = 1.03
#: A step that crosses a knot before _KNOT_AT_START or after _KNOT_AT_END of its
#: length is accepted, not retaken (the kink then spans a sliver of the step,
#: which its error estimate judges like any other). From the start: a step aimed past a knot that still
#: ends a hair short of it would otherwise be followed by a retake a thousandth
#: of its length and several steps to grow back; accepting up to 2 % took 15 %
#: fewer steps on six G7 shots, their ranges, times and drifts within 1e-9 of
#: a run at rtol 1e-13.
_KNOT_AT_START = 0.02
_KNOT_AT_END = 0.9


def _knot_fractions(np, knots, m0, m1):
    """:func:`_knot_fraction` for arrays."""
    size = knots.size
    k0 = np.searchsorted(knots, m0, side="right")
    dec = m1 < m0
    i_dec = k0 - 1
    i_dec = np.where((i_dec >= 0) & (knots[np.clip(i_dec, 0, size - 1)] == m0), i_dec - 1, i_dec)
    ok_dec = (i_dec >= 0) & (knots[np.clip(i_dec, 0, size - 1)] > m1)
    i_inc = k0
    ok_inc = (i_inc < size) & (knots[np.clip(i_inc, 0, size - 1)] < m1)
    i = np.minimum(np.maximum(np.where(dec, i_dec, i_inc), 0), size - 1)
    valid = np.where(dec, ok_dec, ok_inc) & (m1 != m0)
    den = np.where(m1 != m0, m1 - m0, 1.0)
    return np.where(valid, (knots[i] - m0) / den, 2.0)


def _knot_fraction(knots, m0, m1):
    """Where in a step (0-1, Mach linear in time) Mach first crosses a table
    knot strictly after the start; 2.0 when it crosses none."""
    if m1 == m0:
        return 2.0
    k0 = bisect_right(knots, m0)
    if m1 < m0:
        i = k0 - 1
        if i >= 0 and knots[i] == m0:
            i -= 1
        if i < 0 or knots[i] <= m1:
            return 2.0
    else:
        i = k0
        if i >= len(knots) or knots[i] >= m1:
            return 2.0
    return (knots[i] - m0) / (m1 - m0)


def _run_scalar(problem, case, max_steps, record, apex, rtol):
    """:func:`_run` for ONE case of a problem with plain floats."""
    st = problem.setup
    nf = len(problem.kinds)
    flights = [_flight_scalars(st, f, case) for f in range(nf)]
    ys = [[float(problem.r0[i][f, case]) for i in range(3)] + [float(problem.v0[i][f, case]) for i in range(3)]
          for f in range(nf)]
    return _integrate_scalar(flights, ys, bool(problem.ceiling[case]), max_steps, record, apex, rtol)


def _integrate_scalar(flights, ys, ceiling, max_steps, record, apex, rtol):
    """:func:`_run` for ONE case with plain floats (no NumPy per step: a single
    shot is then several times faster). The same formulas, steps and stops."""

    nf = len(flights)
    speed0 = math.sqrt(sum(v * v for v in ys[0][3:]))
    z0 = abs(ys[0][2])
    g = flights[0].g
    length = max(z0, speed0 * speed0 / g, 1e-3)
    vscale = max(speed0, math.sqrt(2.0 * g * z0), 1e-3)
    h = 1e-3 * max(math.sqrt(2.0 * length / g), 2.0 * speed0 / g)
    fs = [_derivs_scalar(p, y)[0] for p, y in zip(flights, ys)]
    zs = [_height(ScalarMath, p, *y[:3]) for p, y in zip(flights, ys)]
    # A drag table is only C¹ at its knots: a step across one loses the method's
    # order. Steps are ended at the rotating flight's knot crossings instead (the
    # other flights cross within a hair of the same instant).
    knots = flights[0].table.mach if flights[0].law in (G1, G7) else None
    mach_prev = _derivs_scalar(flights[0], ys[0])[3] if knots else 0.0
    mach_rate = 0.0
    rate = _height_rate(ScalarMath, flights[0], *ys[0]) if apex else 0.0
    t = 0.0
    landed = [False] * nf
    t_land = [math.nan] * nf
    y_land = [[math.nan] * 6 for _ in range(nf)]
    top_alt = flights[0].h_site
    max_re = max_mach = 0.0
    apex_h = max(zs[0], 0.0)
    apex_found = False
    status = ABOVE_CEILING if ceiling else LANDED
    records = [(t, [list(y) for y in ys], [list(f) for f in fs])] if record else None
    steps = 0
    while status == LANDED and not all(landed):
        if steps >= max_steps:
            status = NOT_LANDED
            break
        steps += 1
        res = _step_scalar(flights, ys, fs, h)
        e = 0.0
        for y, (y1, _f1, err, *_a) in zip(ys, res):
            n_r = max(math.sqrt(sum(c * c for c in y[:3])), math.sqrt(sum(c * c for c in y1[:3])))
            n_v = max(math.sqrt(sum(c * c for c in y[3:])), math.sqrt(sum(c * c for c in y1[3:])))
            e_r = math.sqrt(sum(c * c for c in err[:3])) / (rtol * (n_r + 1e-3 * length))
            e_v = math.sqrt(sum(c * c for c in err[3:])) / (rtol * (n_v + 1e-3 * vscale))
            e = max(e, e_r, e_v)
        z_new = [_height(ScalarMath, p, *r[0][:3]) for p, r in zip(flights, res)]
        bad_first = t == 0 and any(zn <= 0 and z <= 0 and not lf for zn, z, lf in zip(z_new, zs, landed))
        ok = e <= 1.0 and not bad_first
        if knots and ok:
            frac = _knot_fraction(knots, mach_prev, res[0][5])
            if _KNOT_AT_START < frac < _KNOT_AT_END:
                h *= frac * _KNOT_PAST  # retake the step to end just past the knot
                continue
        e_safe = e if math.isfinite(e) else 1e10
        factor = min(max(0.9 * max(e_safe, 1e-12) ** -0.2, 0.2), 5.0)
        if bad_first:
            factor = 0.1
        elif not ok:
            factor = min(factor, 0.9)
        if ok:
            # The altitude tops out inside a step, not at its ends: refine it there (as _run).
            for f in range(nf):
                geo = flights[f].sin_e, flights[f].cos_e, flights[f].R
                if _climbing(*geo, ys[f]) > 0 >= _climbing(*geo, res[f][0]):
                    peak = _peak_scalar(flights[f], h, ys[f], fs[f], res[f][0], res[f][1], _altitude)
                    res[f] = (*res[f][:3], max(res[f][3], peak), *res[f][4:])
            y1_0, f1_0, _err, alt0, re0, mach0 = res[0]
            top_alt = max(top_alt, alt0)
            if math.isfinite(re0):
                max_re = max(max_re, re0)
            max_mach = max(max_mach, mach0)
            if not apex_found:
                apex_h = max(apex_h, z_new[0])
            if apex:
                r1 = _height_rate(ScalarMath, flights[0], *y1_0)
                if rate > 0 >= r1 and not apex_found:
                    apex_h = _peak_scalar(flights[0], h, ys[0], fs[0], y1_0, f1_0, _level_height)
                    apex_found = True
                rate = r1
            for f in range(nf):
                if not landed[f] and zs[f] > 0 and z_new[f] <= 0:
                    tl, yl = _land_scalar(flights[f], h, ys[f], fs[f], res[f][0], res[f][1])
                    t_land[f], y_land[f], landed[f] = t + tl, yl, True
            ys = [r[0] for r in res]
            fs = [r[1] for r in res]
            zs = z_new
            if knots:
                mach_rate = (res[0][5] - mach_prev) / h
                mach_prev = res[0][5]
            t += h
            if any(r[3] > CEILING_M for r in res):
                status = ABOVE_CEILING
            if record:
                records.append((t, [list(y) for y in ys], [list(f) for f in fs]))
        h *= factor
        if knots and ok:
            # Aim the next step at the next knot (Mach's present rate): no step wasted on a retake.
            frac = _knot_fraction(knots, mach_prev, mach_prev + mach_rate * h)
            if 0.01 < frac < 1.0:
                h *= frac * _KNOT_PAST
    if status != LANDED:
        t_land = [math.nan] * nf
        y_land = [[math.nan] * 6 for _ in range(nf)]
        top_alt = max_re = max_mach = apex_h = math.nan
    return t_land, y_land, status, top_alt, max_re, max_mach, apex_h, records


#: Below this many cases a run takes the scalar path case by case.
_SCALAR_CASES = 32
#: A sweep runs in blocks of this many cases: a block's arrays stay in the
#: processor's caches (per shot, 10⁴ cases at once cost twice 10³).
_BLOCK = 1024


def _run_cases(problem, max_steps=None, record=False, apex=False, rtol=None):
    """:func:`_run`, or case by case on plain floats for a few cases; a large
    sweep in blocks of :data:`_BLOCK` cases."""
    if problem.n > _BLOCK and not record:
        np = problem.np
        parts = [_run(problem.take(np.arange(i, min(i + _BLOCK, problem.n))), max_steps, record, apex, rtol)
                 for i in range(0, problem.n, _BLOCK)]
        return tuple(np.concatenate([p[k] for p in parts], axis=-1) for k in range(7)) + (None,)
    if problem.n > _SCALAR_CASES:
        return _run(problem, max_steps, record, apex, rtol)
    np = problem.np
    rtol = RTOL if rtol is None else rtol
    max_steps = MAX_STEPS if max_steps is None else max_steps
    nf, n = len(problem.kinds), problem.n
    t_land = np.full((nf, n), np.nan)
    y_land = np.full((6, nf, n), np.nan)
    status = np.zeros(n, dtype=np.int8)
    extras = [np.full(n, np.nan) for _ in range(4)]
    records = None
    for case in range(n):
        tl, yl, stt, top, re_, mach, apx, rec = _run_scalar(problem, case, max_steps, record, apex, rtol)
        t_land[:, case] = tl
        y_land[:, :, case] = np.array(yl).T
        status[case] = stt
        for arr, v in zip(extras, (top, re_, mach, apx)):
            arr[case] = v
        if record:
            records = [(np.array([r[0]]), np.array(r[1]).T[:, :, None], np.array(r[2]).T[:, :, None]) for r in rec]
    return (t_land, y_land, status, *extras, records)


def _land(problem, sub, h, y0, f0, y1, f1):
    """The landing inside a step: (time since the step's start, state (6, k)).

    Illinois (regula falsi) on ζ of the quintic Hermite position, then the
    Runge–Kutta step re-taken to that instant and one Newton correction."""
    np = problem.np
    lo = np.zeros_like(h)
    hi = np.ones_like(h)
    z_lo = problem.height(sub, y0[:3])
    z_hi = problem.height(sub, y1[:3])
    side = np.zeros(h.shape, dtype=np.int8)
    for _ in range(100):
        theta = np.clip((lo * z_hi - hi * z_lo) / (z_hi - z_lo), lo, hi)
        theta = np.where(np.isfinite(theta), theta, 0.5 * (lo + hi))
        z = problem.height(sub, _hermite(np, theta, h, y0, f0, y1, f1))
        pos = z > 0
        # Illinois: halve the stale end's value when the same end moves twice.
        z_hi = np.where(pos & (side == 1), 0.5 * z_hi, z_hi)
        z_lo = np.where(~pos & (side == -1), 0.5 * z_lo, z_lo)
        lo, z_lo = np.where(pos, theta, lo), np.where(pos, z, z_lo)
        hi, z_hi = np.where(pos, hi, theta), np.where(pos, z_hi, z)
        side = np.where(pos, 1, -1).astype(np.int8)
        # Newton on the re-taken step finishes (quadratically): 1e-9 of the step is plenty here.
        if np.all(((hi - lo) <= 1e-9) | (z == 0)):
            break
    theta = np.where(np.abs(z_lo) < np.abs(z_hi), lo, hi)
    tau = theta * h
    # Re-take the step to τ (full order), then Newton on ζ along the motion.
    y_t, f_t, _err, _aux = _step(problem, sub, y0[:, None, :], f0[:, None, :], tau[None, :])
    y_t, f_t = y_t[:, 0], f_t[:, 0]
    for _ in range(2):
        zt = problem.height(sub, y_t[:3])
        rate = problem.height_rate(sub, y_t[:3], y_t[3:])
        dt = -zt / rate
        y_t = np.concatenate((y_t[:3] + dt * y_t[3:] + 0.5 * dt * dt * f_t[3:], y_t[3:] + dt * f_t[3:]))
        tau = tau + dt
        f_t = problem.rhs(sub, y_t)
    return tau, y_t


def _peak_in_step(np, sub, h, y0, f0, y1, f1, measure):
    """Greatest measure(np, sub, x, y, z) within steps (golden section on the Hermite
    positions); y0 … f1 of shape (6, m), h and sub of shape (m,)."""
    golden = (math.sqrt(5.0) - 1.0) / 2.0
    lo, hi = np.zeros_like(h), np.ones_like(h)
    at = lambda th: measure(np, sub, *_hermite(np, th, h, y0, f0, y1, f1))  # noqa: E731
    a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
    fa_, fb_ = at(a), at(b)
    for _ in range(_PEAK_ITERATIONS):
        left = fa_ >= fb_
        hi, lo = np.where(left, b, hi), np.where(left, lo, a)
        a, b = np.where(left, hi - golden * (hi - lo), b), np.where(left, a, lo + golden * (hi - lo))
        fa_, fb_ = np.where(left, at(a), fb_), np.where(left, fa_, at(b))
    return np.maximum(fa_, fb_)


def _prepare(np, extra, lat_deg, g_m_s2, omega_rad_s, radius_m, body, air):
    body = Body(*body)
    air = Air(*air)
    values = (*extra, lat_deg, g_m_s2, omega_rad_s, radius_m, *body, *air)
    shape, flat = _broadcast_inputs(np, values)
    k = len(extra)
    ex = flat[:k]
    lat, g, w, radius = flat[k:k + 4]
    law, d, m, cd, bc = flat[k + 4:k + 9]
    alt, temp, pres, wind, wind_from = flat[k + 9:]
    _check(np, "lat_deg", lat, np.abs(lat) <= 90, "between -90 and 90 degrees", shape)
    _check(np, "g_m_s2", g, (g > 0) & np.isfinite(g), "a finite number > 0", shape)
    _check(np, "omega_rad_s", w, np.isfinite(w), "a finite number", shape)
    _check(np, "radius_m", radius, (radius > 0) & np.isfinite(radius), "a finite number > 0", shape)
    _check_body_air(np, shape, law, d, m, cd, bc, alt, temp, pres, wind, wind_from)
    return shape, ex, (lat, g, w, radius), (law, d, m, cd, bc), (alt, temp, pres, wind, wind_from)


def _by_law(np, laws, solve, n):
    """Run ``solve(index)`` for each drag law's cases; the results are
    scattered back into arrays of n."""
    out = None
    for law in np.unique(laws):
        index = np.flatnonzero(laws == law)
        part = solve(int(law), index)
        if out is None:
            out = [np.full((*np.shape(p)[:-1], n), np.nan if np.asarray(p).dtype.kind == "f" else 0,
                           dtype=np.asarray(p).dtype) for p in part]
        for o, p in zip(out, part):
            o[..., index] = p
    return out


def _scalar_out(shape, scalar, values):
    import numpy as np

    result = []
    for v in values:
        v = np.asarray(v).reshape(shape) if shape != () else np.asarray(v).reshape(())
        if scalar:
            v = int(v) if v.dtype.kind in "iu" else float(v)
        result.append(v)
    return result


def _is_scalar(*values):
    return all(type(v) in (float, int) for v in values)


def _scalar_flights(kinds, lat, g, w, radius, body, air):
    """The flights of ONE case as plain floats, checked, without NumPy (a
    one-liner then never imports it)."""
    from . import sphere
    from ._backend import require, require_finite
    from .frame import latitude_sincos

    law, d, m, cd, bc = (float(v) for v in body)
    alt, temp, pres, wind, wind_from = (float(v) for v in air)
    xp = ScalarMath
    require(xp, "lat_deg", lat, abs(lat) <= 90, "between -90 and 90 degrees")
    require(xp, "g_m_s2", g, g > 0 and math.isfinite(g), "a finite number > 0")
    require_finite(xp, "omega_rad_s", w)
    require(xp, "radius_m", radius, radius > 0 and math.isfinite(radius), "a finite number > 0")
    require(xp, "drag_law", law, law in _LAWS, "SPHERE (1), CONSTANT_CD (2), G1 (3) or G7 (4)")
    if law in (SPHERE, CONSTANT_CD):
        require(xp, "diameter_m", d, 0 < d < 1e3, "a diameter > 0 m (below 1000 m)")
        require(xp, "mass_kg", m, m > 0 and math.isfinite(m), "a mass > 0 kg")
    if law == CONSTANT_CD:
        require(xp, "cd", cd, 0 < cd < 1e3, "a drag coefficient > 0 (below 1000)")
    if law in (G1, G7):
        require(xp, "bc_kg_m2", bc, 0 < bc < 1e7, "a ballistic coefficient > 0 kg/m²")
    require(xp, "wind_speed_m_s", wind, 0 <= wind < 1e3, "a wind speed >= 0 m/s (below 1000 m/s)")
    require_finite(xp, "wind_from_deg", wind_from)
    check_site(xp, alt, temp, pres)
    s, c = latitude_sincos(xp, lat)
    site = sphere.site(lat, g, w, radius)
    eps = site.tilt_rad
    profile = Profile(xp, min(alt, CEILING_M), temp, pres)
    atm = _Scalars()
    atm.offset = profile.offset
    atm.t0, atm.t1, atm.t2 = profile.t_base
    atm.g1, atm.g2 = profile.g_base[1], profile.g_base[2]
    atm.log_p0 = profile.log_p0
    if law in (SPHERE, CONSTANT_CD):
        table = G7_TABLE  # unused by these laws
        k = math.pi * d * d / (8.0 * m) * (cd if law == CONSTANT_CD else 1.0)
        diameter = d
    else:
        table = G1_TABLE if law == G1 else G7_TABLE
        k, diameter = math.pi / (8.0 * bc), 0.0
    wr = math.radians(wind_from)
    flights = []
    for kind in kinds:
        p = _Scalars()
        p.kinds, p.law, p.table, p.atm = kinds, law, table, atm
        p.R, p.g, p.s, p.c, p.h_site, p.k, p.d = radius, g, s, c, alt, k, diameter
        rot = kind == _ROT
        p.g0 = site.g0_m_s2 if rot else g
        p.sin_e, p.cos_e = (math.sin(eps), math.cos(eps)) if rot else (0.0, 1.0)
        p.wf2 = w * w if rot else 0.0
        p.ox = -w * c if kind in (_ROT, _HORIZ) else 0.0
        p.oz = w * s if kind in (_ROT, _VERT) else 0.0
        p.wx, p.wy = wind * math.cos(wr), -wind * math.sin(wr)
        flights.append(p)
    return flights, alt > CEILING_M


def _terminal_speed_scalar(p):
    """The lowest speed at which drag balances g in the site's still air (plain floats)."""
    def excess(v):
        _t, rho, mu, a_s = _air_state(ScalarMath, p.atm, p.h_site)
        if p.law == SPHERE:
            dd = p.k * rho * morrison_cd_times_speed(ScalarMath, v, mu / (rho * p.d))
        elif p.law == CONSTANT_CD:
            dd = p.k * rho * v
        else:
            dd = p.k * rho * p.table(ScalarMath, v / a_s) * v
        return dd * v - p.g

    grid = [10.0 ** (-6 + 11 * i / 220) for i in range(221)]
    prev = grid[0]
    for v in grid:
        if excess(v) > 0:
            lo, hi = prev, v
            for _ in range(80):
                mid = math.sqrt(lo * hi)
                lo, hi = (lo, mid) if excess(mid) > 0 else (mid, hi)
            return math.sqrt(lo * hi)
        prev = v
    return math.inf


def _drop_scalar(h, lat, g, w, radius, body, air):
    from ._backend import require

    require(ScalarMath, "height_m", h, 0 < h < 1e8, "a height > 0 m (below 1e8 m)")
    flights, ceiling = _scalar_flights((_ROT,), lat, g, w, radius, body, air)
    t, yl, status, top, re_, mach, _apex, _rec = _integrate_scalar(flights, [[0.0, 0.0, h, 0.0, 0.0, 0.0]], ceiling,
                                                                 MAX_STEPS, False, False, RTOL)
    impact = math.sqrt(sum(v * v for v in yl[0][3:]))
    vt = _terminal_speed_scalar(flights[0])
    if flights[0].law not in (SPHERE, CONSTANT_CD):
        re_ = math.nan
    return DropInAir(yl[0][1], yl[0][0], t[0], impact, status, re_, mach, top, impact / vt)


def _shot_rules(xp, speed, azimuth, angle=None, distance=None):
    """A shot's input checks, (name, value, ok, accepted), in the order they are reported: for
    plain numbers (``require``) and arrays (``_check``) alike."""
    rules = [] if distance is None else [
        ("distance_m", distance, (distance > 0) & xp.isfinite(distance), "a distance > 0 m")]
    rules.append(("speed_m_s", speed, (speed > 0) & (speed < 1e5), "a speed > 0 m/s (below 1e5 m/s)"))
    if angle is not None:
        rules.append(("angle_deg", angle, (angle > 0) & (angle <= 90), "an elevation in (0, 90] degrees"))
    rules.append(("azimuth_deg", azimuth, xp.isfinite(azimuth), "a finite azimuth in degrees"))
    return rules


def _along_shot(sin_a, cos_a, south, east):
    """(right, down): a point (south, east) of F across and along the shot's azimuth."""
    return sin_a * south + cos_a * east, -cos_a * south + sin_a * east


def _budget_parts(right, down):
    """The budget from the flights (rotating, none, ω sin λ only, ω cos λ only): each part's
    lateral deflection and change of range against the flight without rotation."""
    return right[2] - right[1], right[3] - right[1], down[2] - down[1], down[3] - down[1]


def _launch_scalar(speed, angle, azimuth, lat, g, w, radius, body, air, budget):
    from ._backend import require

    for rule in _shot_rules(ScalarMath, speed, azimuth, angle=angle):
        require(ScalarMath, *rule)
    kinds = (_ROT, _NOROT, _VERT, _HORIZ) if budget else (_ROT, _NOROT)
    flights, ceiling = _scalar_flights(kinds, lat, g, w, radius, body, air)
    v0, (sin_a, cos_a) = _launch_velocity(ScalarMath, speed, angle, azimuth)
    t, yl, status, top, re_, mach, apex, _rec = _integrate_scalar(flights, [[0.0, 0.0, 0.0, *v0] for _ in kinds],
                                                                ceiling, MAX_STEPS, False, True, RTOL)
    right, down = zip(*(_along_shot(sin_a, cos_a, y[0], y[1]) for y in yl))
    impact = math.sqrt(sum(v * v for v in yl[0][3:]))
    nan = math.nan
    parts = _budget_parts(right, down) if budget else (nan, nan, nan, nan)
    if flights[0].law not in (SPHERE, CONSTANT_CD):
        re_ = nan
    return LaunchInAir(right[0] - right[1], down[0] - down[1], down[1], t[0], yl[0][1], yl[0][0], impact, apex,
                       *parts, status, re_, mach, top)


def drop_in_air(height_m, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2, omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
                radius_m=EARTH_MEAN_RADIUS_M, body=Body(SPHERE), air=Air()) -> DropInAir:
    """A body released at rest at ``height_m`` above F on F's plumb line."""
    scalar = _is_scalar(height_m, lat_deg, g_m_s2, omega_rad_s, radius_m, *Body(*body), *Air(*air))
    if scalar:
        return _drop_scalar(float(height_m), float(lat_deg), float(g_m_s2), float(omega_rad_s), float(radius_m),
                            Body(*body), Air(*air))
    import numpy as np

    shape, (h,), site, b, a = _prepare(np, (height_m,), lat_deg, g_m_s2, omega_rad_s, radius_m, body, air)
    _check(np, "height_m", h, (h > 0) & (h < 1e8), "a height > 0 m (below 1e8 m)", shape)
    n = h.size

    def solve(law, ix):
        pick = lambda vs: tuple(v[ix] for v in vs)  # noqa: E731
        lat, g, w, radius = pick(site)
        _law, d, m, cd, bc = pick(b)
        hh = h[ix]
        zero = 0.0 * hh
        prob = _Problem(np, lat, g, w, radius, (zero, zero, hh), (zero, zero, zero), law, d, m, cd, bc,
                        *pick(a), kinds=(_ROT,), shape=shape)
        t, yl, status, top, re_, mach, _apex, _rec = _run_cases(prob)
        impact = np.sqrt((yl[3:, 0] ** 2).sum(0))
        vt = terminal_speed(law, d, m, cd, bc, g, Air(*pick(a)), _site_altitude=True)
        re_out = np.where(law in (SPHERE, CONSTANT_CD), re_, np.nan)
        return (yl[1, 0], yl[0, 0], t[0], impact, status, re_out, mach, top, impact / vt)

    out = _by_law(np, b[0], solve, n)
    return DropInAir(*_scalar_out(shape, scalar, out))


def _launch_velocity(np, speed, angle, azimuth):
    from ._backend import sincos_deg

    sin_el, cos_el = sincos_deg(np, angle)
    sin_a, cos_a = sincos_deg(np, azimuth)
    return (-speed * cos_el * cos_a, speed * cos_el * sin_a, speed * sin_el), (sin_a, cos_a)


def launch_in_air(speed_m_s, angle_deg, azimuth_deg, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2,
                  omega_rad_s=EARTH_ROTATION_RATE_RAD_S, radius_m=EARTH_MEAN_RADIUS_M, body=Body(G7),
                  air=Air(), budget=True) -> LaunchInAir:
    """A launch from F at ``speed_m_s``, elevation ``angle_deg`` (0 < α ≤ 90)
    and azimuth ``azimuth_deg`` (clockwise from north)."""
    scalar = _is_scalar(speed_m_s, angle_deg, azimuth_deg, lat_deg, g_m_s2, omega_rad_s, radius_m,
                        *Body(*body), *Air(*air))
    if scalar:
        return _launch_scalar(*(float(v) for v in (speed_m_s, angle_deg, azimuth_deg, lat_deg, g_m_s2, omega_rad_s,
                                                   radius_m)), Body(*body), Air(*air), budget)
    import numpy as np

    shape, (speed, angle, azimuth), site, b, a = _prepare(np, (speed_m_s, angle_deg, azimuth_deg), lat_deg,
                                                          g_m_s2, omega_rad_s, radius_m, body, air)
    for rule in _shot_rules(np, speed, azimuth, angle=angle):
        _check(np, *rule, shape)
    n = speed.size
    kinds = (_ROT, _NOROT, _VERT, _HORIZ) if budget else (_ROT, _NOROT)

    def solve(law, ix):
        pick = lambda vs: tuple(v[ix] for v in vs)  # noqa: E731
        lat, g, w, radius = pick(site)
        _law, d, m, cd, bc = pick(b)
        v0, (sin_a, cos_a) = _launch_velocity(np, speed[ix], angle[ix], azimuth[ix])
        zero = 0.0 * v0[0]
        prob = _Problem(np, lat, g, w, radius, (zero, zero, zero), v0, law, d, m, cd, bc, *pick(a), kinds=kinds,
                        shape=shape)
        t, yl, status, top, re_, mach, apex, _rec = _run_cases(prob, apex=True)
        right, down = _along_shot(sin_a, cos_a, yl[0], yl[1])
        impact = np.sqrt((yl[3:, 0] ** 2).sum(0))
        nan = np.full(ix.size, np.nan)
        parts = _budget_parts(right, down) if budget else (nan, nan, nan, nan)
        re_out = np.where(law in (SPHERE, CONSTANT_CD), re_, np.nan)
        return (right[0] - right[1], down[0] - down[1], down[1], t[0], yl[1, 0], yl[0, 0], impact, apex, *parts,
                status, re_out, mach, top)

    out = _by_law(np, b[0], solve, n)
    return LaunchInAir(*_scalar_out(shape, scalar, out))


def _ranges_no_rotation(np, angle, speed, azimuth, site, b, a, law, shape, rtol=None):
    """Landing distance along the azimuth of the flight without rotation, and status."""
    lat, g, w, radius = site
    _law, d, m, cd, bc = b
    v0, (sin_a, cos_a) = _launch_velocity(np, speed, angle, azimuth)
    zero = 0.0 * v0[0]
    prob = _Problem(np, lat, g, w, radius, (zero, zero, zero), v0, law, d, m, cd, bc, *a, kinds=(_NOROT,),
                    shape=shape)
    _t, yl, status, *_rest = _run_cases(prob, rtol=rtol)
    return _along_shot(sin_a, cos_a, yl[0, 0], yl[1, 0])[1], status


def elevation_for_distance(distance_m, speed_m_s, azimuth_deg, lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2,
                           omega_rad_s=EARTH_ROTATION_RATE_RAD_S, radius_m=EARTH_MEAN_RADIUS_M, body=Body(G7),
                           air=Air(), lofted=False):
    """(angle_deg, status): the elevation at which the flight WITHOUT rotation
    lands ``distance_m`` along the azimuth (the low solution, or the high one
    with ``lofted``); NaN and OUT_OF_REACH beyond the reach."""
    scalar = _is_scalar(distance_m, speed_m_s, azimuth_deg, lat_deg, g_m_s2, omega_rad_s, radius_m,
                        *Body(*body), *Air(*air))
    if scalar and not lofted:
        found = _elevation_scalar(*(float(v) for v in (distance_m, speed_m_s, azimuth_deg, lat_deg, g_m_s2,
                                                        omega_rad_s, radius_m)), Body(*body), Air(*air))
        if found is not None:
            return found
    import numpy as np

    shape, (dist, speed, azimuth), site, b, a = _prepare(np, (distance_m, speed_m_s, azimuth_deg), lat_deg,
                                                         g_m_s2, omega_rad_s, radius_m, body, air)
    for rule in _shot_rules(np, speed, azimuth, distance=dist):
        _check(np, *rule, shape)
    n = dist.size

    def solve(law, ix):
        pick = lambda vs: tuple(v[ix] for v in vs)  # noqa: E731
        args = (pick(site), pick(b), pick(a), law, shape)
        x, sp, az = dist[ix], speed[ix], azimuth[ix]
        site_, b_, a_ = args[:3]

        def rng(ang, cases, rtol=None):
            pick2 = lambda vs: tuple(v[cases] for v in vs)  # noqa: E731
            return _ranges_no_rotation(np, ang, sp[cases], az[cases], pick2(site_), pick2(b_), pick2(a_), law, shape,
                                       rtol)

        return _solve_elevation(np, rng, x, lofted, _vacuum_elevation(np, x, sp, site_[1]))

    angle, status = _by_law(np, b[0], solve, n)
    return tuple(_scalar_out(shape, scalar, (angle, status)))


_GRID = 12  # elevations tried at once per case to bracket the solution


def _vacuum_elevation(xp, x, speed, g):
    """The vacuum's flat-Earth elevation (degrees) that carries x, ½ asin(g x / v²): a flat
    shot's first guess (NaN beyond the vacuum's reach)."""
    reach = g * x / (speed * speed)
    return xp.where(reach <= 1.0, 0.5 * xp.degrees(xp.arcsin(xp.minimum(reach, 1.0))), xp.nan)


#: A flat shot's bracket (see _solve_elevation): the first elevation, the vacuum's, kept
#: within these degrees; the second a0·(x/r(a0))², at most _FLAT_TOP degrees.
_FLAT_FIRST = (1e-3, 30.0)
_FLAT_TOP = 45.0


def _flat_second(xp, a0, x, r0):
    """The second elevation of a flat shot's bracket, from the first's range r0 < x."""
    return xp.minimum(a0 * (x / r0) ** 2, _FLAT_TOP)


def _elevation_scalar(x, speed, azimuth, lat, g, w, radius, body, air):
    """elevation_for_distance's low solution for ONE case in plain floats (no NumPy: a
    one-liner's --distance then never imports it): the vector path's bracket of a flat shot
    and its root finder; None where the bracket does not hold (the caller then takes the
    vector path's grid)."""
    from ._backend import require

    for rule in _shot_rules(ScalarMath, speed, azimuth, distance=x):
        require(ScalarMath, *rule)
    flights, ceiling = _scalar_flights((_NOROT,), lat, g, w, radius, body, air)

    def rng(angle):
        v0, (sin_a, cos_a) = _launch_velocity(ScalarMath, speed, angle, azimuth)
        _t, yl, _status, *_rest = _integrate_scalar(flights, [[0.0, 0.0, 0.0, *v0]], ceiling, MAX_STEPS, False, False,
                                                    RTOL)
        return _along_shot(sin_a, cos_a, yl[0][0], yl[0][1])[1]  # NaN when it does not land

    guess = _vacuum_elevation(ScalarMath, x, speed, g)
    if not math.isfinite(guess):
        return None
    a0 = ScalarMath.clip(guess, *_FLAT_FIRST)
    r0 = rng(a0)
    if not (math.isfinite(r0) and 0 < r0 < x):
        return None
    a1 = _flat_second(ScalarMath, a0, x, r0)
    r1 = rng(a1)
    if not (math.isfinite(r1) and r1 >= x):
        return None
    u = _illinois(ScalarMath, lambda u: math.log(rng(math.exp(u)) / x), math.log(a0), math.log(a1), ftol=1e-11,
                  f_ends=(math.log(r0 / x), math.log(r1 / x)))
    return math.exp(u), LANDED


def _solve_elevation(np, rng, x, lofted, guess=None):
    """The elevation whose range is x: for the low solution, two flights from
    ``guess`` (the vacuum's elevation) bracket it where they can; otherwise a
    grid of elevations (one vectorized run) brackets it, the greatest reach is
    refined by golden section where the grid cannot tell, and Illinois (regula
    falsi) on the bracket finishes."""
    k = x.size
    cols = np.arange(k)
    pre = np.zeros(k, dtype=bool)
    if not lofted and guess is not None:
        # A flat shot: in still air the vacuum's elevation a0 falls short (drag only shortens
        # a flight), and a1 = a0·(x/r(a0))², the elevation that would carry x if the range grew
        # as its square root (a flat shot's drop grows at least as the square of its range),
        # passes it. Two flights at full precision (a flight's steps are set by the drag
        # table's knots, not by the tolerance) bracket the root and the root finder starts from
        # them: about half the flights of the grid's way, whose first elevation (6.9°) is a long
        # flight for a flat shot. A guess that does not bracket (wind, a body so light that the
        # guess is beyond its greatest reach) leaves the case to the grid. Range grows with
        # elevation up to the greatest reach, so the root in [a0, a1] is the lowest one:
        # a1 > a0 with r(a1) ≥ x > r(a0) puts a0 below the greatest reach.
        first = np.flatnonzero(np.isfinite(guess))
        if first.size:
            a0 = np.clip(guess[first], *_FLAT_FIRST)
            r0 = rng(a0, first)[0]
            short = np.isfinite(r0) & (r0 > 0) & (r0 < x[first])
            a1 = _flat_second(np, a0, x[first], np.where(short, r0, 1.0))
            second = first[short]
            if second.size:
                r1 = rng(a1[short], second)[0]
                hit = np.isfinite(r1) & (r1 >= x[second])
                pre[second[hit]] = True
                pre_lo, pre_hi = np.full(k, np.nan), np.full(k, np.nan)
                pre_flo, pre_fhi = np.full(k, np.nan), np.full(k, np.nan)
                pre_lo[second], pre_hi[second] = a0[short], a1[short]
                pre_flo[second], pre_fhi[second] = np.log(r0[short] / x[second]), np.log(r1 / x[second])
    grid = np.linspace(0.0, 90.0, _GRID + 2)[1:-1]  # open interval: no zero-length flight
    # The grid only brackets: a looser tolerance (the bracket is then checked at
    # full precision). Its elevations are flown in order (from the lowest for
    # the low solution, from the highest for the lofted one), each for the
    # cases whose range has not yet reached x: the bracket needs no more (a flat
    # shot flies one or two grid elevations, not the long lofted ones). An
    # elevation not flown counts as not reaching x.
    r_grid = np.full((_GRID, k), -np.inf)
    open_ = ~pre
    for j in (range(_GRID - 1, -1, -1) if lofted else range(_GRID)):
        cases = np.flatnonzero(open_)
        if not cases.size:
            break
        r_j = rng(np.full(cases.size, grid[j]), cases, 1e-7)[0]
        r_grid[j, cases] = np.where(np.isfinite(r_j), r_j, -np.inf)
        open_[cases] = ~(r_grid[j, cases] >= x[cases])
    best = np.argmax(r_grid, axis=0)
    # The greatest reach: golden section between the best point's neighbours.
    lo = grid[np.maximum(best - 1, 0)]
    hi = grid[np.minimum(best + 1, _GRID - 1)]
    lo = np.where(best == 0, 1e-6, lo)
    hi = np.where(best == _GRID - 1, 90.0 - 1e-9, hi)
    need = (r_grid[best, cols] < x) & ~pre  # the grid does not reach x: is the true maximum enough?
    reach = r_grid[best, cols].copy()
    top = grid[best].copy()
    if need.any():
        idx = np.flatnonzero(need)
        golden = (math.sqrt(5.0) - 1.0) / 2.0
        a_lo, a_hi = lo[idx], hi[idx]
        a = a_hi - golden * (a_hi - a_lo)
        b = a_lo + golden * (a_hi - a_lo)
        ra, rb = rng(a, idx)[0], rng(b, idx)[0]
        for _ in range(30):
            left = ra >= rb
            a_hi = np.where(left, b, a_hi)
            a_lo = np.where(left, a_lo, a)
            new_a = np.where(left, a_hi - golden * (a_hi - a_lo), b)
            new_b = np.where(left, a, a_lo + golden * (a_hi - a_lo))
            r_new = rng(np.where(left, new_a, new_b), idx)[0]
            ra, rb = np.where(left, r_new, rb), np.where(left, ra, r_new)
            a, b = new_a, new_b
        reach[idx] = np.maximum(ra, rb)
        top[idx] = np.where(ra >= rb, a, b)
    status = np.where(pre | (np.isfinite(reach) & (x <= reach)), LANDED, OUT_OF_REACH).astype(np.int8)
    # The bracket: the grid points on either side of the crossing (first one
    # going up for the low solution, last one coming down for the lofted).
    above = r_grid >= x[None, :]
    if lofted:
        last = _GRID - 1 - np.argmax(above[::-1], axis=0)
        has = above.any(0)
        lo_a = np.where(has, grid[last], top)
        hi_a = np.where(has & (last < _GRID - 1), grid[np.minimum(last + 1, _GRID - 1)], 90.0 - 1e-9)
    else:
        first = np.argmax(above, axis=0)
        has = above.any(0)
        hi_a = np.where(has, grid[first], top)
        lo_a = np.where(has & (first > 0), grid[np.maximum(first - 1, 0)], 1e-6)
    ang = np.full(k, np.nan)
    # The range to 1e-11 of itself (the integration's own precision is ~1e-10).
    ok = np.flatnonzero((status == LANDED) & ~pre)
    if ok.size:
        ang[ok] = _illinois(np, lambda th: rng(th, ok)[0] - x[ok], lo_a[ok], hi_a[ok], ftol=1e-11 * x[ok])
    ok = np.flatnonzero(pre)
    if ok.size:
        # In log(range) against log(elevation), nearly a straight line for a flat shot
        # (range ~ elevation^p): the secant steps then need few flights.
        ang[ok] = np.exp(_illinois(np, lambda u: np.log(rng(np.exp(u), ok)[0] / x[ok]), np.log(pre_lo[ok]),
                                   np.log(pre_hi[ok]), ftol=1e-11, f_ends=(pre_flo[ok], pre_fhi[ok])))
    return ang, status


def _illinois(np, fun, lo, hi, iterations=60, ftol=None, f_ends=None):
    """A root of fun in [lo, hi] (fun(lo), fun(hi) of opposite signs or zero,
    given as ``f_ends`` when known); stops where |fun| ≤ ftol (an array) or
    the bracket is at rounding. Each step is the secant through the last two
    points where it falls inside the bracket (superlinear, as Dekker's
    method), else Illinois's modified regula falsi (which keeps the bracket
    shrinking from both sides)."""
    f_lo, f_hi = f_ends if f_ends is not None else (fun(lo), fun(hi))
    side = 0.0 * lo  # +1: the last step replaced lo, -1: hi (floats or arrays alike)
    ang = lo + 0.0
    prev, f_prev, cur, f_cur = hi, f_hi, lo, f_lo
    for _ in range(iterations):
        den = f_hi - f_lo
        falsi = np.where(den != 0, (lo * f_hi - hi * f_lo) / np.where(den != 0, den, 1.0), 0.5 * (lo + hi))
        den = f_cur - f_prev
        secant = cur - f_cur * (cur - prev) / np.where(den != 0, den, 1.0)
        bottom, top = np.minimum(lo, hi), np.maximum(lo, hi)
        inside = (den != 0) & (secant > bottom) & (secant < top)
        ang = np.clip(np.where(inside, secant, falsi), bottom, top)
        fm = fun(ang)
        prev, f_prev, cur, f_cur = cur, f_cur, ang, fm
        s_m, s_lo = np.sign(fm), np.sign(f_lo)
        same_lo, crossed = s_m == s_lo, s_m != s_lo  # crossed, not ~same_lo: a plain bool's ~ is an int
        f_hi = np.where(same_lo & (side == 1), 0.5 * f_hi, f_hi)
        f_lo = np.where(crossed & (side == -1), 0.5 * f_lo, f_lo)
        lo, f_lo = np.where(same_lo, ang, lo), np.where(same_lo, fm, f_lo)
        hi, f_hi = np.where(same_lo, hi, ang), np.where(same_lo, f_hi, fm)
        side = np.where(same_lo, 1.0, -1.0)
        done = (np.abs(hi - lo) <= 4e-16 * np.abs(ang)) | (fm == 0)
        if ftol is not None:
            done = done | (np.abs(fm) <= ftol)
        if np.all(done):
            break
    return ang


def trajectory_in_air(lat_deg, g_m_s2=STANDARD_GRAVITY_M_S2, omega_rad_s=EARTH_ROTATION_RATE_RAD_S,
                      radius_m=EARTH_MEAN_RADIUS_M, body=Body(G7), air=Air(), *, height_m=0.0, speed_m_s=0.0,
                      angle_deg=90.0, azimuth_deg=0.0, n_points=201) -> AirTrajectory:
    """The sampled paths of ONE case (plain numbers): a drop from ``height_m``
    (speed 0), or a launch from F at ``speed_m_s``, ``angle_deg``,
    ``azimuth_deg``; ``n_points`` times from 0 to each flight's landing."""
    import numpy as np

    values = (lat_deg, g_m_s2, omega_rad_s, radius_m, *Body(*body), *Air(*air), height_m, speed_m_s, angle_deg,
              azimuth_deg)
    if any(np.ndim(v) for v in values):
        raise InvalidInput("lat_deg", lat_deg, "one case (plain numbers) for a trajectory")
    if not 2 <= int(n_points) <= 100000:
        raise InvalidInput("n_points", n_points, "between 2 and 100000 points")
    shape, (h, sp, ang, az), site, b, a = _prepare(np, (height_m, speed_m_s, angle_deg, azimuth_deg), lat_deg,
                                                   g_m_s2, omega_rad_s, radius_m, body, air)
    _check(np, "height_m", h, (h >= 0) & (h < 1e8), "a height >= 0 m", shape)
    _check(np, "speed_m_s", sp, (sp >= 0) & (sp < 1e5), "a speed >= 0 m/s", shape)
    _check(np, "height_m", h, (h > 0) | (sp > 0), "a height > 0 m, or a speed > 0 m/s", shape)
    v0, _ = _launch_velocity(np, sp, ang, az)
    zero = 0.0 * h
    prob = _Problem(np, *site, (zero, zero, h), v0, int(b[0][0]), *b[1:], *a, kinds=(_ROT, _NOROT), shape=shape)
    t_land, _yl, status, *_rest, records = _run_cases(prob, record=True)
    status = int(status[0])
    out = []
    for flight in range(2):
        if status != LANDED:
            out += [np.full(int(n_points), np.nan), np.full((3, int(n_points)), np.nan)]
            continue
        ts = np.array([rec[0][0] for rec in records])
        times = np.linspace(0.0, t_land[flight, 0], int(n_points))
        pos = np.empty((3, times.size))
        for j, tj in enumerate(times):
            i = min(max(int(np.searchsorted(ts, tj, side="right")) - 1, 0), len(records) - 2)
            t0, y0, f0 = records[i][0][0], records[i][1][:, flight, 0], records[i][2][:, flight, 0]
            t1, y1, f1 = records[i + 1][0][0], records[i + 1][1][:, flight, 0], records[i + 1][2][:, flight, 0]
            hh = t1 - t0
            p = _hermite(np, (tj - t0) / hh, hh, y0, f0, y1, f1)
            pos[:, j] = p
        pos[:, -1] = _yl[:3, flight, 0]
        out += [times, pos]
    return AirTrajectory(out[0], out[1], out[2], out[3], status)


def terminal_speed(drag_law, diameter_m, mass_kg, cd, bc_kg_m2, g_m_s2=STANDARD_GRAVITY_M_S2, air=Air(),
                   _site_altitude=True):
    """The speed (m/s) at which drag balances g in the site's still air
    (the lowest such speed: a sphere's drag crisis can make more than one)."""
    import numpy as np

    air = Air(*air)
    shape, flat = _broadcast_inputs(np, (drag_law, diameter_m, mass_kg, cd, bc_kg_m2, g_m_s2, *air[:3]))
    law, d, m, cd_, bc, g, alt, temp, pres = flat
    prof = Profile(np, np.minimum(alt, 32000.0), temp, pres)
    t_site, rho = prof.t_site, None
    _t, _p, rho = prof.state(np.minimum(alt, 32000.0))
    mu = viscosity(np, t_site)
    a_s = sound_speed(np, t_site)

    def accel(v):
        out = np.full(np.broadcast_shapes(v.shape, law.shape), np.nan)
        sph = law == SPHERE
        area = np.pi * d * d / (8.0 * m)
        out = np.where(sph, area * rho * morrison_cd_times_speed(np, v, mu / (rho * np.where(sph, d, 1.0))) * v,
                       out)
        out = np.where(law == CONSTANT_CD, area * cd_ * rho * v * v, out)
        for code, table in ((G1, G1_TABLE), (G7, G7_TABLE)):
            out = np.where(law == code, np.pi / (8.0 * bc) * rho * table(np, v / a_s) * v * v, out)
        return out - g

    grid = np.logspace(-6, 5, 221)[:, None] * np.ones(law.size)
    vals = accel(grid)
    pos = vals > 0
    first = np.argmax(pos, axis=0)
    found = pos.any(0)
    cols = np.arange(law.size)
    lo = grid[np.maximum(first - 1, 0), cols]
    hi = grid[first, cols]
    for _ in range(80):
        mid = np.sqrt(lo * hi)
        up = accel(mid[None, :])[0] > 0
        hi, lo = np.where(up, mid, hi), np.where(up, lo, mid)
    vt = np.where(found, np.sqrt(lo * hi), np.inf)
    return vt.reshape(shape) if shape else float(vt[0])
