"""The adversarial pass over the merged product: each defect it found is a regression test here.

Every expected value is independent of the code under test: a closed form, or (where noted)
an independent integration.
"""

import math
import os
import subprocess
import sys

import pytest

import rotframe as rf

R = 6.371e6
G = 9.80665


def vertical_apex_closed_form(speed):
    """Height reached by a body thrown straight up at `speed` with no drag, no rotation and
    gravity GM/r², GM = gR² (energy: v²/2 = gR²(1/R − 1/(R + h)))."""
    q = speed * speed / (2.0 * G * R)
    return R * q / (1.0 - q)


# A body whose drag is negligible (drag acceleration below 1e-8 m/s² all the way), so the
# air model's flight is the vacuum one of the spherical Earth to well below a millimetre.
NEAR_VACUUM = dict(angle=90, lat=45, omega=0, diameter=0.01, mass=1e6, cd=1e-4)


# ── the highest altitude and the 32 km ceiling were sampled at the integrator's steps ──
# Repro: rotframe launch --speed 790.6 --angle 90 --lat 45 --omega 0 --diameter 0.01 --mass 1e6 --cd 0.0001
# rose to 32.03 km (closed form) but was computed as 'landed' with top_altitude_air_m 31.97 km:
# the steps straddled the apex, and only their ends were checked against the ceiling.

@pytest.mark.parametrize("speed", [700.0, 780.0])
def test_top_altitude_is_the_flight_s_highest_point_not_a_step_s_end(speed):
    expected = vertical_apex_closed_form(speed)
    one = rf.launch(speed=speed, **NEAR_VACUUM)
    assert one.top_altitude_air_m == pytest.approx(expected, abs=1e-3)


def test_top_altitude_of_a_sweep_is_refined_too():
    speeds = [600.0, 700.0, 780.0]
    sweep = rf.launch(speed=speeds, **NEAR_VACUUM)
    for speed, top in zip(speeds, sweep.top_altitude_air_m.tolist()):
        assert top == pytest.approx(vertical_apex_closed_form(speed), abs=1e-3)


@pytest.mark.parametrize("speeds", [790.6, [700.0, 790.6]])
def test_a_flight_that_tops_the_ceiling_between_two_steps_is_not_computed(speeds):
    assert vertical_apex_closed_form(790.6) > 32000.0 > vertical_apex_closed_form(790.0)
    result = rf.launch(speed=speeds, **NEAR_VACUUM)
    status = result.landing_status_air
    last = status if isinstance(status, str) else list(status)[-1]
    top = result.top_altitude_air_m if isinstance(speeds, float) else result.top_altitude_air_m.tolist()[-1]
    assert "ceiling" in last
    assert math.isnan(top)


# ── apex_air_m was the potential's height (Φ − Φ_F)/g, not a height in metres ──
# Repro: rotframe launch --speed 400 --angle 90 --lat 45 --omega 0 --diameter 0.01 --mass 1e6 --cd 0.0001
# gave 'highest point' 8157.73 m (= v²/2g exactly), where the body rises to 8167.96 m (closed form)
# and the spherical Earth's column of the same table says 8168 m: ζ is lower by about ζ²/R.

@pytest.mark.parametrize("speed", [400.0, [300.0, 400.0, 700.0]])
def test_apex_is_a_height_in_metres(speed):
    result = rf.launch(speed=speed, **NEAR_VACUUM)
    speeds = [speed] if isinstance(speed, float) else speed
    apexes = [result.apex_air_m] if isinstance(speed, float) else result.apex_air_m.tolist()
    for v, apex in zip(speeds, apexes):
        assert apex == pytest.approx(vertical_apex_closed_form(v), abs=1e-3)


@pytest.mark.parametrize("azimuth", ["N", "E", "S", "W"])
def test_apex_of_an_oblique_shot_is_its_top_altitude_when_the_ground_is_a_sphere(azimuth):
    # With ω = 0 the level ground through F is the sphere of radius R, so the height above it
    # is the altitude (checked against the closed form above); the shot peaks at 10 km.
    shot = rf.launch(speed=600, angle=60, azimuth=azimuth, lat=-30, omega=0, diameter=0.01, mass=1e6, cd=1e-4)
    assert shot.apex_air_m == pytest.approx(shot.top_altitude_air_m, abs=1e-3)
    assert shot.apex_air_m > 13000


# ── zsh, fish and PowerShell completed no option and no option's value ──
# Repro: _ROTFRAME_COMPLETE=complete_zsh _TYPER_COMPLETE_ARGS="rotframe fall --he" rotframe
# offered only --help: bound_columns() sets COMP_WORDS='' for every shell, and the test "is this
# bash?" was COMP_WORDS's presence, so every word looked like the first and the command a stand-in.

ROTFRAME = os.path.join(os.path.dirname(sys.executable), "rotframe")


def complete(shell, line, **extra):
    env = {k: v for k, v in os.environ.items() if k not in ("COMP_WORDS", "COMP_CWORD")}
    env.update({"_ROTFRAME_COMPLETE": f"complete_{shell}", "_TYPER_COMPLETE_ARGS": line, **extra})
    return subprocess.run([ROTFRAME], env=env, capture_output=True, text=True, timeout=900).stdout


@pytest.mark.parametrize("shell", ["zsh", "fish"])
def test_zsh_and_fish_complete_options_and_their_values(shell):
    extra = {"_TYPER_COMPLETE_FISH_ACTION": "get-args"} if shell == "fish" else {}
    assert "--height" in complete(shell, "rotframe fall --he", **extra)
    assert "--rpm" in complete(shell, "rotframe station --", **extra)
    assert "spinward" in complete(shell, "rotframe turntable --direction ", **extra)
    assert "station" in complete(shell, "rotframe st", **extra)  # the first word still completes


def test_apex_on_the_rotating_earth_against_an_independent_integration():
    # A southward shell at 45° N: the level ground is tilted from the sphere by the plumb line's
    # ε there, so the height above it is neither the altitude nor ζ. Reference: docs/physics.md's
    # model 4 integrated with DOP853, the height as the distance down the potential's gradient to
    # the level surface through F (root-found), maximised over the flight.
    np = pytest.importorskip("numpy")
    scipy_integrate = pytest.importorskip("scipy.integrate")
    from scipy.optimize import brentq, fsolve, minimize_scalar

    lat, g, w, radius, speed, elev, d, m, cd = 45.0, G, 7.292115e-5, R, 400.0, 45.0, 0.1, 20.0, 0.3
    lam, k = math.radians(lat), w * w * radius
    psi, g0 = fsolve(lambda v: [math.tan(lam) * (v[1] - k) - math.tan(v[0]) * v[1],
                                (v[1] - k) ** 2 * math.cos(v[0]) ** 2 + v[1] ** 2 * math.sin(v[0]) ** 2 - g * g],
                     [lam, g + k * math.cos(lam) ** 2], xtol=1e-14)
    gm, eps = g0 * radius ** 2, lam - psi
    r_c = radius * np.array([math.sin(eps), 0.0, math.cos(eps)])
    n_hat = np.array([-math.cos(lam), 0.0, math.sin(lam)])
    om = w * n_hat

    def grav(dd):
        return -gm * dd / np.linalg.norm(dd) ** 3

    def rho(h):  # ISA troposphere from sea level
        t = 288.15 - 0.0065 * h
        return 101325.0 * (t / 288.15) ** (G * 0.0289644 / (8.3144598 * 0.0065)) * 0.0289644 / (8.3144598 * t)

    def rhs(t, y):
        r, v = y[:3], y[3:]
        acc = (np.array([0.0, 0.0, -g]) + grav(r_c + r) - grav(r_c) - np.cross(om, np.cross(om, r))
               - 2 * np.cross(om, v))
        h = np.linalg.norm(r_c + r) - radius
        return np.concatenate([v, acc - rho(h) * cd * math.pi * d * d / (8 * m) * np.linalg.norm(v) * v])

    def phi(dd):
        return -gm / np.linalg.norm(dd) - 0.5 * w * w * np.linalg.norm(np.cross(n_hat, dd)) ** 2

    def height(r):
        n = np.array([(phi(r_c + r + 1e-3 * e) - phi(r_c + r - 1e-3 * e)) / 2e-3 for e in np.eye(3)])
        n /= np.linalg.norm(n)
        return brentq(lambda s: phi(r_c + r - s * n) - phi(r_c), 0.0, 2 * r[2] + 100, xtol=1e-9)

    el = math.radians(elev)
    v0 = speed * np.array([math.cos(el), 0.0, math.sin(el)])  # due south
    top = lambda t, y: y[5]  # noqa: E731
    sol = scipy_integrate.solve_ivp(rhs, (0, 200), np.concatenate([np.zeros(3), v0]), method="DOP853",
                                    rtol=1e-12, atol=1e-10, dense_output=True, events=top)
    t_top = sol.t_events[0][0]
    best = minimize_scalar(lambda t: -height(sol.sol(t)[:3]), bounds=(t_top - 2, t_top + 2), method="bounded",
                           options={"xatol": 1e-8})
    shot = rf.launch(speed=speed, angle=elev, azimuth="S", lat=lat, diameter=d, mass=m, cd=cd)
    assert shot.apex_air_m == pytest.approx(-best.fun, abs=1e-5)


# ── a GIF held every frame in full colour until the end ──
# Repro: rotframe station --radius 224 --rpm 2 --height 1.5 --save x.gif --fps 24 --seconds 10
# peaked at 760 MB (240 frames, 2.8 MB each); the 1200 frames allowed would take over 3 GB.

def test_a_gif_reduces_each_frame_to_its_palette_as_soon_as_it_is_drawn(monkeypatch):
    from PIL import Image

    waiting, most = [0], [0]  # full-colour frames drawn and not yet reduced to the palette
    fromarray, quantize = Image.fromarray, Image.Image.quantize

    def drawn(*args, **kwargs):
        waiting[0] += 1
        most[0] = max(most[0], waiting[0])
        return fromarray(*args, **kwargs)

    def reduced(self, *args, **kwargs):
        waiting[0] -= 1
        return quantize(self, *args, **kwargs)

    monkeypatch.setattr(Image, "fromarray", drawn)
    monkeypatch.setattr(Image.Image, "quantize", reduced)
    movie = rf.station(radius=224, rpm=2, height=1.5).animate(fps=5, seconds=4)
    assert movie.frames == 20 and movie.gif[:6] == b"GIF89a"
    assert most[0] <= 1


def test_ascii_spellings_keep_a_product_readable():
    """'Ωt' spelled letter by letter read 'Omegat', 'Ω²R' 'Omega^2R' (station's table, the
    turntable's warning on an ASCII terminal)."""
    from rotframe.cli.terminal import to_ascii

    assert to_ascii("Ωt = 0.939 rad") == "Omega*t = 0.939 rad"
    assert to_ascii("spin gravity Ω²R") == "spin gravity Omega^2*R"
    assert to_ascii("ωT not small") == "omega*T not small"
    assert to_ascii("Ω = 0") == "Omega = 0"
