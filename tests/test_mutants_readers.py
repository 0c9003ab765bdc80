"""Tests written to kill mutants that survived `bash scripts/mutation.sh` (docs/mutation.md)
in the readers: the boundaries of the grid, decimal-comma and degrees:minutes:seconds
readings, and the unit table's freshness check."""

from __future__ import annotations

import math
import shutil

import pytest

from rotframe import parsing
from rotframe.errors import InputError
from rotframe.parsing import LENGTH, MAX_CASES, parse_latitude, parse_quantity, parse_sweep


def refused(text: str, flag: str = "--lat", kind=parse_latitude) -> str:
    """The message of the refusal of ``text`` as a sweep of ``flag``, which it must name."""
    with pytest.raises(InputError) as caught:
        parse_sweep(text, flag, kind)
    assert caught.value.option == flag
    return caught.value.message


# ── grids of marked latitudes: not plain decimals, so computed in floats ───

@pytest.mark.parametrize("text, expected", [
    ("10N:20N:2.5", [10.0, 12.5, 15.0, 17.5, 20.0]),   # STOP on the grid: included
    ("10N:20N:3", [10.0, 13.0, 16.0, 19.0]),           # STOP off the grid: not reached
    ("20N:10N:-5", [20.0, 15.0, 10.0]),                # falling
    ("10S:10N:10", [-10.0, 0.0, 10.0]),
    ("7N:7N:1", [7.0]),                                # one point
])
def test_float_grid_values_and_stop(text, expected):
    assert list(parse_sweep(text, "--lat", parse_latitude)) == expected


def test_float_grid_lands_exactly_on_a_stop_missed_by_rounding():
    # 0 + 3·0.1 = 0.30000000000000004 in floats; (0.3 − 0)/0.1 = 2.9999999999999996: the
    # count rounds up within 1e-12 and the last value is STOP itself.
    values = parse_sweep("0N:0.3N:0.1", "--lat", parse_latitude)
    assert len(values) == 4 and values[-1] == 0.3 and values[1] == 0.1
    # A stop a clear fraction of a step beyond the last point is not reached, nor snapped to.
    values = parse_sweep("0N:0.35N:0.1", "--lat", parse_latitude)
    assert len(values) == 4 and values[-1] == pytest.approx(0.3, abs=1e-15) and values[-1] != 0.35


def test_float_grid_snaps_to_a_stop_within_1e9_of_a_step():
    # 20 is 5e-10 of a step (10) short of STOP: the grid ends on STOP itself
    assert list(parse_sweep("0N:20.000000005N:10", "--lat", parse_latitude)) == [0.0, 10.0, 20.000000005]
    assert list(parse_sweep("0N:20.0001N:10", "--lat", parse_latitude)) == [0.0, 10.0, 20.0]


def test_float_grid_bounds_its_work_before_making_it():
    message = refused("0N:90N:0.00001")  # 9e6 + 1 values
    assert f"at most {MAX_CASES}" in message
    count = 2_000_000  # exactly MAX_CASES − 1 steps: allowed, MAX_CASES + 1 values: not
    assert len(parse_sweep(f"0N:{(count - 1) * 1e-5:.5f}N:0.00001", "--lat", parse_latitude)) == count
    assert f"at most {MAX_CASES}" in refused(f"0N:{count * 1e-5:.5f}N:0.00001")


# ── degrees:minutes:seconds typed as a grid ────────────────────────────────

@pytest.mark.parametrize("text, reading, typed, spaced", [
    ("48:50:46", "48°50′46″", "48°50'46\"N", "'48 50 46'"),
    ("48:50:46S", "48°50′46″S", "48°50'46\"S", "'48 50 46 S'"),
    ("48:50:46 s", "48°50′46″S", "48°50'46\"S", "'48 50 46 S'"),
    ("90:30:59", "90°30′59″", "90°30'59\"N", "'90 30 59'"),
    ("5:50:59", "5°50′59″", "5°50'59\"N", "'5 50 59'"),
    ("48:50", "48°50′", "48°50'N", "'48 50'"),
    ("90:59", "90°59′", "90°59'N", "'90 59'"),
])
def test_degrees_minutes_seconds_are_pointed_out(text, reading, typed, spaced):
    assert f"for {reading} write {typed} or {spaced}" in refused(text)


@pytest.mark.parametrize("text", ["91:50", "48:60", "48:60:61", "48:50:60", "48:050:59", "148:50:59", "4.5:50:59"])
def test_what_is_not_degrees_minutes_seconds_gets_no_reading(text):
    message = refused(text)
    assert "′" not in message and "'" not in message.partition(": ")[2].replace(f"'{text}'", "")


def test_a_one_latitude_grid_that_reads_as_degrees_minutes_gets_a_note():
    sweep = parse_sweep("48:48:30", "--lat", parse_latitude)
    assert list(sweep) == [48.0] and len(sweep.notes) == 1 and "48°48′30″" in sweep.notes[0]
    assert parse_sweep("48:48:60", "--lat", parse_latitude).notes == []


# ── decimal commas ─────────────────────────────────────────────────────────

@pytest.mark.parametrize("text", ["48,85", "5,5", "-5,5", "+5,5", "-48,85", "+48,85", "90,0", "45,12"])
def test_a_decimal_comma_is_read_as_two_latitudes_with_a_note(text):
    sweep = parse_sweep(text, "--lat", parse_latitude)
    first, second = text.split(",")
    assert list(sweep) == [float(first), float(second)]
    assert sweep.notes == [f"'{text}' is read as two latitudes, {first}° and {second}°; "
                           f"for {first}.{second}° write a point"]


@pytest.mark.parametrize("text", ["90,5", "123,5", "050,5", "45,5N", "45.0,5", "10,20,30"])
def test_what_is_no_decimal_comma_gets_no_note(text):
    try:
        sweep = parse_sweep(text, "--lat", parse_latitude)
    except InputError as error:
        assert "write a point" not in error.message
    else:
        assert sweep.notes == []


def test_a_decimal_comma_beyond_the_pole_says_so():
    assert "for 45.1234567890° write a point" in refused("45,1234567890")  # ten digits: a decimal comma
    assert "write a point" not in refused("45,12345678901")  # eleven: not
    assert "write a point" not in refused("100,5")


# ── the unit table: used only when it is what pint reads in units.txt ──────

def fresh_state(monkeypatch):
    for name in ("_table", "_table_prefixes", "_table_names"):
        monkeypatch.setattr(parsing, name, None)
    monkeypatch.setattr(parsing, "_resolved", {})


def test_the_shipped_table_is_loaded(monkeypatch):
    fresh_state(monkeypatch)
    parsing._load_table()
    assert parsing._table["ft"][1] == "[length]=1" and float(parsing._table["ft"][0]) == pytest.approx(0.3048)
    assert {"k", "kilo", "m", "milli"} <= set(parsing._table_prefixes)
    assert {"meter", "foot", "second"} <= parsing._table_names
    assert not any(name.startswith("#") or name.startswith("@") for name in parsing._table)
    # names pint could read are recognised without pint: prefix + name + plural s
    assert parsing._pint_could_read("kilometers") and parsing._pint_could_read("feet" if "feet" in
                                                                                parsing._table_names else "foot")
    assert not parsing._pint_could_read("parsec") and not parsing._pint_could_read("ss")
    # the first prefix and the first name of their lines count too ("E" and "Gal", sorted)
    assert parsing._table_prefixes[0] == "E" and "Gal" in parsing._table_names and "KPH" in parsing._table_names
    assert parsing._pint_could_read("EGal") and parsing._pint_could_read("KPH")


@pytest.mark.parametrize("damage", ["edit_units", "no_table", "no_source", "no_prefixes", "no_names", "bad_line"])
def test_a_stale_or_damaged_table_is_not_used(monkeypatch, tmp_path, damage):
    units, table = tmp_path / "units.txt", tmp_path / "units_table.txt"
    shutil.copy(parsing.DEFINITIONS_FILE, units)
    lines = open(parsing.TABLE_FILE, encoding="utf-8").read().splitlines()
    if damage == "edit_units":
        units.write_text(units.read_text(encoding="utf-8") + "\n# edited\n", encoding="utf-8")
    drop = {"no_source": "@source ", "no_prefixes": "@prefixes ", "no_names": "@names "}.get(damage)
    lines = [line for line in lines if not (drop and line.startswith(drop))]
    if damage == "bad_line":
        lines.append("ft\t0.3048")
    if damage != "no_table":
        table.write_text("\n".join(lines) + "\n", encoding="utf-8")
    monkeypatch.setattr(parsing, "DEFINITIONS_FILE", str(units))
    monkeypatch.setattr(parsing, "TABLE_FILE", str(table))
    fresh_state(monkeypatch)
    parsing._load_table()
    assert parsing._table == {} and parsing._table_prefixes is None and parsing._table_names is None
    assert parsing._pint_could_read("parsec")  # pint decides every name
    # ... and the readings are pint's, the same as the table's
    assert parse_quantity("100ft", "--x", LENGTH) == 30.48


def test_an_intact_copy_of_the_table_is_used(monkeypatch, tmp_path):
    units, table = tmp_path / "units.txt", tmp_path / "units_table.txt"
    shutil.copy(parsing.DEFINITIONS_FILE, units)
    shutil.copy(parsing.TABLE_FILE, table)
    monkeypatch.setattr(parsing, "DEFINITIONS_FILE", str(units))
    monkeypatch.setattr(parsing, "TABLE_FILE", str(table))
    fresh_state(monkeypatch)
    parsing._load_table()
    assert "ft" in parsing._table and parsing._table_names


# ── the potential's numbers: functions of numbers are computed, and bounded ─

from rotframe.expression import check_budget, parse_tree  # noqa: E402


def budget(text: str):
    return check_budget(parse_tree(text, "--potential"), "--potential")


def budget_refused(text: str) -> str:
    with pytest.raises(InputError) as caught:
        budget(text)
    return caught.value.message


@pytest.mark.parametrize("text, value", [
    ("sqrt(2)", 2 ** 0.5), ("sqrt(0)", 0.0), ("log(2)", 0.6931471805599453), ("log(1e-30)", -30 * math.log(10)),
    ("exp(115)", math.e ** 115), ("cosh(-115)", math.e ** 115 / 2), ("sinh(-115)", -math.e ** 115 / 2),
    ("sin(1)", 0.8414709848078965), ("atan(1)", math.pi / 4), ("tanh(-1)", -0.7615941559557649),
    ("cos(pi)", -1.0), ("tan(1)", 1.5574077246549023)])
def test_functions_of_numbers_are_their_values(text, value):
    assert budget(text).approx == pytest.approx(value, rel=1e-11, abs=0)


@pytest.mark.parametrize("text", ["log(0)", "log(-1)", "log(-1e-30)", "sqrt(-1e-30)", "exp(116)",
                                  "sinh(-116)", "cosh(116)", "exp(-116)"])
def test_functions_of_numbers_outside_their_domain_are_refused(text):
    message = budget_refused(text)
    name = text.partition("(")[0]
    assert {"log": "log of a number <= 0", "sqrt": "sqrt of a negative number",
            "exp": "exp of a number beyond +-115", "sinh": "sinh of a number beyond +-115",
            "cosh": "cosh of a number beyond +-115"}[name] in message


def test_functions_of_numbers_count_toward_the_nesting_limit():
    assert budget("sin(cos(tan(1)))").approx == pytest.approx(math.sin(math.cos(math.tan(1))), rel=1e-12)
    assert "nested more than 3" in budget_refused("sin(cos(tan(exp(1))))")
    assert "nested more than 3" in budget_refused("x*sin(cos(tan(exp(1))))")
    assert "nested more than 3" in budget_refused("sin(cos(tan(exp(x))))")


# ── numbers to numeric powers (a second mutation run, 2026-12-18) ───────────

@pytest.mark.parametrize("text, value, exact", [
    ("2^-1", 0.5, 0.5),                       # a negative power of a non-zero number is a number
    ("2^0.5", math.sqrt(2), None), ("0.5^0.5", math.sqrt(0.5), None),
    ("0^1", 0.0, 0), ("0^2", 0.0, 0), ("0^0.5", 0.0, None),  # zero to a positive power, whole or not
    ("(-2)^3", -8.0, -8), ("(-2)^2", 4.0, 4),   # a negative number to a whole power
    ("pi^2", math.pi ** 2, None),               # not rational: a float only
    ("10^50", 1e50, 10 ** 50), ("10^-50", 1e-50, None),  # exactly at the number bound, and its inverse
])
def test_numeric_powers_are_their_values(text, value, exact):
    info = budget(text)
    assert info.approx == pytest.approx(value, rel=1e-15, abs=0)
    if exact is not None:
        assert info.exact == exact
    if text == "10^-50":
        assert info.exact == Fraction(1, 10 ** 50)


@pytest.mark.parametrize("text, reason", [
    ("0^0", "a division by zero (0 to a power <= 0)"), ("0^-1", "a division by zero (0 to a power <= 0)"),
    ("(-2)^0.5", "a negative number to a fractional power (not real)"),
    ("(-8)^(1/3)", "a negative number to a fractional power (not real)"),
    ("(-2)^pi", "a negative number to a fractional power (not real)"),
    ("10^51", "a number beyond 1e+50 (or below its inverse)"),
    ("10^-51", "a number beyond 1e+50 (or below its inverse)"),
    ("2^101", "an exponent of 101"),
])
def test_numeric_powers_outside_their_domain_are_refused(text, reason):
    assert budget_refused(text).startswith(reason + "; accepted: ")


def test_sinh_and_cosh_reach_half_the_number_bound():
    # x = 115.12925464970229 is log(1e50) as a float: exp(x) is just beyond 1e50 and refused, but
    # sinh(x) = cosh(x) = 1e50/2 are within the bound.
    x = "115.12925464970229"
    assert float(x) == math.log(1e50)
    assert budget(f"sinh({x})").approx == pytest.approx(5e49, rel=1e-12)
    assert budget(f"cosh(-{x})").approx == pytest.approx(5e49, rel=1e-12)
    assert "a number larger than 1e+50" in budget_refused(f"exp({x})")


# ── potentials SymPy would make infinite or undefined ──────────────────────

from rotframe.expression import parse_potential  # noqa: E402


@pytest.mark.parametrize("text", [
    "0*(x/(x-x))",               # nan: 0·zoo
    "x/(x-x)",                    # zoo: a division by the zero x − x
    "1/atan(1/(x-x))^2",          # oo: SymPy's interval (4/pi^2, oo), from atan(zoo) = (-pi/2, pi/2)
    "-1/atan(1/(x-x))^2",         # -oo: (-oo, -4/pi^2)
])
def test_a_potential_sympy_makes_infinite_is_refused_naming_it(text):
    with pytest.raises(InputError) as caught:
        parse_potential(text, "--potential")
    assert caught.value.option == "--potential"
    assert caught.value.message == f"{text!r} is not finite (a division by zero?)"


def test_the_potential_readers_errors_name_the_option_they_are_given():
    with pytest.raises(InputError) as caught:
        parse_potential("x+", "--V")            # the grammar's refusal
    assert caught.value.option == "--V"
    with pytest.raises(InputError) as caught:
        parse_potential("exp(116)", "--V")      # the budget's refusal
    assert caught.value.option == "--V" and "exp of a number beyond +-115" in caught.value.message


# ── grids of plain decimals: computed exactly from the typed digits ────────

from fractions import Fraction  # noqa: E402

from rotframe.parsing import is_bare_number, quantity_parser  # noqa: E402

HEIGHT = quantity_parser(LENGTH)


def heights(text: str):
    return list(parse_sweep(text, "--height", HEIGHT))


def heights_refused(text: str) -> str:
    return refused(text, "--height", HEIGHT)


@pytest.mark.parametrize("text, expected", [
    ("0:1:0.1", [k / 10 for k in range(11)]),            # 0.3, not 0.30000000000000004
    ("-0.3:0.3:0.1", [k / 10 for k in range(-3, 4)]),    # negative decimals, exact too
    ("0.3:-0.3:-0.1", [k / 10 for k in range(3, -4, -1)]),
    ("0e-400:0.4:0.1", [k / 10 for k in range(5)]),      # an exponent of -400 is still exact
])
def test_a_grid_of_decimals_is_exact(text, expected):
    assert heights(text) == expected
    assert list(parse_sweep(text, "--lat", parse_latitude)) == expected  # latitudes alike


def test_a_grid_past_the_exponent_bound_is_not_scaled_to_integers(monkeypatch):
    # Beyond 10^±400 the typed decimals are not turned into integers (1e-999999999 would be
    # scaled by a billion-digit power of ten): the grid is computed in floats instead.
    scaled = []
    original = parsing._scaled_integer

    def spy(number, low):
        scaled.append(low)
        assert low >= -400, f"a grid scaled by 10^{-low}"
        return original(number, low)

    monkeypatch.setattr(parsing, "_scaled_integer", spy)
    assert heights("0e-401:0.4:0.1") == [0.0, 0.1, 0.2, 0.1 * 3, 0.4]  # floats: 0.30000000000000004
    assert heights("1e-999999999:1:0.5") == [0.0, 0.5, 1.0]
    assert heights("0e500:1:0.5") == [0.0, 0.5, 1.0]
    assert scaled == []
    assert heights("0e-400:0.4:0.1") == [0.0, 0.1, 0.2, 0.3, 0.4] and scaled == [-400] * 3


@pytest.mark.parametrize("text, expected", [
    # STOP within 1e-9 of a step beyond the last grid point: on the grid (the typed rounding)
    ("0:0.1000000001:0.1", [0.0, 0.1000000001]),         # exactly 1e-9 of a step beyond
    ("0:0.10000000005:0.1", [0.0, 0.10000000005]),       # 5e-10 of a step beyond
    ("0:0.101:0.1", [0.0, 0.1]),                         # 1e-2 of a step beyond: not reached
    # STOP within 1e-9 of a step before the next grid point: that point is STOP
    ("0:0.9999999999:0.1", [k / 10 for k in range(10)] + [0.9999999999]),  # exactly 1e-9 short
    ("0:0.2999999999:0.15", [0.0, 0.15, 0.2999999999]),  # 1/1.5e9 of a step short
    ("0:0.999:0.1", [k / 10 for k in range(10)]),        # 1e-2 of a step short: not reached
])
def test_a_grid_ends_on_a_stop_within_1e9_of_a_step(text, expected):
    assert heights(text) == expected


def test_a_stop_snapped_onto_the_grid_counts_toward_the_case_limit():
    # 2 000 000 points from 0 to 1 999 999, and STOP 1e-10 short of one more: 2 000 001 cases
    assert heights_refused("0:1999999.9999999999:1") == (
        f"'0:1999999.9999999999:1' makes 2000001 cases; at most {MAX_CASES} are allowed")


@pytest.mark.parametrize("text, shown", [
    ("0:2000000:1", "2000001"),                  # the count itself
    ("1:1000000000000:1", "about 1e12"),         # 10^12 cases: its order of magnitude
    ("0:1000000000000:1", "about 1e12"),
    ("0:2000000000000:1", "about 1e12"),
    ("0:10000000000000:1", "about 1e13"),
])
def test_too_many_cases_are_counted_in_the_message(text, shown):
    assert heights_refused(text) == f"{text!r} makes {shown} cases; at most {MAX_CASES} are allowed"


def test_a_grid_with_a_unit_is_computed_in_50_digits():
    # 29 significant digits: START is 1e-13 beyond a tie between two floats (2^52 + 0.5), so it
    # reads as 2^52 + 1; rounded to 28 digits first it would read as 2^52. Every point is the
    # typed decimal START + i·STEP rounded once to a float (Python's Decimal as the reference).
    import decimal

    start, stop = "4503599627370496.5000000000001", "4503599627370506.5000000000001"
    with decimal.localcontext(decimal.Context(prec=80)):
        expected = [float(decimal.Decimal(start) + i * decimal.Decimal("0.5")) for i in range(21)]
    assert expected[:3] == [2.0 ** 52 + 1, 2.0 ** 52 + 1, 2.0 ** 52 + 2]
    assert heights(f"{start}:{stop}:0.5 m") == expected
    assert heights(f"{start}m:{stop}m:0.5m") == expected


def test_a_grid_with_units_spelled_differently_is_stepped_in_floats():
    # The exact grid needs one unit text for all three parts; "m" and "meter" are converted
    # one by one and the grid is START + i·STEP in floats (the float path's 0.30000000000000004).
    assert heights("0m:1meter:0.1m") == [i * 0.1 for i in range(10)] + [1.0]
    assert heights("0m:1m:0.1m") == [k / 10 for k in range(11)]


def test_hemisphere_letters_on_every_part_of_a_grid():
    # every part ends in N or S: one common "unit" text that is no unit; read as latitudes
    assert list(parse_sweep("10N:20N:5N", "--lat", parse_latitude)) == [10.0, 15.0, 20.0]
    assert list(parse_sweep("10S:30S:10S", "--lat", parse_latitude)) == [-10.0, -20.0, -30.0]


# ── plain numbers (the drag coefficient takes no unit) ─────────────────────

@pytest.mark.parametrize("text, bare", [
    ("9.8", True), ("-33.87", True), ("1e-05", True), (" 0.47 ", True), ("−2", True),
    ("0." + "0" * 197 + "1", True),          # 200 characters: the longest value read
    ("1" * 201, False),                      # 201: too long to be read at all
    ("9.8 m", False), ("9.8m", False), ("x", False), ("", False), ("nan", False), ("1e", False),
])
def test_bare_numbers(text, bare):
    assert is_bare_number(text) is bare


# ── names outside the table: read by pint, from units.txt, in Decimals ─────

import subprocess  # noqa: E402
import sys  # noqa: E402


def fresh_pint(monkeypatch):
    monkeypatch.setattr(parsing, "_registry", None)
    monkeypatch.setattr(parsing, "_resolved", {})


def test_names_outside_the_table_are_read_by_pint_exactly(monkeypatch):
    fresh_pint(monkeypatch)
    parsing._resolve("meter")  # loads the table
    assert "kft" not in parsing._table
    # 1 kft = 1000 international feet of 0.3048 m (exact by definition): 0.1 kft is 30.48 m,
    # which a float factor (304.79999999999995) would miss
    assert parse_quantity("0.1 kft", "--height", LENGTH) == 30.48
    assert parse_quantity("2.5 Mm", "--height", LENGTH) == 2.5e6
    registry = parsing.unit_registry()
    assert parsing.unit_registry() is registry  # created once
    assert parsing._import_pint_without_arrays() is sys.modules["pint"]
    # With no usable table pint decides every name: only those of units.txt (pint's own
    # definitions know the parsec; rotframe's do not).
    fresh_pint(monkeypatch)
    monkeypatch.setattr(parsing, "_table", {})
    monkeypatch.setattr(parsing, "_table_names", None)
    with pytest.raises(InputError) as caught:
        parse_quantity("1 parsec", "--height", LENGTH)
    assert "unknown unit 'parsec'" in caught.value.message
    assert parse_quantity("0.1 kft", "--height", LENGTH) == 30.48


PINT_PROBE = """
import sys
from rotframe import parsing
value = parsing.parse_quantity("0.1 kft", "--height", parsing.LENGTH)
print(sorted(m for m in ("pint", "numpy", "scipy") if m in sys.modules), value)
"""


def test_pint_is_loaded_without_numpy_for_a_name_outside_the_table():
    done = subprocess.run([sys.executable, "-c", PINT_PROBE], capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == ["['pint']", "30.48"]
    # Called here too, in this process (pint already loaded: it is returned as it is), so that
    # mutmut, which picks a function's tests from the calls it saw, picks this test for
    # `_import_pint_without_arrays`: only the fresh process above can tell its mutants apart
    # (run 4's survivors 1-4; the probe inherits the mutant switched on).
    parsing.unit_registry()
    assert parsing._import_pint_without_arrays() is sys.modules["pint"]


def test_the_regenerated_table_reads_units_txt_as_it_is_now(monkeypatch, tmp_path):
    from decimal import Decimal

    import pint

    parsing.unit_registry()  # the registry already loaded knows none of the names added below
    long_name = "abcdefghijklmnopqrstuvwxyzabcdefghijklmn"  # 40 characters: the longest name read
    units = tmp_path / "units.txt"
    units.write_text(open(parsing.DEFINITIONS_FILE, encoding="utf-8").read()
                     + f"\n{long_name} = 2 * meter\n{long_name}o = 3 * meter\n", encoding="utf-8")
    monkeypatch.setattr(parsing, "DEFINITIONS_FILE", str(units))
    text = parsing._unit_table_text()
    lines = text.splitlines()
    assert lines[2] == f"# with pint {pint.__version__}; do not edit."
    entries = {name: (Decimal(factor), dimension) for name, factor, dimension in
               (line.split("\t") for line in lines if not line.startswith(("#", "@")))}
    assert entries[long_name] == (2, "[length]=1")
    assert long_name + "s" not in entries and long_name + "o" not in entries  # 41 characters: not handed over
    assert entries["ft"] == (Decimal("0.3048"), "[length]=1") and entries["meters"] == (1, "[length]=1")
    assert lines[3] == f"@source {parsing._crc(str(units))}"


# ── the budget: numbers computed exactly, and the estimate of SymPy's terms ─

from rotframe.expression import Counter  # noqa: E402


def sympy_terms(text: str) -> int:
    """Terms of SymPy's own expansion of the potential (the independent count)."""
    import sympy as sp

    return len(sp.Add.make_args(sp.expand(parse_potential(text))))


@pytest.mark.parametrize("text, exact, approx", [
    ("2*3", 6, 6.0), ("3/1", 3, 3.0), ("-1/3", Fraction(-1, 3), -1 / 3),
    ("pi*2", None, 2 * math.pi), ("pi/2", None, math.pi / 2), ("-pi", None, -math.pi), ("pi+1", None, math.pi + 1),
    ("1e50", 10 ** 50, 1e50), ("1e-120", Fraction(1, 10 ** 120), 1e-120),  # the bounds themselves
    ("1+1e-120", 1 + Fraction(1, 10 ** 120), 1.0),  # numerator and denominator of 399 bits: allowed
])
def test_numbers_are_computed_exactly_when_rational(text, exact, approx):
    info = budget(text)
    assert info.exact == exact and info.approx == pytest.approx(approx, rel=1e-15, abs=0)


@pytest.mark.parametrize("text, reason", [
    ("10+1e-120", "a number with more than 120 digits"),  # numerator 10^121 + 1: 402 bits
    ("1e-100*1e-100*1e50*1e50", "a number with more than 120 digits"),  # 1e-200 on the way
    ("1e50*10", "a number larger than 1e+50"), ("1e50+1e50", "a number larger than 1e+50"),
    ("pi*1e50/1e50", "a number larger than 1e+50"),  # a partial product beyond the bound
    ("1/(2-2)", "a division by zero"), ("x/(2-2)", "a division by zero"),
])
def test_numbers_beyond_the_bounds_are_refused(text, reason):
    assert budget_refused(text).startswith(reason + "; accepted: ")


def test_a_number_with_too_many_digits_is_refused_naming_the_option():
    for text in ("1e-121", "x + 1e-121"):
        with pytest.raises(InputError) as caught:
            parse_potential(text, "--V")
        assert caught.value.option == "--V"
        assert caught.value.message.startswith("a number with more than 120 digits; accepted: ")


@pytest.mark.parametrize("text, terms", [
    ("x^4", 1), ("x^-2", 1), ("x^y", 1), ("sin(x)", 1), ("x+1", 2), ("(x+y+z)^1", 3), ("(x+y)^4", 5),
    ("(x+y)*(x+z)", 4), ("(x+y+z)^5*(a+b+c)^5", 441), ("(x+y+z)^30", 496),
])
def test_the_term_estimate_is_sympys_count_where_nothing_cancels(text, terms):
    assert budget(text).terms == terms == sympy_terms(text)


def test_the_term_estimate_bounds_sympys_count():
    assert budget("r^2").terms == 6 >= sympy_terms("r^2")  # r counts as x² + y² + z²
    assert budget("(x+y+z)^5*(x+y+z)^5").terms == 441 >= sympy_terms("(x+y+z)^5*(x+y+z)^5")


@pytest.mark.parametrize("text, estimate", [
    # Hand-computed from the rules in check_budget: a sum's terms add up and its work is its
    # children's plus its terms; a power of a sum has C(n + k − 1, k) terms (work: the base's
    # plus those); a function's argument is expanded and squared into the work; a denominator
    # adds its terms to the work; a^b with a symbolic b adds both sides' terms; the estimate is
    # max(3 · terms, work).
    ("(x+y+z)^31", 1584),              # 3 · C(33, 2) = 3 · 528
    ("exp((x+y+z)^8)", 2073),          # (3 + 45) + 45²
    ("exp((x+y+z)^8+1)", 2210),        # ((3 + 45) + 0 + 46) + 46²
    ("x/(x+y+z)^40", 1726),            # (3 + 861) + 861 + 1
    ("(x+y+z+a+b)^-20", 10631),        # 5 + C(24, 4): the denominator is expanded too
    ("x^((x+y+z+a+b)^-20)", 10633),    # 0 + 10631 + 1 + 1
    ("(x+y+z+m+g+k+G+M+R+a+b+c)^100", 3 * 10 ** 12),  # C(111, 100) terms, capped at 10^12
    ("(x+y+z)^98*(x+y+z)^98*(x+y+z)^98*(x+y+z)^98", 3 * 10 ** 12),  # 4950^4, capped at 10^12
])
def test_the_term_estimate_in_the_refusal(text, estimate):
    assert budget_refused(text).startswith(f"it would expand to about {estimate} terms; accepted: ")


def test_the_estimate_at_the_limit_is_accepted():
    assert budget("(x+y+z)^30").terms * 3 == 1488  # under 1500
    assert budget("x/(x+y+z)^30").work == (3 + 496) + 496 + 1


@pytest.mark.parametrize("text", [
    "sin(cos(tan(exp(x)+x)))", "sin(cos(tan(exp(x)*x)))", "sin(cos(tan(exp(x)^2)))", "sin(cos(tan(exp(x)^-1)))",
    "sin(cos(tan(x^y)))",  # a^b with a symbolic b counts as a function (its derivative has log a)
])
def test_functions_nest_through_sums_products_and_powers(text):
    assert budget_refused(text).startswith("functions nested more than 3 deep")
    assert budget(text[len("sin("):-1]).functions == 3  # one level less: accepted


def test_a_symbolic_power_is_one_function_deep():
    assert budget("x^y").functions == 1 and budget("sin(cos(x^y))").functions == 3
    assert budget("sin(x^-2)").functions == 1


def test_the_budget_counts_one_step_per_node():
    counter = Counter()
    check_budget(parse_tree("x + y*z"), "--potential", counter)  # add, x, mul, y, z
    assert counter.steps == 5


# ── the potential's grammar: messages, options, and the work it counts ────

from rotframe.expression import tokens  # noqa: E402


def tree_refused(text: str) -> str:
    with pytest.raises(InputError) as caught:
        parse_tree(text, "--V")
    assert caught.value.option == "--V"
    return caught.value.message


LONG_40 = "x" + "+x" * 19 + "+"    # 40 characters: quoted whole
LONG_41 = "x" + "+x" * 19 + " +"   # 41: cut to 37 and "..."


@pytest.mark.parametrize("text, message", [
    ("sin x", "expected '(', found 'x' in 'sin x'"),
    ("sin(x", "expected ')' at the end of 'sin(x'"),
    ("sin(x(", "expected ')', found '(' in 'sin(x('"),
    ("(x", "expected ')' at the end of '(x'"),
    ("(x y", "expected ')', found 'y' in '(x y'"),
    ("x+", "expected more at the end of 'x+'"),
    ("x)", "unexpected ')' in 'x)'"),
    (LONG_40, f"expected more at the end of {LONG_40!r}"),
    (LONG_41, f"expected more at the end of {LONG_41[:37] + '...'!r}"),
])
def test_grammar_errors_say_what_was_expected_where(text, message):
    assert tree_refused(text) == message


@pytest.mark.parametrize("text, start", [
    ("x$", "unexpected '$'; accepted: numbers, x y z"),
    ("x+$abcdefghijklmnop", "unexpected '$abcdefghijk'; accepted: "),  # twelve characters shown
    ("   ", "empty; accepted: numbers, x y z"),
    ("foo", "unknown name 'foo'; accepted: numbers, x y z"),
    ("*x", "unexpected '*' in '*x'; accepted: numbers, x y z"),
    ("1e-121", "a number with more than 120 digits; accepted: "),
    ("x" + "+x" * 200, "longer than 400 characters; accepted: "),
])
def test_grammar_refusals_name_the_option_and_what_is_accepted(text, start):
    assert tree_refused(text).startswith(start)


def test_the_length_limit_is_400_characters():
    text = "x" + "+x" * 199 + " "  # 400 characters
    assert len(text) == 400 and parse_tree(text)[0] == "add"


def test_signs_and_operators_build_the_right_numbers():
    assert budget("2+3").exact == 5 and budget("2-3").exact == -1 and budget("+2").exact == 2
    assert budget("6/3*2").exact == 4 and budget("-2").exact == -2
    import sympy as sp
    from rotframe.core.symbolic import X

    assert parse_potential("+x") == X and parse_potential("-x") == -X


def test_a_call_counts_one_level_of_nesting():
    assert parse_tree("sin(" + "(" * 39 + "x" + ")" * 39 + ")")[0] == "call"  # 40 deep: allowed
    assert tree_refused("sin(" + "(" * 40 + "x" + ")" * 40 + ")").startswith("nested more than 40 deep")


def test_the_reader_counts_one_step_per_token_and_per_rule():
    # "x": one token scanned, one taken, and expression, term, unary, power, atom entered: 7
    counter = Counter()
    assert counter.steps == 0
    parse_tree("x", "--V", counter)
    assert counter.steps == 7
    # "x+y": 3 scanned, 3 taken, expression once, term, unary, power and atom twice each: 15
    counter = Counter()
    parse_tree("x+y", "--V", counter)
    assert counter.steps == 15
    assert tokens("x+y") == [("name", "x"), ("op", "+"), ("name", "y")]  # no counter: none counted


def test_the_term_limit_itself_is_accepted():
    text = "(x+y+z+a+b)*(x+y+z)^3*(a+b+c)^3"  # 5 · 10 · 10 = 500 terms: an estimate of 1500
    assert budget(text).terms == 500


# ── a latitude, longitude pair pasted from a map ───────────────────────────

def lat_list(text: str):
    return list(parse_sweep(text, "--lat", parse_latitude))


@pytest.mark.parametrize("text, longitude", [
    ("90,100", True),        # the pole and a longitude of 100°
    ("45,90.5", True), ("45.5,180", True),
    ("90.5,100", False),     # the first is no latitude: it is refused as one
    ("45.5,180.5", False),   # beyond any longitude: refused as a latitude
])
def test_a_second_number_beyond_the_pole_is_called_a_longitude(text, longitude):
    message = refused(text)
    assert ("a longitude; give the latitude alone" in message) is longitude
    if not longitude:
        assert "is beyond the pole" in message


def test_a_latitude_of_90_and_a_second_one_are_two_latitudes():
    assert lat_list("45,90") == [45.0, 90.0]
    assert lat_list("48.85,2.35") == [48.85, 2.35]  # two decimals: a sweep's, not a map's


@pytest.mark.parametrize("text, marked", [
    ("48.856,2.350", "48.856N,2.350N"),       # Paris, three decimals each: a map's
    ("48.8566, 2.3522", "48.8566N,2.3522N"),
    ("-33.925,18.424", "33.925S,18.424N"),    # Cape Town: south, east
    ("+48.856,-2.352", "48.856N,2.352S"),
])
def test_a_map_pair_is_refused_with_the_hemispheres_to_mark(text, marked):
    message = refused(text)
    assert "looks like a latitude, longitude pair from a map" in message
    assert message.endswith(f"mark their hemispheres ({marked})")


# ── the third mutation run (2026-12-18, main at 7a6c9fc) ───────────────────

def test_the_exponent_bound_of_an_exact_grid_is_400_on_both_sides():
    # A typed exponent of ±400 is still turned into integers (0.3 exactly); one more and the
    # grid is stepped in floats, start + i·step (0.1·3 = 0.30000000000000004).
    floats = [0.1 * k for k in range(7)] + [0.7]
    assert heights("0e400:0.7:0.1") == [k / 10 for k in range(8)]
    assert heights("0e401:0.7:0.1") == floats
    assert heights("0.7:0e400:-0.1") == [k / 10 for k in range(7, -1, -1)]
    assert heights("0.7:0e401:-0.1") == [0.7 - 0.1 * k for k in range(7)] + [0.0]


def test_a_grid_of_decimals_with_positive_exponents_is_each_decimal_rounded_once():
    # 9007199254740993e1 … are integers beyond 2^53: each grid value is the typed number (as
    # Python's exact int → float conversion rounds it), not a rounded integer divided by a float
    # power of ten.
    text = "9007199254740993e1:9007199254740995e1:1e1"
    expected = [float(9007199254740993 * 10 + 10 * k) for k in range(3)]
    assert heights(text) == expected


def refusal(call, *args) -> InputError:
    with pytest.raises(InputError) as caught:
        call(*args)
    return caught.value


from rotframe.parsing import (ANGLE, AZIMUTH_FORMATS, LATITUDE_FORMATS, MASS, MAX_VALUE_LENGTH, SPEED,  # noqa: E402
                              parse_azimuth, parse_vector)

SWEEP_FORMS = "a value, a list a,b,c or a grid START:STOP:STEP"
VECTOR_FORMS = f"three components S,E,U, each {SPEED.examples}"


@pytest.mark.parametrize("call, args, flag, expected", [
    # too long: refused before reading, naming the option and what it accepts
    (parse_latitude, ("4" * (MAX_VALUE_LENGTH + 1), "--lat0"), "--lat0", LATITUDE_FORMATS),
    (parse_azimuth, (" " * MAX_VALUE_LENGTH + "N", "--az"), "--az", AZIMUTH_FORMATS),
    (parse_sweep, ("1," * 40_000, "--height", HEIGHT), "--height", SWEEP_FORMS),
    (parse_vector, ("1," * 400 + "1", "--velocity", SPEED), "--velocity", VECTOR_FORMS),
    # not three components
    (parse_vector, ("1,2", "--velocity", SPEED), "--velocity", VECTOR_FORMS),
    (parse_vector, ("1,,2", "--velocity", SPEED), "--velocity", VECTOR_FORMS),
    (parse_vector, ("1,2,3,4", "--velocity", SPEED), "--velocity", VECTOR_FORMS),
    # a component, a grid's STOP or STEP that is not a quantity: the component's own refusal
    (parse_vector, ("1,2,abc", "--velocity", SPEED), "--velocity", SPEED.examples),
    (parse_vector, ("0,100 km/h,0", "--velocity", SPEED), "--velocity", "on every item"),
    (quantity_parser(LENGTH), ("abc", "--height"), "--height", LENGTH.examples),
    (parse_sweep, ("0:abc:1", "--height", HEIGHT), "--height", LENGTH.examples),
    (parse_sweep, ("0:10:abc", "--height", HEIGHT), "--height", LENGTH.examples),
    (parse_sweep, ("10:0:-abc", "--height", HEIGHT), "--height", LENGTH.examples),
    (parse_sweep, ("10:100ft:10", "--height", HEIGHT), "--height", "on every item"),
    (parse_sweep, ("0:10:0", "--height", HEIGHT), "--height", "STEP must be non-zero"),
    (parse_sweep, ("0:3000000:1", "--height", HEIGHT), "--height", "makes 3000001 cases"),
    (parse_sweep, ("45S,50°30'", "--lat", parse_latitude), "--lat", "write the hemisphere on every item"),
])
def test_every_refusal_names_its_option_and_what_it_accepts(call, args, flag, expected):
    error = refusal(call, *args)
    assert error.option == flag and expected in error.message


def test_a_vector_may_be_three_components_of_the_longest_value():
    longest = "1" + " " * (MAX_VALUE_LENGTH - 1)  # 200 characters each, 602 in all
    assert parse_vector(",".join([longest] * 3), "--velocity", SPEED) == (1.0, 1.0, 1.0)
    message = refusal(parse_vector, ",".join([longest] * 3) + " ", "--velocity", SPEED).message
    assert "603 characters is too long (at most 602)" in message  # the vector's limit, not a component's


def test_a_text_is_shown_whole_up_to_40_characters():
    assert f"cannot read {'x' * 40!r} as" in refusal(parse_latitude, "x" * 40).message
    assert f"cannot read {'x' * 40!r}... (41 characters) as" in refusal(parse_latitude, "x" * 41).message


def test_the_wrong_dimension_is_said_in_words_or_as_base_dimensions():
    assert "'100 kg' has the wrong dimension (a mass);" in refusal(parse_quantity, "100 kg", "--height", LENGTH).message
    assert "(a speed);" in refusal(parse_quantity, "3 km/h", "--mass", MASS).message
    message = refusal(parse_quantity, "1 m*kg", "--height", LENGTH).message
    assert "has the wrong dimension ([length]^1 [mass]^1);" in message


@pytest.mark.parametrize("text, kind, si", [
    ("1 kyds", LENGTH, 914.4),      # kilo-yards: a prefix, a two-letter name and a plural s
    ("1 kins", LENGTH, 25.4),       # kilo-inches
    ("2 klbs", MASS, 907.18474),    # kilo-pounds of 0.45359237 kg
])
def test_prefixed_plurals_of_short_names_outside_the_table_are_read_by_pint(text, kind, si):
    parsing._load_table()
    assert text.split()[1] not in parsing._table  # not a table entry: pint reads it
    assert parse_quantity(text, "--x", kind) == si


@pytest.mark.parametrize("text, degrees", [
    ("N4deg", 4.0), ("S5d30m", -5.5),        # one digit after the hemisphere letter, then a letter
    ("45deg", 45.0), ("48deg51'24\"N", 48 + 51 / 60 + 24 / 3600), ("45 deg 30' S", -45.5),
])
def test_latitudes_in_degrees_spelled_deg_or_d(text, degrees):
    assert parse_latitude(text) == pytest.approx(degrees, rel=1e-15)


@pytest.mark.parametrize("text", ["45E", "45 W", "45 East", "48°51'24\"E", "45 west"])
def test_a_longitude_letter_is_named_as_such(text):
    assert "E and W name a longitude" in refusal(parse_latitude, text, "--lat").message


@pytest.mark.parametrize("text", ["45°60'", "45°60'0\"", "45 60", "45°30'60\"", "45°60.5'"])
def test_minutes_and_seconds_of_60_are_refused(text):
    assert "minutes and seconds must be below 60" in refusal(parse_latitude, text, "--lat").message


def test_a_signed_latitude_with_marks_counts_as_marked_beside_a_southern_one():
    assert list(parse_sweep("45S,-50°30'", "--lat", parse_latitude)) == [-45.0, -50.5]
    assert list(parse_sweep("-50°30',45S", "--lat", parse_latitude)) == [-50.5, -45.0]


def test_an_azimuth_outside_0_to_360_is_shown_in_degrees_when_it_has_a_unit():
    assert refusal(parse_azimuth, "400 deg").message.startswith("'400 deg' (400°) is outside 0 to 360;")
    assert refusal(parse_azimuth, "7 rad").message.startswith("'7 rad' (401.07°) is outside 0 to 360;")
    assert refusal(parse_azimuth, "400").message.startswith("'400' is outside 0 to 360;")
    assert refusal(parse_azimuth, "-1").message.startswith("'-1' is outside 0 to 360;")


def test_an_azimuth_of_minus_zero_is_north_as_plus_zero():
    for text in ("-0", "-0 deg", "-0.0"):
        assert math.copysign(1.0, parse_azimuth(text)) == 1.0


def test_a_grid_of_heights_gets_no_degrees_minutes_seconds_hint():
    for text in ("48:50", "48:50:46", "48:50:0"):
        message = refusal(parse_sweep, text, "--height", HEIGHT).message
        assert "°" not in message and "′" not in message, message
    message = refusal(parse_sweep, "48:50", "--lat", parse_latitude).message
    assert message == ("'48:50': write a grid as START:STOP:STEP, e.g. 0:90:15; "
                       "for 48°50′ write 48°50'N or '48 50'")


def test_a_step_leading_away_from_stop_is_said_so_however_small_the_span():
    # (STOP − START)/STEP underflows to −0 here; the product keeps its sign
    message = refusal(parse_sweep, "0:1e-300:-1e300", "--height", HEIGHT).message
    assert "STEP must lead from START to STOP" in message


def test_the_note_of_a_one_latitude_grid_gives_both_spellings():
    sweep = parse_sweep("48:48:30", "--lat", parse_latitude)
    assert sweep.notes == ["'48:48:30' is read as a grid with one latitude, 48°; "
                           "for 48°48′30″ write 48°48'30\"N or '48 48 30'"]


def test_a_list_item_that_is_not_a_quantity_is_refused_by_name():
    for text in ("10,abc,20 ft", "5,1:2:1", "10,1:2,20 ft"):
        bad = text.split(",")[1]
        error = refusal(parse_sweep, text, "--height", HEIGHT)
        assert error.option == "--height" and error.message.startswith(f"cannot read {bad!r};")


@pytest.mark.parametrize("call, args, flag, typename, expected", [
    (parse_latitude, (45, "--lat"), "--lat", "int", LATITUDE_FORMATS),
    (parse_quantity, (3.0, "--height", LENGTH), "--height", "float", LENGTH.examples),
    (quantity_parser(LENGTH), (7, "--h"), "--h", "int", LENGTH.examples),
    (parse_sweep, (None, "--height", HEIGHT), "--height", "NoneType", SWEEP_FORMS),
    (parse_azimuth, (90, "--az"), "--az", "int", AZIMUTH_FORMATS),
    (parse_vector, (b"1,2,3", "--v", SPEED), "--v", "bytes", VECTOR_FORMS),
])
def test_what_is_not_text_is_refused_naming_its_type(call, args, flag, typename, expected):
    # the Python API can be handed numbers: refused as a user error, not a TypeError
    error = refusal(call, *args)
    assert error.option == flag and error.message == f"expected text, not {typename}; expected {expected}"


from rotframe.parsing import UNIT_SYNTAX  # noqa: E402

EX = LENGTH.examples


@pytest.mark.parametrize("text, message", [
    ("nan", f"'nan' is not a finite number; expected {EX}"),
    ("-inf", f"'-inf' is not a finite number; expected {EX}"),
    ("1e999", f"'1e999' is not a finite number; expected {EX}"),
    ("1e999 m", f"'1e999 m' is not a finite number; expected {EX}"),
    ("1e999999999 m", f"'1e999999999 m' is not a finite number; expected {EX}"),  # beyond Decimal's exponents
    ("10 parsec", f"unknown unit 'parsec' in '10 parsec'; expected {EX}"),
    ("10 m2", f"unknown unit 'm2' in '10 m2' (write powers as m^2); expected {EX}"),
    ("10 m22", f"unknown unit 'm22' in '10 m22'; expected {EX}"),
    ("10 m 2", f"cannot read '10 m 2': {UNIT_SYNTAX}; expected {EX}"),
    ("1 m s", f"cannot read '1 m s': {UNIT_SYNTAX}; expected {EX}"),
    ("10 1 m", f"cannot read '10 1 m': {UNIT_SYNTAX}; expected {EX}"),
    ("10 m/", f"cannot read '10 m/': {UNIT_SYNTAX}; expected {EX}"),
    ("10 m⁻", f"cannot read '10 m⁻': {UNIT_SYNTAX}; expected {EX}"),
    ("10 m^10", f"cannot read '10 m^10': powers are single digits; {UNIT_SYNTAX}; expected {EX}"),
    ("10 m^", f"cannot read '10 m^': powers are single digits; {UNIT_SYNTAX}; expected {EX}"),
    ("10 m**-", f"cannot read '10 m**-': powers are single digits; {UNIT_SYNTAX}; expected {EX}"),
    ("10 m²²", f"cannot read '10 m²²': powers are single digits; {UNIT_SYNTAX}; expected {EX}"),
    ("1 " + "a" * 41, f"cannot read {'1 ' + 'a' * 38!r}... (43 characters): a unit name has at most 40 characters; "
                      f"expected {EX}"),
    ("1 " + "*".join(["m"] * 9), f"cannot read '1 m*m*m*m*m*m*m*m*m': at most 8 unit names in one unit; expected {EX}"),
    ("abc", f"cannot read 'abc'; expected {EX}"),
    ("10 /m", f"cannot read '10 /m'; expected {EX}"),
    ("10 (m)", f"cannot read '10 (m)'; expected {EX}"),
    ("7e-5 1/s", f"'7e-5 1/s' has the wrong dimension (a rate (per time)); expected {EX}"),
    ("10 1/m", f"'10 1/m' has the wrong dimension ([length]^-1); expected {EX}"),
])
def test_the_unit_readers_refusals_say_what_is_wrong_and_what_is_accepted(text, message):
    error = refusal(parse_quantity, text, "--drop", LENGTH)
    assert error.option == "--drop" and error.message == message


@pytest.mark.parametrize("text, metres", [
    ("1 m/s*s", 1.0), ("1 km^-1*km^2", 1000.0), ("2 ft^2/ft", 0.6096), ("10 m^+1", 10.0), ("10 m^−1*m^2", 10.0),
    ("10 m·s/s", 10.0), ("10 m⋅s×s/s/s", 10.0), ("1 mm⁻¹·mm²", 0.001), ("1e-999999999 m", 0.0), ("3 m ** 1", 3.0),
    ("1 kft", 304.8), ("5 in * in / ft", 5 * 0.0254 ** 2 / 0.3048), ("1/2 m", None),
])
def test_products_quotients_and_powers_of_units(text, metres):
    if metres is None:
        assert refusal(parse_quantity, text, "--drop", LENGTH).option == "--drop"
    else:
        assert parse_quantity(text, "--drop", LENGTH) == pytest.approx(metres, rel=1e-15, abs=0)


from rotframe.parsing import ACCELERATION  # noqa: E402

WORK_TEXTS = [
    (parse_latitude, "48°51'24\"N"), (parse_latitude, "  -33.87  "), (parse_latitude, "48 51 24 S"),
    (parse_latitude, "1e-05"), (parse_latitude, "N4deg"),
    (lambda text: parse_quantity(text, "--g", ACCELERATION), "9.81 m/s^2"),
    (lambda text: parse_quantity(text, "--g", ACCELERATION), "32.2 ft·s⁻²"),
    (lambda text: parse_quantity(text, "--h", LENGTH), "1 mm⁻¹·mm²"),
    (lambda text: parse_quantity(text, "--h", LENGTH), "2.5e3 ft"),
    (heights, "10:100:10 ft"), (parse_azimuth, "45 deg"),
    (lambda text: parse_vector(text, "--v", SPEED), "0,100,0 km/h"),
]


@pytest.mark.parametrize("read, text", WORK_TEXTS)
def test_the_scanners_work_count_counts_every_character_read(read, text):
    # _Scanner.steps is what the linear-work tests measure: it must count at least each
    # character of a text that is read to its end (and a sweep or vector, which reads its parts
    # more than once, at most 20 steps a character).
    before = parsing._Scanner.steps
    read(text)
    work = parsing._Scanner.steps - before
    assert len(text) <= work <= 20 * len(text), work


def test_a_unit_name_of_40_characters_is_looked_up():
    message = refusal(parse_quantity, "1 " + "a" * 40, "--h", LENGTH).message
    assert message.startswith(f"unknown unit {'a' * 40!r} in ")


def test_a_kind_whose_own_unit_cannot_be_read_is_a_programming_error():
    # Kinds are declared by rotframe itself: a broken one is a ValueError, not a user's InputError
    with pytest.raises(ValueError, match=r"^rotframe: the unit 'meter \^' of a Kind cannot be read: powers are "):
        parse_quantity("1 m", "--x", parsing.Kind("meter ^", "x"))
    error = refusal(parse_quantity, "1 m", "--x", parsing.Kind("furlong", "x"))
    assert error.option == "unit" and error.message == "unknown unit 'furlong' in 'furlong'; expected furlong"


def test_a_power_written_without_a_caret_is_hinted_for_any_name():
    assert refusal(parse_quantity, "10 ft2", "--h", LENGTH).message == (
        f"unknown unit 'ft2' in '10 ft2' (write powers as ft^2); expected {EX}")
    assert parse_quantity("45 °", "--a", ANGLE) == 45.0 and parse_quantity("45 º", "--a", ANGLE) == 45.0


@pytest.mark.parametrize("text", [
    # just below the midpoints between 1 and the next float and between 10 and the one before:
    # rounded to 28 digits first (Decimal's default) they would land on the other float
    "1.000000000000000111022302462515654042", "9.999999999999999111821580299874767554",
    "-1.000000000000000111022302462515654042",
])
def test_a_number_with_a_unit_is_read_to_as_many_digits_as_a_bare_one(text):
    from decimal import Decimal

    assert parse_quantity(text + " m", "--h", LENGTH) == float(Decimal(text)) == parse_quantity(text, "--h", LENGTH)
    assert parse_quantity(text + " km", "--h", LENGTH) == float(Decimal(text) * 1000)


TABLE_PROBE = """
import sys
from rotframe import parsing
values = [parsing.parse_quantity(text, "--height", parsing.LENGTH) for text in ("100 ft", "0.3 km", "2 feet")]
print(sorted(m for m in ("pint", "numpy", "scipy") if m in sys.modules), values)
"""


def test_names_in_the_table_are_read_without_pint():
    # the shipped table answers for the names it lists: pint (a third of a one-liner's start-up)
    # is not imported for them
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", TABLE_PROBE], capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split("]", 1)[0] == "[" and "[30.48, 300.0, 0.6096]" in done.stdout


@pytest.mark.parametrize("text, value", [("1e−5", 1e-5), ("4.5E−1", 0.45), ("−1e−5", -1e-5), ("+2e−3", 0.002)])
def test_an_exponent_with_a_minus_sign_is_read(text, value):
    # The exponent's minus may be the typographic − (U+2212) too; unsigned, it escaped as a
    # ValueError ("internal error" on the command line), and with a unit as "not a finite number".
    assert parse_latitude(text) == value
    assert parse_quantity(text, "--h", LENGTH) == value and is_bare_number(text)
    assert parse_quantity(text + " m", "--h", LENGTH) == value
    assert parse_quantity(text + " km", "--h", LENGTH) == pytest.approx(value * 1000, rel=1e-15)
    if value >= 0:
        assert parse_azimuth(text) == value
