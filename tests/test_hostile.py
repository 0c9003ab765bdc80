"""Hostile and messy input outside the parsers: files, pictures, streams, terminals.

Each case observed in the issue is a regression test here (the parsers' own
hostile cases are in test_parsing.py, the potential's in test_expression.py).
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

from rotframe.cli.app import app
from rotframe.core import launch

runner = CliRunner()
ROTFRAME = os.path.join(os.path.dirname(sys.executable), "rotframe")


def run(*args, stdin=None):
    return runner.invoke(app, [str(a) for a in args], input=stdin)


def records(result):
    return [json.loads(line) for line in result.stdout.splitlines()]


def write(tmp_path, name, text, encoding="utf-8"):
    path = tmp_path / name
    path.write_text(text, encoding=encoding)
    return str(path)


def script(*args, stdin=None, env=None, **kwargs):
    return subprocess.run([ROTFRAME, *args], input=stdin, capture_output=True, text=True, timeout=900,
                          env={**os.environ, "NO_COLOR": "1", **(env or {})}, **kwargs)


# ── --input: formats ────────────────────────────────────────────────────────

def test_a_json_array_is_read_not_taken_for_a_csv_header(tmp_path):
    path = write(tmp_path, "rows.json", json.dumps([{"height": 100, "lat": 45}, {"height": "50ft", "lat": "10S"}]))
    rows = records(run("fall", "--input", path, "--json"))
    assert [r["row"] for r in rows] == [1, 2] and rows[1]["height_m"] == pytest.approx(15.24)


@pytest.mark.parametrize("text", ["\ufeffheight,lat\n100,45\n", "\ufeff{\"height\": 100, \"lat\": 45}\n",
                                  "\ufeff[{\"height\": 100, \"lat\": 45}]", "height,lat\r\n100,45\r\n"])
def test_bom_and_crlf_on_stdin_and_in_json(text):
    result = run("fall", "--input", "-", "--json", stdin=text.encode("utf-8"))
    assert result.exit_code == 0, result.stderr
    assert records(result)[0]["height_m"] == 100.0


@pytest.mark.parametrize("delimiter", [";", "\t"])
def test_semicolon_and_tab_separated_files(tmp_path, delimiter):
    path = write(tmp_path, "rows.csv", f"height{delimiter}lat\n100{delimiter}45\n200{delimiter}-30\n")
    rows = records(run("fall", "--input", path, "--json"))
    assert [(r["height_m"], r["latitude_deg"]) for r in rows] == [(100.0, 45.0), (200.0, -30.0)]


def test_dev_zero_is_refused_at_once_not_read_whole():
    done = script("fall", "--input", "/dev/zero", "--json")
    assert done.returncode == 2 and "without ending" in done.stderr and done.stdout == ""


def test_a_huge_field_is_an_error_record_not_an_internal_error(tmp_path):
    path = write(tmp_path, "rows.csv", "height,lat\n100,45\n" + "1" * 200_000 + ",45\n30,45\n")
    result = run("fall", "--input", path, "--json")
    rows = records(result)
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3]
    assert "error" in rows[1] and rows[2]["height_m"] == 30.0


@pytest.mark.parametrize("fmt", ["csv", "jsonl"])
def test_an_overlong_line_is_its_own_error_and_the_rest_is_read(tmp_path, fmt):
    long = "1" * (2 << 20)
    if fmt == "csv":
        text = f"height,lat\n100,45\n{long},45\n200,45\n"
    else:
        text = '{"height": 100, "lat": 45}\n{"height": "' + long + '"}\n{"height": 200, "lat": 45}\n'
    rows = records(run("fall", "--input", write(tmp_path, f"long.{fmt}", text), "--json"))
    assert [r["row"] for r in rows] == [1, 2, 3]
    assert "longer than" in rows[1]["error"] and rows[2]["height_m"] == 200.0


def test_a_quoted_record_over_two_lines_keeps_the_file_numbering(tmp_path):
    rows = records(run("fall", "--input", write(tmp_path, "q.csv", 'height,lat\n"1,\n2",45\n5,45\n'), "--json"))
    assert [r["row"] for r in rows] == [1, 3]


def test_a_closed_stdin_is_a_clear_error():
    done = subprocess.run(f"'{ROTFRAME}' fall --input - --json <&-", shell=True, executable="/bin/bash",
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 2 and "standard input is closed" in done.stderr


# ── --input: rows ───────────────────────────────────────────────────────────

def test_empty_optional_cells_next_to_filled_ones(tmp_path):
    path = write(tmp_path, "p.csv", "length,lat,amplitude\n67,48.85,3\n67,48.85,\n10,45,0.2\n")
    result = run("foucault", "--input", path, "--json")
    rows = records(result)
    assert result.exit_code == 0 and [r["amplitude_m"] for r in rows] == [3.0, 67 / 20, 0.2]
    path = write(tmp_path, "m.csv", 'lat,velocity,mass\n45,"0,100,0",2\n45,"0,100,0",\n')
    rows = records(run("forces", "--input", path, "--json"))
    assert "coriolis_up_N" in rows[0] and "coriolis_up_N" not in rows[1]


def test_vertical_rows_among_ordinary_launches(tmp_path):
    path = write(tmp_path, "l.csv", "speed,angle,lat\n100,45,45\n40,90,45\n")
    result = run("launch", "--input", path, "--csv")
    table = list(csv.DictReader(io.StringIO(result.stdout)))
    assert result.exit_code == 0 and table[0]["range_m"] and not table[0]["land_east_exact_m"]
    assert float(table[1]["land_east_exact_m"]) == pytest.approx(launch.vertical_throw(45.0, speed_m_s=40.0)
                                                                .land_east_exact_m, rel=1e-13)


def test_a_json_number_in_exponent_notation_is_taken(tmp_path):
    path = write(tmp_path, "r.jsonl", json.dumps({"height": 0.00001, "lat": 45}) + "\n")
    rows = records(run("fall", "--input", path, "--json"))
    assert rows[0]["height_m"] == 1e-05


def test_row_numbers_are_the_files_data_line_numbers(tmp_path):
    path = write(tmp_path, "b.csv", "height,lat\n100,45\n\n-1,45\n\n200,45\n")
    rows = records(run("fall", "--input", path, "--json"))
    assert [r["row"] for r in rows] == [1, 3, 5] and "error" in rows[1]


def test_all_rows_bad_still_carry_row_numbers_in_csv(tmp_path):
    path = write(tmp_path, "bad.csv", "height,lat\n-1,45\nabc,45\n")
    result = run("fall", "--input", path, "--csv")
    table = list(csv.DictReader(io.StringIO(result.stdout)))
    assert result.exit_code == 1 and [t["row"] for t in table] == ["1", "2"] and all(t["error"] for t in table)


def test_extra_columns_are_carried_through(tmp_path):
    path = write(tmp_path, "x.csv", "name,height,lat,label\nA,100,45,tower\nB,-1,45,pit\n")
    result = run("fall", "--input", path, "--json")
    rows = records(result)
    assert rows[0]["name"] == "A" and rows[0]["label"] == "tower" and rows[1]["name"] == "B"
    table = list(csv.DictReader(io.StringIO(run("fall", "--input", path, "--csv").stdout)))
    assert [t["label"] for t in table] == ["tower", "pit"]


@pytest.mark.parametrize("name", ["row", "command", "warnings", "error", "east_exact_m"])
def test_a_column_named_like_an_output_key_is_refused_not_overwritten(tmp_path, name):
    result = run("fall", "--input", write(tmp_path, "x.csv", f"height,lat,{name}\n100,45,7\n"), "--json")
    assert result.exit_code == 2 and f"'{name}'" in result.stderr and "rename" in result.stderr


def test_a_misspelt_option_column_is_refused_with_a_suggestion(tmp_path):
    result = run("fall", "--input", write(tmp_path, "x.csv", "heigth,lat\n1,2\n"), "--json")
    assert result.exit_code == 2 and "did you mean 'height'" in result.stderr
    for header, meant in (("height,LAT", "lat"), ("Height,lat", "height")):  # not carried through as labels
        result = run("fall", "--input", write(tmp_path, "x.csv", f"{header}\n1,2\n"), "--json")
        assert result.exit_code == 2 and f"did you mean '{meant}'" in result.stderr


def test_a_one_column_file_with_another_separator_gets_a_hint(tmp_path):
    result = run("fall", "--input", write(tmp_path, "x.csv", "height|lat\n1|2\n"), "--json")
    assert result.exit_code in (1, 2)
    assert "height|lat" in result.stderr or "separated" in result.stdout + result.stderr


cells = st.one_of(st.sampled_from(["100", "45", "-5", "abc", "100ft", "", "10,20", "N45", "1e-3", "90"]),
                  st.text(alphabet="0123456789.-eE ,:;°'\"NSft", max_size=6))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(rows=st.lists(st.one_of(st.just(None), st.tuples(cells, cells, st.text(alphabet="abc", max_size=3))),
                     max_size=12))
def test_every_data_line_yields_exactly_one_record_in_order(tmp_path, rows):
    """Good, bad, blank and extra-column rows: one record each (blank lines: none), in
    order, numbered by data line."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["height", "lat", "label"])
    expected = []
    for number, row in enumerate(rows, start=1):
        if row is None:
            buffer.write("\n")
            continue
        writer.writerow(row)
        if any(cell.strip() for cell in row):
            expected.append(number)
    path = tmp_path / "accounting.csv"
    path.write_text(buffer.getvalue(), encoding="utf-8")
    result = run("fall", "--input", str(path), "--json")
    assert result.exit_code in (0, 1), (buffer.getvalue(), result.stderr)
    got = [r["row"] for r in records(result)]
    assert got == expected


def test_a_quote_that_never_closes_swallows_no_rows(tmp_path):
    """A stray '"' used to make the rest of the file one cell of one row (silently lost rows)."""
    path = write(tmp_path, "q.csv", 'height,lat\n100,45\n200,"45\n300,45\n\n400,"30\n500,30\n')
    result = run("fall", "--input", path, "--json")
    rows = records(result)
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3, 5, 6]
    assert "does not close into a row" in rows[1]["error"] and "the 3 lines after it are read one by one" in rows[1]["error"]
    assert rows[2]["height_m"] == 300.0 and rows[4]["height_m"] == 500.0
    assert "does not close into a row" in rows[3]["error"]
    # a quoted cell over two lines that does close is one record, as CSV says
    path = write(tmp_path, "m.csv", 'height,lat,label\n100,45,"two\nlines"\n200,30,x\n')
    rows = records(run("fall", "--input", path, "--json"))
    assert [(r["row"], r["label"]) for r in rows] == [(1, "two\nlines"), (3, "x")]
    # the same stray quote on a last line without its line end (Python's csv reads 100,"45 as
    # 100 and 45); a last line that closes its quotes is read
    for text, error in (('height,lat\n100,"45', True), ('height,lat\n100,"45"', False),
                        ('height,lat\n"100",45', False)):
        rows = records(run("fall", "--input", write(tmp_path, "e.csv", text), "--json"))
        assert len(rows) == 1 and ("does not close into a row" in rows[0].get("error", "")) is error, text
        assert error or rows[0]["height_m"] == 100.0


def test_a_csv_file_with_blank_first_lines_is_told_where_its_header_must_be():
    result = run("fall", "--input", "-", stdin="\n\nheight,lat\n100,45\n")
    assert result.exit_code == 2 and result.stdout == ""
    assert "the first line is blank; a CSV file's first line names its columns (the header)" in result.stderr


def test_a_quoted_cell_past_the_line_limit_is_cut_and_the_rest_read(tmp_path, monkeypatch):
    from rotframe.cli import batch

    monkeypatch.setattr(batch, "MAX_LINE", 200)
    lines = ['100,"45'] + ["x" * 50] * 8 + ["300,45"]
    path = write(tmp_path, "cut.csv", "height,lat\n" + "\n".join(lines) + "\n")
    rows = records(run("fall", "--input", path, "--json"))
    assert rows[0]["row"] == 1 and "more than 200 characters" in rows[0]["error"]
    assert rows[-1]["row"] == 10 and rows[-1]["height_m"] == 300.0
    assert [r["row"] for r in rows] == sorted({r["row"] for r in rows})


@pytest.mark.parametrize("name, content, where", [
    ("bad.csv", b'height,lat\n100,45\n200,4\xff5\n300,45\n', "is not UTF-8 text (byte 0xff"),
    ("bad.jsonl", b'{"height":100,"lat":45}\n{"height":200,"lat":"4\xff5"}\n{"height":300,"lat":45}\n',
     "is not UTF-8 text (byte 0xff"),
    ("bad.json", b'[{"height":100,"lat":45},{"height":200,"lat":"4\xff5"},{"height":300,"lat":45}]',
     "is not UTF-8 text (byte 0xff"),
])
def test_a_byte_that_is_not_utf8_is_its_rows_error(tmp_path, name, content, where):
    """It used to end the batch with exit 2 after the rows before it were printed."""
    path = tmp_path / name
    path.write_bytes(content)
    result = run("fall", "--input", str(path), "--json")
    rows = records(result)
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3]
    assert where in rows[1]["error"] and rows[2]["height_m"] == 300.0 and rows[1]["column"] == "lat"
    assert "Traceback" not in result.stderr


def test_a_binary_file_is_refused_at_once(tmp_path):
    path = tmp_path / "picture.png"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe")
    result = run("fall", "--input", str(path), "--json")
    assert result.exit_code == 2 and "not UTF-8 text" in result.stderr and result.stdout == ""


def test_a_json_array_broken_late_ends_with_an_error_record(tmp_path):
    """The records before the break were already written: exit 1 and a last record saying where
    reading stopped, not exit 2 after output (which a script would read as 'nothing done')."""
    path = write(tmp_path, "late.json", '[{"height":100,"lat":45},\n{"height":200,"lat":45},\n{"height": 5 x}, {}]')
    result = run("fall", "--input", path, "--json")
    rows = records(result)
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3]
    assert "record 3 is not valid JSON" in rows[2]["error"] and "the rest of the file is not read" in rows[2]["error"]
    path = write(tmp_path, "sep.json", '[{"height":100,"lat":45} {"height":200,"lat":45}]')
    rows = records(run("fall", "--input", path, "--json"))
    assert [r["row"] for r in rows] == [1, 2] and "expected ',' or ']' after record 1" in rows[1]["error"]
    path = write(tmp_path, "first.json", '[{"height": 5 x}]')  # nothing read yet: the file is refused
    result = run("fall", "--input", path, "--json")
    assert result.exit_code == 2 and result.stdout == ""


def test_a_line_that_never_ends_late_in_the_file_is_the_last_record(tmp_path, monkeypatch):
    from rotframe.cli import batch

    monkeypatch.setattr(batch, "MAX_LINE", 100)
    monkeypatch.setattr(batch, "MAX_SKIP", 1000)
    path = write(tmp_path, "runaway.csv", "height,lat\n100,45\n200,45\n" + "9" * 5000)
    result = run("fall", "--input", path, "--json")
    rows = records(result)
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3]
    assert "runs on for more than 1000 characters" in rows[2]["error"]


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(lines=st.lists(st.text(alphabet='0123456789,"x \udcff', max_size=8), max_size=10))
@example(lines=["1", '"'])  # found by Hypothesis (issue 21): a lone quote on the last line gave no record
def test_stray_quotes_and_bad_bytes_lose_no_line(tmp_path, lines):
    """Whatever the lines, the batch ends normally, its rows are data lines in order, and the
    last non-blank line is reached (nothing is swallowed to the end of the file)."""
    path = tmp_path / "messy.csv"
    path.write_bytes(("height,lat\n" + "\n".join(lines) + "\n").encode("utf-8", "surrogateescape"))
    result = run("fall", "--input", str(path), "--json")
    assert result.exit_code in (0, 1) and "Traceback" not in result.stderr, result.stderr
    got = [r["row"] for r in records(result)]
    filled = [n for n, line in enumerate(lines, start=1) if line.strip(" ,")]
    assert got == sorted(set(got)) and set(got) <= set(range(1, len(lines) + 1))
    if filled:
        assert got and got[-1] <= filled[-1]
        if lines[-1].strip(" ,") and lines[-1].count('"') == 1 and '"' not in "".join(lines[:-1]):
            assert got[-1] == len(lines)  # a last line opening a quote that never closes is its own record
        if '"' not in "".join(lines):
            assert got == filled
        else:  # the last filled line is its own record or inside a quoted cell that began on a reported row
            assert got[-1] <= filled[-1]


# ── --save ──────────────────────────────────────────────────────────────────

FALL = ["fall", "--height", "100", "--lat", "45"]


def test_save_never_clobbers_a_file_created_meanwhile(tmp_path, monkeypatch):
    from rotframe.cli import plots

    target = tmp_path / "race.png"
    real = plots.check_save_path

    def check_then_someone_writes(path, force):
        fmt = real(path, force)
        target.write_bytes(b"theirs")  # a parallel run, between the check and the write
        return fmt

    monkeypatch.setattr(plots, "check_save_path", check_then_someone_writes)
    result = run(*FALL, "--save", target)
    assert result.exit_code == 2 and "meanwhile" in result.stderr and target.read_bytes() == b"theirs"
    assert not [p for p in os.listdir(tmp_path) if p.startswith(".rotframe-")]


def test_a_dangling_symlink_is_refused_without_force(tmp_path):
    link = tmp_path / "link.png"
    link.symlink_to(tmp_path / "missing.png")
    result = run(*FALL, "--save", link)
    assert result.exit_code == 2 and "link" in result.stderr and result.stdout == ""
    assert run(*FALL, "--save", link, "--force").exit_code == 0


def test_an_unwritable_folder_gives_a_clean_message(tmp_path, monkeypatch):
    monkeypatch.setattr(os, "access", lambda path, mode: False)
    result = run(*FALL, "--save", tmp_path / "x.png")
    assert result.exit_code == 2 and "not writable" in result.stderr and result.stdout == ""


def test_a_huge_duration_draws_a_bounded_figure():
    from rotframe import commands, evaluate
    from rotframe.figures import MAX_POINTS, figure_for

    command = commands.get("foucault")
    report = evaluate.evaluate(command, evaluate.parse(command, {"length": "67", "lat": "45", "duration": "1e10"}))
    figure = figure_for(report)
    assert all(len(series.x) <= MAX_POINTS for panel in figure.panels for series in panel.series)


@pytest.mark.parametrize("args", [["foucault", "--length", "67", "--lat", "0,45", "--plot"],
                                  ["launch", "--speed", "100", "--angle", "45", "--lat", "45", "--omega", "0.5",
                                   "--plot"],
                                  ["plumb", "--lat", "0:90:15", "--plot"]])
def test_pictures_of_valid_input_are_drawn(args):
    result = run(*args)
    assert result.exit_code == 0, (result.stderr, result.exception)
    assert "internal error" not in result.stderr


# ── streams and terminals ───────────────────────────────────────────────────

def test_closed_stdout_and_stderr():
    done = subprocess.run(f"'{ROTFRAME}' fall --height 100 --lat 45 >&-", shell=True, executable="/bin/bash",
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 1 and "standard output is closed" in done.stderr and "Traceback" not in done.stderr
    done = subprocess.run(f"'{ROTFRAME}' fall --height 1e5 --lat 45 2>&-", shell=True, executable="/bin/bash",
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0 and "east" in done.stdout


ASCII_RUNS = [["fall", "--height", "100", "--lat", "45"], ["fall", "--height", "10,100", "--lat", "0:90:45"],
              ["launch", "--speed", "100", "--angle", "45", "--lat", "45"], ["foucault", "--length", "67", "--lat",
                                                                             "48.85"],
              ["plumb"], ["forces", "--lat", "45", "--velocity", "0,100,0"], ["history", "reich"], ["demo"],
              ["--help"], ["fall", "--help"], ["derive", "parabola"], ["fall", "--height", "100", "--lat", "45",
                                                                        "--plot"]]


@pytest.mark.parametrize("encoding", ["ascii", "latin-1", "cp1252"])
@pytest.mark.parametrize("args", ASCII_RUNS, ids=[" ".join(a) for a in ASCII_RUNS])
def test_any_encoding_gets_complete_output(args, encoding):
    done = subprocess.run([ROTFRAME, *args], capture_output=True, timeout=900,
                          env={**os.environ, "NO_COLOR": "1", "PYTHONIOENCODING": encoding})
    assert done.returncode in (0, 1) and b"Traceback" not in done.stderr, done.stderr
    done.stdout.decode(encoding)  # encodable in the terminal's own encoding
    assert done.stdout.strip()


def test_c_locale_without_utf8_mode():
    done = subprocess.run([ROTFRAME, "fall", "--height", "100", "--lat", "45"], capture_output=True, timeout=900,
                          env={**os.environ, "PYTHONUTF8": "0", "LC_ALL": "C", "PYTHONIOENCODING": ""})
    assert done.returncode == 0 and b"deflection" in done.stdout


@pytest.mark.parametrize("encoding", ["ascii", "latin-1"])
def test_machine_output_keeps_the_data_whatever_the_terminal_encoding(tmp_path, encoding):
    """A carried-through label and the warnings used to be respelled ('Zürich' as 'Zuerich') for
    an ASCII terminal: JSON now escapes, CSV and plain text go out as UTF-8."""
    path = write(tmp_path, "labels.csv", "height,lat,label\n100,45,Zürich °\n1e6,45,ω ≈ 7e-5\n")
    env = {**os.environ, "NO_COLOR": "1", "PYTHONIOENCODING": encoding}
    outputs = {fmt: subprocess.run([ROTFRAME, "fall", "--input", path, fmt], capture_output=True, env=env,
                                   timeout=900) for fmt in ("--json", "--csv", "--plain")}
    for done in outputs.values():
        assert done.returncode == 0 and b"Traceback" not in done.stderr, done.stderr
    rows = [json.loads(line) for line in outputs["--json"].stdout.decode("ascii").splitlines()]
    assert [r["label"] for r in rows] == ["Zürich °", "ω ≈ 7e-5"]
    assert any("ωT" in w for w in rows[1]["warnings"]) and "≈" not in outputs["--json"].stdout.decode("ascii")
    table = list(csv.DictReader(io.StringIO(outputs["--csv"].stdout.decode("utf-8"))))
    assert [r["label"] for r in table] == ["Zürich °", "ω ≈ 7e-5"] and table[1]["warnings"] == "; ".join(rows[1]["warnings"])
    plain = outputs["--plain"].stdout.decode("utf-8")
    assert "label\tZürich °" in plain and "label\tω ≈ 7e-5" in plain


def test_a_full_disk_is_a_clean_error():
    for args in (["--csv"], ["--json"], []):
        with open("/dev/full", "w") as full:
            done = subprocess.run([ROTFRAME, "fall", "--height", "1:100000:1", "--lat", "45", *args], stdout=full,
                                  stderr=subprocess.PIPE, text=True, timeout=900)
        assert done.returncode == 1 and done.stderr.strip().splitlines() == [
            "rotframe: error: cannot write the output: No space left on device"], done.stderr


@pytest.mark.parametrize("columns", ["0", "1", "20", "40", "abc", "-5"])
def test_any_width_gives_complete_numbers(columns):
    done = script("fall", "--height", "10,100", "--lat", "0:90:45", env={"COLUMNS": columns})
    assert done.returncode == 0 and "…" not in done.stdout
    for number in ("491 µm", "1.55 cm", "4.07 µm"):
        assert number in done.stdout


def _tokens(text):
    """The words of a table's text, without its frame: the same however the table wraps."""
    return sorted(w for w in text.split() if set(w) - set("─-+=|"))


@pytest.mark.parametrize("args", [("fall", "--height", "10,100", "--lat", "0:90:45"),
                                  ("fall", "--height", "100", "--lat", "45"),
                                  ("launch", "--speed", "100,200", "--angle", "30,90", "--lat", "45")])
def test_no_width_crops_a_column(args):
    """At every width a table is as wide as the terminal at most and holds every word of
    the widest one (Rich used to crop the last columns at 85 to 105 characters, where the
    table fitted only with its cells wrapped); too narrow for that, it is stacked case by case."""
    from rich.cells import cell_len

    wide = runner.invoke(app, [*args], env={"COLUMNS": "400", "NO_COLOR": "1"}).stdout
    stacked = 0
    for width in range(40, 221, 3):
        text = runner.invoke(app, [*args], env={"COLUMNS": str(width), "NO_COLOR": "1"}).stdout
        assert max(cell_len(line) for line in text.splitlines()) <= width, width
        if "──" not in text or "case 1" in text:  # stacked: case by case, or quantity by quantity
            stacked += 1
            assert all(w in text.split() for w in ("491", "40.7", "1.428") if w in wide.split()), width
        else:
            assert _tokens(text) == _tokens(wide), width
    assert stacked < 61


def test_a_long_table_is_drawn_in_blocks_as_one_table():
    """A table of more rows than a block is written block by block (to a pipe as it is drawn);
    the blocks line up to the same text, colours included, as one table would."""
    from rich.console import Console

    import rotframe as rf
    from rotframe import tables

    from rotframe.cli.terminal import to_ascii

    def drawn(report, width, block, monkeypatch, spell):
        monkeypatch.setattr(tables, "BLOCK_ROWS", block)
        out = io.StringIO()
        con = Console(file=out, width=width, force_terminal=True, color_system="standard", highlight=False,
                      markup=False, emoji=False, soft_wrap=False)
        for piece in tables.rich_parts(report, 4, width, spell):
            con.print(piece)
        return out.getvalue()

    with pytest.MonkeyPatch.context() as monkeypatch:
        reports = [rf.fall(height=[float(h) for h in range(1, 251)], lat=45)._report,
                   rf.launch(speed="100:200:10", angle="30,90", lat=45)._report]
        for report in reports:
            for width in (100, 160, 250):
                for spell in (None, to_ascii):  # an ASCII terminal's frame has '|' between the columns
                    whole = drawn(report, width, 10**9, monkeypatch, spell)
                    assert drawn(report, width, 7, monkeypatch, spell) == whole and "\x1b[1m" in whole
                    assert (" | " in whole) == (spell is to_ascii)


def test_a_long_carried_column_table_in_blocks(tmp_path):
    """Blocks drawn as text keep a carried first column's place and its bold."""
    rows = "".join(f"site{n},{n},45\n" for n in range(1, 251))
    path = write(tmp_path, "rows.csv", "name,height,lat\n" + rows)
    text = script("fall", "--input", path, env={"COLUMNS": "200"}).stdout
    lines = [line for line in text.splitlines() if line.strip().startswith(("1 ", "250 "))]
    assert len(lines) == 2 and lines[1].index("site250") == lines[0].index("site1")


def test_a_sweep_warns_once_per_check_whatever_numbers_it_quotes():
    """The flat-Earth warning quotes each case's own height/R: a sweep gets one line for
    it (it used to get one per distinct percentage, sixty lines for a long sweep), and one
    for the ωT check."""
    done = script("fall", "--height", "60000:100000:1000", "--lat", "45", "--csv")
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 2 and "flat-Earth" in lines[0] and "ωT = 0.01 " in lines[1], done.stderr
    assert "(in 37 of 41 cases; the numbers are the first's, case 5)" in lines[0] and "1.00% of R" in lines[0]
    warned = [r["warnings"] for r in csv.DictReader(io.StringIO(done.stdout))]
    assert "1.57% of R" in warned[-1]


def test_one_check_across_kinds_of_case_is_one_line():
    """Launches and vertical throws share the ωT check: one line counting both kinds (it was
    two lines, each 'in 2 of 6'); their flat-Earth checks say different things, a line each."""
    done = script("launch", "--speed", "100,3000,8000", "--angle", "45,90", "--lat", "45", "--json")
    lines = done.stderr.strip().splitlines()
    omega_t = [line for line in lines if "ωT" in line]
    assert len(omega_t) == 1 and "(in 4 of 6 cases;" in omega_t[0], done.stderr
    assert len(lines) == 3 and sum("flat-Earth" in line for line in lines) == 2


def test_a_note_on_the_input_is_not_counted_in_cases():
    done = script("forces", "--lat", "0,45", "--velocity", "1,2,3", "--omega", "1,2", "--json")
    note = [line for line in done.stderr.splitlines() if "read as two latitudes" in line]
    assert len(note) == 1 and "cases" not in note[0], done.stderr
    assert all(any("two latitudes" in w for w in r["warnings"]) for r in map(json.loads, done.stdout.splitlines()))


def test_an_input_constant_within_one_kind_is_shown_with_that_kind():
    """An azimuth given to launches mixed with vertical throws, and a batch's elevations, are
    constant within a kind but not across kinds: each kind's table says them under its title
    (they were shown nowhere)."""
    text = script("launch", "--speed", "100", "--angle", "45,90", "--azimuth", "NE", "--lat", "45",
                  env={"COLUMNS": "250"}).stdout
    launches, throws = text.split("Thrown straight up (mex62)\n")[-2:]
    assert "azimuth   45° (NE)" in launches and "azimuth" not in throws
    rows = "name,speed,angle,lat\nA,100,45,35.68\nB,100,90,45\n"
    text = script("launch", "--input", "-", stdin=rows, env={"COLUMNS": "250"}).stdout
    launches, throws = text.split("Thrown straight up (mex62)\n")[-2:]
    assert "elevation   45°" in launches and "latitude    35.68° N" in launches
    assert "elevation        90°" in throws and "latitude         45° N" in throws


@pytest.mark.parametrize("cell, kind", [("true", "true or false"), ("[1]", "a list"), ('{"m": 1}', "an object")])
def test_a_json_cell_of_the_wrong_kind_names_its_column(cell, kind):
    text = '{"height": %s, "lat": 45}\n{"height": 100, "lat": 45}\n' % cell
    rows = records(run("fall", "--input", "-", "--json", stdin=text))
    assert rows[0]["column"] == "height" and rows[0]["error"] == f"expected a number or a string, not {kind}"
    assert rows[1]["height_m"] == 100.0


# ── units after a list or grid, through the declarations (was: the unit reached one item only) ─

@pytest.mark.parametrize("args, key, expected", [
    (["fall", "--height", "1,2,3 ft", "--lat", "45"], "height_m", [0.3048, 0.6096, 0.9144]),
    (["fall", "--height", "10:30:10 ft", "--lat", "45"], "height_m", [3.048, 6.096, 9.144]),
    (["launch", "--speed", "100:300:100 km/h", "--angle", "45", "--lat", "45"], "speed_m_s",
     [100 / 3.6, 200 / 3.6, 300 / 3.6]),
    (["foucault", "--length", "67", "--lat", "45", "--duration", "1:3:1 h"], "duration_s", [3600.0, 7200.0, 10800.0]),
    (["fall", "--height", "100", "--lat", "45", "--g", "9,10 ft/s^2"], "g_m_s2", [2.7432, 3.048]),
])
def test_a_unit_after_a_list_or_grid_applies_to_all_of_it(args, key, expected):
    rows = records(run(*args, "--json"))
    assert [r[key] for r in rows] == pytest.approx(expected, rel=1e-15)


def test_a_unit_after_a_grid_in_python():
    import rotframe as rf

    assert list(rf.fall(height="10:30:10 ft", lat=45).height_m) == pytest.approx([3.048, 6.096, 9.144], rel=1e-15)


def test_a_narrow_terminal_shows_each_case_as_a_table_would():
    """Too narrow for the table, each case is listed on its own, with the inputs formatted as the
    table formats them (the height a throw reaches to 6 digits, not 15)."""
    args = ("launch", "--speed", "100,200", "--angle", "30,90", "--lat", "45")
    narrow = script(*args, env={"COLUMNS": "60"}).stdout
    wide = script(*args, env={"COLUMNS": "400"}).stdout
    assert "case 1" in narrow and "case 1" not in wide
    for text in (narrow, wide):
        assert "509.858 m" in text and "2039.43 m" in text and "509.8581064" not in text


def test_every_symbol_rotframe_prints_has_an_ascii_spelling():
    """Each non-ASCII character in the package's text (messages, labels, help, data) is spelled
    out for an ASCII terminal; none turns into '?' ('÷' used to)."""
    import pathlib

    from rotframe.cli.terminal import to_ascii

    root = pathlib.Path(__file__).resolve().parents[1]
    chars = set()
    for folder in ("rotframe_pkg", "cli", "core"):
        for path in (root / folder).rglob("*"):
            if path.suffix in (".py", ".toml", ".txt"):
                chars |= {c for c in path.read_text(encoding="utf-8") if not c.isascii()}
    assert len(chars) > 100
    missing = sorted(c for c in chars if not to_ascii(c).isascii() or "?" in to_ascii(c) and c != "¿")
    assert missing == []
    assert to_ascii("east deflection ÷ cos λ") == "east deflection  /  cos lambda"
