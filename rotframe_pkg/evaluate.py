"""Run a command's declaration: texts (or Python values) → SI → core → report.

    values = parse(command, {"height": "100ft", "lat": "45N"})    # checked SI values
    report = evaluate(command, values)                            # every case, computed

A sweep (a list for some option) is expanded into every combination, first
option slowest, and computed in one vectorized core call per variant. The
``--input`` batch (:mod:`rotframe.cli.batch`) builds the same values row by row
and calls :func:`compute_group` on blocks of rows.
"""

from __future__ import annotations

import math
from collections import namedtuple

from .declare import FLAG, Command, Input, Variant, Vector, input_keys
from .errors import InputError
from .limits import MAX_CASES



class Values:
    """Parsed options of one invocation (or one batch row): ``values[name]`` is a
    float, a list (a sweep), a tuple (a vector) or None (not given); ``given``
    are the names given by the user (not defaults); ``notes`` are parser remarks."""

    __slots__ = ("values", "given", "notes")

    def __init__(self, values: dict, given: set, notes: list):
        self.values, self.given, self.notes = values, given, notes


def parse(command: Command, texts: dict[str, object], python: bool = False) -> Values:
    """Each option's text (or, with ``python``, Python value) parsed and range-checked.

    A name missing from ``texts`` (or None) takes the option's default, if it
    has one. Errors name the option (``--height: …``).
    """
    values, given, notes = {}, set(), []
    for option in command.options:
        raw = texts.get(option.name)
        if raw is not None:
            given.add(option.name)
        elif option.default is None:
            values[option.name] = None
            continue
        else:
            raw = option.default
        value = option.from_python(raw) if python else option.parse(raw)
        values[option.name] = value
        notes += getattr(value, "notes", ())
    command.validate(given)
    return Values(values, given, notes)


def swept_names(command: Command, values: Values) -> list[str]:
    return [o.name for o in command.options if isinstance(values.values.get(o.name), list)]


def expand(command: Command, values: Values):
    """(value per option — floats, or flat NumPy arrays when something is swept —,
    number of cases, swept option names)."""
    swept = swept_names(command, values)
    if not swept:
        return dict(values.values), 1, []
    import numpy as np

    count = math.prod(len(values.values[name]) for name in swept)
    if count > MAX_CASES:
        raise InputError("--" + swept[0], f"the swept options make {count} cases; at most {MAX_CASES} are allowed")
    grids = np.meshgrid(*(np.asarray(values.values[name], dtype=float) for name in swept), indexing="ij")
    out = {}
    for name, value in values.values.items():
        if name in swept:
            out[name] = grids[swept.index(name)].ravel()
        elif value is None or isinstance(value, tuple):
            out[name] = value
        else:
            out[name] = np.full(count, value, dtype=float)
    return out, count, swept


class Columns:
    """Attribute access to a part's columns, for checks and figures: ``c.omega_t``."""

    __slots__ = ("_columns",)

    def __init__(self, columns: dict):
        object.__setattr__(self, "_columns", columns)

    def __getattr__(self, key):
        try:
            return self._columns[key]
        except KeyError:
            raise AttributeError(f"no column {key!r}") from None


class Warned(str):
    """A warning's text that knows what made it (``kind``: its check's message template),
    so a sweep's summary counts together the cases of one check whatever numbers they
    quote; ``per_case`` is False for a remark on the input (a note), true of every case."""

    kind: object = None
    per_case: bool = True


def _warned(text: str, kind, per_case: bool = True) -> Warned:
    warned = Warned(text)
    warned.kind, warned.per_case = kind, per_case
    return warned


def input_note(text: str) -> Warned:
    """A note on how the input was read, carried by every case's record."""
    return _warned(text, text, per_case=False)


class Part:
    """The cases of one variant: ``columns`` maps each key to a float (one case)
    or an array/list (one value per case); ``positions`` says where each case
    stands in the whole (case index, or for a batch its row number); ``hits``,
    computed here once per check over all the cases (vectorized), which cases
    each check warns about (a boolean array, one byte a case, or True for all)."""

    __slots__ = ("variant", "columns", "count", "positions", "hits")

    def __init__(self, variant: Variant, columns: dict, count: int, positions=None):
        self.variant, self.columns, self.count, self.positions = variant, columns, count, positions
        self.hits = self._hits()

    def _hits(self) -> list:
        """(check, the cases it warns about: True for all, or a boolean array), for the
        checks that warn about any case."""
        view = Columns(self.columns)
        out = []
        for check in self.variant.checks:
            when = check.when(view)
            if hasattr(when, "__len__"):
                import numpy as np

                hit = np.asarray(when, dtype=bool)
                if hit.any():
                    out.append((check, hit))
            elif bool(when) and self.count:
                out.append((check, True))
        return out

    def value(self, key: str, i: int):
        column = self.columns[key]
        if column is None or isinstance(column, (str, float, int, bool)):
            return column
        item = column[i]
        return item.item() if hasattr(item, "item") else item

    def record(self, i: int) -> dict:
        return {key: self.value(key, i) for key in self.columns}

    def warnings(self, start: int = 0, stop: int | None = None) -> list[list[str]]:
        """The warning texts of cases start…stop−1, one list per case."""
        stop = self.count if stop is None else stop
        out = [[] for _ in range(stop - start)]
        for check, hit in self.hits:
            if hit is True:
                hits = range(stop - start)
            else:
                import numpy as np

                hits = np.flatnonzero(hit[start:stop]).tolist()
            if not hits:
                continue
            # the keys its message quotes (not the whole case: a long sweep can warn in every case)
            from string import Formatter

            names = {field.split(".")[0].split("[")[0] for _text, field, _spec, _conv in
                     Formatter().parse(check.message) if field} - {"value"}
            for j in hits:
                value = self.value(check.key, start + j) if check.key else None
                quoted = {name: self.value(name, start + j) for name in names if name in self.columns}
                out[j].append(_warned(check.message.format(value=value, **quoted), check.message))
        return out


class RowError(namedtuple("RowError", ["row", "column", "message"])):
    """A batch row that was not computed: its row number, the column at fault (None:
    the row as a whole) and the message."""

    __slots__ = ()


class Report:
    """A command's whole result: its computed cases (parts, one per variant present,
    each with its warnings), in order, and everything written beside them.

    ``swept`` names the swept options; ``notes`` are remarks on the input that
    apply to every case; ``errors`` (batches) are :class:`RowError` (row, column,
    message); ``carried`` (batches) maps a row number to the cells carried through
    from the input file (name → value), ``carried_names`` lists those columns in
    the order they were first seen.
    """

    def __init__(self, command: Command, parts: list[Part], count: int, swept=(), notes=(), errors=(),
                 batch: bool = False, title: str | None = None, carried: dict | None = None, carried_names=()):
        self.command, self.parts, self.count = command, parts, count
        self.swept, self.notes = list(swept), list(notes)
        self.errors = [e if isinstance(e, RowError) else RowError(*e) for e in errors]
        self.batch, self.title = batch, title
        self.carried = dict(carried or {})
        self.carried_names = list(carried_names)

    @classmethod
    def merged(cls, command: Command, reports: list) -> "Report":
        """One batch report of several blocks (for a table or a picture)."""
        parts, errors, carried, names = [], [], {}, []
        for report in reports:
            parts += report.parts
            errors += report.errors
            carried.update(report.carried)
            names += [n for n in report.carried_names if n not in names]
        return cls(command, parts, sum(p.count for p in parts), errors=errors, batch=True, carried=carried,
                   carried_names=names)

    @property
    def single(self) -> bool:
        """One case, not a sweep and not a batch: the table shows it in full."""
        return self.count == 1 and not self.swept and not self.batch and len(self.parts) == 1

    def keys(self) -> list[str]:
        variants = self.command.variants if self.batch else [p.variant for p in self.parts]
        return self.command.keys(_ordered(self.command, variants))

    def cases(self):
        """(part, index) for every case, in order."""
        if len(self.parts) == 1:
            part = self.parts[0]
            yield from ((part, i) for i in range(part.count))
            return
        import heapq

        def stream(n, part):
            for i in range(part.count):
                yield (int(part.positions[i]) if part.positions is not None else i), n, i

        for _position, n, i in heapq.merge(*(stream(n, part) for n, part in enumerate(self.parts))):
            yield self.parts[n], i


def _ordered(command: Command, variants) -> list[Variant]:
    present = set(map(id, variants))
    return [v for v in command.variants if id(v) in present]


def evaluate(command: Command, values: Values, title: str | None = None) -> Report:
    """Every case of an invocation: sweeps expanded, each variant computed once."""
    expanded, count, swept = expand(command, values)
    choice = command.select(values.given, expanded)
    parts = []
    if isinstance(choice, int):
        parts.append(compute_group(command, command.variants[choice], expanded, values.given, count))
        count = parts[0].count
    else:
        import numpy as np

        for index, variant in enumerate(command.variants):
            mask = np.asarray(choice) == index
            n = int(mask.sum())
            if n:
                subset = {name: (v[mask] if hasattr(v, "shape") and v.shape == mask.shape else v)
                          for name, v in expanded.items()}
                parts.append(compute_group(command, variant, subset, values.given, n,
                                           positions=np.flatnonzero(mask)))
    return Report(command, parts, count, swept, values.notes, title=title)


def require_given(command: Command, variant: Variant, values: dict) -> None:
    for name in variant.requires:
        if values.get(name) is None:
            option = command.option(name)
            raise InputError(option.flag, f"missing: give {option.missing or option.flag}")


def compute_group(command: Command, variant: Variant, values: dict, given: set, count: int,
                  positions=None) -> Part:
    """One vectorized core call for cases of one variant; the result's columns.

    Core errors (:class:`rotframe.core.InvalidInput`) become InputErrors naming
    the options involved (``index`` of the first bad case is kept on it).
    """
    from rotframe.core import InvalidInput

    require_given(command, variant, values)
    arguments = {}
    for column in variant.inputs:
        option = command.option(column.name)
        arguments[option.core] = values.get(column.name)
    try:
        result = variant.compute(**arguments)
    except InvalidInput as error:
        raise core_error(command, error) from None
    if variant.listing:
        count = len(next(iter(result.values())))
    return Part(variant, _columns(command, variant, result, arguments, count), count, positions)


def core_error(command: Command, error) -> InputError:
    """An InputError naming the options behind the core's parameters (never parsing its text)."""
    flags = []
    for parameter in error.parameters:
        option = command.option_for_core(parameter)
        flags.append(option.flag if option else parameter)
    value = error.value if isinstance(error.value, tuple) else (error.value,)
    shown = [f"{v:g}" if isinstance(v, float) else str(v) for v in value]
    message = f"{shown[0]} is not accepted: must be {error.accepted}"
    if len(flags) > 1:
        pairs = ", ".join(f"{flag} {v}" for flag, v in zip(flags, shown))
        message = f"together they must be {error.accepted}; got {pairs}"
    wrapped = InputError(", ".join(flags), message)
    wrapped.index = error.index
    return wrapped


def _columns(command: Command, variant: Variant, result, arguments: dict, count: int) -> dict:
    fields = result._asdict() if hasattr(result, "_asdict") else dict(result)
    columns = {}
    for column in variant.columns:
        if isinstance(column, Input):
            option = command.option(column.name)
            keys = input_keys(command, column)
            value = fields.get(keys[0], arguments.get(option.core)) if len(keys) == 1 else arguments.get(option.core)
            if isinstance(option.kind, Vector):
                for key, component in zip(keys, value):
                    columns[key] = _broadcast(component, count)
            elif option.kind is FLAG:
                columns[keys[0]] = _flag_values(_broadcast(value, count))
            else:
                columns[keys[0]] = _broadcast(value, count)
            continue
        value = fields[column.source]
        if column.convert is not None:
            value = column.convert(value) if count == 1 and not hasattr(value, "__len__") else \
                _converted(column.convert, value)
        columns[column.key] = _broadcast(value, count)
    return columns


def _converted(convert, value) -> list:
    """``convert`` of every value, called once per distinct value of an array (a status code
    per case: 10⁶ calls took seconds)."""
    if getattr(value, "ndim", None) == 1 and value.dtype.kind in "iubf" and len(value) > 64:
        import numpy as np

        distinct, where = np.unique(value, return_inverse=True)
        words = np.empty(len(distinct), dtype=object)
        words[:] = [convert(v) for v in distinct.tolist()]
        return words[where.ravel()].tolist()
    return [convert(v) for v in (value.tolist() if hasattr(value, "tolist") else value)]


def _flag_values(value):
    """A flag's value as given, True or False (a bool array for a batch's rows): JSON's true
    and false, CSV's and --plain's true and false, which --input reads back; not the 1.0 or
    None (absent) it rides as through the readers and the core."""
    if hasattr(value, "dtype"):
        return value > 0  # NaN (a row without it): False
    return value is not None and value == value and bool(value)


def _broadcast(value, count: int):
    """A single value stays a float for one case; for many, a full-length array."""
    if count == 1 or value is None or isinstance(value, list):
        if hasattr(value, "shape") and getattr(value, "shape", ()) in ((1,), ()):
            return value.item() if hasattr(value, "item") else value
        return value
    if hasattr(value, "shape") and value.shape == (count,):
        return value
    import numpy as np

    return np.broadcast_to(np.asarray(value, dtype=float), (count,))
