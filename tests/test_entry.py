"""The console script's fast path (cli/entry.py) against the Typer app it stands in for.

Every call the fast path takes is run both ways, each in a fresh process, and must give
the same bytes on stdout and stderr and the same exit status; the calls it must leave to
the Typer app are checked to be left (``plan`` is None), so help, completion, pictures,
batches and every usage error keep the app's own handling."""

import os
import shlex
import subprocess
import sys

import pytest

from rotframe import commands
from rotframe.cli import entry
from rotframe.registry import NAMES

FAST = "from rotframe.cli.entry import main; main()"
TYPER = "from rotframe.cli.app import main; main()"
ENV = {**os.environ, "COLUMNS": "120", "NO_COLOR": "1"}
ENV.pop("_ROTFRAME_COMPLETE", None)


def examples():
    """Each numeric command's own example, as its help shows it."""
    return [shlex.split(commands.get(name).example)[1:] for name in NAMES]


TAKEN = [
    *examples(),
    *[words + [fmt] for words in examples() for fmt in ("--json", "--csv", "--plain")],
    ["fall", "--height", "100", "--lat", "45", "--digits", "7"],
    ["fall", "--height=100", "--lat=-45", "--digits=17"],
    ["fall", "--lat", "-45", "--height", "100ft", "--json"],
    ["fall", "--lat", "-.5", "--height", "1e3", "--plain"],
    ["fall", "--height", "10:100:10", "--lat", "45", "--csv"],  # a sweep
    ["fall", "--height", "", "--lat", "45"],  # an empty value: the reader's message
    ["fall", "--height", "100", "--lat", "95"],  # the reader's error, exit 2
    ["fall", "--height", "100", "--lat", "45", "--json", "--csv"],  # two formats: exit 2
    ["fall", "--lat", "45"],  # a required option missing
    ["launch", "--speed", "100", "--lat", "45", "--lofted", "--json"],  # an on/off option without a body
    ["launch", "--speed", "800", "--lat", "45", "--drag", "G7", "--bc", "0.243", "--distance", "1000",
     "--azimuth", "E", "--json"],
    ["foucault", "--length", "67", "--lat", "45", "--nonlinear", "--json"],
    ["station", "--radius", "224", "--rpm", "2", "--height", "1.5", "--digits", "4"],
]

LEFT = [
    [], ["--help"], ["--version"], ["fall", "--help"], ["fall", "-h"], ["derive", "parabola"], ["history", "reich"],
    ["demo"], ["fall", "--height", "100", "ft", "--lat", "45"],  # a unit that lost its quotes
    ["fall", "--height", "100", "--height", "200", "--lat", "45"],  # given twice
    ["fall", "--height"],  # no value
    ["fall", "--lat", "--json"],  # a value that is an option
    ["fall", "--lat", "-x", "--height", "1"],
    ["fall", "--height", "100", "--lat", "45", "--input", "cases.csv"],
    ["fall", "--height", "100", "--lat", "45", "--save", "f.png"],
    ["fall", "--height", "100", "--lat", "45", "--plot"],
    ["fall", "--height", "100", "--lat", "45", "--debug"],
    ["fall", "--height", "100", "--lat", "45", "--digits", "0"],
    ["fall", "--height", "100", "--lat", "45", "--digits", "١"],  # an Arabic-Indic digit
    ["fall", "--height", "100", "--lat", "45", "--json=1"],
    ["launch", "--speed", "100", "--lat", "45", "--lofted=yes"],
    ["fall", "--hieght", "100"], ["fall", "--", "--height", "100"], ["fal", "--height", "100"],
]


def run(program, words):
    done = subprocess.run([sys.executable, "-c", program, *words], capture_output=True, env=ENV, timeout=900)
    return done.returncode, done.stdout, done.stderr


@pytest.mark.parametrize("words", TAKEN, ids=" ".join)
def test_the_fast_path_says_what_the_typer_app_says(words):
    assert entry.plan(words) is not None
    fast = run(FAST, words)
    assert fast == run(TYPER, words)
    assert fast[1] or fast[2]  # it said something


@pytest.mark.parametrize("words", LEFT, ids=" ".join)
def test_every_other_call_is_left_to_the_typer_app(words):
    assert entry.plan(words) is None


def test_completion_is_left_to_the_typer_app(monkeypatch):
    monkeypatch.setenv("_ROTFRAME_COMPLETE", "complete_bash")
    assert entry.plan(["fall", "--height", "100", "--lat", "45"]) is None


def test_what_the_fast_path_reads():
    declaration, given, settings = entry.plan(["launch", "--speed=100", "--lat", "-45", "--lofted", "--json",
                                               "--digits", "5"])
    assert declaration.name == "launch"
    assert given == {"speed": "100", "lat": "-45", "lofted": True}
    assert settings == {"json_output": True, "digits": 5}


def test_a_fast_one_liner_imports_no_typer():
    probe = "import sys; from rotframe.cli.entry import main\ntry:\n main()\nexcept SystemExit: pass\n" \
            "sys.stderr.write('\\nTYPER ' + str('typer' in sys.modules))"
    done = subprocess.run([sys.executable, "-c", probe, "fall", "--height", "100", "--lat", "45", "--json"],
                          capture_output=True, text=True, env=ENV, timeout=900)
    assert done.stderr.rstrip().endswith("TYPER False") and done.stdout.startswith('{"command": "fall"')


@pytest.mark.parametrize("env", [{"PYTHONIOENCODING": "ascii"}, {"COLUMNS": "0"}, {"COLUMNS": "100000"}],
                         ids=lambda e: " ".join(f"{k}={v}" for k, v in e.items()))
def test_any_terminal_gets_the_same_from_both(env, monkeypatch):
    words = ["launch", "--speed", "100", "--angle", "45", "--azimuth", "ENE", "--lat", "45"]
    monkeypatch.setitem(ENV, "COLUMNS", env.get("COLUMNS", ENV["COLUMNS"]))
    for name, value in env.items():
        monkeypatch.setitem(ENV, name, value)
    assert run(FAST, words) == run(TYPER, words)


def test_ctrl_c_ends_both_alike():
    """SIGINT during a long sweep: exit 130 (128 + SIGINT) and no traceback, from either path."""
    import signal

    words = ["fall", "--height", "1:1e6:1", "--lat", "45", "--csv"]
    assert entry.plan(words) is not None
    ends = []
    for program in (FAST, TYPER):
        # Ctrl-C's default action in the child, as in a terminal: a test runner started in the
        # background of a shell (`cmd &`) has SIGINT ignored, and Python then keeps it ignored.
        child = subprocess.Popen([sys.executable, "-c", program, *words], stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, env=ENV,
                                 preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        assert child.stdout.readline().startswith(b"height_m,")  # the sweep is under way, its header written
        child.send_signal(signal.SIGINT)
        _out, err = child.communicate(timeout=900)
        ends.append((child.returncode, err))
    assert ends[0] == ends[1] == (130, b"")
