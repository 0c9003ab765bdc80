"""The air model's parts: the atmosphere against the published ISA table, the
drag laws, and the model's symmetries and limits (docs/physics.md, model 4)."""

import math

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from rotframe.core import air, atmosphere, sphere
from rotframe.core._backend import InvalidInput, ScalarMath
from rotframe.core.constants import LB_PER_IN2_IN_KG_M2
from rotframe.core.drag import G1_TABLE, G7_TABLE, MATERIALS, morrison_cd, morrison_cd_times_speed

# U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), table 4 (layer bases, geopotential
# altitude) and table I: T (K), p (Pa), ρ (kg/m³), μ (Pa·s), a (m/s).
ISA_TABLE = [
    (0.0, 288.15, 101325.0, 1.2250, 1.7894e-5, 340.29),
    (11000.0, 216.65, 22632.06, 0.36392, 1.4216e-5, 295.07),
    (20000.0, 216.65, 5474.889, 0.088035, 1.4216e-5, 295.07),
    (32000.0, 228.65, 868.0187, 0.013225, 1.4868e-5, 303.13),
]


@pytest.mark.parametrize("row", ISA_TABLE)
def test_isa_against_the_published_table(row):
    h, t, p, rho, mu, a = row
    got = atmosphere.isa(h)
    assert got.status == atmosphere.INSIDE
    assert got.temperature_K == pytest.approx(t, rel=1e-9)
    # R* = 8.3144598 (docs/physics.md) against the standard's 8.31432: 2e-6 in the exponent.
    assert got.pressure_Pa == pytest.approx(p, rel=1e-4)
    assert got.density_kg_m3 == pytest.approx(rho, rel=2e-4)
    assert got.viscosity_Pa_s == pytest.approx(mu, rel=2e-4)
    assert got.sound_speed_m_s == pytest.approx(a, rel=1e-4)


def test_isa_arrays_floats_and_ceiling():
    hs = np.array([-500.0, 0.0, 5000.0, 15000.0, 25000.0, 32000.0, 32001.0])
    arr = atmosphere.isa(hs)
    for i, h in enumerate(hs):
        one = atmosphere.isa(float(h))
        assert type(one.temperature_K) is float
        for name in ("temperature_K", "pressure_Pa", "density_kg_m3", "viscosity_Pa_s", "sound_speed_m_s"):
            a, b = getattr(arr, name)[i], getattr(one, name)
            assert (math.isnan(a) and math.isnan(b)) or a == pytest.approx(b, rel=1e-14)
    assert arr.status[-1] == atmosphere.ABOVE_CEILING and math.isnan(arr.density_kg_m3[-1])
    # Hydrostatic: dp/dh = −ρ g, checked by a centred difference in each layer.
    for h in (3000.0, 15000.0, 26000.0):
        dp = (atmosphere.isa(h + 1.0).pressure_Pa - atmosphere.isa(h - 1.0).pressure_Pa) / 2.0
        assert dp == pytest.approx(-atmosphere.isa(h).density_kg_m3 * 9.80665, rel=1e-6)


def test_site_temperature_and_pressure_shift_the_profile():
    hot = atmosphere.isa(1000.0, site_altitude_m=500.0, temperature_K=310.0, pressure_Pa=95000.0)
    assert hot.temperature_K == pytest.approx(310.0 - 0.0065 * 500.0, rel=1e-12)
    at_site = atmosphere.isa(500.0, site_altitude_m=500.0, temperature_K=310.0, pressure_Pa=95000.0)
    assert at_site.pressure_Pa == pytest.approx(95000.0, rel=1e-14)
    assert at_site.density_kg_m3 == pytest.approx(95000.0 * 0.0289644 / (8.3144598 * 310.0), rel=1e-12)
    with pytest.raises(InvalidInput) as err:
        atmosphere.isa(0.0, site_altitude_m=0.0, temperature_K=-5.0)
    assert err.value.parameter == "temperature_K"


def test_morrison_correlation():
    # Morrison (2013), eq. 8.83, and its familiar values: Stokes at low Re, ≈ 0.47 at 1e4, the crisis near 3e5.
    assert morrison_cd(np, np.array(1e-3)) == pytest.approx(24e3, rel=1e-3)
    assert 0.38 < morrison_cd(np, np.array(1e4)) < 0.5
    assert morrison_cd(np, np.array(1e6)) < 0.2
    re = np.logspace(-3, 6, 50)
    direct = (24 / re + 2.6 * (re / 5) / (1 + (re / 5) ** 1.52)
              + 0.411 * (re / 2.63e5) ** -7.94 / (1 + (re / 2.63e5) ** -8) + 0.25 * (re / 1e6) / (1 + re / 1e6))
    np.testing.assert_allclose(morrison_cd(np, re), direct, rtol=1e-13)
    # C_D·|u| stays finite at rest: Stokes' 24ν/d.
    assert morrison_cd_times_speed(np, np.array(0.0), np.array(1.5e-3)) == pytest.approx(24 * 1.5e-3)


@pytest.mark.parametrize("table", [G1_TABLE, G7_TABLE], ids=["G1", "G7"])
def test_drag_tables_interpolate_as_pchip(table):
    mach = np.linspace(0.0, table.max_mach, 20001)
    pchip = PchipInterpolator(np.array(table.mach), np.array(table.cd))
    np.testing.assert_allclose(table(np, mach), pchip(mach), rtol=0, atol=1e-15)
    from rotframe.core._backend import ScalarMath

    for m in (0.0, 0.4, 0.9875, 1.0, 2.3, table.max_mach, 7.0):
        assert table(ScalarMath, m) == pytest.approx(float(table(np, np.array(m))), abs=1e-15)
    assert table(np, np.array(9.0)) == table.cd[-1]


@pytest.mark.parametrize("name", ["G1", "G7"])
def test_drag_tables_are_the_standard_ones(name):
    """The BRL tables as published (JBM, McCoy): the same points as another
    published copy, py-ballisticcalc's."""
    import py_ballisticcalc as pbc  # the test extra installs it

    theirs = getattr(pbc, f"Table{name}")
    ours = G1_TABLE if name == "G1" else G7_TABLE
    points = [(p["Mach"], p["CD"]) if isinstance(p, dict) else (p.Mach, p.CD) for p in theirs]
    assert points == list(zip(ours.mach, ours.cd))


def test_materials_have_sources():
    assert MATERIALS["lead"][0] == 11340.0
    for density, source in MATERIALS.values():
        assert 100 < density < 25000 and source


LEAD_BALL = air.sphere_body(0.0254, density_kg_m3=11340.0)
BULLET = air.Body(air.G7, bc_kg_m2=0.243 * LB_PER_IN2_IN_KG_M2)


def test_reich_lead_ball():
    """Reich 1831: a 2.54 cm lead ball down 158.5 m falls ~5.88 s (vacuum 5.69 s) and
    lands within 0.1 % of the vacuum east deflection."""
    lat = 50 + 53 / 60 + 12.5 / 3600
    got = air.drop_in_air(158.5, lat, 9.8, body=LEAD_BALL)
    vac = sphere.landing((0.0, 0.0, 158.5), (0.0, 0.0, 0.0), lat, 9.8)
    assert got.fall_time_air_s == pytest.approx(5.88, abs=0.005)
    assert vac.time_s == pytest.approx(5.69, abs=0.005)
    assert got.east_air_m == pytest.approx(vac.position_m[1], rel=1e-3)
    assert got.east_air_m != vac.position_m[1]
    assert 0 < got.terminal_fraction < 1


def test_tiny_drag_is_the_vacuum_sphere():
    """A body of negligible drag lands where model 3's exact solution does; a 1 m
    drop keeps its nanometre south deflection."""
    feather = air.Body(air.CONSTANT_CD, 0.01, 1.0, 1e-20)
    for h in (1.0, 100.0):
        got = air.drop_in_air(h, 45.0, 9.8, body=feather)
        vac = sphere.landing((0.0, 0.0, h), (0.0, 0.0, 0.0), 45.0, 9.8)
        assert got.south_air_m == pytest.approx(vac.position_m[0], rel=1e-6)
        assert got.east_air_m == pytest.approx(vac.position_m[1], rel=1e-9)
        assert got.fall_time_air_s == pytest.approx(vac.time_s, rel=1e-10)


def test_no_rotation_no_deflection():
    drop = air.drop_in_air(300.0, 40.0, omega_rad_s=0.0, body=LEAD_BALL)
    assert drop.east_air_m == 0.0 and drop.south_air_m == 0.0
    shot = air.launch_in_air(800.0, 1.0, 30.0, 40.0, omega_rad_s=0.0, body=BULLET)
    assert shot.right_air_m == 0.0 and shot.downrange_air_m == 0.0
    assert shot.right_air_vertical_rotation_m == 0.0 and shot.downrange_air_horizontal_rotation_m == 0.0


def test_hemispheres_mirror():
    """λ → −λ mirrors north and south: azimuth A becomes 180° − A, the lateral
    deflection changes sign and the change of range does not."""
    lat = np.array([35.0, -35.0])
    az = np.array([60.0, 120.0])
    got = air.launch_in_air(800.0, 2.0, az, lat, body=BULLET)
    assert got.right_air_m[1] == pytest.approx(-got.right_air_m[0], rel=1e-9)
    assert got.downrange_air_m[1] == pytest.approx(got.downrange_air_m[0], rel=1e-9)
    assert got.flight_time_air_s[1] == pytest.approx(got.flight_time_air_s[0], rel=1e-12)
    drop = air.drop_in_air(500.0, lat, body=LEAD_BALL)
    assert drop.east_air_m[1] == pytest.approx(drop.east_air_m[0], rel=1e-9)
    assert drop.south_air_m[1] == pytest.approx(-drop.south_air_m[0], rel=1e-9)


def test_budget_adds_up_to_first_order():
    """The two parts sum to the total up to O(ω²): the rest shrinks 100-fold when ω does 10-fold."""
    rests = []
    for w in (7.292115e-5, 7.292115e-6):
        got = air.launch_in_air(300.0, 40.0, 75.0, 50.0, omega_rad_s=w, body=air.Body(air.CONSTANT_CD, 0.155, 43.0,
                                                                                         0.3))
        rest_r = got.right_air_m - got.right_air_vertical_rotation_m - got.right_air_horizontal_rotation_m
        rest_d = got.downrange_air_m - got.downrange_air_vertical_rotation_m - got.downrange_air_horizontal_rotation_m
        assert abs(rest_r) < 0.05 * abs(got.right_air_m)
        rests.append((rest_r, rest_d, got.right_air_m))
    (r1, d1, t1), (r2, d2, t2) = rests
    assert t1 / t2 == pytest.approx(10.0, rel=0.02)  # the total is first order
    assert r1 / r2 == pytest.approx(100.0, rel=0.1)
    assert d1 / d2 == pytest.approx(100.0, rel=0.1)


def test_elevation_for_distance_lands_there():
    ang, status = air.elevation_for_distance(np.array([600.0, 1e6]), 800.0, 90.0, 45.0, body=BULLET)
    assert status[0] == air.LANDED and status[1] == air.OUT_OF_REACH and math.isnan(ang[1])
    shot = air.launch_in_air(800.0, ang[0], 90.0, 45.0, body=BULLET)
    assert shot.range_air_m == pytest.approx(600.0, rel=1e-10)
    high, st = air.elevation_for_distance(300.0, 80.0, 0.0, 10.0, body=LEAD_BALL, lofted=True)
    low, _ = air.elevation_for_distance(300.0, 80.0, 0.0, 10.0, body=LEAD_BALL)
    assert st == air.LANDED and high > 45.0 > low
    assert air.launch_in_air(80.0, high, 0.0, 10.0, body=LEAD_BALL).range_air_m == pytest.approx(300.0, rel=1e-10)


def test_a_flat_shot_is_zeroed_from_the_vacuum_elevation(monkeypatch):
    """`launch --distance` for a rifle: two flights from the vacuum's elevation bracket the
    root and secant steps finish it: 7 flights where the grid's way (its first elevation
    6.9°, then the root sought across [0, 6.9°]) flies 11; the same, lowest, elevation."""
    flights = []
    real = air._run_cases

    def counting(prob, **kw):
        flights.append(prob.v0[0].size)
        return real(prob, **kw)

    monkeypatch.setattr(air, "_run_cases", counting)
    x = np.array([300.0, 1000.0, 1200.0])
    ang, status = air.elevation_for_distance(x, 800.0, 90.0, 45.0, body=BULLET)
    assert (status == air.LANDED).all() and len(flights) <= 7
    solve = air._solve_elevation
    monkeypatch.setattr(air, "_solve_elevation", lambda np_, rng, x_, lofted, guess=None: solve(np_, rng, x_, lofted))
    del flights[:]
    by_grid, _ = air.elevation_for_distance(x, 800.0, 90.0, 45.0, body=BULLET)
    assert len(flights) >= 11
    np.testing.assert_allclose(ang, by_grid, rtol=1e-9)
    np.testing.assert_allclose(air.launch_in_air(800.0, ang, 90.0, 45.0, body=BULLET).range_air_m, x, rtol=1e-10)


def test_ceiling_and_bad_input():
    up = air.launch_in_air(3000.0, 80.0, 0.0, 10.0, body=air.Body(air.CONSTANT_CD, 0.3, 500.0, 0.1))
    assert up.status == air.ABOVE_CEILING and math.isnan(up.right_air_m)
    high_site = air.drop_in_air(10.0, 10.0, body=LEAD_BALL, air=air.Air(altitude_m=33000.0))
    assert high_site.status == air.ABOVE_CEILING
    with pytest.raises(InvalidInput) as err:
        air.drop_in_air(np.array([10.0, -1.0]), 10.0, body=LEAD_BALL)
    assert err.value.parameter == "height_m" and err.value.index == (1,)
    with pytest.raises(InvalidInput) as err:
        air.launch_in_air(100.0, 10.0, 0.0, 10.0, body=air.Body(air.G7, bc_kg_m2=-1.0))
    assert err.value.parameter == "bc_kg_m2"
    with pytest.raises(InvalidInput):
        air.launch_in_air(100.0, 0.0, 0.0, 10.0, body=BULLET)


def test_work_is_bounded(monkeypatch):
    """A case that needs more steps than the budget is NOT_LANDED (NaN), on both paths."""
    monkeypatch.setattr(air, "MAX_STEPS", 20)
    one = air.launch_in_air(800.0, 30.0, 0.0, 45.0, body=BULLET)
    assert one.status == air.NOT_LANDED and math.isnan(one.range_air_m)
    monkeypatch.setattr(air, "_SCALAR_CASES", 0)
    many = air.launch_in_air(np.array([800.0, 800.0]), np.array([30.0, 1.0]), 0.0, 45.0, body=BULLET)
    assert list(many.status) == [air.NOT_LANDED, air.NOT_LANDED] and np.isnan(many.range_air_m).all()
    monkeypatch.setattr(air, "MAX_STEPS", 20000)
    assert (air.launch_in_air(np.array([800.0, 800.0]), np.array([30.0, 1.0]), 0.0, 45.0,
                              body=BULLET).status == air.LANDED).all()


def test_trajectory_ends_at_the_landing():
    path = air.trajectory_in_air(45.0, body=BULLET, speed_m_s=800.0, angle_deg=1.0, azimuth_deg=90.0, n_points=50)
    shot = air.launch_in_air(800.0, 1.0, 90.0, 45.0, body=BULLET)
    assert path.status == air.LANDED
    # (Two flights there, four here: other steps, the same answer to the integration's precision.)
    assert path.t_s[-1] == pytest.approx(shot.flight_time_air_s, rel=1e-9)
    assert path.position_m[1, -1] == pytest.approx(shot.east_air_m, rel=1e-9)
    assert path.position_m[0, -1] - path.position_no_rotation_m[0, -1] == pytest.approx(shot.right_air_m, rel=1e-9)
    # The apex is a height above the curved ground; z is F's plane's: they differ by x²/2R there (~3 cm).
    assert path.position_m.shape == (3, 50) and path.position_m[2].max() == pytest.approx(shot.apex_air_m, rel=1e-2)


def test_one_case_with_plain_floats_needs_no_numpy():
    """A one-liner's single case runs on plain floats: NumPy is never imported."""
    import subprocess
    import sys

    probe = ("import sys\nfrom rotframe.core import air\n"
             "s = air.launch_in_air(800.0, 1.0, 90.0, 45.0, body=air.Body(air.G7, bc_kg_m2=170.0))\n"
             "d = air.drop_in_air(100.0, 45.0, body=air.Body(air.SPHERE, 0.0254, 0.0957))\n"
             "assert s.status == 0 and d.status == 0 and type(s.right_air_m) is float\n"
             "print('numpy' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=900)
    assert done.stdout.strip() == "False", done.stderr


@pytest.mark.parametrize("x, azimuth, lat, body", [
    (1000.0, 90.0, 45.0, BULLET), (250.0, 200.0, -60.0, BULLET), (120.0, 0.0, 10.0, LEAD_BALL),
])
def test_one_elevation_with_plain_floats_is_the_arrays_one(x, azimuth, lat, body):
    """`launch --distance` for one case solves on plain floats (no NumPy, tested in
    tests/test_startup.py): the same bracket and root finder as an array of cases, the
    same elevation; a case the flat shot's bracket cannot hold (beyond the vacuum's reach, a
    light ball's lofted one) still gets the arrays' answer."""
    alone, status = air.elevation_for_distance(x, 800.0, azimuth, lat, body=body)
    many, statuses = air.elevation_for_distance(np.array([x, x]), 800.0, azimuth, lat, body=body)
    assert type(alone) is float and type(status) is int and status == statuses[0] == air.LANDED
    assert alone == pytest.approx(many[0], rel=1e-12)
    assert air.launch_in_air(800.0, alone, azimuth, lat, body=body).range_air_m == pytest.approx(x, rel=1e-10)
    for far, lofted in ((1e6, False), (x, True)):
        one = air.elevation_for_distance(far, 800.0, azimuth, lat, body=body, lofted=lofted)
        both = air.elevation_for_distance(np.array([far]), 800.0, azimuth, lat, body=body, lofted=lofted)
        assert one[1] == both[1][0] and (one[0] == pytest.approx(both[0][0], rel=1e-12) or math.isnan(one[0]))


def test_blocks_of_a_sweep_change_nothing(monkeypatch):
    """A large sweep runs in blocks of cases (cache-sized arrays) and drops landed
    cases in batches: the numbers are those of one run over all cases (the same
    steps; only the stages' sums, BLAS products, may round differently by position)."""
    rng = np.random.default_rng(3)
    n = 90
    args = (rng.uniform(300, 950, n), rng.uniform(0.5, 40.0, n), rng.uniform(0, 360, n), rng.uniform(-80, 80, n))
    body = air.Body(air.G7, bc_kg_m2=rng.uniform(0.15, 0.4, n) * LB_PER_IN2_IN_KG_M2)
    whole = air.launch_in_air(*args, body=body)
    monkeypatch.setattr(air, "_BLOCK", 37)  # three blocks, the last one short
    blocks = air.launch_in_air(*args, body=body)
    assert (whole.status == air.LANDED).all()
    for name in whole._fields:
        # Deflections are differences of two flights: rounding at 1e-12 of the range.
        scale = 1e-12 * whole.range_air_m if name.endswith("_m") else 0.0
        got, want = getattr(blocks, name), getattr(whole, name)
        same = (np.abs(got - want) <= 1e-12 * np.abs(want) + scale) | (np.isnan(got) & np.isnan(want))
        assert same.all(), name


@pytest.mark.parametrize("table", [G1_TABLE, G7_TABLE], ids=["G1", "G7"])
def test_drag_tables_at_and_beside_their_knots(table):
    """The arrays find each interval through a lookup grid: at a knot and one
    rounding step either side, the same value as the floats' binary search."""
    from rotframe.core._backend import ScalarMath

    knots = np.array(table.mach)
    mach = np.concatenate((knots, np.nextafter(knots, -np.inf), np.nextafter(knots, np.inf), [-1.0, 1e3]))
    got = table(np, mach)
    want = [table(ScalarMath, float(m)) for m in mach]
    np.testing.assert_allclose(got, want, rtol=0, atol=2e-16)
    np.testing.assert_array_equal(table(np, knots), np.array(table.cd))
    assert np.isfinite(table(np, np.array([np.nan, np.inf, -np.inf]))).all()  # no index out of the grid


@pytest.mark.parametrize("lofted", [False, True], ids=["low", "lofted"])
def test_elevation_for_distance_many_at_once(lofted):
    """One call for distances bracketed by the grid's first elevation, by a later
    one, near the greatest reach and beyond it: the grid's elevations are flown
    only for the cases still open, and each solved elevation lands at its distance."""
    dist = np.array([300.0, 1500.0, 4000.0, 4650.0, 1e6])  # the reach: ~4660 m near 36°
    ang, status = air.elevation_for_distance(dist, 800.0, 30.0, -35.0, body=BULLET, lofted=lofted)
    assert list(status[:4]) == [air.LANDED] * 4 and status[4] == air.OUT_OF_REACH and math.isnan(ang[4])
    assert ((ang[:3] > 45.0) if lofted else (ang[:4] < 36.0)).all()  # near the reach both are near 36°
    shots = air.launch_in_air(800.0, ang[:4], 30.0, -35.0, body=BULLET)
    # (The launch flies four flights on shared steps, the solve one: each range to the
    # integration's precision, up to ~6e-10 of it on these km-long flights.)
    np.testing.assert_allclose(shots.range_air_m, dist[:4], rtol=1e-9)
    # Each one alone (the floats' path): the same elevation.
    for x, a in zip(dist[:4], ang[:4]):
        alone, _ = air.elevation_for_distance(float(x), 800.0, 30.0, -35.0, body=BULLET, lofted=lofted)
        assert alone == pytest.approx(a, rel=1e-9)


def test_an_absurd_site_gives_inf_for_a_float_as_for_an_array():
    """12 K air at 32 km, extrapolated to sea level: the pressure overflows. A plain number
    gets inf, as an array does, not an OverflowError (the command line refuses such air)."""
    one = atmosphere.isa(0.0, 32000.0, 12.1)
    with np.errstate(over="ignore"):
        many = atmosphere.isa(np.array([0.0]), 32000.0, 12.1)
    assert one.pressure_Pa == math.inf == many.pressure_Pa[0] and one.temperature_K == many.temperature_K[0]
    assert atmosphere.isa(0.0, 1000.0, 280.0).pressure_Pa < 2e5  # an ordinary site is untouched


def test_isa_without_a_site_takes_arrays_of_site_air():
    """isa(h, temperature_K=T, pressure_Pa=p) with arrays: the air at each h is the given one
    (NaN: ISA's), as for plain numbers (it used to stop on an array's ambiguous truth value)."""
    h = np.array([1500.0, 25000.0, 3000.0])
    got = atmosphere.isa(h, temperature_K=np.array([300.0, 230.0, np.nan]),
                         pressure_Pa=np.array([80000.0, np.nan, np.nan]))
    np.testing.assert_allclose(got.temperature_K, [300.0, 230.0, 288.15 - 0.0065 * 3000.0], rtol=1e-14)
    assert got.pressure_Pa[0] == pytest.approx(80000.0, rel=1e-14)
    for k in (1, 2):
        assert got.pressure_Pa[k] == pytest.approx(atmosphere.isa(float(h[k])).pressure_Pa, rel=1e-14)
    assert list(got.status) == [atmosphere.INSIDE] * 3


@pytest.mark.parametrize("site", [0.0, -3000.0, 5000.0, 26000.0])
def test_site_temperature_at_the_coldest_limit_is_refused_or_finite(site):
    """At the limit T_site = T_ISA(site) − 216.65 K (0 K in the 11-20 km layer) and a few rounding
    steps either side: an InvalidInput, or a finite profile, never log(0) (a math domain error)."""
    limit = atmosphere.isa_temperature(ScalarMath, site) - 216.65
    t = limit
    for _ in range(3):
        t = math.nextafter(t, -math.inf)
    for _ in range(7):
        for args in ((site, site, t), (np.array([site]), np.array([site]), np.array([t]))):
            try:
                got = atmosphere.isa(*args)
            except InvalidInput as err:
                assert err.parameter == "temperature_K"
            else:
                assert np.isfinite(got.pressure_Pa).all() and np.isfinite(got.density_kg_m3).all()
        t = math.nextafter(t, math.inf)
    with pytest.raises(InvalidInput):
        atmosphere.isa(site, site, limit - 1e-9)
    assert atmosphere.isa(site, site, limit + 1e-9).temperature_K == pytest.approx(limit + 1e-9, rel=1e-12)
