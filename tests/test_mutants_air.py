"""Tests written to kill mutants that survived `bash scripts/mutation.sh` (docs/mutation.md)
in the air's tables and atmosphere (core/drag.py, core/atmosphere.py): the monotone cubic of
the drag tables built when the module loads, Morrison's correlation on the floats' path, the
atmosphere's ceiling, floor and site defaults, and the fields of its refusals.

References are independent: SciPy's PchipInterpolator (Fritsch–Butland slopes, as the core's
own cubic claims to be) for the tables, mpmath for Morrison's formula as printed, and
tests/reference_air.py's layer-by-layer closed forms for the atmosphere."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

import reference_air as ref
from rotframe.core import atmosphere, drag
from rotframe.core._backend import InvalidInput, ScalarMath
from rotframe.core.atmosphere import ABOVE_CEILING, CEILING_M, FLOOR_M, INSIDE

# ── the drag tables: a monotone cubic, as SciPy's pchip, on floats and arrays ───

# Tables that reach every branch of the slopes: turns inside, flat pieces next to sloping
# ones, uneven spacing, and ends where the three-point slope has the wrong sign (set to 0)
# or overshoots (limited to 3 × the end's secant). Each with its mirror image, so that
# both ends meet each case.
_SHAPES = {
    "left-end-wrong-sign": [(0.0, 0.0), (1.0, 1.0), (2.0, 5.0), (2.5, 5.5), (4.0, 5.5), (4.3, 2.0),
                            (5.0, 1.9), (6.0, 4.0)],
    "left-end-overshoot": [(0.0, 0.0), (1.0, 1.0), (1.25, -3.0), (2.0, -3.1), (3.0, 0.0), (3.2, 2.0),
                           (3.3, 2.05)],
    # |three-point slope| = 3.5 × the end's secant (2): limited to 3 × (not 4 ×, not 3 ÷)
    "left-end-limited": [(0.0, 0.0), (1.0, 2.0), (1.5, -0.75), (2.5, -1.0), (3.0, 0.5), (4.0, 0.6)],
    # the end's second interval flat: the end keeps its three-point slope
    "flat-second-interval": [(0.0, 0.0), (1.0, 1.0), (2.0, 1.0), (3.0, 2.5), (3.5, 2.6), (5.0, 2.0)],
    "flat-then-rising": [(0.1, 0.3), (0.2, 0.3), (0.35, 0.3), (0.5, 0.42), (0.9, 0.44), (1.0, 0.9),
                         (1.7, 0.95), (2.0, 0.95)],
    # knots at binary fractions: the arrays' lookup grid then has a cell starting exactly on the
    # last knot (the table's end must still use the last interval)
    "dyadic": [(0.0, 1.0), (0.25, 0.75), (0.5, 0.7), (1.0, 0.9), (1.5, 1.4), (2.0, 1.45)],
    "drag-like": [(0.0, 0.26), (0.05, 0.255), (0.3, 0.22), (0.55, 0.202), (0.6, 0.2034), (0.9, 0.34),
                  (1.0, 0.48), (1.2, 0.64), (1.4, 0.6625), (2.0, 0.59), (5.0, 0.4988)],
}


def _mirror(points):
    return [(-x, y) for x, y in reversed(points)]


SHAPES = {**_SHAPES, **{name + "-mirrored": _mirror(p) for name, p in _SHAPES.items()}}


def dense_inside(mach, n=1201):
    """Mach numbers across the table: a fine grid, the knots, and one rounding step either side."""
    knots = np.array(mach)
    inner = np.concatenate((np.nextafter(knots[1:], -np.inf), np.nextafter(knots[:-1], np.inf)))
    return np.unique(np.concatenate((np.linspace(knots[0], knots[-1], n), knots, inner)))


def check_as_pchip(table, points):
    mach, cd = (np.array(v) for v in zip(*points))
    pchip = PchipInterpolator(mach, cd)
    x = dense_inside(mach)
    scale = np.abs(cd).max()
    np.testing.assert_allclose(table(np, x), pchip(x), rtol=0, atol=1e-13 * scale)
    # the floats' path: its own binary search, the same cubic
    for m in x[::5]:
        got = table(ScalarMath, float(m))
        assert type(got) is float
        assert got == pytest.approx(float(pchip(m)), rel=0, abs=1e-13 * scale)
    # the slopes a smooth force sees: C¹, and pchip's at the knots (centred differences)
    step = 1e-8 * float(np.diff(mach).min())
    for xk, slope in zip(mach[1:-1], pchip.derivative()(mach[1:-1])):
        fd = (table(ScalarMath, float(xk + step)) - table(ScalarMath, float(xk - step))) / (2 * step)
        assert fd == pytest.approx(float(slope), rel=1e-5, abs=1e-6 * scale)
    # constant beyond either end, both paths
    for outside, end in ((mach[0] - 1.0, cd[0]), (mach[0] - 1e-9, cd[0]), (mach[-1] + 1e-9, cd[-1]),
                         (mach[-1] + 50.0, cd[-1])):
        assert table(ScalarMath, float(outside)) == end
        assert table(np, np.array([outside]))[0] == end
    # at the knots: the tabulated values themselves, both paths
    np.testing.assert_array_equal(table(np, mach), cd)
    assert [table(ScalarMath, float(m)) for m in mach] == list(cd)


@pytest.mark.parametrize("name", ["G1", "G7"])
def test_standard_tables_are_pchip_of_their_points(name):
    """The tables built when the module loads: the BRL points, SciPy's pchip of them."""
    table = drag.drag_function(name)
    assert table.name == name and table is getattr(drag, f"{name}_TABLE")
    points = getattr(drag, f"_{name}")
    assert list(zip(table.mach, table.cd)) == list(points)
    assert table.max_mach == 5.0
    check_as_pchip(table, points)


@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_any_table_is_pchip_of_its_points(shape):
    points = SHAPES[shape]
    table = drag.DragTable(shape, points)
    assert table.name == shape and table.max_mach == points[-1][0]
    check_as_pchip(table, points)


def test_monotone_data_give_a_monotone_cubic_without_overshoot():
    """Between two knots the cubic stays within their values (the point of Fritsch–Carlson)."""
    for shape, points in SHAPES.items():
        table = drag.DragTable(shape, points)
        for (x0, y0), (x1, y1) in zip(points, points[1:]):
            y = table(np, np.linspace(x0, x1, 201))
            assert y.min() >= min(y0, y1) - 1e-12 and y.max() <= max(y0, y1) + 1e-12, (shape, x0)


def test_drag_function_names():
    assert drag.drag_function("g7") is drag.G7_TABLE and drag.drag_function("G1") is drag.G1_TABLE
    with pytest.raises(KeyError):
        drag.drag_function("G8")


def test_material_density_reads_the_density():
    assert drag.material_density("  Lead ") == 11340.0
    assert drag.material_density("ALUMINUM") == drag.material_density("aluminium") == 2700.0
    assert drag.material_density("steel") == 7850.0
    with pytest.raises(KeyError):
        drag.material_density("unobtainium")


# ── Morrison's correlation, on floats and arrays ───

def morrison_mp(re):
    """Morrison (2013), eq. 8.83, as printed, at 40 digits."""
    with mpmath.workdps(40):
        re = mpmath.mpf(re)
        b = re / mpmath.mpf("2.63e5")
        return (24 / re + mpmath.mpf("2.6") * (re / 5) / (1 + (re / 5) ** mpmath.mpf("1.52"))
                + mpmath.mpf("0.411") * b ** mpmath.mpf("-7.94") / (1 + b ** -8)
                + mpmath.mpf("0.25") * (re / 10**6) / (1 + re / 10**6))


RE = [1e-6, 0.03, 1.0, 5.0, 40.0, 1e3, 2e4, 1.5e5, 2.63e5, 3.5e5, 8e5, 1e6, 4e6]


@pytest.mark.parametrize("re", RE)
def test_morrison_cd_floats_and_arrays(re):
    want = float(morrison_mp(re))
    got = drag.morrison_cd(ScalarMath, re)
    assert type(got) is float and got == pytest.approx(want, rel=1e-13)
    assert float(drag.morrison_cd(np, np.array([re]))[0]) == pytest.approx(want, rel=1e-13)
    # C_D·|u| with Re = |u| d/ν: the same number times the speed (ν/d = 1.5e-5/0.01)
    nu_d = 1.5e-3
    speed = re * nu_d
    for xp, s in ((ScalarMath, speed), (np, np.array([speed]))):
        cs = drag.morrison_cd_times_speed(xp, s, nu_d)
        assert float(np.ravel(cs)[0]) == pytest.approx(want * speed, rel=1e-12)


def test_morrison_cd_times_speed_at_rest_is_stokes():
    assert drag.morrison_cd_times_speed(ScalarMath, 0.0, 2e-3) == 24 * 2e-3
    got = drag.morrison_cd_times_speed(np, np.array([0.0, 1e-12]), np.array([2e-3, 2e-3]))
    assert got[0] == 24 * 2e-3 and got[1] == pytest.approx(24 * 2e-3, rel=1e-8)


def test_morrison_drag_crisis_and_limits():
    # Stokes below Re ~ 0.1, the plateau near 0.4-0.5, the drop of the drag crisis past 2.6e5
    assert drag.morrison_cd(ScalarMath, 1e-4) == pytest.approx(24e4, rel=1e-4)
    assert 0.38 < drag.morrison_cd(ScalarMath, 1e4) < 0.5
    assert drag.morrison_cd(ScalarMath, 5e5) < 0.6 * drag.morrison_cd(ScalarMath, 1e5)
    assert drag.REYNOLDS_LIMIT == 1e6 and drag.SPHERE_MACH_LIMIT == 0.6


# ── the atmosphere: ISA 1976 through a site, against the layer-by-layer closed forms ───

FIELDS = ("temperature_K", "pressure_Pa", "density_kg_m3", "viscosity_Pa_s", "sound_speed_m_s")

# (altitude, site altitude, site T, site p): sites and altitudes in each of the three layers
# and below sea level, ISA's own air (NaN) and a hot day, a cold one, a low, a high.
SITES = [
    (0.0, 0.0, math.nan, math.nan), (-4000.0, 0.0, math.nan, math.nan), (7000.0, 0.0, math.nan, math.nan),
    (15000.0, 0.0, math.nan, math.nan), (29000.0, 0.0, math.nan, math.nan), (32000.0, 0.0, math.nan, math.nan),
    (1200.0, 350.0, 308.15, 97000.0), (-2000.0, 350.0, 262.0, math.nan), (9000.0, -1500.0, math.nan, 113000.0),
    (21000.0, 12000.0, 230.0, 19000.0), (3000.0, 16000.0, 205.0, math.nan), (12000.0, 26000.0, 240.0, 2100.0),
    (31999.0, 24000.0, math.nan, math.nan), (500.0, 30000.0, 222.0, 1200.0), (11000.0, 20000.0, 250.0, 6000.0),
]


def reference(h, h_site, t_site, p_site):
    return ref.Atmosphere(h_site, t_site, p_site).at(h)


@pytest.mark.parametrize("h, h_site, t_site, p_site", SITES)
def test_site_profile_floats_match_the_closed_forms(h, h_site, t_site, p_site):
    got = atmosphere.isa(h, h_site, t_site, p_site)
    assert got.status == INSIDE and type(got.status) is int
    for name, want in zip(FIELDS, reference(h, h_site, t_site, p_site)):
        value = getattr(got, name)
        assert type(value) is float and value == pytest.approx(want, rel=1e-12), name


def test_site_profiles_as_arrays_match_the_closed_forms():
    h, h_site, t_site, p_site = (np.array(v) for v in zip(*SITES))
    got = atmosphere.isa(h, h_site, t_site, p_site)
    assert np.issubdtype(got.status.dtype, np.integer) and (got.status == INSIDE).all()
    for k, case in enumerate(SITES):
        for name, want in zip(FIELDS, reference(*case)):
            assert getattr(got, name)[k] == pytest.approx(want, rel=1e-12), (name, case)


def test_the_site_is_the_altitude_when_only_its_air_is_given():
    """isa(h, temperature_K=T) is the air at h with temperature T there (not a site at sea level)."""
    hot = atmosphere.isa(1500.0, temperature_K=300.0)
    assert hot.temperature_K == 300.0
    assert hot.pressure_Pa == pytest.approx(reference(1500.0, 0.0, math.nan, math.nan)[1], rel=1e-13)
    low = atmosphere.isa(1500.0, pressure_Pa=80000.0)
    assert low.pressure_Pa == pytest.approx(80000.0, rel=1e-14)
    assert low.temperature_K == pytest.approx(288.15 - 0.0065 * 1500.0, rel=1e-14)
    both = atmosphere.isa(np.array([1500.0, 25000.0]), temperature_K=300.0, pressure_Pa=80000.0)
    np.testing.assert_allclose(both.temperature_K, [300.0, 300.0], rtol=1e-14)
    np.testing.assert_allclose(both.pressure_Pa, [80000.0, 80000.0], rtol=1e-14)
    # neither given: ISA itself, from sea level
    plain = atmosphere.isa(1500.0)
    assert plain.pressure_Pa == pytest.approx(reference(1500.0, 0.0, math.nan, math.nan)[1], rel=1e-13)


@pytest.mark.parametrize("h, h_site", [(32000.5, 0.0), (40000.0, 1000.0), (1000.0, 32000.5), (0.0, 45000.0),
                                       (33000.0, 33000.0)])
def test_above_the_ceiling_everything_is_nan(h, h_site):
    """Above 32 km, at the altitude or at the site: NaN and ABOVE_CEILING, never a number."""
    one = atmosphere.isa(h, h_site, 250.0, 1000.0)
    assert one.status == ABOVE_CEILING
    assert all(math.isnan(getattr(one, name)) for name in FIELDS)
    arr = atmosphere.isa(np.array([h, 1000.0]), np.array([h_site, 0.0]), np.array([250.0, 290.0]),
                         np.array([1000.0, 99000.0]))
    assert list(arr.status) == [ABOVE_CEILING, INSIDE] and np.issubdtype(arr.status.dtype, np.integer)
    for name in FIELDS:
        assert math.isnan(getattr(arr, name)[0]) and math.isfinite(getattr(arr, name)[1]), name


def test_the_ceiling_and_the_floor_themselves_are_inside():
    for h, h_site in ((CEILING_M, 0.0), (CEILING_M, CEILING_M), (31000.0, CEILING_M), (FLOOR_M, 0.0),
                      (FLOOR_M, FLOOR_M), (0.0, FLOOR_M)):
        one = atmosphere.isa(h, h_site, 230.0 if h_site == CEILING_M else 290.0, math.nan)
        arr = atmosphere.isa(np.array([h]), np.array([h_site]), np.array([one.temperature_K * 0 + (
            230.0 if h_site == CEILING_M else 290.0)]), np.array([math.nan]))
        assert one.status == INSIDE and arr.status[0] == INSIDE, (h, h_site)
        want = reference(h, h_site, 230.0 if h_site == CEILING_M else 290.0, math.nan)
        for name, w in zip(FIELDS, want):
            assert getattr(one, name) == pytest.approx(w, rel=1e-12)
            assert getattr(arr, name)[0] == pytest.approx(w, rel=1e-12)


def test_profile_state_is_nan_above_the_ceiling():
    """Profile.state itself (the integrator's air): NaN above 32 km, on floats and arrays."""
    scalar = atmosphere.Profile(ScalarMath, 0.0, math.nan, math.nan)
    assert all(math.isnan(v) for v in scalar.state(32000.5))
    t, p, rho = scalar.state(32000.0)
    assert (t, p, rho) == pytest.approx(reference(32000.0, 0.0, math.nan, math.nan)[:3], rel=1e-12)
    arr = atmosphere.Profile(np, np.array([0.0, 500.0]), np.array([math.nan, 300.0]), np.array([math.nan, 95000.0]))
    t, p, rho = arr.state(np.array([32000.5, 31000.0]))
    assert math.isnan(t[0]) and math.isnan(p[0]) and math.isnan(rho[0])
    want = reference(31000.0, 500.0, 300.0, 95000.0)[:3]
    assert (t[1], p[1], rho[1]) == pytest.approx(want, rel=1e-12)


def refusal(*args):
    with pytest.raises(InvalidInput) as caught:
        atmosphere.isa(*args)
    return caught.value


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_non_finite_altitude_is_refused_by_name(bad):
    err = refusal(bad)
    assert err.parameter == "altitude_m" and "finite" in err.accepted
    err = refusal(np.array([0.0, bad]))
    assert err.parameter == "altitude_m" and err.index == (1,)


def test_below_the_floor_is_refused_by_name_and_value():
    err = refusal(-5000.5)
    assert (err.parameter, err.value, err.index) == ("altitude_m", -5000.5, None)
    assert err.accepted == "at least -5000 m (ISA's floor)"
    err = refusal(np.array([0.0, -5000.0, -6000.0]))
    assert (err.parameter, err.value, err.index) == ("altitude_m", -6000.0, (2,))
    assert "-5000 m" in str(err)
    # the site too
    err = refusal(0.0, -5001.0)
    assert (err.parameter, err.value) == ("altitude_m", -5001.0)
    assert err.accepted == "at least -5000 m (ISA's floor)"
    err = refusal(0.0, math.nan, 290.0)
    assert err.parameter == "altitude_m" and "finite" in err.accepted


@pytest.mark.parametrize("h_site, t_site, ok", [
    (0.0, 71.6, True), (0.0, 71.45, False), (0.0, 71.4, False),    # 288.15 − 216.65 = 71.5 K: 0 K at 11 km
    (15000.0, 0.5, True), (15000.0, 0.0, False),                   # in the cold layer: T itself
    (32000.0, 12.1, True), (32000.0, 11.9, False),                 # 228.65 − 216.65 = 12 K
    (40000.0, 12.1, True), (40000.0, 11.9, False),                 # above the ceiling: judged at 32 km
    (0.0, 9999.0, True), (0.0, 1e4, False), (0.0, -5.0, False), (0.0, math.inf, False)])
def test_site_temperature_bounds(h_site, t_site, ok):
    for args in ((h_site, h_site, t_site), (np.array([0.0, h_site]), np.array([0.0, h_site]), np.array([290.0, t_site]))):
        if ok:
            got = atmosphere.isa(*args)
            if h_site > CEILING_M:
                assert np.ravel(got.status)[-1] == ABOVE_CEILING
            else:  # the site's own temperature at the site
                assert np.ravel(got.temperature_K)[-1] == pytest.approx(t_site, rel=1e-12)
            continue
        err = refusal(*args)
        assert err.parameter == "temperature_K" and "above 0 K" in err.accepted
        assert err.value == t_site and err.index == (None if type(args[0]) is float else (1,))


@pytest.mark.parametrize("p_site, ok", [(1e-3, True), (0.0, False), (-1.0, False), (9.9e7, True), (1e8, False),
                                        (math.inf, False)])
def test_site_pressure_bounds(p_site, ok):
    for args in ((0.0, 0.0, math.nan, p_site), (np.array([0.0, 0.0]), 0.0, math.nan, np.array([1e5, p_site]))):
        if ok:
            assert np.ravel(atmosphere.isa(*args).pressure_Pa)[-1] == pytest.approx(p_site, rel=1e-12)
            continue
        err = refusal(*args)
        assert err.parameter == "pressure_Pa" and "> 0 Pa" in err.accepted
        assert err.value == p_site and err.index == (None if type(args[0]) is float else (1,))


@pytest.mark.parametrize("t", [150.0, 216.65, 273.15, 288.15, 330.0])
def test_viscosity_and_sound_speed(t):
    """Sutherland's law (μ₀ = 1.716e-5 Pa·s at 273.15 K, S = 110.4 K) and √(γR*T/M), floats and arrays."""
    mu = 1.716e-5 * (t / 273.15) ** 1.5 * (273.15 + 110.4) / (t + 110.4)
    a = math.sqrt(1.4 * 8.3144598 * t / 0.0289644)
    assert atmosphere.viscosity(ScalarMath, t) == pytest.approx(mu, rel=1e-14)
    assert atmosphere.sound_speed(ScalarMath, t) == pytest.approx(a, rel=1e-14)
    assert atmosphere.viscosity(np, np.array([t]))[0] == pytest.approx(mu, rel=1e-14)
    assert atmosphere.sound_speed(np, np.array([t]))[0] == pytest.approx(a, rel=1e-14)


@pytest.mark.parametrize("h_site, t_site, p_site", [(500.0, 300.0, 95000.0), (15000.0, 205.0, math.nan),
                                                     (-2000.0, math.nan, math.nan), (26000.0, 240.0, 2000.0)])
def test_profile_fields_the_air_integrator_reads(h_site, t_site, p_site):
    """core/air.py reads a Profile's site temperature, layer-base temperatures, the integral
    G = ∫dh/T at the layer bases and ln p(0): each as the closed forms give them."""
    dt = 0.0 if math.isnan(t_site) else t_site - ref.isa_t(h_site)
    want_t_site = ref.isa_t(h_site) + dt
    want_t_base = (288.15 + dt, 216.65 + dt, 216.65 + dt)
    want_g = (ref.Atmosphere._g(11000.0, dt), ref.Atmosphere._g(20000.0, dt))
    site_air = ref.Atmosphere(h_site, t_site, p_site)
    want_log_p0 = math.log(site_air.p_site) + ref.K_HYD * ref.Atmosphere._g(h_site, dt)
    for xp, wrap in ((ScalarMath, float), (np, np.array)):
        prof = atmosphere.Profile(xp, wrap(h_site), wrap(t_site), wrap(p_site))
        assert float(prof.t_site) == pytest.approx(want_t_site, rel=1e-13)
        assert float(prof.offset) == pytest.approx(dt, abs=1e-11)
        assert [float(t) for t in prof.t_base] == pytest.approx(want_t_base, rel=1e-13)
        assert [float(g) for g in prof.g_base[1:]] == pytest.approx(want_g, rel=1e-12)
        assert float(prof.log_p0) == pytest.approx(want_log_p0, rel=1e-13)
        assert float(prof.temperature(h_site)) == pytest.approx(want_t_site, rel=1e-13)


def test_a_cold_profile_as_arrays_warns_of_nothing():
    """A very cold site (100 K at sea level: 2.5 K at 15 km) evaluated as arrays across the three
    layers: the closed forms' values, and no floating-point warning for the user to see (each
    layer's formula is evaluated only where it stays in its domain)."""
    import warnings

    h = np.array([-4000.0, 5000.0, 11000.0, 15000.0, 20000.0, 26000.0, 32000.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = atmosphere.isa(h, 0.0, 100.0, math.nan)
    for k, hk in enumerate(h):
        for name, want in zip(FIELDS, reference(float(hk), 0.0, 100.0, math.nan)):
            assert getattr(got, name)[k] == pytest.approx(want, rel=1e-11), (name, hk)


@pytest.mark.parametrize("site, limit", [(0.0, 71.5), (2000.0, 58.5), (5000.0, 39.0)])
def test_just_below_the_coldest_limit_is_refused(site, limit):
    """T_site = T_ISA(site) − 216.65 K exactly (decimal: 288.15 − 0.0065·site − 216.65) puts 0 K in
    the 11-20 km layer: three rounding steps below it the site's air is refused, never flown."""
    t = limit
    for _ in range(3):
        t = math.nextafter(t, -math.inf)
    for args in ((site, site, t), (np.array([site]), np.array([site]), np.array([t]))):
        err = refusal(*args)
        assert err.parameter == "temperature_K" and err.value == t
