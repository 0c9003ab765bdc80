"""rotframe.parsing on its own: the input contract (docs: /spec/cli.md, "Input"),
units in sweeps, grids that are really degrees:minutes:seconds, azimuths, the
unit table, and that every reader's work grows linearly with its text and that
nothing but InputError ever escapes."""

from __future__ import annotations

import decimal
import json
import math
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from rotframe import parsing
from rotframe.errors import InputError
from rotframe.parsing import (ACCELERATION, ANGLE, ANGULAR_VELOCITY, LENGTH, MASS, MAX_TEXT_LENGTH, MAX_UNIT_FACTORS,
                              MAX_VALUE_LENGTH, SPEED, TIME, Sweep, parse_azimuth, parse_latitude, parse_quantity,
                              parse_sweep, parse_vector, quantity_parser)

LENGTHS = quantity_parser(LENGTH)


def refused(call, *args) -> InputError:
    with pytest.raises(InputError) as caught:
        call(*args)
    error = caught.value
    assert "\n" not in str(error) and str(error).encode("utf-8")
    return error


# ── the contract ────────────────────────────────────────────────────────────

DMS = 48 + 51 / 60 + 24 / 3600
LATITUDES_ACCEPTED = [
    ("45", 45.0), ("-33.87", -33.87), ("45N", 45.0), ("33.87S", -33.87), ("N45", 45.0), ("45.5°N", 45.5),
    ("48°51'24\"N", DMS), ("48d51m24sN", DMS), ("48 51 24 N", DMS), ("-0°30'", -0.5), ("90S", -90.0), ("0", 0.0),
    ("48°51′24″N", DMS), ("48 51 24", DMS), ("48 51 24 S", -DMS), ("S 33.87", -33.87), ("+45", 45.0),
    ("−45", -45.0), (" 45N ", 45.0), ("45 ° 30 ' N", 45.5), ("48d51m24s", DMS), ("45º", 45.0),
    # numbers as programs write them (JSON, Python's repr)
    ("1e-05", 1e-05), ("4.5E1", 45.0), ("-9e1", -90.0), ("0.0", 0.0), ("45.", 45.0), (".5", 0.5),
]
LATITUDES_REFUSED = ["95", "45E", "N45S", "45°61'", "-45S", "1e2", "0x10", "", "north", "45°30'60\"", "90.5",
                     "90°30'", "45.5°30'", "45°30.5'20\"", "nan", "inf", "1e999", "45W", "4 5 6 7", "45NN", "١٢",
                     "1_0", "45°-30'", "N", "°", "45 deg E"]


@pytest.mark.parametrize("text, degrees", LATITUDES_ACCEPTED)
def test_latitude_formats(text, degrees):
    assert parse_latitude(text) == pytest.approx(degrees, rel=1e-15, abs=0)


@pytest.mark.parametrize("text", LATITUDES_REFUSED)
def test_latitudes_refused_with_what_is_accepted(text):
    error = refused(parse_latitude, text, "--lat")
    assert error.option == "--lat"
    assert "45N" in error.message  # says what is accepted


def test_latitude_in_exponent_notation_stays_within_the_poles():  # fix 4
    assert parse_latitude(json.dumps(0.00001)) == 1e-05  # JSON writes 1e-05
    assert parse_latitude(repr(-1.5e-7)) == -1.5e-7
    assert "beyond the pole" in refused(parse_latitude, "9.1e1").message


@settings(max_examples=300, deadline=None)
@given(degrees=st.integers(0, 89), minutes=st.integers(0, 59), seconds=st.integers(0, 59),
       south=st.booleans(), style=st.sampled_from(["symbols", "primes", "letters", "spaces", "prefix", "signed"]))
def test_every_dms_spelling_reads_the_same(degrees, minutes, seconds, south, style):
    hemisphere = "S" if south else "N"
    text = {
        "symbols": f"{degrees}°{minutes}'{seconds}\"{hemisphere}",
        "primes": f"{degrees}° {minutes}′ {seconds}″ {hemisphere}",
        "letters": f"{degrees}d{minutes}m{seconds}s{hemisphere}",
        "spaces": f"{degrees} {minutes} {seconds} {hemisphere}",
        "prefix": f"{hemisphere}{degrees}°{minutes}'{seconds}\"",
        "signed": f"{'-' if south else ''}{degrees}°{minutes}'{seconds}\"",
    }[style]
    expected = degrees + minutes / 60 + seconds / 3600
    assert parse_latitude(text) == pytest.approx(-expected if south else expected, rel=1e-15, abs=1e-300)


@settings(max_examples=200, deadline=None)
@given(st.floats(min_value=-90, max_value=90))
def test_any_float_as_python_or_json_writes_it_is_a_latitude(value):
    assert parse_latitude(repr(value)) == value
    assert parse_latitude(json.dumps(value)) == value


@settings(max_examples=100, deadline=None)
@given(st.floats(allow_nan=True, allow_infinity=True).filter(lambda v: not abs(v) <= 90))
def test_floats_beyond_the_poles_are_refused(value):
    refused(parse_latitude, repr(value), "--lat")


QUANTITIES = [
    ("100ft", LENGTH, 30.48), ("0.3 km", LENGTH, 300.0), ("67m", LENGTH, 67.0), ("300km/h", SPEED, 300 / 3.6),
    ("200mph", SPEED, 89.408), ("24h", TIME, 86400.0), ("90min", TIME, 5400.0), ("1e3km", LENGTH, 1e6),
    ("12 in", LENGTH, 0.3048), ("1 yd", LENGTH, 0.9144), ("1 mi", LENGTH, 1609.344), ("1 nmi", LENGTH, 1852.0),
    ("1 cm", LENGTH, 0.01), ("1 mm", LENGTH, 0.001), ("1 µm", LENGTH, 1e-6), ("1 μm", LENGTH, 1e-6),
    ("1 um", LENGTH, 1e-6), ("2 feet", LENGTH, 0.6096), ("1 paris_foot", LENGTH, 0.32484),
    ("144 paris_line", LENGTH, 0.32484), ("1 toise", LENGTH, 6 * 0.32484), ("3 kft", LENGTH, 914.4),
    ("1 s", TIME, 1.0), ("1 day", TIME, 86400.0), ("2 days", TIME, 172800.0), ("5 hrs", TIME, 18000.0),
    ("3 ms", TIME, 0.003), ("1 sidereal_day", TIME, 86164.09053083288),
    ("10 knot", SPEED, 18520 / 3600), ("10 kt", SPEED, 18520 / 3600), ("1 m/s", SPEED, 1.0), ("5 fps", SPEED, 1.524),
    ("90 deg", ANGLE, 90.0), ("45°", ANGLE, 45.0), ("1 rad", ANGLE, 180 / math.pi), ("60 arcmin", ANGLE, 1.0),
    ("3600 arcsec", ANGLE, 1.0), ("1 rev", ANGLE, 360.0), ("0.25 turn", ANGLE, 90.0),
    ("500g", MASS, 0.5), ("3lb", MASS, 1.36077711), ("16 oz", MASS, 0.45359237), ("2 kg", MASS, 2.0),
    ("1 t", MASS, 1000.0),
    ("32.2ft/s^2", ACCELERATION, 9.81456), ("9.81 m/s²", ACCELERATION, 9.81), ("9.81 m/s**2", ACCELERATION, 9.81),
    ("9.81 m·s⁻²", ACCELERATION, 9.81), ("980 gal", ACCELERATION, 9.8), ("980 Gal", ACCELERATION, 9.8),
    ("1 mGal", ACCELERATION, 1e-5), ("1 g0", ACCELERATION, 9.80665), ("32.2 ft/s/s", ACCELERATION, 9.81456),
    ("15deg/h", ANGULAR_VELOCITY, 15 * math.pi / 180 / 3600), ("1 rpm", ANGULAR_VELOCITY, 2 * math.pi / 60),
    ("1 rev/day", ANGULAR_VELOCITY, 2 * math.pi / 86400), ("7e-5 1/s", ANGULAR_VELOCITY, 7e-5),
    ("7e-5 rad/s", ANGULAR_VELOCITY, 7e-5), ("100", LENGTH, 100.0), ("-1e-300", LENGTH, -1e-300),
]


# pytest.param ids, not ids=[...]: pytest re-escapes an ids= list's non-ASCII ids at every
# collection in one process (µ, °, ² twice escaped), and mutmut's forked workers, collecting
# again, could not find these tests (docs/mutation-readers.md, "suspicious").
@pytest.mark.parametrize("text, kind, si", [pytest.param(*q, id=q[0]) for q in QUANTITIES])
def test_quantities_convert(text, kind, si):
    assert parse_quantity(text, "--x", kind) == pytest.approx(si, rel=1e-15)


def test_conversions_are_decimal_exact():
    assert parse_quantity("100ft", "--height", LENGTH) == 30.48
    assert parse_quantity("200mph", "--speed", SPEED) == 89.408
    assert parse_quantity("32.2ft/s^2", "--g", ACCELERATION) == 9.81456
    assert parse_sweep("10:100:10 ft", "--height", LENGTHS)[-1] == 30.48


UNITS = {"ft": "0.3048", "in": "0.0254", "yd": "0.9144", "mi": "1609.344", "nmi": "1852", "km": "1000", "cm": "0.01",
         "mm": "0.001", "µm": "0.000001", "m": "1", "paris_foot": "0.32484"}


@settings(max_examples=300, deadline=None)
@given(number=st.decimals(min_value=-10 ** 12, max_value=10 ** 12, allow_nan=False, allow_infinity=False, places=6),
       unit=st.sampled_from(sorted(UNITS)), space=st.sampled_from(["", " ", "  "]))
def test_lengths_convert_like_decimal_arithmetic(number, unit, space):
    text = f"{number}{space}{unit}"
    assert parse_quantity(text, "--height", LENGTH) == float(number * decimal.Decimal(UNITS[unit]))


@pytest.mark.parametrize("text, kind", [("3 s", LENGTH), ("10 m/s", LENGTH), ("9.8 m", ACCELERATION),
                                        ("100 kg", SPEED), ("5 m", TIME), ("3 m", MASS), ("1 m*m", LENGTH),
                                        ("1 s", ANGULAR_VELOCITY)])
def test_wrong_dimension_refused(text, kind):
    error = refused(parse_quantity, text, "--x", kind)
    assert "wrong dimension" in error.message and kind.examples in error.message


@pytest.mark.parametrize("text, unit", [("5 parsecs/s", "parsecs"), ("3 Hz", "Hz"), ("1 furlong", "furlong"),
                                        ("1 kgs", "kgs"), ("10 m2", "m2"), ("1 °C", "°C")])
def test_unknown_units(text, unit):
    error = refused(parse_quantity, text, "--x", LENGTH)
    assert f"unknown unit {unit!r}" in error.message and LENGTH.examples in error.message


@pytest.mark.parametrize("text", ["abc", "9**9**9 m", "2**999 m", "1_000", "nan", "inf", "-inf", "Infinity", "1e999",
                                  "1e999 m", "-1e999 km", "1e" + "9" * 100, "", " ", "m", "10 m s", "10 m^10",
                                  "10 m^", "10 m/", "10 /m", "10 (m)", "0x10", "1,5", "10 m ** 2 ** 2", "7e-5/s",
                                  "١٢", "½", "10 m⁻", "10 m²²"])
def test_quantities_refused(text):
    error = refused(parse_quantity, text, "--height", LENGTH)
    assert LENGTH.examples in error.message


# ── fix 1: the observed super-linear inputs, and the limits ─────────────────


def test_observed_slow_latitude_is_refused_at_once():
    text = "1" * 800 + "x"  # took 13 s (cubic backtracking)
    before = parsing._Scanner.steps
    error = refused(parse_latitude, text, "--lat")
    assert "too long" in error.message and str(MAX_VALUE_LENGTH) in error.message
    assert parsing._Scanner.steps == before  # refused before any scanning
    within = "1" * (MAX_VALUE_LENGTH - 1) + "x"
    before = parsing._Scanner.steps
    assert "cannot read" in refused(parse_latitude, within, "--lat").message
    assert parsing._Scanner.steps - before <= 10 * len(within)


def test_observed_slow_height_is_refused_at_once():
    error = refused(parse_quantity, "1" * 30_000 + "!", "--height", LENGTH)  # took 47 s
    assert "too long" in error.message
    within = "1" * (MAX_VALUE_LENGTH - 1) + "!"
    before = parsing._Scanner.steps
    refused(parse_quantity, within, "--height", LENGTH)
    assert parsing._Scanner.steps - before <= 10 * len(within)


def test_observed_long_unit_name_is_refused():
    assert "too long" in refused(parse_quantity, "1 " + "a" * 40_000, "--height", LENGTH).message  # took 12 s
    assert "at most 40 characters" in refused(parse_quantity, "1 " + "a" * 150, "--height", LENGTH).message


def test_observed_deep_unit_product_is_refused_without_recursion():
    text = "1 " + "*".join(["m"] * 1000)  # pint's parser ended in RecursionError
    assert "too long" in refused(parse_quantity, text, "--height", LENGTH).message
    short = "1 " + "*".join(["m"] * (MAX_UNIT_FACTORS + 1))
    assert f"at most {MAX_UNIT_FACTORS} unit names" in refused(parse_quantity, short, "--height", LENGTH).message
    most = "1 " + "/".join(["m"] + ["s"] * (MAX_UNIT_FACTORS - 1))  # m/s/s/s/s/s/s/s: eight names
    assert parse_quantity(most, "--x", parsing.Kind("meter / second ** 7", "m/s^7")) == 1.0


def test_limits():
    assert MAX_VALUE_LENGTH == 200 and MAX_TEXT_LENGTH == 65_536 and MAX_UNIT_FACTORS == 8
    longest_list = ",".join(["1"] * (MAX_TEXT_LENGTH // 2))  # 65 535 characters: 32 768 items
    assert len(parse_sweep(longest_list, "--height", LENGTHS)) == MAX_TEXT_LENGTH // 2
    assert "too long" in refused(parse_sweep, longest_list + ",1", "--height", LENGTHS).message
    assert "too long" in refused(parse_vector, "1," * 400 + "1", "--velocity", SPEED).message
    assert "too long" in refused(parse_azimuth, " " * 300 + "N", "--azimuth").message


# ── fix 2: units in sweeps ──────────────────────────────────────────────────


@pytest.mark.parametrize("text, expected", [
    ("10:100:10 ft", [0.3048 * 10 * i for i in range(1, 11)]),      # a unit at the end applies to the grid
    ("10ft:100ft:10ft", [0.3048 * 10 * i for i in range(1, 11)]),   # on every part: each converted
    ("10,20 ft", [3.048, 6.096]),                                     # a unit on the last item applies to all
    ("10 ft, 20 ft", [3.048, 6.096]),
    ("100ft,0.3 km", [30.48, 300.0]),                                 # every item its own unit
    ("1km:2000m:500m", [1000.0, 1500.0, 2000.0]),
    ("100:10:-30 ft", [30.48, 21.336, 12.192, 3.048]),
    ("10,20,30", [10.0, 20.0, 30.0]),
])
def test_units_in_sweeps(text, expected):
    values = parse_sweep(text, "--height", LENGTHS)
    assert isinstance(values, Sweep) and values == pytest.approx(expected, rel=1e-15)


def test_grid_with_a_unit_is_exact_like_a_single_value():
    grid = parse_sweep("10:100:10 ft", "--height", LENGTHS)
    assert grid == [parse_quantity(f"{10 * i} ft", "--height", LENGTH) for i in range(1, 11)]
    assert len(grid) == 10 and grid[0] == 3.048 and grid[-1] == 30.48  # was 30 cases from 10 m


@pytest.mark.parametrize("text", ["10ft,20", "10,20ft,30ft", "10ft,20,30", "10:100ft:10", "10ft:100:10",
                                  "10:100ft:10ft", "10ft:100:10ft"])
def test_units_on_some_items_only_are_refused(text):
    message = refused(parse_sweep, text, "--height", LENGTHS).message
    assert "write the unit once at the end" in message and "or on every item" in message


def test_units_in_azimuth_sweeps_and_vectors():
    assert parse_sweep("0,90 deg", "--azimuth", parse_azimuth) == [0.0, 90.0]
    assert parse_sweep("N,E,0.5 rad", "--azimuth", parse_azimuth) == pytest.approx([0.0, 90.0, 28.64788975654116])
    assert parse_sweep("0:360:90", "--azimuth", parse_azimuth) == [0.0, 90.0, 180.0, 270.0, 360.0]
    assert parse_sweep("360:0:-90", "--azimuth", parse_azimuth) == [360.0, 270.0, 180.0, 90.0, 0.0]
    assert parse_vector("0,100,0 km/h", "--velocity", SPEED) == pytest.approx((0.0, 100 / 3.6, 0.0), rel=1e-15)
    assert parse_vector("1 m/s,2 km/h,3mph", "--velocity", SPEED) == pytest.approx((1, 2 / 3.6, 1.34112), rel=1e-15)
    assert "once at the end" in refused(parse_vector, "0,100 km/h,0", "--velocity", SPEED).message


def test_hemispheres_on_some_latitudes_only_are_refused():
    assert parse_sweep("45S,50S", "--lat", parse_latitude) == [-45.0, -50.0]
    assert parse_sweep("45N,50", "--lat", parse_latitude) == [45.0, 50.0]  # north either way
    assert parse_sweep("0,45S", "--lat", parse_latitude) == [0.0, -45.0]
    assert parse_sweep("-45,50S", "--lat", parse_latitude) == [-45.0, -50.0]
    message = refused(parse_sweep, "45,50S", "--lat", parse_latitude).message  # 45N and 50S, or both south?
    assert "hemisphere on every item" in message


# ── fix 3: grids that are degrees:minutes:seconds, decimal commas ───────────


def test_dms_written_as_a_grid_is_refused_with_its_reading():
    message = refused(parse_sweep, "48:50:46", "--lat", parse_latitude).message  # was one case at 48°
    assert "exceeds the span" in message
    assert "for 48°50′46″ write 48°50'46\"N or '48 50 46'" in message
    assert "for 48°50′ write 48°50'N or '48 50'" in refused(parse_sweep, "48:50", "--lat", parse_latitude).message
    assert "48°50′46″S" in refused(parse_sweep, "48:50:46S", "--lat", parse_latitude).message


def test_grid_step_beyond_its_span_is_refused():
    message = refused(parse_sweep, "10:20:30", "--height", LENGTHS).message
    assert "STEP 30 exceeds the span from 10 to 20" in message
    assert parse_sweep("10:20:10", "--height", LENGTHS) == [10.0, 20.0]
    assert parse_sweep("45:45:1", "--height", LENGTHS) == [45.0]  # a zero span is one case


def test_zero_span_latitude_grid_that_reads_as_dms_gets_a_note():
    sweep = parse_sweep("48:48:30", "--lat", parse_latitude)
    assert sweep == [48.0] and "48°48′30″" in sweep.notes[0]
    assert parse_sweep("-90:90:15", "--lat", parse_latitude).notes == []


def test_decimal_comma_note():
    sweep = parse_sweep("48,85", "--lat", parse_latitude)
    assert sweep == [48.0, 85.0]
    assert sweep.notes == ["'48,85' is read as two latitudes, 48° and 85°; for 48.85° write a point"]
    for clear in ("48, 85", "48.5,85", "45N,50N", "90,5", "10,20,30", "100,5"):
        if clear == "100,5":
            refused(parse_sweep, clear, "--lat", parse_latitude)
        else:
            assert parse_sweep(clear, "--lat", parse_latitude).notes == [], clear
    assert parse_sweep("48,85", "--height", LENGTHS).notes == []  # only latitudes


def test_sweep_type_and_single_values():
    assert parse_sweep("45", "--lat", parse_latitude) == 45.0 and not isinstance(parse_sweep("45", "--x", LENGTHS),
                                                                                   list)
    sweep = parse_sweep("1,2", "--height", LENGTHS)
    assert isinstance(sweep, list) and isinstance(sweep, Sweep) and sweep.notes == [] and sweep == [1.0, 2.0]
    assert Sweep([1.0], ["a note"]).notes == ["a note"]


@pytest.mark.parametrize("text, expected", [
    ("0.1:0.5:0.1", [0.1, 0.2, 0.3, 0.4, 0.5]), ("0:1:0.25", [0.0, 0.25, 0.5, 0.75, 1.0]),
    ("0:50:20", [0.0, 20.0, 40.0]), ("1e-3:3e-3:1e-3", [0.001, 0.002, 0.003]),
    ("0:1:0.3333333333", [0.0, 0.3333333333, 0.6666666666, 1.0]),  # STOP on the grid to rounding
    ("90:0:-45", [90.0, 45.0, 0.0]),
])
def test_grids(text, expected):
    assert parse_sweep(text, "--height", LENGTHS) == expected


@pytest.mark.parametrize("text, words", [("1,,2", "empty item"), ("1:10", "START:STOP:STEP"),
                                         ("10:1:1", "lead from START to STOP"), ("1:10:0", "non-zero"),
                                         ("1:100000000:1", "at most"), ("-1e308:1e308:1e-300", "at most"),
                                         ("1:2:3:4", "START:STOP:STEP"), (",", "empty item"), (":", "START")])
def test_bad_sweeps(text, words):
    assert words in refused(parse_sweep, text, "--height", LENGTHS).message


# ── fix 5: azimuths ─────────────────────────────────────────────────────────


@pytest.mark.parametrize("text, degrees", [("0", 0.0), ("360", 360.0), ("90", 90.0), ("-0", 0.0), ("N", 0.0),
                                           ("nne", 22.5), ("Ne", 45.0), ("NNW", 337.5), ("w", 270.0),
                                           ("45deg", 45.0), ("45°", 45.0), ("1.5rad", 1.5 * 180 / math.pi),
                                           ("0.5 turn", 180.0), (" E ", 90.0)])
def test_azimuths(text, degrees):
    assert parse_azimuth(text) == pytest.approx(degrees, rel=1e-15)


@pytest.mark.parametrize("text", ["370", "-10", "360.0001", "7 rad", "up", "NEE", "100 m", "N E", "", "nan", "NxE"])
def test_azimuths_refused(text):
    message = refused(parse_azimuth, text, "--azimuth").message
    assert "0 to 360" in message and "compass point" in message


# ── fix 6: the unit table ───────────────────────────────────────────────────


def test_unit_table_is_what_pint_reads_in_units_txt():
    with open(parsing.TABLE_FILE, encoding="utf-8") as handle:
        stored = handle.read()

    def entries(text):
        return [line for line in text.splitlines() if not line.startswith("#")]

    assert entries(stored) == entries(parsing._unit_table_text()), \
        "units_table.txt is stale: run python -m rotframe.parsing --write-unit-table"


def test_names_outside_the_table_are_asked_of_pint(monkeypatch):
    parsing._resolve("meter")  # loads the table
    assert "kft" not in parsing._table and "ft" in parsing._table
    assert parse_quantity("3 kft", "--x", LENGTH) == 914.4
    assert parse_quantity("1 Mm", "--x", LENGTH) == 1e6
    # with no usable table (units.txt edited, not regenerated) pint reads every name, with the same results
    monkeypatch.setattr(parsing, "_table", {})
    monkeypatch.setattr(parsing, "_table_names", None)
    monkeypatch.setattr(parsing, "_resolved", {})
    assert parse_quantity("100ft", "--x", LENGTH) == 30.48
    assert parse_quantity("32.2ft/s^2", "--x", ACCELERATION) == 9.81456
    assert "unknown unit" in refused(parse_quantity, "1 parsec", "--x", LENGTH).message


PROBE = """
import sys
from rotframe import parsing
values = [parsing.parse_quantity(t, "--x", parsing.LENGTH) for t in sys.argv[1:]]
print(sorted(m for m in ("pint", "numpy", "scipy") if m in sys.modules), values)
"""


def _probe(*texts):
    done = subprocess.run([sys.executable, "-c", PROBE, *texts], capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_common_units_need_no_pint_and_others_no_numpy():
    assert _probe("100ft", "0.3 km", "2 mi", "5 µm") == "[] [30.48, 300.0, 3218.688, 5e-06]"
    assert _probe("3 kft") == "['pint'] [914.4]"  # pint read it, without its NumPy integration


# ── fix 7: linear work, and only InputError escapes ─────────────────────────

PIECES = ["1", "9", "0", ".", "e", "E", "-", "+", "−", "°", "'", '"', "′", "″", "d", "m", "s", "N", "S", "n",
          " ", "*", "/", "^", "**", "²", "⁻", "ft", "km/h", "m*", "1/", ",", ":", "1:", "1,", "(", ")", "µ", "_",
          "deg", "x", "!", "\x00", "\udcff", "\t", "NNE", "1e", "e5", "45N", "48 ", "m/s"]


def _readers():
    return {
        "latitude": lambda t: parse_latitude(t, "--lat"),
        "quantity": lambda t: parse_quantity(t, "--height", LENGTH),
        "unit": lambda t: parse_quantity("1 " + t, "--g", ACCELERATION),
        "azimuth": lambda t: parse_azimuth(t, "--azimuth"),
        "sweep": lambda t: parse_sweep(t, "--height", LENGTHS),
        "latitude sweep": lambda t: parse_sweep(t, "--lat", parse_latitude),
        "azimuth sweep": lambda t: parse_sweep(t, "--azimuth", parse_azimuth),
        "vector": lambda t: parse_vector(t, "--velocity", SPEED),
    }


READERS = _readers()
long_texts = st.builds(lambda pieces, times, tail: "".join(pieces) * times + tail,
                       st.lists(st.sampled_from(PIECES), min_size=1, max_size=6), st.integers(1, 300),
                       st.sampled_from(["", "x", "!", "N", " ft", "1", ":", "^2"]))


def _read(reader, text):
    try:
        reader(text)
    except InputError as error:
        assert "\n" not in str(error) and str(error).encode("utf-8")


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(sorted(READERS)), text=long_texts)
@example(name="latitude", text="1" * 199 + "x")
@example(name="quantity", text="1" * 199 + "!")
@example(name="unit", text="m*" * 98 + "m")
@example(name="sweep", text="1 m," * 16_000 + "1:2:3 ft")
@example(name="latitude sweep", text="48 51 24 N," * 5000)
def test_work_grows_linearly_with_the_text(name, text):
    before = parsing._Scanner.steps
    _read(READERS[name], text)
    assert parsing._Scanner.steps - before <= 12 * len(text) + 100


def _work(call, text) -> int:
    """The work of one call, counted, not timed: Python lines executed (sys.settrace) plus calls
    into C (sys.setprofile). The same on every run and on any machine, loaded or not; a
    quadratic loop in Python shows in the lines, a C call per character in the calls."""
    count = 0

    def lines(frame, event, arg):
        nonlocal count
        if event == "line":
            count += 1
        return lines

    def calls(frame, event, arg):
        nonlocal count
        if event == "c_call":
            count += 1

    sys.settrace(lines)
    sys.setprofile(calls)
    try:
        _read(call, text)
    finally:
        sys.setprofile(None)
        sys.settrace(None)
    return count


@pytest.mark.parametrize("name, piece, limit", [
    ("latitude", "1", MAX_VALUE_LENGTH), ("quantity", "1", MAX_VALUE_LENGTH), ("unit", "m*", MAX_VALUE_LENGTH - 2),
    ("azimuth", "1", MAX_VALUE_LENGTH), ("vector", "1", MAX_VALUE_LENGTH), ("sweep", "1,", MAX_TEXT_LENGTH // 4),
    ("latitude sweep", "1,", MAX_TEXT_LENGTH // 4), ("sweep", "10 ft,", MAX_TEXT_LENGTH // 4),
])
def test_work_of_8x_the_text_is_at_most_24x(name, piece, limit):
    """Linear work gives about 8x; quadratic would give 64x. Counted (see _work), so the answer
    does not depend on the machine's load (it was timed, and failed under load)."""
    reader = READERS[name]
    long_text = (piece * (limit // len(piece)))[: limit - 1] + "x"
    short_text = long_text[: len(long_text) // 8 - 1] + "x"
    _work(reader, short_text)  # warm caches (the unit table), so both counts are of the reading alone
    assert _work(reader, long_text) <= 24 * _work(reader, short_text)


def test_the_work_counter_sees_quadratic_work():
    """The check above can fail: a reader quadratic in its text is caught by the same count."""
    def quadratic(text):
        total = 0
        for i in range(len(text)):
            for j in range(i):
                total += j
        return total

    assert _work(quadratic, "x" * 800) > 24 * _work(quadratic, "x" * 100)


SPECIAL = ["", " ", "\x00", "\udcff", "\ud800", "nan", "NaN", "inf", "-inf", "Infinity", "1e999", "-1e999", "1e-999",
           "1e99999999999", "9" * 200, "0x10", "1_000", "١٢", "½", "∞", "1e", "e", ".", "-", "+", "--1", "1..2",
           "1:2:3", "1,2,3", "1:1e300:1e-300", "48:50:46", "0:0:0", "°", "'", '"', "N", "S", "NS", "45NS", "1/", "1/s",
           "1 m^-", "1 m/", "1 m**", "m", "1 µ", "1 ° ", "1 deg E", "\u2212", "1 e 5", "1\x00m", "1 m\udcff",
           "1,2 ft", "1 ft,2", ",,,", ":::", "1:2", "1::2", "45°61'", "N45S", "95", "370", "-10"]
any_text = st.one_of(st.sampled_from(SPECIAL), st.text(max_size=40),
                     st.text(alphabet=st.characters(blacklist_categories=()), max_size=20),  # incl. surrogates
                     st.text(alphabet="0123456789.,:eE+-NSnsdm°'\" *^/ftkgh", max_size=30),
                     st.floats(allow_nan=True, allow_infinity=True).map(repr),
                     st.integers(-10 ** 400, 10 ** 400).map(str).filter(lambda t: len(t) < 4000))


@settings(max_examples=600, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(sorted(READERS)), text=any_text)
def test_only_input_errors_escape(name, text):
    try:
        value = READERS[name](text)
    except InputError as error:
        assert error.option in ("--lat", "--height", "--g", "--azimuth", "--velocity")
        assert "\n" not in str(error) and str(error).encode("utf-8")  # one line, printable on any UTF-8 stream
        return
    values = value if isinstance(value, (list, tuple)) else [value]
    assert all(isinstance(v, float) and math.isfinite(v) for v in values)
    if "latitude" in name:
        assert all(abs(v) <= 90 for v in values)
    if "azimuth" in name:
        assert all(0 <= v <= 360 for v in values)


# ── issue 23: what people paste ───────────────────────────────────────────────────────────


@pytest.mark.parametrize("text, longitude", [
    ("48.8567, 2.3508", "2.3508"),  # Paris from a map: it ran as two latitudes, the second 2.35° N
    ("48.8567,2.3508", "2.3508"),
    ("40.7128, -74.0060", "-74.0060"),
    ("34.05, -118.24", "-118.24"),  # a longitude beyond a pole said only "beyond the pole"
    ("-33.8688, 151.2093", "151.2093"),
])
def test_a_pasted_lat_lon_pair_is_refused_naming_the_longitude(text, longitude):
    error = refused(parse_sweep, text, "--lat", parse_latitude)
    assert error.option == "--lat" and "latitude, longitude pair" in error.message
    assert f"{longitude} " in error.message and "longitude" in error.message.split(longitude, 1)[1]
    first = text.split(",")[0].strip()
    assert f"give the latitude alone ({first})" in error.message


def test_two_latitudes_that_are_not_a_pair_still_sweep():
    for text, values in (("10.5,20.25", [10.5, 20.25]), ("0, 45", [0.0, 45.0]), ("48.8567N,2.3508N", [48.8567, 2.3508]),
                         ("48.8567N,2.3508S", [48.8567, -2.3508]), ("48.85,2.35", [48.85, 2.35])):
        assert parse_sweep(text, "--lat", parse_latitude) == values, text


@pytest.mark.parametrize("text", ["48°51’24”N", "48°51′24″N", "48°51‘24“N", "48°51’24’’N", "48°51´24”N",
                                  "48°51′24′′N"])
def test_typographic_quotes_and_primes_are_minutes_and_seconds(text):
    assert parse_latitude(text) == parse_latitude("48°51'24\"N") == pytest.approx(48 + 51 / 60 + 24 / 3600)


def test_a_typographic_dms_in_a_south_list():
    assert parse_sweep("33°52’S,34°S", "--lat", parse_latitude) == [-(33 + 52 / 60), -34.0]


def test_a_decimal_comma_beyond_the_pole_gets_the_lists_hint():
    """'48,8567' said only "'8567' is beyond the pole"."""
    error = refused(parse_sweep, "48,8567", "--lat", parse_latitude)
    assert "'8567' is beyond the pole" in error.message and "for 48.8567° write a point" in error.message
    error = refused(parse_sweep, "-33,8688", "--lat", parse_latitude)
    assert "for -33.8688° write a point" in error.message


def test_a_pasted_pair_with_a_typographic_minus():
    error = refused(parse_sweep, "48.8567, −2.3508", "--lat", parse_latitude)
    assert "-2.3508 would be the longitude" in error.message
    error = refused(parse_sweep, "−48,8567", "--lat", parse_latitude)
    assert "for -48.8567° write a point" in error.message
