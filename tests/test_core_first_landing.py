"""The FIRST landing and the FIRST apex under fast rotation, both models,
against the first event of an independent DOP853 integration."""

import math
import warnings

import numpy as np
import pytest

import reference_sphere as ref
from rotframe.core import fall, launch, sphere, uniform


def assert_close(actual, expected, rel, abs_):
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    assert np.all(np.abs(actual - expected) <= rel * np.abs(expected) + abs_), (actual, expected)


def fast_uniform_cases(count, seed):
    """Drops and launches with ωT between 1 and 50 (large ω, small g)."""
    rng = np.random.default_rng(seed)
    cases = []
    for k in range(count):
        g = 10 ** rng.uniform(-2, 1)
        lat = rng.uniform(-90, 90)
        if k % 2:
            r0, v0 = [0.0, 0.0, float(10 ** rng.uniform(0, 3))], [0.0, 0.0, 0.0]
        else:
            r0, v0 = [0.0, 0.0, 0.0], list(ref.launch_velocity(10 ** rng.uniform(0, 2), rng.uniform(5, 90),
                                                                 rng.uniform(0, 360)))
        descent = math.sqrt(v0[2] ** 2 + 2 * g * r0[2])
        t_flat = (v0[2] + descent) / g
        omega = 10 ** rng.uniform(0, math.log10(50)) / t_flat
        cases.append((r0, [float(v) for v in v0], float(lat), float(g), float(omega)))
    return cases


UNIFORM_CASES = fast_uniform_cases(40, 2718)


@pytest.mark.parametrize("r0, v0, lat, g, omega", UNIFORM_CASES)
def test_uniform_landing_is_the_first(r0, v0, lat, g, omega):
    flight = ref.fly(r0, v0, lat, g, omega, gradient=False)
    result = uniform.landing(tuple(r0), tuple(v0), lat, g, omega)
    assert result.status == uniform.LANDED
    scale = max(np.linalg.norm(flight.landing.position), 1.0)
    assert_close(result.time_s, flight.landing.time, 1e-9, 0.0)
    assert_close(result.position_m[:2], flight.landing.position[:2], 1e-7, 1e-9 * scale)


@pytest.mark.parametrize("r0, v0, lat, g, omega", [c for c in UNIFORM_CASES if c[1][2] > 0])
def test_uniform_apex_is_the_first(r0, v0, lat, g, omega):
    flight = ref.fly(r0, v0, lat, g, omega, gradient=False)
    top = uniform.apex(tuple(r0), tuple(v0), lat, g, omega)
    assert top.status == uniform.FOUND
    assert_close(top.time_s, flight.apex.time, 1e-9, 0.0)
    scale = max(np.linalg.norm(flight.apex.position), 1.0)
    assert_close(top.position_m, flight.apex.position, 1e-7, 1e-9 * scale)


@pytest.mark.parametrize("lat", [0.0, 20.0])
def test_uniform_small_rotation_with_coriolis_lift_above_gravity(lat):
    """ωT < 0.1, but 2ωv > g at 20 km/s due east: z(t) is not concave, the
    small-rotation path must be refused (it would return a root near the flat
    time) and the body comes down only after some 4400 s."""
    v0 = [float(v) for v in ref.launch_velocity(2e4, 1.0, 90.0)]
    t_flat = 2 * v0[2] / 9.80665
    # The certificate of a unique root (z concave over the flight) refuses it;
    # an ordinary launch passes.
    assert not uniform._concave_until(uniform._problem((0.0, 0.0, 0.0), tuple(v0), lat, 9.80665, 8e-4)[0],
                                      1.5 * t_flat)
    assert uniform._concave_until(uniform._problem((0.0, 0.0, 0.0), (0.0, 300.0, 300.0), lat, 9.80665, 7.292115e-5)[0],
                                  1.5 * 61.2)
    result = uniform.landing((0.0, 0.0, 0.0), tuple(v0), lat, 9.80665, 8e-4)
    assert result.flat_time_s * 1.5 * 8e-4 < 0.1 and result.time_s > 4000
    flight = ref.fly([0, 0, 0], v0, lat, 9.80665, 8e-4, gradient=False, t_max=1e5)
    assert result.time_s == pytest.approx(flight.landing.time, rel=1e-9)
    assert_close(result.position_m[:2], flight.landing.position[:2], 1e-7, 1e-9 * 4e7)


def test_uniform_arrays_mix_the_fast_path_and_safe_steps():
    """A slow and a fast case in one call: each gets its own first landing."""
    heights = np.array([100.0, 100.0, 50.0])
    omegas = np.array([7.292115e-5, 3.0, 0.8])
    many = fall.fall_from_rest(heights, 45.0, 9.80665, omegas)
    for k in range(3):
        one = fall.fall_from_rest(float(heights[k]), 45.0, 9.80665, float(omegas[k]))
        assert many.fall_time_exact_s[k] == pytest.approx(one.fall_time_exact_s, rel=1e-14)
        assert many.east_exact_m[k] == pytest.approx(one.east_exact_m, rel=1e-12)
    assert many.fall_time_exact_s[1] < 1.1  # the first landing, not the one at 9.37 s


class TestRegressions:
    """Three fast rotations where a later root used to be returned."""

    def test_drop_at_omega_3(self):
        r = fall.fall_from_rest(100.0, 45.0, omega_rad_s=3.0)
        flight = ref.fly([0, 0, 100.0], [0, 0, 0], 45.0, 9.80665, 3.0, gradient=False)
        assert r.fall_time_exact_s == pytest.approx(1.04, abs=0.005)  # was 9.37 s, 1954 m west
        assert r.fall_time_exact_s == pytest.approx(flight.landing.time, rel=1e-9)
        assert r.east_exact_m == pytest.approx(flight.landing.position[1], rel=1e-8)

    def test_launch_at_omega_half(self):
        r = launch.launch(100.0, 45.0, 45.0, omega_rad_s=0.5)
        assert r.landing_status_exact == uniform.LANDED  # was: no landing
        assert r.flight_time_exact_s == pytest.approx(5.9, abs=0.02)
        v0 = ref.launch_velocity(100.0, 45.0, 90.0)
        flight = ref.fly([0, 0, 0], v0, 45.0, 9.80665, 0.5, gradient=False)
        assert r.flight_time_exact_s == pytest.approx(flight.landing.time, rel=1e-9)

    def test_vertical_throw_apex_at_omega_0_7(self):
        r = launch.vertical_throw(45.0, height_m=100.0, omega_rad_s=0.7)
        assert r.apex_height_exact_m == pytest.approx(40.2, abs=0.1)  # was 209 m
        assert r.apex_time_exact_s == pytest.approx(1.55, abs=0.01)
        flight = ref.fly([0, 0, 0], [0, 0, math.sqrt(2 * 9.80665 * 100.0)], 45.0, 9.80665, 0.7, gradient=False)
        assert r.apex_time_exact_s == pytest.approx(flight.apex.time, rel=1e-9)
        assert r.flight_time_exact_s == pytest.approx(flight.landing.time, rel=1e-9)


def fast_sphere_cases(count, seed):
    """Small worlds spinning up to 95 % of ω²R = g: ωT up to about √(2h/R)·…, with
    drops from heights comparable to R and launches fast enough to curve round."""
    rng = np.random.default_rng(seed)
    cases = []
    for k in range(count):
        radius = float(10 ** rng.uniform(4, 6.5))
        g = float(10 ** rng.uniform(-1, 1))
        omega = float(rng.uniform(0.3, 0.95) * math.sqrt(g / radius))
        lat = float(rng.uniform(-90, 90))
        if k % 2:
            # Released above the level ground and inside the synchronous radius
            # (beyond it the body leaves: see TestStatus).
            gm = sphere.site(lat, g, omega, radius).gm_m3_s2
            synchronous = (gm / omega**2) ** (1 / 3)
            while True:
                r0, v0 = [0.0, 0.0, radius * 10 ** rng.uniform(-2, 0.3)], [0.0, 0.0, 0.0]
                if sphere.height(tuple(r0), lat, g, omega, radius) > 0 and radius + r0[2] < 0.95 * synchronous:
                    break
        else:
            speed = math.sqrt(g * radius) * rng.uniform(0.05, 0.9)
            r0, v0 = [0.0, 0.0, 0.0], [float(v) for v in ref.launch_velocity(speed, rng.uniform(5, 90),
                                                                                rng.uniform(0, 360))]
        cases.append((r0, v0, lat, g, omega, radius))
    return cases


@pytest.mark.parametrize("r0, v0, lat, g, omega, radius", fast_sphere_cases(30, 1618))
def test_sphere_landing_is_the_first(r0, v0, lat, g, omega, radius):
    flight = ref.fly(r0, v0, lat, g, omega, radius)
    result = sphere.landing(tuple(r0), tuple(v0), lat, g, omega, radius)
    assert result.status == sphere.LANDED
    scale = max(np.linalg.norm(flight.landing.position), 1e-3)
    assert_close(result.time_s, flight.landing.time, 1e-9, 0.0)
    assert_close(result.position_m[:2], flight.landing.position[:2], 1e-7, 1e-10 * scale)
    if flight.apex is not None and v0[2] > 0:
        top = sphere.apex(tuple(r0), tuple(v0), lat, g, omega, radius)
        assert top.status == sphere.FOUND
        assert_close(top.time_s, flight.apex.time, 1e-9, 0.0)


@pytest.mark.parametrize("height_over_r", [0.5, 1.0, 3.0])
def test_sphere_drop_from_heights_comparable_to_r(height_over_r):
    h = height_over_r * 6.371e6
    flight = ref.fly([0, 0, h], [0, 0, 0], 40.0, 9.80665, 7.292115e-5)
    r = fall.fall_from_rest(h, 40.0)
    assert r.landing_status_sphere == sphere.LANDED
    assert r.fall_time_sphere_s == pytest.approx(flight.landing.time, rel=1e-9)
    assert r.south_sphere_m == pytest.approx(flight.landing.position[0], rel=1e-7)
    assert r.east_sphere_m == pytest.approx(flight.landing.position[1], rel=1e-7)


class TestStatus:
    def test_escape_is_no_landing(self):
        r = sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, 12e3), 30.0)  # above escape speed
        assert r.status == sphere.NO_LANDING and math.isnan(r.time_s)
        beyond = fall.fall_from_rest(1e8, 0.0)  # released beyond the synchronous radius
        assert beyond.landing_status_sphere == sphere.NO_LANDING
        assert beyond.landing_status_exact == uniform.LANDED

    def test_released_beyond_the_synchronous_radius_never_lands(self):
        """A small world spinning fast (ω²R = 0.26 g₀): released 1.44 R up, the
        body recedes (unbound). The integration's first zero of Φ − Φ_F is on the
        level surface's outer sheet, beyond the synchronous radius: not the ground."""
        args = (19.94, 2.0138, 0.0080419, 10736.24)
        r0 = (0.0, 0.0, 15430.88)
        r = sphere.landing(r0, (0.0, 0.0, 0.0), *args)
        assert r.status == sphere.NO_LANDING
        flight = ref.fly(list(r0), [0, 0, 0], *args)
        synchronous = (flight.earth.gm / args[2] ** 2) ** (1 / 3)
        assert np.linalg.norm(flight.earth.r_c + flight.landing.position) > synchronous

    @pytest.mark.parametrize("height, lat", [(3e7, 0.0), (3e7, 45.0), (3e7, -45.0), (2.6e7, 0.0)])
    def test_a_bound_orbit_whose_periapsis_is_above_the_ground_never_lands(self, height, lat):
        """fall --height 3e7 --lat 0 said 'first landing not guaranteed': the orbit is bound
        (released inside the synchronous radius) and its lowest point is far above the
        ground, which the integration confirms over three of its revolutions."""
        r = fall.fall_from_rest(height, lat)
        assert r.landing_status_sphere == sphere.NO_LANDING and math.isnan(r.fall_time_sphere_s)
        flight = ref.fly([0, 0, height], [0, 0, 0], lat, 9.80665, 7.292115e-5, t_max=3 * 86400.0)
        assert flight.landing is None
        times = np.linspace(0.0, 3 * 86400.0, 20001)
        lowest = min(ref.level_height(flight.earth, flight.position(t)) for t in times)
        assert lowest > 1e5  # not a near miss: over 100 km above the ground all along
        synchronous = (flight.earth.gm / 7.292115e-5 ** 2) ** (1 / 3)
        assert np.linalg.norm(flight.earth.r_c + np.array([0, 0, height])) < synchronous  # bound, not receding

    @pytest.mark.parametrize("height, lat", [(1e7, 0.0), (2e7, 0.0), (3e7, -60.0)])
    def test_a_bound_orbit_whose_periapsis_is_below_the_ground_still_lands(self, height, lat):
        r = fall.fall_from_rest(height, lat)
        flight = ref.fly([0, 0, height], [0, 0, 0], lat, 9.80665, 7.292115e-5)
        assert r.landing_status_sphere == sphere.LANDED
        assert r.fall_time_sphere_s == pytest.approx(flight.landing.time, rel=1e-9)

    def test_the_periapsis_decides_in_a_sweep_as_for_one_case(self):
        heights = np.array([1e7, 2e7, 2.6e7, 3e7, 1e8])
        swept = fall.fall_from_rest(heights, 0.0).landing_status_sphere
        assert list(swept) == [fall.fall_from_rest(float(h), 0.0).landing_status_sphere for h in heights]
        assert list(swept) == [sphere.LANDED, sphere.LANDED, sphere.NO_LANDING, sphere.NO_LANDING, sphere.NO_LANDING]

    @pytest.mark.parametrize("direction", [(1.0, 0.0, 0.0), (0.0, 0.0, 1.0)], ids=["south", "up"])
    def test_an_array_with_cases_that_never_land_warns_of_nothing(self, direction):
        """A sweep with escapes and not-guaranteed shots among landings (at 45°): each case as
        alone, NaN where nothing landed, and no NumPy warning (a notebook shows them; events
        that never come have no finishing step to extrapolate over)."""
        speeds = np.array([12e3, 50.0, 11e3, 11.3e3, 9e3, 7.9e3])
        velocity = tuple(c * speeds for c in direction)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            swept = sphere.landing((0.0, 0.0, 1.0), velocity, 45.0)
            apexes = sphere.apex((0.0, 0.0, 1.0), (velocity[0], velocity[1], velocity[2] + 10.0), 45.0)
        assert {sphere.LANDED, sphere.NO_LANDING} <= set(swept.status.tolist())
        for k, speed in enumerate(speeds):
            case = tuple(float(c * speed) for c in direction)
            alone = sphere.landing((0.0, 0.0, 1.0), case, 45.0)
            assert swept.status[k] == alone.status
            got = [swept.time_s[k], *(p[k] for p in swept.position_m)]
            want = [alone.time_s, *alone.position_m]
            assert np.array_equal(np.isnan(got), np.isnan(want)) and np.isnan(want[0]) == (alone.status != sphere.LANDED)
            if alone.status == sphere.LANDED:
                assert_close(got, want, 1e-12, 1e-12)
            apex_alone = sphere.apex((0.0, 0.0, 1.0), (case[0], case[1], case[2] + 10.0), 45.0)
            assert apexes.status[k] == apex_alone.status == sphere.FOUND
            assert_close(apexes.time_s[k], apex_alone.time_s, 1e-12, 0.0)

    def test_a_bound_orbit_from_far_away_lands(self):
        r = fall.fall_from_rest(1e8, 90.0)  # on the axis: straight down in about 17 hours
        assert r.landing_status_sphere == sphere.LANDED and 6e4 < r.fall_time_sphere_s < 6.1e4

    def test_not_guaranteed_is_said(self):
        # 11 km/s straight up from the equator: a bound orbit whose apoapsis
        # (~31 R) lies beyond the outer sheet of the level surface (centrifugal
        # potential there below Φ_F): the first zero of ζ is not the ground.
        r = sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, 11e3), 0.0)
        assert r.status == sphere.NOT_GUARANTEED and math.isnan(r.time_s) and math.isnan(r.position_m[0])
        assert sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, 9e3), 0.0).status == sphere.LANDED

    def test_open_level_surface_near_break_up(self):
        # g = 1e-6 with Earth's ω and R: a planet at break-up whose level surface
        # through F misses the equator plane; F's sheet is still the ground.
        r = fall.fall_from_rest(100.0, 45.0, 1e-6)
        assert r.landing_status_sphere == sphere.LANDED
        flight = ref.fly([0, 0, 100.0], [0, 0, 0], 45.0, 1e-6, 7.292115e-5)
        assert r.fall_time_sphere_s == pytest.approx(flight.landing.time, rel=1e-9)

    def test_codes_are_distinct_and_shared(self):
        assert (sphere.LANDED, sphere.NO_LANDING, sphere.NOT_GUARANTEED, sphere.OUTSIDE) == (0, 1, 2, 3)
        assert (uniform.LANDED, uniform.NO_LANDING, uniform.NOT_GUARANTEED) == (0, 1, 2)
        assert uniform.FOUND == uniform.LANDED and uniform.NEVER == uniform.NO_LANDING
