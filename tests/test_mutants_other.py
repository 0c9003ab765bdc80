"""Tests written to kill mutants that survived `bash scripts/mutation.sh` (docs/mutation.md,
docs/mutation-other.md) in the rotating platforms and the Foucault pendulum: the paths drawn
for pictures, error fields, limits and array paths the model tests did not pin down.
References are independent: DOP853 integrations of the equation of motion in the rotating
frame, mpmath's elliptic integrals, or closed forms of the textbook."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotframe.core import InvalidInput, foucault, platform
from rotframe.core.constants import EARTH_ROTATION_RATE_RAD_S as OMEGA_EARTH
from rotframe.core.constants import STANDARD_GRAVITY_M_S2 as G0


def rotating_flight(omega, start, velocity, times, scale):
    """(x, y) at ``times`` of a free body in a plane turning at ``omega`` (ccw +), started at
    ``start`` with ``velocity`` (both in the turning frame): mln22's r̈ = −2Ω×ṙ − Ω×(Ω×r)."""

    def rhs(_t, state):
        x, y, vx, vy = state
        return [vx, vy, 2 * omega * vy + omega * omega * x, -2 * omega * vx + omega * omega * y]

    times = np.asarray(times, dtype=float)
    sol = solve_ivp(rhs, (0.0, float(times[-1])), [*start, *velocity], method="DOP853", rtol=1e-12,
                    atol=1e-13 * scale, t_eval=times)
    return sol.y[0], sol.y[1]


# ── platform: the turntable's paths ─────────────────────────────────────────


class TestTurntablePaths:
    SPEED, START, DIRECTION = 3.0, 0.5, 60.0  # a throw at 60° from the outward radial
    TIMES = np.linspace(0.0, 1.0, 11)

    def relative_velocity(self):
        d = math.radians(self.DIRECTION)
        return self.SPEED * math.cos(d), self.SPEED * math.sin(d)

    @pytest.mark.parametrize("omega", [0.7, -1.3])
    def test_platform_path_is_the_integrated_flight(self, omega):
        ground, (px, py), _first = platform.turntable_paths(self.TIMES, omega, self.SPEED, self.START,
                                                            self.DIRECTION)
        x, y = rotating_flight(omega, (self.START, 0.0), self.relative_velocity(), self.TIMES, 1.0)
        assert np.allclose(px, x, rtol=0, atol=1e-10) and np.allclose(py, y, rtol=0, atol=1e-10)
        # In the ground frame the puck runs straight at V = u + Ω a ŷ.
        ux, uy = self.relative_velocity()
        assert np.allclose(ground[0], self.START + ux * self.TIMES, rtol=0, atol=1e-14)
        assert np.allclose(ground[1], (uy + omega * self.START) * self.TIMES, rtol=0, atol=1e-14)

    @pytest.mark.parametrize("omega", [1e-3, -2e-3])
    def test_first_order_path_misses_the_flight_by_second_order_only(self, omega):
        """The first-order path r₀ + u t + Ω t² (u_y, −u_x) is the flight to O(Ω²): its error
        falls fourfold when Ω halves, and it is far below the Coriolis term itself."""
        errors = []
        for w in (omega, omega / 2):
            _g, _p, (fx, fy) = platform.turntable_paths(self.TIMES, w, self.SPEED, self.START, self.DIRECTION)
            x, y = rotating_flight(w, (self.START, 0.0), self.relative_velocity(), self.TIMES, 1.0)
            error = np.hypot(fx - x, fy - y)
            coriolis = abs(w) * self.TIMES**2 * self.SPEED
            assert np.all(error[1:] < 1e-2 * coriolis[1:])
            assert error[0] == 0.0  # t = 0: the start point itself
            errors.append(error[-1])
        assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.05)

    def test_first_order_path_at_rest_is_the_straight_throw(self):
        _g, _p, (fx, fy) = platform.turntable_paths(self.TIMES, 0.0, self.SPEED, self.START, self.DIRECTION)
        ux, uy = self.relative_velocity()
        assert np.allclose(fx, self.START + ux * self.TIMES, rtol=0, atol=1e-15)
        assert np.allclose(fy, uy * self.TIMES, rtol=0, atol=1e-15)


# ── platform: the station's paths and spin ──────────────────────────────────


class TestStationPaths:
    RADIUS, OMEGA, HEIGHT = 100.0, 0.3, 20.5

    def test_ball_starts_at_its_release_radius_and_lands_on_the_floor(self):
        s = platform.station(self.RADIUS, self.OMEGA, self.HEIGHT)
        (gx, gy), (sx, sy) = platform.station_paths(np.array([0.0, s.fall_time_s]), self.RADIUS, self.OMEGA,
                                                    self.HEIGHT)
        assert (gx[0], gy[0]) == (self.RADIUS - self.HEIGHT, 0.0) and (sx[0], sy[0]) == (gx[0], gy[0])
        assert math.hypot(gx[1], gy[1]) == pytest.approx(self.RADIUS, rel=1e-14)
        assert math.hypot(sx[1], sy[1]) == pytest.approx(self.RADIUS, rel=1e-14)

    def test_station_path_is_the_integrated_flight_for_whole_second_times(self):
        """Times given as integers (a list) give the same float path as floats: the release
        radius R − h = 79.5 m is not cut to an integer."""
        times = [0, 1, 2]
        (gx, gy), (sx, sy) = platform.station_paths(times, self.RADIUS, self.OMEGA, self.HEIGHT)
        r = self.RADIUS - self.HEIGHT
        x, y = rotating_flight(self.OMEGA, (r, 0.0), (0.0, 0.0), times, self.RADIUS)
        assert np.allclose(sx, x, rtol=0, atol=1e-9) and np.allclose(sy, y, rtol=0, atol=1e-9)
        assert list(gx) == [r, r, r] and np.allclose(gy, self.OMEGA * r * np.array(times), rtol=1e-15, atol=0)

    def test_paths_keep_the_shape_of_the_times(self):
        times = np.array([[0.0, 0.5], [1.0, 1.5]])
        (gx, gy), (sx, sy) = platform.station_paths(times, self.RADIUS, self.OMEGA, self.HEIGHT)
        assert gx.shape == gy.shape == sx.shape == sy.shape == (2, 2)
        one = platform.station_paths(np.array([1.5]), self.RADIUS, self.OMEGA, self.HEIGHT)
        assert sx[1, 1] == one[1][0][0] and sy[1, 1] == one[1][1][0]


@pytest.mark.parametrize("radius, gravity, name", [(0.0, 9.81, "radius_m"), (-5.0, 9.81, "radius_m"),
                                                   (math.inf, 9.81, "radius_m"), (100.0, 0.0, "gravity_m_s2"),
                                                   (100.0, math.nan, "gravity_m_s2")])
def test_station_spin_names_the_bad_argument(radius, gravity, name):
    with pytest.raises(InvalidInput) as caught:
        platform.station_spin(radius, gravity)
    assert caught.value.parameter == name
    with pytest.raises(InvalidInput) as caught:
        platform.station_spin(np.array([100.0, radius]), np.array([9.81, gravity]))
    assert caught.value.parameter == name and caught.value.index == (1,)


def test_station_spin_gives_the_asked_floor_gravity():
    for radius, g in ((100.0, 9.81), (2e3, 3.7), (0.5, 1e-3)):
        spin = platform.station_spin(radius, g)
        assert platform.station(radius, spin, 0.25 * radius).spin_gravity_m_s2 == pytest.approx(g, rel=1e-14)


# ── Foucault: the linear paths ──────────────────────────────────────────────

def linear_swing(x0, push, big_omega, omega_z, times):
    """q̈ + 2iω_z q̇ + Ω²q = 0 integrated (DOP853): released at x₀ (south) with B Ω due east."""

    def rhs(_t, y):
        x, yy, vx, vy = y
        return [vx, vy, 2 * omega_z * vy - big_omega**2 * x, -2 * omega_z * vx - big_omega**2 * yy]

    times = np.asarray(times, dtype=float)
    sol = solve_ivp(rhs, (0.0, float(times[-1])), [x0, 0.0, 0.0, push * big_omega], method="DOP853",
                    rtol=1e-12, atol=1e-14 * x0, t_eval=times)
    return sol.y[0], sol.y[1]


class TestFoucaultPaths:
    TIMES = np.linspace(0.0, 40.0, 161)

    @pytest.mark.parametrize("lat, push", [(35.0, 0.03), (-35.0, -0.02), (0.0, 0.01), (90.0, 0.0)])
    def test_exact_path_with_a_push_is_the_integrated_swing(self, lat, push):
        length, x0, g, w = 4.0, 0.3, 3.7, 0.02  # a sped-up planet: ω_z/Ω ≈ 0.01
        omega_z = w * math.sin(math.radians(lat))
        x, y = foucault.path_exact(self.TIMES, length, lat, x0, g, w, minor_m=push)
        ref_x, ref_y = linear_swing(x0, push, math.sqrt(g / length), omega_z, self.TIMES)
        assert np.max(np.hypot(x - ref_x, y - ref_y)) < 1e-9 * x0

    def test_defaults_are_a_one_metre_swing_on_the_earth(self):
        """Defaults: x₀ = 1 m, standard gravity, the Earth's sidereal rate, no push."""
        length, lat = 67.0, 48.85
        big_omega, omega_z = math.sqrt(G0 / length), OMEGA_EARTH * math.sin(math.radians(lat))
        ref_x, ref_y = linear_swing(1.0, 0.0, big_omega, omega_z, self.TIMES)
        x, y = foucault.path_exact(self.TIMES, length, lat)
        assert np.max(np.hypot(x - ref_x, y - ref_y)) < 1e-9
        ax, ay = foucault.path_approx(self.TIMES, length, lat)
        swing = np.cos(big_omega * self.TIMES)  # x₀ cos Ωt e^{−iω_z t}, x₀ = 1
        assert np.allclose(ax, swing * np.cos(omega_z * self.TIMES), rtol=0, atol=1e-14)
        assert np.allclose(ay, -swing * np.sin(omega_z * self.TIMES), rtol=0, atol=1e-14)
        d = foucault.path_difference(self.TIMES, length, lat)
        assert np.allclose(d, np.hypot(ref_x - ax, ref_y - ay), rtol=1e-6, atol=1e-12)

    @pytest.mark.parametrize("lat", [30.0, -60.0])
    def test_approximate_path_and_difference_pass_every_argument_on(self, lat):
        length, x0, g, w = 2.0, 0.4, 24.8, 0.05
        big_omega, omega_z = math.sqrt(g / length), w * math.sin(math.radians(lat))
        ax, ay = foucault.path_approx(self.TIMES, length, lat, x0, g, w)
        swing = x0 * np.cos(big_omega * self.TIMES)
        assert np.allclose(ax, swing * np.cos(omega_z * self.TIMES), rtol=0, atol=1e-14 * x0)
        assert np.allclose(ay, -swing * np.sin(omega_z * self.TIMES), rtol=0, atol=1e-14 * x0)
        ref_x, ref_y = linear_swing(x0, 0.0, big_omega, omega_z, self.TIMES)
        d = foucault.path_difference(self.TIMES, length, lat, x0, g, w)
        expected = np.hypot(ref_x - ax, ref_y - ay)
        assert np.all(np.abs(d - expected) <= 1e-9 * x0)
        assert np.max(d) > 1e-3 * x0  # of order ω_z/Ω x₀: not a difference of rounding

    def test_float_times_give_floats_equal_to_the_array_path(self):
        args = (3.0, -20.0, 0.2, 9.7, 0.01)
        arrays = foucault.path_exact(np.array([0.0, 7.5]), *args, minor_m=0.05)
        x, y = foucault.path_exact(7.5, *args, minor_m=0.05)
        assert type(x) is float and type(y) is float
        assert (x, y) == (pytest.approx(arrays[0][1], rel=1e-14, abs=0), pytest.approx(arrays[1][1], rel=1e-14, abs=0))
        assert foucault.path_exact(0.0, *args, minor_m=0.05) == (0.2, 0.0)
        d = foucault.path_difference(7.5, *args)
        assert type(d) is float and d == pytest.approx(foucault.path_difference(np.array([7.5]), *args)[0],
                                                       rel=1e-14, abs=0)

    def test_on_the_equator_the_swing_stays_in_its_plane(self):
        x, y = foucault.path_exact(self.TIMES, 9.80665, 0.0, 0.5)
        assert np.all(y == 0.0) and np.allclose(x, 0.5 * np.cos(self.TIMES), rtol=0, atol=1e-15)
        assert np.all(foucault.path_difference(self.TIMES, 9.80665, 0.0, 0.5) == 0.0)

    @pytest.mark.parametrize("call, name", [
        (lambda f: f(1.0, 0.0, 45.0), "length_m"), (lambda f: f(1.0, -2.0, 45.0), "length_m"),
        (lambda f: f(1.0, math.inf, 45.0), "length_m"), (lambda f: f(1.0, 2.0, 90.5), "lat_deg"),
        (lambda f: f(1.0, 2.0, -91.0), "lat_deg"), (lambda f: f(1.0, 2.0, 45.0, 1.0, 0.0), "g_m_s2"),
        (lambda f: f(1.0, 2.0, 45.0, 1.0, math.nan), "g_m_s2")])
    @pytest.mark.parametrize("function", ["path_exact", "path_approx", "path_difference"])
    def test_bad_path_arguments_are_named(self, call, name, function):
        with pytest.raises(InvalidInput) as caught:
            call(getattr(foucault, function))
        assert caught.value.parameter == name

    def test_bad_array_argument_is_named_with_its_index(self):
        with pytest.raises(InvalidInput) as caught:
            foucault.path_exact(1.0, np.array([2.0, 3.0, -1.0]), 45.0)
        assert caught.value.parameter == "length_m" and caught.value.index == (2,)
        with pytest.raises(InvalidInput) as caught:
            foucault.path_exact(1.0, 2.0, np.array([10.0, 95.0]))
        assert caught.value.parameter == "lat_deg" and caught.value.index == (1,)

    @pytest.mark.parametrize("push", [math.nan, math.inf])
    def test_a_push_that_is_not_finite_is_refused(self, push):
        with pytest.raises(InvalidInput) as caught:
            foucault.path_exact(1.0, 2.0, 45.0, minor_m=push)
        assert caught.value.parameter == "minor_m"


# ── Foucault: Airy's precession ─────────────────────────────────────────────


class TestAiryRate:
    def test_is_three_eighths_omega_a_b_over_l_squared_against_the_sense(self):
        for length, a, b, g in ((67.0, 3.0, 0.01, 9.81), (2.0, 0.3, -0.02, 3.7), (10.0, 1.0, 0.0, 9.80665)):
            rate = foucault.airy_rate(length, a, b, g)
            assert rate == pytest.approx(-0.375 * math.sqrt(g / length) * a * b / length**2, rel=1e-14, abs=0)
            assert math.copysign(1.0, rate) == -math.copysign(1.0, b) or b == 0.0
        assert foucault.airy_rate(67.0, 3.0, 0.01) == foucault.airy_rate(67.0, 3.0, 0.01, G0)

    def test_arrays_equal_scalar_calls(self):
        a = np.array([0.1, 1.0, 2.5])
        rates = foucault.airy_rate(5.0, a, 0.05, 9.8)
        assert [float(r) for r in rates] == [pytest.approx(foucault.airy_rate(5.0, float(v), 0.05, 9.8), rel=1e-15, abs=0)
                                             for v in a]

    @pytest.mark.parametrize("args, name", [
        ((0.0, 1.0, 0.1), "length_m"), ((math.inf, 1.0, 0.1), "length_m"), ((5.0, 0.0, 0.1), "major_m"),
        ((5.0, math.nan, 0.1), "major_m"), ((5.0, 1.0, math.inf), "minor_m"), ((5.0, 1.0, 0.1, -9.8), "g_m_s2"),
        ((5.0, 1.0, 0.1, math.inf), "g_m_s2")])
    def test_bad_arguments_are_named(self, args, name):
        with pytest.raises(InvalidInput) as caught:
            foucault.airy_rate(*args)
        assert caught.value.parameter == name


# ── Foucault: the real pendulum, every field against mpmath ─────────────────

import mpmath  # noqa: E402

_MP = mpmath.mp.clone() if hasattr(mpmath.mp, "clone") else None


def apsis_turn(u0, kappa, duration):
    """α(t) of dα/dt = u, u² = u₀² + 2κ sin²α, α(0) = 0, integrated (DOP853), sign of u₀."""
    if u0 == 0.0 or duration == 0.0:
        return 0.0
    sign = math.copysign(1.0, u0)
    sol = solve_ivp(lambda _t, a: [sign * math.sqrt(u0 * u0 + 2.0 * kappa * math.sin(a[0]) ** 2)],
                    (0.0, duration), [0.0], method="DOP853", rtol=1e-12, atol=1e-14)
    return float(sol.y[0, -1])


def pendulum_reference(length, lat, x0, duration, g, w, push):
    """The module docstring's formulas, evaluated with mpmath's K(m) and E(m) at 30 digits and
    the apsis line's turn integrated: a dict of the FoucaultResult fields."""
    with mpmath.workdps(30):
        mp = mpmath.mpf
        s, c = mpmath.sinpi(mp(lat) / 180), mpmath.cospi(mp(lat) / 180)
        big = mpmath.sqrt(mp(g) / length)
        wz, wh = mp(w) * s, mp(w) * c
        ratio = mp(x0) / length
        theta0 = mpmath.asin(ratio)
        m = mpmath.sin(theta0 / 2) ** 2
        k, e = mpmath.ellipk(m), mpmath.ellipe(m)
        s_ke = 1 - e / k
        f = (m + s_ke - 2 * m * s_ke) / (4 * m * (1 - m))
        p = ((1 - 2 * m) * e + m * k) / k
        tilt = theta0 - mpmath.sin(theta0) * mpmath.cos(theta0)
        l2 = mp(length) ** 2
        h_rest, h_push, h_tilt = wz * x0 * x0, x0 * mp(push) * big, wh * l2 * tilt
        h = h_rest + h_push + h_tilt
        airy = -f * h / l2
        kappa = float(mp(2) / 3 * f * f * wh * wh * ratio * ratio)
        u0, u0_rest = float(-wz + f * h / l2), float(-wz + f * (h_rest + h_tilt) / l2)
        deg_h = 180 / mpmath.pi * 3600
        values = dict(
            swing_frequency_rad_s=big, swing_period_s=2 * mpmath.pi / big,
            shifted_frequency_rad_s=mpmath.sqrt(big * big + wz * wz), precession_rate_rad_s=wz,
            precession_rate_deg_h=wz * deg_h, plane_rotation_deg=wz * duration * 180 / mpmath.pi,
            minor_axis_m=(wz * x0 + push * big) / mpmath.sqrt(big * big + wz * wz), duration_s=mp(duration),
            perturbation=abs(wz) / big, amplitude_angle_deg=theta0 * 180 / mpmath.pi,
            swing_period_finite_s=4 * k / big, period_effect=2 * k / mpmath.pi - 1,
            precession_rate_rest_first_deg_h=wz * (1 - mp(3) / 8 * ratio**2) * deg_h,
            precession_rate_rest_deg_h=wz * p * deg_h, minor_m=mp(push), ellipse_minor_m=h / (big * x0),
            airy_rate_deg_h=airy * deg_h, amplitude_effect=p - 1)
        values = {name: float(v) for name, v in values.items()}
        values["precession_period_h"] = math.inf if wz == 0 else float(2 * mpmath.pi / abs(wz) / 3600)
        values["sense"] = float(mpmath.sign(wz))
        values["airy_sense"] = float(mpmath.sign(airy))
        values["precession_period_solar_day_h"] = (math.inf if s == 0 or w == 0
                                                   else float(24 * mp(OMEGA_EARTH) / abs(mp(w)) / abs(s)))
        turn = apsis_turn(u0, kappa, duration)
        total = -turn / duration if duration > 0 else -u0
        total_rest = -apsis_turn(u0_rest, kappa, duration) / duration if duration > 0 else -u0_rest
        values.update(plane_rotation_total_deg=math.degrees(-turn), precession_rate_total_deg_h=total * float(deg_h),
                      sense_total=float(np.sign(total)),
                      precession_period_total_h=math.inf if total == 0 else 2 * math.pi / abs(total) / 3600)

        def relative(change):
            if wz != 0:
                return float(change / wz)
            return math.inf if change > 0 else -math.inf if change < 0 else 0.0

        values.update(ellipse_effect=relative(-f * h_push / l2), horizontal_rotation_effect=relative(-f * h_tilt / l2),
                      anisotropy_effect=relative(total - (wz + airy)))
        rest_effect = abs(relative(total_rest - wz))
        budget = float(f * big * x0 / l2)
        for name, fraction in (("max_minor_axis_1pct_m", 0.01), ("max_minor_axis_10pct_m", 0.10)):
            values[name] = max(fraction - rest_effect, 0.0) * float(abs(wz)) / budget
        return values, float(wz)


class TestFoucaultAgainstMpmath:
    # (length, lat, x0, duration, g, ω, push): the Panthéon; a sped-up southern planet with a
    # wide swing and a push; the equator with a small swing (x − sin x by its series); the
    # pole of a planet turning clockwise, a wide swing (x − sin x directly), no duration.
    CASES = [(67.0, 48.85, 3.35, None, G0, OMEGA_EARTH, None),
             (10.0, -30.0, 2.0, 3600.0, 9.81, 1e-3, 0.05),
             (5.0, 0.0, 0.5, 1000.0, 3.7, 2e-4, -0.01),
             (1.0, 90.0, 0.6, None, 9.8, -5e-4, 0.0),
             (3.0, 10.0, 0.9, 0.0, 9.8, 3e-3, 0.2),
             # a fast-turning planet over half a second: the mean rate is the turn / 0.5 s,
             # not the rate at the start (they differ by κt²/3 ≈ 2e-6 here)
             (3.0, 10.0, 0.9, 0.5, 9.8, 0.05, 0.2)]
    LOOSE = {"anisotropy_effect", "max_minor_axis_1pct_m", "max_minor_axis_10pct_m"}

    @pytest.mark.parametrize("case", CASES)
    def test_every_field(self, case):
        length, lat, x0, duration, g, w, push = case
        result = foucault.foucault(length, lat, x0, duration, g, w, push)
        span = 2 * math.pi / abs(w) if duration is None else duration
        expected, wz = pendulum_reference(length, lat, x0, span, g, w, 0.0 if push is None else push)
        assert set(expected) == set(result._fields)
        for name, value in expected.items():
            got = getattr(result, name)
            if math.isinf(value) or value == 0.0:
                assert got == value, name
            elif name in self.LOOSE:  # small differences of integrated turns
                scale = 1e-7 * (1.0 if name == "anisotropy_effect" else x0)
                assert got == pytest.approx(value, rel=1e-5, abs=scale), name
            elif name.startswith(("precession_rate_total", "plane_rotation_total", "precession_period_total")):
                assert got == pytest.approx(value, rel=1e-9, abs=0), name
            else:
                assert got == pytest.approx(value, rel=1e-12, abs=1e-300), name

    def test_arrays_equal_scalar_calls_field_by_field(self):
        cases = [c for c in self.CASES if c[3] is not None]  # a common duration per call is not needed
        columns = [np.array(v, dtype=float) for v in zip(*cases)]
        arrays = foucault.foucault(*columns)
        for k, case in enumerate(cases):
            one = foucault.foucault(*case)
            for name, value in zip(one._fields, one):
                assert getattr(arrays, name)[k] == pytest.approx(value, rel=1e-13, abs=1e-300), name

    def test_the_push_limits_keep_the_total_within_their_fraction(self):
        length, lat, x0 = 67.0, 48.85, 3.35
        r = foucault.foucault(length, lat, x0)
        for limit, fraction in ((r.max_minor_axis_1pct_m, 0.01), (r.max_minor_axis_10pct_m, 0.10)):
            assert 0 < limit < x0
            changes = [abs(foucault.foucault(length, lat, x0, minor_m=push).precession_rate_total_deg_h
                           / r.precession_rate_deg_h - 1) for push in (limit, -limit)]
            # the push that adds to the amplitude's slowing reaches the fraction; the other stays inside
            assert max(changes) == pytest.approx(fraction, rel=2e-3) and min(changes) < fraction
        wide = foucault.foucault(10.0, 45.0, 5.0)  # the amplitude alone changes the rate by > 10 %
        assert wide.max_minor_axis_1pct_m == 0.0 and wide.max_minor_axis_10pct_m == 0.0



class TestFoucaultTinySwings:
    """Tiny amplitudes (x₀/L down to where m = sin²(θ₀/2) leaves the floats): the period's
    change 2K/π − 1 ≈ m/4 keeps its digits, and nothing divides 0 by 0."""

    @pytest.mark.parametrize("x0", [1e-15, 1e-9, 3e-7])
    def test_the_period_effect_of_a_tiny_swing(self, x0):
        # x₀/L = 1.5e-17: c₀ = sin(θ₀/2) is below the AGM's stop, but c₁ = c₀²/4a₁ is the
        # whole of 1 − AGM. mpmath at 80 digits: 2K/π − 1 ≈ 1e-35 keeps 45 of them.
        with mpmath.workdps(80):
            m = mpmath.sin(mpmath.asin(mpmath.mpf(x0) / 67) / 2) ** 2
            want = float(2 * mpmath.ellipk(m) / mpmath.pi - 1)
        one = foucault.foucault(67.0, 48.85, x0)
        assert one.period_effect == pytest.approx(want, rel=1e-13, abs=0)
        both = foucault.foucault(67.0, 48.85, np.array([x0, 3.35]))
        assert both.period_effect[0] == pytest.approx(want, rel=1e-13, abs=0)

    @pytest.mark.parametrize("x0", [1e-150, 1e-160, 1e-170])
    def test_a_swing_whose_m_underflows_has_the_small_swing_limits(self, x0):
        # m ≈ (x₀/2L)² is subnormal or 0 here: Airy's factor F is its limit 3/8.
        with np.errstate(divide="raise", invalid="raise"):  # underflow is expected
            for r in (foucault.foucault(67.0, 48.85, x0), foucault.foucault(67.0, 48.85, np.array([x0, 3.35]))):
                fields = {name: float(np.ravel(value)[0]) for name, value in r._asdict().items()}
                assert not any(math.isnan(v) for v in fields.values())
                wz = fields["precession_rate_deg_h"]
                assert fields["precession_rate_rest_deg_h"] == wz
                assert fields["precession_rate_total_deg_h"] == pytest.approx(wz, rel=1e-15)
                # 1 − P ≈ (3/2) m and 2K/π − 1 ≈ m/4, m ≈ (x₀/2L)²: subnormal or 0.
                m = (x0 / 134.0) ** 2
                assert -1.51 * m - 1e-320 <= fields["amplitude_effect"] <= 0.0
                assert 0.0 <= fields["period_effect"] <= 0.26 * m + 1e-320
                # Airy: −F h/L² with h ≈ ω_z x₀² + (2/3) ω_h x₀³/L, F = 3/8.
                assert abs(fields["airy_rate_deg_h"]) <= 0.375 * abs(wz) * (x0 / 67.0) ** 2 * 1.01 + 1e-300



class TestFoucaultLimitsAndErrors:
    def test_x_minus_sin_keeps_its_digits_on_both_sides_of_the_switch(self):
        # θ₀ − sin θ₀ cos θ₀ = ½(2θ₀ − sin 2θ₀): by its series below 2θ₀ = 0.5, directly above.
        theta = np.concatenate([np.linspace(0.02, 0.2499999, 120), np.linspace(0.25, 0.8, 60)])
        ratios = np.sin(theta)
        got = foucault.amplitude_functions(np, ratios)[5]
        with mpmath.workdps(50):
            for r, value in zip(ratios, got):
                th = mpmath.asin(mpmath.mpf(float(r)))
                want = th - mpmath.sin(th) * mpmath.cos(th)
                assert abs((value - want) / want) <= 3e-15, r

    def test_a_planet_turning_at_one_radian_per_second_has_its_sidereal_day(self):
        r = foucault.foucault(1.0, 30.0, 0.1, None, 9.8, 1.0)
        assert r.duration_s == 2 * math.pi
        assert r.plane_rotation_deg == pytest.approx(360.0 * 0.5, rel=1e-15)

    NOMINAL = dict(length_m=5.0, lat_deg=45.0, amplitude_m=1.0, duration_s=100.0, g_m_s2=9.8,
                   omega_rad_s=7e-5, minor_m=0.0)

    @pytest.mark.parametrize("change, name, value, accepted", [
        (dict(duration_s=None, omega_rad_s=0.0), "duration_s", 0.0, "given when omega_rad_s is 0"),
        (dict(length_m=0.0), "length_m", 0.0, ""),
        (dict(amplitude_m=-1.0), "amplitude_m", -1.0, ""),
        (dict(amplitude_m=5.0), "amplitude_m", 5.0, "less than the length (x₀ < L)"),
        (dict(duration_s=-1.0), "duration_s", -1.0, "a finite number >= 0"),
        (dict(duration_s=math.inf), "duration_s", math.inf, ""),
        (dict(g_m_s2=0.0), "g_m_s2", 0.0, ""),
        (dict(omega_rad_s=math.nan), "omega_rad_s", math.nan, ""),
        (dict(minor_m=math.inf), "minor_m", math.inf, ""),
    ])
    def test_each_refusal_names_its_option_and_value(self, change, name, value, accepted):
        args = {**self.NOMINAL, **change}
        error = refused(lambda: foucault.foucault(**args), name, value, accepted)
        assert error.accepted

    def test_a_push_wider_than_the_swing_names_both(self):
        with pytest.raises(InvalidInput) as caught:
            foucault.foucault(**{**self.NOMINAL, "minor_m": -1.5})
        assert caught.value.parameters == ("minor_m", "amplitude_m") and caught.value.value == (-1.5, 1.0)
        assert caught.value.accepted == "a minor half-axis: |minor_m| at most amplitude_m"


# ── platform: limits, error fields, accuracy ────────────────────────────────


def refused(call, name, value, accepted):
    """The call raises InvalidInput naming ``name``, with the offending ``value`` and an
    ``accepted`` text that contains the given words."""
    with pytest.raises(InvalidInput) as caught:
        call()
    error = caught.value
    assert error.parameter == name
    if isinstance(value, float) and math.isnan(value):
        assert math.isnan(error.value)
    else:
        assert error.value == value
    assert accepted in error.accepted
    return error


class TestPlatformLimits:
    def test_spin_limit_is_inclusive_either_way(self):
        for spin in (1000.0, -1000.0):
            assert platform.turntable(spin, 1.0, 1.0).exits == 1.0
            assert platform.station(100.0, spin, 1.0).omega_rad_s == spin
        too_fast = math.nextafter(1000.0, math.inf)
        refused(lambda: platform.turntable(too_fast, 1.0, 1.0), "omega_rad_s", too_fast,
                "an angular speed of at most 1000 rad/s either way")
        refused(lambda: platform.station(100.0, -too_fast, 1.0), "omega_rad_s", -too_fast, "at most 1000 rad/s")
        refused(lambda: platform.turntable(math.nan, 1.0, 1.0), "omega_rad_s", math.nan, "a finite number")

    def test_turntable_radius_and_speed_limits(self):
        assert platform.turntable(0.0, 1e7, 1.0).exit_time_s == pytest.approx(2e7, rel=1e-15)
        assert platform.turntable(0.0, 1.0, 1e8).exit_time_s == pytest.approx(2e-8, rel=1e-15)
        for radius in (math.nextafter(1e7, math.inf), 1e7 + 0.5):
            refused(lambda: platform.turntable(0.1, radius, 1.0), "radius_m", radius, "a radius of at most 1e7 m")
        for speed in (math.nextafter(1e8, math.inf), 1e8 + 0.5):
            refused(lambda: platform.turntable(0.1, 1.0, speed), "speed_m_s", speed, "a speed of at most 1e8 m/s")

    def test_turntable_start_and_direction_errors(self):
        refused(lambda: platform.turntable(0.1, 1.0, 1.0, 0.5, math.nan), "direction_deg", math.nan, "finite")
        refused(lambda: platform.turntable(0.1, 1.0, 1.0, math.inf), "from_m", math.inf, "finite")
        refused(lambda: platform.turntable(0.1, 1.0, 1.0, -0.25), "from_m", -0.25,
                "a start radius from 0 to the platform's radius")
        refused(lambda: platform.turntable(0.1, 1.0, 1.0, 1.5), "from_m", 1.5, "from 0 to the platform's radius")
        outward = "a throw pointing inward (direction between 90 and 270 degrees) from the rim"
        refused(lambda: platform.turntable(0.1, 2.0, 1.0, 2.0, 30.0), ("from_m", "direction_deg"), (2.0, 30.0), outward)
        error = refused(lambda: platform.turntable(0.1, 2.0, 1.0, np.array([1.0, 2.0, 2.0]),
                                                   np.array([180.0, 180.0, 90.0])),
                        ("from_m", "direction_deg"), (2.0, 90.0), outward)
        assert error.index == (2,)

    def test_default_throw_is_straight_in_from_the_rim(self):
        r = platform.turntable(0.0, 2.0, 4.0)
        assert (r.aim_x_m, r.aim_y_m) == (-2.0, 0.0) and r.aim_time_s == 1.0
        assert r == platform.turntable(0.0, 2.0, 4.0, 2.0, 180.0)

    def test_exit_time_of_a_throw_outward_near_the_rim_keeps_its_digits(self):
        """Just inside the rim, thrown outward: the root is (R − a)/v, tiny against a/v; the
        root formula that subtracts two nearly equal numbers would keep only 7 digits."""
        for radius, speed in ((1.7, 0.37), (2.9, 0.3), (1.3, 3.1)):  # r₀·V below 1 and above
            a = radius * (1.0 - 1e-9)  # R − a is then exact (Sterbenz)
            r = platform.turntable(0.0, radius, speed, a, 0.0)
            assert r.exit_time_s == pytest.approx((radius - a) / speed, rel=1e-13, abs=0)
            assert r.aim_time_s == pytest.approx((radius - a) / speed, rel=1e-13, abs=0)

    def test_array_turntable_is_floats_equal_to_scalar_calls(self):
        cases = [(0.5, 2.0, 3.0, 1.0, 30.0), (-2.0, 1.0, 0.5, 0.0, 0.0), (1.0, 3.0, 2.0, 3.0, 200.0)]
        arrays = platform.turntable(*(np.array(c, dtype=float) for c in zip(*cases)))
        for name in arrays._fields:
            assert getattr(arrays, name).dtype == np.float64, name
        for k, case in enumerate(cases):
            for name, value in zip(arrays._fields, platform.turntable(*case)):
                assert getattr(arrays, name)[k] == pytest.approx(value, rel=1e-14, abs=1e-15), name


class TestStationFields:
    @pytest.mark.parametrize("radius, omega, height", [(100.0, 0.3, 20.0), (250.0, 0.2, 150.0)])
    def test_every_geometric_field_against_the_integrated_fall(self, radius, omega, height):
        from test_core_platform import integrate_rotating  # mln22's equation in the rotating frame, DOP853

        r = radius - height
        t, x, y = integrate_rotating(omega, (r, 0.0), (0.0, 0.0), radius)
        result = platform.station(radius, omega, height)
        assert result.fall_time_s == pytest.approx(t, rel=1e-9)
        assert result.release_radius_m == r and result.ground_speed_m_s == pytest.approx(omega * r, rel=1e-15)
        assert result.turn_deg == pytest.approx(math.degrees(omega * t), rel=1e-9)
        assert result.landing_angle_deg == pytest.approx(math.degrees(math.atan2(y, x)), rel=1e-8)
        ground = math.atan2(y, x) + omega * t  # the landing point seen from the ground
        assert result.ground_angle_deg == pytest.approx(math.degrees(ground), rel=1e-9)
        assert result.ground_angle_deg == pytest.approx(math.degrees(math.acos(r / radius)), rel=1e-13, abs=0)
        assert result.omega_rad_s == omega and result.perturbation == height / radius
        assert platform.station(radius, -omega, height).omega_rad_s == -omega

    @pytest.mark.parametrize("radius, height", [(1.0, 1e-6), (1e3, 1e-4), (1.0, 0.004962809790010864), (1.0, 0.2)])
    def test_spinward_arc_against_mpmath(self, radius, height):
        """R (arctan q − q): the series below q = 0.1 (arctan q − q cancels there) and the
        direct form from q = 0.1 on; 1.0 − 1/√1.01 rounded is the float height whose q is
        exactly 0.1 in the code's own arithmetic: the boundary itself."""
        import mpmath

        r = platform.station(radius, 0.5, height)
        q_float = math.sqrt(height * (2 * radius - height)) / (radius - height)
        with mpmath.workdps(40):
            h, big = mpmath.mpf(height), mpmath.mpf(radius)
            q = mpmath.sqrt(h * (2 * big - h)) / (big - h)
            expected = float(big * (mpmath.atan(q) - q))
        assert r.spinward_m == pytest.approx(expected, rel=1e-13, abs=0)
        if height == 0.004962809790010864:
            assert q_float == 0.1

    def test_station_errors_name_value_and_accepted(self):
        refused(lambda: platform.station(100.0, 0.0, 1.0), "omega_rad_s", 0.0, "a nonzero angular speed")
        assert platform.station(1e8, 1e-4, 1.0).release_radius_m == 1e8 - 1.0
        for radius in (math.nextafter(1e8, math.inf), 1e8 + 0.5):
            refused(lambda: platform.station(radius, 1e-4, 1.0), "radius_m", radius, "a radius of at most 1e8 m")
        refused(lambda: platform.station(100.0, 0.3, 100.0), "height_m", 100.0, "a height below the radius")


class TestFoucaultWithoutRotation:
    """A planet that does not turn (ω = 0): no precession, no Airy term, so both senses are 0
    (neither clockwise nor counter-clockwise), the periods infinite and the plane unturned,
    for plain numbers and arrays alike (kills `_sign` 7, 16, 17, 20, `_plane_turn_66`,
    `foucault_310`: sign(0) made ±1, a still plane turned by a radian, a finite period)."""

    def test_nothing_turns(self):
        one = foucault.foucault(67.0, 48.85, 3.35, omega_rad_s=0.0, duration_s=3600.0)
        many = foucault.foucault(np.array([67.0, 67.0]), np.array([48.85, -10.0]), 3.35, omega_rad_s=0.0,
                                 duration_s=3600.0)
        for r in (one, many):
            assert np.all(np.asarray(r.airy_sense) == 0) and np.all(np.asarray(r.sense_total) == 0)
            assert np.all(np.asarray(r.sense) == 0)
            assert np.all(np.isinf(r.precession_period_total_h)) and np.all(np.isinf(r.precession_period_h))
            assert np.all(np.asarray(r.plane_rotation_total_deg) == 0) and np.all(np.asarray(r.airy_rate_deg_h) == 0)
        # A turning one, for contrast: the signs are those of the rates.
        turning = foucault.foucault(67.0, -30.0, 3.35)
        assert turning.sense_total == -1 and turning.airy_sense == 1 and turning.precession_period_total_h > 0


class TestFoucaultDefaultsAndSolarDay:
    """Run 4's survivors of `foucault`: the default release distance (1 m, as the path functions'
    `amplitude_m=1.0`) and the solar-day period's two edges, a planet that does not turn (no
    day at all: infinite) and one turning at exactly 1 rad/s (a day of 24 h·Ω_E/1 rad/s, not
    infinite; kills `foucault_1`: a 2 m default, and `foucault_215`: `ω != 1` for `ω != 0`)."""

    def test_the_default_swing_is_released_one_metre_out(self):
        expected, _wz = pendulum_reference(67.0, 48.85, 1.0, 2 * math.pi / OMEGA_EARTH, G0, OMEGA_EARTH, 0.0)
        got = foucault.foucault(67.0, 48.85)
        for name in ("amplitude_angle_deg", "period_effect", "precession_rate_rest_deg_h", "ellipse_minor_m",
                     "airy_rate_deg_h", "swing_period_finite_s"):
            assert getattr(got, name) == pytest.approx(expected[name], rel=1e-12, abs=1e-300), name
        assert got.amplitude_angle_deg == pytest.approx(math.degrees(math.asin(1.0 / 67.0)), rel=1e-14)

    @pytest.mark.parametrize("lat", [48.85, -30.0])
    def test_the_solar_day_period_at_the_edges_of_the_rotation(self, lat):
        still = foucault.foucault(67.0, lat, 3.35, omega_rad_s=0.0, duration_s=3600.0)
        assert math.isinf(still.precession_period_solar_day_h)
        fast = foucault.foucault(1.0, lat, 0.1, 10.0, 9.8, 1.0)
        # 24 h scaled by Ω_E/ω, divided by |sin λ| (the plane's period in the planet's solar days' hours)
        want = 24.0 * OMEGA_EARTH / 1.0 / abs(math.sin(math.radians(lat)))
        assert fast.precession_period_solar_day_h == pytest.approx(want, rel=1e-14, abs=0)
        both = foucault.foucault(np.array([67.0, 1.0]), lat, np.array([3.35, 0.1]), 10.0, 9.8, np.array([0.0, 1.0]))
        assert math.isinf(both.precession_period_solar_day_h[0])
        assert both.precession_period_solar_day_h[1] == pytest.approx(want, rel=1e-14, abs=0)


class TestFoucaultTinySwingAiry:
    """Airy's term of a tiny swing, where F is taken from its series (m below 1e-17): the
    rate −F h/L² against mpmath's K(m) and E(m) at 80 digits, F = (m + S − 2mS)/(4m(1 − m)),
    S = 1 − E/K (kills `amplitude_functions_77`: F's limit 3/8 made 11/8; the test of the
    underflowing swings above only bounds the term)."""

    @pytest.mark.parametrize("x0", [1e-9, 3e-7])
    def test_the_airy_rate(self, x0):
        length, lat = 67.0, 48.85
        with mpmath.workdps(80):
            theta0 = mpmath.asin(mpmath.mpf(x0) / length)
            m = mpmath.sin(theta0 / 2) ** 2
            s_ke = 1 - mpmath.ellipe(m) / mpmath.ellipk(m)
            f = (m + s_ke - 2 * m * s_ke) / (4 * m * (1 - m))
            lam = mpmath.radians(mpmath.mpf(lat))
            wz, wh = OMEGA_EARTH * mpmath.sin(lam), OMEGA_EARTH * mpmath.cos(lam)
            tilt = theta0 - mpmath.sin(theta0) * mpmath.cos(theta0)
            h = wz * mpmath.mpf(x0) ** 2 + wh * length ** 2 * tilt
            want = float(-f * h / length ** 2 * 180 / mpmath.pi * 3600)
            assert m < 1e-17
        for r in (foucault.foucault(length, lat, x0), foucault.foucault(length, lat, np.array([x0, 3.35]))):
            assert float(np.ravel(r.airy_rate_deg_h)[0]) == pytest.approx(want, rel=1e-12, abs=0)
