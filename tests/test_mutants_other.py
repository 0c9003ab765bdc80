"""Tests written to kill mutants that survived `bash scripts/mutation.sh` (docs/mutation.md,
docs/mutation-other.md) in the rotating platforms and the Foucault pendulum: the paths drawn
for pictures, error fields, limits and array paths the model tests did not pin down.
References are independent: DOP853 integrations of the equation of motion in the rotating
frame, mpmath's elliptic integrals, or closed forms of the textbook."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotframe.core import InvalidInput, platform


def rotating_flight(omega, start, velocity, times, scale):
    """(x, y) at ``times`` of a free body in a plane turning at ``omega`` (ccw +), started at
    ``start`` with ``velocity`` (both in the turning frame): mln22's r̈ = −2Ω×ṙ − Ω×(Ω×r)."""

    def rhs(_t, state):
        x, y, vx, vy = state
        return [vx, vy, 2 * omega * vy + omega * omega * x, -2 * omega * vx + omega * omega * y]

    times = np.asarray(times, dtype=float)
    sol = solve_ivp(rhs, (0.0, float(times[-1])), [*start, *velocity], method="DOP853", rtol=1e-12,
                    atol=1e-13 * scale, t_eval=times)
    return sol.y[0], sol.y[1]


# ── platform: the turntable's paths ─────────────────────────────────────────


class TestTurntablePaths:
    SPEED, START, DIRECTION = 3.0, 0.5, 60.0  # a throw at 60° from the outward radial
    TIMES = np.linspace(0.0, 1.0, 11)

    def relative_velocity(self):
        d = math.radians(self.DIRECTION)
        return self.SPEED * math.cos(d), self.SPEED * math.sin(d)

    @pytest.mark.parametrize("omega", [0.7, -1.3])
    def test_platform_path_is_the_integrated_flight(self, omega):
        ground, (px, py), _first = platform.turntable_paths(self.TIMES, omega, self.SPEED, self.START,
                                                            self.DIRECTION)
        x, y = rotating_flight(omega, (self.START, 0.0), self.relative_velocity(), self.TIMES, 1.0)
        assert np.allclose(px, x, rtol=0, atol=1e-10) and np.allclose(py, y, rtol=0, atol=1e-10)
        # In the ground frame the puck runs straight at V = u + Ω a ŷ.
        ux, uy = self.relative_velocity()
        assert np.allclose(ground[0], self.START + ux * self.TIMES, rtol=0, atol=1e-14)
        assert np.allclose(ground[1], (uy + omega * self.START) * self.TIMES, rtol=0, atol=1e-14)

    @pytest.mark.parametrize("omega", [1e-3, -2e-3])
    def test_first_order_path_misses_the_flight_by_second_order_only(self, omega):
        """The first-order path r₀ + u t + Ω t² (u_y, −u_x) is the flight to O(Ω²): its error
        falls fourfold when Ω halves, and it is far below the Coriolis term itself."""
        errors = []
        for w in (omega, omega / 2):
            _g, _p, (fx, fy) = platform.turntable_paths(self.TIMES, w, self.SPEED, self.START, self.DIRECTION)
            x, y = rotating_flight(w, (self.START, 0.0), self.relative_velocity(), self.TIMES, 1.0)
            error = np.hypot(fx - x, fy - y)
            coriolis = abs(w) * self.TIMES**2 * self.SPEED
            assert np.all(error[1:] < 1e-2 * coriolis[1:])
            assert error[0] == 0.0  # t = 0: the start point itself
            errors.append(error[-1])
        assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.05)

    def test_first_order_path_at_rest_is_the_straight_throw(self):
        _g, _p, (fx, fy) = platform.turntable_paths(self.TIMES, 0.0, self.SPEED, self.START, self.DIRECTION)
        ux, uy = self.relative_velocity()
        assert np.allclose(fx, self.START + ux * self.TIMES, rtol=0, atol=1e-15)
        assert np.allclose(fy, uy * self.TIMES, rtol=0, atol=1e-15)


# ── platform: the station's paths and spin ──────────────────────────────────


class TestStationPaths:
    RADIUS, OMEGA, HEIGHT = 100.0, 0.3, 20.5

    def test_ball_starts_at_its_release_radius_and_lands_on_the_floor(self):
        s = platform.station(self.RADIUS, self.OMEGA, self.HEIGHT)
        (gx, gy), (sx, sy) = platform.station_paths(np.array([0.0, s.fall_time_s]), self.RADIUS, self.OMEGA,
                                                    self.HEIGHT)
        assert (gx[0], gy[0]) == (self.RADIUS - self.HEIGHT, 0.0) and (sx[0], sy[0]) == (gx[0], gy[0])
        assert math.hypot(gx[1], gy[1]) == pytest.approx(self.RADIUS, rel=1e-14)
        assert math.hypot(sx[1], sy[1]) == pytest.approx(self.RADIUS, rel=1e-14)

    def test_station_path_is_the_integrated_flight_for_whole_second_times(self):
        """Times given as integers (a list) give the same float path as floats: the release
        radius R − h = 79.5 m is not cut to an integer."""
        times = [0, 1, 2]
        (gx, gy), (sx, sy) = platform.station_paths(times, self.RADIUS, self.OMEGA, self.HEIGHT)
        r = self.RADIUS - self.HEIGHT
        x, y = rotating_flight(self.OMEGA, (r, 0.0), (0.0, 0.0), times, self.RADIUS)
        assert np.allclose(sx, x, rtol=0, atol=1e-9) and np.allclose(sy, y, rtol=0, atol=1e-9)
        assert list(gx) == [r, r, r] and np.allclose(gy, self.OMEGA * r * np.array(times), rtol=1e-15, atol=0)

    def test_paths_keep_the_shape_of_the_times(self):
        times = np.array([[0.0, 0.5], [1.0, 1.5]])
        (gx, gy), (sx, sy) = platform.station_paths(times, self.RADIUS, self.OMEGA, self.HEIGHT)
        assert gx.shape == gy.shape == sx.shape == sy.shape == (2, 2)
        one = platform.station_paths(np.array([1.5]), self.RADIUS, self.OMEGA, self.HEIGHT)
        assert sx[1, 1] == one[1][0][0] and sy[1, 1] == one[1][1][0]


@pytest.mark.parametrize("radius, gravity, name", [(0.0, 9.81, "radius_m"), (-5.0, 9.81, "radius_m"),
                                                   (math.inf, 9.81, "radius_m"), (100.0, 0.0, "gravity_m_s2"),
                                                   (100.0, math.nan, "gravity_m_s2")])
def test_station_spin_names_the_bad_argument(radius, gravity, name):
    with pytest.raises(InvalidInput) as caught:
        platform.station_spin(radius, gravity)
    assert caught.value.parameter == name
    with pytest.raises(InvalidInput) as caught:
        platform.station_spin(np.array([100.0, radius]), np.array([9.81, gravity]))
    assert caught.value.parameter == name and caught.value.index == (1,)


def test_station_spin_gives_the_asked_floor_gravity():
    for radius, g in ((100.0, 9.81), (2e3, 3.7), (0.5, 1e-3)):
        spin = platform.station_spin(radius, g)
        assert platform.station(radius, spin, 0.25 * radius).spin_gravity_m_s2 == pytest.approx(g, rel=1e-14)
