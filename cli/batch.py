"""``--input FILE``: one case per data line of a CSV file, JSON Lines or a JSON array.

The file streams: records are read, computed in vectorized blocks and written
as they go, so memory stays flat however long the file is. Formats are
recognised from the content: ``[`` starts a JSON array, ``{`` JSON Lines,
anything else CSV with a header (comma, semicolon or tab, as the header
shows; a BOM and CRLF line ends are fine).

Columns named after the command's options (``height``, ``lat`` …) take the
same texts as the options, units included; an empty cell, or a column left
out, takes the value given on the command line (or its default). Any other
column is carried through into the output unchanged (a ``name`` or ``label``
survives), except one that looks like a misspelt option, which is refused.
Every data line yields exactly one record, in order, under its ``row``
number — the line's number after the header (CSV), its line number (JSON
Lines) or its position (JSON array); blank lines yield nothing but keep the
numbering. A bad line becomes an error record; the exit status is then 1.
"""

from __future__ import annotations

import csv
import difflib
import io
import json
import re
import sys

from rotframe import evaluate
from rotframe.errors import InputError
from rotframe.limits import BLOCK

MAX_LINE = 1 << 20  # characters in one line (or JSON record): beyond it the file is not a table
MAX_CELL = 1 << 16  # characters in one cell
_DELIMITERS = (",", ";", "\t")


MAX_SKIP = 64 * MAX_LINE  # characters read past an over-long line before the file is refused


class _Lines:
    """Lines of a text stream, counting physical lines. A line longer than MAX_LINE
    is skipped (its number goes to ``skipped``, for an error record) without being
    held in memory; a stream that never ends a line (/dev/zero) is refused."""

    def __init__(self, stream, source: str):
        self.stream, self.source, self.number = stream, source, 0
        self.skipped: list[int] = []

    def __iter__(self):
        return self

    def __next__(self) -> str:
        while True:
            line = self.stream.readline(MAX_LINE + 1)
            if not line:
                raise StopIteration
            self.number += 1
            if len(line) <= MAX_LINE or line.endswith("\n"):
                return line
            self._skip_rest()
            self.skipped.append(self.number)

    def _skip_rest(self) -> None:
        read = MAX_LINE
        while read < MAX_SKIP:
            rest = self.stream.readline(MAX_LINE)
            if not rest or rest.endswith("\n"):
                return
            read += len(rest)
        raise InputError("--input", f"{self.source!r}: line {self.number} runs on for more than {MAX_SKIP} "
                                    "characters without ending; expected CSV, JSON Lines or a JSON array")

    def too_long(self, before: int):
        """(number, message) of the skipped lines numbered below ``before``, once each."""
        out = [n for n in self.skipped if n < before]
        self.skipped = [n for n in self.skipped if n >= before]
        return [(n, f"longer than {MAX_LINE} characters; not read") for n in out]


def open_source(source: str):
    """A text stream (UTF-8, BOM dropped, line ends kept) of a file or of stdin (``-``). A byte
    that is not UTF-8 is kept as a lone surrogate: the line it is on becomes an error record."""
    try:
        if source == "-":
            stdin = sys.stdin
            if stdin is None or stdin.closed:
                raise InputError("--input", "standard input is closed; give a file, or pipe the rows in")
            raw = getattr(stdin, "buffer", None)
            if raw is None:
                return stdin
            return io.TextIOWrapper(raw, encoding="utf-8-sig", errors="surrogateescape", newline="")
        return open(source, "r", encoding="utf-8-sig", errors="surrogateescape", newline="")
    except OSError as error:
        raise InputError("--input", f"cannot read {source!r}: {error.strerror or error}") from None


def _peek(stream, source: str) -> str:
    """The first non-blank character, without losing anything read (a text buffer is put back)."""
    try:
        head = stream.read(64)
        while head and not head.strip() and len(head) < MAX_LINE:
            more = stream.read(4096)
            if not more:
                break
            head += more
    except UnicodeDecodeError:  # a ValueError: caught first
        raise InputError("--input", f"{source!r} is not UTF-8 text") from None
    except (OSError, ValueError) as error:
        raise InputError("--input", f"cannot read {source!r}: {error}") from None
    return head


class _Chain(io.TextIOBase):
    """A text stream that first returns ``head`` and then the rest of ``stream``."""

    def __init__(self, head: str, stream):
        self.head, self.stream = head, stream

    def readable(self):
        return True

    def read(self, size=-1):
        if self.head:
            if size is None or size < 0:
                out, self.head = self.head + self.stream.read(), ""
                return out
            out, self.head = self.head[:size], self.head[size:]
            return out + (self.stream.read(size - len(out)) if len(out) < size else "")
        return self.stream.read(size)

    def readline(self, size=-1):
        if self.head:
            cut = self.head.find("\n")
            if cut >= 0 and (size is None or size < 0 or cut < size):
                out, self.head = self.head[:cut + 1], self.head[cut + 1:]
                return out
            limit = None if size is None or size < 0 else size
            if limit is not None and len(self.head) >= limit:
                out, self.head = self.head[:limit], self.head[limit:]
                return out
            out, self.head = self.head, ""
            return out + self.stream.readline(-1 if limit is None else limit - len(out))
        return self.stream.readline(size)


def read_records(source: str, stream=None):
    """(row number, cells dict or an error message) for every data line, streamed."""
    stream = stream or open_source(source)
    try:
        head = _peek(stream, source)
        if not head.strip():
            raise InputError("--input", f"{source!r} is empty; expected CSV with a header line, JSON Lines or a "
                                        "JSON array")
        text = _Chain(head, stream)
        first = head.lstrip()[0]
        reader = _json_array if first == "[" else _json_lines if first == "{" else _csv_rows
        last = None
        try:
            for last, cells in reader(text, source):
                yield last, cells
        except InputError as error:
            if last is None:  # nothing read yet: the file is refused
                raise
            # Records were already handed on (and maybe written): the batch ends with an error record.
            yield last + 1, f"{error.message}; the rest of the file is not read"
    except UnicodeDecodeError:
        raise InputError("--input", f"{source!r} is not UTF-8 text") from None
    finally:
        if stream is not sys.stdin and source != "-":
            stream.close()


class _Cells(dict):
    """A JSON record's cells as text (what the options read), with the record itself in
    ``original``: a carried-through column keeps its JSON type (7 stays 7, null stays null)."""

    __slots__ = ("original",)


class _CellError(tuple):
    """(column, message): a record (CSV or JSON) refused for one of its cells."""

    __slots__ = ()


_JSON_KINDS = {bool: "true or false", list: "a list", dict: "an object"}


def _cells_of(record, raw: str = "") -> dict | str | _CellError:
    """The cells of one decoded JSON record; ``raw`` is its text as read, to tell a byte that
    was not UTF-8 (kept as a lone surrogate by the reader) from a JSON escape of a lone
    surrogate (``"\\ud800"``), which decodes to the same kind of character."""
    if not isinstance(record, dict):
        return "each record must be a JSON object with the option names as keys"
    cells = _Cells()
    cells.original = record
    bytes_read = _not_utf8(raw) is not None
    for key, value in record.items():
        if isinstance(value, bool) or not isinstance(value, (int, float, str, type(None))):
            return _CellError((_printable(key), f"expected a number or a string, not "
                                                f"{_JSON_KINDS.get(type(value), 'that')}"))
        if isinstance(value, str) and len(value) > MAX_CELL:
            return _CellError((_printable(key), f"longer than {MAX_CELL} characters"))
        if bytes_read and (_not_utf8(key) or isinstance(value, str) and _not_utf8(value)):
            return _CellError((_printable(key), _not_utf8(key) or _not_utf8(value)))
        lone = _lone_surrogate(key) or (_lone_surrogate(value) if isinstance(value, str) else None)
        if lone:
            return _CellError((_printable(key), lone))
        cells[key] = None if value is None else (repr(value) if isinstance(value, float) else str(value))
    return cells


def _json_lines(text, source):
    decoder = json.JSONDecoder()
    lines = _Lines(text, source)
    for line in lines:
        yield from lines.too_long(lines.number)
        stripped = line.strip()
        if not stripped:
            continue
        try:
            record, end = decoder.raw_decode(stripped)
            if stripped[end:].strip():
                raise ValueError("extra data after the object")
        except (ValueError, RecursionError) as error:
            yield lines.number, _not_utf8(stripped) or f"not valid JSON ({getattr(error, 'msg', error)})"
            continue
        yield lines.number, _cells_of(record, stripped)
    yield from lines.too_long(lines.number + 1)


def _json_array(text, source):
    """Elements of a top-level JSON array, decoded one by one from a sliding buffer."""
    decoder = json.JSONDecoder()
    buffer, position, done = "", 0, False

    def fill() -> bool:
        nonlocal buffer, position
        chunk = text.read(1 << 16)
        if not chunk:
            return False
        buffer = buffer[position:] + chunk
        position = 0
        return True

    def skip_space():
        nonlocal position
        while True:
            while position < len(buffer) and buffer[position] in " \t\r\n":
                position += 1
            if position < len(buffer) or not fill():
                return

    fill()
    skip_space()
    if buffer[position:position + 1] != "[":
        raise InputError("--input", f"{source!r}: expected a JSON array")
    position += 1
    number = 0
    while not done:
        skip_space()
        if buffer[position:position + 1] == "]":
            return
        number += 1
        while True:
            try:
                record, end = decoder.raw_decode(buffer, position)
                break
            except (ValueError, RecursionError) as error:
                if len(buffer) - position > MAX_LINE:
                    raise InputError("--input", f"{source!r}: record {number} is not valid JSON or longer than "
                                                f"{MAX_LINE} characters") from None
                if not fill():
                    raise InputError("--input", f"{source!r}: record {number} is not valid JSON "
                                                f"({getattr(error, 'msg', error)})") from None
        raw, position = buffer[position:end], end
        yield number, _cells_of(record, raw)
        skip_space()
        mark = buffer[position:position + 1]
        if mark == ",":
            position += 1
        elif mark == "]":
            return
        else:
            raise InputError("--input", f"{source!r}: expected ',' or ']' after record {number}")


class _Record:
    """Feeds the csv reader line by line, keeping the lines of the record being read (for
    a quote that never closes). A record past MAX_LINE characters is cut: the reader sees
    an end of file once, and reading goes on after it."""

    def __init__(self, lines: _Lines):
        self.lines, self.taken, self.size, self.cut = lines, [], 0, False

    def __iter__(self):
        return self

    def __next__(self) -> str:
        if self.size > MAX_LINE:
            self.size, self.cut = 0, True
            raise StopIteration
        line = next(self.lines)
        self.taken.append((self.lines.number, line))
        self.size += len(line)
        return line

    def start(self) -> None:
        self.taken, self.size, self.cut = [], 0, False


_END = "\x00end\x00"


def _closes(lines: list[str], delimiter: str) -> bool:
    """Whether these lines make whole, well-formed records: every quoted cell closes, right
    before a separator or the line end, and a line after them is not swallowed into it."""
    text = "".join(lines)
    try:
        rows = list(csv.reader(io.StringIO(text + ("" if text.endswith("\n") else "\n") + _END + "\n"),
                               delimiter=delimiter, strict=True))
    except csv.Error:
        return False
    return bool(rows) and rows[-1] == [_END]


_UNCLOSED = 'has a " that opens a quoted cell which does not close into a row'


class _Header(tuple):
    """A CSV file's column names, handed on before its first row (row 0), so the columns are
    checked before any record is computed or written."""

    __slots__ = ()


def _csv_rows(text, source):
    """Rows of a CSV file, numbered by data line (the header is line 0)."""
    lines = _Lines(text, source)
    header_line = next(lines, "")
    if _not_utf8(header_line):
        raise InputError("--input", f"{source!r}: the header line {_not_utf8(header_line)}")
    if not header_line.strip() and lines.number:
        raise InputError("--input", f"{source!r}: the first line is blank; a CSV file's first line names its "
                                    "columns (the header)")
    counts = {d: header_line.count(d) for d in _DELIMITERS}
    delimiter = max(_DELIMITERS, key=lambda d: counts[d]) if any(counts.values()) else ","
    try:
        header = [name.strip() for name in next(csv.reader([header_line], delimiter=delimiter))]
    except csv.Error as error:
        raise InputError("--input", f"{source!r}: cannot read the header line ({error})") from None
    if len(set(header)) != len(header) or not all(header):
        raise InputError("--input", f"{source!r}: the header line needs distinct, non-empty column names")
    csv.field_size_limit(MAX_CELL)
    yield 0, _Header(header)
    record = _Record(lines)
    reader = csv.reader(record, delimiter=delimiter)

    def row_of(number: int, cells, problem=None, raw: str = ""):
        """(row, cells dict or message) of one record that starts on physical line ``number``
        (``raw``: its text as read). Only a line of nothing but spaces and separators is blank:
        a lone '"' reads as one cell holding a line end, and is a row."""
        row = number - 1
        if problem is not None:
            return row, problem
        if not raw.replace(delimiter, "").strip():
            return None
        if len(raw.splitlines()) == 1 and any("\n" in cell or "\r" in cell for cell in cells):
            return row, _UNCLOSED  # a quote opened on the line took its line end: the file ended inside it
        if not raw.endswith(("\n", "\r")) and '"' in raw and not _closes([raw], delimiter):
            return row, _UNCLOSED  # the same at the end of a file without a line end (csv reads 100,"45 as 45)
        bad = next(((n, _not_utf8(cell)) for n, cell in enumerate(cells) if _not_utf8(cell)), None)
        if bad:
            return row, _CellError((header[bad[0]], bad[1])) if bad[0] < len(header) else bad[1]
        if len(cells) != len(header):
            # one cell holding another separator: the rows are not separated as the header is
            other = len(cells) == 1 and any(d in cells[0] for d in _DELIMITERS if d != delimiter)
            hint = " (is the file separated by another character?)" if other else ""
            return row, f"has {len(cells)} cell{'s' * (len(cells) != 1)} for {len(header)} columns{hint}"
        return row, {name: cell.strip() for name, cell in zip(header, cells)}

    while True:
        record.start()
        try:
            cells = next(reader)
            problem = None
        except StopIteration:
            if not record.cut and not record.taken:
                yield from ((n - 1, message) for n, message in lines.too_long(lines.number + 1))
                return
            cells = None
            if not record.cut:  # the file ended inside a quoted cell: its lines are still rows
                problem = _UNCLOSED
        except csv.Error as error:
            cells, problem = None, f"cannot read this line as CSV ({error})"
        if not record.taken:  # an error before any line was read
            continue
        if record.cut:
            problem = f"a quoted cell runs on for more than {MAX_LINE} characters"
        first = record.taken[0][0]
        yield from ((n - 1, message) for n, message in lines.too_long(first))
        taken = record.taken
        if len(taken) > 1 and (problem is not None or len(cells) != len(header)
                               or not _closes([line for _n, line in taken], delimiter)):
            # A stray quote swallowed the lines after it into one cell: each is read on its own.
            yield first - 1, (problem or _UNCLOSED) + (
                f"; the {len(taken) - 1} line{'s' * (len(taken) > 2)} after it {'are' if len(taken) > 2 else 'is'} read "
                "one by one")
            for number, line in taken[1:]:
                if not _closes([line], delimiter):
                    yield number - 1, _UNCLOSED
                    continue
                try:
                    result = row_of(number, next(csv.reader([line], delimiter=delimiter), []), raw=line)
                except csv.Error as error:
                    result = row_of(number, None, f"cannot read this line as CSV ({error})", raw=line)
                if result is not None:
                    yield result
            continue
        result = row_of(first, cells, problem, "".join(line for _n, line in taken))
        if result is not None:
            yield result


_SURROGATE = re.compile("[\ud800-\udfff]")


def _lone_surrogate(text: str) -> str | None:
    """What is wrong with a JSON string holding a lone surrogate (an escape such as \\ud800
    that is half of a pair): it is no character, and no UTF-8 output can carry it."""
    found = _SURROGATE.search(text)
    if found is None:
        return None
    return (f"holds a lone surrogate escape (\\u{ord(found.group()):04x} at character {found.start() + 1}), "
            "which is not a character; expected text")


def _printable(name: str) -> str:
    """A column name fit for an error record (a lone surrogate in it spelled as an escape)."""
    return name.encode("utf-8", "backslashreplace").decode() if _SURROGATE.search(name) else name


_NOT_UTF8 = re.compile("[\udc80-\udcff]")  # bytes that were not UTF-8, as errors="surrogateescape" keeps them


def _not_utf8(text: str) -> str | None:
    """What is wrong with text read with errors='surrogateescape', or None when it was UTF-8."""
    found = _NOT_UTF8.search(text)
    if found is None:
        return None
    return f"is not UTF-8 text (byte 0x{ord(found.group()) - 0xDC00:02x} at character {found.start() + 1})"


RESERVED = ("command", "row", "warnings", "column", "error")  # what every output record has of its own


def _column_problem(command, name: str) -> str | None:
    """Why a column that is not an option cannot be carried through, or None: a name the
    output already uses (it would overwrite or repeat that key), or a misspelt option."""
    options = [o.name for o in command.options]
    if name in RESERVED or name in command.keys():
        return (f"column {_show(name)} is a name the output uses itself; rename it (e.g. "
                f"{_show('input_' + name)}) to carry it through")
    near = difflib.get_close_matches(name.strip().lower(), options, n=1, cutoff=0.75)  # LAT, Height too
    if near:
        return (f"unknown column {_show(name)} (did you mean {near[0]!r}?); this command's columns are "
                f"{', '.join(options)}; other columns are carried through")
    return None


def _show(name: str) -> str:
    from rotframe.parsing import _show as show

    return show(_printable(name))


def _check_columns(command, names, source) -> list[str]:
    """The carried-through (extra) column names of a CSV header; a column that cannot be
    carried (see _column_problem) refuses the file, before any record is written, and so
    does a header none of whose columns names an option (every row would silently be the
    command line's case)."""
    options = [o.name for o in command.options]
    extras = []
    for name in names:
        if name in options:
            continue
        problem = _column_problem(command, name)
        if problem:
            raise InputError("--input", problem)
        extras.append(name)
    if not any(name in options for name in names):
        raise InputError("--input", f"{source!r}: no column names an option of '{command.name}' (the columns are "
                                    f"{', '.join(_show(n) for n in names[:8])}{', …' if len(names) > 8 else ''}); "
                                    f"its columns are {', '.join(options)}; other columns are carried through")
    return extras


def _record_problem(command, cells: dict, extras: list):
    """(column, message) for a JSON record that cannot be computed as it is, else None: a key
    that cannot be carried through, or none naming an option. A record's own problem is its
    error record: the batch goes on (records before it may already be written)."""
    options = [o.name for o in command.options]
    for name in cells:
        if name in options or name in extras:
            continue
        problem = _column_problem(command, name)
        if problem:
            return _printable(name), problem
    if not any(name in options for name in cells):
        return None, (f"names no option of '{command.name}'; its keys are {', '.join(options)}; other keys "
                      "are carried through")
    return None


def _column_of(option: str) -> str:
    """An error's column field from the option(s) to blame: "--omega, --radius" is "omega, radius"."""
    return ", ".join(part.strip().lstrip("-") for part in option.split(","))


def reports(command, texts: dict, source: str):
    """The reports of the rows of ``source`` (``--input``) through ``command``, a block
    of rows each, as they are read (:func:`rotframe.cli.run.write` writes them).
    The command line's own options are checked before the file is opened."""
    from rotframe.declare import Vector

    swept = [o.flag for o in command.options if texts.get(o.name) is not None and o.sweep
             and not isinstance(o.kind, Vector) and ("," in texts[o.name] or ":" in texts[o.name])]
    if swept:
        raise InputError(swept[0], "a sweep cannot be combined with --input; put the cases in the file")
    evaluate.parse(command, texts)  # a bad option on the command line is refused before the file is read
    return _blocks(command, texts, read_records(source), source, [])


def _blocks(command, texts: dict, records, source: str, extras: list):
    """Reports of consecutive blocks of rows."""
    parser = _RowParser(command, texts)
    pending, errors, row_extras = [], [], {}
    checked = False
    for number, cells in records:
        if isinstance(cells, _Header):  # CSV: the columns are checked before any row
            extras += _check_columns(command, list(cells), source)
            checked = True
            continue
        if isinstance(cells, _Cells):  # JSON: each record's keys are its own
            problem = _record_problem(command, cells, extras)
            if problem:
                cells = _CellError(problem)
            else:
                extras += [k for k in cells if k not in extras and not _is_option(command, k)]
        elif isinstance(cells, dict) and not checked:
            extras += _check_columns(command, list(cells), source)
            checked = True
        if isinstance(cells, dict):
            original = getattr(cells, "original", cells)
            carried = {k: original[k] for k in cells if k in extras}
            if carried:
                row_extras[number] = carried
        if isinstance(cells, _CellError):
            errors.append((number, *cells))
        elif isinstance(cells, str):
            errors.append((number, None, cells))
        else:
            pending.append((number, cells))
        if len(pending) + len(errors) >= BLOCK:
            yield _compute_block(command, parser, pending, errors, row_extras, extras)
            pending, errors, row_extras = [], [], {}
    if pending or errors:
        yield _compute_block(command, parser, pending, errors, row_extras, extras)


def _is_option(command, name: str) -> bool:
    return any(o.name == name for o in command.options)


class _RowParser:
    """Parses rows: the command line's values once, each row's own cells on top.

    Cell texts repeat in real files (the same latitude on every line), so a
    bounded cache keeps each distinct text's parse (or its error).
    """

    CACHE = 100_000

    def __init__(self, command, texts: dict):
        self.command = command
        self.options = {o.name: o for o in command.options}
        base = evaluate.parse(command, texts)
        self.values, self.given = base.values, base.given
        self.cache: dict = {}

    def parse(self, cells: dict) -> evaluate.Values:
        values, given, notes = dict(self.values), set(self.given), []
        for name, text in cells.items():
            if text is None or text == "" or name not in self.options:
                continue
            key = (name, text)
            value = self.cache.get(key)
            if value is None:
                try:
                    value = self.options[name].parse(text)
                except InputError as error:
                    value = error
                if len(self.cache) < self.CACHE:
                    self.cache[key] = value
            if isinstance(value, InputError):
                raise value
            values[name] = value
            given.add(name)
            notes += getattr(value, "notes", ())
        self.command.validate(given)
        return evaluate.Values(values, given, notes)


def _compute_block(command, parser, rows, errors, row_extras, extras):
    """Parse each row, group the good ones by variant and by which options they give,
    compute each group in one call; a core error fails only its row."""
    groups: dict[tuple, list] = {}
    for number, cells in rows:
        try:
            values = parser.parse(cells)
            swept = evaluate.swept_names(command, values)
            if swept:
                raise InputError(command.option(swept[0]).flag, "a list or grid in a row; give one case per row")
            choice = command.select(values.given, values.values)
            variant = command.variants[choice]
            evaluate.require_given(command, variant, values.values)
        except InputError as error:
            errors.append((number, _column_of(error.option), error.message))
            continue
        given = tuple(name for name, v in values.values.items() if v is not None)
        groups.setdefault((choice, given), []).append((number, values))
    parts = []
    for (choice, given), members in groups.items():
        variant = command.variants[choice]
        parts += _compute_group(command, variant, members, errors)
    count = sum(p.count for p in parts)
    return evaluate.Report(command, parts, count, errors=errors, batch=True, carried=row_extras,
                           carried_names=extras)


def _compute_group(command, variant, members, errors):
    """One vectorized call for ``members`` (row, values); rows the core refuses become errors."""
    import numpy as np

    from rotframe.declare import Vector

    while members:
        columns = {}
        for option in command.options:
            first = members[0][1].values.get(option.name)
            if first is None:
                columns[option.name] = None
            elif isinstance(option.kind, Vector):
                columns[option.name] = tuple(np.array([m[1].values[option.name][k] for m in members], dtype=float)
                                             for k in range(3))
            else:
                columns[option.name] = np.array([m[1].values[option.name] for m in members], dtype=float)
        positions = np.array([m[0] for m in members])
        try:
            return [evaluate.compute_group(command, variant, columns, set(), len(members), positions=positions)]
        except InputError as error:
            index = getattr(error, "index", None)
            bad = index[0] if index else None
            if bad is None or len(members) == 1:
                if len(members) == 1:
                    errors.append((members[0][0], _column_of(error.option), error.message))
                    return []
                parts = []  # no index: one row at a time
                for member in members:
                    parts += _compute_group(command, variant, [member], errors)
                return parts
            errors.append((members[bad][0], _column_of(error.option), error.message))
            members = members[:bad] + members[bad + 1:]
    return []
