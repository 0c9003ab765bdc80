"""The Python API is the command line's, key for key (both come from one declaration)."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from typer.testing import CliRunner

import rotframe as rf
from rotframe.cli.app import app
from rotframe.errors import InputError

runner = CliRunner()


def cli_records(*args):
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.stderr
    return [json.loads(line) for line in result.stdout.splitlines()]


def same(api_value, json_value):
    if json_value is None:
        return api_value is None or (isinstance(api_value, float) and not math.isfinite(api_value))
    if isinstance(json_value, float) and isinstance(api_value, float):
        return api_value == json_value or (api_value == 0 and json_value == 0)
    return api_value == json_value


CASES = [
    (rf.fall, dict(height="100 ft", lat="48°51'24\"N"), ["fall", "--height", "100 ft", "--lat", "48°51'24\"N"]),
    (rf.fall, dict(height=100.0, lat=45, g=9.8), ["fall", "--height", "100", "--lat", "45", "--g", "9.8"]),
    (rf.launch, dict(speed="300km/h", angle=30, lat="30S", azimuth="NE"),
     ["launch", "--speed", "300km/h", "--angle", "30", "--lat", "30S", "--azimuth", "NE"]),
    (rf.launch, dict(height=100, lat=45), ["launch", "--height", "100", "--lat", "45"]),
    (rf.projectile_range, dict(speed=100, lat=45), ["range", "--speed", "100", "--lat", "45"]),
    (rf.foucault, dict(length="220ft", lat=48.85, minor="5mm"),
     ["foucault", "--length", "220ft", "--lat", "48.85", "--minor", "5mm"]),
    (rf.plumb, dict(), ["plumb"]),
    (rf.forces, dict(lat=45, velocity=(0, 100, 0), mass="500g"),
     ["forces", "--lat", "45", "--velocity", "0,100,0", "--mass", "500g"]),
]


@pytest.mark.parametrize("function, keywords, args", CASES, ids=[" ".join(c[2]) for c in CASES])
def test_one_case_equals_the_command_lines_json(function, keywords, args):
    result = function(**keywords)
    [record] = cli_records(*args)
    values = result.to_dict()
    assert set(values) == set(record) - {"command", "warnings"}
    for key, value in values.items():
        assert same(value, record[key]), key
    assert list(result.warnings) == record["warnings"]


@pytest.mark.parametrize("function, keywords, args", [
    (rf.fall, dict(height=[10, 100], lat="0:90:45"), ["fall", "--height", "10,100", "--lat", "0:90:45"]),
    (rf.fall, dict(height=np.array([10.0, 100.0]), lat=45), ["fall", "--height", "10,100", "--lat", "45"]),
    (rf.launch, dict(speed="100,200", angle="45,90", lat=45), ["launch", "--speed", "100,200", "--angle", "45,90",
                                                               "--lat", "45"]),
    (rf.plumb, dict(lat="-90:90:30"), ["plumb", "--lat=-90:90:30"]),
])
def test_a_sweep_equals_the_command_lines_json(function, keywords, args):
    result = function(**keywords)
    records = cli_records(*args)
    assert [dict((k, v) for k, v in r.items() if k not in ("command", "warnings")) for r in records] == \
        [{k: v for k, v in case.items()} for case in _json_like(result.records())]
    for key, column in result.to_dict().items():
        for i, record in enumerate(records):
            if key in record:
                assert same(column[i] if not isinstance(column, list) else column[i], record[key]), key


def _json_like(records):
    return [{k: (None if isinstance(v, float) and not math.isfinite(v) else v + 0.0 if isinstance(v, float) else v)
             for k, v in r.items()} for r in records]


def test_pint_quantities_are_converted():
    import pint

    units = pint.UnitRegistry()
    assert rf.fall(height=100 * units.ft, lat=45).height_m == pytest.approx(30.48, rel=1e-15)
    assert rf.launch(speed=300 * units.km / units.hour, angle=45, lat=45).speed_m_s == pytest.approx(300 / 3.6)


@pytest.mark.parametrize("keywords, args", [
    (dict(height=-5, lat=45), ["fall", "--height", "-5", "--lat", "45"]),
    (dict(height="abc", lat=45), ["fall", "--height", "abc", "--lat", "45"]),
    (dict(height=100, lat="95"), ["fall", "--height", "100", "--lat", "95"]),
    (dict(height="3 s", lat=45), ["fall", "--height", "3 s", "--lat", "45"]),
    (dict(lat=45), ["fall", "--lat", "45"]),
])
def test_bad_input_raises_value_error_with_the_command_lines_text(keywords, args):
    with pytest.raises(ValueError) as raised:
        rf.fall(**keywords)
    result = runner.invoke(app, args)
    assert result.exit_code == 2
    assert result.stderr.strip() == f"rotframe fall: error: {raised.value}"


@pytest.mark.parametrize("keywords, option, message", [
    (dict(height=b"100", lat=45), "--height", "not bytes"),  # used to be read as the numbers 49, 48, 48
    (dict(height=100, lat=[b"4"]), "--lat", "not bytes"),
    (dict(height=10 ** 400, lat=45), "--height", "too large for a float"),  # was an OverflowError
    (dict(height=[100, 10 ** 400], lat=45), "--height", "too large for a float"),
    (dict(height={100, 200}, lat=45), "--height", "not a set"),  # no order to sweep in
    (dict(height=100, lat=95), "--lat", "95 is beyond the pole"),  # as the text '95' says it
    (dict(height=100, lat=np.array([10.0, -95.0])), "--lat", "-95 is beyond the pole"),
])
def test_python_values_that_are_not_numbers_raise_input_error(keywords, option, message):
    with pytest.raises(InputError) as raised:
        rf.fall(**keywords)
    assert raised.value.option == option and message in raised.value.message


def test_a_zero_dimensional_array_is_one_number():
    one = rf.fall(height=np.array(100.0), lat=np.array(45))
    assert isinstance(one.east_exact_m, float) and one.east_exact_m == rf.fall(height=100, lat=45).east_exact_m


def test_results_are_immutable_and_say_what_they_hold():
    drop = rf.fall(height=100, lat=45)
    with pytest.raises(AttributeError):
        drop.east_exact_m = 1.0
    with pytest.raises(AttributeError, match="keys"):
        drop.no_such_key
    assert "east_exact_m" in dir(drop) and "east_exact_m" in drop.keys()
    assert drop.command == "fall" and "fall" in repr(drop)


def test_displays_in_a_terminal_and_a_notebook():
    from rich.console import Console

    drop = rf.fall(height=100, lat=45)
    console = Console(record=True, width=120)
    console.print(drop)
    assert "east–west deflection" in console.export_text()
    html = drop._repr_html_()
    assert html.startswith("<p><b>") and "<table>" in html and "1.55 cm east" in html


def test_plot_returns_the_figure_save_writes(tmp_path):
    figure = rf.fall(height=100, lat=45).plot()
    assert type(figure).__name__ == "Figure" and len(figure.axes) == 2
    assert "Dropped from 100 m" in figure._suptitle.get_text()


def test_to_frame():
    import pandas

    frame = rf.fall(height=[10, 100], lat=45).to_frame()
    assert isinstance(frame, pandas.DataFrame) and list(frame["height_m"]) == [10.0, 100.0]


def test_to_frame_without_pandas_says_so(monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match="pip install pandas"):
        rf.fall(height=100, lat=45).to_frame()


def test_history_and_derive_from_python():
    reich = rf.history("reich")
    [record] = cli_records("history", "reich")
    assert reich.east_exact_m == record["east_exact_m"]
    assert len(rf.history().id) == len(cli_records("history"))


def test_importing_rotframe_stays_light():
    code = ("import sys, rotframe as rf; rf.fall; "
            "print([m for m in ('numpy', 'sympy', 'pint', 'matplotlib', 'scipy', 'typer', 'rich') if m in sys.modules])")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
    assert done.stdout.strip() == "[]", done.stdout + done.stderr


def test_the_api_has_type_hints_and_the_command_lines_defaults():
    import inspect

    signature = inspect.signature(rf.fall)
    assert signature.parameters["g"].default == 9.80665 and signature.parameters["height"].default is \
        inspect.Parameter.empty
    assert signature.return_annotation is rf.Result
    assert "Drop height" in rf.fall.__doc__


# ── issue 23: column-wise results, the CLI's warnings, a table as repr ─────────────────────

SWEEPS = [
    (rf.fall, dict(height=[1, 1e3, 3e7, 1e8], lat=[-60, 0, 45]), ["fall", "--height", "1,1e3,3e7,1e8",
                                                                  "--lat=-60,0,45"]),
    # launches and vertical throws mixed in one sweep: two kinds of case, their keys apart
    (rf.launch, dict(speed=[50, 2000], angle=[30, 90], lat=-30, azimuth="NE"),
     ["launch", "--speed", "50,2000", "--angle", "30,90", "--lat", "30S", "--azimuth", "NE"]),
    (rf.foucault, dict(length=[10, 67], lat=[0, 48.85, -33]), ["foucault", "--length", "10,67",
                                                                "--lat=0,48.85,-33"]),
    (rf.projectile_range, dict(speed=[100, 900], lat=45), ["range", "--speed", "100,900", "--lat", "45"]),
]


@pytest.mark.parametrize("function, keywords, args", SWEEPS, ids=[" ".join(c[2]) for c in SWEEPS])
def test_sweep_columns_equal_the_json_key_for_key_and_the_warnings_its_summary(function, keywords, args):
    result = function(**keywords)
    done = runner.invoke(app, [*args, "--json"])
    records = [json.loads(line) for line in done.stdout.splitlines()]
    columns = result.to_dict()
    assert set(columns) == set().union(*records) - {"command", "warnings"}
    for key, column in columns.items():
        assert len(column) == len(records)
        for i, record in enumerate(records):
            if key in record:
                assert same(column[i], record[key]), (key, i)
            else:  # a key of the other kind of case: nothing there
                assert column[i] is None or math.isnan(column[i]), (key, i)
    name = args[0]
    summary = [line.removeprefix(f"rotframe {name}: warning: ") for line in done.stderr.splitlines()
               if line.startswith(f"rotframe {name}: warning: ")]
    assert list(result.warnings) == summary


def test_a_sweep_result_does_no_work_per_value(monkeypatch):
    """10⁴ cases: no value is read one by one (the first warning's case aside), no number
    converted one by one, a status word looked up once per distinct code."""
    from rotframe import declare, evaluate
    from rotframe.commands import common

    calls = {"value": 0, "si": 0, "status": 0}

    def counted(name, original):
        def wrapper(*args, **kwargs):
            calls[name] += 1
            return original(*args, **kwargs)
        return wrapper

    monkeypatch.setattr(evaluate.Part, "value", counted("value", evaluate.Part.value))
    monkeypatch.setattr(declare.Kind, "si", counted("si", declare.Kind.si))
    original_status = common.status_word
    monkeypatch.setattr(common, "status_word", counted("status", original_status))
    from rotframe import commands

    for variant in commands.get("fall").variants:
        for column in variant.outputs:
            if column.convert is original_status:
                monkeypatch.setattr(column, "convert", common.status_word)
    heights = np.linspace(1, 4e7, 10 ** 4)
    result = rf.fall(height=heights, lat=45)
    assert calls["si"] <= 2 and calls["status"] <= 10, calls
    assert calls["value"] <= (len(result.keys()) + 1) * len(result.warnings), calls  # each warning: its case
    assert result.east_exact_m.shape == (10 ** 4,) and result.landing_status_sphere[-1] != ""
    assert len(result.warnings) >= 2  # the ωT and flat-Earth checks fire somewhere in it


def test_repr_and_str_are_the_plain_text_table():
    drop = rf.fall(height=100, lat=45)
    text = repr(drop)
    assert str(drop) == text and "\x1b" not in text
    assert text.startswith("Body dropped from rest") and "east–west deflection" in text and "1.55 cm east" in text
    sweep = rf.fall(height=[10, 100], lat=45)
    assert "100 m" in repr(sweep) and "10 m" in repr(sweep)


def test_a_long_sweeps_repr_shows_its_ends_as_pandas_does():
    result = rf.fall(height=np.arange(1, 1001.0), lat=45)
    text = repr(result)
    assert "[1000 cases; shown: the first 5 and the last 5]" in text
    assert "1000 m" in text and "996 m" in text and "5 m" in text and "500 m" not in text
    assert len(text.splitlines()) < 120
    html = result._repr_html_()
    assert "1000 cases; shown" in html and "500 m" not in html


def test_a_pasted_pair_is_refused_by_the_api_and_the_command_line_alike():
    with pytest.raises(InputError) as raised:
        rf.fall(height=100, lat="48.8567, 2.3508")
    result = runner.invoke(app, ["fall", "--height", "100", "--lat", "48.8567, 2.3508"])
    assert result.exit_code == 2 and result.stderr.strip() == f"rotframe fall: error: {raised.value}"
    assert "2.3508 would be the longitude" in result.stderr and len(result.stderr.splitlines()) == 1


def test_to_frame_of_a_sweep_is_its_records():
    import pandas

    result = rf.launch(speed=[50, 2000], angle=[30, 90], lat=-30, azimuth="NE")  # two kinds of case
    frame = result.to_frame()
    expected = pandas.DataFrame(result.records())
    assert set(frame.columns) == set(expected.columns) and len(frame) == len(expected) == 4
    pandas.testing.assert_frame_equal(frame[list(expected.columns)], expected, check_dtype=False)
