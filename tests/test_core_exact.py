"""The closed-form uniform-model solution against DOP853 integration."""

import math

import numpy as np
import pytest

import reference
from rotframe.core import fall, launch, uniform
from rotframe.core.constants import EARTH_ROTATION_RATE_RAD_S as OMEGA

REL = 1e-9
ABS_VANISHING = 1e-12


def assert_close(actual, expected, rel=REL, abs_=ABS_VANISHING):
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    assert np.all(np.abs(actual - expected) <= rel * np.abs(expected) + abs_), (actual, expected)


def launch_velocity(speed, elevation_deg, azimuth_deg):
    el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
    return [-speed * math.cos(el) * math.cos(az), speed * math.cos(el) * math.sin(az), speed * math.sin(el)]


rng = np.random.default_rng(20261212)
FALL_CASES = [(10 ** rng.uniform(-3, 4), rng.uniform(-90, 90)) for _ in range(30)]
FALL_CASES += [(100.0, 0.0), (100.0, 90.0), (100.0, -90.0), (1e-3, 45.0), (1e4, -45.0)]

LAUNCH_CASES = [
    (10 ** rng.uniform(0, math.log10(2000)), rng.uniform(1, 90), rng.uniform(0, 360), rng.uniform(-90, 90))
    for _ in range(30)
]
LAUNCH_CASES += [(300.0, 30.0, az, lat) for az in (0.0, 90.0, 180.0, 270.0) for lat in (-60.0, 0.0, 45.0, 90.0)]
LAUNCH_CASES += [(1.0, 1.0, 90.0, 45.0), (2000.0, 90.0, 0.0, 30.0), (2000.0, 89.0, 45.0, -89.0)]


@pytest.mark.parametrize("height, lat", FALL_CASES)
def test_fall_exact_matches_integration(height, lat):
    ref = reference.integrate([0, 0, height], [0, 0, 0], lat, 9.80665, OMEGA)
    result = fall.fall_from_rest(height, lat)
    assert_close(result.south_exact_m, ref.position[0])
    assert_close(result.east_exact_m, ref.position[1])
    assert_close(result.fall_time_exact_s, ref.time, rel=1e-13, abs_=0)


@pytest.mark.parametrize("speed, elevation, azimuth, lat", LAUNCH_CASES)
def test_launch_exact_matches_integration(speed, elevation, azimuth, lat):
    v0 = launch_velocity(speed, elevation, azimuth)
    ref = reference.integrate([0, 0, 0], v0, lat, 9.80665, OMEGA)
    result = launch.launch(speed, elevation, lat, azimuth)
    track = np.array([-math.cos(math.radians(azimuth)), math.sin(math.radians(azimuth)), 0])
    right = np.array([math.sin(math.radians(azimuth)), math.cos(math.radians(azimuth)), 0])
    assert_close(result.downrange_exact_m, ref.displacement @ track)
    assert_close(result.right_exact_m, ref.displacement @ right)
    assert_close(result.south_exact_m, ref.position[0], abs_=1e-12 + 1e-12 * abs(ref.position[1]))
    assert_close(result.east_exact_m, ref.position[1], abs_=1e-12 + 1e-12 * abs(ref.position[0]))
    assert_close(result.flight_time_exact_s, ref.time, rel=1e-13, abs_=0)


def test_displacement_components_each_match():
    """Landing displacement in (south, east) to 1e-9 relative, component by component."""
    for speed, elevation, azimuth, lat in LAUNCH_CASES:
        v0 = launch_velocity(speed, elevation, azimuth)
        ref = reference.integrate([0, 0, 0], v0, lat, 9.80665, OMEGA)
        exact = uniform.landing((0.0, 0.0, 0.0), tuple(v0), lat)
        assert_close(exact.displacement_m[0], ref.displacement[0])
        assert_close(exact.displacement_m[1], ref.displacement[1])


@pytest.mark.parametrize("height, lat", [(100.0, 45.0), (1e4, -20.0), (3.0, 80.0)])
def test_vertical_throw_apex_and_landing_match_integration(height, lat):
    v = math.sqrt(2 * 9.80665 * height)
    t_top, top = reference.apex([0, 0, 0], [0, 0, v], lat, 9.80665, OMEGA)
    ref = reference.integrate([0, 0, 0], [0, 0, v], lat, 9.80665, OMEGA)
    result = launch.vertical_throw(lat, height_m=height)
    assert_close(result.apex_time_exact_s, t_top, rel=1e-12, abs_=0)
    assert_close(result.apex_east_exact_m, top[1], rel=1e-9, abs_=1e-12)
    assert_close(result.apex_south_exact_m, top[0], rel=1e-7, abs_=1e-12)  # v_y ≠ 0 there: timing-limited
    assert_close(result.apex_height_exact_m, top[2], rel=1e-12, abs_=0)
    assert_close(result.land_east_exact_m, ref.position[1])
    assert_close(result.land_south_exact_m, ref.position[0])


def test_state_at_time_matches_integration():
    r0, v0, lat, g, w = [1.0, -2.0, 50.0], [30.0, 40.0, 20.0], 37.0, 9.81, 3e-3
    ref = reference.integrate(r0, v0, lat, g, w)
    times = np.linspace(0.0, ref.time, 7)
    (x, y, z), (vx, vy, vz) = uniform.state_at(times, tuple(r0), tuple(v0), lat, g, w)
    d = ref.solution.sol(times)
    flat = np.array(r0)[:, None] + np.array(v0)[:, None] * times - 0.5 * g * np.array([0, 0, 1.0])[:, None] * times**2
    flat_v = np.array(v0)[:, None] - g * np.array([0, 0, 1.0])[:, None] * times
    assert_close([x, y, z], flat + d[:3], rel=1e-11, abs_=1e-10)  # z ≈ 0 at the last time
    assert_close([vx, vy, vz], flat_v + d[3:], rel=1e-11, abs_=1e-10)


def test_large_rotation_still_exact():
    """ωT of order one (a demonstration with a sped-up Earth): still exact."""
    ref = reference.integrate([0, 0, 100.0], [0, 0, 0], 30.0, 9.81, 0.1)
    exact = uniform.landing((0.0, 0.0, 100.0), (0.0, 0.0, 0.0), 30.0, 9.81, 0.1)
    assert abs(exact.time_s - exact.flat_time_s) > 0.01
    assert_close(exact.position_m[:2], ref.position[:2], rel=1e-9)
    assert_close(exact.time_s, ref.time, rel=1e-12, abs_=0)


def test_arrays_broadcast_and_equal_scalar_calls():
    heights = np.array([[1.0], [100.0], [5000.0]])
    lats = np.array([-60.0, 0.0, 15.0, 90.0])
    table = fall.fall_from_rest(heights, lats)
    assert table.east_exact_m.shape == (3, 4)
    for i, h in enumerate(heights[:, 0]):
        for j, lat in enumerate(lats):
            one = fall.fall_from_rest(float(h), float(lat))
            assert table.east_exact_m[i, j] == pytest.approx(one.east_exact_m, rel=1e-15, abs=1e-300)
            assert table.south_exact_m[i, j] == pytest.approx(one.south_exact_m, rel=1e-15, abs=1e-300)
            assert table.south_second_m[i, j] == pytest.approx(one.south_second_m, rel=1e-15, abs=1e-300)


@pytest.mark.parametrize("omegas", [(7.292115e-5, 1e-4), (7.292115e-5, 0.5)], ids=["closed form", "safe steps"])
def test_landing_of_an_omega_array_has_its_shape(omegas):
    """Only ω an array: every field of the landing has the array's shape, whether the
    closed form's Newton step (small ω t) or the safe steps (a fast turn) solved it, and
    each case equals its scalar call."""
    omega = np.array(omegas)
    result = uniform.landing((0.0, 0.0, 0.0), (0.0, 10.0, 20.0), 45.0, 9.81, omega)
    for name in ("time_s", "flat_time_s", "time_shift_s", "status"):
        assert np.shape(getattr(result, name)) == omega.shape, name
    for name in ("position_m", "displacement_m"):
        assert all(np.shape(v) == omega.shape for v in getattr(result, name)), name
    for k, w in enumerate(omegas):
        one = uniform.landing((0.0, 0.0, 0.0), (0.0, 10.0, 20.0), 45.0, 9.81, w)
        assert result.flat_time_s[k] == one.flat_time_s == 40.0 / 9.81
        assert result.time_s[k] == pytest.approx(one.time_s, rel=1e-14, abs=0)


def test_scalar_call_returns_floats():
    """Plain floats in, plain numbers out: floats, and ints for the status codes."""
    result = launch.launch(100.0, 45.0, 45.0)
    assert all(type(v) is (int if "status" in k else float) for k, v in result._asdict().items())


@pytest.mark.parametrize("speed", [1e-300, 1e-200, 1e-160, 1e-155, 1e-150])
def test_a_throw_too_slow_for_its_square_lands_at_2v_over_g(speed):
    """v_z² underflows below ~1e-154 m/s (to zero below ~1e-162): the flat speed of descent
    √(v_z² + 2g z₀) must still be v_z from the ground (it divided by zero at 1e-300). The flight
    lasts ~1e-300 s, so the rotation's share, (ωT)², is far below rounding: T = 2v/g."""
    g = 9.80665
    alone = uniform.landing((0.0, 0.0, 0.0), (0.0, 0.0, speed), 45.0, g)
    assert alone.status == uniform.LANDED
    assert alone.time_s == pytest.approx(2 * speed / g, rel=1e-15, abs=0)
    swept = uniform.landing((0.0, 0.0, 0.0), (0.0, 0.0, np.array([speed, 1.0])), 45.0, g)
    assert swept.time_s[0] == pytest.approx(2 * speed / g, rel=1e-15, abs=0)
    assert swept.time_s[1] == pytest.approx(uniform.landing((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 45.0, g).time_s,
                                            rel=1e-14, abs=0)
