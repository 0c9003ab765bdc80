"""Tests written to kill mutants that survived `bash scripts/mutation.sh` (docs/mutation.md,
docs/mutation-uniform.md) in the uniform model and the commands built on it: core/uniform.py,
launch.py, fall.py, series.py, frame.py. Array paths against scalar calls, the solver's
branches (series or closed forms, Newton or safe steps, whole arrays or chunks), error fields,
and the results against independent references: DOP853 integrations of the equation of motion
(tests/reference.py, tests/reference_sphere.py, and small ones here with single forces switched
on), mpmath for the rotation integrals, published closed forms (mex61-mex66)."""

import functools
import math
import warnings

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import reference
import reference_sphere as ref_sphere
from rotframe.core import InvalidInput, fall, frame, launch, series, sphere, uniform
from rotframe.core.constants import EARTH_MEAN_RADIUS_M as R_EARTH
from rotframe.core.constants import EARTH_ROTATION_RATE_RAD_S as OMEGA
from rotframe.core.constants import STANDARD_GRAVITY_M_S2 as G0

EPS = np.finfo(float).eps


def close(actual, expected, rel, abs_=0.0):
    actual, expected = np.asarray(actual, float), np.asarray(expected, float)
    return bool(np.all(np.abs(actual - expected) <= rel * np.abs(expected) + abs_))


@functools.lru_cache(maxsize=None)
def ref_landing(r0, v0, lat, g, w):
    return reference.integrate(list(r0), list(v0), lat, g, w)


@functools.lru_cache(maxsize=None)
def ref_apex(r0, v0, lat, g, w):
    return reference.apex(list(r0), list(v0), lat, g, w)


@functools.lru_cache(maxsize=None)
def ref_fly(r0, v0, lat, g, w, radius):
    return ref_sphere.fly(list(r0), list(v0), lat, g, w, radius=radius)


@functools.lru_cache(maxsize=None)
def split_forces(r0, v0, lat, g, w, coriolis, centrifugal):
    """Landing point of the uniform model with only the chosen fictitious forces (DOP853 on the
    deviation from the flat parabola; O(ω²) parts are read off at a small ω)."""
    r0, v0 = np.array(r0, float), np.array(v0, float)
    wv = reference.omega_vector(lat, w)
    zhat = np.array([0.0, 0.0, 1.0])

    def rhs(t, y):
        r = r0 + v0 * t - 0.5 * g * zhat * t * t + y[:3]
        v = v0 - g * zhat * t + y[3:]
        acc = np.zeros(3)
        if coriolis:
            acc = acc - 2 * np.cross(wv, v)
        if centrifugal:
            acc = acc - np.cross(wv, np.cross(wv, r))
        return np.concatenate([y[3:], acc])

    t_flat = (v0[2] + math.sqrt(v0[2] ** 2 + 2 * g * r0[2])) / g
    descent = math.sqrt(v0[2] ** 2 + 2 * g * r0[2])
    sol = solve_ivp(rhs, (0.0, 2 * t_flat), np.zeros(6), method="DOP853", rtol=1e-12, atol=1e-30,
                    dense_output=True)
    # z = 0: −descent δ − ½gδ² + d_z(t_flat + δ) = 0, Newton on the dense output (d_z is tiny)
    delta = 0.0
    for _ in range(20):
        f = -descent * delta - 0.5 * g * delta * delta + sol.sol(t_flat + delta)[2]
        delta += f / (descent + g * delta)
    d = sol.sol(t_flat + delta)
    return r0 + v0 * (t_flat + delta) + d[:3]


# ── rotation integrals A(θ), B(θ) ──────────────────────────────────────────

def mp_integrals(theta):
    """A(θ), B(θ) from their closed forms at 120 digits (the cancellation at θ = 1e-9 costs 40)."""
    with mpmath.workdps(120):
        t = mpmath.mpf(theta)
        if t == 0:
            return 0.0, 0.0
        a = (mpmath.sin(t) - t * mpmath.cos(t)) / t**2
        b = (t**2 / 2 + 1 - mpmath.cos(t) - t * mpmath.sin(t)) / t**2
        return float(a), float(b)


THETAS = [0.0, 1e-9, -3e-5, 0.01, 0.2, -0.5, 0.9, 0.999, 1.0, -1.0, 1.5, 3.0, -7.0, 40.0]


class TestRotationIntegrals:
    @pytest.mark.parametrize("theta", THETAS)
    def test_scalar_integrals_are_exact_to_rounding(self, theta):
        a, b = uniform.rotation_integrals(uniform.ScalarMath, theta)
        ea, eb = mp_integrals(theta)
        assert a == pytest.approx(ea, rel=8 * EPS, abs=1e-300)
        assert b == pytest.approx(eb, rel=8 * EPS, abs=1e-300)

    def test_arrays_mixing_small_and_large_angles(self):
        theta = np.array(THETAS)
        a, b = uniform.rotation_integrals(np, theta)
        for k, t in enumerate(THETAS):
            ea, eb = mp_integrals(t)
            assert a[k] == pytest.approx(ea, rel=8 * EPS, abs=1e-300), t
            assert b[k] == pytest.approx(eb, rel=8 * EPS, abs=1e-300), t
        # the series branch alone (all |θ| < 1), as long as needed, and the closed forms alone
        small = theta[np.abs(theta) < 1]
        a, b = uniform.rotation_integrals(np, small)
        for k, t in enumerate(small):
            assert (a[k], b[k]) == pytest.approx(mp_integrals(t), rel=8 * EPS, abs=1e-300)
        a, b = uniform.rotation_integrals(np, small, None)  # forced through the closed forms' branch
        for k, t in enumerate(small):
            assert (a[k], b[k]) == pytest.approx(mp_integrals(t), rel=8 * EPS, abs=1e-300)

    def test_no_warning_from_the_branch_not_taken(self):
        # θ = 0 beside θ ≥ 1: the closed forms' 0/0 at θ = 0 must not even be computed (a user
        # of the API would see a RuntimeWarning for a value that is fine)
        theta = np.array([0.0, -0.0, 0.5, 1.0, 3.0])
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            a, b = uniform.rotation_integrals(np, theta)
            landing = uniform.landing(R0, V0, LAT, G, np.array([0.0, 0.5]))  # θ = 0 and θ ≈ 3
        assert a[0] == 0.0 and b[0] == 0.0 and a[1] == 0.0 and b[1] == 0.0
        for k in (2, 3, 4):
            assert (a[k], b[k]) == pytest.approx(mp_integrals(theta[k]), rel=8 * EPS)
        assert list(landing.status) == [0, 0]
        assert landing.time_s[0] == pytest.approx(ref_landing(R0, V0, LAT, G, 0.0).time, rel=1e-14)

    @pytest.mark.parametrize("largest", [0.0, 1e-8, 1e-3, 0.01, 0.1, 0.15, 0.31, 0.5, 0.99])
    def test_series_length_is_enough_and_shortest(self, largest):
        n = uniform._terms_needed(largest)
        assert n is not None and 1 <= n <= 12
        for coeffs, exact in ((series.SIN_COEFFS, lambda t: mpmath.sin(mpmath.mpf(t)) / t),
                              (uniform._A_COEFFS, lambda t: mp_integrals(t)[0] / t)):
            if largest:
                value = series.horner(coeffs[:n], largest * largest)
                assert value == pytest.approx(float(exact(largest)), rel=4 * EPS)
        # the first term left out is below half an ulp of the sum, for all four series; one term
        # fewer would not be
        assert all(abs(s[n] / s[0]) * largest ** (2 * n) < 0.5 * EPS for s in uniform._SERIES)
        if n > 1:
            worst = max(abs(s[n - 1] / s[0]) * largest ** (2 * (n - 1)) for s in uniform._SERIES)
            assert worst >= 0.5 * EPS

    def test_no_series_from_one_radian(self):
        assert uniform._terms_needed(1.0) is None and uniform._terms_needed(2.0) is None
        assert uniform._terms_needed(np.nextafter(1.0, 0.0)) is not None


# ── the exact uniform model: state, first-order path, landing, apex ───────

R0, V0, LAT, G = (3.0, -4.0, 120.0), (7.0, 11.0, 15.0), -33.0, 9.8
# ωT ≈ 5e-4 (Newton from the series), 0.37 (safe steps, series angles), 2.9 (safe steps, sin and cos)
RATES = (OMEGA, 0.05, 0.5)


class TestStateAt:
    @pytest.mark.parametrize("w", RATES)
    def test_state_matches_integration(self, w):
        ref = ref_landing(R0, V0, LAT, G, w)
        for t in (0.3 * ref.time, ref.time):
            r, v = uniform.state_at(t, R0, V0, LAT, G, w)
            d = ref.solution.sol(t)
            flat_r = np.array(R0) + np.array(V0) * t - 0.5 * G * np.array([0, 0, 1.0]) * t * t
            flat_v = np.array(V0) - G * np.array([0, 0, 1.0]) * t
            assert close(np.array(r) - flat_r, d[:3], 1e-8, 1e-12)
            assert close(np.array(v) - flat_v, d[3:], 1e-8, 1e-12)

    @pytest.mark.parametrize("t", [math.nan, math.inf])
    def test_a_bad_time_is_named(self, t):
        with pytest.raises(InvalidInput) as info:
            uniform.state_at(t, R0, V0, LAT)
        assert info.value.parameter == "t_s"
        with pytest.raises(InvalidInput) as info:
            uniform.state_at(np.array([1.0, t]), R0, V0, LAT)
        assert info.value.parameter == "t_s" and info.value.index == (1,)

    @pytest.mark.parametrize("component", range(6))
    def test_a_bad_start_component_is_named(self, component):
        values = list(R0 + V0)
        values[component] = math.inf
        with pytest.raises(InvalidInput) as info:
            uniform.state_at(1.0, tuple(values[:3]), tuple(values[3:]), LAT)
        assert info.value.parameter == ("position_m" if component < 3 else "velocity_m_s")
        values[component] = np.array([1.0, math.nan])
        with pytest.raises(InvalidInput) as info:
            uniform.landing(tuple(values[:3]), tuple(values[3:]), LAT)
        assert info.value.parameter == ("position_m" if component < 3 else "velocity_m_s")
        assert info.value.index == (1,)

    @pytest.mark.parametrize("kwargs, name", [(dict(g_m_s2=0.0), "g_m_s2"), (dict(g_m_s2=math.inf), "g_m_s2"),
                                              (dict(omega_rad_s=math.nan), "omega_rad_s"),
                                              (dict(omega_rad_s=-math.inf), "omega_rad_s"),
                                              (dict(lat_deg=90.5), "lat_deg")])
    def test_bad_constants_are_named(self, kwargs, name):
        args = {**dict(position_m=R0, velocity_m_s=V0, lat_deg=LAT), **kwargs}
        for call in (lambda: uniform.state_at(1.0, **args), lambda: uniform.landing(**args),
                     lambda: uniform.apex(**args)):
            with pytest.raises(InvalidInput) as info:
                call()
            assert info.value.parameter == name


class TestFirstOrderPath:
    @pytest.mark.parametrize("lat", [LAT, 0.0, 90.0, 61.0])
    def test_flat_parabola_plus_coriolis_on_it(self, lat):
        # r₁ = −n̂ × (v₀t² − gẑt³/3), n̂ = (−cos λ, 0, sin λ); every component of r₀ different
        t, w = 2.5, 2e-3
        n_hat = reference.omega_vector(lat, 1.0)
        r0, v0 = np.array(R0), np.array(V0)
        flat = r0 + v0 * t - 0.5 * G * np.array([0, 0, 1.0]) * t * t
        expected = flat - w * np.cross(n_hat, v0 * t * t - G * np.array([0, 0, 1.0]) * t**3 / 3)
        got = uniform.first_order_path(t, R0, V0, lat, G, w)
        assert close(got, expected, 1e-14, 1e-13)
        # and it is the exact path to first order: the rest is O(ω²)
        exact = ref_landing(R0, V0, lat, G, w).solution.sol(t)[:3] + flat
        dev = np.abs(np.array(got) - exact)
        assert np.all(dev <= 10 * (w * t) ** 2 * (np.linalg.norm(v0) * t + G * t * t + np.linalg.norm(r0)))


class TestLanding:
    @pytest.mark.parametrize("w", RATES)
    @pytest.mark.parametrize("lat", [LAT, 0.0, 90.0])
    def test_scalar_landing_matches_integration(self, w, lat):
        ref = ref_landing(R0, V0, lat, G, w)
        result = uniform.landing(R0, V0, lat, G, w)
        assert result.status == uniform.FOUND
        assert result.time_s == pytest.approx(ref.time, rel=1e-12)
        assert result.flat_time_s == pytest.approx(ref.flat_time, rel=1e-15)
        assert result.time_shift_s == pytest.approx(ref.time - ref.flat_time, rel=1e-7, abs=1e-14)
        assert close(result.position_m, ref.position, 1e-9, 1e-12)
        assert close(result.displacement_m, ref.displacement, 1e-8, 1e-12)
        assert result.position_m[2] == 0.0 and result.displacement_m[2] == 0.0

    # far from the axis the centrifugal force beats gravity (z is not concave) although ωT is
    # small: those cases go to the safe steps while the rest stay on Newton's
    FAR = ((1e7, 0.0, 10.0), (0.0, 0.0, 0.0), 40.0, 9.8, 1e-3)
    NEAR = ((0.0, 2e3, 10.0), (1.0, 0.0, 0.0), 40.0, 9.8, 1e-3)

    def test_arrays_mixing_newton_and_safe_steps(self):
        cases = [self.NEAR, self.FAR, (R0, V0, LAT, G, OMEGA)]
        r0 = tuple(np.array([c[0][i] for c in cases]) for i in range(3))
        v0 = tuple(np.array([c[1][i] for c in cases]) for i in range(3))
        lat, g, w = (np.array([c[k] for c in cases]) for k in (2, 3, 4))
        result = uniform.landing(r0, v0, lat, g, w)
        assert result.status.dtype == np.int8 and list(result.status) == [0, 0, 0]
        for k, case in enumerate(cases):
            ref = ref_landing(*case)
            one = uniform.landing(*case)
            assert result.time_s[k] == pytest.approx(ref.time, rel=1e-12)
            assert result.time_shift_s[k] == pytest.approx(one.time_shift_s, rel=1e-12)
            assert result.flat_time_s[k] == one.flat_time_s
            for i in range(2):
                assert result.position_m[i][k] == pytest.approx(ref.position[i], rel=1e-9)
                assert result.displacement_m[i][k] == pytest.approx(ref.displacement[i], rel=1e-8)
            assert result.position_m[2][k] == 0.0 and result.displacement_m[2][k] == 0.0

    def test_arrays_of_fast_rotations_take_the_safe_steps(self):
        w = np.array(RATES)
        result = uniform.landing(R0, V0, LAT, G, w)
        assert list(result.status) == [0, 0, 0] and result.position_m[2].shape == (3,)
        for k, rate in enumerate(RATES):
            ref = ref_landing(R0, V0, LAT, G, rate)
            assert result.time_s[k] == pytest.approx(ref.time, rel=1e-12)
            for i in range(2):
                assert result.displacement_m[i][k] == pytest.approx(ref.displacement[i], rel=1e-8)

    def test_large_arrays_are_solved_in_chunks_alike(self):
        n = 2 * uniform._CHUNK + 5000
        heights = np.linspace(1.0, 500.0, n)
        x0 = np.zeros(n)
        far = [3, uniform._CHUNK + 7, n - 1]  # one far case in each chunk: safe steps there
        x0[far] = 1e7
        result = uniform.landing((x0, 0.0, heights), (0.0, 2.0, 0.0), 40.0, 9.8, 1e-3)
        assert result.status.shape == (n,) and not result.status.any()
        assert result.position_m[2].shape == (n,) and not result.position_m[2].any()
        for k in far + [0, uniform._CHUNK - 1, uniform._CHUNK, 2 * uniform._CHUNK + 1, n - 2]:
            one = uniform.landing((float(x0[k]), 0.0, float(heights[k])), (0.0, 2.0, 0.0), 40.0, 9.8, 1e-3)
            assert result.time_s[k] == pytest.approx(one.time_s, rel=1e-13)
            assert result.flat_time_s[k] == pytest.approx(one.flat_time_s, rel=1e-15)
            for i in range(2):
                assert result.position_m[i][k] == pytest.approx(one.position_m[i], rel=1e-12)
                assert result.displacement_m[i][k] == pytest.approx(one.displacement_m[i], rel=1e-9, abs=1e-12)
        # all on Newton's path: one plain status for every chunk
        result = uniform.landing((0.0, 0.0, heights), (0.0, 0.0, 0.0), 40.0, 9.8, OMEGA)
        assert result.status.dtype == np.int8 and not result.status.any()
        assert result.position_m[2].shape == (n,) and result.displacement_m[2].shape == (n,)
        one = uniform.landing((0.0, 0.0, float(heights[-1])), (0.0, 0.0, 0.0), 40.0, 9.8, OMEGA)
        assert result.position_m[1][-1] == pytest.approx(one.position_m[1], rel=1e-13)

    @pytest.mark.parametrize("far_row", [5, 150])
    def test_large_broadcast_grids_are_solved_in_chunks_alike(self, far_row):
        # heights down a column, latitudes a plain 1-D row: 210 × 180 cases (three chunks of
        # 16 384), none given whole; the far start (1e7 m south) in one row sends those cases to
        # the safe steps: in the first chunk (row 5) or only in the second (row 150), the others
        # all on Newton's path
        heights = np.linspace(1.0, 400.0, 210)[:, None]
        lats = np.linspace(-89.0, 89.0, 180)
        x0 = np.zeros((210, 1))
        x0[far_row, 0] = 1e7
        result = uniform.landing((x0, 0.0, heights), (0.0, 2.0, 0.0), lats, 9.8, 1e-3)
        assert result.status.shape == (210, 180) and result.status.dtype == np.int8 and not result.status.any()
        for value in (result.time_s, result.flat_time_s, result.time_shift_s):
            assert value.shape == (210, 180) and value.dtype == float
        for vector in (result.position_m, result.displacement_m):
            assert [np.shape(x) for x in vector] == [(210, 180)] * 3 and not vector[2].any()
            assert all(x.dtype == float for x in vector)
        for i, j in ((0, 0), (far_row, 3), (far_row, 179), (100, 91), (209, 179), (182, 0)):
            one = uniform.landing((float(x0[i, 0]), 0.0, float(heights[i, 0])), (0.0, 2.0, 0.0), float(lats[j]),
                                  9.8, 1e-3)
            assert result.time_s[i, j] == pytest.approx(one.time_s, rel=1e-13)
            assert result.flat_time_s[i, j] == pytest.approx(one.flat_time_s, rel=1e-15)
            for k in range(2):
                assert result.position_m[k][i, j] == pytest.approx(one.position_m[k], rel=1e-12, abs=1e-12)
                assert result.displacement_m[k][i, j] == pytest.approx(one.displacement_m[k], rel=1e-9, abs=1e-12)

    def test_small_arrays_all_on_newtons_path_get_whole_arrays(self):
        heights = np.array([1.0, 20.0, 300.0])
        result = uniform.landing((0.0, 0.0, heights), (0.0, 0.0, 0.0), 40.0)
        assert result.status.dtype == np.int8 and result.status.shape == (3,) and not result.status.any()
        assert len(result.position_m) == 3 and len(result.displacement_m) == 3
        for vector in (result.position_m, result.displacement_m):
            assert vector[2].shape == (3,) and not vector[2].any()
        for k, h in enumerate(heights):
            one = uniform.landing((0.0, 0.0, float(h)), (0.0, 0.0, 0.0), 40.0)
            assert result.position_m[1][k] == pytest.approx(one.position_m[1], rel=1e-14)

    def test_start_on_the_ground_must_move_up(self):
        with pytest.raises(InvalidInput) as info:
            uniform.landing((0.0, 0.0, -1e-9), (0.0, 0.0, 5.0), 45.0)
        assert info.value.parameter == "position_m" and info.value.accepted == "on or above the ground (z >= 0)"
        assert info.value.value == -1e-9
        with pytest.raises(InvalidInput) as info:
            uniform.landing((0.0, 0.0, 0.0), (1.0, 0.0, -2.0), 45.0)
        assert info.value.parameter == "velocity_m_s" and info.value.value == -2.0
        assert info.value.accepted == "upward when starting on the ground"
        with pytest.raises(InvalidInput) as info:
            uniform.landing((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), 45.0)
        assert info.value.parameter == "velocity_m_s"
        # just above the ground at rest, or on it moving up slowly: both fine
        assert uniform.landing((0.0, 0.0, 0.5), (0.0, 0.0, 0.0), 45.0).status == uniform.FOUND
        assert uniform.landing((0.0, 0.0, 0.0), (0.0, 0.0, 0.5), 45.0).status == uniform.FOUND
        with pytest.raises(InvalidInput) as info:
            uniform.landing((0.0, 0.0, np.array([0.0, 0.0])), (0.0, 0.0, np.array([1.0, 0.0])), 45.0)
        assert info.value.parameter == "velocity_m_s" and info.value.index == (1,)
        # on the ground moving up, or above it at rest: both land
        assert uniform.landing((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), 45.0).status == uniform.FOUND
        assert uniform.landing((0.0, 0.0, 1.0), (0.0, 0.0, 0.0), 45.0).status == uniform.FOUND


class TestApex:
    @pytest.mark.parametrize("w", RATES)
    def test_scalar_apex_matches_integration(self, w):
        t_top, r_top = ref_apex(R0, V0, LAT, G, w)
        top = uniform.apex(R0, V0, LAT, G, w)
        assert top.status == uniform.FOUND
        assert top.time_s == pytest.approx(t_top, rel=1e-11)
        assert close(top.position_m, r_top, 1e-9, 1e-12)

    @pytest.mark.parametrize("east", [10.0, -10.0])
    def test_a_fast_rotation_with_a_certified_top(self, east):
        # ωT = 0.1, z concave throughout (2ωv < g): bracketed Newton, several steps to rounding;
        # eastward the Eötvös push puts the top after the flat-Earth one, westward before it
        case = ((0.0, 0.0, 0.0), (0.0, east, 10.0), 30.0, 9.8, 0.05)
        assert uniform._concave_until(uniform._problem(*case)[0], 2 * 10.0 / 9.8)
        t_top, r_top = ref_apex(*case)
        assert (t_top > 10.0 / 9.8) == (east > 0)
        top = uniform.apex(*case)
        assert top.status == uniform.FOUND and top.time_s == pytest.approx(t_top, rel=1e-12)
        assert close(top.position_m, r_top, 1e-9, 1e-12)
        tops = uniform.apex(case[0], (0.0, np.array([east, east]), 10.0), 30.0, 9.8, 0.05)
        assert list(tops.time_s) == pytest.approx([t_top, t_top], rel=1e-12)

    def test_certified_tops_converging_at_different_steps(self):
        # all on the bracketed Newton path; the slow ones converge first and must stay put
        rates = np.array([0.05, 0.0, OMEGA, 0.02, 1e-6])
        tops = uniform.apex((0.0, 0.0, 0.0), (0.0, -10.0, 10.0), 30.0, 9.8, rates)
        assert tops.time_s.dtype == float and list(tops.status) == [0] * 5
        assert tops.status.dtype == np.int8 and tops.status.shape == (5,)
        for k, w in enumerate(rates):
            one = uniform.apex((0.0, 0.0, 0.0), (0.0, -10.0, 10.0), 30.0, 9.8, float(w))
            assert tops.time_s[k] == pytest.approx(one.time_s, rel=1e-14)
            assert tops.position_m[1][k] == pytest.approx(one.position_m[1], rel=1e-12, abs=1e-300)
        # no rotation: the flat-Earth top
        assert tops.time_s[1] == pytest.approx(10.0 / 9.8, rel=1e-15)
        assert tops.position_m[1][1] == pytest.approx(-100.0 / 9.8, rel=1e-15)
        assert tops.position_m[2][1] == pytest.approx(50.0 / 9.8, rel=1e-15)

    def test_arrays_mixing_certified_and_stepped_tops(self):
        cases = [(R0, V0, LAT, G, OMEGA), ((1e7, 0.0, 10.0), (0.0, 0.0, 3.0), 40.0, 9.8, 1e-3),
                 (R0, V0, LAT, G, 0.5), ((0.0, 5.0, 1.0), (2.0, 0.0, 30.0), 10.0, 9.7, 2e-3)]
        r0 = tuple(np.array([c[0][i] for c in cases]) for i in range(3))
        v0 = tuple(np.array([c[1][i] for c in cases]) for i in range(3))
        lat, g, w = (np.array([c[k] for c in cases]) for k in (2, 3, 4))
        top = uniform.apex(r0, v0, lat, g, w)
        assert list(top.status) == [0] * len(cases)
        assert top.status.dtype == np.int8 and top.status.shape == (len(cases),)  # as landing's
        for k, case in enumerate(cases):
            t_top, r_top = ref_apex(*case)
            one = uniform.apex(*case)
            assert top.time_s[k] == pytest.approx(t_top, rel=1e-11)
            assert one.time_s == pytest.approx(t_top, rel=1e-11)
            for i in range(3):
                assert top.position_m[i][k] == pytest.approx(r_top[i], rel=1e-9)

    # Near the equator an eastward throw at 2ωv_e close to g is lifted by the vertical Coriolis
    # force (Eötvös): its top comes at 3.5 and at 20 times the flat-Earth time v_z/g, while z stays
    # concave throughout (2ω|v| < g). The bracket must be grown past the top before Newton is
    # trusted with it; a top beyond the last doubling (20 > 17) goes to the safe steps.
    LIFTED = [((0.0, 0.0, 0.0), (0.0, 70.0, 1.0), 0.0, 9.8, 0.05),
              ((0.0, 0.0, 0.0), (0.0, 93.1, 0.1), 0.0, 9.8, 0.05)]

    @staticmethod
    def late_top(r0, v0, lat, g, w):
        # tests/reference.py's apex integrates 3 flat flight times only: these need ~40
        ref = reference.integrate(list(r0), list(v0), lat, g, w, t_end=100 * v0[2] / g)
        t_top = brentq(lambda t: v0[2] - g * t + ref.solution.sol(t)[5], 0.0, ref.time, xtol=1e-300,
                       rtol=4 * EPS, maxiter=500)
        flat = np.array(r0) + np.array(v0) * t_top - 0.5 * g * np.array([0.0, 0.0, 1.0]) * t_top**2
        return t_top, flat + ref.solution.sol(t_top)[:3]

    @pytest.mark.parametrize("case", LIFTED)
    def test_a_top_long_after_the_flat_earth_one(self, case):
        t_top, r_top = self.late_top(*case)
        assert t_top > 3 * case[1][2] / case[3]
        top = uniform.apex(*case)
        assert top.status == uniform.FOUND and top.time_s == pytest.approx(t_top, rel=1e-12)
        assert close(top.position_m, r_top, 1e-9, 1e-12)
        # in arrays: alone, and beside an ordinary throw
        both = [case, (R0, V0, LAT, G, OMEGA)]
        r0 = tuple(np.array([c[0][i] for c in both]) for i in range(3))
        v0 = tuple(np.array([c[1][i] for c in both]) for i in range(3))
        lat, g, w = (np.array([c[k] for c in both]) for k in (2, 3, 4))
        tops = uniform.apex(r0, v0, lat, g, w)
        assert list(tops.status) == [0, 0] and tops.status.dtype == np.int8
        assert tops.time_s[0] == pytest.approx(t_top, rel=1e-12)
        assert tops.time_s[1] == pytest.approx(ref_apex(*both[1])[0], rel=1e-11)
        assert close([x[0] for x in tops.position_m], r_top, 1e-9, 1e-12)

    @staticmethod
    def first_top(r0, v0, lat, g, w):
        """The first v_z = 0 going down, by a DOP853 event on the full equation of motion."""
        wv = reference.omega_vector(lat, w)

        def rhs(t, y):
            r, v = y[:3], y[3:]
            return np.concatenate([v, -g * np.array([0.0, 0.0, 1.0]) - 2 * np.cross(wv, v)
                                   - np.cross(wv, np.cross(wv, r))])

        def top(t, y):
            return y[5]

        top.terminal, top.direction = True, -1
        sol = solve_ivp(rhs, (0.0, 100.0), np.array(r0 + v0, float), method="DOP853", rtol=1e-13, atol=1e-12,
                        events=top)
        return sol.t_events[0][0], sol.y_events[0][0][:3]

    def test_a_fast_reversed_rotation_beside_a_slow_one(self):
        # At the equator with ω = −0.7 rad/s (g = 3.8) the Coriolis force bends a throw into an
        # inertial loop: z is not concave and v_z has more zeros than one; the first top is at
        # 1.18 s (another comes at 9.0 s). In an array beside a slow case the shortcut bound over
        # all cases (the largest |ω|, |r|, |v|) must not let the fast one be certified.
        cases = [((0.0, 0.0, 0.0), (60.0, 0.0, 40.0), 0.0, 3.8, -0.7),
                 ((0.0, 0.0, 0.0), (60.0, 0.0, 40.0), 0.0, 3.8, 1e-3)]
        r0 = tuple(np.array([c[0][i] for c in cases]) for i in range(3))
        v0 = tuple(np.array([c[1][i] for c in cases]) for i in range(3))
        lat, g, w = (np.array([c[k] for c in cases]) for k in (2, 3, 4))
        tops = uniform.apex(r0, v0, lat, g, w)
        assert list(tops.status) == [0, 0]
        for k, case in enumerate(cases):
            t_ref, r_ref = self.first_top(*case)
            one = uniform.apex(*case)
            assert one.status == uniform.FOUND and one.time_s == pytest.approx(t_ref, rel=1e-10)
            assert tops.time_s[k] == pytest.approx(t_ref, rel=1e-10)
            assert close([x[k] for x in tops.position_m], r_ref, 1e-9, 1e-9)
        assert tops.time_s[0] < 0.2 * tops.time_s[1]
        alone = uniform.apex(*(tuple(np.array([x]) for x in v) for v in cases[0][:2]), np.array([0.0]), 3.8,
                             np.array([-0.7]))
        assert alone.time_s[0] == pytest.approx(tops.time_s[0], rel=1e-13)

    def test_an_apex_needs_an_upward_start(self):
        for vz in (0.0, -1.0):
            with pytest.raises(InvalidInput) as info:
                uniform.apex((0.0, 0.0, 10.0), (0.0, 0.0, vz), 45.0)
            assert info.value.parameter == "velocity_m_s" and "upward" in info.value.accepted
            assert info.value.value == vz


# ── launches from the ground (mex65, mex66) ───────────────────────────────

def track_and_right(azimuth):
    a = math.radians(azimuth)
    return np.array([-math.cos(a), math.sin(a), 0.0]), np.array([math.sin(a), math.cos(a), 0.0])


LAUNCHES = [(300.0, 30.0, 35.0, 90.0), (120.0, 70.0, -50.0, 200.0), (800.0, 15.0, 10.0, 321.0)]


class TestLaunch:
    @pytest.mark.parametrize("speed, angle, lat, azimuth", LAUNCHES)
    def test_every_field_against_the_references(self, speed, angle, lat, azimuth):
        g, w, radius = 9.79, 2e-4, 3e6
        v0 = tuple(ref_sphere.launch_velocity(speed, angle, azimuth))
        track, right = track_and_right(azimuth)
        r = launch.launch(speed, angle, lat, azimuth, g, w, radius)
        t0 = 2 * v0[2] / g
        assert r.flight_time_s == pytest.approx(t0, rel=1e-15)
        assert r.range_m == pytest.approx(speed**2 * math.sin(2 * math.radians(angle)) / g, rel=1e-14)
        assert r.perturbation == pytest.approx(w * t0, rel=1e-15)
        assert r.flat_earth_strain == pytest.approx(r.range_m / radius, rel=1e-15)
        exact = ref_landing((0.0, 0.0, 0.0), v0, lat, g, w)
        assert r.flight_time_exact_s == pytest.approx(exact.time, rel=1e-12)
        assert r.south_exact_m == pytest.approx(exact.position[0], rel=1e-9)
        assert r.east_exact_m == pytest.approx(exact.position[1], rel=1e-9)
        assert r.right_exact_m == pytest.approx(exact.displacement @ right, rel=1e-8)
        assert r.downrange_exact_m == pytest.approx(exact.displacement @ track, rel=1e-8)
        assert r.landing_status_exact == 0 and r.landing_status_sphere == 0 and r.range_status_sphere == 0
        round_earth = ref_fly((0.0, 0.0, 0.0), v0, lat, g, w, radius)
        still = ref_fly((0.0, 0.0, 0.0), v0, lat, g, 0.0, radius)
        assert r.flight_time_sphere_s == pytest.approx(round_earth.landing.time, rel=1e-9)
        assert r.south_sphere_m == pytest.approx(round_earth.landing.position[0], rel=1e-7)
        assert r.east_sphere_m == pytest.approx(round_earth.landing.position[1], rel=1e-7)
        assert r.right_sphere_m == pytest.approx(round_earth.landing.position @ right, rel=1e-6)
        range_sphere = still.landing.position @ track
        assert r.range_sphere_m == pytest.approx(range_sphere, rel=1e-9)
        assert r.downrange_sphere_m == pytest.approx(round_earth.landing.position @ track - range_sphere,
                                                     rel=1e-5, abs=1e-7 * range_sphere)

    @pytest.mark.parametrize("speed, angle, lat, azimuth", LAUNCHES + [(50.0, 45.0, -20.0, 0.0)])
    @pytest.mark.parametrize("w", [1e-7, -1e-7])
    def test_first_order_fields_are_the_small_rotation_limit(self, speed, angle, lat, azimuth, w):
        # at ωT ~ 1e-5 the exact deflections are the first-order ones to 1e-4 or better
        g = 9.79
        v0 = tuple(ref_sphere.launch_velocity(speed, angle, azimuth))
        track, right = track_and_right(azimuth)
        exact = ref_landing((0.0, 0.0, 0.0), v0, lat, g, w)
        r = launch.launch(speed, angle, lat, azimuth, g, w)
        size = np.linalg.norm(exact.displacement[:2])
        assert r.right_first_m == pytest.approx(exact.displacement @ right, rel=1e-4, abs=1e-4 * size)
        assert r.downrange_first_m == pytest.approx(exact.displacement @ track, rel=1e-4, abs=1e-4 * size)
        shift = exact.time - exact.flat_time
        second_order = 10 * (w * exact.flat_time) ** 2 * exact.flat_time  # due north the shift is O(ω²)
        assert r.flight_time_first_s - r.flight_time_s == pytest.approx(shift, rel=1e-4, abs=second_order)

    def test_due_east_reduces_to_mex65_and_mex66(self):
        v, lat, g = 200.0, 40.0, 9.81
        s, c = math.sin(math.radians(lat)), math.cos(math.radians(lat))
        for alpha in (20.0, 45.0, 75.0):
            a = math.radians(alpha)
            r = launch.launch(v, alpha, lat, 90.0, g, OMEGA)
            rng = v * v * math.sin(2 * a) / g
            assert r.right_first_m == pytest.approx(4 * OMEGA * v**3 * s * math.sin(a) ** 2 * math.cos(a) / g**2,
                                                    rel=1e-12)
            mex66 = math.sqrt(2 * rng**3 / g) * OMEGA * c * (math.tan(a) ** -0.5 - math.tan(a) ** 1.5 / 3)
            assert r.downrange_first_m == pytest.approx(mex66, rel=1e-12)

    def test_the_change_of_range_vanishes_exactly_at_sixty_degrees_due_east(self):
        # mex66's bracket cot^½α − ⅓tan^{3/2}α is zero at α = 60°: exactly 0, as a float and in arrays
        r = launch.launch(100.0, 60.0, 45.0, 90.0)
        assert r.downrange_first_m == 0.0
        r = launch.launch(100.0, np.array([60.0, 30.0]), 45.0, 90.0)
        assert r.downrange_first_m[0] == 0.0 and r.downrange_first_m[1] > 0
        # a deflection is not rounded away when it is merely small against its terms
        r = launch.launch(100.0, 59.99, 45.0, 90.0)
        assert r.downrange_first_m > 0
        assert launch._sum_or_zero(np, 1.0, -1.0 + 1e-14) == pytest.approx(1e-14, rel=1e-2)
        assert launch._sum_or_zero(np, 1.0, -1.0 + 4 * EPS) == 0.0
        assert launch._sum_or_zero(np, -2.0, 3.0) == 1.0
        # the bound is 8 ulps of the terms' size, inclusive: a sum of 16ε from terms of size 2 is
        # rounding (zero), 17ε is not
        assert launch._sum_or_zero(np, 1.0 + 8 * EPS, -(1.0 - 8 * EPS)) == 0.0
        assert launch._sum_or_zero(np, 1.0, -(1.0 - 17 * EPS)) == pytest.approx(17 * EPS, rel=1e-15)

    def test_a_sum_just_above_the_rounding_bound_is_kept_exactly(self):
        # pytest.approx's default abs=1e-12 would accept 0.0 for these tiny sums: compare exactly.
        # 1 − (1 − kε) is exactly kε (Sterbenz); the terms' size is 2 − kε, the bound 8ε of it ≈ 16ε.
        for k in (17, 18):
            assert launch._sum_or_zero(np, 1.0, -(1.0 - k * EPS)) == k * EPS
            kept = launch._sum_or_zero(np, np.array([1.0, 1.0]), np.array([-(1.0 - k * EPS), -1.0]))
            assert kept[0] == k * EPS and kept[1] == 0.0
        assert launch._sum_or_zero(np, 1.0, -(1.0 - 15 * EPS)) == 0.0  # 15ε < 8ε · (2 − 15ε)
        small = -0.75 + 1e-12  # a sum far above rounding is the plain sum, not scaled
        assert launch._sum_or_zero(np, 0.5, 0.25, small) == 0.75 + small

    def test_arrays_equal_scalar_calls(self):
        speed, angle, lat, azimuth = (np.array(v) for v in zip(*LAUNCHES))
        arrays = launch.launch(speed, angle, lat, azimuth, 9.79, 2e-4, 3e6)
        for k, case in enumerate(LAUNCHES):
            one = launch.launch(*case, 9.79, 2e-4, 3e6)
            for field, value in zip(one._fields, one):
                assert getattr(arrays, field)[k] == pytest.approx(value, rel=1e-12, abs=1e-12), field

    def test_launch_velocity(self):
        v = launch.launch_velocity(10.0, 30.0, 0.0)  # due north: −x
        assert v == pytest.approx((-10 * math.cos(math.radians(30)), 0.0, 5.0), abs=1e-14)
        v = launch.launch_velocity(np.array([10.0, 4.0]), 90.0, 135.0)
        assert np.allclose(v[2], [10.0, 4.0], rtol=1e-15) and np.allclose(v[:2], 0.0, atol=1e-15)
        v = launch.launch_velocity(2.0, 0.0, 135.0)  # south-east, level
        assert v == pytest.approx((math.sqrt(2.0), math.sqrt(2.0), 0.0), rel=1e-15, abs=1e-15)

    @pytest.mark.parametrize("args, kwargs, name", [
        ((0.0, 30.0, 45.0), {}, "speed_m_s"), ((math.inf, 30.0, 45.0), {}, "speed_m_s"),
        ((10.0, 0.0, 45.0), {}, "angle_deg"), ((10.0, 90.0001, 45.0), {}, "angle_deg"),
        ((10.0, 30.0, 45.0, math.inf), {}, "azimuth_deg"), ((10.0, 30.0, 91.0), {}, "lat_deg"),
        ((10.0, 30.0, 45.0), dict(g_m_s2=0.0), "g_m_s2"), ((10.0, 30.0, 45.0), dict(omega_rad_s=math.nan), "omega_rad_s"),
        ((10.0, 30.0, 45.0), dict(radius_m=0.0), "radius_m"), ((10.0, 30.0, 45.0), dict(radius_m=math.inf), "radius_m")])
    def test_bad_arguments_are_named(self, args, kwargs, name):
        with pytest.raises(InvalidInput) as info:
            launch.launch(*args, **kwargs)
        assert info.value.parameter == name
        if name == "angle_deg":
            assert info.value.accepted == "an elevation in (0, 90] degrees"

    def test_no_rotation_no_deflection(self):
        r = launch.launch(250.0, 35.0, 40.0, 120.0, 9.8, 0.0, 2e6)
        assert r.landing_status_sphere == 0 and r.range_status_sphere == 0
        assert r.range_sphere_m == pytest.approx(ref_fly((0.0, 0.0, 0.0), tuple(ref_sphere.launch_velocity(
            250.0, 35.0, 120.0)), 40.0, 9.8, 0.0, 2e6).landing.position @ track_and_right(120.0)[0], rel=1e-9)
        assert r.downrange_sphere_m == 0.0 and r.right_sphere_m == pytest.approx(0.0, abs=1e-9)
        assert r.right_first_m == 0.0 and r.downrange_first_m == 0.0 and r.perturbation == 0.0
        assert r.right_exact_m == pytest.approx(0.0, abs=1e-12) and r.flight_time_exact_s == r.flight_time_s
        t = launch.vertical_throw(40.0, height_m=50.0, g_m_s2=9.8, omega_rad_s=0.0)
        assert t.land_east_first_m == 0.0 and t.land_east_exact_m == 0.0 and t.land_east_sphere_m == 0.0
        assert t.apex_status_sphere == 0 and t.landing_status_sphere == 0

    def test_the_default_azimuth_is_due_east(self):
        default, east = launch.launch(150.0, 40.0, 30.0), launch.launch(150.0, 40.0, 30.0, 90.0)
        for field, value in zip(east._fields, east):
            assert getattr(default, field) == value, field

    @pytest.mark.parametrize("angle", [0.0, -5.0, 90.5])
    def test_a_bad_elevation_is_reported_with_its_value(self, angle):
        with pytest.raises(InvalidInput) as info:
            launch.launch(10.0, angle, 45.0)
        assert info.value.parameter == "angle_deg" and info.value.value == angle and info.value.index is None
        with pytest.raises(InvalidInput) as info:
            launch.launch(10.0, np.array([30.0, angle]), 45.0)
        assert info.value.value == angle and info.value.index == (1,)

    def test_straight_up_and_grazing_launches_are_accepted(self):
        r = launch.launch(20.0, 90.0, 45.0)
        assert r.range_m == pytest.approx(0.0, abs=1e-12) and r.landing_status_exact == 0
        r = launch.launch(300.0, 0.5, 45.0)  # half a degree above the horizon
        assert r.range_m == pytest.approx(300.0**2 * math.sin(math.radians(1.0)) / G0, rel=1e-14)
        assert r.landing_status_exact == 0 and r.landing_status_sphere == 0


# ── the vertical throw (mex62) ────────────────────────────────────────────

class TestVerticalThrow:
    def test_every_field_against_the_references(self):
        h, lat, g, w, radius = 300.0, -28.0, 9.79, 4e-4, 2.5e6
        v = math.sqrt(2 * g * h)
        r = launch.vertical_throw(lat, height_m=h, g_m_s2=g, omega_rad_s=w, radius_m=radius)
        start = ((0.0, 0.0, 0.0), (0.0, 0.0, v), lat, g, w)
        assert r.apex_height_m == h and r.speed_m_s == pytest.approx(v, rel=1e-15)
        t0 = 2 * v / g
        assert r.flight_time_s == pytest.approx(t0, rel=1e-15) and r.perturbation == pytest.approx(w * t0, rel=1e-15)
        assert r.flat_earth_strain == pytest.approx(h / radius, rel=1e-15)
        c = math.cos(math.radians(lat))
        assert r.land_east_first_m == pytest.approx(-4 / 3 * w * c * math.sqrt(8 * h**3 / g), rel=1e-13)
        assert r.apex_east_first_m == pytest.approx(0.5 * r.land_east_first_m, rel=1e-15)
        down = ref_landing(*start)
        t_top, r_top = ref_apex(*start)
        assert r.flight_time_exact_s == pytest.approx(down.time, rel=1e-12)
        assert r.land_east_exact_m == pytest.approx(down.position[1], rel=1e-9)
        assert r.land_south_exact_m == pytest.approx(down.position[0], rel=1e-8)
        assert r.apex_time_exact_s == pytest.approx(t_top, rel=1e-11)
        assert (r.apex_south_exact_m, r.apex_east_exact_m, r.apex_height_exact_m) == pytest.approx(tuple(r_top),
                                                                                                     rel=1e-8)
        assert r.apex_status_exact == 0 and r.landing_status_exact == 0
        assert r.apex_status_sphere == 0 and r.landing_status_sphere == 0
        flight = ref_fly((0.0, 0.0, 0.0), (0.0, 0.0, v), lat, g, w, radius)
        assert r.flight_time_sphere_s == pytest.approx(flight.landing.time, rel=1e-9)
        assert r.land_east_sphere_m == pytest.approx(flight.landing.position[1], rel=1e-7)
        assert r.land_south_sphere_m == pytest.approx(flight.landing.position[0], rel=1e-4, abs=1e-9)
        assert r.apex_time_sphere_s == pytest.approx(flight.apex.time, rel=1e-9)
        assert r.apex_east_sphere_m == pytest.approx(flight.apex.position[1], rel=1e-7)
        assert r.apex_south_sphere_m == pytest.approx(flight.apex.position[0], rel=1e-4, abs=1e-9)
        assert r.apex_height_sphere_m == pytest.approx(flight.apex.position[2], rel=1e-9)

    def test_speed_or_height_give_the_same_throw(self):
        by_height = launch.vertical_throw(30.0, height_m=80.0, g_m_s2=9.8)
        by_speed = launch.vertical_throw(30.0, speed_m_s=math.sqrt(2 * 9.8 * 80.0), g_m_s2=9.8)
        for field, value in zip(by_height._fields, by_height):
            assert getattr(by_speed, field) == pytest.approx(value, rel=1e-13, abs=1e-15), field
        assert by_speed.apex_height_m == pytest.approx(80.0, rel=1e-15)

    def test_second_order_north_south_parts(self):
        # −32/3 (Coriolis) + 8/3 (centrifugal) = −8 units of ω²h²sc/g; gravity's gradient +8: sphere 0
        h, lat, g, w = 100.0, 50.0, 9.8, 1e-5
        s, c = math.sin(math.radians(lat)), math.cos(math.radians(lat))
        unit = w * w * h * h * s * c / g
        v = math.sqrt(2 * g * h)
        r = launch.vertical_throw(lat, height_m=h, g_m_s2=g, omega_rad_s=w)
        start = ((0.0, 0.0, 0.0), (0.0, 0.0, v), lat, g, w)
        coriolis = split_forces(*start, True, False)[0]
        centrifugal = split_forces(*start, False, True)[0]
        both = split_forces(*start, True, True)[0]
        assert r.land_south_second_coriolis_m == pytest.approx(coriolis, rel=1e-3)
        assert r.land_south_second_centrifugal_m == pytest.approx(centrifugal, rel=1e-3)
        assert r.land_south_second_m == pytest.approx(both, rel=1e-3)
        assert r.land_south_second_m == pytest.approx(-8 * unit, rel=1e-14)
        assert r.land_south_second_gradient_m == pytest.approx(8 * unit, rel=1e-14)
        assert r.land_south_second_sphere_m == 0.0
        # the sphere's exact offset is O(ω³)-small next to the uniform model's
        assert abs(r.land_south_sphere_m) < 1e-2 * abs(r.land_south_exact_m)

    def test_exactly_one_of_height_and_speed(self):
        for kwargs in ({}, dict(height_m=1.0, speed_m_s=1.0)):
            with pytest.raises(ValueError, match="exactly one of height_m and speed_m_s"):
                launch.vertical_throw(45.0, **kwargs)
        for kwargs, name in ((dict(height_m=0.0), "height_m"), (dict(speed_m_s=-1.0), "speed_m_s"),
                             (dict(height_m=1.0, radius_m=0.0), "radius_m"), (dict(height_m=1.0, g_m_s2=-1.0), "g_m_s2"),
                             (dict(height_m=1.0, omega_rad_s=math.inf), "omega_rad_s")):
            with pytest.raises(InvalidInput) as info:
                launch.vertical_throw(45.0, **kwargs)
            assert info.value.parameter == name
        with pytest.raises(InvalidInput) as info:
            launch.vertical_throw(-90.01, height_m=1.0)
        assert info.value.parameter == "lat_deg"


# ── the drop from rest (mex61, mex63) ─────────────────────────────────────

class TestFall:
    def test_second_order_parts_against_single_force_integrations(self):
        h, lat, g, w = 150.0, -35.0, 9.8, 1e-5
        s, c = math.sin(math.radians(lat)), math.cos(math.radians(lat))
        r = fall.fall_from_rest(h, lat, g, w)
        start = ((0.0, 0.0, h), (0.0, 0.0, 0.0), lat, g, w)
        assert r.south_second_coriolis_m == pytest.approx(split_forces(*start, True, False)[0], rel=1e-3)
        assert r.south_second_centrifugal_m == pytest.approx(split_forces(*start, False, True)[0], rel=1e-3)
        assert r.south_second_m == pytest.approx(split_forces(*start, True, True)[0], rel=1e-3)
        assert r.east_first_m == pytest.approx(split_forces(*start, True, True)[1], rel=1e-3)
        assert r.east_first_m == pytest.approx(w * c * math.sqrt(8 * h**3 / g) / 3, rel=1e-14)
        assert r.south_second_sphere_m == pytest.approx(4 * w * w * h * h * s * c / g, rel=1e-14)
        assert r.south_second_gradient_m == pytest.approx(2.5 * w * w * h * h * s * c / g, rel=1e-14)
        assert r.fall_time_s == pytest.approx(math.sqrt(2 * h / g), rel=1e-15)

    def test_sphere_and_exact_columns(self):
        h, lat, g, w, radius = 400.0, 25.0, 9.79, 5e-4, 3e6
        r = fall.fall_from_rest(h, lat, g, w, radius)
        exact = ref_landing((0.0, 0.0, h), (0.0, 0.0, 0.0), lat, g, w)
        flight = ref_fly((0.0, 0.0, h), (0.0, 0.0, 0.0), lat, g, w, radius)
        assert r.fall_time_exact_s == pytest.approx(exact.time, rel=1e-12)
        assert (r.south_exact_m, r.east_exact_m) == pytest.approx(tuple(exact.position[:2]), rel=1e-9)
        assert r.fall_time_sphere_s == pytest.approx(flight.landing.time, rel=1e-9)
        assert r.east_sphere_m == pytest.approx(flight.landing.position[1], rel=1e-7)
        assert r.south_sphere_m == pytest.approx(flight.landing.position[0], rel=1e-6)
        assert r.landing_status_exact == 0 and r.landing_status_sphere == 0
        assert r.perturbation == pytest.approx(w * math.sqrt(2 * h / g), rel=1e-15)
        assert r.flat_earth_strain == pytest.approx(h / radius, rel=1e-15)

    def test_a_start_above_a_fast_small_planets_level_ground_is_outside_the_sphere_model(self):
        # ω = 0.05 rad/s, R = 1 km: 3 km up the centrifugal potential beats gravity's, the
        # spherical model does not apply there (status OUTSIDE, NaN), the uniform model does
        r = fall.fall_from_rest(3000.0, 0.0, 9.8, 0.05, 1000.0)
        assert r.landing_status_sphere == 3 and math.isnan(r.south_sphere_m) and math.isnan(r.fall_time_sphere_s)
        assert r.landing_status_exact == 0 and math.isfinite(r.fall_time_exact_s)
        r = fall.fall_from_rest(np.array([3000.0, 100.0]), 0.0, 9.8, 0.05, 1000.0)
        assert list(r.landing_status_sphere) == [3, 0] and math.isfinite(r.fall_time_sphere_s[1])

    @pytest.mark.parametrize("kwargs, name", [(dict(height_m=0.0), "height_m"), (dict(lat_deg=90.01), "lat_deg"),
                                              (dict(g_m_s2=0.0), "g_m_s2"), (dict(omega_rad_s=math.nan), "omega_rad_s"),
                                              (dict(radius_m=-1.0), "radius_m")])
    def test_bad_arguments_are_named(self, kwargs, name):
        args = {**dict(height_m=10.0, lat_deg=45.0), **kwargs}
        with pytest.raises(InvalidInput) as info:
            fall.fall_from_rest(**args)
        assert info.value.parameter == name

    @pytest.mark.parametrize("lat", [40.0, -65.0])
    def test_second_order_south_path_is_the_small_rotation_limit(self, lat):
        h, g, w = 200.0, 9.8, 1e-5
        ref = ref_landing((0.0, 0.0, h), (0.0, 0.0, 0.0), lat, g, w)
        for t in (0.4 * ref.time, ref.time):
            got = fall.second_order_south_path(t, h, lat, g, w)
            assert got == pytest.approx(ref.solution.sol(t)[0], rel=1e-3)
        ts = np.array([1.0, 2.0])
        assert np.allclose(fall.second_order_south_path(ts, h, lat, g, w),
                           [fall.second_order_south_path(t, h, lat, g, w) for t in ts], rtol=1e-15, atol=0)


# ── the local frame and the series helpers ────────────────────────────────

class TestFrame:
    @pytest.mark.parametrize("lat", [0.0, 35.0, -60.0, 90.0, -90.0])
    def test_axis_cross_is_the_rotation_axis_cross_product(self, lat):
        n_hat = reference.omega_vector(lat, 1.0)
        s, c = frame.latitude_sincos(np, lat)
        v = np.array([1.5, -2.0, 3.25])
        assert close(frame.axis_cross(s, c, tuple(v)), np.cross(n_hat, v), 1e-15, 1e-15)
        assert close(frame.axis_cross2(s, c, tuple(v)), np.cross(n_hat, np.cross(n_hat, v)), 1e-15, 1e-15)
        assert close(frame.earth_rotation_vector(lat, 2.0), 2.0 * n_hat, 1e-15, 1e-15)
        assert close(frame.cross(tuple(v), (0.5, 4.0, -1.0)), np.cross(v, [0.5, 4.0, -1.0]), 1e-15)

    def test_latitude_sincos_is_exact_at_the_poles_only(self):
        s, c = frame.latitude_sincos(np, np.array([90.0, -90.0, 89.9999, 0.0]))
        assert list(s[:2]) == [1.0, -1.0] and list(c[:2]) == [0.0, 0.0]
        assert c[2] > 0 and s[3] == 0.0 and c[3] == 1.0

    def test_zero_skipping_helpers(self):
        a = np.array([2.0, 3.0])
        assert frame.times(0.0, a) == 0.0 and type(frame.times(0.0, a)) is float
        assert list(frame.times(2.0, a)) == [4.0, 6.0] and frame.times(a, 0.0) == 0.0
        assert frame.plus(0.0, a) is a and frame.plus(a, 0.0) is a and list(frame.plus(a, 1.0)) == [3.0, 4.0]
        assert frame.is_zero(0.0) and not frame.is_zero(np.float64(0.0)) and not frame.is_zero(1e-300)
        assert frame.scale(2.0, (1.0, -2.0, 3.0)) == (2.0, -4.0, 6.0)
        assert frame.dot((1.0, 2.0, 3.0), (-1.0, 0.5, 2.0)) == 6.0
        assert frame.add((1.0, 2.0, 3.0), (0.5, 0.25, -1.0)) == (1.5, 2.25, 2.0)

    @pytest.mark.parametrize("azimuth", [0.0, 30.0, 90.0, 225.0, -45.0])
    def test_azimuth_and_right_units(self, azimuth):
        track, right = track_and_right(azimuth)
        assert close(frame.azimuth_unit(azimuth), track, 0, 1e-15)
        assert close(frame.right_unit(azimuth), right, 0, 1e-15)
        # right is the track turned 90° clockwise seen from above: track × right = −ẑ
        assert close(np.cross(track, right), [0.0, 0.0, -1.0], 0, 1e-15)
        u = frame.azimuth_unit(np.array([azimuth, azimuth + 90.0]))
        assert close([u[0][1], u[1][1]], track_and_right(azimuth + 90.0)[0][:2], 0, 1e-15)

    @pytest.mark.parametrize("lat, w, name", [(90.5, 1.0, "lat_deg"), (10.0, math.inf, "omega_rad_s")])
    def test_rotation_vector_names_bad_arguments(self, lat, w, name):
        with pytest.raises(InvalidInput) as info:
            frame.earth_rotation_vector(lat, w)
        assert info.value.parameter == name


class TestSeries:
    def test_horner_sums_the_polynomial(self):
        coeffs = [1.0, -2.0, 0.5, 3.0]
        for u in (0.0, 0.3, -1.7):
            assert series.horner(coeffs, u) == pytest.approx(sum(c * u**k for k, c in enumerate(coeffs)), rel=1e-15)
        u = np.array([0.3, -1.7])
        assert np.allclose(series.horner(coeffs, u), [series.horner(coeffs, float(x)) for x in u], rtol=1e-15, atol=0)
        assert series.horner([2.5], 7.0) == 2.5 and series.horner([2.5], u).shape == (2,)

    def test_the_coefficients_are_taylors(self):
        for k in range(12):
            assert series.SIN_COEFFS[k] == pytest.approx((-1) ** k / math.factorial(2 * k + 1), rel=1e-15)
            assert series.OMC_COEFFS[k] == pytest.approx((-1) ** k / math.factorial(2 * k + 2), rel=1e-15)
        assert len(series.SIN_COEFFS) == len(series.OMC_COEFFS) == 12

    def test_largest_and_take(self):
        assert series.largest(uniform.ScalarMath, -2.5) == 2.5
        assert series.largest(np, np.array([[1.0, -4.0], [3.0, 2.0]])) == 4.0
        values = np.arange(6.0)
        assert list(series.take(values, np.array([5, 1]))) == [5.0, 1.0]
        assert series.take(3, np.array([0])) == 3


# ── run 4: the small-rotation landing's Newton start, the concavity certificate ──

def eom_state(r0, v0, lat, g, w, t_end, times):
    """Position and velocity at ``times`` by DOP853 on the full equation of motion (uniform gravity)."""
    wv = reference.omega_vector(lat, w)

    def rhs(t, y):
        r, v = y[:3], y[3:]
        return np.concatenate([v, -g * np.array([0.0, 0.0, 1.0]) - 2 * np.cross(wv, v) - np.cross(wv, np.cross(wv, r))])

    sol = solve_ivp(rhs, (0.0, t_end), np.array(r0 + v0, float), method="DOP853", rtol=1e-12, atol=1e-12,
                    t_eval=times)
    return sol.y[:3], sol.y[3:], wv


class TestSecondOrderShift:
    """The landing time's shift from the flat-Earth time, to second order in ω (the start of
    Newton's iteration on the small-rotation path): δ = δ₁ + (ω²D₂ + ωD₁′δ₁ − gδ₁²/2)/W with
    δ₁ = ωD₁/W. Checked against DOP853 landings at +ω and −ω: the odd part of the exact shift
    is the first-order one up to O(ω³), the even part the second-order one up to O(ω⁴)."""

    @staticmethod
    def start_value(r0, v0, lat, g, w):
        problem = uniform._problem(r0, v0, lat, g, w)[0]
        descent = math.sqrt(v0[2] ** 2 + 2 * g * r0[2])
        return uniform._second_order_shift(problem, (v0[2] + descent) / g, descent)

    @pytest.mark.parametrize("r0, v0", [
        # every part of D₂ of the same size: the centrifugal pull at r₀ (south and up), the Coriolis
        # terms of v₀ (south, up, east) and a₀, the change of D₁ over δ₁ and the parabola's ½gδ₁²
        ((500.0, -4.0, 120.0), (7.0, 30.0, 15.0)),
        # 1000 km east of the origin the centrifugal pull has an east part ω²y₀ (1 cm/s² at
        # ω = 1e-4 rad/s), whose Coriolis force lifts the body: D₁'s term −t³(n̂ × a₀)_z/3
        ((0.0, 1e6, 50.0), (0.0, 3.0, 15.0)),
    ])
    def test_odd_and_even_parts_against_the_exact_shift(self, r0, v0):
        lat, g, w = 40.0, 9.8, 1e-4
        exact = [ref_landing(r0, v0, lat, g, x) for x in (w, -w)]
        shift = [e.time - e.flat_time for e in exact]
        start = [self.start_value(r0, v0, lat, g, x) for x in (w, -w)]
        # ωT ≈ 7e-4: the parts left out are ~(ωT)² ≈ 5e-7 of those kept
        assert start[0] - start[1] == pytest.approx(shift[0] - shift[1], rel=1e-5)
        assert start[0] + start[1] == pytest.approx(shift[0] + shift[1], rel=1e-5)
        # and the shift itself: the Eötvös delay ω T² cos λ v_east / W to first order
        descent = math.sqrt(v0[2] ** 2 + 2 * g * r0[2])
        t_flat = (v0[2] + descent) / g
        eotvos = w * t_flat**2 * math.cos(math.radians(lat)) * v0[1] / descent
        assert 0.5 * (shift[0] - shift[1]) == pytest.approx(eotvos, rel=1e-2)

    def test_arrays_give_the_scalar_starts(self):
        r0, v0, lat, g = (500.0, -4.0, 120.0), (7.0, 30.0, 15.0), 40.0, 9.8
        rates = np.array([1e-4, -3e-4, 0.0])
        problem = uniform._problem(r0, v0, lat, g, rates)[0]
        descent = math.sqrt(v0[2] ** 2 + 2 * g * r0[2])
        many = uniform._second_order_shift(problem, (v0[2] + descent) / g, descent)
        for k, w in enumerate(rates):
            assert many[k] == pytest.approx(self.start_value(r0, v0, lat, g, float(w)), rel=1e-15, abs=0.0)
        assert many[2] == 0.0


class TestConcavityCertificate:
    """_concave_until(problem, t) certifies a_z < 0 over [0, t] (then z has one zero and v_z one
    zero there, and Newton's root is the first landing or top). It must never certify a flight
    that is pushed up: checked on a drop at the equator of a planet turning at 0.1 rad/s, whose
    fall is bent eastward until the Coriolis force on it beats gravity (a_z > 0 after ~8 s)."""

    DROP = ((0.0, 0.0, 100.0), (0.0, 0.0, 0.0), 0.0, 9.8, 0.1)

    def test_a_flight_pushed_up_is_not_certified(self):
        times = np.linspace(0.0, 10.0, 101)
        r, v, wv = eom_state(*self.DROP, 10.0, times)
        acc_z = -self.DROP[3] - 2 * np.cross(wv, v.T)[:, 2] - np.cross(wv, np.cross(wv, r.T))[:, 2]
        assert acc_z[10] < 0 and acc_z[-1] > 1.0  # concave over the first second, not over ten
        problem = uniform._problem(*self.DROP)[0]
        assert uniform._concave_until(problem, 1.0)
        assert not uniform._concave_until(problem, 10.0)
        # in an array, beside a slow planet's drop (certified): the bound over all cases fails
        # and the cases are judged one by one
        both = uniform._problem((0.0, 0.0, 100.0), (0.0, 0.0, 0.0), 0.0, 9.8, np.array([0.1, 1e-4]))[0]
        assert list(uniform._concave_until(both, 10.0)) == [False, True]
        assert list(uniform._concave_until(both, np.array([1.0, 10.0]))) == [True, True]


class TestSmallRotationBoundary:
    # the small-rotation (Newton) path is taken for 1.5·|ω|·t_flat < 0.1: here t_flat = 2v_z/g =
    # 1 s exactly and 1.5·ω = 0.1 exactly in floating point, the boundary itself (safe steps)
    W = 0.1 / 1.5

    @pytest.mark.parametrize("w", [W, np.nextafter(W, 0.0)])
    def test_the_boundary_and_just_below_it(self, w):
        assert 1.5 * abs(w) * 1.0 <= 0.1
        ref = ref_landing((0.0, 0.0, 0.0), (0.0, 3.0, 1.0), 30.0, 2.0, float(w))
        one = uniform.landing((0.0, 0.0, 0.0), (0.0, 3.0, 1.0), 30.0, 2.0, w)
        many = uniform.landing((0.0, 0.0, 0.0), (0.0, np.array([3.0, 3.0]), 1.0), 30.0, 2.0, w)
        assert one.flat_time_s == 1.0 and one.status == uniform.FOUND
        assert list(many.status) == [0, 0] and many.status.dtype == np.int8
        for time, shift, disp in ((one.time_s, one.time_shift_s, one.displacement_m),
                                  (many.time_s[1], many.time_shift_s[1], [x[1] for x in many.displacement_m])):
            assert time == pytest.approx(ref.time, rel=1e-13)
            assert shift == pytest.approx(ref.time - ref.flat_time, rel=1e-9)
            assert close(disp, ref.displacement, 1e-9, 1e-15)


class TestGravityRefused:
    @pytest.mark.parametrize("call", ["state_at", "landing", "apex"])
    def test_a_gravity_not_above_zero_is_named_with_its_value(self, call):
        run = {"state_at": lambda g: uniform.state_at(1.0, R0, V0, LAT, g),
               "landing": lambda g: uniform.landing(R0, V0, LAT, g),
               "apex": lambda g: uniform.apex(R0, V0, LAT, g)}[call]
        for g, value, index in ((0.0, 0.0, None), (-2.5, -2.5, None), (np.array([9.8, -1.0, 3.0]), -1.0, (1,))):
            with pytest.raises(InvalidInput) as info:
                run(g)
            assert info.value.parameter == "g_m_s2" and info.value.accepted == "a finite number > 0"
            assert info.value.value == value and info.value.index == index
            assert str(info.value).startswith("g_m_s2 must be a finite number > 0, got ")


class TestSafeStepsEdgeCases:
    def test_at_the_pole_the_top_is_the_flat_earth_one_even_on_a_fast_planet(self):
        # at the pole the rotation axis is vertical: a_z = −g exactly (the Coriolis and
        # centrifugal forces are horizontal), so v_z = v_z0 − g t; at ω = 0.5 rad/s the apex is
        # found by safe steps, whose model of v_z then has no curvature (ȧ_z = 0 exactly)
        for lat in (90.0, -90.0):
            top = uniform.apex((0.0, 0.0, 0.0), (3.0, 4.0, 10.0), lat, 9.8, 0.5)
            assert top.status == uniform.FOUND
            assert top.time_s == pytest.approx(10.0 / 9.8, rel=4 * EPS)
            assert top.position_m[2] == pytest.approx(100.0 / 19.6, rel=4 * EPS)
            t_ref, r_ref = TestApex.first_top((0.0, 0.0, 0.0), (3.0, 4.0, 10.0), lat, 9.8, 0.5)
            assert top.time_s == pytest.approx(t_ref, rel=1e-10)
            assert close(top.position_m, r_ref, 1e-9, 1e-9)
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                tops = uniform.apex((0.0, 0.0, 0.0), (3.0, 4.0, np.array([10.0, 5.0])), lat, 9.8, 0.5)
            assert list(tops.status) == [0, 0]
            assert list(tops.time_s) == pytest.approx([10.0 / 9.8, 5.0 / 9.8], rel=4 * EPS)

    def test_the_sphere_models_arrays_are_float_arrays(self):
        # the safe steps (shared with core/sphere.py) fill their own result arrays
        land = sphere.landing((0.0, 0.0, np.array([100.0, 10.0])), (5.0, 3.0, np.array([20.0, 1.0])), 30.0, 9.8,
                              np.array([0.05, 1e-4]), 1e5)
        top = sphere.apex((0.0, 0.0, np.array([100.0, 10.0])), (5.0, 3.0, np.array([20.0, 1.0])), 30.0, 9.8,
                          np.array([0.05, 1e-4]), 1e5)
        for result in (land, top):
            assert list(result.status) == [0, 0]
            assert result.time_s.dtype == np.float64 and result.time_s.shape == (2,)
            assert all(x.dtype == np.float64 and x.shape == (2,) for x in result.position_m)
        one = sphere.landing((0.0, 0.0, 10.0), (5.0, 3.0, 1.0), 30.0, 9.8, 1e-4, 1e5)
        assert land.time_s[1] == pytest.approx(one.time_s, rel=1e-13)

    def test_a_sphere_flight_that_lands_before_its_top_has_no_apex(self):
        # 825 km planet turning at 0.0075 rad/s, near its pole: a fast shot (2.6 km/s, 7° up) comes
        # down before v_z (along the start's plumb line) reaches 0; the safe steps of the apex
        # search are guarded by the height above the ground, which reaches 0 first: NEVER
        case = ((0.0, 0.0, 0.0), (-1000.0, -2400.0, 300.0), 85.0, 9.8, 0.0075, 8.25e5)
        flight = ref_fly(*case)
        assert flight.apex is None and flight.landing is not None
        top = sphere.apex(*case)
        assert top.status == sphere.NEVER and math.isnan(top.time_s)
        tops = sphere.apex(case[0], (-1000.0, -2400.0, np.array([300.0, 300.0])), *case[2:])
        assert list(tops.status) == [sphere.NEVER] * 2 and np.isnan(tops.time_s).all()

    def test_a_small_hop_on_the_sphere_model_has_its_top(self):
        # a hop of 5 cm from the ground: the height stays below 1 m throughout and is not "the
        # ground reached first"; the top is the flat-Earth one to O(ω, h/R)
        for vz in (1.0, 0.1):
            top = sphere.apex((0.0, 0.0, 0.0), (0.3, 0.2, vz), 40.0, 9.8, OMEGA, 6.371e6)
            assert top.status == uniform.FOUND
            assert top.time_s == pytest.approx(vz / 9.8, rel=1e-4)
            assert top.position_m[2] == pytest.approx(vz * vz / 19.6, rel=1e-4)
        # on a 500 m body turning at 0.1 rad/s (ω²R = 5 m/s²) the top of that hop takes several
        # safe steps, each below 1 m of height: still the top, against the reference flight
        case = ((0.0, 0.0, 0.0), (0.3, 0.2, 1.0), 40.0, 9.8, 0.1, 500.0)
        top = sphere.apex(*case)
        flight = ref_fly(*case)
        assert top.status == uniform.FOUND and top.time_s == pytest.approx(flight.apex.time, rel=1e-10)
        assert close(top.position_m, flight.apex.position, 1e-8, 1e-10)


# ── run 4, last part: the safe steps' third bound and the statuses of extreme inputs ──────

def eom_rates(r, v, wv, g):
    """a, ȧ and ä of the uniform model's equation of motion at states (rows of r, v):
    a = −g ẑ − 2ω⃗ × v − ω⃗ × (ω⃗ × r), ȧ = −2ω⃗ × a − ω⃗ × (ω⃗ × v), ä = −2ω⃗ × ȧ − ω⃗ × (ω⃗ × a)."""
    a = -g * np.array([0.0, 0.0, 1.0]) - 2 * np.cross(wv, v) - np.cross(wv, np.cross(wv, r))
    j = -2 * np.cross(wv, a) - np.cross(wv, np.cross(wv, v))
    s = -2 * np.cross(wv, j) - np.cross(wv, np.cross(wv, a))
    return a, j, s


def moving_with_twice_the_ground(r0, lat, w):
    """The velocity ω n̂ × r₀ (inertial velocity 2ω⃗ × r₀)."""
    wv = reference.omega_vector(lat, w)
    return tuple(float(x) for x in np.cross(wv, r0))


class TestThirdBoundContract:
    """_Problem.third_bound(state, τ, kind) is the bound B on |f‴| over [t, t + τ] that makes a
    safe step safe and its finish certified: |ȧ_z| for the landing (f = z), |ä_z| for the apex
    (f = v_z). Checked against the true rates along DOP853 flights sampled densely over the
    interval, where the bound is nearly tight (within 5/3 at the worst: a fast vertical shot at
    the equator, ȧ_z ≈ −3ω²v_z against 5ω²V), for tiny and long intervals (ωτ from 1e-4 to 30)."""

    CASES = [
        # 100 m/s straight up at the equator of a planet turning at 1 rad/s: ȧ_z ≈ −3ω²v_z
        ((0.0, 0.0, 0.0), (0.0, 0.0, 100.0), 0.0, 9.8, 1.0),
        # the same in a weak gravity (0.01 m/s²): over long intervals |r| grows like v τ
        ((0.0, 0.0, 0.0), (0.0, 0.0, 100.0), 0.0, 0.01, 1.0),
        # a 10 cm/s hop at the equator of a planet turning at 5 rad/s: ä_z ≈ 3ω²g at the start
        ((0.0, 0.0, 0.0), (0.0, 0.0, 0.1), 0.0, 9.8, 5.0),
        # the same hop, slow rotation (0.1 rad/s): over ωτ ≈ 1 v_z grows by gτ, ȧ_z by 3ω²gτ
        ((0.0, 0.0, 0.0), (0.0, 0.0, 0.1), 0.0, 9.8, 0.1),
        # 1 km east of the origin, moving with ω n̂ × r₀ (the inertial velocity 2ω⃗ × r₀)
        ((0.0, 1000.0, 10.0), moving_with_twice_the_ground((0.0, 1000.0, 10.0), 0.0, 1.0), 0.0, 9.8, 1.0),
        # a general throw at 35°, reversed rotation, southern hemisphere
        ((300.0, 200.0, 10.0), (30.0, -60.0, 20.0), -35.0, 9.8, -0.5),
    ]
    SPANS = (1e-4, 0.1, 0.5, 1.0, 5.0, 30.0)  # ωτ

    @pytest.mark.parametrize("case", CASES)
    def test_the_bound_holds_along_real_flights(self, case):
        r0, v0, lat, g, w = case
        wv = reference.omega_vector(lat, w)
        starts = (0.0, 0.5 / abs(w))
        t_end = starts[-1] + max(self.SPANS) / abs(w)

        def rhs(t, y):
            return np.concatenate([y[3:], eom_rates(y[:3], y[3:], wv, g)[0]])

        sol = solve_ivp(rhs, (0.0, t_end), np.array(r0 + v0, float), method="DOP853", rtol=1e-12, atol=1e-9,
                        dense_output=True)
        problem = uniform._problem(r0, v0, lat, g, w)[0]
        for t0 in starts:
            state = problem._state(t0)
            for span in self.SPANS:
                tau = span / abs(w)
                y = sol.sol(t0 + np.linspace(0.0, tau, 601))
                _a, jerk, snap = eom_rates(y[:3].T, y[3:].T, wv, g)
                for kind, true in (("landing", jerk[:, 2]), ("apex", snap[:, 2])):
                    assert problem.third_bound(state, tau, kind) >= np.max(np.abs(true)), (t0, span, kind)


class TestStatesBeyondTheFloats:
    def test_a_flight_whose_steps_overflow_is_not_guaranteed(self):
        # 1e200 m up in a gravity of 1e-200 m/s² at the equator of a planet turning at 1e-3 rad/s:
        # the landing is 1.4e200 s away (ωT ≈ 1e197, safe steps), and the steps' bounds and states
        # overflow: each search ends as NOT_GUARANTEED with NaN values, not with an exception
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            one = uniform.landing((0.0, 0.0, 1e200), (0.0, 1.0, 0.0), 0.0, 1e-200, 1e-3)
            many = uniform.landing((0.0, 0.0, 1e200), (0.0, 1.0, np.array([0.0, 0.0])), 0.0, 1e-200, 1e-3)
        assert one.status == uniform.NOT_GUARANTEED and math.isnan(one.time_s)
        assert all(math.isnan(x) for x in one.position_m)
        assert list(many.status) == [uniform.NOT_GUARANTEED] * 2 and many.status.dtype == np.int8
        assert np.isnan(many.time_s).all()


def mp_landing(r0, v0, lat, g, w, t_guess):
    """The landing (z = 0) at 50 digits, from the inertial frame: there gravity is −g ẑ turning
    with the planet, r_I(t) = r₀ + (v₀ + ω⃗ × r₀)t + ∫₀ᵗ (t − s) R(ωs)(−g ẑ) ds (Rodrigues' R
    about n̂, integrated term by term), and r(t) = R(−ωt) r_I(t). Returns the time, its shift
    from the flat-Earth time and the displacement (x, y) from the flat-Earth landing point."""
    with mpmath.workdps(50):
        lam = mpmath.radians(lat)
        n = [-mpmath.cos(lam), mpmath.mpf(0), mpmath.sin(lam)]
        r0, v0 = [mpmath.mpf(x) for x in r0], [mpmath.mpf(x) for x in v0]
        g, w = mpmath.mpf(g), mpmath.mpf(w)

        def cross(a, b):
            return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

        def turn(x, phi):
            nx, dot = cross(n, x), sum(n[i] * x[i] for i in range(3))
            return [x[i] * mpmath.cos(phi) + nx[i] * mpmath.sin(phi) + n[i] * dot * (1 - mpmath.cos(phi))
                    for i in range(3)]

        grav = [mpmath.mpf(0), mpmath.mpf(0), -g]
        v_inertial = [v0[i] + w * cross(n, r0)[i] for i in range(3)]

        def position(t):
            c = (1 - mpmath.cos(w * t)) / w**2  # ∫(t − s) cos ωs ds
            s = (w * t - mpmath.sin(w * t)) / w**2  # ∫(t − s) sin ωs ds
            ng, dot = cross(n, grav), sum(n[i] * grav[i] for i in range(3))
            r_i = [r0[i] + v_inertial[i] * t + grav[i] * c + ng[i] * s + n[i] * dot * (t * t / 2 - c)
                   for i in range(3)]
            return turn(r_i, -w * t)

        t = mpmath.findroot(lambda x: position(x)[2], mpmath.mpf(t_guess))
        t_flat = (v0[2] + mpmath.sqrt(v0[2] ** 2 + 2 * g * r0[2])) / g
        r = position(t)
        return t, t - t_flat, [r[0] - (r0[0] + v0[0] * t_flat), r[1] - (r0[1] + v0[1] * t_flat)]


class TestSmallRotationNewtonStop:
    """On the small-rotation path Newton's iteration stops, without a confirming evaluation, when
    the next error bound (g/W)·step² (|z''|/2|z'| ≤ g/W near the flat-Earth landing, W the flat
    descent speed) is below rounding. The bound's scale matters most where W is tiny: a drop of
    10 nm (W = 0.44 mm/s) on a planet turning fast enough for ωT = 0.06, whose second-order start
    leaves ~(ωT)³ of the shift to Newton. Time shift and displacement to full relative precision
    against the 50-digit landing."""

    @pytest.mark.parametrize("theta, lat", [(0.06, 0.0), (0.06, 45.0), (0.03, -30.0)])
    def test_a_drop_of_ten_nanometres_lands_to_rounding(self, theta, lat):
        z0, g = 1e-8, 9.8
        w = theta * g / math.sqrt(2 * g * z0)
        args = ((0.0, 0.0, z0), (0.001, 0.002, 0.0), lat, g, w)
        down = uniform.landing(*args)
        assert down.status == uniform.FOUND and 1.5 * w * down.flat_time_s < 0.1  # Newton's path
        t, shift, displacement = mp_landing(*args, down.time_s)
        assert down.time_s == pytest.approx(float(t), rel=4 * EPS, abs=0.0)
        assert down.time_shift_s == pytest.approx(float(shift), rel=1e-14, abs=0.0)
        for got, want in zip(down.displacement_m[:2], displacement):
            assert got == pytest.approx(float(want), rel=1e-14, abs=0.0)


class TestApexBeyondTheFloats:
    def test_an_apex_beyond_the_floats_is_not_guaranteed_for_arrays_too(self):
        # a speed of 1e160 m/s: its square overflows; the float call ends NOT_GUARANTEED, and so
        # must the same case in an array beside one of 1e150 m/s, whose top is the float call's
        # (at ωt ≈ 0.86, where the turning frame's v_z = V(cos ωt − ωt sin ωt) vanishes; the
        # bounds over all cases once raised OverflowError from a float power)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            one = uniform.apex((0.0, 0.0, 0.0), (0.0, 1.0, 1e160), 0.0, 9.8, 1e-3)
            many = uniform.apex((0.0, 0.0, 0.0), (0.0, 1.0, np.array([1e160, 1e150])), 0.0, 9.8, 1e-3)
            other = uniform.apex((0.0, 0.0, 0.0), (0.0, 1.0, 1e150), 0.0, 9.8, 1e-3)
        assert one.status == uniform.NOT_GUARANTEED and math.isnan(one.time_s)
        assert list(many.status) == [uniform.NOT_GUARANTEED, other.status] and math.isnan(many.time_s[0])
        assert many.time_s[1] == pytest.approx(other.time_s, rel=1e-15, abs=0.0)


class TestSafeStepContract:
    """_safe_step(…) returns a step τ and a margin m with |f(t + σ) − (f + f′σ + ½f″σ²)| ≤ ½mσ²
    for σ ∈ [0, τ] (and so f > 0 there): the retried shorter caps must keep the landing's own
    bound. Checked against DOP853 on a 100 km/s northward shot at 45° on a planet turning at
    0.01 rad/s, whose |ȧ_z| ≈ ω²|v_x| (10 m/s³) is far above the apex's bound (12ω³V ≈ 1 m/s³)."""

    @pytest.mark.parametrize("vx, t0", [(-1e5, 1.35), (1e5, 2.7), (-1e5, 0.0)])
    def test_the_margin_holds_over_the_step(self, vx, t0):
        r0, v0, lat, g, w = (0.0, 0.0, 100.0), (vx, 0.0, 0.0), 45.0, 9.8, 0.01
        problem = uniform._problem(r0, v0, lat, g, w)[0]
        state = problem._state(t0)
        f, f1, f2 = problem.values(state, "landing")
        tau, margin, _tau0 = uniform._safe_step(uniform.ScalarMath, problem, state, f, f1, f2, "landing")
        assert 0.0 < tau < math.inf
        sigma = np.linspace(0.0, tau, 401)
        r, _v, _wv = eom_state(r0, v0, lat, g, w, t0 + tau, t0 + sigma)
        quadratic = f + f1 * sigma + 0.5 * f2 * sigma * sigma
        assert np.all(np.abs(r[2] - quadratic) <= 0.5 * margin * sigma * sigma + 1e-6)
        assert np.all(r[2] > 0.0)


class TestSphereTopJustAfterTheGround:
    """The sphere apex's search is guarded by the height above the ground (its bounds hold only
    above it): where the path reaches the ground shortly before its top, the guard's own safe
    steps must stop the search there (NEVER), even when the top is within the apex's last steps.
    The 825 km planet's fast shot of TestSafeStepsEdgeCases started higher, so that it comes down
    just before its top: 2.2 ms, 22 µs and 0.2 µs before (v_z at the landing 3.1e-2, 3.1e-4 and
    3.1e-6 m/s, against DOP853), beside starts a little higher whose top comes first."""

    V0, REST = (-1000.0, -2400.0, 300.0), (85.0, 9.8, 0.0075, 8.25e5)
    BEFORE = (2325.1405778526982, 2326.3979017934435, 2326.4104760915475)
    AFTER = (2326.5, 2330.0)

    def test_a_landing_just_before_the_top_has_no_apex(self):
        for z0, vz_land in zip(self.BEFORE, (3.1e-2, 3.1e-4, 3.1e-6)):
            flight = ref_fly((0.0, 0.0, z0), self.V0, *self.REST)
            assert flight.apex is None and flight.landing is not None
            assert flight.landing.velocity[2] == pytest.approx(vz_land, rel=0.05)
            top = sphere.apex((0.0, 0.0, z0), self.V0, *self.REST)
            assert top.status == sphere.NEVER and math.isnan(top.time_s), z0
        for z0 in self.AFTER:
            flight = ref_fly((0.0, 0.0, z0), self.V0, *self.REST)
            top = sphere.apex((0.0, 0.0, z0), self.V0, *self.REST)
            assert top.status == sphere.FOUND and top.time_s == pytest.approx(flight.apex.time, rel=1e-10)
        heights = np.array(self.BEFORE + self.AFTER)
        tops = sphere.apex((0.0, 0.0, heights), self.V0, *self.REST)
        assert list(tops.status) == [sphere.NEVER] * 3 + [sphere.FOUND] * 2
        assert np.isnan(tops.time_s[:3]).all()
        for z0, t in zip(self.AFTER, tops.time_s[3:]):
            assert t == pytest.approx(sphere.apex((0.0, 0.0, z0), self.V0, *self.REST).time_s, rel=1e-14)
