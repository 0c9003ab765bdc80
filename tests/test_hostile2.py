"""Hostile input, second round (issue 21): each case the issue observed is a regression test here.

The cases are grouped as the issue lists them: derive's huge exponents, --input lines lost or
misreported, unbounded work, signals during --save, completion, the Python API, messages.
"""

import csv
import io
import json
import os
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import rotframe as rf
from rotframe.cli.app import app
from rotframe.errors import InputError

runner = CliRunner()
ROTFRAME = os.path.join(os.path.dirname(sys.executable), "rotframe")


def run(*args, stdin=None, env=None):
    return runner.invoke(app, [str(a) for a in args], input=stdin, env=env)


def records(result):
    return [json.loads(line) for line in result.stdout.splitlines()]


def script(*args, stdin=None, env=None, **kwargs):
    return subprocess.run([ROTFRAME, *args], input=stdin, capture_output=True, text=True, timeout=900,
                          env={**os.environ, "NO_COLOR": "1", **(env or {})}, **kwargs)


# ── derive: a short number with a huge exponent ─────────────────────────────
# The exact fraction of '1e999999999' is a billion-digit integer; it was built before any budget.

@pytest.mark.parametrize("potential, refusal", [("1e999999999*x", "larger than"), ("1e-999999999*x", "digits"),
                                                ("x*9e51", "larger than")])
def test_a_potential_number_with_a_huge_exponent_is_refused_at_once(potential, refusal):
    result = run("derive", "rotating", "--potential", potential)
    assert result.exit_code == 2 and "--potential" in result.stderr and refusal in result.stderr
    assert "Traceback" not in result.stderr


def test_a_potential_zero_with_a_huge_exponent_is_zero():
    from rotframe.expression import parse_potential

    assert parse_potential("0e999999999*x + z") == parse_potential("z")


@pytest.mark.parametrize("args", [("fall", "--lat", "0e999999999"), ("parabola", "--omega", "0e999999999"),
                                  ("fall", "--lat", "1e-999999999")])
def test_derive_with_a_zero_of_a_huge_exponent_puts_in_zero(args):
    result = run("derive", *args, "--json")
    assert result.exit_code == 0, result.stderr
    zero = run("derive", args[0], args[1], "0", "--json")
    # the same results as a typed 0 (the titles quote the text as typed)
    typed = args[2]
    assert [r.get("text", "").replace(typed, "0") for r in records(result)] == [r.get("text", "") for r in records(zero)]


def test_derive_from_python_with_huge_exponents_and_huge_ints():
    assert rf.derive("fall", lat="0e999999999").verified
    with pytest.raises(InputError, match="--height"):
        rf.derive("fall", height=10 ** 400)
    with pytest.raises(ValueError):  # InputError is a ValueError, as the API promises
        rf.derive("launch", speed=-(10 ** 400))


# ── --input: every line one record, whole-file problems before any output ─


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_bytes(text.encode("utf-8", "surrogateescape"))
    return str(path)


@pytest.mark.parametrize("text, rows", [('height,lat\n100,45\n"\n', [1, 2]), ('height,lat\n"\n', [1]),
                                        ('height,lat\n100,45\n"\n200,45\n', [1, 2, 3]),
                                        ('height,lat\n""\n', [1])])
def test_a_lone_quote_on_the_last_line_is_a_record(tmp_path, text, rows):
    result = run("fall", "--input", write(tmp_path, "q.csv", text), "--json")
    got = records(result)
    assert result.exit_code == 1 and [r["row"] for r in got] == rows
    assert sum("error" in r for r in got) == 1 and all("error" not in r for r in got if r.get("height_m"))


@pytest.mark.parametrize("escape", ["\\ud800", "\\udc80", "\\udfff"])
def test_a_lone_surrogate_escape_in_json_is_its_rows_error_not_the_batchs(tmp_path, escape):
    lines = ['{"height": 100, "lat": 45, "label": "%s"}' % escape, '{"height": 200, "lat": 45, "label": "ok"}']
    for name, text in (("s.jsonl", "\n".join(lines) + "\n"), ("s.json", "[" + ",".join(lines) + "]")):
        result = run("fall", "--input", write(tmp_path, name, text), "--json")
        got = records(result)
        assert result.exit_code == 1 and "internal error" not in result.stderr
        assert [r["row"] for r in got] == [1, 2] and got[0]["column"] == "label"
        assert "lone surrogate" in got[0]["error"] and "UTF-8" not in got[0]["error"]
        assert got[1]["height_m"] == 200.0 and got[1]["label"] == "ok"
    result = run("fall", "--input", write(tmp_path, "k.jsonl", '{"height": 1, "lat": 0, "\\ud800": 2}\n'), "--csv")
    assert result.exit_code == 1 and "\\ud800" in result.stdout


@pytest.mark.parametrize("key, says", [("row", "rename"), ("error", "rename"), ("heigth", "did you mean 'height'"),
                                       ("LAT", "did you mean 'lat'")])
def test_a_bad_key_late_in_json_lines_is_that_lines_error_and_the_batch_goes_on(tmp_path, key, says):
    good = json.dumps({"height": 100, "lat": 45})
    lines = [good] * 5000 + [json.dumps({"height": 100, "lat": 45, key: 3})] + [good] * 3
    result = run("fall", "--input", write(tmp_path, "late.jsonl", "\n".join(lines) + "\n"), "--json")
    got = records(result)
    assert result.exit_code == 1 and len(got) == 5004 and [r["row"] for r in got] == list(range(1, 5005))
    assert says in got[5000]["error"] and got[5000]["column"] == key
    assert all("error" not in r for r in got[:5000] + got[5001:])


def test_a_file_whose_columns_name_no_option_is_refused_before_any_record(tmp_path):
    # (not 'latitud': it is a near miss of --altitude, refused as such with its suggestion)
    result = run("fall", "--input", write(tmp_path, "es.csv", "altura,breitengrad\n100,45\n"), "--height", "10",
                 "--lat", "3", "--json")
    assert result.exit_code == 2 and result.stdout == ""
    assert "no column names an option" in result.stderr and "height" in result.stderr
    result = run("fall", "--input", write(tmp_path, "es.jsonl", '{"height": 1, "lat": 0}\n{"altura": 100}\n'), "--json")
    got = records(result)
    assert result.exit_code == 1 and [r["row"] for r in got] == [1, 2] and "names no option" in got[1]["error"]


def test_a_csv_header_problem_after_bad_rows_is_still_found_before_output(tmp_path):
    """The columns are checked on the header, not on the first good row (4,096 bad rows first)."""
    text = "height,lat,row\n" + "1,2,3,4\n" * 5000 + "100,45,1\n"
    result = run("fall", "--input", write(tmp_path, "h.csv", text), "--json")
    assert result.exit_code == 2 and result.stdout == "" and "'row'" in result.stderr


def test_an_error_blaming_several_options_names_plain_columns(tmp_path):
    from rotframe.cli.batch import _column_of

    assert _column_of("--omega, --radius, --g") == "omega, radius, g" and _column_of("--lat") == "lat"
    # a row the core refuses for two options together: the column field names both, no dashes
    result = run("foucault", "--input", write(tmp_path, "f.csv", "length,lat,omega\n67,45,100\n"), "--json")
    for record in records(result):
        if record.get("column"):
            assert "--" not in record["column"]


# Arbitrary text, line by line: every line that holds anything but spaces and separators is its
# own record, or part of one record of consecutive lines that is a well-formed quoted CSV row.
_line = st.text(alphabet='0123456789,;"x \t\udcff\u00e9\\', max_size=10)


def _covered(lines, start, stop):
    """Whether lines[start:stop] (0-based) are one well-formed CSV record."""
    text = "\n".join(lines[start:stop]) + "\n"
    try:
        rows = list(csv.reader(io.StringIO(text), strict=True))
    except csv.Error:
        return False
    return len(rows) == 1


@given(lines=st.lists(_line, max_size=12))
@settings(max_examples=150, suppress_health_check=[HealthCheck.function_scoped_fixture])
@example(lines=['"'])
@example(lines=["100,45", '"'])
@example(lines=['"', "100,45"])
@example(lines=['""'])
@example(lines=['1,"a', 'b",2', '"'])
def test_every_input_line_of_arbitrary_text_yields_one_record(tmp_path, lines):
    path = tmp_path / "any.csv"
    path.write_bytes(("height,lat\n" + "\n".join(lines) + "\n").encode("utf-8", "surrogateescape"))
    result = run("fall", "--input", str(path), "--json")
    assert result.exit_code in (0, 1) and "Traceback" not in result.stderr, result.stderr
    got = [r["row"] for r in records(result)]
    assert got == sorted(set(got)) and set(got) <= set(range(1, len(lines) + 1))
    filled = [n for n, line in enumerate(lines, start=1) if line.replace(",", "").strip()]
    for n in filled:
        if n in got:
            continue
        before = [r for r in got if r < n]
        after = [r for r in got if r > n]
        assert before, (lines, got, n)
        stop = after[0] - 1 if after else len(lines)
        assert '"' in lines[before[-1] - 1] and _covered(lines, before[-1] - 1, stop), (lines, got, n)


# ── the Python API ──────────────────────────────────────────────────────────


@pytest.mark.parametrize("height", ["complex", "numpy scalar", "array", "list", "quantity"])
def test_a_complex_number_is_refused_not_cut_to_its_real_part(height):
    import numpy as np

    value = {"complex": 10 + 2j, "numpy scalar": np.complex128(10), "array": np.array([10 + 1j, 20]),
             "list": [10, 20 + 0.5j], "quantity": None}[height]
    if value is None:
        import pint
        value = pint.UnitRegistry().Quantity(np.array([10 + 1j, 20]), "m")
    with pytest.raises(InputError, match="--height: a complex number"):
        rf.fall(height=value, lat=45)


def test_an_endless_iterable_is_refused_after_a_bounded_read():
    import itertools

    from rotframe.limits import MAX_CASES

    taken = []

    def endless():
        for n in itertools.count(1):
            taken.append(n)
            yield n

    with pytest.raises(InputError, match="--height: more than"):
        rf.fall(height=endless(), lat=45)
    assert len(taken) == MAX_CASES + 1  # read one past the cap, no further
    assert list(rf.fall(height=(h for h in (10, 20, 30)), lat=45).height_m) == [10.0, 20.0, 30.0]


def test_results_are_read_only_all_the_way_down():
    result = rf.fall(height=[10, 20], lat=[0, 45])
    before = result.east_exact_m.copy()
    with pytest.raises(ValueError):
        result.east_exact_m[0] = 5.0
    copy = result.to_dict()
    copy["east_exact_m"][0] = 5.0  # the copy is the caller's
    copy["landing_status_exact"].append("x")
    assert (result.east_exact_m == before).all() and result.to_dict()["east_exact_m"][0] == before[0]
    statuses = result.landing_status_exact  # text columns are lists: each read is a copy
    statuses.append("tampered")
    assert result.landing_status_exact == ["landed"] * 4 == result.to_dict()["landing_status_exact"]
    assert result.records()[0]["east_exact_m"] == before[0]


# ── messages ────────────────────────────────────────────────────────────────


@pytest.mark.parametrize("omega", ["1e-320", "1e-12", "-1e-300"])
def test_a_tiny_omega_is_blamed_for_the_default_duration_not_duration(omega):
    result = run("foucault", "--length", "67", "--lat", "45", f"--omega={omega}")
    assert result.exit_code == 2 and "--omega" in result.stderr and "error: --duration" not in result.stderr
    assert "give --duration" in result.stderr
    given = run("foucault", "--length", "67", "--lat", "45", f"--omega={omega}", "--duration", "3600", "--json")
    assert given.exit_code == 0, given.stderr  # with a duration, a tiny ω is a fine (if dull) question
    slow = run("foucault", "--length", "67", "--lat", "45", "--omega", "1e-9", "--json")
    assert slow.exit_code == 0 and records(slow)[0]["duration_s"] == pytest.approx(2 * 3.141592653589793 / 1e-9)


def test_rotframe_alone_prints_its_help_on_stderr_with_exit_2():
    done = script()
    assert done.returncode == 2 and done.stdout == "" and "Usage" in done.stderr and "fall" in done.stderr


LONG = "x" * 100_000


@pytest.mark.parametrize("args", [("history", LONG), ("derive", LONG), (LONG,), ("fall", "--height", "1", "--lat", "1",
                                  "--digits", LONG), ("fall", "--height", "1", "--lat", "1", "--dpi", LONG),
                                  ("derive", "fall", "--lat", LONG), ("fall", "--height", LONG)])
def test_a_long_value_is_not_echoed_whole(args):
    result = run(*args)
    assert result.exit_code == 2 and result.stderr.count("\n") == 1
    assert len(result.stderr) < 600 and "characters" in result.stderr  # its length is said instead


def test_a_carried_csv_cell_that_reads_as_a_formula_is_escaped(tmp_path):
    labels = ["=cmd|' /C calc'!A0", "+1+1", "-x", "@SUM(A1)", "-5", "plain", "1e3"]  # (cells are trimmed)
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerows([["height", "lat", "label"]] +
                                                      [["100", "45", label] for label in labels] + [["-1", "45", "=1"]])
    path = write(tmp_path, "inj.csv", buffer.getvalue())
    table = list(csv.DictReader(io.StringIO(run("fall", "--input", path, "--csv").stdout)))
    assert [t["label"] for t in table] == ["'=cmd|' /C calc'!A0", "'+1+1", "'-x", "'@SUM(A1)", "-5",
                                           "plain", "1e3", "'=1"]
    assert [r["label"] for r in records(run("fall", "--input", path, "--json"))] == [*labels, "=1"]  # data as is


# ── unbounded work, refused up front ────────────────────────────────────────


@pytest.mark.parametrize("extra, says", [((), "a table"), (("--plot",), "a picture"),
                                         (("--csv", "--save", "never.png"), "a picture")])
def test_a_sweep_too_large_for_a_table_or_picture_is_refused_before_computing(extra, says, monkeypatch):
    from rotframe import evaluate

    computed = []
    monkeypatch.setattr(evaluate, "evaluate", lambda *a, **k: computed.append(a) or pytest.fail("computed"))
    result = run("fall", "--height", "1:2000000:1", "--lat", "45", *extra)
    assert result.exit_code == 2 and result.stdout == "" and computed == []
    assert says in result.stderr and "--csv" in result.stderr and "--json" in result.stderr


def test_a_sweep_too_large_for_a_table_streams_as_machine_output():
    result = run("fall", "--height", "1:10001:1", "--lat", "45", "--csv")
    assert result.exit_code == 0 and result.stdout.count("\n") == 10002
    assert run("fall", "--height", "1:100:1", "--lat", "0:90:1").exit_code == 0  # 9,100 cases: a table
    picture = run("fall", "--height", "1:10001:1", "--lat", "45", "--plot")  # over a picture's limit
    assert picture.exit_code == 2 and "a picture" in picture.stderr and "at most 10000" in picture.stderr


def test_a_table_up_to_its_limit_is_not_refused(monkeypatch):
    """The table's limit is what was measured to draw (10⁵ cases): refused one case past it."""
    from rotframe.cli import run as running

    monkeypatch.setattr(running, "MAX_TABLE_CASES", 50)
    assert run("fall", "--height", "1:50:1", "--lat", "45").exit_code == 0
    refused = run("fall", "--height", "1:51:1", "--lat", "45")
    assert refused.exit_code == 2 and "51 cases are too many for a table (at most 50)" in refused.stderr


def test_a_nonlinear_sweep_is_capped_by_its_swings_before_integrating(monkeypatch):
    import scipy  # noqa: F401 (the test extra installs it)
    from rotframe.core import pendulum

    swings = []
    monkeypatch.setattr(pendulum, "swing", lambda *a, **k: swings.append(a) or pytest.fail("integrated"))
    result = run("foucault", "--length", "67", "--lat", "1:90:0.01", "--nonlinear")
    assert result.exit_code == 2 and "--nonlinear" in result.stderr and "swings" in result.stderr and swings == []
    # 20 cases of one sidereal day at 67 m: about 105,000 swings, over the cap of one case
    result = run("foucault", "--length", "67", "--lat", "1:20:1", "--nonlinear")
    assert result.exit_code == 2 and "20 cases" in result.stderr
    assert swings == []


def test_a_huge_columns_is_bounded():
    done = script("--help", env={"COLUMNS": "999999999"})
    assert done.returncode == 0 and len(done.stdout) < 200_000 and "fall" in done.stdout
    longest = max(len(line) for line in done.stdout.splitlines())
    assert longest <= 1000
    table = script("fall", "--height", "1,2", "--lat", "45", env={"COLUMNS": "999999999"})
    assert table.returncode == 0 and max(len(line) for line in table.stdout.splitlines()) <= 1000


# ── signals during --save ───────────────────────────────────────────────────

_SIGNAL_PROBE = """
import os, signal, sys
from matplotlib.figure import Figure
name, ignore = sys.argv[1], sys.argv[2] == "ignore"
# the disposition a program started from a shell has (set here: under nohup, SIGHUP would arrive
# ignored already); for SIGINT that is Python's own KeyboardInterrupt handler
default = signal.default_int_handler if name == "SIGINT" else signal.SIG_DFL
signal.signal(getattr(signal, name), signal.SIG_IGN if ignore else default)
real = Figure.savefig
def savefig(self, target, **kwargs):
    real(self, target, **kwargs)  # the temporary file is written, then the signal arrives
    os.kill(os.getpid(), getattr(signal, name))
Figure.savefig = savefig
from rotframe.cli.app import app
sys.argv = ["rotframe", "fall", "--height", "100", "--lat", "45", "--save", "out.png"]
app()
"""


@pytest.mark.parametrize("name", ["SIGTERM", "SIGHUP", "SIGINT"])
def test_a_signal_during_save_leaves_no_temporary_file(tmp_path, name):
    import signal

    import matplotlib  # noqa: F401 (the plot extra installs it)
    done = subprocess.run([sys.executable, "-c", _SIGNAL_PROBE, name, "no"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=900)
    assert sorted(os.listdir(tmp_path)) == [], (done.stderr, os.listdir(tmp_path))
    if name == "SIGINT":
        assert done.returncode != 0 and "Traceback" not in done.stderr
    else:  # ended by the signal itself, as without rotframe's handler, once the file is gone
        assert done.returncode == -getattr(signal, name), done.stderr


def test_an_ignored_hangup_stays_ignored_during_save(tmp_path):
    """Under nohup, SIGHUP is ignored: the picture is written as asked."""
    import matplotlib  # noqa: F401 (the plot extra installs it)
    done = subprocess.run([sys.executable, "-c", _SIGNAL_PROBE, "SIGHUP", "ignore"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    assert sorted(os.listdir(tmp_path)) == ["out.png"]


# ── completion ──────────────────────────────────────────────────────────────


@pytest.mark.parametrize("cword", ["", "abc", " ", "1.5", None])
def test_completion_with_a_comp_cword_that_is_no_number(cword):
    env = {"_ROTFRAME_COMPLETE": "complete_bash", "COMP_WORDS": "rotframe fa"}
    if cword is not None:
        env["COMP_CWORD"] = cword
    done = script(env=env)
    assert done.returncode == 0 and "internal error" not in done.stderr, done.stderr
    assert done.stdout.split() == ["fall"]


def test_completion_without_its_shell_variables():
    environment = {k: v for k, v in os.environ.items() if k not in ("COMP_WORDS", "COMP_CWORD")}
    for shell in ("complete_bash", "complete_zsh", "complete_fish"):
        done = subprocess.run([ROTFRAME], env={**environment, "_ROTFRAME_COMPLETE": shell}, capture_output=True,
                              text=True, timeout=900)
        assert done.returncode == 0 and "internal error" not in done.stderr, (shell, done.stderr)


# ── a deterministic suite ───────────────────────────────────────────────────


def test_the_suite_profile_is_derandomized_without_a_database():
    assert settings.default.derandomize is True and settings.default.database is None
    assert settings.default.deadline is None and HealthCheck.too_slow in settings.default.suppress_health_check


def test_a_property_test_tries_the_same_inputs_every_run():
    """Twice the same @given test, as two runs of the suite would run it: the same inputs, in
    the same order (with a random seed, or a database replaying a past failure, they differ)."""
    def inputs():
        seen = []

        @given(text=st.text(max_size=20), number=st.integers())
        @settings(max_examples=40)
        def probe(text, number):
            seen.append((text, number))

        probe()
        return seen

    first = inputs()
    assert len(first) > 10 and first == inputs()


def test_a_sized_iterable_too_long_is_refused_without_reading_it():
    class Huge:
        def __len__(self):
            return 10 ** 9

        def __iter__(self):
            pytest.fail("read")

    for value in (Huge(), range(10 ** 30)):
        with pytest.raises(InputError, match="at most 2000000"):
            rf.fall(height=value, lat=45)
