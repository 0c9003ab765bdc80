"""Tests written against mutants of the batch reader (rotframe.cli.batch; docs/mutation.md):
the line and cell limits at their boundaries, the JSON cell kinds, over-long lines skipped
without being held and a never-ending line refused."""

import io
import json

import pytest

from rotframe.cli import batch
from rotframe.errors import InputError


def test_lines_up_to_the_limit_are_read_and_longer_ones_skipped(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    text = "a" * 10 + "\n" + "b" * 10 + "\n" + "c" * 11 + "\n" + "d" * 25 + "\nend\n" + "e" * 10
    lines = batch._Lines(io.StringIO(text), "x.csv")
    # a line of exactly MAX_LINE characters plus its newline is read (len MAX_LINE + 1 with "\n")
    assert list(lines) == ["a" * 10 + "\n", "b" * 10 + "\n", "end\n", "e" * 10]
    assert lines.skipped == [3, 4] and lines.number == 6
    assert lines.too_long(4) == [(3, "longer than 10 characters; not read")]
    assert lines.too_long(99) == [(4, "longer than 10 characters; not read")] and lines.too_long(99) == []


def test_a_line_that_never_ends_is_refused_after_a_bounded_read(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    stream = io.StringIO("x" * 1000)
    with pytest.raises(InputError) as caught:
        list(batch._Lines(stream, "x.csv"))
    assert "line 1 runs on for more than 100 characters" in caught.value.message
    assert stream.tell() <= 100 + 10  # at most MAX_SKIP (and one read of MAX_LINE) consumed
    # just under the bound, the line's end is found and the next line read
    lines = batch._Lines(io.StringIO("x" * 95 + "\nok\n"), "x.csv")
    assert list(lines) == ["ok\n"] and lines.skipped == [1]


@pytest.mark.parametrize("value, kind", [(True, "true or false"), ([1], "a list"), ({"a": 1}, "an object")])
def test_json_cells_of_other_kinds_are_refused_by_column(value, kind):
    assert batch._cells_of({"height": value}) == ("height", f"expected a number or a string, not {kind}")


def test_json_cells_up_to_the_cell_limit():
    ok = batch._cells_of({"height": "1" * batch.MAX_CELL, "lat": 45.5, "g": 9, "note": None})
    assert ok["height"] == "1" * batch.MAX_CELL and ok["lat"] == "45.5" and ok["g"] == "9" and ok["note"] is None
    assert ok.original["g"] == 9
    assert batch._cells_of({"height": "1" * (batch.MAX_CELL + 1)}) == (
        "height", f"longer than {batch.MAX_CELL} characters")
    assert batch._cells_of([1, 2]) == "each record must be a JSON object with the option names as keys"
    # a float keeps every digit (repr), so the option reads the same number
    assert float(batch._cells_of(json.loads('{"h": 0.1}'))["h"]) == 0.1


def test_json_cells_of_an_unknown_kind_are_refused_too():
    assert batch._cells_of({"height": (1, 2)}) == ("height", "expected a number or a string, not that")


def test_json_cells_with_a_lone_surrogate_escape_are_refused_by_column():
    lone = "holds a lone surrogate escape (\\ud800 at character 2), which is not a character; expected text"
    assert batch._cells_of({"height": "1\ud800"}, '{"height": "1\\ud800"}') == ("height", lone)
    assert batch._cells_of({"h\ud800": "1"}, '{"h\\ud800": "1"}') == ("h\\ud800", lone)
    assert batch._cells_of({"height": 1.5, "lat": "45"}, '{"height": 1.5, "lat": "45"}')["lat"] == "45"


def test_json_cells_with_bytes_that_were_not_utf8_say_so():
    # read with errors="surrogateescape": byte 0xff became \udcff in the record and in its text
    raw = '{"height": "1\udcff"}'
    message = "is not UTF-8 text (byte 0xff at character 2)"
    assert batch._cells_of(json.loads(raw), raw) == ("height", message)
    raw = '{"h\udcff": "1", "lat": "45"}'
    assert batch._cells_of(json.loads(raw), raw) == ("h\\udcff", message)
    # the same characters written as JSON escapes in valid UTF-8 text are lone surrogates
    assert batch._cells_of({"height": "1\udcff"}, '{"height": "1\\udcff"}')[1].startswith("holds a lone surrogate")


def test_a_never_ending_line_names_the_input_option(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    with pytest.raises(InputError) as caught:
        list(batch._Lines(io.StringIO("x" * 1000), "x.csv"))
    assert caught.value.option == "--input"


def test_only_the_cell_holding_the_bad_byte_is_named():
    raw = '{"lat": "45", "g": 9.8, "height": "1\udcff"}'
    assert batch._cells_of(json.loads(raw), raw) == ("height", "is not UTF-8 text (byte 0xff at character 2)")


# --- the rest of the reader and the batch (survivors and untested mutants of the 2026-12-18 run) ---

from typer.testing import CliRunner  # noqa: E402

from rotframe.cli.app import app  # noqa: E402
from rotframe.commands import fall as fall_command  # noqa: E402
from rotframe.core import fall, launch  # noqa: E402

runner = CliRunner()


def read(text, source="x.csv"):
    return list(batch.read_records(source, io.StringIO(text)))


def refused(text, source="x.csv"):
    with pytest.raises(InputError) as caught:
        read(text, source)
    assert caught.value.option == "--input"
    return caught.value.message


def batch_json(tmp_path, command, text, *args, name="in.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    result = runner.invoke(app, [command, "--input", str(path), "--json", *args])
    return result, [json.loads(line) for line in result.stdout.splitlines()]


UNCLOSED = 'has a " that opens a quoted cell which does not close into a row'


# First in the file: under the mutants these catch, the reader reads "" at the end forever, and the
# tests after them would hang (pytest -x stops at the first failure).
class _Reads(io.StringIO):
    """A text stream that counts its reads and refuses to be read on and on at its end."""

    def __init__(self, text):
        super().__init__(text)
        self.reads = 0

    def read(self, size=-1):
        self.reads += 1
        assert self.reads <= 50, "read again and again at the end of the file"
        return super().read(size)


@pytest.mark.parametrize("text, last", [
    ('[{"height": 1}, {"hei', "'x.json': record 2 is not valid JSON ("),
    ('[{"height": 1}   \n', "'x.json': expected ',' or ']' after record 1"),
    ('[{"height": 1},\n\n', "'x.json': record 2 is not valid JSON (")])
def test_a_json_array_cut_short_ends_with_an_error_record_after_reading_its_end_once(text, last):
    stream = _Reads(text)
    got = list(batch.read_records("x.json", stream))
    assert got[0] == (1, {"height": "1"}) and len(got) == 2 and got[1][0] == 2
    assert got[1][1].startswith(last) and got[1][1].endswith("; the rest of the file is not read")
    assert stream.reads <= 4  # the look-ahead, the first piece and the end (a read of "") once or twice


@pytest.mark.parametrize("text", ["", "\n\n  \t\n", "\n" * 5000])
def test_a_blank_file_is_refused_after_reading_its_end_once(text):
    stream = _Reads(text)
    with pytest.raises(InputError) as caught:
        list(batch.read_records("x.csv", stream))
    assert caught.value.message == "'x.csv' is empty; expected CSV with a header line, JSON Lines or a JSON array"
    assert stream.reads <= 4  # 64 characters, then pieces of 4096, then the end ("") once


def test_csv_rows_are_numbered_by_data_line_and_blank_lines_keep_the_numbering():
    got = read("height,lat\n100, 45 \n\n , \n 200 ,30\n")
    assert got == [(0, ("height", "lat")), (1, {"height": "100", "lat": "45"}), (4, {"height": "200", "lat": "30"})]
    assert isinstance(got[0][1], batch._Header) and type(got[1][1]) is dict


@pytest.mark.parametrize("text, header", [
    ("height;lat\n1;2\n", ["height", "lat"]),
    ("height\tlat\n1\t2\n", ["height", "lat"]),
    ("height;lat;name,x\n1;2;a,b\n", ["height", "lat", "name,x"]),  # the separator the header uses most
    ("height,lat;x\n1,2;3\n", ["height", "lat;x"]),  # a tie: the comma
    ("height\n1\n", ["height"]),  # no separator at all: the comma
])
def test_the_separator_is_the_one_the_header_uses_most(text, header):
    got = read(text)
    assert list(got[0][1]) == header and list(got[1][1]) == header


def test_csv_header_problems_refuse_the_file():
    assert refused("h\udcffeight,lat\n1,2\n") == "'x.csv': the header line is not UTF-8 text (byte 0xff at character 2)"
    for header in ("height,height\n", "height,,lat\n", "height, height \n"):
        assert refused(header + "1,2,3\n") == "'x.csv': the header line needs distinct, non-empty column names"
    assert refused("height," + "x" * 200_000 + "\n").startswith(  # beyond csv's own default limit too
        "'x.csv': cannot read the header line (field larger than field limit")


def test_csv_cells_that_were_not_utf8_name_their_column_and_cell_counts_are_checked():
    got = read("height,lat\n1,2\udcff\n1,2,\udcff\n1\n1,2,3\n\udcff\n")
    assert got[1:] == [(1, ("lat", "is not UTF-8 text (byte 0xff at character 2)")),
                       (2, "is not UTF-8 text (byte 0xff at character 1)"),  # a cell beyond the columns
                       (3, "has 1 cell for 2 columns"), (4, "has 3 cells for 2 columns"),
                       (5, ("height", "is not UTF-8 text (byte 0xff at character 1)"))]
    assert read("height\n1,2\n")[1:] == [(1, "has 2 cells for 1 columns")]
    assert isinstance(got[1][1], batch._CellError) and not isinstance(got[2][1], batch._CellError)


def test_a_quoted_cell_may_hold_line_ends_and_the_next_row_keeps_its_line_number():
    assert read('name,height\n"a\nb",100\n"c",200\n')[1:] == [(1, {"name": "a\nb", "height": "100"}),
                                                             (3, {"name": "c", "height": "200"})]


def test_a_stray_quote_does_not_swallow_the_lines_after_it():
    assert read('height,lat\n"100,45\n') == [(0, ("height", "lat")), (1, UNCLOSED)]
    got = read('height,lat\n1,"2\n3,4\n5,6\n')
    assert got[1:] == [(1, UNCLOSED + "; the 2 lines after it are read one by one"),
                       (2, {"height": "3", "lat": "4"}), (3, {"height": "5", "lat": "6"})]
    # the lines after it: a blank one yields nothing, one that does not close is an error of its own
    got = read('height,lat\n1,"2\n\n 3,4\n"5\n')
    assert got[1:] == [(1, UNCLOSED + "; the 3 lines after it are read one by one"),
                       (3, {"height": "3", "lat": "4"}), (4, UNCLOSED)]
    # the record swallowed a line and had the right cell count, but is not well-formed: "a"b
    # the count is wrong, though the lines read strictly make a record: 1,"2 / 3",4 is three cells
    got = read('height,lat\n1,"2\n3",4\n5,6\n')
    assert got[1][1].startswith(UNCLOSED + "; the 1 line after it ") and got[2:] == [
        (2, {"height": '3"', "lat": "4"}), (3, {"height": "5", "lat": "6"})]
    got = read('height,lat\n"a"b,"2\n3,4\n')
    assert got[1][0] == 1 and got[1][1].startswith(UNCLOSED) and got[2] == (2, {"height": "3", "lat": "4"})
    # the file ends inside the quote, on a last line without a line end
    got = read('height,lat\n1,"2\n3,4')
    assert got[1][0] == 1 and got[1][1].startswith(UNCLOSED) and got[2] == (2, {"height": "3", "lat": "4"})


def test_closes_tells_whole_well_formed_records():
    assert batch._closes(["1,2\n"], ",") and batch._closes(["1,2"], ",")  # a last line without its end
    assert batch._closes(['a,"x\n', 'y"\n'], ",")
    assert not batch._closes(['"a"b,1\n'], ",")  # a quote closed before something else than a separator
    assert batch._closes(['"a;b";1\n'], ";") and not batch._closes(['"a;b";1\n'], ",")
    assert not batch._closes(['1,"2\n', "3,4\n"], ",")
    assert not batch._closes(['1,"2'], ",")


def test_a_quoted_cell_longer_than_a_line_is_cut_and_reading_goes_on(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    got = read('height,lat\n1,"x\nxxxx\nxxxx\nxxxx\n2,3\n')
    assert got[1:] == [(1, "a quoted cell runs on for more than 10 characters; the 2 lines after it are read one by one"),
                       (2, "has 1 cell for 2 columns"), (3, "has 1 cell for 2 columns"),
                       (4, "has 1 cell for 2 columns"), (5, {"height": "2", "lat": "3"})]


def test_over_long_lines_become_error_records_in_their_place(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    long = "longer than 10 characters; not read"
    assert read("height,lat\n1,2\n" + "9" * 30 + "\n3,4\n" + "8" * 30) == [
        (0, ("height", "lat")), (1, {"height": "1", "lat": "2"}), (2, long), (3, {"height": "3", "lat": "4"}), (4, long)]
    assert read('{"h":1}\n' + "9" * 30 + '\n{"h":2}\n' + "8" * 30) == [
        (1, {"h": "1"}), (2, long), (3, {"h": "2"}), (4, long)]
    assert read("height,lat\n" + "9" * 30 + "\n" + "8" * 30 + "\n") == [(0, ("height", "lat")), (1, long), (2, long)]


def test_json_lines_are_numbered_by_line():
    got = read('{"height": 1}\n\n{"height": 2} x\n[1]\n{"height": \n\udcff\n  {"lat": 3.5}  \n')
    assert got == [(1, {"height": "1"}), (3, "not valid JSON (extra data after the object)"),
                   (4, "each record must be a JSON object with the option names as keys"),
                   (5, "not valid JSON (Expecting value)"), (6, "is not UTF-8 text (byte 0xff at character 1)"),
                   (7, {"lat": "3.5"})]
    assert got[0][1].original == {"height": 1}


def test_json_arrays_are_numbered_by_position_and_read_in_pieces():
    assert read('  [ {"height": 1} ,\n {"height": 2.5} ]  ') == [(1, {"height": "1"}), (2, {"height": "2.5"})]
    assert read("[]") == [] and read("[ \n ]") == [] and read("[ ]  \n") == []
    # far more than one read's worth (64 KiB) of space before a record, and a record across reads
    text = "[" + " " * 70_000 + '{"height": 1}, {"name": "' + "n" * 60_000 + '", "height": 2}]'
    got = read(text)
    assert [n for n, _ in got] == [1, 2] and got[1][1]["name"] == "n" * 60_000 and got[1][1]["height"] == "2"
    # a bad element is an error record; a break in the array ends the batch with one
    assert read('[{"height": 1}, 5, {"height": 2}') == [
        (1, {"height": "1"}), (2, "each record must be a JSON object with the option names as keys"),
        (3, {"height": "2"}), (4, "'x.csv': expected ',' or ']' after record 3; the rest of the file is not read")]
    assert read('[{"height": 1} {"height": 2}]') == [
        (1, {"height": "1"}), (2, "'x.csv': expected ',' or ']' after record 1; the rest of the file is not read")]
    assert read('[{"height": 1}, {"height": ]') == [
        (1, {"height": "1"}), (2, "'x.csv': record 2 is not valid JSON (Expecting value); the rest of the file is not read")]


def test_a_json_array_that_fails_at_once_is_refused():
    assert refused('[{"height": ') == "'x.csv': record 1 is not valid JSON (Expecting value)"
    assert refused("\x0c[{\"height\": 1}]") == "'x.csv': expected a JSON array"  # form feed: not JSON's space


def test_a_json_record_longer_than_a_line_is_refused(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 100)
    text = '[{"name": "' + "n" * 200  # a string that never closes: more is read up to the bound, no further
    assert refused(text) == "'x.csv': record 1 is not valid JSON or longer than 100 characters"
    assert refused(text[:90]).startswith("'x.csv': record 1 is not valid JSON (Unterminated string")


def test_an_empty_or_blank_file_is_refused():
    for text in ("", "\n\n  \t\n"):
        assert refused(text) == "'x.csv' is empty; expected CSV with a header line, JSON Lines or a JSON array"


def test_leading_blank_lines_are_looked_past_without_losing_a_line():
    assert read("\n" * 100 + '{"height": 1}\n') == [(101, {"height": "1"})]
    assert read(" " * 5000 + '[{"height": 1}]') == [(1, {"height": "1"})]


def test_peek_looks_ahead_only_as_far_as_it_needs():
    stream = io.StringIO("height\n" + "1\n" * 10_000)
    head = batch._peek(stream, "x.csv")
    assert head == ("height\n" + "1\n" * 10_000)[:64] and stream.tell() == 64
    stream = io.StringIO("\n" * 100 + "{}")
    assert batch._peek(stream, "x.csv") == "\n" * 100 + "{}"


def test_unreadable_streams_name_the_input_option():
    closed = io.StringIO("height\n1\n")
    closed.close()
    with pytest.raises(InputError) as caught:
        list(batch.read_records("x.csv", closed))
    assert caught.value.option == "--input" and caught.value.message == "cannot read 'x.csv': I/O operation on closed file"
    for data in (b"height\n1\n" + b" " * 9000 + b"\n\xff\n",):  # later in the file (past the first decoded chunk)
        strict = io.TextIOWrapper(io.BytesIO(data), encoding="utf-8")
        with pytest.raises(InputError) as caught:
            list(batch.read_records("x.csv", strict))
        assert caught.value.option == "--input" and caught.value.message == "'x.csv' is not UTF-8 text"


def test_a_file_is_closed_after_reading_and_standard_input_is_not():
    stream = io.StringIO("height\n1\n")
    assert read_all(stream, "x.csv") and stream.closed
    stream = io.StringIO("height\n1\n")
    assert read_all(stream, "-") and not stream.closed


def read_all(stream, source):
    return list(batch.read_records(source, stream))


def test_chain_reads_as_the_joined_text_would():
    """_Chain(head, rest) puts back what was peeked: every read must match one stream of head + rest."""
    calls = [("readline", -1), ("readline", 2), ("read", 3), ("readline", None), ("read", 0), ("readline", 5),
             ("readline", 0), ("read", 7), ("readline", 1), ("read", -1), ("readline", -1), ("read", None)]
    for head in ("", "ab", "ab\n", "a\nbc\nd", "abcdefgh", "\n\n", "abc\ndefghij\nk"):
        for rest in ("", "xy\nz", "\nxyz\n", "uvwxyz\nq\n"):
            for start in range(len(calls)):
                for order in (calls[start:] + calls[:start], list(reversed(calls[start:] + calls[:start]))):
                    chain, joined = batch._Chain(head, io.StringIO(rest)), io.StringIO(head + rest)
                    for method, size in order:
                        assert getattr(chain, method)(size) == getattr(joined, method)(size), (head, rest, order)
    chain = batch._Chain("a", io.StringIO("b\n"))
    assert chain.readable() and list(chain) == ["ab\n"]


def test_open_source_reads_utf8_drops_the_bom_keeps_line_ends_and_marks_bad_bytes(tmp_path, monkeypatch):
    data = b"\xef\xbb\xbfheight,lat\r\n1\xff,2\r\n3,4\r"
    path = tmp_path / "x.csv"
    path.write_bytes(data)
    with batch.open_source(str(path)) as stream:
        assert stream.read() == "height,lat\r\n1\udcff,2\r\n3,4\r"
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(data), encoding="latin-1"))
    stream = batch.open_source("-")
    assert stream.read() == "height,lat\r\n1\udcff,2\r\n3,4\r"
    plain = io.StringIO("height\n1\n")  # a standard input with no bytes under it is read as it is
    monkeypatch.setattr("sys.stdin", plain)
    assert batch.open_source("-") is plain


def test_open_source_refusals_name_the_input_option(tmp_path, monkeypatch):
    def message(source):
        with pytest.raises(InputError) as caught:
            batch.open_source(source)
        assert caught.value.option == "--input"
        return caught.value.message

    missing = str(tmp_path / "nope.csv")
    assert message(missing) == f"cannot read {missing!r}: No such file or directory"
    assert message(str(tmp_path)) == f"cannot read {str(tmp_path)!r}: Is a directory"
    monkeypatch.setattr("sys.stdin", None)
    assert message("-") == "standard input is closed; give a file, or pipe the rows in"
    closed = io.StringIO()
    closed.close()
    monkeypatch.setattr("sys.stdin", closed)
    assert message("-") == "standard input is closed; give a file, or pipe the rows in"


def test_printable_and_column_of():
    assert batch._printable("height") == "height" and batch._printable("h\ud800") == "h\\ud800"
    assert batch._column_of("--omega, --radius") == "omega, radius" and batch._column_of("--lat") == "lat"


# --- the batch: blocks, carried columns, columns refused, rows that fail alone ---

FALL = fall_command.COMMAND
FALL_OPTIONS = ", ".join(o.name for o in FALL.options)


def no_texts(command, **given):
    return {o.name: given.get(o.name) for o in command.options}


def test_rows_stream_in_blocks_in_order_with_their_carried_cells_and_errors(tmp_path, monkeypatch):
    monkeypatch.setattr(batch, "BLOCK", 2)
    path = tmp_path / "drops.csv"
    path.write_text("height,lat,name\n100,45,a\n-5,45,b\n200,,c\n50,-30,d\n75,10,e\n", encoding="utf-8")
    blocks = list(batch.reports(FALL, no_texts(FALL, lat="20"), str(path)))
    # a block is BLOCK rows, good or bad, as they come: memory stays flat however long the file
    assert [(b.count, [e.row for e in b.errors]) for b in blocks] == [(1, [2]), (2, []), (1, [])]
    assert [b.carried for b in blocks] == [{1: {"name": "a"}, 2: {"name": "b"}}, {3: {"name": "c"}, 4: {"name": "d"}},
                                           {5: {"name": "e"}}]
    assert all(b.batch and b.carried_names == ["name"] for b in blocks)
    assert blocks[0].errors[0].column == "height" and "out of range" in blocks[0].errors[0].message
    result = runner.invoke(app, ["fall", "--input", str(path), "--lat", "20", "--json"])
    rows = [json.loads(line) for line in result.stdout.splitlines()]
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3, 4, 5]
    assert [r["name"] for r in rows] == ["a", "b", "c", "d", "e"]
    for r, (h, lat) in zip([rows[0]] + rows[2:], [(100, 45), (200, 20), (50, -30), (75, 10)]):
        assert (r["height_m"], r["latitude_deg"]) == (h, lat)  # an empty cell takes the command line's value
        assert r["east_exact_m"] == pytest.approx(fall.fall_from_rest(float(h), float(lat)).east_exact_m, rel=1e-14)
    # the same as CSV: the carried column once, before the keys
    table = runner.invoke(app, ["fall", "--input", str(path), "--lat", "20", "--csv"]).stdout.splitlines()
    header = table[0].split(",")
    assert header[:3] == ["row", "name", "height_m"] and header.count("name") == 1 and len(table) == 6


def test_a_block_of_only_errors_and_a_last_short_block_are_written(tmp_path, monkeypatch):
    monkeypatch.setattr(batch, "BLOCK", 2)
    path = tmp_path / "x.csv"
    path.write_text("height,lat\n0,45\nabc,45\n10,45\n", encoding="utf-8")
    blocks = list(batch.reports(FALL, no_texts(FALL), str(path)))
    assert [(b.count, [e.row for e in b.errors]) for b in blocks] == [(0, [1, 2]), (1, [])]
    path.write_text("height,lat\n10,45\n20,45\n30,45\n", encoding="utf-8")
    assert [b.count for b in batch.reports(FALL, no_texts(FALL), str(path))] == [2, 1]
    path.write_text("height,lat\n1\n2\n10,45\n20,45\n", encoding="utf-8")  # rows the reader itself refuses count too
    blocks = list(batch.reports(FALL, no_texts(FALL), str(path)))
    assert [(b.count, [e.row for e in b.errors]) for b in blocks] == [(0, [1, 2]), (2, [])]


def test_json_records_carry_their_own_keys_with_their_types(tmp_path):
    path = tmp_path / "x.jsonl"
    path.write_text('{"height": 100, "lat": 45, "tag": 7}\n{"height": 50, "lat": 10, "note": null, "tag": "x"}\n'
                    '{"height": 20, "lat": 5}\n', encoding="utf-8")
    (block,) = batch.reports(FALL, no_texts(FALL), str(path))
    assert block.carried == {1: {"tag": 7}, 2: {"note": None, "tag": "x"}}
    assert block.carried_names == ["tag", "note"] and block.count == 3 and block.errors == []


@pytest.mark.parametrize("header, message", [
    ("height,row", "column 'row' is a name the output uses itself; rename it (e.g. 'input_row') to carry it through"),
    ("height,east_exact_m", "column 'east_exact_m' is a name the output uses itself; rename it (e.g. "
                            "'input_east_exact_m') to carry it through"),
    ("heigth,lat", f"unknown column 'heigth' (did you mean 'height'?); this command's columns are {FALL_OPTIONS}; "
                   "other columns are carried through"),
    ("height,LAT", f"unknown column 'LAT' (did you mean 'lat'?); this command's columns are {FALL_OPTIONS}; "
                   "other columns are carried through"),
])
def test_columns_that_cannot_be_carried_refuse_the_file_before_any_row(tmp_path, header, message):
    result, rows = batch_json(tmp_path, "fall", header + "\n100,45\n")
    assert result.exit_code == 2 and rows == [] and result.stderr.strip().endswith("--input: " + message)


def test_columns_far_from_any_option_are_carried(tmp_path):
    # difflib ratios 0.67 and 0.71 to 'g' and 'omega': under the 0.75 a misspelling needs
    result, rows = batch_json(tmp_path, "fall", "height,lat,g2,omega_ref\n100,45,3,x\n")
    assert result.exit_code == 0, result.stderr
    assert rows[0]["g2"] == "3" and rows[0]["omega_ref"] == "x"


def test_a_header_naming_no_option_is_refused_listing_its_columns(tmp_path):
    path = tmp_path / "x.csv"
    tail = f"its columns are {FALL_OPTIONS}; other columns are carried through"
    for names, shown in ((["name", "label"], "'name', 'label'"),
                         ([f"c{i}" for i in range(8)], ", ".join(f"'c{i}'" for i in range(8))),
                         ([f"c{i}" for i in range(9)], ", ".join(f"'c{i}'" for i in range(8)) + ", …")):
        path.write_text(",".join(names) + "\n" + ",".join("1" for _ in names) + "\n", encoding="utf-8")
        result = runner.invoke(app, ["fall", "--input", str(path), "--json"])
        assert result.exit_code == 2 and result.stdout == ""
        assert f"--input: {str(path)!r}: no column names an option of 'fall' (the columns are {shown}); {tail}" in result.stderr


def test_json_record_problems_are_error_records_naming_their_column(tmp_path):
    lines = [{"speed": 100, "angle": 45, "distance": 100}, {"speed": 100}, {"name": 1}, {"heigth": 1},
             {"row": 3, "speed": 1, "angle": 3}, {"speed": 100, "angle": 45, "lat": 10, "name": "ok"}]
    result, rows = batch_json(tmp_path, "launch", "\n".join(json.dumps(x) for x in lines) + "\n", name="x.jsonl")
    options = ", ".join(o.name for o in launch_options())
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3, 4, 5, 6]
    assert (rows[0]["column"], rows[0]["error"]) == (
        "angle, distance", "give the elevation --angle or the --distance to solve it for, not both")
    assert rows[1]["column"] == "angle" and rows[1]["error"].startswith("missing: give the elevation --angle")
    assert (rows[2]["column"], rows[2]["error"]) == (
        None, f"names no option of 'launch'; its keys are {options}; other keys are carried through")
    assert (rows[3]["column"], rows[3]["error"]) == (
        "heigth", f"unknown column 'heigth' (did you mean 'height'?); this command's columns are {options}; "
                  "other columns are carried through")
    assert (rows[4]["column"], rows[4]["error"]) == (
        "row", "column 'row' is a name the output uses itself; rename it (e.g. 'input_row') to carry it through")
    assert rows[5]["name"] == "ok" and "error" not in rows[5]
    assert rows[5]["right_exact_m"] == pytest.approx(launch.launch(100.0, 45.0, 10.0).right_exact_m, rel=1e-13)


def launch_options():
    from rotframe.commands import launch as launch_command

    return launch_command.COMMAND.options


@pytest.mark.parametrize("args", [("--lat", "10,20", "--g", "9,10"), ("--lat", "0:10:5"), ("--g", "9.8", "--lat", "10,20")])
def test_a_sweep_on_the_command_line_is_refused_with_input_naming_it(tmp_path, args):
    result, rows = batch_json(tmp_path, "fall", "height\n1\n", *args)
    assert result.exit_code == 2 and rows == []
    assert "--lat: a sweep cannot be combined with --input; put the cases in the file" in result.stderr


def test_a_vector_option_with_commas_is_one_value_not_a_sweep(tmp_path):
    result, rows = batch_json(tmp_path, "forces", "lat,mass\n45,2\n-30,1\n", "--velocity", "0,100,0")
    assert result.exit_code == 0 and [r["row"] for r in rows] == [1, 2]


def test_a_bad_option_on_the_command_line_is_refused_before_the_file_is_read(tmp_path):
    result = runner.invoke(app, ["fall", "--input", str(tmp_path / "nope.csv"), "--lat", "95", "--json"])
    assert result.exit_code == 2 and "--lat" in result.stderr and "cannot read" not in result.stderr


def test_a_list_in_a_row_names_its_first_option(tmp_path):
    result, rows = batch_json(tmp_path, "fall", 'height,lat,name\n"10,20","1,2",x\n30,45,y\n')
    assert result.exit_code == 1
    assert rows[0] == {"command": "fall", "row": 1, "name": "x", "column": "height",
                       "error": "a list or grid in a row; give one case per row"}
    assert rows[1]["height_m"] == 30.0


def test_rows_the_core_refuses_fail_alone_and_the_others_are_computed(tmp_path):
    from rotframe.core import plumb

    result, rows = batch_json(tmp_path, "plumb", "lat,omega\n45,7.292115e-5\n45,0.01\n30,\n45,0.02\n10,\n")
    assert result.exit_code == 1 and [r["row"] for r in rows] == [1, 2, 3, 4, 5]
    for bad in (rows[1], rows[3]):
        assert bad["column"] == "omega, radius, g" and bad["error"].startswith("together they must be such that")
    for good, lat in zip((rows[0], rows[2], rows[4]), (45.0, 30.0, 10.0)):
        assert good["deviation_exact_arcsec"] == pytest.approx(plumb.plumb(lat).deviation_exact_arcsec, rel=1e-13)
    result, rows = batch_json(tmp_path, "plumb", "lat,omega\n45,0.01\n")  # a block of one bad row
    assert [(r["row"], r["column"]) for r in rows] == [(1, "omega, radius, g")]


def test_vector_cells_per_row(tmp_path):
    from rotframe.core import forces

    result, rows = batch_json(tmp_path, "forces", 'lat,velocity,mass\n45,"0,100,0",2\n-30,"10,0,-5",1\n45,"0,1",2\n')
    assert rows[0]["coriolis_up_m_s2"] == pytest.approx(forces.earth_fictitious(45.0, (0.0, 100.0, 0.0)).coriolis[2])
    assert rows[1]["coriolis_east_m_s2"] == pytest.approx(forces.earth_fictitious(-30.0, (10.0, 0.0, -5.0)).coriolis[1],
                                                          rel=1e-14)
    assert rows[2]["column"] == "velocity" and rows[2]["error"].startswith("'0,1': expected three components")


def test_each_distinct_cell_text_is_parsed_once_within_a_bounded_cache(tmp_path, monkeypatch):
    from rotframe import declare

    seen = []
    parse = declare.Option.parse

    def counting(self, text):
        seen.append((self.name, text))
        return parse(self, text)

    monkeypatch.setattr(declare.Option, "parse", counting)
    path = tmp_path / "x.csv"
    path.write_text("height,lat\n" + "".join(f"{h},45N\n" for h in (10, 20, 20, 10, 0, 0)), encoding="utf-8")
    (block,) = batch.reports(FALL, no_texts(FALL), str(path))
    assert block.count == 4 and [(e.row, e.column) for e in block.errors] == [(5, "height"), (6, "height")]
    assert block.errors[0].message == block.errors[1].message  # the cached refusal is the same refusal
    file_cells = [("height", "10"), ("lat", "45N"), ("height", "20"), ("height", "0")]
    assert [s for s in seen if s[0] in ("height", "lat")] == file_cells  # not the other options' defaults
    seen.clear()
    monkeypatch.setattr(batch._RowParser, "CACHE", 2)  # full: the rest is parsed each time, and still right
    (block,) = batch.reports(FALL, no_texts(FALL), str(path))
    assert block.count == 4 and len(block.errors) == 2
    assert [s for s in seen if s[0] in ("height", "lat")] == file_cells[:3] + [("height", "20"), ("height", "0")] * 1 + [("height", "0")]


def test_a_line_that_never_ends_after_some_rows_ends_the_batch_with_an_error_record(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    tail = "runs on for more than 100 characters without ending; expected CSV, JSON Lines or a JSON array; " \
           "the rest of the file is not read"
    assert read('{"h":1}\n' + "x" * 1000) == [(1, {"h": "1"}), (2, f"'x.csv': line 2 {tail}")]
    assert read("height,lat\n1,2\n" + "x" * 1000)[1:] == [(1, {"height": "1", "lat": "2"}), (2, f"'x.csv': line 3 {tail}")]


def test_a_multi_line_record_up_to_the_line_limit_is_read(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    # 10 characters read before the quoted cell goes on: not past the limit yet
    assert read('height,lat\n1,"xxxxxx\nyy"\n3,4\n')[1:] == [(1, {"height": "1", "lat": "xxxxxx\nyy"}),
                                                          (3, {"height": "3", "lat": "4"})]
    got = read('height,lat\n1,"xxxxxxx\nyy"\n3,4\n')  # 11: cut
    assert got[1][1].startswith("a quoted cell runs on for more than 10 characters")


def test_a_cell_beyond_the_csv_field_limit_fails_its_row_only():
    got = read("height,lat\n1," + "x" * (batch.MAX_CELL + 10) + "\n2,3\n")
    assert got[1] == (1, f"cannot read this line as CSV (field larger than field limit ({batch.MAX_CELL}))")
    assert got[2] == (2, {"height": "2", "lat": "3"})


def test_a_json_line_whose_string_held_bytes_that_were_not_utf8_says_so():
    assert read('{"height": "1\udcff"}\n') == [(1, ("height", "is not UTF-8 text (byte 0xff at character 2)"))]


def test_rows_giving_different_options_are_computed_apart(tmp_path):
    """Rows of one variant grouped by the options they give: --lofted picks the high elevation."""
    import math

    lines = ['{"speed": 100, "distance": 500, "lat": 45}', '{"speed": 100, "distance": 500, "lofted": "yes", "lat": 45}',
             '{"speed": 100, "angle": 45, "heigth": 1}']
    result, rows = batch_json(tmp_path, "launch", "\n".join(lines) + "\n", name="x.jsonl")
    low = math.degrees(0.5 * math.asin(500 * 9.80665 / 100**2))  # flat, still Earth: sin 2θ = R g / v²
    assert rows[0]["angle_deg"] == pytest.approx(low, rel=1e-3)
    assert rows[1]["angle_deg"] == pytest.approx(90 - low, rel=1e-3)
    assert rows[2]["column"] == "heigth"  # a bad key after good ones is found too


def test_a_block_with_bad_rows_is_computed_in_few_vectorized_calls(tmp_path, monkeypatch):
    from rotframe import evaluate

    calls = []
    compute = evaluate.compute_group

    def counting(*args, **kwargs):
        calls.append(args[4])
        return compute(*args, **kwargs)

    monkeypatch.setattr(evaluate, "compute_group", counting)
    result, rows = batch_json(tmp_path, "plumb", "lat,omega\n45,7.292115e-5\n45,0.01\n30,\n45,0.02\n10,\n")
    assert [r["row"] for r in rows if "error" in r] == [2, 4]
    assert calls == [5, 4, 3]  # the core names the first bad row; it is set apart and the rest recomputed
    calls.clear()
    result, rows = batch_json(tmp_path, "plumb", "lat,omega\n45,0.01\n30,\n")
    assert [r["row"] for r in rows if "error" in r] == [1] and calls == [2, 1]


def test_a_file_of_one_over_long_line_is_refused_not_a_traceback(tmp_path, monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    result, rows = batch_json(tmp_path, "fall", "x" * 30)
    assert result.exit_code == 2 and rows == [] and "--input" in result.stderr and "Traceback" not in result.stderr


def test_each_line_a_cut_record_took_is_read_on_its_own(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 10)
    monkeypatch.setattr(batch, "MAX_SKIP", 100)
    # ""x"" keeps the quote open inside the cell (escaped quotes) but alone does not close: the line after it
    # is still read
    got = read('height,lat\n1,"\n""x""\nzz\n3,4\n')
    assert got[1:] == [(1, "a quoted cell runs on for more than 10 characters; the 2 lines after it are read one by one"),
                       (2, UNCLOSED), (3, "has 1 cell for 2 columns"), (4, {"height": "3", "lat": "4"})]


def test_the_lines_after_a_stray_quote_are_read_with_the_files_separator():
    got = read('height;lat\n1;"2\n3;4\n5;6\n')
    assert got[1][1].startswith(UNCLOSED) and got[2:] == [(2, {"height": "3", "lat": "4"}), (3, {"height": "5", "lat": "6"})]


def test_a_json_array_streams_its_records_without_reading_the_whole_file():
    text = "[" + ", ".join(['{"height": 1}'] * 5_000) + "]"  # about 75 kB, more than one piece (64 KiB)
    stream = io.StringIO(text)
    records = batch.read_records("x.json", stream)
    assert next(records) == (1, {"height": "1"})
    assert stream.tell() < len(text)  # a piece of the file, not all of it


def test_records_across_the_pieces_of_a_json_array_are_bounded_each_not_together(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 100)  # each record at most 100 characters; the file is ~75 000
    got = read("[" + ", ".join(['{"height": 1}'] * 5000) + "]")
    assert len(got) == 5000 and got[-1] == (5000, {"height": "1"})


def test_json_arrays_written_tight_or_deep_or_with_bytes_not_utf8():
    assert read('[{"height":1},{"height":2}]') == [(1, {"height": "1"}), (2, {"height": "2"})]
    assert read('[{"height": "1\udcff"}]') == [(1, ("height", "is not UTF-8 text (byte 0xff at character 2)"))]
    assert refused("[" * 100_000).startswith("'x.csv': record 1 is not valid JSON (maximum recursion depth exceeded")


def test_a_json_record_cut_by_a_piece_exactly_at_the_bound_is_read_on(monkeypatch):
    monkeypatch.setattr(batch, "MAX_LINE", 100)
    # the first piece (64 KiB) ends 100 characters into the record: not beyond the bound, so more is read
    text = "[" + " " * (65536 - 1 - 100) + '{"name": "' + "n" * 150 + '"}]'
    assert read(text) == [(1, {"name": "n" * 150})]


def test_a_blank_start_is_looked_past_in_bounded_reads_and_nothing_is_lost():
    """Past a blank start the look-ahead reads on in pieces, not the whole file (it streams)."""
    text = "\n" * 100 + '{"height": 1}\n' * 10_000
    stream = io.StringIO(text)
    head = batch._peek(stream, "x.jsonl")
    assert head.strip() and text.startswith(head) and stream.tell() == len(head) < 10_000
    records = list(batch.read_records("x.jsonl", io.StringIO(text)))
    assert len(records) == 10_000 and records[0] == (101, {"height": "1"}) and records[-1][0] == 10_100

