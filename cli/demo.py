"""`rotframe demo`: every seed problem with the seed's own parameters.

Where the seed gives no number, the choice is stated in the table's title:
mex62 and mex65/66 use mex61's latitude (45°) and g (9.8 m/s²); mex64 uses
Foucault's 1851 Panthéon pendulum (67 m at 48°50′46″N, 3 m amplitude).
"""

from __future__ import annotations

from .commands import fall_report, forces_report, foucault_report, launch_report, plumb_report, vertical_report

OMEGA = 7.292115e-5
SEED_G = 9.8
SEED_LAT = 45.0
PANTHEON_LAT = 48 + 50 / 60 + 46 / 3600


def _titled(report, title):
    report.title = title
    return report


def demo_reports():
    return [
        _titled(fall_report(100.0, SEED_LAT, SEED_G, OMEGA),
                "mex61, mex63 — dropped from h = 100 m at λ = 45°, g = 9.8 m/s²"),
        _titled(vertical_report(SEED_LAT, SEED_G, OMEGA, height=100.0),
                "mex62 — thrown straight up to h = 100 m (λ, g as in mex61)"),
        _titled(launch_report(100.0, 45.0, 90.0, SEED_LAT, SEED_G, OMEGA, command="range"),
                "mex65, mex66 — fired due east, v₀ = 100 m/s, α = 45° (λ, g as in mex61)"),
        _titled(foucault_report(67.0, PANTHEON_LAT, 3.0, None, SEED_G, OMEGA),
                "mex64 — Foucault's pendulum, Panthéon 1851: L = 67 m at 48°50′46″N"),
        _titled(plumb_report(SEED_LAT, 9.81, OMEGA, 6.371e6),
                "mex170 — plumb line, g₀ = 9.81 m/s² (largest deviation: last rows)"),
        _titled(forces_report(SEED_LAT, (0.0, 100.0, 0.0), (0.0, 0.0, 0.0), 1.0, OMEGA),
                "mln22 — fictitious forces on 1 kg moving east at 100 m/s, λ = 45°"),
    ]
