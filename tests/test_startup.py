"""One-liners stay light: a scalar command imports no heavy library (checked in
``sys.modules`` of a real subprocess; the timing targets live in benchmarks/)."""

import json
import subprocess
import sys

import pytest

HEAVY = ("numpy", "sympy", "scipy", "pint", "matplotlib", "plotext")

PROBE = """
import json, sys
sys.argv = ["rotframe"] + json.loads(sys.argv[1])
from rotframe.cli.entry import main
try:
    main()
except SystemExit:
    pass
sys.stderr.write("\\nLOADED " + json.dumps([m for m in %r if m in sys.modules]) + "\\n")
""" % (HEAVY,)


def loaded(*args):
    done = subprocess.run([sys.executable, "-c", PROBE, json.dumps(list(args))], capture_output=True, text=True,
                          timeout=900)
    line = [x for x in done.stderr.splitlines() if x.startswith("LOADED ")][-1]
    return set(json.loads(line[len("LOADED "):]))


@pytest.mark.parametrize("args", [
    ["fall", "--height", "100", "--lat", "45"],
    ["fall", "--height", "100", "--lat", "45", "--json"],
    ["launch", "--speed", "100", "--angle", "45", "--lat", "45N", "--azimuth", "NE"],
    ["launch", "--height", "100", "--lat", "45", "--csv"],
    ["range", "--speed", "100", "--lat", "48°51'24\"N", "--plain"],
    ["foucault", "--length", "67", "--lat", "48.85"],
    ["plumb"],
    ["forces", "--lat", "45", "--velocity", "0,100,0", "--mass", "2"],
    ["demo"],
    ["launch", "--speed", "800", "--angle", "1", "--lat", "45", "--drag", "G7", "--bc", "0.243", "--json"],
    ["launch", "--speed", "800", "--distance", "1000", "--lat", "45", "--drag", "G7", "--bc", "0.243"],
    ["--help"],
    ["fall", "--height", "-1", "--lat", "45"],  # the error path too
])
def test_scalar_commands_import_no_heavy_library(args):
    assert loaded(*args) == set()


def test_a_unit_loads_pint_only():
    # The units people type are read from pint's answers stored in units_table.txt: no pint at all.
    assert loaded("fall", "--height", "100ft", "--lat", "45", "--json") == set()
    # Other names pint knows from units.txt (kft) load pint, still without NumPy.
    assert loaded("fall", "--height", "0.1kft", "--lat", "45", "--json") == {"pint"}


def test_a_sweep_loads_numpy_only():
    assert loaded("fall", "--height", "10,100", "--lat", "45", "--json") == {"numpy"}


def test_pictures_load_their_library_only(tmp_path):
    saved = loaded("fall", "--height", "100", "--lat", "45", "--save", str(tmp_path / "f.png"))
    assert "matplotlib" in saved and "plotext" not in saved and "sympy" not in saved
    drawn = loaded("plumb", "--plot")
    assert "plotext" in drawn and "matplotlib" not in drawn


def test_derive_loads_sympy_and_nothing_numeric():
    assert loaded("derive", "parabola") == {"sympy"}


MODULES = """
import json, runpy, sys
argv = json.loads(sys.argv[1])
before = set(sys.modules)  # the probe's own imports (json) are not the program's
sys.argv = argv
try:
    if argv[0] == "rotframe":
        from rotframe.cli.entry import main
        main()
    else:
        runpy.run_path(argv[0], run_name="__main__")
except SystemExit:
    pass
sys.stderr.write("\\nMODULES " + json.dumps(sorted(set(sys.modules) - before)) + "\\n")
"""


def modules(*argv):
    """The modules a program imports (beyond the probe's own), counted, not timed."""
    done = subprocess.run([sys.executable, "-c", MODULES, json.dumps(list(argv))], capture_output=True, text=True,
                          timeout=900, env={**__import__("os").environ, "NO_COLOR": "1"})
    line = [x for x in done.stderr.splitlines() if x.startswith("MODULES ")][-1]
    return set(json.loads(line[len("MODULES "):]))


MINIMAL = str(__import__("pathlib").Path(__file__).resolve().parent.parent / "benchmarks" / "minimal_app.py")
OTHER_COMMANDS = {f"rotframe.commands.{n}" for n in ("launch", "range", "foucault", "plumb", "forces", "history")}


def test_a_json_one_liner_imports_its_own_command_and_nothing_else():
    """Beyond a minimal Typer app: rotframe's modules for fall, and the json module's C
    encoder; not the json package, not Rich, no table, figure, batch or other command."""
    extra = modules("rotframe", "fall", "--height", "100", "--lat", "45", "--json") - modules(MINIMAL, "line")
    assert {m for m in extra if not m.startswith("rotframe")} <= {"__future__", "_json"}
    assert not extra & (OTHER_COMMANDS | {"rotframe.tables", "rotframe.figures", "rotframe.cli.batch", "rotframe.api"})
    assert len(extra) <= 30, sorted(extra)


def test_a_table_one_liner_imports_no_more_than_a_minimal_rich_table_and_its_command():
    extra = modules("rotframe", "fall", "--height", "100", "--lat", "45") - modules(MINIMAL, "table")
    # Rich's cell widths of non-ASCII text (µm, °): the minimal table is all ASCII
    assert {m for m in extra if not m.startswith(("rotframe", "rich._unicode_data"))} <= {"__future__"}
    assert not extra & (OTHER_COMMANDS | {"rotframe.figures", "rotframe.cli.batch", "rotframe.api"})
    assert len(extra) <= 30, sorted(extra)
