"""First- and second-order closed forms: against integration, their rate of
convergence as ω shrinks, the worked numbers of the course notes, symmetries and limits."""

import math

import numpy as np
import pytest

import reference
from rotframe.core import fall, launch
from rotframe.core.constants import EARTH_ROTATION_RATE_RAD_S as OMEGA


def launch_velocity(speed, elevation_deg, azimuth_deg):
    el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
    return [-speed * math.cos(el) * math.cos(az), speed * math.cos(el) * math.sin(az), speed * math.sin(el)]


def measured_order(omegas, errors):
    """Slope of log(relative error) against log ω over the four smallest ω
    (the asymptotic regime)."""
    return np.polyfit(np.log(omegas[-4:]), np.log(errors[-4:]), 1)[0]


OMEGAS = 2e-3 / 2.0 ** np.arange(9)  # ωT from ~1e-2 down by halving


@pytest.mark.parametrize("height, lat", [(100.0, 45.0), (2000.0, -30.0), (5.0, 70.0)])
def test_fall_first_and_second_order_converge_at_their_rates(height, lat):
    east_err, south_err = [], []
    for w in OMEGAS:
        ref = reference.integrate([0, 0, height], [0, 0, 0], lat, 9.81, w)
        r = fall.fall_from_rest(height, lat, 9.81, w)
        east_err.append(abs(r.east_first_m / ref.position[1] - 1))
        south_err.append(abs(r.south_second_m / ref.position[0] - 1))
    # The east deflection has no ω² term (mex63), so its relative error is O(ω²);
    # the south deflection's next term is O(ω⁴), so relative O(ω²) as well.
    assert measured_order(OMEGAS, east_err) == pytest.approx(2.0, abs=0.05)
    assert measured_order(OMEGAS, south_err) == pytest.approx(2.0, abs=0.05)
    assert east_err[-1] < 1e-5 and south_err[-1] < 1e-5


@pytest.mark.parametrize(
    "speed, elevation, azimuth, lat",
    [(100.0, 45.0, 90.0, 45.0), (700.0, 20.0, 33.0, -50.0), (300.0, 70.0, 200.0, 10.0), (50.0, 30.0, 270.0, 60.0)],
)
def test_launch_first_order_converges_linearly(speed, elevation, azimuth, lat):
    v0 = launch_velocity(speed, elevation, azimuth)
    az = math.radians(azimuth)
    track, right = np.array([-math.cos(az), math.sin(az), 0]), np.array([math.sin(az), math.cos(az), 0])
    err_right, err_down, err_time, wt = [], [], [], []
    for w in OMEGAS:
        ref = reference.integrate([0, 0, 0], v0, lat, 9.81, w)
        r = launch.launch(speed, elevation, lat, azimuth, 9.81, w)
        err_right.append(abs(r.right_first_m / (ref.displacement @ right) - 1))
        err_down.append(abs(r.downrange_first_m / (ref.displacement @ track) - 1))
        err_time.append(abs((r.flight_time_first_s - r.flight_time_s) / (ref.time - ref.flat_time) - 1))
        wt.append(r.perturbation)
    for errors in (err_right, err_down, err_time):
        assert measured_order(OMEGAS, errors) == pytest.approx(1.0, abs=0.1)
        assert errors[-1] < 10 * wt[-1]  # relative error O(ωT)


@pytest.mark.parametrize("azimuth, lat", [(0.0, 60.0), (180.0, -35.0)])
def test_meridian_launch_first_order_converges_quadratically(azimuth, lat):
    """Fired along the meridian, the problem is symmetric under y → −y with
    ω → −ω: the east deflection is odd in ω (relative error O(ω²)), the change of
    range and of flight time are even (no first-order term at all)."""
    v0 = launch_velocity(60.0, 30.0, azimuth)
    az = math.radians(azimuth)
    track, right = np.array([-math.cos(az), math.sin(az), 0]), np.array([math.sin(az), math.cos(az), 0])
    err_right, down, dtime = [], [], []
    for w in OMEGAS:
        ref = reference.integrate([0, 0, 0], v0, lat, 9.81, w)
        r = launch.launch(60.0, 30.0, lat, azimuth, 9.81, w)
        err_right.append(abs(r.right_first_m / (ref.displacement @ right) - 1))
        assert r.downrange_first_m == pytest.approx(0.0, abs=1e-15)
        assert r.flight_time_first_s == r.flight_time_s
        down.append(abs(ref.displacement @ track))
        dtime.append(abs(ref.time - ref.flat_time))
    assert measured_order(OMEGAS, err_right) == pytest.approx(2.0, abs=0.05)
    assert measured_order(OMEGAS, down) > 1.95  # even in ω: no first-order term
    assert measured_order(OMEGAS, dtime) == pytest.approx(2.0, abs=0.05)


def test_vertical_throw_first_order_converges():
    errors_top, errors_land = [], []
    for w in OMEGAS:
        v = math.sqrt(2 * 9.81 * 100.0)
        _t, top = reference.apex([0, 0, 0], [0, 0, v], 40.0, 9.81, w)
        ref = reference.integrate([0, 0, 0], [0, 0, v], 40.0, 9.81, w)
        r = launch.vertical_throw(40.0, height_m=100.0, g_m_s2=9.81, omega_rad_s=w)
        errors_top.append(abs(r.apex_east_first_m / top[1] - 1))
        errors_land.append(abs(r.land_east_first_m / ref.position[1] - 1))
    assert measured_order(OMEGAS, errors_top) > 0.9
    assert measured_order(OMEGAS, errors_land) > 0.9


def test_elevation_90_is_the_vertical_throw():
    v = 44.0
    up = launch.launch(v, 90.0, 35.0, azimuth_deg=0.0)
    throw = launch.vertical_throw(35.0, speed_m_s=v)
    # Fired "north" at 90°: the westward drift is a change of range of −west·sin(0)
    # and a deflection to the right (east) of the track.
    assert up.range_m == 0.0
    assert up.right_first_m == pytest.approx(throw.land_east_first_m, rel=1e-14)
    assert up.downrange_first_m == pytest.approx(0.0, abs=1e-15)
    assert up.east_exact_m == pytest.approx(throw.land_east_exact_m, rel=1e-12)
    assert up.south_exact_m == pytest.approx(throw.land_south_exact_m, rel=1e-12)
    east = launch.launch(v, 90.0, 35.0, azimuth_deg=90.0)
    assert east.downrange_first_m == pytest.approx(throw.land_east_first_m, rel=1e-14)


class TestSeedWorkedNumbers:
    """The parameters of the course notes: h = 100 m, g = 9.8, λ = 45° (mex61, mex63);
    v₀ = 100 m/s, α = 45° (mex65, at λ = 45°); g = 9.81 (mex170)."""

    def test_mex61b_east_deflection(self):
        r = fall.fall_from_rest(100.0, 45.0, 9.8, OMEGA)
        ref = reference.integrate([0, 0, 100], [0, 0, 0], 45.0, 9.8, OMEGA)
        assert r.east_first_m == pytest.approx(ref.position[1], rel=1e-6)
        assert round(r.east_first_m * 100, 2) == 1.55  # cm, east
        assert r.east_first_m == pytest.approx(OMEGA * math.cos(math.pi / 4) * math.sqrt(8 * 100**3 / 9.8) / 3)

    def test_mex63c_south_deflection_and_its_parts(self):
        r = fall.fall_from_rest(100.0, 45.0, 9.8, OMEGA)
        ref = reference.integrate([0, 0, 100], [0, 0, 0], 45.0, 9.8, OMEGA)
        assert r.south_second_m == pytest.approx(ref.position[0], rel=1e-6)
        assert round(r.south_second_m * 1e6, 2) == 4.07  # µm, south
        assert r.south_second_coriolis_m / r.south_second_m == pytest.approx(4 / 9)
        assert r.south_second_centrifugal_m / r.south_second_m == pytest.approx(5 / 9)

    def test_mex65_range_and_lateral_deflection(self):
        r = launch.launch(100.0, 45.0, 45.0)
        assert r.range_m == pytest.approx(2 * 100**2 / 9.80665 * 0.5, rel=1e-15)
        assert round(r.range_m, 1) == 1019.7
        ref = reference.integrate([0, 0, 0], launch_velocity(100, 45, 90), 45.0, 9.80665, OMEGA)
        assert r.right_first_m == pytest.approx(ref.displacement[0], rel=3e-3)
        assert round(r.right_first_m, 2) == 0.76  # m, south

    def test_mex66_change_of_range_formula(self):
        for alpha in (10.0, 30.0, 45.0, 60.0, 80.0):
            r = launch.launch(100.0, alpha, 45.0)
            a = math.radians(alpha)
            rng = r.range_m
            size = math.sqrt(2 * rng**3 / 9.80665) * OMEGA * math.cos(math.pi / 4)
            mex66 = size * (1 / math.tan(a) ** 0.5 - math.tan(a) ** 1.5 / 3)
            # Relative to the two terms' size: at 60° they cancel (the change is zero there).
            scale = size * (1 / math.tan(a) ** 0.5 + math.tan(a) ** 1.5 / 3)
            assert abs(r.downrange_first_m - mex66) <= 1e-12 * scale


class TestSymmetriesAndLimits:
    def test_mirror_latitude(self):
        north, south = fall.fall_from_rest(300.0, 40.0), fall.fall_from_rest(300.0, -40.0)
        assert south.east_exact_m == pytest.approx(north.east_exact_m, rel=1e-14)
        assert south.south_exact_m == pytest.approx(-north.south_exact_m, rel=1e-12)  # toward the equator
        assert north.south_exact_m > 0 > south.south_exact_m

    def test_no_rotation_no_deflection(self):
        r = launch.launch(250.0, 35.0, 50.0, 17.0, omega_rad_s=0.0)
        assert (r.right_exact_m, r.downrange_exact_m, r.right_first_m, r.downrange_first_m) == (0.0, 0.0, 0.0, 0.0)
        assert r.flight_time_exact_s == r.flight_time_s
        f = fall.fall_from_rest(100.0, 45.0, omega_rad_s=0.0)
        assert (f.east_exact_m, f.south_exact_m, f.fall_time_exact_s) == (0.0, 0.0, f.fall_time_s)

    def test_equator_and_poles(self):
        eq = fall.fall_from_rest(100.0, 0.0)
        assert eq.south_exact_m == 0.0 and eq.south_second_m == 0.0 and eq.east_exact_m > 0
        for pole in (90.0, -90.0):
            p = fall.fall_from_rest(100.0, pole)
            assert p.east_exact_m == 0.0 and p.south_exact_m == 0.0 and p.east_first_m == 0.0
        # Due east on the equator: no lateral deflection at all.
        assert launch.launch(300.0, 40.0, 0.0, 90.0).right_exact_m == 0.0

    @pytest.mark.parametrize("azimuth", [0.0, 45.0, 90.0, 180.0, 270.0, 333.0])
    def test_drift_right_in_north_left_in_south(self, azimuth):
        # A flat shot away from the equator. (Near the equator the westward drift
        # caused by the vertical motion wins, and a southward shot in the south
        # drifts right: the rule is about the horizontal Coriolis force.)
        for lat, sign in ((50.0, 1), (-50.0, -1), (89.0, 1), (-89.0, -1)):
            r = launch.launch(500.0, 20.0, lat, azimuth)
            assert sign * r.right_exact_m > 0
            assert sign * r.right_first_m > 0

    def test_azimuth_is_periodic(self):
        a, b = launch.launch(300.0, 30.0, 45.0, 30.0), launch.launch(300.0, 30.0, 45.0, 390.0)
        assert b.right_exact_m == pytest.approx(a.right_exact_m, rel=1e-12)
        assert b.east_exact_m == pytest.approx(a.east_exact_m, rel=1e-12)


def test_first_and_second_order_paths_along_the_way():
    """The paths the pictures draw: first order (any launch) and the mex63 south path of a drop,
    against the integrated path at several times, converging at their orders."""
    from rotframe.core import uniform

    times = np.linspace(0.2, 0.95, 4)
    errors_launch, errors_south = [], []
    v0 = launch_velocity(400.0, 35.0, 60.0)
    for w in OMEGAS[-4:]:
        ref = reference.integrate([0, 0, 0], v0, -40.0, 9.81, w)
        t = times * ref.time
        d = ref.solution.sol(t)[:3]  # exact minus flat parabola
        first = uniform.first_order_path(t, (0.0, 0.0, 0.0), tuple(v0), -40.0, 9.81, w)
        flat = np.array(v0)[:, None] * t + np.array([0, 0, -0.5 * 9.81])[:, None] * t**2
        errors_launch.append(np.max(np.abs((np.array(first) - flat - d) / np.abs(d).max(axis=1, keepdims=True))))
        drop = reference.integrate([0, 0, 300.0], [0, 0, 0], 50.0, 9.81, w)
        t = times * drop.time
        south = fall.second_order_south_path(t, 300.0, 50.0, 9.81, w)
        errors_south.append(np.max(np.abs(south / drop.solution.sol(t)[0] - 1)))
    assert measured_order(OMEGAS[-4:], errors_launch) == pytest.approx(1.0, abs=0.1)
    assert measured_order(OMEGAS[-4:], errors_south) == pytest.approx(2.0, abs=0.1)
