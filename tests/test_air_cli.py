"""The air on the command line, in --input and in the Python API (issue 19, the command
side): the body's and the atmosphere's options, their joint constraints, the air
model's keys, warnings, the rotation budget and the pictures' data.

The numbers of the air model itself are checked against an independent DOP853
integration in test_core_air*.py; here each option must reach the core as the
number it means (a material's density, a BC in lb/in², ISA's site), so the command
line is compared with direct core calls made from the options' definitions."""

import json
import math
import subprocess
import sys

import pytest
from typer.testing import CliRunner

import rotframe as rf
from rotframe.cli.app import app
from rotframe.commands import air as air_options
from rotframe.core import air, atmosphere, drag

runner = CliRunner()

LAT = 45.0
REICH = ("--height", "158.5", "--lat", "50°53'12.5\"N")


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def ok(*args):
    result = run(*args)
    assert result.exit_code == 0, (result.stdout, result.stderr)
    return result


def record(*args):
    lines = ok(*args, "--json").stdout.splitlines()
    assert len(lines) == 1
    return json.loads(lines[0])


def refused(*args):
    result = run(*args)
    assert result.exit_code == 2, (result.stdout, result.stderr)
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr
    return lines[0]


def test_the_drag_codes_are_the_cores():
    assert (air_options.SPHERE_LAW, air_options.CONSTANT_CD_LAW, air_options.G1_LAW, air_options.G7_LAW) == (
        air.SPHERE, air.CONSTANT_CD, air.G1, air.G7)
    # 1 lb/in² from the exact pound and inch, as docs/physics.md rounds it
    assert air_options.LB_PER_SQUARE_INCH_KG_M2 == pytest.approx(703.0696, abs=1e-4)
    assert air_options.REYNOLDS_LIMIT == drag.REYNOLDS_LIMIT and air_options.MACH_LIMIT == drag.SPHERE_MACH_LIMIT


FALL_AIR_KEYS = "east_air_m south_air_m fall_time_air_s impact_speed_air_m_s".split()
LAUNCH_AIR_KEYS = ("right_air_m downrange_air_m range_air_m flight_time_air_s east_air_m south_air_m "
                   "impact_speed_air_m_s apex_air_m angle_deg right_air_vertical_rotation_m "
                   "right_air_horizontal_rotation_m downrange_air_vertical_rotation_m "
                   "downrange_air_horizontal_rotation_m").split()
RANGE_AIR_KEYS = "range_air_m range_change_air_m right_air_m".split()


# ── each body reaches the core as the number it means ──────────────────────

def _drop(body, site=air.Air(), height=100.0, lat=LAT):
    return air.drop_in_air(height, lat, 9.80665, 7.292115e-5, 6.371e6, body, site)


@pytest.mark.parametrize("options, body", [
    (("--diameter", "2.54cm", "--material", "lead"),
     air.Body(air.SPHERE, 0.0254, math.pi / 6 * 0.0254 ** 3 * drag.material_density("lead"))),
    (("--diameter", "1in", "--mass", "97.3g"), air.Body(air.SPHERE, 0.0254, 0.0973)),
    (("--diameter", "0.1", "--mass", "2", "--cd", "0.47"), air.Body(air.CONSTANT_CD, 0.1, 2.0, 0.47)),
    (("--drag", "G7", "--bc", "0.243"), air.Body(air.G7, math.nan, math.nan, math.nan, 0.243 * 703.0695796)),
    (("--drag", "g1", "--bc", "170.8kg/m^2"), air.Body(air.G1, math.nan, math.nan, math.nan, 170.8)),
])
def test_fall_with_each_body_is_the_cores_drop(options, body):
    out = record("fall", "--height", "100", "--lat", "45", *options)
    core = _drop(body)
    for key in FALL_AIR_KEYS:
        assert out[key] == pytest.approx(getattr(core, key), rel=1e-9), key
    # the vacuum columns are untouched by the body
    vacuum = record("fall", "--height", "100", "--lat", "45")
    assert {k: out[k] for k in vacuum if k != "warnings"} == {k: v for k, v in vacuum.items() if k != "warnings"}
    assert out["fall_time_air_s"] > out["fall_time_sphere_s"]


def test_reichs_ball_falls_longer_and_lands_almost_where_it_would_in_vacuum():
    out = record("fall", *REICH, "--diameter", "2.54cm", "--material", "lead")
    assert out["fall_time_air_s"] / out["fall_time_sphere_s"] - 1 == pytest.approx(0.035, abs=0.005)
    assert abs(out["east_air_m"] / out["east_sphere_m"] - 1) < 1e-3
    assert out["mass_kg"] == pytest.approx(math.pi / 6 * 0.0254 ** 3 * 11340.0, rel=1e-12)
    assert out["density_kg_m3"] == 11340.0
    assert out["altitude_m"] == 0.0 and out["temperature_K"] == 288.15
    assert out["pressure_Pa"] == pytest.approx(101325.0, rel=1e-14)


def test_the_site_air_and_the_wind_reach_the_core():
    out = record("launch", "--speed", "300", "--angle", "10", "--lat", "-30", "--azimuth", "NE",
                 "--diameter", "0.05", "--material", "steel", "--altitude", "1600", "--temperature", "25°C",
                 "--pressure", "850hPa", "--wind", "18km/h", "--wind-from", "W")
    body = air.Body(air.SPHERE, 0.05, math.pi / 6 * 0.05 ** 3 * 7850.0)
    site = air.Air(1600.0, 298.15, 85000.0, 5.0, 270.0)
    core = air.launch_in_air(300.0, 10.0, 45.0, -30.0, 9.80665, 7.292115e-5, 6.371e6, body, site)
    for key in ("right_air_m", "downrange_air_m", "range_air_m", "flight_time_air_s", "apex_air_m"):
        assert out[key] == pytest.approx(getattr(core, key), rel=1e-9), key
    assert (out["temperature_K"], out["pressure_Pa"], out["wind_m_s"], out["wind_from_deg"]) == (
        298.15, 85000.0, 5.0, 270.0)
    assert out["air_density_kg_m3"] == pytest.approx(85000.0 * 0.0289644 / (8.3144598 * 298.15), rel=1e-12)


@pytest.mark.parametrize("text, kelvin", [("288.15", 288.15), ("15°C", 288.15), ("15 degC", 288.15),
                                          ("59°F", 288.15), ("-40F", 233.15), ("300K", 300.0)])
def test_temperatures_in_kelvin_celsius_and_fahrenheit(text, kelvin):
    out = record("fall", "--height", "10", "--lat", "45", "--diameter", "0.1", "--material", "wood",
                 "--temperature", text)
    assert out["temperature_K"] == pytest.approx(kelvin, abs=1e-12)


def test_the_altitude_sets_isa_at_the_site():
    out = record("fall", "--height", "10", "--lat", "45", "--diameter", "0.1", "--material", "wood",
                 "--altitude", "11km")
    assert out["temperature_K"] == pytest.approx(216.65, abs=1e-9)
    # US Standard Atmosphere 1976, table I: 22632.06 Pa (with its R* = 8.31432; docs/physics.md's 8.3144598 and the
    # geometric height move it by ~3e-5)
    assert out["pressure_Pa"] == pytest.approx(22632.06, rel=1e-4)


# ── joint constraints: exit 2, one line naming every option involved ───────

@pytest.mark.parametrize("options, flags", [
    (("--bc", "0.2"), ("--drag", "--bc")),
    (("--drag", "G7"), ("--drag", "--bc")),
    (("--drag", "G7", "--bc", "0.2", "--diameter", "0.1"), ("--drag", "--bc", "--diameter")),
    (("--drag", "G7", "--bc", "0.2", "--material", "lead"), ("--drag", "--bc", "--material")),
    (("--cd", "0.4", "--diameter", "0.1"), ("--cd", "--diameter", "--mass")),
    (("--cd", "0.4", "--mass", "1"), ("--cd", "--diameter", "--mass")),
    (("--mass", "1"), ("--diameter", "--mass")),
    (("--material", "lead"), ("--diameter", "--material")),
    (("--diameter", "0.1",), ("--diameter", "--mass", "--material")),
    (("--diameter", "0.1", "--mass", "1", "--material", "lead"), ("--mass", "--material")),
    (("--wind", "5"), ("--wind",)),
    (("--altitude", "100", "--temperature", "20C"), ("--altitude", "--temperature")),
    (("--wind-from", "W", "--pressure", "1atm"), ("--pressure", "--wind-from")),
])
def test_joint_constraints_name_every_option_involved(options, flags):
    line = refused("fall", "--height", "100", "--lat", "45", *options)
    named = line.split(": error: ", 1)[1].split(": ", 1)[0]
    assert set(named.split(", ")) == set(flags), line


@pytest.mark.parametrize("option, text, words", [
    ("--drag", "G8", "G1, G7"), ("--material", "leed", "did you mean lead"), ("--cd", "0.4m", "no unit"),
    ("--temperature", "15x", "15°C"), ("--temperature", "-300C", "absolute zero"),
    ("--pressure", "5m", "wrong dimension"), ("--bc", "3m", "wrong dimension"),
    ("--altitude", "40km", "32 km"), ("--diameter", "-1", "out of range"), ("--wind", "-3", "out of range"),
])
def test_a_bad_value_names_its_option(option, text, words):
    body = ("--drag", "G7", "--bc", "0.2") if option in ("--drag", "--bc") else ("--diameter", "0.1", "--material",
                                                                                "lead")
    given = dict(zip(body[::2], body[1::2]))
    given[option] = text
    if option == "--cd":
        given = {"--diameter": "0.1", "--mass": "1", "--cd": text}
    args = [x for pair in given.items() for x in pair]
    line = refused("fall", "--height", "100", "--lat", "45", *args)
    assert f"error: {option}: " in line and words in line, line


def test_launch_refuses_what_has_no_meaning():
    assert "--angle, --distance" in refused("launch", "--speed", "800", "--lat", "45", "--angle", "1",
                                           "--distance", "1000")
    assert "--lofted, --distance" in refused("launch", "--speed", "800", "--lat", "45", "--angle", "1", "--lofted")
    line = refused("launch", "--height", "100", "--lat", "45", "--diameter", "0.1", "--material", "lead")
    assert "--height, --diameter, --material" in line and "--angle 90" in line
    line = refused("launch", "--speed", "100", "--lat", "45", "--distance", "5km")
    assert "--distance" in line and "reach" in line


# ── launch: the zeroed elevation, the budget ───────────────────────────────

RIFLE = ("launch", "--speed", "800", "--lat", "45", "--distance", "1000", "--drag", "G7", "--bc", "0.243")


def test_a_rifle_zeroed_at_1000_m():
    out = record(*RIFLE)
    for key in LAUNCH_AIR_KEYS:
        assert isinstance(out[key], float) and math.isfinite(out[key]), key
    assert out["range_air_m"] == pytest.approx(1000.0, abs=1e-6)
    assert out["distance_m"] == 1000.0
    # the numbers (py-ballisticcalc's are checked in the core's tests): ~2.03 s, ~8.8 cm
    assert out["flight_time_air_s"] == pytest.approx(2.03, rel=0.02)
    assert out["right_air_m"] == pytest.approx(0.088, rel=0.02)
    lofted = record(*RIFLE, "--lofted")
    assert lofted["angle_deg"] > 45 > out["angle_deg"]
    assert lofted["range_air_m"] == pytest.approx(1000.0, abs=1e-6)


def test_the_zeroed_elevation_in_vacuum_is_the_flat_formula():
    out = record("launch", "--speed", "100", "--lat", "45", "--distance", "500", "--g", "9.8")
    assert out["angle_deg"] == pytest.approx(math.degrees(math.asin(9.8 * 500 / 100 ** 2)) / 2, rel=1e-14)
    assert out["range_m"] == pytest.approx(500.0, rel=1e-12)
    high = record("launch", "--speed", "100", "--lat", "45", "--distance", "500", "--g", "9.8", "--lofted")
    assert high["angle_deg"] == pytest.approx(90 - out["angle_deg"], rel=1e-14)
    assert "air_m" not in " ".join(out)


def test_the_budget_adds_up_and_its_vertical_part_ignores_the_azimuth():
    shots = [record("launch", "--speed", "800", "--angle", "1", "--lat", "45", "--azimuth", z, "--drag", "G7",
                    "--bc", "0.243") for z in ("N", "E", "S", "W")]
    for out in shots:
        for change in ("right", "downrange"):
            parts = [out[f"{change}_air_{p}_m"] for p in ("vertical_rotation", "horizontal_rotation", "rest")]
            assert sum(parts) == pytest.approx(out[f"{change}_air_m"], rel=1e-12, abs=1e-15)
        # the lateral drift: to first order, the two parts; the rest (second order, the centrifugal terms)
        # is small beside them (under 1 % for this shot)
        assert abs(out["right_air_rest_m"]) < 1e-2 * abs(out["right_air_m"])
    vertical = [out["right_air_vertical_rotation_m"] for out in shots]
    assert max(vertical) / min(vertical) - 1 < 0.01  # ω sin λ: the same drift right in every direction of fire
    horizontal = [out["downrange_air_horizontal_rotation_m"] for out in shots]
    assert horizontal[1] > 0 > horizontal[3]  # Eötvös: east flies longer, west shorter


def test_the_budget_table_and_its_note():
    table = " ".join(ok(*RIFLE).stdout.split())
    for row in ("lateral deflection: from ω sin λ", "lateral deflection: from ω cos λ",
                "change of range: rest (2nd order in ω)"):
        assert row in table
    assert "does the direction of fire matter?" in table
    assert "ω sin λ dominates" in table
    assert "vs air, spherical" in " ".join(table.split())
    assert "the other columns are in vacuum" in " ".join(table.split())


def test_without_a_body_the_table_says_vacuum():
    for args in (("fall", "--height", "100", "--lat", "45"), ("launch", "--speed", "100", "--angle", "45", "--lat",
                                                               "45"), ("range", "--speed", "100", "--lat", "45")):
        table = " ".join(ok(*args).stdout.split())
        assert "every model here is in vacuum" in table
        assert "air, spherical Earth" not in table


def test_range_with_air():
    out = record("range", "--speed", "800", "--lat", "45", "--drag", "G1", "--bc", "0.5")
    for key in RANGE_AIR_KEYS:
        assert math.isfinite(out[key]), key
    assert out["range_air_m"] < 0.2 * out["range_m"]  # the shell falls far short of its vacuum range


# ── warnings ───────────────────────────────────────────────────────────────

def test_a_light_ball_reaches_terminal_speed():
    out = record("fall", "--height", "300", "--lat", "45", "--diameter", "0.04", "--mass", "2.7g")
    assert any("terminal speed" in w for w in out["warnings"])
    assert out["terminal_fraction_air"] > 0.99
    quiet = record("fall", "--height", "10", "--lat", "45", "--diameter", "0.04", "--material", "lead")
    assert not any("terminal" in w for w in quiet["warnings"])


def test_a_fast_sphere_warns_of_mach_and_reynolds():
    out = record("launch", "--speed", "600", "--angle", "30", "--lat", "45", "--diameter", "0.3", "--material",
                 "iron")
    assert any("Mach" in w for w in out["warnings"])
    assert any("Reynolds number" in w for w in out["warnings"])
    bullet = record("launch", "--speed", "800", "--angle", "1", "--lat", "45", "--drag", "G7", "--bc", "0.243")
    assert not any("Mach" in w or "Reynolds" in w for w in bullet["warnings"])


def test_above_the_ceiling_is_a_status_not_a_number():
    shell = ("launch", "--speed", "2000", "--angle", "80", "--lat", "45", "--drag", "G1", "--bc", "20")
    out = record(*shell)
    assert any("32 km ceiling" in w for w in out["warnings"])
    assert out["right_air_m"] is None or math.isnan(out["right_air_m"])
    result = ok(*shell)
    assert "32 km ceiling" in result.stderr


# ── sweeps, --input, the Python API ────────────────────────────────────────

def test_a_sweep_of_bodies_is_one_call_per_variant():
    lines = ok("fall", "--height", "100", "--lat", "45", "--diameter", "0.01,0.1", "--material", "steel",
               "--json").stdout.splitlines()
    records = [json.loads(x) for x in lines]
    assert [r["diameter_m"] for r in records] == [0.01, 0.1]
    assert records[0]["fall_time_air_s"] > records[1]["fall_time_air_s"]  # the small ball feels the air more


def test_input_columns_are_the_options(tmp_path):
    path = tmp_path / "balls.csv"
    path.write_text("height,lat,diameter,material,mass,drag,bc,wind,wind_from,label\n"
                    "100,45,0.1,steel,,,,,,a\n"
                    "100,45,,,,,,,,b\n"
                    "50,-45,1in,,50g,,,3,W,c\n"
                    "10,0,0.1,unobtainium,,,,,,d\n"
                    "80,45,,,,G7,0.3,,,e\n")
    result = run("fall", "--input", str(path), "--json")
    assert result.exit_code == 1  # a row was refused: it has an error record, the others their results
    lines = [json.loads(x) for x in result.stdout.splitlines()]
    assert [x.get("label") for x in lines] == ["a", "b", "c", "d", "e"]
    assert "east_air_m" in lines[0] and "east_air_m" not in lines[1]
    assert lines[2]["wind_from_deg"] == 270.0 and lines[2]["mass_kg"] == 0.05
    assert lines[4]["drag"] == "G7"
    assert "unobtainium" in json.dumps(lines[3])
    direct = record("fall", "--height", "100", "--lat", "45", "--diameter", "0.1", "--material", "steel")
    assert lines[0]["east_air_m"] == direct["east_air_m"]


def test_the_api_takes_the_same_keywords():
    result = rf.fall(height=158.5, lat="50°53'12.5\"N", diameter="2.54 cm", material="lead", wind=2, wind_from="SW")
    cli = record("fall", *REICH, "--diameter", "2.54cm", "--material", "lead", "--wind", "2", "--wind-from", "SW")
    for key in FALL_AIR_KEYS:
        assert getattr(result, key) == cli[key]
    shot = rf.launch(speed=800, lat=45, distance="1 km", drag="G7", bc=0.243, azimuth=[0, 90])
    assert shot.angle_deg.shape == (2,) and shot.range_air_m == pytest.approx([1000.0, 1000.0], abs=1e-6)
    with pytest.raises(ValueError, match="--drag, --bc"):
        rf.fall(height=1, lat=1, bc=0.3)
    assert "wind_from" in str(__import__("inspect").signature(rf.fall))


def test_a_vacuum_one_liner_does_not_load_the_air():
    probe = ("import sys; sys.argv=['rotframe','fall','--height','100','--lat','45'];"
             "from rotframe.cli.entry import main\ntry:\n main()\nexcept SystemExit: pass\n"
             "sys.stderr.write('AIR ' + str('rotframe.core.air' in sys.modules))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=900)
    assert done.stderr.strip().endswith("AIR False")


# ── pictures ───────────────────────────────────────────────────────────────

def test_the_pictures_show_air_beside_vacuum_and_the_budget():
    from rotframe.figures import figure_for

    shot = rf.launch(speed=800, lat=45, distance=1000, drag="G7", bc=0.243)
    figure = figure_for(shot._report)
    titles = [p.title for p in figure.panels]
    assert titles[:2] == ["Side view", "Top view (lateral on its own scale)"]
    assert any(t.startswith("Budget of the rotation") for t in titles)
    side = figure.panels[0]
    labels = [s.label for s in side.series]
    assert labels[:2] == ["air, spherical Earth", "exact, spherical Earth"] and "exact, uniform g" in labels
    assert [s.model for s in side.series if s.trusted] == ["air"]  # the vacuum models beside it, not trusted
    # the rotating flight lands at the zeroed km plus the rotation's change of range
    assert side.series[0].x[-1] == pytest.approx((1000.0 + shot.downrange_air_m) / 1000, rel=1e-6)
    drop = figure_for(rf.fall(height=100, lat=45, diameter=0.05, material="wood")._report)
    assert drop.panels[0].series[0].label == "air, spherical Earth"
    from rotframe.figures import LENGTH_UNITS

    unit = drop.panels[0].xlabel.split("(")[-1].rstrip(")")
    assert drop.panels[0].series[0].x[-1] * dict((n, f) for f, n in LENGTH_UNITS)[unit] == pytest.approx(
        rf.fall(height=100, lat=45, diameter=0.05, material="wood").east_air_m, rel=1e-6)


# ── history ────────────────────────────────────────────────────────────────

def test_history_gives_the_air_where_the_sources_give_the_balls():
    from rotframe.experiments import find

    hall = record("history", "hall")
    assert "2.54 cm bronze" in hall["balls"]
    direct = record("fall", "--height", find("hall")["height"], "--lat", find("hall")["latitude"],
                    "--diameter", "2.54 cm", "--material", "bronze")
    for key in ("east_air_m", "south_air_m", "fall_time_air_s"):
        assert hall[key] == direct[key], key
    assert hall["fall_time_air_s"] > hall["fall_time_sphere_s"]
    table = " ".join(ok("history", "hall").stdout.split())
    assert "the balls as the sources describe them" in table


@pytest.mark.parametrize("name", ["reich", "guglielmini", "hamburg", "schlebusch"])
def test_history_without_the_balls_has_no_air_column_but_says_what_air_does(name):
    out = record("history", name)
    assert "east_air_m" not in out and "fall_time_air_s" not in out
    assert out["fall_time_air_example_s"] > out["fall_time_sphere_s"]
    table = " ".join(ok("history", name).stdout.split())
    assert "an illustration, not this experiment's ball" in table
    assert "air, spherical Earth" not in table  # no empty air column


def test_the_demo_stays_in_vacuum():
    from rotframe.cli.demo import demo_reports
    from rotframe.commands.history import ILLUSTRATE

    reich = next(r for r in demo_reports() if r.command.name == "history").parts[0].record(0)
    assert reich["fall_time_air_example_s"] is None
    assert ILLUSTRATE.get() is True  # restored after the demo


def test_reichs_lesson_a_longer_fall_almost_the_same_deflection():
    out = record("history", "reich")
    longer = out["fall_time_air_example_s"] / out["fall_time_sphere_s"] - 1
    assert 0.03 < longer < 0.04  # docs/physics.md: 5.88 s instead of 5.69 s
    assert abs(out["east_air_example_m"] / out["east_sphere_m"] - 1) < 1e-3


def test_the_balls_data_says_what_each_source_says():
    from rotframe.experiments import experiments

    for record_ in experiments():
        if record_["kind"] != "fall":
            continue
        balls = record_["balls"]
        for field in ("material_original", "diameter_original", "mass_original", "note"):
            assert balls[field].strip(), (record_["id"], field)
        for field in ("diameter", "material", "mass"):
            if not balls[field]:
                assert "not stated" in balls[f"{field}_original"] or field == "mass" and "Loth" in balls[
                    "mass_original"] or field == "material" and balls["material_original"], (record_["id"], field)
        if balls["material"]:
            assert balls["material"] in drag.MATERIALS
        if any(balls[f] for f in ("diameter", "material", "mass")):
            assert balls["source"] in {s["key"] for s in record_["source"]}
