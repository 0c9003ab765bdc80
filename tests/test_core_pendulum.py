"""The real Foucault pendulum: finite amplitude, Airy's precession, the nonlinear
integration (rotframe.core.pendulum) and the issue's figures.

Independent references here: SciPy's special functions (ellipk, ellipe,
ellipj), SciPy's Python DOP853 (solve_ivp) on the plane pendulum and on the
spherical pendulum written in the *inertial* frame (gravity turning with the
Earth, tension from the constraint), with none of the core's formulas.
"""

import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.special import ellipe, ellipj, ellipk

from rotframe.core import InvalidInput, foucault, pendulum
from rotframe.core._backend import ScalarMath
from rotframe.core.constants import EARTH_ROTATION_RATE_RAD_S as OMEGA, SIDEREAL_DAY_S

G = 9.80665
PANTHEON_LAT = 48 + 50 / 60 + 46 / 3600  # 48°50′46″N
PANTHEON_L = 67.0
DEG_H = 180 / math.pi * 3600  # (deg/h) per (rad/s)


def omega_z(lat, w=OMEGA):
    return w * math.sin(math.radians(lat))


# -- independent references -------------------------------------------------------------


def plane_pendulum_period(length, theta0, g=G):
    """Released at rest at θ₀: twice the time to the far turning point (θ̇ = 0 again)."""
    om2 = g / length

    def turned(t, y):
        return y[1]

    turned.direction = 1.0
    turned.terminal = True
    guess = 2 * math.pi / math.sqrt(om2)
    sol = solve_ivp(lambda t, y: [y[1], -om2 * math.sin(y[0])], (0, 3 * guess), [theta0, 0.0], method="DOP853",
                    rtol=1e-13, atol=1e-15, events=turned)
    return 2 * sol.t_events[0][0]


def inertial_reference(length, lat, x0, minor, w, t_eval, g=G):
    """The bob in the inertial frame: r̈ = −g ê(t) − λ r, ê the Earth's up turning
    about n̂ = (−cos λ, 0, sin λ) at ω; λ from d²|r|²/dt² = 0. Returned in the
    Earth frame (x south, y east): the Coriolis and centrifugal terms then come
    from the frame change alone."""
    lam = math.radians(lat)
    n = np.array([-math.cos(lam), 0.0, math.sin(lam)])
    up = np.array([0.0, 0.0, 1.0])

    def turn(v, phi):  # Rodrigues: v turned by phi about n
        return v * math.cos(phi) + np.cross(n, v) * math.sin(phi) + n * (n @ v) * (1 - math.cos(phi))

    def rhs(t, s):
        r, v = s[:3], s[3:]
        e = turn(up, w * t)
        tension = (v @ v - g * (r @ e)) / (r @ r)
        return np.concatenate([v, -g * e - tension * r])

    r0 = np.array([x0, 0.0, -math.sqrt(length**2 - x0**2)])
    v0 = np.array([0.0, minor * math.sqrt(g / length), 0.0]) + w * np.cross(n, r0)
    sol = solve_ivp(rhs, (0.0, float(t_eval[-1])), np.concatenate([r0, v0]), method="DOP853", rtol=1e-13,
                    atol=1e-13 * length, t_eval=t_eval)
    assert sol.success
    earth = [turn(sol.y[:3, k], -w * t) for k, t in enumerate(sol.t)]
    return np.array(earth)


# -- finite amplitude --------------------------------------------------------------------


class TestFiniteAmplitude:
    def test_period_is_the_elliptic_integral(self):
        length = np.array([67.0, 3.0, 1.0, 10.0, 2.0])
        x0 = np.array([3.35, 0.3, 0.5, 9.9, 1e-4])
        r = foucault.foucault(length, 45.0, x0)
        m = np.sin(np.arcsin(x0 / length) / 2) ** 2
        assert np.allclose(r.swing_period_finite_s, 4 * np.sqrt(length / G) * ellipk(m), rtol=2e-15, atol=0)
        assert np.allclose(r.amplitude_angle_deg, np.degrees(np.arcsin(x0 / length)), rtol=1e-14, atol=0)
        assert np.allclose(r.period_effect, 2 * ellipk(m) / np.pi - 1, rtol=1e-9, atol=1e-15)
        # small amplitudes keep their digits: m/4 + 9m²/64 + …
        tiny = foucault.foucault(1.0, 45.0, 2e-5).period_effect
        m_tiny = math.sin(math.asin(2e-5) / 2) ** 2
        assert tiny == pytest.approx(m_tiny / 4 + 9 * m_tiny**2 / 64, rel=1e-13, abs=0)

    @pytest.mark.parametrize("ratio", [0.05, 0.3, 0.7, 0.98])
    def test_period_matches_the_integrated_plane_pendulum(self, ratio):
        length = 2.0
        r = foucault.foucault(length, 45.0, ratio * length)
        assert r.swing_period_finite_s == pytest.approx(plane_pendulum_period(length, math.asin(ratio)), rel=1e-11)

    def test_period_measured_on_the_nonlinear_path(self):
        for length, x0 in ((67.0, 3.35), (3.0, 1.5)):
            r = foucault.foucault(length, PANTHEON_LAT, x0)
            nl = pendulum.swing(length, PANTHEON_LAT, x0, duration_s=40 * r.swing_period_s)
            assert nl.swing_period_nonlinear_s == pytest.approx(r.swing_period_finite_s, rel=1e-8)

    def test_amplitude_must_be_less_than_the_length(self):
        for call in (lambda: foucault.foucault(2.0, 45.0, 2.0), lambda: pendulum.swing(2.0, 45.0, 2.5),
                     lambda: foucault.foucault(np.array([3.0, 2.0]), 45.0, 2.0)):
            with pytest.raises(InvalidInput, match="less than the length") as error:
                call()
            assert error.value.parameter == "amplitude_m"

    def test_elliptic_helpers_against_scipy(self):
        m = np.array([0.0, 1e-12, 1e-4, 0.3, 0.5, 0.9, 1 - 1e-9])
        k_full, s = foucault.elliptic_k_e(np, m)
        assert np.allclose(k_full, ellipk(m), rtol=1e-14, atol=0)
        assert np.allclose(1 - s, ellipe(m) / ellipk(m), rtol=1e-14, atol=0)
        for mm in m:
            u = np.linspace(-30, 30, 41)
            phi = foucault.jacobi_am(np, u, np.sqrt(1 - mm))
            assert np.allclose(phi, ellipj(u, mm)[3], rtol=0, atol=1e-12)
        assert foucault.jacobi_am(ScalarMath, 1.3, 0.8) == pytest.approx(float(ellipj(1.3, 0.36)[3]), abs=1e-14)
        assert foucault.elliptic_k_e(ScalarMath, 0.36)[0] == pytest.approx(float(ellipk(0.36)), rel=1e-15)

    @pytest.mark.parametrize("ratio", [1e-2, 1e-3, 1e-5, 1e-7])
    def test_small_amplitude_effects_keep_their_digits(self, ratio):
        """2K/π − 1, 1 − E/K and 1 − P are of order m = sin²(θ₀/2) ≈ x₀²/(4L²); from the AGM
        started at b₀ = cos(θ₀/2) alone, c₀ = √(1 − b₀²) kept only the digits of b₀'s last
        place (relative errors 1e-8 at x₀/L = 1e-4). Reference: mpmath at 40 digits."""
        import mpmath

        with mpmath.workdps(40):
            theta0 = mpmath.asin(mpmath.mpf(ratio))
            m = mpmath.sin(theta0 / 2) ** 2
            k, e = mpmath.ellipk(m), mpmath.ellipe(m)
            period, s = float(2 * k / mpmath.pi - 1), float(1 - e / k)
            one_minus_p = float(1 - ((1 - 2 * m) * e + m * k) / k)
        _theta, _k, period_effect, _f, p_deficit, _tilt = foucault.amplitude_functions(ScalarMath, ratio)
        assert period_effect == pytest.approx(period, rel=1e-14, abs=0)
        assert p_deficit == pytest.approx(one_minus_p, rel=1e-14, abs=0)
        assert foucault.elliptic_k_e(ScalarMath, float(m))[1] == pytest.approx(s, rel=1e-14, abs=0)
        r = foucault.foucault(10.0, 45.0, 10.0 * ratio)
        assert r.amplitude_effect == pytest.approx(-one_minus_p, rel=1e-14, abs=0)

    def test_float_calls_do_not_import_numpy(self):
        code = ("import sys; from rotframe.core import foucault; "
                "r = foucault.foucault(67.0, 48.85, 3.35, minor_m=0.01); "
                "assert 'numpy' not in sys.modules, 'numpy imported'; print(r.precession_rate_total_deg_h)")
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr

    def test_arrays_equal_element_by_element_floats(self):
        length = np.array([67.0, 3.0, 10.0, 2.0, 67.0])
        lat = np.array([48.85, -33.9, 0.0, 90.0, -90.0])
        x0 = np.array([3.35, 0.3, 2.0, 0.1, 10.0])
        minor = np.array([0.0, 0.002, -0.1, 0.05, 0.0])
        arrays = foucault.foucault(length, lat, x0, minor_m=minor)
        for k in range(length.size):
            one = foucault.foucault(float(length[k]), float(lat[k]), float(x0[k]), minor_m=float(minor[k]))
            for name in one._fields:
                value = np.broadcast_to(getattr(arrays, name), length.shape)[k]
                assert value == pytest.approx(getattr(one, name), rel=1e-12, abs=1e-300), name


# -- Airy's precession -------------------------------------------------------------------


class TestAiry:
    @pytest.mark.parametrize("length, a, b", [(1.0, 0.05, 0.005), (2.0, 0.4, 0.04), (10.0, 1.0, 0.2),
                                              (67.0, 3.0, 0.57), (1.0, 0.05, -0.0005)])
    def test_airy_against_the_integration_without_rotation(self, length, a, b):
        """ω = 0: the push's ellipse alone, precessing in the sense it is traversed."""
        airy = foucault.airy_rate(length, a, b)
        period = 2 * math.pi * math.sqrt(length / G)
        nl = pendulum.swing(length, 45.0, a, minor_m=b, duration_s=min(600 * period, 1 / abs(airy)), omega_rad_s=0.0)
        measured = nl.precession_rate_nonlinear_rad_s
        assert math.copysign(1, measured) == -math.copysign(1, b)  # b > 0 (counter-clockwise): rate < 0
        assert measured == pytest.approx(airy, rel=0.15 * (a * a + b * b) / length**2)
        # the amplitude-exact thin-ellipse value: left is O((b/L)²)
        exact = foucault.foucault(length, 45.0, a, duration_s=nl.duration_s, omega_rad_s=0.0, minor_m=b)
        assert exact.precession_rate_rad_s == 0 and exact.sense == 0
        assert measured * DEG_H == pytest.approx(exact.precession_rate_total_deg_h, rel=0.15 * (b / length)**2 + 1e-6)
        assert exact.airy_rate_deg_h == pytest.approx(exact.precession_rate_total_deg_h, rel=1e-12)
        assert exact.airy_sense == -math.copysign(1, b)

    @pytest.mark.parametrize("minor", [0.0, 0.001, -0.002, 0.0024])
    def test_airy_with_the_earth_turning(self, minor):
        """Lab pendulum, 3 m swinging 30 cm: Foucault + Airy + the horizontal rotation."""
        length, a, lat = 3.0, 0.3, PANTHEON_LAT
        nl = pendulum.swing(length, lat, a, minor_m=minor, duration_s=0.03 * SIDEREAL_DAY_S)
        end = nl.duration_s  # the turn after the duration, as every model gives it
        r = foucault.foucault(length, lat, a, duration_s=end, minor_m=minor)
        wz = omega_z(lat)
        assert nl.plane_rotation_nonlinear_deg == pytest.approx(r.plane_rotation_total_deg, abs=2e-5 * math.degrees(wz * end))
        assert nl.precession_rate_nonlinear_deg_h == pytest.approx(r.precession_rate_total_deg_h, abs=3e-5 * wz * DEG_H)
        # first order: Foucault plus Airy's formula for the ellipse b = B + ω_z a/Ω
        b = minor + wz * a / math.sqrt(G / length)
        first = wz + foucault.airy_rate(length, a, b)
        assert nl.precession_rate_nonlinear_rad_s == pytest.approx(first, abs=0.02 * abs(first - wz) + 3e-4 * wz)

    def test_total_converges_to_omega_sin_lat(self):
        """a, b → 0 together (b = a/1000): the deviation falls as a², below 1e-4 at a = L/640.
        (Airy's rate is (3/8)(Ω/ω_z)(b/a)(a/L)² of Foucault's, and Ω/ω_z ≈ 33 000 here.)"""
        length, lat = 3.0, PANTHEON_LAT
        wz = omega_z(lat)
        sizes, deviations = [], []
        for a in 0.3 / 2.0 ** np.arange(7):
            nl = pendulum.swing(length, lat, a, minor_m=a / 1000, duration_s=0.01 * SIDEREAL_DAY_S)
            sizes.append(a)
            deviations.append(abs(nl.precession_rate_nonlinear_rad_s / wz - 1))
        slope = np.polyfit(np.log(sizes), np.log(deviations), 1)[0]
        assert slope == pytest.approx(2.0, abs=0.05)
        assert deviations[-1] < 1e-4 and deviations[0] > 0.01

    def test_the_issue_s_sizes_of_the_ellipse_that_stops_the_precession(self):
        """Airy = ω sin λ for b = 0.57 m (Panthéon, a = 3 m) and ≈ 2 mm (3 m pendulum, a = 30 cm)."""
        wz = omega_z(PANTHEON_LAT)
        panthéon = brentq(lambda b: foucault.airy_rate(67.0, 3.0, b) + wz, 0, 3)
        lab = brentq(lambda b: foucault.airy_rate(3.0, 0.3, b) + wz, 0, 0.3)
        assert round(panthéon, 2) == 0.57
        assert 2e-3 <= lab < 2.5e-3  # 2.43 mm
        for length, a, b, days in ((67.0, 3.0, panthéon, 0.1), (3.0, 0.3, lab, 0.03)):
            # the integrated swing with that ellipse (push B = b less the Coriolis-made part) nearly stands
            # still: Airy's formula itself is good to (3/32)(a/L)² (2e-4 and 9e-4 here)
            push = brentq(lambda p: foucault.foucault(length, PANTHEON_LAT, a, minor_m=p).ellipse_minor_m - b, -a, a)
            nl = pendulum.swing(length, PANTHEON_LAT, a, minor_m=push, duration_s=days * SIDEREAL_DAY_S)
            assert abs(nl.precession_rate_nonlinear_rad_s) < 0.15 * (a / length) ** 2 * wz
            # with the push where the core's (amplitude-exact) total vanishes, it stands still to 1e-5
            push = brentq(lambda p: foucault.foucault(length, PANTHEON_LAT, a, minor_m=p, duration_s=days * SIDEREAL_DAY_S)
                          .precession_rate_total_deg_h, -a, a)
            nl = pendulum.swing(length, PANTHEON_LAT, a, minor_m=push, duration_s=days * SIDEREAL_DAY_S)
            assert abs(nl.precession_rate_nonlinear_rad_s) < 1e-5 * wz

    def test_limits_of_the_push(self):
        r = foucault.foucault(PANTHEON_L, PANTHEON_LAT, 3.0)
        for fraction, limit in ((0.01, r.max_minor_axis_1pct_m), (0.10, r.max_minor_axis_10pct_m)):
            worst = max(abs(foucault.foucault(PANTHEON_L, PANTHEON_LAT, 3.0, minor_m=sign * limit)
                            .precession_rate_total_deg_h / r.precession_rate_deg_h - 1) for sign in (1, -1))
            assert worst == pytest.approx(fraction, rel=1e-4)
        assert 4e-3 < r.max_minor_axis_1pct_m < 6e-3 and 0.05 < r.max_minor_axis_10pct_m < 0.06
        # amplitude alone beyond 1 %: no room left
        big = foucault.foucault(10.0, 45.0, 2.0)
        assert big.amplitude_effect < -0.01 and big.max_minor_axis_1pct_m == 0.0 and big.max_minor_axis_10pct_m > 0
        assert foucault.foucault(10.0, 0.0, 1.0, duration_s=60.0).max_minor_axis_10pct_m == 0.0
        with pytest.raises(InvalidInput) as error:
            foucault.foucault(10.0, 45.0, 1.0, minor_m=1.5)
        assert error.value.parameters == ("minor_m", "amplitude_m")


# -- the Panthéon --------------------------------------------------------------------------


class TestPantheon:
    def test_analytic_figures(self):
        r = foucault.foucault(PANTHEON_L, PANTHEON_LAT, PANTHEON_L / 20)
        assert round(r.precession_rate_deg_h, 2) == 11.33
        assert round(r.plane_rotation_deg, 1) == 271.1
        # released at rest, vertical rotation: first order 3/8 (x₀/L)² = 0.09375 %, exact 0.09377 %
        assert 1 - r.precession_rate_rest_first_deg_h / r.precession_rate_deg_h == pytest.approx(0.375 / 400, rel=1e-13)
        slower = -r.amplitude_effect
        assert slower == pytest.approx(1 - r.precession_rate_rest_deg_h / r.precession_rate_deg_h, rel=1e-12)
        assert round(100 * slower, 3) == 0.094
        assert round(r.precession_rate_rest_deg_h, 2) == 11.31
        assert round(r.precession_rate_rest_deg_h * SIDEREAL_DAY_S / 3600, 1) == 270.8
        # the whole model adds −0.0027 % (Coriolis of ω cos λ) and +0.0090 % (centrifugal anisotropy) over the day
        assert r.horizontal_rotation_effect == pytest.approx(-0.25 / 20**3 / math.tan(math.radians(PANTHEON_LAT)),
                                                             rel=2e-3)
        assert 8.5e-5 < r.anisotropy_effect < 9.5e-5
        total = r.precession_rate_total_deg_h / r.precession_rate_deg_h - 1
        assert total == pytest.approx(r.amplitude_effect + r.horizontal_rotation_effect + r.anisotropy_effect,
                                      rel=1e-12)
        assert round(100 * -total, 4) == 0.0875 and round(r.plane_rotation_total_deg, 1) == 270.8
        # The issue's "0.096 %" is the model without its centrifugal term (no anisotropy): 0.0965 %.
        assert 0.0964 < -100 * (r.amplitude_effect + r.horizontal_rotation_effect) < 0.0966
        # published: ≈ 31.8 h per turn; the solar-day convention gives 31.87 h
        assert round(r.precession_period_h, 1) == 31.8 and round(r.precession_period_solar_day_h, 2) == 31.87

    @pytest.mark.parametrize("duration", [60.0, 600.0])
    def test_the_turn_is_at_the_duration_not_at_the_last_apsis(self, duration):
        """A minute of the Panthéon pendulum ends 3.5 swings in: the turn is the one after the
        duration, as the other models give it (it was the turn at the last apsis, 57.5 s, 4 % short)."""
        nl = pendulum.swing(PANTHEON_L, PANTHEON_LAT, PANTHEON_L / 20, duration_s=duration)
        finite = foucault.foucault(PANTHEON_L, PANTHEON_LAT, PANTHEON_L / 20, duration_s=duration)
        assert nl.apsis_times_s[-1] < duration
        assert nl.plane_rotation_nonlinear_deg == pytest.approx(finite.plane_rotation_total_deg, rel=1e-3)

    def test_nonlinear_integration_over_one_sidereal_day(self):
        nl = pendulum.swing(PANTHEON_L, PANTHEON_LAT, PANTHEON_L / 20)
        assert nl.duration_s == pytest.approx(SIDEREAL_DAY_S, rel=1e-15)
        r = foucault.foucault(PANTHEON_L, PANTHEON_LAT, PANTHEON_L / 20)
        slower = 1 - nl.precession_rate_nonlinear_deg_h / r.precession_rate_deg_h
        assert slower == pytest.approx(8.753e-4, abs=2e-7)  # 0.0875 % (not the issue's 0.096 %)
        assert nl.precession_rate_nonlinear_deg_h == pytest.approx(r.precession_rate_total_deg_h, rel=5e-7)
        assert round(nl.precession_rate_nonlinear_deg_h, 3) == 11.315
        at_end = foucault.foucault(PANTHEON_L, PANTHEON_LAT, PANTHEON_L / 20, duration_s=nl.duration_s)
        assert nl.plane_rotation_nonlinear_deg == pytest.approx(at_end.plane_rotation_total_deg, abs=2e-4)
        assert round(nl.precession_rate_nonlinear_deg_h * SIDEREAL_DAY_S / 3600, 1) == 270.8
        assert nl.swing_period_nonlinear_s == pytest.approx(r.swing_period_finite_s, rel=1e-8)
        assert len(nl.time_s) == len(nl.south_m) == len(nl.east_m) == pendulum.MAX_SAMPLES
        assert 10_480 < len(nl.apsis_times_s) < 10_500
        # the path: released at rest at x₀, never farther out
        assert nl.south_m[0] == PANTHEON_L / 20 and nl.east_m[0] == 0.0
        # (a few µm more: the centrifugal potential across the swing, ω²L x₀/g ≈ 0.1 µm of height)
        assert np.max(np.hypot(nl.south_m, nl.east_m)) <= PANTHEON_L / 20 + 5e-6

    def test_vertical_rotation_alone_is_the_elliptic_formula(self):
        """At the pole ω has no horizontal part: the integrated rate is ω P(θ₀) exactly."""
        for lat in (90.0, -90.0):
            r = foucault.foucault(PANTHEON_L, lat, PANTHEON_L / 20, duration_s=0.1 * SIDEREAL_DAY_S)
            nl = pendulum.swing(PANTHEON_L, lat, PANTHEON_L / 20, duration_s=0.1 * SIDEREAL_DAY_S)
            assert r.horizontal_rotation_effect == 0 and r.anisotropy_effect == 0
            assert r.precession_rate_total_deg_h == pytest.approx(r.precession_rate_rest_deg_h, rel=1e-14)
            assert nl.precession_rate_nonlinear_deg_h == pytest.approx(r.precession_rate_rest_deg_h, rel=1e-9)
            assert math.copysign(1, nl.precession_rate_nonlinear_deg_h) == r.sense == r.sense_total


# -- hemispheres ---------------------------------------------------------------------------


class TestHemispheres:
    def test_south_flips_the_sense(self):
        north = foucault.foucault(3.0, 40.0, 0.3)
        south = foucault.foucault(3.0, -40.0, 0.3)
        assert north.sense == north.sense_total == 1 and south.sense == south.sense_total == -1
        assert north.airy_sense == -1 and south.airy_sense == 1  # the Coriolis ellipse turns with ω_z
        assert south.precession_rate_rest_deg_h == pytest.approx(-north.precession_rate_rest_deg_h, rel=1e-14)
        # the release memory of ω cos λ does not flip (x₀ is south in both): it breaks the mirror slightly
        tilt = north.horizontal_rotation_effect * north.precession_rate_deg_h
        assert north.precession_rate_total_deg_h + south.precession_rate_total_deg_h == pytest.approx(2 * tilt,
                                                                                                    rel=0.02)
        nl = pendulum.swing(3.0, -40.0, 0.3, duration_s=0.02 * SIDEREAL_DAY_S)
        r = foucault.foucault(3.0, -40.0, 0.3, duration_s=nl.duration_s)
        assert nl.plane_rotation_nonlinear_deg < 0
        assert nl.plane_rotation_nonlinear_deg == pytest.approx(r.plane_rotation_total_deg, rel=2e-5)

    def test_equator_has_no_foucault_precession_but_airy_remains(self):
        for minor in (0.003, -0.003):
            r = foucault.foucault(3.0, 0.0, 0.3, duration_s=3600.0, minor_m=minor)
            assert r.precession_rate_deg_h == 0 and r.sense == 0 and r.precession_period_h == math.inf
            assert r.precession_period_solar_day_h == math.inf
            assert r.sense_total == r.airy_sense == -math.copysign(1, minor)
            assert r.ellipse_effect == -math.copysign(math.inf, minor)
            nl = pendulum.swing(3.0, 0.0, 0.3, minor_m=minor, duration_s=3600.0)
            assert nl.precession_rate_nonlinear_deg_h == pytest.approx(r.precession_rate_total_deg_h, rel=1e-3)
            assert nl.precession_rate_nonlinear_deg_h == pytest.approx(r.airy_rate_deg_h, rel=0.01)
        # released at rest on the equator only ω's horizontal part acts: the release's angular momentum
        # (2/3) ω x₀³/L, Airy rate ≈ (1/4) ω (x₀/L)³ ≈ 0.0038 °/h counter-clockwise
        rest = foucault.foucault(3.0, 0.0, 0.3, duration_s=3600.0)
        assert rest.ellipse_effect == 0
        assert rest.precession_rate_total_deg_h == pytest.approx(-0.25 * OMEGA * 0.1**3 * DEG_H, rel=0.01)
        nl = pendulum.swing(3.0, 0.0, 0.3, duration_s=3600.0)
        assert nl.precession_rate_nonlinear_deg_h == pytest.approx(rest.precession_rate_total_deg_h, rel=1e-3)

    def test_poles(self):
        north, south = (foucault.foucault(67.0, lat, 3.35) for lat in (90.0, -90.0))
        assert north.plane_rotation_deg == pytest.approx(360.0, rel=1e-14)
        assert north.plane_rotation_total_deg == pytest.approx(360.0 * (1 + north.amplitude_effect), rel=1e-12)
        assert south.plane_rotation_total_deg == pytest.approx(-north.plane_rotation_total_deg, rel=1e-14)
        assert north.precession_period_solar_day_h == 24.0 and south.sense_total == -1

    def test_published_solar_day_period(self):
        """United Nations HQ, 40.749°N: "36 hours 45 minutes" is 24 h/sin λ = 36 h 46 min
        (the sidereal day gives 36.67 h)."""
        r = foucault.foucault(23.0, 40.749, 1.0)
        assert r.precession_period_solar_day_h == pytest.approx(36.75, abs=0.02)
        assert r.precession_period_h == pytest.approx(36.67, abs=0.005)


# -- the integrator ------------------------------------------------------------------------


class TestIntegration:
    def test_path_matches_an_independent_inertial_frame_integration(self):
        """Large swing, a push and a sped-up Earth: every term of the rotating-frame equation matters."""
        length, lat, x0, minor, w = 2.0, 35.0, 0.8, 0.1, 0.01
        nl = pendulum.swing(length, lat, x0, minor_m=minor, duration_s=120.0, omega_rad_s=w, samples=400)
        ref = inertial_reference(length, lat, x0, minor, w, nl.time_s)
        assert np.max(np.abs(ref[:, 0] - nl.south_m)) < 1e-8 * length
        assert np.max(np.abs(ref[:, 1] - nl.east_m)) < 1e-8 * length
        assert np.max(np.abs(np.linalg.norm(ref, axis=1) - length)) < 1e-9 * length
        # the apsides are where the reference's ρ is largest
        at = nl.apsis_times_s[1:6]
        rho = lambda t: np.hypot(*inertial_reference(length, lat, x0, minor, w, np.array([0.0, t]))[-1, :2])  # noqa
        for t in at:
            assert rho(t) >= max(rho(t - 1e-3), rho(t + 1e-3))

    def test_tolerance_does_not_change_the_answer(self):
        args = (3.0, PANTHEON_LAT, 0.3)
        rates = [pendulum.swing(*args, duration_s=0.01 * SIDEREAL_DAY_S, rtol=rtol).precession_rate_nonlinear_rad_s
                 for rtol in (1e-9, 1e-11, 1e-13)]
        assert rates[1] == pytest.approx(rates[2], rel=1e-8)
        assert rates[0] == pytest.approx(rates[2], rel=1e-6)

    def test_bad_arguments(self):
        cases = [
            (lambda: pendulum.swing(np.array([1.0, 2.0]), 45.0, 0.1), "length_m"),
            (lambda: pendulum.swing(2.0, 45.0, 0.1, duration_s=1.0), "duration_s"),  # under two swings
            (lambda: pendulum.swing(2.0, 45.0, 0.1, duration_s=1e9), "duration_s"),  # over MAX_SWINGS
            (lambda: pendulum.swing(2.0, 45.0, 0.1, omega_rad_s=0.0), "duration_s"),
            (lambda: pendulum.swing(2.0, 45.0, 0.1, minor_m=0.1), "minor_m"),
            (lambda: pendulum.swing(2.0, 45.0, 1.999999, duration_s=10.0), "minor_m"),  # at the suspension's level
            (lambda: pendulum.swing(2.0, 45.0, 0.1, samples=20_001), "samples"),
            (lambda: pendulum.swing(2.0, 91.0, 0.1), "lat_deg"),
            (lambda: pendulum.swing(2.0, 45.0, 0.1, rtol=1e-3), "rtol"),
            (lambda: foucault.foucault(2.0, 45.0, 0.1, minor_m=float("nan")), "minor_m"),
        ]
        for call, name in cases:
            with pytest.raises(InvalidInput) as error:
                call()
            assert name in error.value.parameters, (name, error.value)

    def test_sample_count_is_bounded(self):
        nl = pendulum.swing(1.0, 45.0, 0.05, duration_s=600.0, samples=50)
        assert len(nl.time_s) == 50 and nl.time_s[-1] == 600.0
        assert np.all(np.diff(nl.apsis_times_s) > 0)
        assert pendulum.swing(1.0, 45.0, 0.05, duration_s=10.0).time_s.size == pendulum.MAX_SAMPLES

    def test_a_rotation_that_flings_the_bob_up_is_refused_not_crashed(self):
        """ω²L ≫ g throws the bob towards the suspension's level, where z = −√(1 − x² − y²) ends: the
        integration used to raise inside the Fortran callback (a segfault) or shrink its steps for ever."""
        script = ("from rotframe.core import InvalidInput, pendulum\n"
                  "try:\n"
                  "    pendulum.swing(67.0, 49.0, 1.0, duration_s=100.0, omega_rad_s=1.0)\n"
                  "except InvalidInput as error:\n"
                  "    print(sorted(error.parameters), 'flung up' in error.accepted)\n")
        done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=900)
        assert done.returncode == 0, done.stderr
        assert done.stdout.split("\n")[0] == "['g_m_s2', 'length_m', 'omega_rad_s'] True"
        # just below that, the integration still runs, and still agrees with its own tighter tolerance
        loose = pendulum.swing(67.0, 49.0, 1.0, duration_s=100.0, omega_rad_s=0.55)
        tight = pendulum.swing(67.0, 49.0, 1.0, duration_s=100.0, omega_rad_s=0.55, rtol=1e-13)
        assert loose.plane_rotation_nonlinear_deg == pytest.approx(tight.plane_rotation_nonlinear_deg, rel=1e-6)
