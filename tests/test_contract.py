"""The command-line contract's keys (../shared/spec/cli.md), every one in the JSON output.

Scripts depend on these names; the lists are copied from the contract so the test
runs where the contract file is not.
"""

import json

import pytest
from typer.testing import CliRunner

from rotframe.cli.app import app

runner = CliRunner()

CONTRACT = {
    ("fall", "--height", "100", "--lat", "45"):
        "height_m latitude_deg g_m_s2 omega_rad_s fall_time_s east_first_m south_second_m east_exact_m "
        "south_exact_m fall_time_exact_s east_sphere_m south_sphere_m fall_time_sphere_s south_second_sphere_m "
        "south_second_gradient_m radius_m",
    ("launch", "--speed", "100", "--angle", "45", "--lat", "45"):
        "speed_m_s angle_deg azimuth_deg latitude_deg g_m_s2 omega_rad_s range_m flight_time_s right_first_m "
        "downrange_first_m right_exact_m downrange_exact_m south_exact_m east_exact_m flight_time_exact_s "
        "right_sphere_m downrange_sphere_m south_sphere_m east_sphere_m flight_time_sphere_s range_sphere_m radius_m",
    ("launch", "--height", "100", "--lat", "45"):
        "apex_height_m apex_east_first_m land_east_first_m apex_east_exact_m apex_south_exact_m land_east_exact_m "
        "land_south_exact_m flight_time_exact_s apex_east_sphere_m apex_south_sphere_m land_east_sphere_m "
        "land_south_sphere_m flight_time_sphere_s radius_m",
    ("launch", "--speed", "44.3", "--angle", "90", "--lat", "45"):
        "apex_height_m apex_east_first_m land_east_first_m apex_east_exact_m apex_south_exact_m land_east_exact_m "
        "land_south_exact_m flight_time_exact_s",
    ("range", "--speed", "100", "--lat", "45"):
        "speed_m_s angle_deg latitude_deg range_m range_change_first_m range_change_exact_m right_first_m "
        "right_exact_m range_change_sphere_m right_sphere_m radius_m",
    ("foucault", "--length", "67", "--lat", "48.85"):
        "length_m latitude_deg swing_period_s precession_rate_deg_h precession_period_h sense plane_rotation_deg "
        "swing_period_finite_s airy_rate_deg_h precession_rate_total_deg_h max_minor_axis_1pct_m "
        "precession_period_solar_day_h",
    ("foucault", "--length", "67", "--lat", "48.85", "--duration", "1h", "--nonlinear"):
        "precession_rate_nonlinear_deg_h",
    ("plumb",):
        "latitude_deg deviation_first_arcsec deviation_exact_arcsec g_effective_m_s2 max_latitude_deg "
        "max_deviation_arcsec deviation_ellipsoid_arcsec gravity_normal_m_s2 max_deviation_ellipsoid_arcsec "
        "radius_m",
    ("forces", "--lat", "45", "--velocity", "0,100,0", "--mass", "2"):
        "coriolis_south_m_s2 coriolis_east_m_s2 coriolis_up_m_s2 centrifugal_south_m_s2 centrifugal_east_m_s2 "
        "centrifugal_up_m_s2 coriolis_south_N coriolis_east_N coriolis_up_N centrifugal_south_N "
        "centrifugal_east_N centrifugal_up_N",
}


@pytest.mark.parametrize("args", sorted(CONTRACT), ids=[" ".join(a) for a in sorted(CONTRACT)])
def test_every_contract_key_is_in_the_json(args):
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.stderr
    record = json.loads(result.stdout.splitlines()[0])
    assert record["command"] == args[0] and isinstance(record["warnings"], list)
    missing = [key for key in CONTRACT[args].split() if key not in record]
    assert not missing


def test_sense_and_the_equators_period():
    [equator] = [json.loads(line) for line in runner.invoke(app, ["foucault", "--length", "67", "--lat", "0",
                                                                 "--json"]).stdout.splitlines()]
    assert equator["sense"] == "none" and equator["precession_period_h"] is None


@pytest.mark.parametrize("args, status", [(["fall", "--height", "100", "--lat", "45"], 0),
                                          (["fall", "--height", "-1", "--lat", "45"], 2),
                                          (["fall", "--lat", "45"], 2), (["nope"], 2)])
def test_exit_statuses(args, status):
    assert runner.invoke(app, args).exit_code == status


def test_a_flag_is_true_or_false_in_every_format_and_reads_back():
    """--lofted and --nonlinear come out as JSON's true/false (not the 1.0/null they ride as
    inside), CSV's and --plain's true/false, and those words read back as --input cells."""
    base = ["launch", "--speed", "300", "--distance", "1000", "--lat", "45"]
    on = json.loads(runner.invoke(app, base + ["--lofted", "--json"]).stdout)
    off = json.loads(runner.invoke(app, base + ["--json"]).stdout)
    assert on["lofted"] is True and off["lofted"] is False and on["angle_deg"] > 45 > off["angle_deg"]
    pendulum = ["foucault", "--length", "67", "--lat", "48.85", "--duration", "1h"]
    assert json.loads(runner.invoke(app, pendulum + ["--nonlinear", "--json"]).stdout)["nonlinear"] is True
    csv = runner.invoke(app, ["launch", "--speed", "300", "--distance", "1000,2000", "--lofted", "--lat", "45",
                              "--csv"]).stdout.splitlines()
    column = csv[0].split(",").index("lofted")
    cells = [line.split(",")[column] for line in csv[1:]]
    plain = runner.invoke(app, base + ["--plain"]).stdout
    assert cells == ["true", "true"] and "lofted\tfalse" in plain.splitlines()
    rows = "speed,distance,lofted,lat\n300,1000,true,45\n300,1000,false,45\n"
    back = [json.loads(line) for line in runner.invoke(app, ["launch", "--input", "-", "--json"], input=rows).stdout
            .splitlines()]
    assert [r["lofted"] for r in back] == [True, False] and back[0]["angle_deg"] == on["angle_deg"]
    assert back[1]["angle_deg"] == off["angle_deg"]
