"""Tests written to kill mutants that survived `bash scripts/mutation.sh` (docs/mutation.md,
docs/mutation-uniform.md) in the uniform model and the commands built on it: core/uniform.py,
launch.py, fall.py, series.py, frame.py. Array paths against scalar calls, the solver's
branches (series or closed forms, Newton or safe steps, whole arrays or chunks), error fields,
and the results against independent references: DOP853 integrations of the equation of motion
(tests/reference.py, tests/reference_sphere.py, and small ones here with single forces switched
on), mpmath for the rotation integrals, published closed forms (mex61-mex66)."""

import functools
import math

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import reference
import reference_sphere as ref_sphere
from rotframe.core import InvalidInput, fall, frame, launch, series, uniform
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

    @pytest.mark.parametrize("largest", [0.0, 1e-8, 1e-3, 0.1, 0.5, 0.99])
    def test_series_length_is_enough_and_shortest(self, largest):
        n = uniform._terms_needed(largest)
        assert n is not None and 1 <= n <= 12
        for coeffs, exact in ((series.SIN_COEFFS, lambda t: mpmath.sin(mpmath.mpf(t)) / t),
                              (uniform._A_COEFFS, lambda t: mp_integrals(t)[0] / t)):
            if largest:
                value = series.horner(coeffs[:n], largest * largest)
                assert value == pytest.approx(float(exact(largest)), rel=4 * EPS)
        if n > 1:  # one term fewer would not be exact to rounding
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

    def test_start_on_the_ground_must_move_up(self):
        with pytest.raises(InvalidInput) as info:
            uniform.landing((0.0, 0.0, -1e-9), (0.0, 0.0, 5.0), 45.0)
        assert info.value.parameter == "position_m" and info.value.accepted == "on or above the ground (z >= 0)"
        with pytest.raises(InvalidInput) as info:
            uniform.landing((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), 45.0)
        assert info.value.parameter == "velocity_m_s"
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

    def test_arrays_mixing_certified_and_stepped_tops(self):
        cases = [(R0, V0, LAT, G, OMEGA), ((1e7, 0.0, 10.0), (0.0, 0.0, 3.0), 40.0, 9.8, 1e-3),
                 (R0, V0, LAT, G, 0.5), ((0.0, 5.0, 1.0), (2.0, 0.0, 30.0), 10.0, 9.7, 2e-3)]
        r0 = tuple(np.array([c[0][i] for c in cases]) for i in range(3))
        v0 = tuple(np.array([c[1][i] for c in cases]) for i in range(3))
        lat, g, w = (np.array([c[k] for c in cases]) for k in (2, 3, 4))
        top = uniform.apex(r0, v0, lat, g, w)
        assert list(top.status) == [0] * len(cases)
        for k, case in enumerate(cases):
            t_top, r_top = ref_apex(*case)
            one = uniform.apex(*case)
            assert top.time_s[k] == pytest.approx(t_top, rel=1e-11)
            assert one.time_s == pytest.approx(t_top, rel=1e-11)
            for i in range(3):
                assert top.position_m[i][k] == pytest.approx(r_top[i], rel=1e-9)

    def test_an_apex_needs_an_upward_start(self):
        for vz in (0.0, -1.0):
            with pytest.raises(InvalidInput) as info:
                uniform.apex((0.0, 0.0, 10.0), (0.0, 0.0, vz), 45.0)
            assert info.value.parameter == "velocity_m_s" and "upward" in info.value.accepted
