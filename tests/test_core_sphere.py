"""The spherical-Earth solver (docs/physics.md, model 3) against an independent
DOP853 integration, docs/physics.md's reference values, its limits and symmetries."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import reference_sphere as ref
from rotframe.core import InvalidInput, fall, launch, sphere, uniform
from rotframe.core.constants import EARTH_MEAN_RADIUS_M as R_EARTH
from rotframe.core.constants import EARTH_ROTATION_RATE_RAD_S as OMEGA

REL, ABS = 1e-6, 1e-12  # per component: whichever is larger
TIME_REL = 1e-9


def assert_components(actual, expected, rel=REL, abs_=ABS):
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    assert np.all(np.abs(actual - expected) <= np.maximum(rel * np.abs(expected), abs_)), (actual, expected)


def assert_time(actual, expected):
    assert abs(actual - expected) <= TIME_REL * expected, (actual, expected)


rng = np.random.default_rng(31415)
DROPS = [(10 ** rng.uniform(-3, 5), rng.uniform(-90, 90), rng.choice([9.80665, 9.81, 3.7])) for _ in range(24)]
DROPS += [(100.0, 0.0, 9.8), (100.0, 90.0, 9.8), (100.0, -90.0, 9.8), (1e-3, 45.0, 9.8), (1e5, -45.0, 9.8),
          (1.0, -89.9, 9.8), (3e4, 0.1, 9.8)]
LAUNCHES = [(10 ** rng.uniform(0, math.log10(3000)), rng.uniform(1, 90), rng.uniform(0, 360), rng.uniform(-90, 90))
            for _ in range(24)]
LAUNCHES += [(3000.0, 45.0, 90.0, 45.0), (3000.0, 89.0, 0.0, -60.0), (1.0, 1.0, 270.0, 10.0), (800.0, 45.0, 90.0, 45.0),
             (500.0, 30.0, 0.0, 90.0), (500.0, 30.0, 180.0, 0.0), (2000.0, 5.0, 135.0, -20.0)]
THROWS = [(10 ** rng.uniform(0, 5), rng.uniform(-90, 90)) for _ in range(10)] + [(510.2, 45.0), (100.0, -90.0)]


@pytest.mark.parametrize("height, lat, g", DROPS)
def test_drop_matches_integration(height, lat, g):
    flight = ref.fly([0, 0, height], [0, 0, 0], lat, g, OMEGA)
    exact = sphere.landing((0.0, 0.0, height), (0.0, 0.0, 0.0), lat, g)
    assert exact.status == sphere.LANDED
    assert_components(exact.position_m[:2], flight.landing.position[:2])
    assert_time(exact.time_s, flight.landing.time)


@pytest.mark.parametrize("speed, elevation, azimuth, lat", LAUNCHES)
def test_launch_matches_integration(speed, elevation, azimuth, lat):
    v0 = ref.launch_velocity(speed, elevation, azimuth)
    flight = ref.fly([0, 0, 0], v0, lat, 9.80665, OMEGA)
    still = ref.fly([0, 0, 0], v0, lat, 9.80665, 0.0)  # the range's reference: the same model without rotation
    result = launch.launch(speed, elevation, lat, azimuth)
    az = math.radians(azimuth)
    track, right = np.array([-math.cos(az), math.sin(az)]), np.array([math.sin(az), math.cos(az)])
    landing = flight.landing.position[:2]
    assert_components([result.south_sphere_m, result.east_sphere_m], landing, abs_=1e-12 + 1e-13 * abs(landing).max())
    assert_time(result.flight_time_sphere_s, flight.landing.time)
    assert_components(result.range_sphere_m, still.landing.position[:2] @ track)
    # Lateral and downrange deflections: differences of landing points, so the
    # reference's own rounding of the landing point sets the floor.
    floor = 1e-11 * abs(landing).max()
    assert_components(result.right_sphere_m, landing @ right, abs_=max(ABS, floor))
    assert_components(result.downrange_sphere_m, (landing - still.landing.position[:2]) @ track, abs_=max(ABS, floor))


@pytest.mark.parametrize("height, lat", THROWS)
def test_vertical_throw_matches_integration(height, lat):
    v = math.sqrt(2 * 9.80665 * height)
    flight = ref.fly([0, 0, 0], [0, 0, v], lat, 9.80665, OMEGA)
    result = launch.vertical_throw(lat, height_m=height)
    assert_components([result.land_south_sphere_m, result.land_east_sphere_m], flight.landing.position[:2])
    assert_time(result.flight_time_sphere_s, flight.landing.time)
    assert_time(result.apex_time_sphere_s, flight.apex.time)
    assert_components(result.apex_height_sphere_m, flight.apex.position[2], rel=1e-12)
    assert_components(result.apex_east_sphere_m, flight.apex.position[1])
    # v_y ≠ 0 at the top: the apex's east–west position is timing-limited, the
    # south one (v_x ≈ 0) is not.
    assert_components(result.apex_south_sphere_m, flight.apex.position[0])


def test_state_along_the_path_matches_integration():
    r0, v0, lat = [3.0, -4.0, 200.0], [30.0, 40.0, 20.0], 37.0
    flight = ref.fly(r0, v0, lat, 9.81, 3e-4, radius=2e6)
    times = np.linspace(0.0, flight.landing.time, 6)
    (x, y, z), (vx, vy, vz) = sphere.state_at(times, tuple(r0), tuple(v0), lat, 9.81, 3e-4, 2e6)
    for k, t in enumerate(times):
        assert_components([x[k], y[k], z[k]], flight.position(t), rel=1e-10, abs_=1e-10)
    assert_components([vx[-1], vy[-1], vz[-1]], flight.landing.velocity, rel=1e-10, abs_=1e-10)


class TestReferenceTable:
    """docs/physics.md's table (made by an independent integration), to its digits."""

    def test_drop_100_m(self):
        r = fall.fall_from_rest(100.0, 45.0, 9.8)
        unit = OMEGA**2 * 100.0**2 * 0.5 / 9.8
        assert round(r.south_sphere_m * 1e6, 3) == 10.864
        assert round(r.south_sphere_m / unit, 4) == 4.0043
        assert round(r.east_sphere_m * 1e3, 4) == 15.5293
        assert round(r.fall_time_sphere_s, 6) == 4.517599

    def test_reich_1831(self):
        lat = 50 + 53 / 60 + 12.5 / 3600
        r = fall.fall_from_rest(158.5, lat, 9.8)
        assert round(r.east_sphere_m * 1e3, 3) == 27.647
        assert round(r.south_sphere_m * 1e6, 2) == 26.72

    def test_thrown_up_at_100_m_s(self):
        r = launch.vertical_throw(45.0, speed_m_s=100.0, g_m_s2=9.8)
        assert round(r.land_east_sphere_m, 3) == -0.716
        assert round(r.land_south_sphere_m * 1e6, 2) == 0.93
        # docs/physics.md: "564 µm north" for the uniform model; the value is 564.97 µm
        # (the table truncates it), 8 ω²h² s c/g to the fifth digit.
        assert -565.0e-6 < r.land_south_exact_m < -564.9e-6
        assert r.land_south_exact_m == pytest.approx(r.land_south_second_m, rel=1e-5)

    def test_800_m_s_due_east(self):
        r = launch.launch(800.0, 45.0, 45.0, 90.0, 9.80665)
        assert round(r.right_sphere_m, 1) == 398.3
        assert round(r.downrange_sphere_m, 1) == 259.2
        assert round(r.flight_time_sphere_s, 2) == 117.06


def coefficient(height, w, lat=45.0, g=9.8):
    """The sphere's south deflection of a drop in units of ω²h² s c/g."""
    s, c = math.sin(math.radians(lat)), math.cos(math.radians(lat))
    return sphere.landing((0.0, 0.0, height), (0.0, 0.0, 0.0), lat, g, w).position_m[0] / (w * w * height**2 * s * c / g)


def slope(x, y):
    return np.polyfit(np.log(x), np.log(y), 1)[0]


class TestSecondOrder:
    def test_south_coefficient_tends_to_4_at_order_k_over_g(self):
        """C(h, ω) = 4 + O(ω²R/g) + O(h/R): at h = 1 cm, C − 4 falls as ω² (k = ω²R)."""
        omegas = OMEGA * 2.0 ** -np.arange(0, 5)
        errors = [coefficient(0.01, w) - 4 for w in omegas]
        assert slope(omegas, errors) == pytest.approx(2.0, abs=0.05)
        assert abs(errors[-1]) < 3e-5

    def test_south_coefficient_tends_to_4_at_order_h_over_r(self):
        """At a tiny rotation (its O(k/g) part removed), C − 4 falls as h/R."""
        w = OMEGA / 1024
        base = coefficient(1e-3, w) - 4  # the O(k/g) part, h/R ≈ 2e-10 there
        heights = np.array([1e4, 3e3, 1e3, 3e2])
        errors = [coefficient(h, w) - 4 - base for h in heights]
        assert slope(heights, errors) == pytest.approx(1.0, abs=0.03)
        assert abs(coefficient(1.0, w) - 4) < 1e-6

    def test_south_coefficient_splits_into_uniform_and_gradient(self):
        """4 = the uniform model's 3/2 (2/3 Coriolis + 5/6 centrifugal) + gravity's gradient 5/2."""
        r = fall.fall_from_rest(1.0, 30.0, 9.8, OMEGA / 64)
        assert r.south_sphere_m / r.south_second_sphere_m == pytest.approx(1.0, abs=2e-5)
        assert r.south_exact_m / r.south_second_m == pytest.approx(1.0, abs=1e-9)
        assert (r.south_sphere_m - r.south_exact_m) / r.south_second_gradient_m == pytest.approx(1.0, abs=5e-5)
        assert r.south_second_sphere_m == pytest.approx(r.south_second_m + r.south_second_gradient_m, rel=1e-15, abs=0)
        assert r.south_second_gradient_m / r.south_second_m == pytest.approx(5 / 3, rel=1e-15)

    def test_vertical_throw_has_no_north_south_term_at_second_order(self):
        """Sphere: the landing's north–south offset falls faster than ω² (as ω⁴ at
        small h/R); the uniform model's falls as ω² with coefficient −8."""
        omegas = OMEGA * 2.0 ** -np.arange(0, 5)
        sphere_south, uniform_south, units = [], [], []
        for w in omegas:
            r = launch.vertical_throw(45.0, height_m=0.1, g_m_s2=9.8, omega_rad_s=w)
            sphere_south.append(abs(r.land_south_sphere_m))
            uniform_south.append(abs(r.land_south_exact_m))
            units.append(w * w * 0.01 * 0.5 / 9.8)
        assert slope(omegas, uniform_south) == pytest.approx(2.0, abs=1e-3)
        assert slope(omegas, sphere_south) == pytest.approx(4.0, abs=0.05)
        assert np.all(np.array(sphere_south) / units < 0.02)
        assert uniform_south[-1] / units[-1] == pytest.approx(8.0, rel=1e-6)
        r = launch.vertical_throw(45.0, height_m=0.1, g_m_s2=9.8)
        assert (r.land_south_second_coriolis_m + r.land_south_second_centrifugal_m
                == pytest.approx(r.land_south_second_m, rel=1e-15, abs=0))
        assert r.land_south_second_m + r.land_south_second_gradient_m == pytest.approx(0.0, abs=1e-30)
        assert r.land_south_second_sphere_m == 0.0


class TestFlatEarthLimit:
    """h/R → 0 (at fixed ω; R → ∞ at fixed ω is not a limit of this model)."""

    def test_east_deflection_approaches_the_uniform_model_at_order_h_over_r(self):
        heights = np.array([3e4, 1e4, 3e3, 1e3, 3e2])
        errors = []
        for h in heights:
            r = fall.fall_from_rest(h, 40.0)
            errors.append(abs(r.east_sphere_m / r.east_exact_m - 1))
        assert slope(heights / R_EARTH, errors) == pytest.approx(1.0, abs=0.02)
        assert errors[-1] < heights[-1] / R_EARTH  # about 0.6 h/R

    def test_lateral_deflection_approaches_the_uniform_model_at_order_range_over_r(self):
        speeds = np.array([2000.0, 1000.0, 500.0, 250.0, 125.0])
        errors, strain = [], []
        for v in speeds:
            r = launch.launch(v, 45.0, 50.0, 30.0)
            errors.append(abs(r.right_sphere_m / r.right_exact_m - 1))
            strain.append(r.flat_earth_strain)
        assert slope(strain, errors) == pytest.approx(1.0, abs=0.05)
        assert strain[2] == pytest.approx(launch.launch(500.0, 45.0, 50.0, 30.0).range_m / R_EARTH)


class TestSymmetries:
    @pytest.mark.parametrize("height", [1.0, 1e3])
    def test_no_rotation_no_deflection(self, height):
        r = fall.fall_from_rest(height, 45.0, 9.8, 0.0)
        assert r.south_sphere_m == 0.0 and r.east_sphere_m == 0.0
        assert r.fall_time_sphere_s > r.fall_time_s  # gravity weakens with height
        t = launch.launch(300.0, 30.0, 45.0, 33.0, 9.8, 0.0)
        assert t.right_sphere_m == pytest.approx(0.0, abs=1e-12) and t.downrange_sphere_m == 0.0

    @pytest.mark.parametrize("lat", [10.0, 45.0, 80.0])
    def test_southern_hemisphere_mirrors(self, lat):
        north = fall.fall_from_rest(500.0, lat)
        south = fall.fall_from_rest(500.0, -lat)
        assert south.east_sphere_m == pytest.approx(north.east_sphere_m, rel=1e-14)
        assert south.south_sphere_m == pytest.approx(-north.south_sphere_m, rel=1e-13)
        assert north.south_sphere_m > 0  # toward the equator in both hemispheres
        right_n = launch.launch(700.0, 40.0, lat, 90.0).right_sphere_m
        right_s = launch.launch(700.0, 40.0, -lat, 90.0).right_sphere_m
        assert right_n > 0 > right_s  # right in the north, left in the south


class TestInterface:
    def test_arrays_broadcast_and_equal_scalar_calls(self):
        heights = np.array([[1.0], [100.0], [5e4]])
        lats = np.array([-60.0, 0.0, 15.0, 90.0])
        table = fall.fall_from_rest(heights, lats)
        assert table.south_sphere_m.shape == (3, 4) and table.landing_status_sphere.shape == (3, 4)
        for i, h in enumerate(heights[:, 0]):
            for j, lat in enumerate(lats):
                one = fall.fall_from_rest(float(h), float(lat))
                assert table.east_sphere_m[i, j] == pytest.approx(one.east_sphere_m, rel=1e-15, abs=1e-300)
                assert table.south_sphere_m[i, j] == pytest.approx(one.south_sphere_m, rel=1e-15, abs=1e-300)
                assert table.fall_time_sphere_s[i, j] == pytest.approx(one.fall_time_sphere_s, rel=1e-15)

    def test_large_arrays_are_solved_in_chunks_alike(self):
        n = 40000  # above the chunk size
        rng = np.random.default_rng(5)
        v = (rng.uniform(-500, 500, n), rng.uniform(-500, 500, n), rng.uniform(1, 500, n))
        lat = rng.uniform(-90, 90, n)
        many = sphere.landing((0.0, 0.0, 0.0), v, lat)
        for k in (0, 16383, 16384, 39999):
            one = sphere.landing((0.0, 0.0, 0.0), tuple(float(c[k]) for c in v), float(lat[k]))
            assert many.time_s[k] == pytest.approx(one.time_s, rel=1e-15)
            assert many.position_m[0][k] == pytest.approx(one.position_m[0], rel=1e-14, abs=1e-300)

    def test_plain_floats_never_import_numpy(self):
        probe = ("import sys; from rotframe.core import fall, launch; fall.fall_from_rest(100., 45.); "
                 "launch.launch(100., 45., 45.); launch.vertical_throw(45., height_m=100.); "
                 "print(json.dumps(['numpy' in sys.modules]))")
        out = subprocess.run([sys.executable, "-c", "import json; " + probe], capture_output=True, text=True,
                             check=True).stdout
        assert json.loads(out) == [False]

    def test_scalar_results_are_plain_numbers(self):
        r = sphere.landing((0.0, 0.0, 10.0), (1.0, 2.0, 3.0), 20.0)
        assert type(r.time_s) is float and type(r.status) is int
        assert all(type(v) is float for v in r.position_m)

    def test_rotation_too_fast_names_all_its_parameters(self):
        with pytest.raises(InvalidInput) as info:
            sphere.landing((0.0, 0.0, 10.0), (0.0, 0.0, 0.0), 90.0, 9.8, 2e-3)
        assert info.value.parameters == ("omega_rad_s", "radius_m", "g_m_s2", "lat_deg")
        assert info.value.value == (2e-3, R_EARTH, 9.8, 90.0)
        with pytest.raises(InvalidInput) as info:
            fall.fall_from_rest(np.array([1.0, 2.0]), np.array([[45.0], [90.0]]), 9.8, 2e-3)
        assert info.value.parameters[0] == "omega_rad_s" and info.value.index == (1, 0)

    def test_start_below_the_level_ground(self):
        with pytest.raises(InvalidInput, match="position_m"):
            sphere.landing((0.0, 0.0, -1.0), (0.0, 0.0, 0.0), 45.0)
        with pytest.raises(InvalidInput, match="velocity_m_s"):
            sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, -1.0), 45.0)
        # The high-level result keeps the uniform model's answer and says why
        # the sphere has none (here ω²h² ≫ g h: the start is below its level ground).
        r = fall.fall_from_rest(100.0, 45.0, omega_rad_s=100.0)
        assert r.landing_status_sphere == sphere.OUTSIDE and math.isnan(r.south_sphere_m)
        assert r.landing_status_exact == uniform.LANDED and math.isfinite(r.south_exact_m)

    def test_site(self):
        site = sphere.site(45.0, 9.8)
        k = OMEGA**2 * R_EARTH
        # docs/physics.md's two relations between λ, ψ, g and g₀:
        psi, lam = math.radians(site.geocentric_lat_deg), math.radians(45.0)
        assert math.tan(lam) == pytest.approx(math.tan(psi) * site.g0_m_s2 / (site.g0_m_s2 - k), rel=1e-14)
        assert 9.8**2 == pytest.approx((site.g0_m_s2 - k) ** 2 * math.cos(psi) ** 2
                                       + site.g0_m_s2**2 * math.sin(psi) ** 2, rel=1e-14)
        assert site.gm_m3_s2 == pytest.approx(site.g0_m_s2 * R_EARTH**2, rel=1e-15)
        assert site.tilt_rad == pytest.approx(lam - psi, rel=1e-12)
        assert sphere.site(90.0, 9.8).tilt_rad == 0.0 and sphere.site(0.0, 9.8).tilt_rad == 0.0

    def test_height_above_the_level_ground(self):
        assert sphere.height((0.0, 0.0, 0.0), 45.0) == 0.0
        # 1 km horizontally the level ground lies x²/2R below F's horizontal plane.
        assert sphere.height((0.0, 1e3, 0.0), 45.0) == pytest.approx(1e6 / (2 * R_EARTH), rel=5e-3)
