"""--input: a CSV or JSON Lines batch, in input order, bad rows reported, not lost."""

import csv
import io
import json

import pytest
from typer.testing import CliRunner

from rotframe.cli.app import app
from rotframe.core import fall, forces, launch, plumb

runner = CliRunner()


def run(*args, stdin=None):
    return runner.invoke(app, list(args), input=stdin)


def records(result):
    return [json.loads(line) for line in result.stdout.splitlines()]


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_csv_rows_in_order_with_units_and_defaults(tmp_path):
    path = write(tmp_path, "drops.csv", "height,lat\n100,45\n100ft,33.87S\n50,\n")
    result = run("fall", "--input", path, "--lat", "10", "--json")
    assert result.exit_code == 0, result.stderr
    rows = records(result)
    assert [r["row"] for r in rows] == [1, 2, 3]
    assert [(r["height_m"], r["latitude_deg"]) for r in rows] == [(100.0, 45.0), (30.48, -33.87), (50.0, 10.0)]
    for r in rows:  # the same numbers as one call per row
        one = fall.fall_from_rest(r["height_m"], r["latitude_deg"])
        assert r["east_exact_m"] == pytest.approx(one.east_exact_m, rel=1e-14)
        assert r["south_exact_m"] == pytest.approx(one.south_exact_m, rel=1e-13)


def test_bad_rows_become_error_records_and_exit_1(tmp_path):
    path = write(tmp_path, "drops.csv", "height,lat\n100,45\n-5,45\n20,95E\n30,30\n")
    result = run("fall", "--input", path, "--json")
    assert result.exit_code == 1
    rows = records(result)
    assert [r["row"] for r in rows] == [1, 2, 3, 4]
    assert rows[1] == {"command": "fall", "row": 2, "column": "height",
                       "error": "-5 is out of range; expected a height from 1e-9 m to 1e8 m"}
    assert rows[2]["column"] == "lat" and "latitude" in rows[2]["error"]
    assert rows[3]["height_m"] == 30.0 and "error" not in rows[3]


def test_csv_output_of_a_batch_has_row_and_error_columns(tmp_path):
    path = write(tmp_path, "drops.csv", "height,lat\n100,45\nabc,45\n")
    result = run("fall", "--input", path, "--csv")
    assert result.exit_code == 1
    table = list(csv.DictReader(io.StringIO(result.stdout)))
    assert [t["row"] for t in table] == ["1", "2"]
    assert table[0]["error"] == "" and float(table[0]["height_m"]) == 100.0
    assert table[1]["height_m"] == "" and table[1]["error"].startswith("height: cannot read 'abc'")


def test_table_lists_the_errors_after_the_rows(tmp_path):
    path = write(tmp_path, "drops.csv", "height,lat\n100,45\n0,45\n")
    result = run("fall", "--input", path)
    assert result.exit_code == 1
    assert "row 2: error: height: 0 is out of range" in result.stdout


def test_json_lines_from_stdin_with_compass_points():
    lines = [{"speed": 100, "angle": 45, "lat": "45N"}, {"speed": "300km/h", "angle": 30, "azimuth": "NE", "lat": -30},
             "garbage", {"speed": 100, "angle": 45, "lat": 45, "azimuth": "sideways"}]
    text = "\n".join(line if isinstance(line, str) else json.dumps(line) for line in lines) + "\n"
    result = run("launch", "--input", "-", "--json", stdin=text)
    assert result.exit_code == 1
    rows = records(result)
    assert [r["row"] for r in rows] == [1, 2, 3, 4]
    core = launch.launch(300 / 3.6, 30.0, -30.0, 45.0)
    assert rows[1]["right_exact_m"] == pytest.approx(core.right_exact_m, rel=1e-13)
    assert "JSON" in rows[2]["error"] and rows[3]["column"] == "azimuth"


def test_vector_columns(tmp_path):
    path = write(tmp_path, "moving.csv", 'lat,velocity,mass\n45,"0,100,0",2\n-30,"10,0,-5",1\n')
    rows = records(run("forces", "--input", path, "--json"))
    core = forces.earth_fictitious(-30.0, (10.0, 0.0, -5.0))
    assert rows[1]["coriolis_east_m_s2"] == pytest.approx(core.coriolis[1], rel=1e-14)
    assert rows[0]["coriolis_up_N"] == pytest.approx(2 * forces.earth_fictitious(45.0, (0.0, 100.0, 0.0)).coriolis[2])


def test_a_check_across_inputs_fails_only_its_row(tmp_path):
    path = write(tmp_path, "plumb.csv", "lat,omega\n45,7.292115e-5\n45,0.01\n30,\n")
    result = run("plumb", "--input", path, "--json")
    assert result.exit_code == 1
    rows = records(result)
    assert "error" in rows[1] and rows[1]["row"] == 2
    # The command line still passes its --g default (standard gravity) to the core,
    # whose own default is now g₀ = GM/R².
    expected = plumb.plumb(30.0).deviation_exact_arcsec
    assert rows[2]["deviation_exact_arcsec"] == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize("content, message", [
    ("heigth,lat\n1,2\n", "unknown column 'heigth'"),
    ("", "is empty"),
    ("height,height\n1,2\n", "distinct"),
])
def test_whole_file_problems_exit_2(tmp_path, content, message):
    result = run("fall", "--input", write(tmp_path, "x.csv", content), "--json")
    assert result.exit_code == 2 and message in result.stderr and result.stdout == ""


def test_missing_file_and_sweep_with_input(tmp_path):
    result = run("fall", "--input", str(tmp_path / "nope.csv"))
    assert result.exit_code == 2 and "--input" in result.stderr and "cannot read" in result.stderr
    path = write(tmp_path, "x.csv", "height\n1\n")
    result = run("fall", "--input", path, "--lat", "10,20")
    assert result.exit_code == 2 and "--lat" in result.stderr


def test_a_sweep_inside_a_row_is_an_error_record(tmp_path):
    path = write(tmp_path, "x.csv", 'height,lat\n"10,20",45\n30,45\n')
    result = run("fall", "--input", path, "--json")
    rows = records(result)
    assert result.exit_code == 1 and rows[0]["row"] == 1 and "one case per row" in rows[0]["error"]
    assert rows[1]["height_m"] == 30.0


def test_rows_may_mix_kinds_of_case(tmp_path):
    path = write(tmp_path, "mixed.csv", "speed,angle,lat\n100,45,45\n40,90,45\n100,30,45\n")
    result = run("launch", "--input", path, "--json")
    assert result.exit_code == 0, result.stdout
    rows = records(result)
    assert [r["row"] for r in rows] == [1, 2, 3]
    assert "range_m" in rows[0] and "range_m" in rows[2]
    throw = launch.vertical_throw(45.0, speed_m_s=40.0)
    assert rows[1]["land_east_exact_m"] == pytest.approx(throw.land_east_exact_m, rel=1e-13)


def test_a_column_first_seen_after_the_csv_header_is_reported_not_dropped_silently(tmp_path):
    lines = [json.dumps({"height": 100 + i, "lat": 45, **({"label": "late"} if i == 4500 else {})}) for i in range(5000)]
    path = write(tmp_path, "late.jsonl", "\n".join(lines) + "\n")
    result = run("fall", "--input", path, "--csv")
    assert result.exit_code == 0
    assert "column 'label' first appears in row 4501" in result.stderr and "--json" in result.stderr
    table = list(csv.DictReader(io.StringIO(result.stdout)))
    assert len(table) == 5000 and "label" not in table[0]
    assert [r["label"] for r in records(run("fall", "--input", path, "--json")) if "label" in r] == ["late"]
    early = write(tmp_path, "early.jsonl", lines[0] + "\n" + json.dumps({"height": 1, "lat": 0, "label": "x"}) + "\n")
    result = run("fall", "--input", early, "--csv")  # within the first block: in the header
    assert "note" not in result.stderr and list(csv.DictReader(io.StringIO(result.stdout)))[1]["label"] == "x"


def test_plain_output_escapes_tabs_and_newlines_so_each_line_is_one_key_value(tmp_path):
    label = "two\nlines\tand \\ back\r!"  # (a cell is trimmed at its ends)
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerows([["height", "lat", "label", "a\tb"], ["100", "45", label, "x"],
                                                       ["1\n0", "45", "y", "z"]])
    path = write(tmp_path, "messy.csv", buffer.getvalue())
    result = run("fall", "--input", path, "--plain")
    blocks = [block.split("\n") for block in result.stdout.rstrip("\n").split("\n\n")]
    assert len(blocks) == 2
    unescape = {"\\\\": "\\", "\\t": "\t", "\\n": "\n", "\\r": "\r"}

    def value(text):
        out, i = [], 0
        while i < len(text):
            pair = text[i:i + 2]
            out.append(unescape.get(pair, text[i]))
            i += 2 if pair in unescape else 1
        return "".join(out)

    for block in blocks:
        assert all(line.count("\t") == 1 for line in block), block
    first = dict(line.split("\t") for line in blocks[0])
    assert value(first["label"]) == label and value(first["a\\tb"]) == "x"
    second = dict(line.split("\t") for line in blocks[1])
    assert second["column"] == "height" and "'1\\\\n0'" in second["error"]


def test_carried_json_values_keep_their_type(tmp_path):
    # ("price", not "mass": fall's --mass is an option since the air model)
    path = write(tmp_path, "typed.jsonl", '{"height": 100, "lat": 45, "id": 7, "price": 1.5, "note": null, '
                                          '"name": "x"}\n')
    [row] = records(run("fall", "--input", path, "--json"))
    assert (row["id"], row["price"], row["note"], row["name"]) == (7, 1.5, None, "x")
    [line] = list(csv.DictReader(io.StringIO(run("fall", "--input", path, "--csv").stdout)))
    assert (line["id"], line["price"], line["note"], line["name"]) == ("7", "1.5", "", "x")


def test_a_table_of_a_batch_shows_the_carried_columns(tmp_path):
    path = write(tmp_path, "named.csv", "name,height,lat\nPisa tower,56,43.72\nEiffel,300,48.86\n")
    lines = run("fall", "--input", path).stdout.splitlines()
    header = next(line for line in lines if line.startswith("row"))
    assert header.split()[:3] == ["row", "name", "height"]
    assert any(line.split()[:4] == ["1", "Pisa", "tower", "56"] for line in lines)
    narrow = runner.invoke(app, ["fall", "--input", path], env={"COLUMNS": "50"}).stdout
    assert "name" in narrow and "Eiffel" in narrow and "case 2" in narrow


def test_warnings_are_found_once_per_check_in_evaluate_not_per_written_block():
    """Each check looks at all of a part's cases once, when the part is computed; writing
    them block by block only quotes what it found (counted, not timed)."""
    import numpy as np

    from rotframe import declare, evaluate

    calls = []

    def when(columns):
        calls.append(len(columns.x_m))
        return columns.x_m > 2.5

    variant = declare.Variant("v", "t", "n", [declare.Output("x_m", "x", None, lambda v, d: str(v))],
                              lambda **si: {"x_m": np.arange(10.0)},
                              checks=[declare.Check(when, "x is {value}", key="x_m")])
    part = evaluate.Part(variant, {"x_m": np.arange(10.0)}, 10)
    assert calls == [10]
    assert [len(w) for w in part.warnings(0, 4)] == [0, 0, 0, 1]
    assert part.warnings(4, 10)[-1] == ["x is 9.0"]
    assert part.warnings(0, 3) == [[], [], []]
    assert calls == [10]  # no second look


def test_a_row_separated_by_another_character_gets_the_hint_and_one_swallowed_line_reads_well(tmp_path):
    """Was: the hint's condition (one column and one cell) could never hold with a cell count that
    differs, so it was never shown; and "the 1 line after it are read"."""
    path = write(tmp_path, "x.csv", 'height,lat\n100;45\n100\n1,"2\n3,4\n')
    rows = records(run("fall", "--input", path, "--json"))
    assert rows[0]["error"] == "has 1 cell for 2 columns (is the file separated by another character?)"
    assert rows[1]["error"] == "has 1 cell for 2 columns"  # one cell, no other separator in it: no hint
    assert rows[2]["error"].endswith("; the 1 line after it is read one by one") and rows[3]["height_m"] == 3.0


def test_a_stream_that_is_not_utf8_from_its_start_is_called_so():
    """Was "cannot read 'x': 'utf-8' codec can't decode byte 0xff…": UnicodeDecodeError is a ValueError,
    and the look-ahead caught ValueError first (files and stdin are read with surrogateescape; a text
    stream handed to read_records may be strict)."""
    from rotframe.cli import batch
    from rotframe.errors import InputError

    with pytest.raises(InputError) as caught:
        list(batch.read_records("x.csv", io.TextIOWrapper(io.BytesIO(b"\xff\xfeheight\n"), encoding="utf-8")))
    assert caught.value.option == "--input" and caught.value.message == "'x.csv' is not UTF-8 text"
