"""Every command through every shape and every output, from its declaration.

The matrix: command × {one case, a sweep, an --input batch} × {table, --json,
--csv, --plain, --plot, --save}. Each must exit 0, and every key a record
carries must be exactly its variant's declared keys (so nothing the
renderer, the figures or the batch code reads can be missing).
"""

import csv
import io
import json
import math
import sys

import pytest
from typer.testing import CliRunner

from rotframe import commands, declare, evaluate
from rotframe.cli import app as app_module
from rotframe.cli.app import app

runner = CliRunner()

SHAPES = {
    "fall": (["--height", "100", "--lat", "45"], ["--height", "10,100", "--lat", "0:90:45"],
             "height,lat\n100,45\n50ft,33.87S\n"),
    "launch": (["--speed", "100", "--angle", "45", "--lat", "45", "--azimuth", "NE"],
               ["--speed", "100", "--angle", "30,60", "--lat", "45", "--azimuth", "N,E"],
               "speed,angle,lat\n100,45,45\n300km/h,30,-30\n"),
    "launch-vertical": (["--height", "100", "--lat", "45"], ["--height", "10,100", "--lat", "-30,45"],
                        "height,lat\n100,45\n20,10\n"),
    "range": (["--speed", "100", "--lat", "45"], ["--speed", "100", "--lat", "45", "--angle", "15:75:30"],
              "speed,lat,angle\n100,45,45\n200,-10,30\n"),
    # the air (docs/physics.md, model 4): each kind of body, the zeroed launch, the atmosphere and the wind
    "fall-air": (["--height", "100", "--lat", "45", "--diameter", "1in", "--material", "lead"],
                 ["--height", "10,100", "--lat", "45", "--diameter", "0.05", "--mass", "0.1,1", "--cd", "0.47"],
                 "height,lat,diameter,material,wind,wind_from\n100,45,1in,steel,,\n50,-30,0.1,wood,5,W\n"),
    "launch-air": (["--speed", "800", "--angle", "1", "--lat", "45", "--drag", "G7", "--bc", "0.243"],
                   ["--speed", "300", "--angle", "10,30", "--lat", "45", "--diameter", "0.05", "--material", "steel",
                    "--altitude", "1600", "--temperature", "25C"],
                   "speed,angle,lat,drag,bc\n800,1,45,G7,0.243\n500,20,-30,G1,0.4\n"),
    "launch-air-distance": (["--speed", "800", "--distance", "600", "--lat", "45", "--drag", "G7", "--bc", "0.243"],
                            ["--speed", "800", "--distance", "300,600", "--lat", "45", "--drag", "G7", "--bc",
                             "0.243", "--lofted"],
                            "speed,distance,lat,drag,bc\n800,600,45,G7,0.243\n400,300,-30,G1,0.3\n"),
    "range-air": (["--speed", "300", "--lat", "45", "--diameter", "0.1", "--material", "iron"],
                  ["--speed", "300", "--lat", "45", "--angle", "15,45", "--drag", "G1", "--bc", "0.5"],
                  "speed,lat,drag,bc\n300,45,G1,0.5\n200,-10,G7,0.3\n"),
    "foucault": (["--length", "67", "--lat", "48.85", "--omega", "0.005", "--duration", "1h"],
                 ["--length", "10,67", "--lat", "0,45"], "length,lat\n67,48.85\n12.2,34.118\n"),
    "plumb": (["--g", "9.81"], ["--lat=-90:90:30"], "lat\n45\n-30\n"),
    "forces": (["--lat", "45", "--velocity", "0,100,0", "--mass", "2"], ["--lat", "0:90:30", "--velocity", "0,100,0"],
               'lat,velocity\n45,"0,100,0"\n-30,"10,0,-5"\n'),
    "turntable": (["--rpm", "10", "--radius", "2", "--speed", "3"],
                  ["--rpm", "10,-10", "--radius", "2", "--speed", "3", "--from", "0.5", "--direction", "spinward,30"],
                  "rpm,radius,speed,from\n10,2,3,1\n-33,0.3,1,0\n"),
    "station": (["--radius", "100", "--rpm", "3", "--height", "2"], ["--radius", "100", "--gravity", "9.8",
                                                                     "--height", "1:3:1"],
                "radius,rpm,height\n100,3,2\n224,2,1.5\n"),
}
FORMATS = ["table", "json", "csv", "plain", "plot", "save"]


def _args(case: str, shape: str, fmt: str, tmp_path):
    single, sweep, rows = SHAPES[case]
    args = [case.split("-")[0]]
    if shape == "single":
        args += single
    elif shape == "sweep":
        args += sweep
    else:
        path = tmp_path / "rows.csv"
        path.write_text(rows, encoding="utf-8")
        args += ["--input", str(path)]
    if fmt in ("json", "csv", "plain", "plot"):
        args.append("--" + fmt)
    elif fmt == "save":
        args += ["--save", str(tmp_path / "picture.png")]
    return args


def _variant_key_sets(name: str):
    command = commands.get(name)
    return [set(declare.variant_keys(command, v)) for v in command.variants]


@pytest.mark.parametrize("fmt", FORMATS)
@pytest.mark.parametrize("shape", ["single", "sweep", "batch"])
@pytest.mark.parametrize("case", sorted(SHAPES))
def test_every_command_shape_and_format(case, shape, fmt, tmp_path):
    args = _args(case, shape, fmt, tmp_path)
    result = runner.invoke(app, args)
    assert result.exit_code == 0, (args, result.stdout, result.stderr, result.exception)
    assert "internal error" not in result.stderr
    name = args[0]
    key_sets = _variant_key_sets(name)
    if fmt == "json":
        for line in result.stdout.splitlines():
            record = json.loads(line)
            keys = set(record) - {"command", "warnings", "row"}
            assert keys in key_sets, sorted(keys ^ min(key_sets, key=lambda s: len(s ^ keys)))
            assert record["command"] == name and isinstance(record["warnings"], list)
            assert ("row" in record) == (shape == "batch")
    elif fmt == "csv":
        rows = list(csv.DictReader(io.StringIO(result.stdout)))
        assert rows and len(rows) == (1 if shape == "single" else len(rows))
        header = set(rows[0])
        assert any(keys <= header for keys in key_sets)
    elif fmt == "plain":
        blocks = result.stdout.strip().split("\n\n")
        for block in blocks:
            pairs = dict(line.split("\t", 1) for line in block.splitlines() if not line.startswith("warning\t"))
            assert set(pairs) - {"command", "row"} in key_sets
    elif fmt == "table":
        assert result.stdout.strip() and "…" not in result.stdout
    elif fmt == "plot":
        assert "┌" in result.stdout
    else:
        assert (tmp_path / "picture.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_forces_batch_as_a_table_regression(tmp_path):
    """Was: internal error (the table formatters captured the whole batch vector)."""
    path = tmp_path / "rows.csv"
    path.write_text('lat,velocity\n45,"0,100,0"\n-30,"10,0,-5"\n', encoding="utf-8")
    result = runner.invoke(app, ["forces", "--input", str(path)])
    assert result.exit_code == 0, result.stderr
    assert "0.0103 m/s²" in result.stdout


def test_range_figure_marks_the_exact_landing_at_the_exact_time_regression():
    """Was: with a fast rotation the exact landing was drawn at the flat-Earth flight time."""
    from rotframe.core import launch
    from rotframe.figures import figure_for

    command = commands.get("range")
    report = evaluate.evaluate(command, evaluate.parse(command, {"speed": "100", "lat": "45", "omega": "0.05"}))
    figure = figure_for(report)
    top = figure.panels[1]
    landing = next(s for s in top.series if s.label == "landing, exact, uniform g")
    exact_path = next(s for s in top.series if s.label.startswith("exact, uniform g"))
    core = launch.launch(100.0, 45.0, 45.0, omega_rad_s=0.05)
    unit = {"(km)": 1e3, "(m)": 1.0}[top.xlabel[top.xlabel.index("("):]]
    assert landing.x[0] * unit == pytest.approx(core.range_m + core.downrange_exact_m, rel=1e-12)
    assert exact_path.x[-1] * unit == pytest.approx(core.range_m + core.downrange_exact_m, rel=1e-12)
    assert abs(core.flight_time_exact_s - core.flight_time_s) > 0.01 * core.flight_time_s  # the case matters


UNITLESS = declare.DIMENSIONLESS


@pytest.mark.parametrize("name", commands.ALL)
def test_declarations_are_consistent(name):
    command = commands.get(name)
    option_names = [o.name for o in command.options]
    assert len(set(option_names)) == len(option_names)
    used = set()
    for variant in command.variants:
        keys = declare.variant_keys(command, variant)
        assert len(set(keys)) == len(keys), f"{variant.name}: a key twice"
        for column in variant.inputs:
            assert column.name in option_names
            used.add(column.name)
        assert set(variant.requires) <= set(option_names)
        for output in variant.outputs:
            assert output.key not in option_names
            if output.key not in UNITLESS:
                assert declare.unit_of(output.key), f"{output.key}: no unit suffix"
        for check in variant.checks:
            assert check.key is None or check.key in keys
    assert used == set(option_names), "an option no variant uses"


@pytest.mark.parametrize("name", commands.NAMES)
def test_formatters_are_functions_of_their_value(name):
    """Any number in, a string out, the same one each time (no state, no captured columns)."""
    for variant in commands.get(name).variants:
        for output in variant.outputs:
            for value in (0.0, -1.5e-7, 2.5, 1e9, math.nan, None):
                if output.convert is not None:
                    continue
                first = output.fmt(value, 3)
                assert isinstance(first, str) and first == output.fmt(value, 3)


def test_core_errors_are_worded_with_the_right_option():
    result = runner.invoke(app, ["foucault", "--length", "67", "--lat", "45", "--omega", "0"])
    assert result.exit_code == 2 and result.stderr.startswith("rotframe foucault: error: --omega:")
    result = runner.invoke(app, ["plumb", "--radius", "1e12"])
    assert result.exit_code == 2 and "--radius" in result.stderr.split(": ")[2]


def test_the_console_script_runs_the_app_the_tests_drive(monkeypatch):
    from importlib.metadata import entry_points

    [script] = [e for e in entry_points(group="console_scripts") if e.name == "rotframe"]
    assert script.value == "rotframe.cli.entry:main"
    from rotframe.cli import entry

    called = []
    monkeypatch.setattr(app_module, "app", lambda: called.append(True))
    monkeypatch.setattr(sys, "argv", ["rotframe", "fall", "--help"])  # not the fast path's (cli/entry.py)
    entry.main()
    assert called == [True]


def test_a_new_option_is_one_declaration():
    """The parser, the range check, the message and the help all come from the Option."""
    option = commands.get("fall").option("height")
    with pytest.raises(Exception) as refused:
        option.parse("2e8")
    assert str(refused.value) == "--height: 200000000 is out of range; expected a height from 1e-9 m to 1e8 m"
    assert option.parse("100ft") == 30.48
    help_text = runner.invoke(app, ["fall", "--help"]).stdout
    assert "Drop height" in help_text and "Example: rotframe fall" in help_text


# ── declarations are checked when built ─────────────────────────────────────

def _variant(**settings):
    columns = [declare.Input("height"), declare.Output("fall_time_s", "fall time", declare.FIRST,
                                                       lambda v, d: str(v))]
    return declare.Variant("v", "title", "note", columns, lambda **si: {"fall_time_s": 1.0}, **settings)


def _command(variant, name="fall", **settings):
    from rotframe.commands.fall import HEIGHT

    return declare.Command(name, None, "rotframe fall --height 1", [HEIGHT], [variant], **settings)


def test_a_command_offering_pictures_without_a_figure_fails_when_built():
    with pytest.raises(declare.DeclarationError, match="no figure"):
        _command(_variant())
    _command(_variant(), pictures=False)  # fine without pictures
    _command(_variant(figure=lambda case: None))


def test_an_output_key_without_a_known_unit_suffix_fails_when_built():
    with pytest.raises(declare.DeclarationError, match="unit suffix"):
        declare.Output("east_first_mm", "east", declare.FIRST, lambda v, d: str(v))
    assert declare.Output("east_ratio_x", "ratio", None, lambda v, d: str(v), unit="").unit == ""
    assert declare.Output("drift_m_s", "drift", None, lambda v, d: str(v)).unit == "m/s"


def test_an_input_key_without_a_known_unit_suffix_fails_when_built():
    from rotframe.commands.fall import HEIGHT

    with pytest.raises(declare.DeclarationError, match="input key 'height_ft'"):
        declare.Command("fall", None, "", [HEIGHT.replace(key="height_ft")], [_variant(figure=lambda case: None)])


def test_a_command_outside_the_registry_or_with_its_own_help_fails_when_built():
    with pytest.raises(declare.DeclarationError, match="registry"):
        _command(_variant(figure=lambda case: None), name="eotvos")
    with pytest.raises(declare.DeclarationError, match="differs from the registry"):
        declare.Command("fall", "Another help.", "", commands.get("fall").options, commands.get("fall").variants)


def test_an_unused_option_or_an_unknown_input_fails_when_built():
    from rotframe.commands.common import LAT
    from rotframe.commands.fall import HEIGHT

    variant = _variant(figure=lambda case: None)
    with pytest.raises(declare.DeclarationError, match="used by no variant"):
        declare.Command("fall", None, "", [HEIGHT, LAT], [variant])
    with pytest.raises(declare.DeclarationError, match="not one of its options"):
        declare.Command("fall", None, "", [LAT], [variant])


def test_a_reused_option_is_a_real_copy_with_its_derived_fields_recomputed():
    from rotframe.commands.common import LAT

    # a name's underscore (a Python keyword's) is a hyphen in the flag, as --wind-from is wind_from
    twin = LAT.replace(name="site_lat", key="site_lat_deg", missing="--site-lat LAT")
    assert (twin.flag, twin.label, twin.metavar, twin.core) == ("--site-lat", "latitude", "LAT", "site_lat_deg")
    assert (LAT.flag, LAT.core) == ("--lat", "lat_deg")  # the original is untouched
    assert twin.parse("45N") == 45.0
    derived = declare.Option("spin", declare.Quantity(__import__("rotframe.parsing").parsing.ANGULAR_VELOCITY),
                             "Spin.", key="spin_rad_s").replace(name="twirl")
    assert (derived.flag, derived.label, derived.metavar, derived.core) == ("--twirl", "twirl", "TWIRL", "spin_rad_s")
    from rotframe.commands.fall import HEIGHT

    stale = HEIGHT.replace(name="drop")  # its missing text still says --height
    variant = declare.Variant("v", "t", "n", [declare.Input("drop"), declare.Output(
        "fall_time_s", "fall time", declare.FIRST, lambda v, d: str(v))], lambda **si: {}, figure=lambda case: None)
    with pytest.raises(declare.DeclarationError, match="missing"):
        declare.Command("fall", None, "", [stale], [variant])
    kept = LAT.replace(default="45")
    assert (kept.label, kept.metavar, kept.core, kept.help) == (LAT.label, LAT.metavar, LAT.core, LAT.help)
    with pytest.raises(declare.DeclarationError, match="not fields"):
        LAT.replace(defualt="45")


@pytest.mark.parametrize("entry", __import__("rotframe.registry").registry.REGISTRY, ids=lambda e: e.name)
def test_every_registered_command_is_built_and_reachable(entry):
    """Each registry line is a command the CLI lists and, if it has a Python name, a function."""
    import rotframe

    assert entry.name in app_module.ORDER
    if entry.declared:
        assert commands.get(entry.name).help == entry.help
    for python in entry.api:
        assert callable(getattr(rotframe, python)) and python in rotframe.__all__


def test_the_matrix_covers_every_registered_numeric_command():
    """A command added to the registry must bring its three shapes to SHAPES above."""
    assert set(commands.NAMES) == {case.split("-")[0] for case in SHAPES}
