"""Tests written to kill mutants of core/sphere.py that survived issue 22's mutation run
(docs/mutation.md, docs/mutation-sphere.md): Kepler's equation solved in few steps and to
rounding, small bodies, the landing and apex searches' limits and error fields.
References are independent: DOP853 flights and the mpmath Earth of tests/reference_sphere.py,
or closed forms."""

import math

import mpmath
import numpy as np
import pytest

import reference_sphere as ref
from rotframe.core import InvalidInput, sphere


@pytest.fixture
def kepler_evaluations(monkeypatch):
    """Counts the evaluations of the universal Kepler equation t(χ) (the solver's work)."""
    count = [0]
    original = sphere._Problem.time_at

    def counting(self, chi):
        count[0] += 1
        return original(self, chi)

    monkeypatch.setattr(sphere._Problem, "time_at", counting)
    return count


class TestSphereKeplerSolve:
    """state_at finds χ(t) by a safeguarded Newton iteration: a handful of evaluations of
    t(χ) for a drop, a throw, an orbit and an escape alike, and t = 0 at once."""

    CASES = [  # t, position, velocity, latitude, g, ω, R, most evaluations of t(χ)
        (0.3, (0.0, 0.0, 1.0), (0.0, 0.0, 0.0), 45.0, 9.81, 7.292115e-5, 6.371e6, 10),
        (0.0, (0.0, 0.0, 1.0), (0.0, 0.0, 0.0), 45.0, 9.81, 7.292115e-5, 6.371e6, 5),
        (10.0, (0.0, 0.0, 0.0), (0.0, 0.0, 50.0), -45.0, 9.81, 7.292115e-5, 6.371e6, 10),
        (3000.0, (0.0, 0.0, 0.0), (7900.0, 0.0, 0.0), 0.0, 9.81, 7.292115e-5, 6.371e6, 12),
        (3000.0, (0.0, 0.0, 0.0), (0.0, 0.0, 12000.0), 90.0, 9.81, 7.292115e-5, 6.371e6, 14),
        (10.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.05), 30.0, 0.01, 0.0, 1000.0, 10),
    ]

    @pytest.mark.parametrize("t, r0, v0, lat, g, w, radius, most", CASES)
    def test_few_evaluations_of_keplers_equation(self, kepler_evaluations, t, r0, v0, lat, g, w, radius, most):
        sphere.state_at(t, r0, v0, lat, g, w, radius)
        assert kepler_evaluations[0] <= most
        kepler_evaluations[0] = 0
        sphere.state_at(np.array([0.0, t, 2.0 * t]), r0, v0, lat, g, w, radius)
        assert kepler_evaluations[0] <= most + 4

    def test_a_small_planet_whose_anomaly_grows_slower_than_time(self):
        # dχ/dt = √GM/|D| ≈ √g₀ = 0.1 here: χ(t) < t, unlike on the Earth (√g ≈ 3.1).
        r0, v0, lat, g, w, radius = [0.0, 0.0, 0.5], [0.02, 0.0, 0.05], 30.0, 0.01, 0.0, 1000.0
        flight = ref.fly(r0, v0, lat, g, w, radius=radius)
        for t in (0.25 * flight.landing.time, flight.landing.time):
            r, v = sphere.state_at(t, tuple(r0), tuple(v0), lat, g, w, radius)
            want = flight.position(t)
            assert np.all(np.abs(np.array(r) - want) <= 1e-9 * np.abs(want) + 1e-12)
        assert np.all(np.abs(np.array(v) - flight.landing.velocity) <= 1e-9 * np.abs(flight.landing.velocity))

    def test_the_smallest_positive_time_gives_the_start(self):
        # √GM·t/ρ₀ underflows to 0 at t = 5e-324 s when √g₀ < ½: the bracket must still grow
        # upward from there (t(χ) < 0 for χ < 0).
        r, v = sphere.state_at(5e-324, (0.0, 0.0, 0.0), (0.0, 0.0, 0.05), 30.0, 0.01, 0.0, 1000.0)
        assert r == (0.0, 0.0, 0.0) and v == pytest.approx((0.0, 0.0, 0.05), rel=1e-15)

    def test_a_first_residual_of_exactly_one_second_is_not_taken_for_zero(self):
        # Times of a 3 km/s throw where the first iterate χ = √GM t/ρ₀ misses t by exactly 1 s
        # (found by scanning the floats next to the crossing): only diff == 0 ends the search.
        r0, v0, lat, g, w, radius = (0.0, 0.0, 0.0), (0.0, 0.0, 3000.0), 45.0, 9.81, 7.292115e-5, 6.371e6
        problem = sphere._Inputs(r0, v0, lat, g, w, radius).problem()

        def first_residual(t):
            return problem.time_at(problem.sqrt_mu * t / problem.rho0)[0] - t

        lo, hi = 1.0, 600.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if first_residual(mid) < 1.0 else (lo, mid)
        times = [t for t in (lo + k * math.ulp(lo) for k in range(-2000, 2000)) if first_residual(t) == 1.0]
        assert times, "no float time with a residual of exactly 1 s near the crossing"
        flight = ref.fly(list(r0), list(v0), lat, g, w, radius=radius)
        t = times[0]
        r, v = sphere.state_at(t, r0, v0, lat, g, w, radius)
        want = flight.position(t)
        assert np.all(np.abs(np.array(r) - want) <= 1e-9 * np.abs(want) + 1e-9)
        want_v = np.array(v0) - np.array([0.0, 0.0, g * t]) + flight.solution.sol(t)[3:]
        assert np.all(np.abs(np.array(v) - want_v) <= 1e-9 * np.abs(want_v) + 1e-9)


class TestSphereSiteNearThePole:
    """A hair from the pole of a fast-spinning planet (k/g = 0.24, cos λ ≈ 2e-16): g c lies
    below the rounding of k, but g > k puts g₀ near g, far from the break-up root g₀ ≈ k + g c."""

    LAT, G, W = 89.99999999999999, 3.7, 3e-3

    def test_the_site_is_computed_not_refused(self):
        e = ref.earth(self.LAT, self.G, self.W, 1e5)
        for lat in (self.LAT, np.array([self.LAT, 45.0])):
            site = sphere.site(lat, self.G, self.W, 1e5)
            gm, g0, tilt = (np.ravel(v)[0] for v in (site.gm_m3_s2, site.g0_m_s2, site.tilt_rad))
            assert gm == pytest.approx(e.gm, rel=1e-14) and g0 == pytest.approx(self.G, rel=1e-14)
            # cos λ itself is only known to ~1e-16 absolute here (λ in radians next to π/2).
            assert abs(tilt - e.eps) <= 1e-16
        drop = sphere.landing((0.0, 0.0, 100.0), (0.0, 0.0, 0.0), self.LAT, self.G, self.W, 1e5)
        assert drop.status == sphere.LANDED
        assert drop.time_s == pytest.approx(ref.fly([0.0, 0.0, 100.0], [0.0, 0.0, 0.0], self.LAT, self.G, self.W,
                                                     radius=1e5).landing.time, rel=1e-10)

    def test_below_break_up_it_is_still_refused(self):
        # k = ω²R = 4.5 > g = 3.7: g₀ ≈ k + g c is k to the precision of the arithmetic.
        for lat in (self.LAT, np.array([45.0, self.LAT])):
            with pytest.raises(InvalidInput) as info:
                sphere.site(lat, self.G, self.W, 5e5)
            assert info.value.parameters == ("omega_rad_s", "radius_m", "g_m_s2", "lat_deg")
            assert info.value.value == (self.W, 5e5, self.G, self.LAT)


class TestSphereApexErrors:
    """An apex needs an upward start: the error names velocity_m_s, its value and the case."""

    @pytest.mark.parametrize("outside_ok", [False, True])
    @pytest.mark.parametrize("vz", [0.0, -2.0])
    def test_a_start_not_moving_up_has_no_apex(self, vz, outside_ok):
        with pytest.raises(InvalidInput) as info:
            sphere.apex((0.0, 0.0, 10.0), (1.0, 0.0, vz), 45.0, outside_ok=outside_ok)
        assert info.value.parameter == "velocity_m_s" and info.value.value == vz and info.value.index is None
        assert info.value.accepted == "upward (v_z > 0) to have an apex"

    def test_in_an_array_the_first_case_not_moving_up_is_named(self):
        with pytest.raises(InvalidInput) as info:
            sphere.apex((0.0, 0.0, 10.0), (1.0, 0.0, np.array([[5.0, 0.5], [0.0, -1.0]])), 45.0)
        assert info.value.parameter == "velocity_m_s" and info.value.value == 0.0 and info.value.index == (1, 0)
        # with outside_ok too: a start that is not upward is an error, not a status.
        with pytest.raises(InvalidInput) as info:
            sphere.apex((0.0, 0.0, 10.0), (1.0, 0.0, np.array([5.0, -1.0])), 45.0, outside_ok=True)
        assert info.value.parameter == "velocity_m_s" and info.value.value == -1.0 and info.value.index == (1,)

    def test_with_outside_ok_a_start_below_the_ground_is_a_status(self):
        top = sphere.apex((0.0, 0.0, np.array([10.0, -5.0])), (1.0, 0.0, 5.0), 45.0, outside_ok=True)
        assert list(top.status) == [sphere.FOUND, sphere.OUTSIDE] and math.isnan(top.time_s[1])
        flight = ref.fly([0.0, 0.0, 10.0], [1.0, 0.0, 5.0], 45.0, 9.80665, 7.292115e-5)
        assert top.time_s[0] == pytest.approx(flight.apex.time, rel=1e-10)


class TestSphereChunks:
    """Above 2 × 16384 cases the cases are solved in chunks; an error in a later chunk still
    names the first bad case, by its index in the caller's shape (and its value)."""

    def test_a_start_below_the_ground_in_a_later_chunk(self):
        z = np.full((200, 200), 10.0)
        z[150, 7], z[180, 0] = -1.0, -2.0  # flat indices 30007 and 36000: chunks 2 and 3
        z[100, 0] = 0.0  # on the ground (allowed, if moving up) before the first bad case
        with pytest.raises(InvalidInput) as info:
            sphere.landing((0.0, 0.0, z), (0.0, 0.0, 1.0), 45.0)
        assert info.value.parameter == "position_m" and info.value.value == -1.0 and info.value.index == (150, 7)

    def test_a_start_on_the_ground_not_moving_up_in_a_later_chunk(self):
        vz = np.full(40000, 2.0)
        vz[[20000, 30000]] = 0.0, -1.0
        with pytest.raises(InvalidInput) as info:
            sphere.landing((0.0, 0.0, 0.0), (1.0, 0.0, vz.reshape(200, 200)), 45.0)
        assert info.value.parameter == "velocity_m_s" and info.value.value == 0.0 and info.value.index == (100, 0)
        assert info.value.accepted == "upward when starting on the ground"

    def test_a_rotation_too_fast_in_a_later_chunk(self):
        w = np.zeros((200, 200))
        w[170, 3], w[190, 9] = 3e-3, 4e-3  # ω²R = 4.5 and 8 > g₀ = g = 3.7 at the pole
        with pytest.raises(InvalidInput) as info:
            sphere.landing((0.0, 0.0, 10.0), (0.0, 0.0, 0.0), 90.0, 3.7, w, 5e5)
        assert info.value.parameters == ("omega_rad_s", "radius_m", "g_m_s2", "lat_deg")
        assert info.value.value == (3e-3, 5e5, 3.7, 90.0) and info.value.index == (170, 3)

    def test_a_start_not_moving_up_in_a_later_chunk_has_no_apex(self):
        vz = np.full(40000, 5.0)
        vz[[20000, 30000]] = 0.0, -1.0
        with pytest.raises(InvalidInput) as info:
            sphere.apex((0.0, 0.0, 10.0), (0.0, 0.0, vz), 45.0)
        assert info.value.parameter == "velocity_m_s" and info.value.value == 0.0 and info.value.index == (20000,)

    def test_with_outside_ok_starts_below_the_ground_in_later_chunks_are_a_status(self):
        # outside_ok holds in every chunk (kills `_run_55`, the chunks solved without it): the
        # starts below the ground in chunks 2 and 3 are OUTSIDE, the rest land as a small array's.
        z = np.linspace(1.0, 100.0, 40000)
        z[[20000, 39999]] = -1.0, -3.0
        big = sphere.landing((0.0, 0.0, z.reshape(200, 200)), (1.0, 0.0, 0.0), 45.0, outside_ok=True)
        assert big.status.shape == (200, 200) and big.status.dtype == np.int8
        status = big.status.ravel()
        assert list(status[[20000, 39999]]) == [sphere.OUTSIDE, sphere.OUTSIDE]
        assert np.count_nonzero(status == sphere.LANDED) == 39998
        small = sphere.landing((0.0, 0.0, z[[0, 19999, 30000]]), (1.0, 0.0, 0.0), 45.0)
        assert np.array_equal(big.time_s.ravel()[[0, 19999, 30000]], small.time_s)
        assert all(math.isnan(big.time_s.ravel()[i]) and math.isnan(big.position_m[0].ravel()[i])
                   for i in (20000, 39999))


class TestSphereStartErrorsScalar:
    def test_a_start_on_the_ground_moving_down_names_its_velocity(self):
        with pytest.raises(InvalidInput) as info:
            sphere.landing((0.0, 0.0, 0.0), (1.0, 0.0, -1.0), 45.0)
        assert info.value.parameter == "velocity_m_s" and info.value.value == -1.0 and info.value.index is None
        assert info.value.accepted == "upward when starting on the ground"

    def test_an_apex_from_below_the_ground_is_an_error_unless_outside_ok(self):
        with pytest.raises(InvalidInput) as info:
            sphere.apex((0.0, 0.0, -1.0), (0.0, 0.0, 5.0), 45.0)
        assert info.value.parameter == "position_m" and info.value.value == -1.0
        assert sphere.apex((0.0, 0.0, -1.0), (0.0, 0.0, 5.0), 45.0, outside_ok=True).status == sphere.OUTSIDE

    def test_a_slow_upward_start_has_its_apex(self):
        top = sphere.apex((0.0, 0.0, 10.0), (0.0, 0.0, 0.25), 45.0)
        assert top.status == sphere.FOUND
        assert top.time_s == pytest.approx(ref.fly([0.0, 0.0, 10.0], [0.0, 0.0, 0.25], 45.0, 9.80665,
                                                   7.292115e-5).apex.time, rel=1e-10)


# ── the apex search's bound on |ä| over a step (_Problem.jerk_rate_bound) ────────────────


def exact_jerk_rate(e, r, v):
    """ä (m/s⁴) in the rotating local frame at (r, v), from the equation of motion
    a = −∇Φ − 2ω⃗ × v (Φ: point-mass gravity and the centrifugal potential, the reference
    Earth ``e``): ȧ = −H v − 2ω⃗ × a and ä = −D³Φ[v, v] − H a − 2ω⃗ × ȧ (H = Hess Φ; the
    centrifugal potential is quadratic, so D³Φ is gravity's alone)."""
    w = e.omega * e.n_hat
    d = e.r_c + r
    dn = np.linalg.norm(d)
    gm = e.gm
    hess = gm * (np.eye(3) / dn**3 - 3.0 * np.outer(d, d) / dn**5) - e.omega**2 * (np.eye(3) - np.outer(e.n_hat, e.n_hat))
    a = ref.gravity_difference(e, r) - np.cross(w, np.cross(w, r)) - 2.0 * np.cross(w, v) - np.array([0.0, 0.0, e.g])
    dv = d @ v
    third = gm * (-3.0 * dv * v / dn**5 - 3.0 * (dv * v + (v @ v) * d) / dn**5 + 15.0 * dv * dv * d / dn**7)
    adot = -hess @ v - 2.0 * np.cross(w, a)
    return -third - hess @ a - 2.0 * np.cross(w, adot)


class TestSphereApexJerkBound:
    """The apex search steps v_z with a rigorous bound B ≥ |ä| over each step: B must hold
    (the search's guarantee) and, where the rotation is slow, be close to |ä| (a loose B
    only makes more, shorter steps). |ä| comes from the equation of motion along DOP853
    flights of tests/reference_sphere.py."""

    def steps_of_the_search(self, monkeypatch, start, velocity, lat, g, w, radius):
        calls = []
        original = sphere._Problem.jerk_rate_bound

        def recording(self, st, tau):
            bound = original(self, st, tau)
            calls.append((float(st.t), float(tau), float(bound)))
            return bound

        monkeypatch.setattr(sphere._Problem, "jerk_rate_bound", recording)
        top = sphere.apex(start, velocity, lat, g, w, radius)
        monkeypatch.undo()
        flight = ref.fly(list(start), list(velocity), lat, g, w, radius=radius)
        assert top.time_s == pytest.approx(flight.apex.time, rel=1e-12)
        assert calls
        ratios = []
        for t, tau, bound in calls:
            worst = 0.0
            for s in np.linspace(t, min(t + tau, flight.landing.time), 41):
                v = flight.v0 - np.array([0.0, 0.0, g * s]) + flight.solution.sol(s)[3:]
                worst = max(worst, np.linalg.norm(exact_jerk_rate(flight.earth, flight.position(s), v)))
            ratios.append(bound / worst)
        return ratios

    @pytest.mark.parametrize("start, velocity, lat, g, w, radius", [
        ((0.0, 0.0, 10.0), (20.0, 0.0, 30.0), 30.0, 1.0, 3e-3, 5e5),  # a fast-spinning small planet, k/g₀ ≈ 0.8
        ((0.0, 0.0, 10.0), (0.0, 0.0, 5.0), 90.0, 3.7, 3e-3, 1e5),  # the same at its pole
        ((0.0, 0.0, 0.0), (0.0, 0.0, 3000.0), 45.0, 9.80665, 0.0, 6.371e6),  # a fast shot, no rotation
    ])
    def test_the_bound_holds_over_every_step(self, monkeypatch, start, velocity, lat, g, w, radius):
        ratios = self.steps_of_the_search(monkeypatch, start, velocity, lat, g, w, radius)
        assert min(ratios) >= 1.0

    @pytest.mark.parametrize("start, velocity, lat", [
        ((0.0, 0.0, 0.0), (0.0, 0.0, 50.0), 45.0),
        ((0.0, 0.0, 0.0), (0.0, 0.0, 50.0), 0.0),
        ((0.0, 0.0, 20.0), (30.0, -40.0, 50.0), -60.0),
    ])
    def test_on_the_earth_the_bound_is_close(self, monkeypatch, start, velocity, lat):
        # |ä| ≈ 2g²/R there, and B's leading term is h·A ≈ (2g/R)·g: within a few per cent.
        ratios = self.steps_of_the_search(monkeypatch, start, velocity, lat, 9.80665, 7.292115e-5, 6.371e6)
        assert 1.0 <= min(ratios) and max(ratios) <= 1.05

    @pytest.mark.parametrize("speed, g, radius", [(10000.0, 9.80665, 6.371e6), (3000.0, 9.80665, 6.371e6),
                                                  (4.0, 0.01, 1000.0)])
    def test_the_bound_is_sharp_for_a_radial_start_without_rotation(self, speed, g, radius):
        # Radial motion r(t) in 1/r gravity: r̈ = −GM/r², so d⁴r/dt⁴ = 2(GM)²/r⁵ + 6GM ṙ²/r⁴ —
        # exactly the bound at the start over a step of zero (ω = 0, on the ground).
        problem = sphere._Inputs((0.0, 0.0, 0.0), (0.0, 0.0, speed), 45.0, g, 0.0, radius).problem()
        bound = problem.jerk_rate_bound(problem.start("apex"), 0.0)
        gm = g * radius * radius
        assert bound == pytest.approx(2.0 * gm * gm / radius**5 + 6.0 * gm * speed * speed / radius**4, rel=1e-11)


class TestSphereFinalStep:
    """_Problem.final: the time and position exactly τ after a state (the apex search's
    finishing step when it is too long for a quadratic extrapolation): the time to
    rounding, the position against DOP853."""

    @pytest.mark.parametrize("start, velocity, lat, g, w, radius", [
        ((0.0, 0.0, 0.0), (0.0, 0.0, 50.0), 45.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 0.0), (0.0, 0.0, 3000.0), -45.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 0.0), (0.0, 7000.0, 1000.0), -30.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 0.5), (0.02, 0.0, 0.05), 30.0, 0.01, 0.0, 1000.0),  # √g₀ = 0.1: χ grows slower than t
        ((0.0, 0.0, 10.0), (20.0, 0.0, 30.0), 30.0, 1.0, 3e-3, 5e5),
    ])
    def test_time_and_position_tau_later(self, start, velocity, lat, g, w, radius):
        flight = ref.fly(list(start), list(velocity), lat, g, w, radius=radius)
        problem = sphere._Inputs(start, velocity, lat, g, w, radius).problem()
        for fraction in (0.3, 0.8):
            t = fraction * flight.landing.time
            st = problem.state(problem.chi_at(t), need=("height",))
            for step in (1e-5, 1e-3, 1e-2):
                tau = step * t
                t_end, r_end = problem.final(st, tau)
                assert abs(t_end - (t + tau)) <= 4 * np.finfo(float).eps * (t + tau)
                want = flight.position(t + tau)
                assert np.max(np.abs(np.array(r_end) - want)) <= 1e-12 * np.linalg.norm(want)


class TestSphereSitePrecision:
    """site() to the last bits of the mpmath Earth of tests/reference_sphere.py, on both sides
    of k/g = 10⁻² (two Newton steps from the series below, a safeguarded iteration above),
    for the Earth and for fast-spinning planets (k/g = 0.24 and 0.9)."""

    CASES = ([(lat, 9.80665, 7.292115e-5, 6.371e6) for lat in (10.0, 45.0, -60.0, 89.0, 0.0)]
             + [(lat, 3.7, 3e-3, 1e5) for lat in (30.0, -70.0, 5.0)]
             + [(lat, 9.0, math.sqrt(kg * 9.0 / 1e6), 1e6) for kg in (0.0099, 0.0101) for lat in (20.0, -50.0)]
             + [(lat, 1.0, 3e-3, 1e5) for lat in (1.0, 40.0, -80.0)]
             # a small body (g = 0.01 m/s²) spinning fast, k/g = 0.5 and 0.05: k·g is tiny there
             + [(lat, 0.01, math.sqrt(k / 1000.0), 1000.0) for k in (0.005, 0.0005) for lat in (30.0, -60.0, 80.0)])

    @pytest.mark.parametrize("lat, g, w, radius", CASES)
    def test_g0_and_the_tilt(self, lat, g, w, radius):
        e = ref.earth(lat, g, w, radius)
        g0 = e.gm / radius**2
        for one in (sphere.site(lat, g, w, radius), sphere.site(np.array([lat, 45.0]), g, w, radius)):
            got_g0, got_eps = (float(np.ravel(v)[0]) for v in (one.g0_m_s2, one.tilt_rad))
            assert abs(got_g0 - g0) <= 4.5e-16 * g0
            assert abs(got_eps - e.eps) <= 1e-15 * abs(e.eps) + 1e-18


    @pytest.mark.parametrize("lat", [80.0, 70.0, -60.0])
    def test_a_site_where_the_spin_outweighs_gravity(self, lat):
        # k = ω²R = 2.025 > g = 1: the root g₀ lies above k, near k + g cos λ, not near g (the
        # series start g + kc²(…) falls below k here). Solved with mpmath from that side.
        with mpmath.workdps(40):
            lam, g, k = mpmath.radians(lat), mpmath.mpf(1), mpmath.mpf(4.5e-3) ** 2 * mpmath.mpf(1e5)
            psi, g0 = mpmath.findroot(lambda p, u: [g * mpmath.cos(lam) - (u - k) * mpmath.cos(p),
                                                     g * mpmath.sin(lam) - u * mpmath.sin(p)],
                                      (lam, k + g * mpmath.cos(lam)))
            g0, eps = float(g0), float(lam - psi)
        for one in (sphere.site(lat, 1.0, 4.5e-3, 1e5), sphere.site(np.array([lat, 0.0]), 1.0, 4.5e-3, 1e5)):
            got_g0, got_eps = (float(np.ravel(v)[0]) for v in (one.g0_m_s2, one.tilt_rad))
            assert abs(got_g0 - g0) <= 4.5e-16 * g0 and abs(got_eps - eps) <= 3e-15 * abs(eps)


class TestSphereLongArrays:
    """An array of times whose rotation angles ωt run past 1 rad (and Kepler's z = αχ² past 1)
    takes the closed forms for the large ones and the series for the others: each element is
    the scalar call's value and the DOP853 flight's."""

    def test_times_on_both_sides_of_one_radian(self):
        r0, v0, lat, g, w, radius = (0.0, 0.0, 5.0), (20.0, -10.0, 200.0), 30.0, 1.0, 3e-3, 1e5
        flight = ref.fly(list(r0), list(v0), lat, g, w, radius=radius)
        times = np.array([0.02, 3.0, 60.0, 200.0, 320.0, 340.0, 0.999 * flight.landing.time])
        assert w * times[0] < 1e-4 and w * times[-1] > 1.3
        r, v = sphere.state_at(times, r0, v0, lat, g, w, radius)
        for i, t in enumerate(times):
            want = flight.position(t)
            one_r, one_v = sphere.state_at(float(t), r0, v0, lat, g, w, radius)
            got = np.array([r[j][i] for j in range(3)])
            assert np.all(np.abs(got - np.array(one_r)) <= 1e-14 * np.abs(want))
            assert np.all(np.abs(np.array([v[j][i] for j in range(3)]) - np.array(one_v)) <= 1e-14 * np.linalg.norm(one_v))
            assert np.all(np.abs(got - want) <= 1e-11 * np.abs(want))


class TestSphereSeriesToRounding:
    """The rotation's θ-functions and Stumpff's C, S and H = ½ − C: series below 1 (as many
    terms as rounding needs), closed forms above, against mpmath at 50 digits, on the float
    path and inside an array (where the series branch is chosen element by element)."""

    @staticmethod
    def rotation_exact(theta):
        t = mpmath.mpf(theta)
        s, c = mpmath.sin(t), mpmath.cos(t)
        return [s, 1 - c, t - s, s - t * c, t * t / 2 + 1 - c - t * s]

    @staticmethod
    def stumpff_exact(z):
        z = mpmath.mpf(z)
        if z > 0:
            x = mpmath.sqrt(z)
            c, s = (1 - mpmath.cos(x)) / z, (x - mpmath.sin(x)) / x**3
        else:
            x = mpmath.sqrt(-z)
            c, s = (mpmath.cosh(x) - 1) / -z, (mpmath.sinh(x) - x) / x**3
        return [c, s, mpmath.mpf(1) / 2 - c]

    def test_rotation_functions(self):
        from rotframe.core._backend import ScalarMath

        tolerance = {"sin": 4e-16, "omc": 4e-16, "tms": 6e-16, "a2": 6e-16, "b2": 1.2e-15}
        with mpmath.workdps(50):
            for theta in [*np.geomspace(1e-8, 0.999, 80), -0.3, -1e-3, 1.0, 1.5, 3.0, 10.0]:
                want = self.rotation_exact(theta)
                for xp, value in ((ScalarMath, float(theta)), (np, np.array([theta, 1e-6])), (np, np.array([theta, 2.0]))):
                    rotation = sphere._Rotation(xp, value)
                    for name, exact in zip(("sin", "omc", "tms", "a2", "b2"), want):
                        got = float(np.ravel(getattr(rotation, name))[0])
                        assert abs((got - exact) / exact) <= tolerance[name], (name, theta)

    def test_stumpff_functions(self):
        from rotframe.core._backend import ScalarMath

        zs = [*np.geomspace(1e-10, 0.999, 50), *(-np.geomspace(1e-10, 0.999, 50)), 1.0, 2.0, 30.0, -2.0, -30.0]
        with mpmath.workdps(50):
            for z in zs:
                want = self.stumpff_exact(z)
                for xp, value in ((ScalarMath, float(z)), (np, np.array([z, 1e-6])), (np, np.array([z, 3.0]))):
                    got = sphere._stumpff(xp, value)
                    for i, exact in enumerate(want):
                        assert abs((float(np.ravel(got[i])[0]) - exact) / exact) <= 2.5e-15, (i, z)


class TestSphereSiteRefusals:
    @pytest.mark.parametrize("args, name, value, accepted", [
        ((45.0, 0.0), "g_m_s2", 0.0, "a finite number > 0"),
        ((45.0, -9.8), "g_m_s2", -9.8, "a finite number > 0"),
        ((45.0, math.inf), "g_m_s2", math.inf, "finite"),
        ((45.0, 9.8, math.nan), "omega_rad_s", math.nan, "finite"),
        ((45.0, 9.8, 7e-5, 0.0), "radius_m", 0.0, "a finite number > 0"),
        ((45.0, 9.8, 7e-5, math.inf), "radius_m", math.inf, "finite"),
    ])
    def test_each_refusal_names_its_option_and_value(self, args, name, value, accepted):
        for call in (lambda: sphere.site(*args), lambda: sphere.landing((0.0, 0.0, 1.0), (0.0, 0.0, 0.0), *args)):
            with pytest.raises(InvalidInput) as info:
                call()
            error = info.value
            assert error.parameter == name and accepted in error.accepted
            assert (math.isnan(error.value) if math.isnan(value) else error.value == value)

    @pytest.mark.parametrize("lat", [90.0, -90.0])
    def test_at_the_pole_a_rotation_past_break_up_is_refused(self, lat):
        # ω²R = 4.5 > g = g₀ = 3.7 at the pole itself (float path: g₀ = g there, no solve).
        for call in (lambda: sphere.site(lat, 3.7, 3e-3, 5e5),
                     lambda: sphere.landing((0.0, 0.0, 10.0), (0.0, 0.0, 0.0), lat, 3.7, 3e-3, 5e5)):
            with pytest.raises(InvalidInput) as info:
                call()
            assert info.value.parameters == ("omega_rad_s", "radius_m", "g_m_s2", "lat_deg")
            assert info.value.value == (3e-3, 5e5, 3.7, lat)
            assert info.value.accepted == "such that ω²R < g₀ = GM/R² (else nothing stays on the ground)"
            assert info.value.index is None  # a single case has no index

    def test_in_an_array_of_sites_the_first_too_fast_one_is_named(self):
        # the pole (k = 4.5 > g₀ = 3.7) refused, the equator (g₀ = g + k) fine
        with pytest.raises(InvalidInput) as info:
            sphere.site(np.array([0.0, 90.0, 90.0]), 3.7, 3e-3, 5e5)
        assert info.value.index == (1,) and info.value.value == (3e-3, 5e5, 3.7, 90.0)

    def test_a_planet_smaller_than_a_metre_is_a_planet(self):
        e = ref.earth(45.0, 9.8, 7e-5, 0.5)
        assert sphere.site(45.0, 9.8, 7e-5, 0.5).gm_m3_s2 == pytest.approx(e.gm, rel=1e-14)


class TestSphereLongFlights:
    """Fast shots flying for a quarter of an hour (7 km/s sideways, 1 km/s up): the landing to
    5e-12 of the DOP853 flight — the height's second derivative ζ'' steers the search's steps
    over such flights, and a wrong ζ'' leaves its trace in the eleventh digit."""

    @pytest.mark.parametrize("start, velocity, lat", [
        ((0.0, 0.0, 10.0), (0.0, 7000.0, 1000.0), 90.0),
        ((0.0, 0.0, 10.0), (0.0, 7000.0, 1000.0), -40.0),
        ((0.0, 0.0, 0.0), (5000.0, 3000.0, 2000.0), 20.0),
    ])
    def test_the_landing(self, start, velocity, lat):
        flight = ref.fly(list(start), list(velocity), lat, 9.80665, 7.292115e-5)
        for down in (sphere.landing(start, velocity, lat),
                     sphere.landing(start, tuple(np.array([v, 0.5 * v]) for v in velocity), lat)):
            t, r = float(np.ravel(down.time_s)[0]), np.array([float(np.ravel(v)[0]) for v in down.position_m])
            assert t == pytest.approx(flight.landing.time, rel=5e-12)
            assert np.max(np.abs(r - flight.landing.position)) <= 5e-12 * np.linalg.norm(flight.landing.position)


class TestSphereChunkedResults:
    def test_a_chunked_array_gives_the_small_arrays_results_and_types(self):
        z = np.linspace(1.0, 100.0, 40000)  # 2 × 16384 < 40000: solved in three chunks
        big = sphere.landing((0.0, 0.0, z), (1.0, 0.0, 0.0), 45.0)
        small = sphere.landing((0.0, 0.0, z[[0, 20000, 39999]]), (1.0, 0.0, 0.0), 45.0)
        assert big.status.dtype == small.status.dtype and big.status.dtype.kind == "i"
        assert np.all(big.status == sphere.LANDED)
        assert np.array_equal(big.time_s[[0, 20000, 39999]], small.time_s)
        for i in range(3):
            assert np.array_equal(big.position_m[i][[0, 20000, 39999]], small.position_m[i])


class TestSphereNearlyCircularShots:
    """A horizontal shot a hair below the circular speed, from 10 m: its orbit's periapsis is
    well inside the planet (e ≈ 1 − v²/g₀r), yet it drops its 10 m only slowly. It lands: the
    shortcut that declares an orbit whose periapsis clears the ground "never lands" must not
    fire (its periapsis h²/(GM(1 + e)) is within e² of the start's radius)."""

    @pytest.mark.parametrize("speed", [7880.0, 7895.0, 7899.0])
    def test_it_lands_when_the_flight_says_so(self, speed):
        flight = ref.fly([0.0, 0.0, 10.0], [speed, 0.0, 0.0], 30.0, 9.80665, 0.0, t_max=2000.0)
        for down in (sphere.landing((0.0, 0.0, 10.0), (speed, 0.0, 0.0), 30.0, 9.80665, 0.0),
                     sphere.landing((0.0, 0.0, 10.0), (np.array([speed, 100.0]), 0.0, 0.0), 30.0, 9.80665, 0.0)):
            assert int(np.ravel(down.status)[0]) == sphere.LANDED
            assert float(np.ravel(down.time_s)[0]) == pytest.approx(flight.landing.time, rel=1e-12)

    def test_a_shot_a_hair_above_it_never_lands(self):
        # 7 920 m/s > √(g₀ r): the orbit's periapsis is the start itself, 10 m up.
        down = sphere.landing((0.0, 0.0, 10.0), (7920.0, 0.0, 0.0), 30.0, 9.80665, 0.0)
        assert down.status == sphere.NEVER and math.isnan(down.time_s)


class TestSphereGroundSheets:
    """Where the ground is, on a planet spinning near break-up (R = 500 km, ω = 3e-3 rad/s,
    k = ω²R = 4.5 m/s²). The level surface through the site F has two sheets: on a planet
    with Φ_F below the potential at the saddle radius r_s = (GM/ω²)^(1/3) (closed: here at
    30°, g = 1 m/s²) the ground inside r_s and another sheet outside it; above it (open: at
    ±60°, g = 2 m/s², k/g₀ = 0.81) one sheet each side of the equator plane, F's the
    ground. Landings anywhere on F's sheet (a hop, 300 km flights whichever way, one that
    lands 300 km above F's horizon, the south as the north) are the DOP853 flight's to
    1e-11, for floats and arrays (kills `accept` 15, 17, 19, 20, 21, 33); a shot that first
    meets the outer sheet beyond r_s has not landed (NOT_GUARANTEED, kills 30, 32)."""

    OPEN = [(60.0, (-0.412, -1.121, 1.074)), (60.0, (389.524, -1104.586, 700.948)),
            (60.0, (-1686.995, -269.826, 430.867)), (60.0, (88.501, 15.109, 1218.479)),
            (-60.0, (1311.75, -919.32, 706.091)), (-60.0, (-184.346, -286.981, 1098.0))]

    @pytest.mark.parametrize("lat, velocity", OPEN)
    def test_a_landing_anywhere_on_the_sites_sheet(self, lat, velocity):
        problem = sphere._Inputs((0.0, 0.0, 0.0), velocity, lat, 2.0, 3e-3, 5e5).problem()
        assert not problem.phi_f < problem.phi_saddle  # open: the ground does not reach the equator plane
        flight = ref.fly([0.0, 0.0, 0.0], list(velocity), lat, 2.0, 3e-3, radius=5e5)
        want_t, want_r = flight.landing.time, flight.landing.position
        pair = tuple(np.array([v, 0.5 * v]) for v in velocity)
        for down in (sphere.landing((0.0, 0.0, 0.0), velocity, lat, 2.0, 3e-3, 5e5),
                     sphere.landing((0.0, 0.0, 0.0), pair, lat, 2.0, 3e-3, 5e5)):
            assert int(np.ravel(down.status)[0]) == sphere.LANDED
            assert float(np.ravel(down.time_s)[0]) == pytest.approx(want_t, rel=1e-11)
            r = np.array([float(np.ravel(v)[0]) for v in down.position_m])
            assert np.max(np.abs(r - want_r)) <= 1e-11 * np.linalg.norm(want_r) + 1e-15

    @pytest.mark.parametrize("vz", [500.0, 800.0])
    def test_a_shot_that_meets_the_outer_sheet_first_has_not_landed(self, vz):
        flight = ref.fly([0.0, 0.0, 0.0], [0.0, 0.0, vz], 30.0, 1.0, 3e-3, radius=5e5)
        e = flight.earth
        saddle = (e.gm / e.omega ** 2) ** (1.0 / 3.0)
        # the flight's first zero of the level height lies beyond the saddle radius: not the ground
        assert np.linalg.norm(e.r_c + flight.landing.position) > 1.05 * saddle
        one = sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, vz), 30.0, 1.0, 3e-3, 5e5)
        assert one.status == sphere.NOT_GUARANTEED and math.isnan(one.time_s)
        both = sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, np.array([vz, 10.0])), 30.0, 1.0, 3e-3, 5e5)
        assert list(both.status) == [sphere.NOT_GUARANTEED, sphere.LANDED] and math.isnan(both.time_s[0])


class TestSphereRecedingEscapeThatLands:
    """The search's shortcut "an unbound orbit moving away from the centre, once every point
    at its distance is above the ground, never lands" must not fire while the ground is still
    within reach: a shot at 11.3 km/s (unbound) from 1 m up, aimed toward the equator and
    below the horizon by half the plumb line's tilt ε, moves away from the centre (ṙ > 0) yet
    meets the ground 0.11 s later, where the level surface has risen toward the bulge. The
    DOP853 flight's landing, in both hemispheres and for arrays (kills `never` 14, 16, 17,
    18: the potential bound at that distance made too high, its centrifugal part dropped)."""

    @pytest.mark.parametrize("lat", [45.0, -45.0, 20.0])
    def test_it_lands_while_receding(self, lat):
        e = ref.earth(lat, 9.80665, 7.292115e-5, 6.371e6)
        speed = 11300.0
        velocity = (math.copysign(speed, lat), 0.0, -0.5 * speed * abs(e.eps))  # toward the equator
        problem = sphere._Inputs((0.0, 0.0, 1.0), velocity, lat, 9.80665, 7.292115e-5, 6.371e6).problem()
        assert problem.energy > 0 and problem.sigma > 0  # unbound, receding from the centre
        flight = ref.fly([0.0, 0.0, 1.0], list(velocity), lat, 9.80665, 7.292115e-5)
        pair = tuple(np.array([v, v]) for v in velocity[:2]) + (np.array([velocity[2], 0.0]),)
        for down in (sphere.landing((0.0, 0.0, 1.0), velocity, lat), sphere.landing((0.0, 0.0, 1.0), pair, lat)):
            assert int(np.ravel(down.status)[0]) == sphere.LANDED
            assert float(np.ravel(down.time_s)[0]) == pytest.approx(flight.landing.time, rel=1e-12, abs=0)
            r = np.array([float(np.ravel(v)[0]) for v in down.position_m])
            assert np.max(np.abs(r - flight.landing.position)) <= 1e-11 * np.linalg.norm(flight.landing.position)


class TestSphereApexLanesFinishingApart:
    """Apexes of three shots on the planet near break-up (open ground, ±60°, mirror images) in one array:
    the two slower ones at the DOP853 flight's apex, the fastest lands (113 s) before its
    vertical velocity turns, so it has none (NEVER) — lane by lane what each shot gives alone,
    while the lanes already finished take steps of zero (kills `advance_29`: a step of zero
    taken as an overshoot, pulled back by 0/0)."""

    @pytest.mark.parametrize("lat", [60.0, -60.0])
    def test_each_lane_as_alone(self, lat):
        base = np.array((math.copysign(389.524, lat), -1104.586, 700.948))  # the south's mirror image
        factors = np.array([1.0, 0.5, 2.0])
        together = sphere.apex((0.0, 0.0, 0.0), tuple(base[i] * factors for i in range(3)), lat, 2.0, 3e-3, 5e5)
        for k, factor in enumerate(factors):
            velocity = tuple(float(v) for v in factor * base)
            flight = ref.fly([0.0, 0.0, 0.0], list(velocity), lat, 2.0, 3e-3, radius=5e5)
            alone = sphere.apex((0.0, 0.0, 0.0), velocity, lat, 2.0, 3e-3, 5e5)
            for status, t in ((alone.status, alone.time_s), (together.status[k], together.time_s[k])):
                if flight.apex is None:  # lands first
                    assert status == sphere.NEVER and math.isnan(t)
                else:
                    assert status == sphere.FOUND and t == pytest.approx(flight.apex.time, rel=1e-12)
        assert together.status[2] == sphere.NEVER  # the 2× shot has no apex above the ground


class TestSphereApexBeyondTheSaddle:
    """Shots whose level height ζ first returns to zero before their vertical velocity turns
    (the DOP853 flight: no top before its first zero of ζ): twice the escape speed up from the
    equator, and 1 km/s up on the planet near break-up (closed at 30°): no apex (NEVER, "the
    ground comes first"), for floats and arrays. Their searches end with steps far below χ's
    own size, where the pull-back must still beat χ's rounding (kills `advance_38`: the margin
    made 1e-9 − 8 EPS |χ|/Δχ, which turns negative there and never pulls back enough)."""

    @pytest.mark.parametrize("vz, lat, g, w, radius", [
        (21600.0, 0.0, 9.80665, 7.292115e-5, 6.371e6),
        (1000.0, 30.0, 1.0, 3e-3, 5e5),
    ])
    def test_no_top_before_the_level_height_returns_to_zero(self, vz, lat, g, w, radius):
        flight = ref.fly([0.0, 0.0, 0.0], [0.0, 0.0, vz], lat, g, w, radius=radius, t_max=3e5)
        assert flight.landing is not None and flight.apex is None
        one = sphere.apex((0.0, 0.0, 0.0), (0.0, 0.0, vz), lat, g, w, radius)
        assert one.status == sphere.NEVER and math.isnan(one.time_s)
        many = sphere.apex((0.0, 0.0, 0.0), (0.0, 0.0, np.array([0.5 * vz, vz])), lat, g, w, radius)
        assert many.status[1] == sphere.NEVER and math.isnan(many.time_s[1])


class TestSphereOutsideOkArrays:
    """``outside_ok=True``: starts below the level ground become the status OUTSIDE (values NaN,
    three of them for the position, floats like the others, the status as compact as every
    other status array), the others are solved as without it — also when none is outside —, and
    a start not moving up still has no apex, named by its index in the caller's 2-D shape
    (kills `_solve_part` 20, 39, 41–46, 54, 62, 65)."""

    def test_all_above_the_ground_is_solved_as_without_it(self):
        z, vz = np.array([10.0, 0.0, 3.0]), np.array([5.0, 2.0, 0.5])
        for solve in (sphere.landing, sphere.apex):
            plain = solve((0.0, 0.0, z), (1.0, 0.0, vz), 45.0)
            ok = solve((0.0, 0.0, z), (1.0, 0.0, vz), 45.0, outside_ok=True)
            assert ok.status.dtype == plain.status.dtype == np.int8
            assert np.array_equal(ok.status, plain.status) and np.array_equal(ok.time_s, plain.time_s)
            for i in range(3):
                assert np.array_equal(ok.position_m[i], plain.position_m[i])
            flight = ref.fly([0.0, 0.0, 10.0], [1.0, 0.0, 5.0], 45.0, 9.80665, 7.292115e-5)
            want = flight.landing.time if solve is sphere.landing else flight.apex.time
            assert ok.time_s[0] == pytest.approx(want, rel=1e-10, abs=0)

    def test_outside_starts_are_nan_floats_and_a_compact_status(self):
        for solve in (sphere.landing, sphere.apex):
            mixed = solve((0.0, 0.0, np.array([10.0, -5.0, 2.0])), (1.0, 0.0, 5.0), 45.0, outside_ok=True)
            assert list(mixed.status) == [sphere.FOUND, sphere.OUTSIDE, sphere.FOUND]
            assert mixed.status.dtype == np.int8
            assert len(mixed.position_m) == 3
            for p in (mixed.time_s, *mixed.position_m):
                assert p.dtype == np.float64 and math.isnan(p[1]) and not math.isnan(p[0])
            one = solve((0.0, 0.0, -5.0), (1.0, 0.0, 5.0), 45.0, outside_ok=True)
            assert one.status == sphere.OUTSIDE and math.isnan(one.time_s)
            assert len(one.position_m) == 3 and all(math.isnan(v) for v in one.position_m)

    def test_a_start_not_moving_up_is_named_in_the_callers_shape(self):
        with pytest.raises(InvalidInput) as info:
            sphere.apex((0.0, 0.0, 10.0), (1.0, 0.0, np.array([[5.0, 0.5], [-1.0, 2.0]])), 45.0, outside_ok=True)
        assert info.value.parameter == "velocity_m_s" and info.value.value == -1.0 and info.value.index == (1, 0)


class TestSphereSlowStartsNearTheGround:
    """A start on the ground moving up at half a metre a second, and one half a metre above it,
    alone and side by side in an array (where the array's shortcut "every start is above the
    ground" does not apply): each lands where its DOP853 flight lands (kills `_start_ok` 9, 15:
    heights up to 1 m or upward speeds up to 1 m/s taken for starts on or into the ground)."""

    def test_they_land(self):
        starts = [((0.0, 0.0, 0.0), (0.3, 0.0, 0.5)), ((0.0, 0.0, 0.5), (0.3, 0.0, 0.0))]
        together = sphere.landing((0.0, 0.0, np.array([0.0, 0.5])), (0.3, 0.0, np.array([0.5, 0.0])), 45.0)
        for k, (r0, v0) in enumerate(starts):
            flight = ref.fly(list(r0), list(v0), 45.0, 9.80665, 7.292115e-5)
            alone = sphere.landing(r0, v0, 45.0)
            for status, t in ((alone.status, alone.time_s), (together.status[k], together.time_s[k])):
                assert status == sphere.LANDED
                assert t == pytest.approx(flight.landing.time, rel=1e-12, abs=0)


class TestSphereEscapes:
    """Shots above the escape speed √(2GM/R) = 11.18 km/s straight up, on the Earth without
    rotation and from its pole: they never come back (NEVER, at once, not after 2 000 steps of
    a search that cannot end), for floats and arrays. Without rotation there is no saddle
    radius (r_s = ∞): only the bound on Φ at the body's distance can decide it (kills `never`
    15, 19, 20, 25, 30: that bound made useless, or divided by ω = 0), and a shot barely
    above the escape speed is unbound too."""

    @pytest.mark.parametrize("speed, lat, w", [(12000.0, 0.0, 0.0), (12000.0, 45.0, 0.0), (11500.0, 90.0, 7.292115e-5)])
    def test_they_never_land(self, speed, lat, w):
        e = ref.earth(lat, 9.80665, w, 6.371e6)
        assert speed > math.sqrt(2.0 * e.gm / 6.371e6)
        one = sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, speed), lat, 9.80665, w)
        assert one.status == sphere.NEVER and math.isnan(one.time_s)
        both = sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, np.array([speed, 50.0])), lat, 9.80665, w)
        assert list(both.status) == [sphere.NEVER, sphere.LANDED]

    def test_a_shot_a_hair_above_the_escape_speed_never_lands(self):
        # 3e-5 m/s above √(2gR) at a pole without rotation (GM = gR² there): an orbital energy of
        # 0.34 J/kg, unbound; it recedes for ever (kills `never_37`: unbound only from 1 J/kg).
        speed = math.sqrt(2.0 * 9.80665 * 6.371e6) + 3e-5
        for vz in (speed, np.array([speed])):
            down = sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, vz), 90.0, 9.80665, 0.0)
            assert int(np.ravel(down.status)[0]) == sphere.NEVER


class TestSphereBroadcastSites:
    """Site arrays broadcast against each other and against the start as NumPy does: a 2-D
    array of latitudes, and a row of three latitudes against a 2 × 3 array of heights, give
    each case what it gives alone, in the broadcast shape (kills `_Inputs.__init__` 51, 52, 53,
    55: latitudes left unflattened beside flattened starts)."""

    def test_latitudes_in_two_dimensions(self):
        lat = np.array([[45.0, -30.0], [0.0, 80.0]])
        down = sphere.landing((0.0, 0.0, 10.0), (1.0, 2.0, 3.0), lat)
        assert down.time_s.shape == (2, 2)
        for idx in np.ndindex(2, 2):
            alone = sphere.landing((0.0, 0.0, 10.0), (1.0, 2.0, 3.0), float(lat[idx]))
            assert down.time_s[idx] == pytest.approx(alone.time_s, rel=1e-14, abs=0)
        flight = ref.fly([0.0, 0.0, 10.0], [1.0, 2.0, 3.0], -30.0, 9.80665, 7.292115e-5)
        assert down.time_s[0, 1] == pytest.approx(flight.landing.time, rel=1e-12, abs=0)

    def test_a_row_of_latitudes_against_a_grid_of_heights(self):
        z = np.array([[10.0, 20.0, 30.0], [5.0, 6.0, 7.0]])
        lat = np.array([45.0, -30.0, 0.0])
        down = sphere.landing((0.0, 0.0, z), (1.0, 2.0, 3.0), lat)
        assert down.time_s.shape == (2, 3) and down.position_m[1].shape == (2, 3)
        for i, j in np.ndindex(2, 3):
            alone = sphere.landing((0.0, 0.0, float(z[i, j])), (1.0, 2.0, 3.0), float(lat[j]))
            assert down.time_s[i, j] == pytest.approx(alone.time_s, rel=1e-14, abs=0)
            assert down.position_m[1][i, j] == pytest.approx(alone.position_m[1], rel=1e-13, abs=1e-15)


class TestSphereRotationRefusedInAnArray:
    """A landing asked for an array of sites, one of them spinning past break-up (the pole, where
    k = ω²R = 4.5 m/s² exceeds g₀ = g = 3.7 m/s²): the refusal names that case's index in the
    caller's shape, also when the array is solved in one piece (kills `_Inputs.problem_40`:
    the index shifted by one)."""

    def test_the_first_too_fast_site_is_named(self):
        with pytest.raises(InvalidInput) as info:
            sphere.landing((0.0, 0.0, 10.0), (0.0, 0.0, 0.0), np.array([0.0, 90.0, 90.0]), 3.7, 3e-3, 5e5)
        assert info.value.parameters == ("omega_rad_s", "radius_m", "g_m_s2", "lat_deg")
        assert info.value.index == (1,) and info.value.value == (3e-3, 5e5, 3.7, 90.0)
        with pytest.raises(InvalidInput) as info:
            sphere.apex((0.0, 0.0, 10.0), (0.0, 0.0, 1.0), np.array([[0.0, 10.0], [90.0, 0.0]]), 3.7, 3e-3, 5e5)
        assert info.value.index == (1, 0)


class TestSphereLongOrbitAndFastApex:
    """A 10.8 km/s shot straight up from the equator comes down 28 hours later (apogee near
    47 000 km, inside the outer sheet of the level surface), and the quarter-hour shot from
    the pole tops out after 104 s: the landing to 1e-10 (time) and 1e-9 (position) of the
    DOP853 flight over those 28 hours (they agree to 5e-12 and 3e-11), the apex to 1e-12
    (they agree to 4e-16). The radial speed d̂·v enters ζ'' and the apex's jerk (kills
    `_derivatives` 162, 174: a wrong sign, or r_z for r_y, in it)."""

    def test_the_28_hour_orbit_lands_where_it_flies(self):
        flight = ref.fly([0.0, 0.0, 0.0], [0.0, 0.0, 10800.0], 0.0, 9.80665, 7.292115e-5)
        for down in (sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, 10800.0), 0.0),
                     sphere.landing((0.0, 0.0, 0.0), (0.0, 0.0, np.array([10800.0, 10.0])), 0.0)):
            assert float(np.ravel(down.time_s)[0]) == pytest.approx(flight.landing.time, rel=1e-10, abs=0)
            r = np.array([float(np.ravel(v)[0]) for v in down.position_m])
            assert np.max(np.abs(r - flight.landing.position)) <= 1e-9 * np.linalg.norm(flight.landing.position)

    def test_the_fast_shots_apex(self):
        flight = ref.fly([0.0, 0.0, 10.0], [0.0, 7000.0, 1000.0], 90.0, 9.80665, 7.292115e-5)
        for top in (sphere.apex((0.0, 0.0, 10.0), (0.0, 7000.0, 1000.0), 90.0),
                    sphere.apex((0.0, 0.0, 10.0), (0.0, np.array([7000.0, 10.0]), 1000.0), 90.0)):
            assert float(np.ravel(top.time_s)[0]) == pytest.approx(flight.apex.time, rel=1e-12, abs=0)


class TestSphereSteepFastThrows:
    """Steep throws at 5–7.9 km/s, with and without rotation: their Kepler orbits' periapses lie
    deep inside the planet, so the shortcut "the periapsis clears the ground: it never lands"
    must not fire, and each lands where its DOP853 flight lands (to 1e-11; they agree to 3e-12).
    The periapsis h²/(GM(1 + e)) needs h² = ρ₀²|v|² − (d·v)², which only a steep throw makes
    differ from ρ₀²|v|² (kills `_derive_398`, `h²` with + (d·v)², and its kin in the
    eccentricity if the re-check says so)."""

    @pytest.mark.parametrize("speed, elevation, w", [(7000.0, 45.0, 7.292115e-5), (7800.0, 20.0, 7.292115e-5),
                                                     (7880.0, 20.0, 0.0), (5000.0, 45.0, 0.0)])
    def test_it_lands(self, speed, elevation, w):
        el = math.radians(elevation)
        velocity = (0.0, speed * math.cos(el), speed * math.sin(el))
        flight = ref.fly([0.0, 0.0, 10.0], list(velocity), 30.0, 9.80665, w)
        pair = (0.0, np.array([velocity[1], 10.0]), np.array([velocity[2], 10.0]))
        for down in (sphere.landing((0.0, 0.0, 10.0), velocity, 30.0, 9.80665, w),
                     sphere.landing((0.0, 0.0, 10.0), pair, 30.0, 9.80665, w)):
            assert int(np.ravel(down.status)[0]) == sphere.LANDED
            assert float(np.ravel(down.time_s)[0]) == pytest.approx(flight.landing.time, rel=1e-11, abs=0)
            r = np.array([float(np.ravel(v)[0]) for v in down.position_m])
            assert np.max(np.abs(r - flight.landing.position)) <= 1e-10 * np.linalg.norm(flight.landing.position)

    def test_a_grazing_shot_below_orbital_speed_lands_after_most_of_an_orbit(self):
        # 7.8 km/s, 1° up, on the turning Earth: 88 minutes of flight (DOP853 agrees to 3e-11);
        # its periapsis h²/(GM(1 + e)) needs the eccentricity √(1 + 2Eh²/(GM)²) (kills
        # `_derive` 411, 414, 415: 2Eh²·(GM)², 3Eh², 2Eh²/1 there).
        el = math.radians(1.0)
        velocity = (0.0, 7800.0 * math.cos(el), 7800.0 * math.sin(el))
        flight = ref.fly([0.0, 0.0, 10.0], list(velocity), 30.0, 9.80665, 7.292115e-5, t_max=8000.0)
        for down in (sphere.landing((0.0, 0.0, 10.0), velocity, 30.0),
                     sphere.landing((0.0, 0.0, 10.0), (0.0, np.array([velocity[1], 10.0]), velocity[2]), 30.0)):
            assert int(np.ravel(down.status)[0]) == sphere.LANDED
            assert float(np.ravel(down.time_s)[0]) == pytest.approx(flight.landing.time, rel=1e-9, abs=0)


class TestSphereOrbitAboveTheEquator:
    """7.95 km/s due east from 10 m above the equator of the turning Earth: 8.4 km/s in the
    inertial frame, above the circular speed, so the orbit's periapsis is the start itself and,
    in the equator plane, the ground (a circle there) is never reached — DOP853 flies it for
    20 000 s without a landing. The periapsis shortcut says so at once: NEVER, floats and arrays
    (kills `_derive_447`: the potential at the periapsis lowered by ω²p², which hides that)."""

    def test_it_never_lands(self):
        flight = ref.fly([0.0, 0.0, 10.0], [0.0, 7950.0, 0.0], 0.0, 9.80665, 7.292115e-5, t_max=20000.0)
        assert flight.landing is None
        one = sphere.landing((0.0, 0.0, 10.0), (0.0, 7950.0, 0.0), 0.0)
        assert one.status == sphere.NEVER and math.isnan(one.time_s)
        both = sphere.landing((0.0, 0.0, 10.0), (0.0, np.array([7950.0, 10.0]), 0.0), 0.0)
        assert list(both.status) == [sphere.NEVER, sphere.LANDED]


# ── the bounds over a step (_Problem._step_bounds, _Problem.height_third_bound) ──────────


def exact_fields(e, r, v):
    """At (r, v) in the local frame of the reference Earth ``e``, from the equation of motion
    a = −∇Φ − 2ω⃗ × v (Φ = −GM/|d| − ½ω²|n̂ × d|², d = R⃗c + r): |d|, |∇Φ|, ‖Hess Φ‖ (the
    spectral norm), |a| and ζ''' = d³[(Φ − Φ_F)/g]/dt³ = (D³Φ[v, v, v] + 3 aᵀHv + ∇Φ·ȧ)/g,
    ȧ = −Hv − 2ω⃗ × a (the centrifugal potential is quadratic: D³Φ is gravity's alone,
    GM[15(d·v)³/|d|⁷ − 9|v|²(d·v)/|d|⁵])."""
    w = e.omega * e.n_hat
    d = e.r_c + r
    dn = np.linalg.norm(d)
    gm = e.gm
    grad = -(ref.gravity_difference(e, r) - np.cross(w, np.cross(w, r)) - np.array([0.0, 0.0, e.g]))
    hess = gm * (np.eye(3) / dn**3 - 3.0 * np.outer(d, d) / dn**5) - e.omega**2 * (np.eye(3) - np.outer(e.n_hat, e.n_hat))
    a = -grad - 2.0 * np.cross(w, v)
    adot = -hess @ v - 2.0 * np.cross(w, a)
    dv = d @ v
    third = gm * (15.0 * dv**3 / dn**7 - 9.0 * (v @ v) * dv / dn**5)
    zeta3 = (third + 3.0 * a @ (hess @ v) + grad @ adot) / e.g
    return dn, np.linalg.norm(grad), np.linalg.norm(hess, 2), np.linalg.norm(a), abs(zeta3)


class TestSphereStepBounds:
    """The landing and apex searches step with bounds that must hold over the whole step
    [t, t + τ] while the body is above the ground (_Problem._step_bounds: the speed V, the
    distance to the centre |d| ≥ r_lo, |∇Φ| ≤ G, ‖Hess Φ‖ ≤ h, |a| ≤ A; and
    height_third_bound: |ζ'''| ≤ B). Checked along DOP853 flights, 41 points of each step,
    for the steps the landing search takes and for a grid of states and steps (τ = 0, tiny,
    long): a body falling toward the centre (|∇Φ| grows by up to hVτ), shots west and east
    along the equator of a planet spinning near break-up (|a| = |∇Φ| + 2ω|v| west, and ‖Hess
    Φ‖ = 2GM/|d|³ + ω² in the equator plane), a quarter-hour shot, a slow radial shot on a
    small planet (V < 1 m/s). And where the bounds are sharp (τ = 0): on the equator, with the
    velocity due west along the ground, every one is the true value; for a radial start
    without rotation B is |ζ'''| exactly."""

    FLIGHTS = [  # start, velocity, latitude, g, ω, R
        ((0.0, 0.0, 1000.0), (0.0, 0.0, 0.0), 45.0, 9.80665, 7.292115e-5, 6.371e6),  # falls toward the centre
        ((0.0, 0.0, 10.0), (0.0, -30.0, 0.0), 0.0, 1.0, 3e-3, 5e5),  # west along the equator, k/g₀ = 0.82
        ((0.0, 0.0, 10.0), (0.0, 30.0, 2.0), 0.0, 1.0, 3e-3, 5e5),  # east
        ((0.0, 0.0, 10.0), (20.0, 0.0, 30.0), 30.0, 1.0, 3e-3, 5e5),  # south at 30°, near break-up
        ((0.0, 0.0, 0.0), (3000.0, -2000.0, 1500.0), -30.0, 9.80665, 7.292115e-5, 6.371e6),  # 6 minutes
        ((0.0, 0.0, 0.0), (0.0, 0.0, 0.05), 30.0, 0.01, 0.0, 1000.0),  # V < 1 m/s, radial, no rotation
    ]

    @staticmethod
    def worst_over(flight, t, tau):
        """The extremes over [t, t + τ] (cut at the landing) of |v|, |d|, |∇Φ|, ‖H‖, |a|, |ζ'''|."""
        end = min(t + tau, flight.landing.time)
        worst = np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0])
        for s in np.linspace(t, end, 41) if end > t else [t]:
            v = flight.v0 - np.array([0.0, 0.0, flight.earth.g * s]) + flight.solution.sol(s)[3:]
            dn, grad, hess, acc, zeta3 = exact_fields(flight.earth, flight.position(s), v)
            worst = np.array([max(worst[0], np.linalg.norm(v)), min(worst[1], dn), max(worst[2], grad),
                              max(worst[3], hess), max(worst[4], acc), max(worst[5], zeta3)])
        return worst

    @staticmethod
    def assert_bounds(problem, st, tau, worst):
        speed, r_lo, grad, h, acc = problem._step_bounds(st, tau)
        third = problem.height_third_bound(st, tau)
        tol = 1e-10  # the DOP853 flight's own precision; the bounds' slack is far larger or exact
        assert worst[0] <= speed * (1 + tol)
        assert worst[1] >= r_lo * (1 - tol)
        assert worst[2] <= grad * (1 + tol)
        assert worst[3] <= h * (1 + tol)
        assert worst[4] <= acc * (1 + tol)
        assert worst[5] <= third * (1 + tol)

    @pytest.mark.parametrize("start, velocity, lat, g, w, radius", FLIGHTS)
    def test_they_hold_over_a_grid_of_states_and_steps(self, start, velocity, lat, g, w, radius):
        flight = ref.fly(list(start), list(velocity), lat, g, w, radius=radius)
        problem = sphere._Inputs(start, velocity, lat, g, w, radius).problem()
        landed = flight.landing.time
        for fraction in (0.0, 0.3, 0.7, 0.95):
            t = fraction * landed
            st = problem.start("landing") if t == 0 else problem.state(problem.chi_at(t), need=("height",))
            for tau in (0.0, 1e-6 * landed, 1e-2 * landed, 0.3 * landed, 2.0 * landed):
                self.assert_bounds(problem, st, tau, self.worst_over(flight, t, tau))

    @pytest.mark.parametrize("start, velocity, lat, g, w, radius", FLIGHTS)
    def test_they_hold_over_the_steps_the_landing_search_takes(self, monkeypatch, start, velocity, lat, g, w,
                                                                radius):
        calls = []
        original = sphere._Problem.height_third_bound

        def recording(self, st, tau):
            calls.append((st, float(tau)))
            return original(self, st, tau)

        monkeypatch.setattr(sphere._Problem, "height_third_bound", recording)
        down = sphere.landing(start, velocity, lat, g, w, radius)
        monkeypatch.undo()
        flight = ref.fly(list(start), list(velocity), lat, g, w, radius=radius)
        assert down.time_s == pytest.approx(flight.landing.time, rel=1e-11)
        problem = sphere._Inputs(start, velocity, lat, g, w, radius).problem()
        assert calls
        for st, tau in calls[:: max(1, len(calls) // 40)]:
            self.assert_bounds(problem, st, tau, self.worst_over(flight, float(st.t), tau))

    @pytest.mark.parametrize("speed, g, w, radius", [(30.0, 1.0, 3e-3, 5e5), (100.0, 9.80665, 7.292115e-5, 6.371e6),
                                                     (0.5, 0.01, 1e-3, 1000.0)])
    def test_on_the_equator_due_west_they_are_sharp(self, speed, g, w, radius):
        # At F on the equator (d̂ ⊥ n̂) with v due west: ∇Φ = g ẑ, −2ω⃗ × v = −2ωV ẑ (along −∇Φ:
        # |a| = g + 2ωV), and the radial direction, in the equator plane, is H's eigenvector of
        # eigenvalue −2GM/R³ − ω²: every bound at τ = 0 is the true value.
        e = ref.earth(0.0, g, w, radius)
        problem = sphere._Inputs((0.0, 0.0, 0.0), (0.0, -speed, 0.0), 0.0, g, w, radius).problem()
        got = problem._step_bounds(problem.start("landing"), 0.0)
        dn, grad, hess, acc, _ = exact_fields(e, np.zeros(3), np.array([0.0, -speed, 0.0]))
        assert acc == pytest.approx(g + 2.0 * w * speed, rel=1e-14)
        assert hess == pytest.approx(2.0 * e.gm / radius**3 + w * w, rel=1e-14)
        for bound, exact in zip(got, (speed, dn, grad, hess, acc)):
            assert bound == pytest.approx(exact, rel=1e-12)

    @pytest.mark.parametrize("start, velocity, lat, g, w, radius", FLIGHTS)
    def test_the_speed_bound_is_the_speed_on_reaching_the_ground(self, start, velocity, lat, g, w, radius):
        # Jacobi's integral ½|v|² + Φ is conserved in the turning frame, so |v|² = |v₀|² + 2g(ζ₀ − ζ):
        # largest, √(|v₀|² + 2gζ₀), where the body reaches the ground — V itself (kills `_derive_297`,
        # 3gζ₀ for 2gζ₀).
        flight = ref.fly(list(start), list(velocity), lat, g, w, radius=radius)
        problem = sphere._Inputs(start, velocity, lat, g, w, radius).problem()
        speed = problem._step_bounds(problem.start("landing"), 0.0)[0]
        assert speed == pytest.approx(np.linalg.norm(flight.landing.velocity), rel=1e-10)

    @pytest.mark.parametrize("speed, g, radius", [(3000.0, 9.80665, 6.371e6), (10.0, 9.80665, 6.371e6),
                                                  (4.0, 0.01, 1000.0), (0.05, 0.01, 1000.0)])
    def test_the_third_bound_is_sharp_for_a_radial_start_without_rotation(self, speed, g, radius):
        # Radial motion in 1/r gravity: Φ(r(t))''' = Φ'''ṙ³ + 3Φ''ṙr̈ + Φ'r⃛ with Φ' = GM/r²,
        # Φ'' = −2GM/r³, Φ''' = 6GM/r⁴, r̈ = −GM/r², r⃛ = 2GM ṙ/r³: ζ''' = (6GM ṙ³/r⁴ + 8(GM)²ṙ/r⁵)/g —
        # the bound at the start over a step of zero (ω = 0, on the ground).
        problem = sphere._Inputs((0.0, 0.0, 0.0), (0.0, 0.0, speed), 45.0, g, 0.0, radius).problem()
        bound = problem.height_third_bound(problem.start("landing"), 0.0)
        gm = g * radius * radius
        assert bound == pytest.approx((6.0 * gm * speed**3 / radius**4 + 8.0 * gm * gm * speed / radius**5) / g,
                                      rel=1e-11)


class TestSphereLandingsOnTheGround:
    """Where the search says the body lands, it is on the level ground: the reference's level
    height (Φ − Φ_F)/g of the landing point (tests/reference_sphere.py, the site at 40 digits)
    is zero within what the search resolves — its zero lies within 2 EPS·t of the time it
    gives, i.e. 2 EPS·t·|v| of height — for a 28-hour orbit, quarter-hour and 88-minute flights,
    a 300 km flight near break-up and a hop, floats and arrays (the landings lie within
    1e-9 m). The height's second derivative ζ'' steers the search's steps and its stop:
    mutants that spoil its |v|² or its radial term leave landings off the ground by far more
    (`_derivatives_195`: 2 mm after the orbit, 1.4 µm after 6 minutes; `_derivatives_223`:
    1.2 µm near break-up, 7 nm after 6 minutes)."""

    @pytest.mark.parametrize("start, velocity, lat, g, w, radius", [
        ((0.0, 0.0, 0.0), (0.0, 0.0, 10800.0), 0.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 10.0), (0.0, 7000.0, 1000.0), 90.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 10.0), (0.0, 7000.0, 1000.0), -40.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 0.0), (5000.0, 3000.0, 2000.0), 20.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 10.0), (0.0, 7798.812022219852, 136.12877021081138), 30.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 0.0), (3000.0, -2000.0, 1500.0), -30.0, 9.80665, 7.292115e-5, 6.371e6),
        ((0.0, 0.0, 10.0), (20.0, 0.0, 30.0), 30.0, 1.0, 3e-3, 5e5),
        ((0.0, 0.0, 0.0), (389.524, -1104.586, 700.948), 60.0, 2.0, 3e-3, 5e5),
    ])
    def test_the_landing_point_is_on_the_ground(self, start, velocity, lat, g, w, radius):
        e = ref.earth(lat, g, w, radius)
        pair = tuple(np.array([v, 0.5 * v]) for v in velocity)
        for down in (sphere.landing(start, velocity, lat, g, w, radius), sphere.landing(start, pair, lat, g, w, radius)):
            assert int(np.ravel(down.status)[0]) == sphere.LANDED
            t = float(np.ravel(down.time_s)[0])
            r = np.array([float(np.ravel(p)[0]) for p in down.position_m])
            _, v = sphere.state_at(t, start, velocity, lat, g, w, radius)
            resolved = 2.0 * np.finfo(float).eps * t * np.linalg.norm(v)
            assert abs(ref.level_height(e, r)) <= resolved + 1e-9


class TestSphereHeightsOfPoints:
    """sphere.height: the level height (Φ − Φ_F)/g of points in every direction — south, east,
    both at once, below F's horizon, 1 m to 1 000 km away — against the reference's
    (tests/reference_sphere.py: the site at 40 digits, the potential without cancellation), on
    the Earth, at its pole, and on a planet near break-up at its equator and at −60° (where
    the plumb line's tilt ε is large), floats and one array: to 1e-12 (kills `_Problem.height`
    7, 19, 21–23 and `_Problem._radial` 5, 8, 9, 17, 19: |r|², r̂·r or |n̂ × r|² short of a
    component or mixing two)."""

    POINTS = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (3.0, -4.0, 2.0), (1e5, 0.0, 0.0), (0.0, -1e5, 500.0),
              (-3e5, 2e5, -1e4), (1e6, 1e6, 1e6)]

    @pytest.mark.parametrize("lat, g, w, radius", [(45.0, 9.80665, 7.292115e-5, 6.371e6),
                                                   (90.0, 9.80665, 7.292115e-5, 6.371e6),
                                                   (0.0, 1.0, 3e-3, 5e5), (-60.0, 2.0, 3e-3, 5e5)])
    def test_heights_as_the_reference(self, lat, g, w, radius):
        e = ref.earth(lat, g, w, radius)
        many = sphere.height(tuple(np.array(c) for c in zip(*self.POINTS)), lat, g, w, radius)
        for point, in_array in zip(self.POINTS, many):
            want = ref.level_height(e, np.array(point))
            tol = 1e-12 * abs(want) + 1e-15 * np.linalg.norm(point)
            assert abs(sphere.height(point, lat, g, w, radius) - want) <= tol
            assert abs(in_array - want) <= tol


class TestSphereNonFiniteStarts:
    """A start that is not finite is refused, naming the option it came in (kills
    `_Inputs.__init___23`, the name dropped)."""

    @pytest.mark.parametrize("position, velocity, name", [
        ((math.nan, 0.0, 10.0), (0.0, 0.0, 1.0), "position_m"),
        ((0.0, 0.0, math.inf), (0.0, 0.0, 1.0), "position_m"),
        ((0.0, 0.0, 10.0), (0.0, math.nan, 1.0), "velocity_m_s"),
        ((0.0, 0.0, np.array([10.0, math.nan])), (0.0, 0.0, 1.0), "position_m"),
    ])
    def test_the_option_is_named(self, position, velocity, name):
        for solve in (sphere.landing, sphere.apex):
            with pytest.raises(InvalidInput) as info:
                solve(position, velocity, 45.0)
            assert info.value.parameter == name


class TestSphereOrbitDippingUnderTheEquator:
    """Due east from 10 m above the equator of the turning Earth, at the speed (from vis-viva,
    mpmath) whose Kepler orbit's periapsis, half an orbit on, lies 3 mm inside the ground (the
    equator's circle of radius R): it lands, 42 minutes later, where DOP853 lands it (steps of
    at most 10 s, not to step over the 56 s the orbit spends below the ground; the crossing is
    so shallow, ζ' ≈ 2e-4 m/s, that the flight's 1e-12 puts its time only to ~1e-7). The
    shortcut "the periapsis stays up" must not fire: Φ there, −GM/p − ½ω²p², is 3 mm·g below
    Φ_F, inside the 1e-9 |Φ_F| (6 mm) band that the shortcut must clear upward (kills
    `_derive` 441, 444, 445: the centrifugal term of Φ at p flipped or lost; 455: the band
    turned downward)."""

    G, W, R = 9.80665, 7.292115e-5, 6.371e6

    def speed(self, dip):
        with mpmath.workdps(40):
            gm = (mpmath.mpf(self.G) + mpmath.mpf(self.W) ** 2 * self.R) * mpmath.mpf(self.R) ** 2
            apo, peri = mpmath.mpf(self.R) + 10, mpmath.mpf(self.R) - mpmath.mpf(dip)
            x = 2 * (peri / apo) / (1 + peri / apo)  # apo·v²/GM at the apoapsis
            return float(mpmath.sqrt(x * gm / apo) - mpmath.mpf(self.W) * apo)  # less the ground's speed

    def test_it_lands(self):
        v = self.speed(0.003)
        flight = ref.fly([0.0, 0.0, 10.0], [0.0, v, 0.0], 0.0, self.G, self.W, t_max=3000.0, max_step=10.0)
        assert flight.landing is not None
        for down in (sphere.landing((0.0, 0.0, 10.0), (0.0, v, 0.0), 0.0),
                     sphere.landing((0.0, 0.0, 10.0), (0.0, np.array([v, 10.0]), 0.0), 0.0)):
            assert int(np.ravel(down.status)[0]) == sphere.LANDED
            assert float(np.ravel(down.time_s)[0]) == pytest.approx(flight.landing.time, rel=1e-7)


class TestSphereSingleComponentsInArrays:
    """Components given as plain numbers (1.0, 0, 2) next to arrays are each case's value, not
    only plain zeros skipped: every lane lands as its float case does, and as DOP853 (kills
    `_Inputs.__init___47`, a plain 1 taken for a zero)."""

    def test_each_lane_as_its_float_case(self):
        z = np.array([10.0, 20.0])
        for velocity in ((1.0, 0, 2.0), (0.0, 1.0, 1.0), (1, 1, 0.0)):
            many = sphere.landing((0.0, 0.0, z), velocity, 45.0)
            for i, height in enumerate(z):
                one = sphere.landing((0.0, 0.0, float(height)), tuple(float(v) for v in velocity), 45.0)
                assert many.time_s[i] == pytest.approx(one.time_s, rel=1e-14)
                for k in range(3):
                    assert many.position_m[k][i] == pytest.approx(one.position_m[k], rel=1e-12, abs=1e-12)
        flight = ref.fly([0.0, 0.0, 10.0], [1.0, 0.0, 2.0], 45.0, 9.80665, 7.292115e-5)
        many = sphere.landing((0.0, 0.0, z), (1.0, 0, 2.0), 45.0)
        assert many.position_m[0][0] == pytest.approx(flight.landing.position[0], rel=1e-10)
