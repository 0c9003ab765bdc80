"""Foucault pendulum, plumb line, fictitious forces, and input validation."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

import reference
from rotframe.core import fall, forces, foucault, launch, plumb, uniform
from rotframe.core.constants import EARTH_MEAN_RADIUS_M, EARTH_ROTATION_RATE_RAD_S as OMEGA, SIDEREAL_DAY_S


class TestFoucault:
    def test_exact_path_matches_integration(self):
        length, lat, x0, w = 10.0, 40.0, 0.5, 0.05  # a sped-up Earth, ω_z/Ω ≈ 0.03
        big_omega, omega_z = math.sqrt(9.80665 / length), w * math.sin(math.radians(lat))
        times = np.linspace(0, 200, 501)
        ref_x, ref_y = reference.foucault(x0, big_omega, omega_z, times)
        x, y = foucault.path_exact(times, length, lat, x0, omega_rad_s=w)
        assert np.max(np.hypot(x - ref_x, y - ref_y)) < 1e-9 * x0

    @pytest.mark.parametrize("lat", [40.0, -40.0])
    @pytest.mark.parametrize("push", [0.0, 0.01, -0.02])
    def test_linear_ellipse_half_width_from_the_integrated_path(self, lat, push):
        """The linearised swing, released at x₀ with the push B Ω due east, integrated: in the frame
        turning with the plane its ellipse's half-width is min |q| over a swing, signed by its sense
        (+ counter-clockwise); the core's minor_axis_m is that, with the push and in both hemispheres."""
        from scipy.integrate import solve_ivp

        length, x0, w = 10.0, 0.5, 0.05
        big_omega, omega_z = math.sqrt(9.80665 / length), w * math.sin(math.radians(lat))

        def rhs(t, y):
            x, yy, vx, vy = y
            return [vx, vy, 2 * omega_z * vy - big_omega**2 * x, -2 * omega_z * vx - big_omega**2 * yy]

        times = np.linspace(0, 2 * math.pi / big_omega, 200001)
        sol = solve_ivp(rhs, (0, times[-1]), [x0, 0, 0, push * big_omega], method="DOP853", rtol=1e-12,
                        atol=1e-15, t_eval=times)
        turning = (sol.y[0] + 1j * sol.y[1]) * np.exp(1j * omega_z * times)
        velocity = np.gradient(turning, times)
        sense = np.sign(np.median((np.conj(turning) * velocity).imag))
        measured = sense * np.min(np.abs(turning))
        core = foucault.foucault(length, lat, x0, minor_m=push, omega_rad_s=w).minor_axis_m
        assert core == pytest.approx(measured, rel=1e-6)

    def test_linear_and_finite_half_widths_agree_in_sign_south(self):
        south = foucault.foucault(67.0, -48.85, 67.0 / 20)
        assert south.minor_axis_m < 0 and south.ellipse_minor_m / south.minor_axis_m == pytest.approx(1, abs=0.05)

    def test_approximation_error_shrinks_with_omega_z_over_Omega(self):
        """q_approx − q_exact is of relative order ω_z/Ω over a few swings."""
        ratios, errors = [], []
        for w in 0.01 / 2.0 ** np.arange(5):
            times = np.linspace(0, 30, 2001)
            err = np.max(foucault.path_difference(times, 10.0, 60.0, 1.0, omega_rad_s=w))
            ref_x, ref_y = reference.foucault(1.0, math.sqrt(9.80665 / 10), w * math.sin(math.radians(60)), times)
            ax, ay = foucault.path_approx(times, 10.0, 60.0, 1.0, omega_rad_s=w)
            assert np.max(np.hypot(ax - ref_x, ay - ref_y)) == pytest.approx(err, rel=1e-6)
            ratios.append(foucault.foucault(10.0, 60.0, omega_rad_s=w).perturbation)
            errors.append(err)
        assert np.polyfit(np.log(ratios), np.log(errors), 1)[0] == pytest.approx(1.0, abs=0.05)

    def test_precession_from_the_integrated_path(self):
        """The swing plane's turn after many swings, measured on the DOP853 path."""
        length, lat, w = 2.0, 50.0, 0.02
        result = foucault.foucault(length, lat, 0.1, duration_s=300.0, omega_rad_s=w)
        period = result.swing_period_s
        n = round(300.0 / (period / 2))  # last turning point before 300 s
        t_turn = n * math.pi / result.shifted_frequency_rad_s
        x, y = reference.foucault(0.1, math.sqrt(9.80665 / length), result.precession_rate_rad_s, np.array([0, t_turn]))
        angle_clockwise = -math.degrees(math.atan2(y[-1], x[-1]))  # from south toward east is counter-clockwise
        expected = result.precession_rate_rad_s * t_turn * 180 / math.pi
        assert (angle_clockwise - expected + 90) % 180 - 90 == pytest.approx(0, abs=1e-6)

    def test_default_duration_is_one_sidereal_day_per_case(self):
        w = np.array([7.292115e-5, 1e-3, -2e-3])
        result = foucault.foucault(10.0, 45.0, omega_rad_s=w)
        assert np.allclose(result.duration_s, 2 * np.pi / np.abs(w), rtol=1e-15, atol=0)
        with pytest.raises(ValueError, match="duration_s"):
            foucault.foucault(10.0, 45.0, omega_rad_s=np.array([1e-4, 0.0]))

    def test_sense_and_period(self):
        north, south, eq = (foucault.foucault(67.0, lat) for lat in (48.85, -33.9, 0.0))
        assert north.sense == 1 and south.sense == -1 and eq.sense == 0
        assert north.plane_rotation_deg > 0 > south.plane_rotation_deg and eq.plane_rotation_deg == 0
        assert eq.precession_period_h == math.inf
        pole = foucault.foucault(67.0, 90.0)
        assert pole.precession_period_h == pytest.approx(SIDEREAL_DAY_S / 3600, rel=1e-14)
        assert pole.plane_rotation_deg == pytest.approx(360.0, rel=1e-14)  # one sidereal day
        assert north.swing_period_s == pytest.approx(2 * math.pi * math.sqrt(67.0 / 9.80665))
        assert north.precession_rate_deg_h == pytest.approx(math.degrees(OMEGA * math.sin(math.radians(48.85))) * 3600)


class TestPlumb:
    def test_exact_deviation_from_the_vectors(self):
        """Angle between −g⃗_eff and the direction to the centre, from 3-D vectors."""
        for lat in (-80.0, -45.0, 0.0, 12.0, 45.0, 89.0):
            lam = math.radians(lat)
            r_hat = np.array([math.cos(lam), 0.0, math.sin(lam)])  # Earth-centred, axis along z
            g_eff = -9.81 * r_hat + OMEGA**2 * EARTH_MEAN_RADIUS_M * math.cos(lam) * np.array([1.0, 0, 0])
            angle = math.atan2(np.linalg.norm(np.cross(-g_eff, r_hat)), -g_eff @ r_hat)
            result = plumb.plumb(lat, 9.81)
            assert abs(result.deviation_exact_rad) == pytest.approx(angle, rel=1e-12, abs=1e-18)
            assert math.copysign(1, result.deviation_exact_rad) == math.copysign(1, lat) or lat == 0
            assert result.g_effective_m_s2 == pytest.approx(np.linalg.norm(g_eff), rel=1e-14)

    def test_maximum_found_numerically(self):
        best = minimize_scalar(lambda lat: -plumb.plumb(lat, 9.81).deviation_exact_rad, bounds=(1, 89),
                               method="bounded", options={"xatol": 1e-10})
        result = plumb.plumb(45.0, 9.81)
        assert result.max_latitude_deg == pytest.approx(best.x, abs=1e-6)
        assert result.max_latitude_deg < 45.0
        assert result.max_deviation_rad == pytest.approx(-best.fun, rel=1e-12)

    def test_mex170c_in_arc_seconds(self):
        result = plumb.plumb(45.0, 9.81)
        assert round(result.max_deviation_arcsec, 1) == 356.8
        assert round(result.deviation_first_arcsec, 1) == 356.2  # first order, at 45°

    def test_first_order_converges(self):
        ks, errs = [], []
        for w in OMEGA * 2.0 ** np.arange(4, 0, -1):
            r = plumb.plumb(30.0, 9.81, w)
            ks.append(r.perturbation)
            errs.append(abs(r.deviation_first_rad / r.deviation_exact_rad - 1))
        assert np.polyfit(np.log(ks), np.log(errs), 1)[0] == pytest.approx(1.0, abs=0.05)


class TestForces:
    def test_against_numpy_cross_products(self):
        rng = np.random.default_rng(1)
        for _ in range(20):
            w, r, v, wd, a = (rng.normal(size=3) for _ in range(5))
            result = forces.fictitious_accelerations(tuple(w), tuple(r), tuple(v), tuple(wd), tuple(a))
            assert np.allclose(result.euler, -np.cross(wd, r), rtol=1e-14, atol=0)
            assert np.allclose(result.coriolis, -2 * np.cross(w, v), rtol=1e-14, atol=0)
            assert np.allclose(result.centrifugal, -np.cross(w, np.cross(w, r)), rtol=1e-14, atol=1e-16)
            assert np.allclose(result.translational, -a, rtol=0, atol=0)
            assert np.allclose(result.forces_n(3.0).coriolis, -6 * np.cross(w, v), rtol=1e-14, atol=0)
            # the total of mln22's four terms, −ω̇⃗ × r − 2ω⃗ × v − ω⃗ × (ω⃗ × r) − A⃗
            expected = -np.cross(wd, r) - 2 * np.cross(w, v) - np.cross(w, np.cross(w, r)) - a
            size = np.abs(np.cross(wd, r)) + 2 * np.abs(np.cross(w, v)) + np.abs(np.cross(w, np.cross(w, r))) + np.abs(a)
            assert np.all(np.abs(np.subtract(result.total, expected)) <= 1e-14 * size)
            assert np.all(np.abs(np.subtract(result.forces_n(3.0).total, 3 * expected)) <= 1e-14 * 3 * size)

    def test_earth_case_matches_the_equation_of_motion(self):
        """The uniform model's acceleration minus gravity is Coriolis + centrifugal."""
        r0, v0, lat = (3.0, -4.0, 50.0), (10.0, 20.0, 5.0), 33.0
        (pos, vel) = uniform.state_at(0.0, r0, v0, lat)
        problem_acc = uniform._problem(r0, v0, lat, 9.80665, OMEGA)[0].acceleration(0.0)
        f = forces.earth_fictitious(lat, v0, r0)
        assert np.allclose(np.add(f.coriolis, f.centrifugal) - np.array([0, 0, 9.80665]), problem_acc, rtol=1e-14, atol=0)
        assert f.coriolis[0] == pytest.approx(2 * OMEGA * math.sin(math.radians(lat)) * v0[1])

    def test_eastward_motion_pushes_up_and_south_in_the_north(self):
        f = forces.earth_fictitious(45.0, (0.0, 100.0, 0.0))
        assert f.coriolis[0] > 0 and f.coriolis[2] > 0 and f.coriolis[1] == 0


class TestValidation:
    @pytest.mark.parametrize(
        "call, name",
        [
            (lambda: fall.fall_from_rest(-1.0, 45.0), "height_m"),
            (lambda: fall.fall_from_rest(0.0, 45.0), "height_m"),
            (lambda: fall.fall_from_rest(float("nan"), 45.0), "height_m"),
            (lambda: fall.fall_from_rest(10.0, 91.0), "lat_deg"),
            (lambda: fall.fall_from_rest(10.0, float("nan")), "lat_deg"),
            (lambda: fall.fall_from_rest(10.0, 45.0, g_m_s2=0.0), "g_m_s2"),
            (lambda: fall.fall_from_rest(10.0, 45.0, omega_rad_s=float("inf")), "omega_rad_s"),
            (lambda: launch.launch(0.0, 45.0, 45.0), "speed_m_s"),
            (lambda: launch.launch(10.0, 0.0, 45.0), "angle_deg"),
            (lambda: launch.launch(10.0, 90.5, 45.0), "angle_deg"),
            (lambda: launch.launch(10.0, 45.0, -90.01), "lat_deg"),
            (lambda: launch.launch(10.0, 45.0, 45.0, float("nan")), "azimuth_deg"),
            (lambda: launch.vertical_throw(45.0), "exactly one"),
            (lambda: foucault.foucault(-1.0, 45.0), "length_m"),
            (lambda: foucault.foucault(1.0, 45.0, amplitude_m=0.0), "amplitude_m"),
            (lambda: plumb.plumb(45.0, radius_m=-1.0), "radius_m"),
            (lambda: plumb.plumb(45.0, omega_rad_s=1.0), "omega_rad_s"),
            (lambda: forces.earth_fictitious(100.0, (0.0, 0.0, 0.0)), "lat_deg"),
            (lambda: forces.earth_fictitious(10.0, (0.0, float("nan"), 0.0)), "velocity_m_s"),
            (lambda: uniform.landing((0.0, 0.0, -1.0), (0.0, 0.0, 1.0), 10.0), "position_m"),
        ],
    )
    def test_bad_arguments_raise_value_error_naming_them(self, call, name):
        with pytest.raises(ValueError, match=name):
            call()

    def test_arrays_report_which_element(self):
        with pytest.raises(ValueError, match=r"height_m must be a finite number > 0, got -2.0 at index 2"):
            fall.fall_from_rest(np.array([1.0, 2.0, -2.0, 3.0]), 45.0)
        with pytest.raises(ValueError, match=r"lat_deg .* got 95.0 at index \(1, 0\)"):
            fall.fall_from_rest(np.ones((2, 1)), np.array([[10.0], [95.0]]))
