"""The air model against a peer: py-ballisticcalc (3.x) for a G7 rifle shot."""

import warnings

import pytest

from rotframe.core import air
from rotframe.core.constants import LB_PER_IN2_IN_KG_M2

import py_ballisticcalc as pbc  # noqa: E402,F401 (the test extra installs it)


def _peer(latitude, azimuth):
    from py_ballisticcalc import Ammo, Atmo, Calculator, DragModel, Shot, TableG7, Unit, Weapon

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        shot = Shot(weapon=Weapon(sight_height=Unit.Meter(0)), ammo=Ammo(DragModel(0.243, TableG7), Unit.MPS(800)),
                    atmo=Atmo.icao(), latitude=latitude, azimuth=azimuth)
        calc = Calculator()
        calc.set_weapon_zero(shot, Unit.Meter(1000))
        last = calc.fire(shot, trajectory_range=Unit.Meter(1000), trajectory_step=Unit.Meter(1000)).records[-1]
    return float(last.time), float(last.windage.get_in(Unit.Meter))


def test_g7_rifle_shot_against_py_ballisticcalc():
    """G7 BC 0.243 lb/in², 800 m/s, zeroed at 1000 m, 45° N, fired due north:
    py-ballisticcalc says 2.03 s and 8.8 cm of Coriolis drift to the right.

    We agree within 1 %, not better, and should not: py-ballisticcalc flies a
    flat Earth with a constant, parallel gravity (no curvature of the ground
    under a 1 km shot, which lowers the target by x²/2R ≈ 8 cm, no gravity
    gradient, no centrifugal term, no tilt of g), adds the Coriolis
    acceleration to a trajectory computed in a non-rotating frame, measures
    range along its flat x axis, and has its own air (ICAO) and step control
    (its drag table's interpolant is the monotone cubic rotframe uses too). rotframe solves the rotating spherical
    Earth exactly, with the same flight without rotation as the reference for
    the drift. The drift itself is mostly ω sin λ acting for the time of flight,
    so the two agree to about the difference in their times of flight.
    """
    bullet = air.Body(air.G7, bc_kg_m2=0.243 * LB_PER_IN2_IN_KG_M2)
    angle, status = air.elevation_for_distance(1000.0, 800.0, 0.0, 45.0, body=bullet)
    assert status == air.LANDED
    ours = air.launch_in_air(800.0, angle, 0.0, 45.0, body=bullet)
    assert ours.range_air_m == pytest.approx(1000.0, rel=1e-9)
    t_peer, drift_peer = _peer(45.0, 0.0)
    assert t_peer == pytest.approx(2.03, abs=0.01) and drift_peer == pytest.approx(0.088, abs=0.001)
    assert ours.flight_time_air_s == pytest.approx(t_peer, rel=0.01)
    assert ours.right_air_m == pytest.approx(drift_peer, rel=0.01)
