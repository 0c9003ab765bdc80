"""The one renderer: Rich tables for people; JSON Lines, CSV and plain text for programs.

Machine formats keep full float precision (``repr``), SI keys, ``null`` (or an
empty cell) for numbers that are not finite, and 0.0 for −0.0. They stream:
a report (or each block of an ``--input`` batch) is written case by case as
it comes. Tables come from :mod:`rotframe.tables`; here they meet the
terminal: its width (``COLUMNS``, never truncating a number: a table too wide
is stacked case by case) and its encoding (ASCII spellings where it cannot
show Unicode).
"""

from __future__ import annotations

import math
import os

from rotframe.evaluate import Report, input_note
from rotframe.limits import BLOCK

from .terminal import Utf8Bytes, encodes_everything, supports_unicode, to_ascii

PIPE_WIDTH = 160  # a file or pipe: lines long enough not to wrap a sweep table
MIN_WIDTH = 20


def _clean(value):
    """JSON/CSV value: None for NaN/±inf, 0.0 for −0.0, plain Python types."""
    if type(value) is float:
        if value != value or value in (math.inf, -math.inf):
            return None
        return value + 0.0
    return value


class Writer:
    """Writes the records of one or more reports (blocks of a batch) in one format.

    ``keys`` is the full list of keys (the CSV header); ``extras`` the names of
    columns carried through from an ``--input`` file. Values are taken from the
    report block by block (column lists, not a dict per case), which keeps a
    million-case sweep fast.
    """

    def __init__(self, fmt: str, out, command: str, keys: list[str], batch: bool, extras=()):
        self.fmt, self.out, self.command, self.keys, self.batch = fmt, out, command, keys, batch
        # Data is never respelled for a narrow terminal encoding: JSON escapes what it cannot
        # encode (\u00fc), CSV and plain text go out as UTF-8 bytes.
        wide = encodes_everything(out)
        self.ensure_ascii = not wide
        if not wide and fmt in ("csv", "plain") and hasattr(out, "buffer"):
            self.out = Utf8Bytes(out)
        self.extras = list(extras)
        self.known = set(self.extras)
        self.started = False
        self.started_plain = False
        self.hits: dict[tuple, list] = {}  # (command, kind of warning) → [cases hit, first case, its text]
        self.left_out: dict[str, int] = {}  # CSV: carried columns first seen after the header → first row
        self.cases = 0

    def header(self) -> None:
        if self.fmt == "csv":
            head = (["row"] if self.batch else []) + self.extras + self.keys + ["warnings"] + (["error"] if self.batch else [])
            self.out.write(",".join(_csv_text(k) for k in head) + "\n")

    def write(self, report: Report) -> None:
        if not self.started:
            self.header()
            self.started = True
        if self.fmt == "csv" and len(report.parts) == 1:
            self._write_csv(report)
        else:
            self._write_records(report)

    def _write_records(self, report: Report) -> None:
        """Any report in any format, record by record."""
        command = report.command.name
        lines = []
        for item in _records(report):
            if item[0] == "error":
                lines.append(self._error(command, *item[1:]))
            else:
                lines.append(self._case(command, *item[1:]))
            if len(lines) >= 1024:
                self.out.write("".join(lines))
                lines = []
        self.out.write("".join(lines))

    def count(self, report: Report) -> None:
        """Account for a report shown elsewhere (a table): its warnings, its cases."""
        for item in _records(report):
            if item[0] == "error":
                self.cases += 1
            else:
                self._note(report.command.name, item[5])

    def _write_csv(self, report: Report) -> None:
        """CSV of a one-part report (a sweep, a batch block of one kind of case), column by
        column: each column's cells are spelled at once (a constant column once, a column of
        long runs once per run) and a block of rows is put together by one %-format. The
        text is the one _case writes: repr of each float, an empty cell for NaN/±inf, 0.0
        for −0.0."""
        part = report.parts[0]
        errors = sorted(report.errors, key=lambda e: e[0])
        extras = report.carried
        notes = [input_note(note) for note in report.notes]
        command = report.command.name
        from rotframe.declare import input_keys

        inputs = {key for column in part.variant.inputs for key in input_keys(report.command, column)}
        position = 0
        for start in range(0, part.count, CSV_BLOCK):
            stop = min(start + CSV_BLOCK, part.count)
            orders = (part.positions[start:stop].tolist() if part.positions is not None
                      else range(start, stop))
            if not report.batch:
                self.out.write(self._csv_rows(command, part, start, stop, None, notes, extras, inputs))
                continue
            # a batch: its error records stand between the cases, by row number
            a = start
            while a < stop:
                while position < len(errors) and errors[position][0] < orders[a - start]:
                    number, column, message = errors[position]
                    self.out.write(self._error(command, number, column, message, extras.get(number, {})))
                    position += 1
                b = stop
                if position < len(errors):
                    from bisect import bisect_left

                    b = start + max(bisect_left(orders, errors[position][0], a - start), a - start + 1)
                    b = min(b, stop)
                self.out.write(self._csv_rows(command, part, a, b, orders[a - start:b - start], notes, extras, inputs))
                a = b
        for number, column, message in errors[position:]:
            self.out.write(self._error(command, number, column, message, extras.get(number, {})))

    def _csv_rows(self, command, part, start: int, stop: int, orders, notes, extras, inputs=frozenset()) -> str:
        """The CSV lines of cases start…stop−1 of ``part`` (``orders``: their batch row numbers;
        ``inputs``: the keys of its inputs, whose values a sweep repeats)."""
        n = stop - start
        template, slots = [], []  # each row: the template's %s filled from the slots, row after row

        def slot(values):
            template.append("%s")
            slots.append(values)

        if orders is not None:
            slot(list(orders))
            rows = [extras.get(order, {}) for order in orders] if extras else None
            for name in self.extras:
                slot([_csv_carried(row.get(name, "")) for row in rows] if rows else [""] * n)
            if rows:
                for order, row in zip(orders, rows):
                    if row and not self.known.issuperset(row):
                        for name in row:
                            if name not in self.known:
                                self.left_out.setdefault(name, order)
        for key in self.keys:
            column = part.columns.get(key, _ABSENT)
            constant, values = _csv_column(column, start, stop, key in inputs)
            if values is None:
                template.append(constant.replace("%", "%%"))
            else:
                slot(values)
        warnings = part.warnings(start, stop)
        if notes:
            warnings = [notes + w for w in warnings]
        if any(warnings):
            self._note_block(command, warnings)
            slot([_csv_text("; ".join(w)) if w else "" for w in warnings])
        else:
            self.cases += n
            template.append("")
        line = ",".join(template) + ("," if orders is not None else "") + "\n"
        if not slots:
            return line * n
        width = len(slots)
        flat = [None] * (n * width)
        for j, values in enumerate(slots):
            flat[j::width] = values
        return (line * n) % tuple(flat)

    def _note_block(self, command, warnings) -> None:
        for case in warnings:
            if case:
                self._note(command, case)
            else:
                self.cases += 1

    def _note(self, command, warnings) -> None:
        self.cases += 1
        for message in warnings:
            key = (command, getattr(message, "kind", None) or message)
            entry = self.hits.get(key)
            if entry is None:
                self.hits[key] = [1, self.cases, message]
            else:
                entry[0] += 1

    def _case(self, command, keys, values, row, pure, warnings, extras) -> str:
        self._note(command, warnings)
        if self.fmt == "csv":
            if keys is not self.keys and keys != self.keys:
                record = dict(zip(keys, values))
                values = [record.get(k, _ABSENT) for k in self.keys]
                pure = False
            if extras and not self.known.issuperset(extras):
                for name in extras:
                    if name not in self.known:
                        self.left_out.setdefault(name, row)
            head = (f"{row}," if self.batch else "") + "".join(f"{_csv_carried(extras.get(n, ''))}," for n in self.extras)
            body = ",".join(map(repr, values)) if pure else ",".join(map(_csv_cell, values))
            tail = ("," + _csv_text("; ".join(warnings)) if warnings else ",") + ("," if self.batch else "")
            return head + body + tail + "\n"
        if self.fmt == "json":
            record = {"command": command}
            if self.batch:
                record["row"] = row
            record.update(extras)
            record.update(zip(keys, values))
            record["warnings"] = warnings
            text = _json_object(record, self.ensure_ascii)
            if text is None:  # a value of another kind (a carried object, a non-finite number)
                import json

                text = json.dumps(record, ensure_ascii=self.ensure_ascii, allow_nan=False)
            return text + "\n"
        lines = [f"command\t{command}"] + ([f"row\t{row}"] if self.batch else [])
        lines += [f"{_plain(k)}\t{_plain(v)}" for k, v in extras.items()]
        lines += [f"{k}\t{_plain(v)}" for k, v in zip(keys, values)]
        lines += [f"warning\t{_plain(w)}" for w in warnings]
        return self._plain_block(lines)

    def _error(self, command, row, column, message, extras) -> str:
        self.cases += 1
        where = f"{column}: " if column else ""
        if self.fmt == "json":
            import json

            record = {"command": command, "row": row, **extras, "column": column, "error": message}
            return json.dumps(record, ensure_ascii=self.ensure_ascii) + "\n"
        if self.fmt == "csv":
            cells = [str(row)] + [_csv_carried(extras.get(n, "")) for n in self.extras] + [""] * (len(self.keys) + 1)
            return ",".join(cells + [_csv_text(where + message)]) + "\n"
        lines = [f"command\t{command}", f"row\t{row}"] + [f"{_plain(k)}\t{_plain(v)}" for k, v in extras.items()]
        return self._plain_block(lines + [f"column\t{_plain(column)}", f"error\t{_plain(message)}"])

    def _plain_block(self, lines) -> str:
        text = ("\n" if self.started_plain else "") + "\n".join(lines) + "\n"
        self.started_plain = True
        return text


_ABSENT = None  # a key this case's kind does not have: an empty cell
CSV_BLOCK = 16384  # rows put together at once by Writer._csv_rows
RUNS = 8  # a float column with at most one change of value in RUNS cells is spelled once per run


def _csv_column(column, start: int, stop: int, repeats: bool = False):
    """(text, None) for a column the same in cases start…stop−1, else (None, the cell text or
    float of each case): what _csv_cell gives, a float left for %s to spell (str of a float is
    its repr). ``repeats``: an input's column, whose few distinct values are spelled once each."""
    n = stop - start
    if hasattr(column, "dtype"):  # a NumPy array (NumPy is loaded then)
        if column.dtype.kind != "f":
            return None, [_csv_cell(v) for v in column[start:stop].tolist()]
        import numpy as np

        block = column[start:stop]
        if column.strides == (0,) or n == 1:  # broadcast: one value for every case
            return _csv_cell(_clean(float(block[0]))), None
        block = block + 0.0  # −0.0 becomes 0.0
        changes = np.flatnonzero(block[1:] != block[:-1])
        if changes.size * RUNS < n:  # long runs (an input swept slowly, what depends on it only)
            heads = np.concatenate(([0], changes + 1))
            texts = [_csv_cell(_clean(v)) for v in block[heads].tolist()]
            if len(texts) == 1:
                return texts[0], None
            counts = np.diff(np.concatenate((heads, [n])))
            return None, np.repeat(np.array(texts, dtype=object), counts).tolist()
        if repeats:
            distinct, where = np.unique(block, return_inverse=True)
            if distinct.size * RUNS < n:  # a grid's latitudes: each spelled once per block
                texts = [_csv_cell(_clean(v)) for v in distinct.tolist()]
                return None, np.array(texts, dtype=object)[where.ravel()].tolist()
        values = block.tolist()
        bad = np.flatnonzero(~np.isfinite(block))
        for j in bad.tolist():
            values[j] = ""
        return None, values
    if isinstance(column, list):
        cells = column[start:stop]
        try:
            distinct = set(cells)
        except TypeError:  # an unhashable value
            distinct = None
        if distinct is None or not all(type(v) is str or v is None for v in distinct):
            return None, [_csv_cell(v) for v in cells]  # numbers: 1 == 1.0 == True, 0.0 == −0.0
        spelled = {value: _csv_cell(value) for value in distinct}  # words (a solver's status): few
        if len(spelled) == 1:
            return next(iter(spelled.values())), None
        return None, list(map(spelled.__getitem__, cells))
    return _csv_cell(_clean(column)), None


def _block(part, start: int, stop: int):
    """(keys, rows of Python values, whether every cell is a finite float, warnings) of
    cases start…stop−1: −0.0 made 0.0, NaN/±inf made None."""
    keys = list(part.columns)
    columns, pure = [], True
    n = stop - start
    for key in keys:
        column = part.columns[key]
        if hasattr(column, "dtype") and column.dtype.kind == "f":  # a NumPy array (NumPy is loaded then)
            import numpy as np

            block = column[start:stop] + 0.0
            values = block.tolist()
            bad = np.flatnonzero(~np.isfinite(block))
            if bad.size:
                pure = False
                for j in bad.tolist():
                    values[j] = None
        elif hasattr(column, "dtype"):
            values = column[start:stop].tolist()
            pure = pure and column.dtype.kind == "f"
        elif isinstance(column, list):
            values = column[start:stop]
            pure = False
        else:
            value = _clean(column)
            if type(value) is not float:
                pure = False
            values = [value] * n
        columns.append(values)
    return keys, list(zip(*columns)) if columns else [()] * n, pure, part.warnings(start, stop)


def _records(report: Report):
    """("case", keys, values, row, pure, warnings, extras) and ("error", row, column, message, extras),
    in order."""
    errors = sorted(report.errors, key=lambda e: e[0])
    extras = report.carried
    notes = [input_note(note) for note in report.notes]
    position = 0

    def part_cases(part):
        for start in range(0, part.count, BLOCK):
            stop = min(start + BLOCK, part.count)
            keys, rows, pure, warnings = _block(part, start, stop)
            for j, values in enumerate(rows):
                i = start + j
                order = int(part.positions[i]) if part.positions is not None else i
                yield order, keys, values, pure, (notes + warnings[j]) if notes else warnings[j]

    if len(report.parts) == 1:
        stream = part_cases(report.parts[0])
    else:
        import heapq

        stream = heapq.merge(*(part_cases(p) for p in report.parts), key=lambda item: item[0])
    for order, keys, values, pure, warnings in stream:
        if report.batch:
            while position < len(errors) and errors[position][0] < order:
                number, column, message = errors[position]
                yield "error", number, column, message, extras.get(number, {})
                position += 1
            yield "case", keys, values, order, pure, warnings, extras.get(order, {})
        else:
            yield "case", keys, values, None, pure, warnings, {}
    for number, column, message in errors[position:]:
        yield "error", number, column, message, extras.get(number, {})


def _json_object(record: dict, ensure_ascii: bool) -> str | None:
    """``json.dumps(record, ensure_ascii=…)`` for a record of strings, finite floats, ints,
    booleans, None and lists of strings, spelled by the json module's own C encoders without
    importing the json package (its import compiles its parser's regular expressions: a
    one-liner's --json paid for a decoder it never used: 2.3 ms of `python -X importtime`);
    None for anything else, and where CPython's private ``_json`` is missing (the caller then
    uses json.dumps). The one use of a private module in rotframe."""
    try:
        from _json import encode_basestring, encode_basestring_ascii
    except ImportError:
        return None

    quote = encode_basestring_ascii if ensure_ascii else encode_basestring
    parts = []
    for key, value in record.items():
        if type(key) is not str:
            return None
        kind = type(value)
        if kind is float:
            if value != value or value in (math.inf, -math.inf):
                return None
            text = float.__repr__(value)
        elif value is None:
            text = "null"
        elif value is True or value is False:
            text = _bool_text(value)
        elif kind is int:
            text = int.__repr__(value)
        elif isinstance(value, str):
            text = quote(value)
        elif kind is list and all(isinstance(item, str) for item in value):
            text = "[" + ", ".join(map(quote, value)) + "]"
        else:
            return None
        parts.append(quote(key) + ": " + text)
    return "{" + ", ".join(parts) + "}"


def _bool_text(value) -> str:
    """A flag's value in every machine format: JSON's spelling (which --input reads back)."""
    return "true" if value else "false"


def _plain(value) -> str:
    r"""A --plain value: a line of its own, so a backslash, TAB, CR or LF in it is escaped (\\ \t \r \n)."""
    if value is None:
        return ""
    if type(value) is float:
        return repr(value)
    if type(value) is bool:
        return _bool_text(value)
    text = str(value)
    if "\\" in text or "\t" in text or "\n" in text or "\r" in text:
        text = text.replace("\\", "\\\\").replace("\t", "\\t").replace("\n", "\\n").replace("\r", "\\r")
    return text


def _csv_cell(value) -> str:
    if value is None:
        return ""
    if type(value) is bool:
        return _bool_text(value)
    return repr(value) if type(value) is float else _csv_text(value)


_FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def _csv_carried(value) -> str:
    """A carried-through cell (from the user's file) for CSV: text that a spreadsheet would
    run as a formula (=cmd|..., +, -, @, a TAB or CR first) gets a leading ' (OWASP's
    CSV-injection rule; spreadsheets show the text without it); a number stays a number."""
    if isinstance(value, str) and value.startswith(_FORMULA_STARTS) and not _is_number(value):
        value = "'" + value
    return _csv_text(value)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return text.strip() == text and len(text) <= 50


def _csv_text(value) -> str:
    text = "" if value is None else repr(value) if type(value) is float else str(value)
    if any(ch in text for ch in ',"\n\r'):
        text = '"' + text.replace('"', '""') + '"'
    return text


def warn_summary(writer: Writer, err) -> None:
    """One stderr line per check that warned: how many cases, quoting the first of them
    (each case's own numbers are in its JSON/CSV record)."""
    for (command, _kind), (count, first, message) in writer.hits.items():
        scope = (f" (in {count} of {writer.cases} cases; the numbers are the first's, case {first})"
                 if writer.cases > 1 and getattr(message, "per_case", True) else "")
        err.write(for_stream(f"rotframe {command}: warning: {message}{scope}\n", err))
    for name, row in writer.left_out.items():
        err.write(for_stream(f"rotframe {writer.command}: note: column {name!r} first appears in row {row}, after "
                             "the CSV header was written: it is not in the CSV (--json keeps every record's own "
                             "columns)\n", err))


def for_stream(text: str, stream) -> str:
    return text if text.isascii() or supports_unicode(stream) else to_ascii(text)


# ── tables for people ───────────────────────────────────────────────────────


def console_width(out) -> int:
    """COLUMNS if it is a sensible number, else the terminal's width, else PIPE_WIDTH."""
    text = os.environ.get("COLUMNS", "")
    if text.strip().isdigit() and int(text) > 0:
        from rotframe.limits import MAX_COLUMNS

        return min(max(int(text), MIN_WIDTH), MAX_COLUMNS)
    if hasattr(out, "isatty") and out.isatty():
        try:
            return max(os.get_terminal_size(out.fileno()).columns, MIN_WIDTH)
        except (OSError, ValueError):
            pass
    return PIPE_WIDTH


def console(out, width: int | None = None):
    from rich.console import Console

    return Console(file=out, highlight=False, soft_wrap=False, width=width or console_width(out),
                   no_color=bool(os.environ.get("NO_COLOR")) or None, emoji=False, markup=False)


def write_table(report: Report, out, digits: int) -> None:
    """The people's view of ``report`` on ``out``: at its width, in what its encoding can show."""
    from rotframe import tables

    unicode = supports_unicode(out)
    con = console(out)
    # A pipe or a file: no style is written, so a table (or block of rows) whose every cell fits
    # goes out as the text Rich would draw (Rich boxes it in ASCII itself on a non-UTF-8 stream).
    plain = con.color_system is None and not (unicode and con.options.ascii_only)
    for piece in tables.rich_parts(report, digits, con.width, spell=None if unicode else to_ascii):
        text = getattr(piece, "rotframe_text", None) if plain else None
        if text is not None:
            out.write(text)
        else:
            con.print(piece)  # piece by piece: a long table reaches a pipe (or a full disk) as it is drawn
