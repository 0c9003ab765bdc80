"""Reading what users type: latitudes, quantities with units, compass points,
sweeps and vectors. Every function raises :class:`InputError` naming the
option and what it accepts; nothing typed is ever evaluated as code.

Linear work, bounded input
    Every reader is a hand-written scanner over :class:`_Scanner`, a cursor
    that only moves forward (a look-ahead of at most two characters), so the
    work is linear in the length of the text; no regular expression with
    nested quantifiers sees user text. Texts are also bounded before any
    scanning: one value at most ``MAX_VALUE_LENGTH`` characters, a whole
    option (a sweep list) at most ``MAX_TEXT_LENGTH``, a unit at most
    ``MAX_UNIT_FACTORS`` names.

Units
    A unit expression (``km/h``, ``ft/s^2``, ``m/s²``) is tokenized here into
    single names with small integer powers; each name is resolved to a
    Decimal factor and a dimension, and the factors are multiplied here, in
    Decimal arithmetic (``100ft`` is exactly 30.48 m). pint's expression
    parser never sees user text.

    The names come from pint reading ``units.txt`` (a trimmed definitions
    file next to this module). What pint answers for the names people type
    is stored in ``units_table.txt`` (generated from ``units.txt`` by pint:
    ``python -m rotframe.parsing --write-unit-table``; a test keeps it in
    step), so a one-liner with ``100ft`` does not pay pint's import (about
    0.1 s). Any other name that pint could read from ``units.txt`` (``kft``,
    ``Mm``) is asked of pint itself, loaded without its NumPy integration.
"""

from __future__ import annotations

import math
import os

from .errors import InputError
from .formats import COMPASS_16

from .limits import MAX_CASES  # noqa: F401 (re-exported: readers bound their work by it)

# One value: the longest sensible one is a latitude with decimal seconds or a full
# float repr with a compound unit ("-1.2345678901234567e-300 kilometer / hour" is 42
# characters); 200 leaves room while every reader's work stays tiny.
MAX_VALUE_LENGTH = 200
# A whole option, e.g. a sweep list: 10 000 values of up to five digits
# ("$(seq -s, 10000)" is 48 894 characters) fit; Linux caps one argument at 128 KiB.
# Reading the longest allowed list takes well under a second.
MAX_TEXT_LENGTH = 65_536
# Unit names in one expression (kg*m/s^2 has three) and the length of one name
# (the longest in units.txt, with a prefix and a plural, is 27).
MAX_UNIT_FACTORS = 8
MAX_NAME_LENGTH = 40

_HERE = os.path.dirname(os.path.abspath(__file__))
DEFINITIONS_FILE = os.path.join(_HERE, "units.txt")
TABLE_FILE = os.path.join(_HERE, "units_table.txt")


class Kind:
    """A physical quantity an option takes: the unit a bare number is in, and examples."""

    __slots__ = ("unit", "examples")

    def __init__(self, unit: str, examples: str):
        self.unit, self.examples = unit, examples


LENGTH = Kind("meter", "a length in m or with a unit, e.g. 100, 100ft, 0.3 km")
SPEED = Kind("meter / second", "a speed in m/s or with a unit, e.g. 100, 300km/h, 200mph")
TIME = Kind("second", "a time in s or with a unit, e.g. 3600, 24h, 90min")
ACCELERATION = Kind("meter / second ** 2", "an acceleration in m/s², e.g. 9.81, 32.2ft/s^2")
ANGULAR_VELOCITY = Kind("radian / second", "an angular velocity in rad/s, e.g. 7.292115e-5, 15deg/h")
MASS = Kind("kilogram", "a mass in kg or with a unit, e.g. 2, 500g, 3lb")
ANGLE = Kind("degree", "an angle in degrees, e.g. 45, 0.5rad")

LATITUDE_FORMATS = "a latitude from 90S to 90N, e.g. 45, -33.87, 45N, 33.87S, N45, 48°51'24\"N, 48d51m24sN, '48 51 24 N'"
AZIMUTH_FORMATS = ("degrees clockwise from north, 0 to 360 (e.g. 90, 45deg, 1.5rad) or a compass point "
                   "(N, NNE, NE, ENE, E, …, NNW)")
UNIT_SYNTAX = "a unit is names joined by * or / with powers up to 9, e.g. ft, km/h, ft/s^2, m/s²"

COMPASS_POINTS = {name: 22.5 * i for i, name in enumerate(COMPASS_16)}


class Sweep(list):
    """The values of a swept option (a list or a grid), in order.

    ``notes`` are remarks on how the text was read (a possible decimal comma,
    a grid that looks like degrees:minutes:seconds), for the command line to
    print as warnings.
    """

    def __init__(self, values=(), notes=()):
        super().__init__(values)
        self.notes = list(notes)


def _show(text: str, limit: int = 40) -> str:
    """The text quoted for a one-line message: escapes control characters and
    lone surrogates, and cuts long texts."""
    if len(text) <= limit:
        return repr(text)
    return f"{text[:limit]!r}... ({len(text)} characters)"


def _check_length(text, option: str, limit: int, expected: str) -> None:
    if not isinstance(text, str):
        raise InputError(option, f"expected text, not {type(text).__name__}; expected {expected}")
    if len(text) > limit:
        raise InputError(option, f"{len(text)} characters is too long (at most {limit}); expected {expected}")


# ── the scanner ─────────────────────────────────────────────────────────────

_DIGITS = "0123456789"
_SIGNS = "+-\u2212"
_SUPERSCRIPTS = {"⁰": 0, "¹": 1, "²": 2, "³": 3, "⁴": 4, "⁵": 5, "⁶": 6, "⁷": 7, "⁸": 8, "⁹": 9}


class _Scanner:
    """A cursor over one text that only moves forward.

    Every method looks at each character it consumes once, plus one more, and
    adds that to :attr:`steps` (a running total the tests use to check that
    the work grows linearly with the text).
    """

    __slots__ = ("text", "pos", "end")
    steps = 0

    def __init__(self, text: str):
        self.text, self.pos, self.end = text, 0, len(text)

    def at_end(self) -> bool:
        return self.pos >= self.end

    def peek(self, ahead: int = 0) -> str:
        _Scanner.steps += 1
        i = self.pos + ahead
        return self.text[i] if i < self.end else ""

    def advance(self) -> str:
        _Scanner.steps += 1
        char = self.text[self.pos]
        self.pos += 1
        return char

    def take(self, *options: str) -> str:
        """The first of ``options`` the text continues with (consumed), else ''."""
        _Scanner.steps += len(options)
        for option in options:
            if self.text.startswith(option, self.pos):
                self.pos += len(option)
                return option
        return ""

    def peek_in(self, chars: str, ahead: int = 0) -> bool:
        char = self.peek(ahead)
        return bool(char) and char in chars

    def take_char(self, chars: str) -> str:
        if self.peek_in(chars):
            self.pos += 1
            return self.text[self.pos - 1]
        return ""

    def spaces(self) -> None:
        text, pos, end = self.text, self.pos, self.end
        while pos < end and text[pos].isspace():
            pos += 1
        _Scanner.steps += pos - self.pos + 1
        self.pos = pos

    def digits(self) -> str:
        text, start, end = self.text, self.pos, self.end
        pos = start
        while pos < end and text[pos] in _DIGITS:
            pos += 1
        _Scanner.steps += pos - start + 1
        self.pos = pos
        return text[start:pos]

    def rest(self) -> str:
        _Scanner.steps += self.end - self.pos
        return self.text[self.pos:]

    def decimal(self) -> str | None:
        """Digits with an optional fraction (``48``, ``51.4``, ``.5``), or None (nothing consumed)."""
        start = self.pos
        whole = self.digits()
        fraction = ""
        if self.peek() == "." and (whole or self.peek_in(_DIGITS, 1)):
            self.pos += 1
            fraction = self.digits()
        if not whole and not fraction:
            self.pos = start
            return None
        return self.text[start:self.pos]

    def number(self) -> str | None:
        """A number as programs write it: [sign] decimal [e [sign] digits].

        Returns its text in Python's spelling (the minus sign − becomes -), or
        None with nothing consumed. An ``e`` not followed by digits is left
        for what follows (``2em`` is 2 em).
        """
        start = self.pos
        self.take_char(_SIGNS)
        if self.decimal() is None:
            self.pos = start
            return None
        mark = self.pos
        if self.take_char("eE"):
            self.take_char(_SIGNS)
            if not self.digits():
                self.pos = mark
        # in Python's spelling: the minus sign − becomes -, in front and in the exponent (1e−5)
        return self.text[start:self.pos].replace("\u2212", "-")

    def name(self) -> str:
        """A unit name: a letter or °, then letters, ASCII digits and underscores."""
        text, start, end = self.text, self.pos, self.end
        if start >= end or not (text[start].isalpha() or text[start] == "°"):
            _Scanner.steps += 1
            return ""
        pos = start + 1
        while pos < end and (text[pos].isalpha() or text[pos] in _DIGITS or text[pos] == "_"):
            pos += 1
        _Scanner.steps += pos - start + 1
        self.pos = pos
        return text[start:pos]


# ── units ───────────────────────────────────────────────────────────────────


def _unit_terms(scanner: _Scanner, fail) -> list:
    """[(name, power), …] of a unit expression, read left to right like pint
    (a/b*c is (a/b)·c); ``fail(reason)`` raises."""
    terms = []
    if scanner.peek() == "1":  # "1/s", and the kinds' own "1 / meter"
        scanner.advance()
        scanner.spaces()
        if scanner.peek() != "/":
            fail(UNIT_SYNTAX)
    else:
        terms.append(_unit_term(scanner, fail, 1))
    while True:
        scanner.spaces()
        if scanner.at_end():
            return terms
        op = scanner.peek()
        if op == "/":
            sign = -1
        elif op in ("*", "·", "⋅", "×"):
            sign = 1
        else:
            fail(UNIT_SYNTAX)
        scanner.advance()
        scanner.spaces()
        terms.append(_unit_term(scanner, fail, sign))
        if len(terms) > MAX_UNIT_FACTORS:
            fail(f"at most {MAX_UNIT_FACTORS} unit names in one unit")


def _unit_term(scanner: _Scanner, fail, sign: int):
    name = scanner.name()
    if not name:
        fail(UNIT_SYNTAX)
    if len(name) > MAX_NAME_LENGTH:
        fail(f"a unit name has at most {MAX_NAME_LENGTH} characters")
    scanner.spaces()
    power = 1
    if scanner.take("^", "**"):
        scanner.spaces()
        negative = scanner.take_char(_SIGNS) in ("-", "\u2212")
        digit = scanner.take_char(_DIGITS)
        if not digit or scanner.peek_in(_DIGITS):
            fail(f"powers are single digits; {UNIT_SYNTAX}")
        power = -int(digit) if negative else int(digit)
    else:
        negative = bool(scanner.take("⁻"))
        char = scanner.peek()
        if char in _SUPERSCRIPTS:
            scanner.advance()
            if scanner.peek() in _SUPERSCRIPTS:
                fail(f"powers are single digits; {UNIT_SYNTAX}")
            power = -_SUPERSCRIPTS[char] if negative else _SUPERSCRIPTS[char]
        elif negative:
            fail(UNIT_SYNTAX)
    return name, sign * power


_table = None  # name -> (factor text, dimension text) from units_table.txt, or {} if it is stale
_table_prefixes = _table_names = None  # what pint could read, for names not in the table
_resolved = {}  # name -> (Decimal factor, {dimension: power}) or None (unknown)
_NAME_ALIASES = {"°": "degree", "º": "degree"}  # pint's string preprocessor reads ° as degree


def _crc(path: str) -> str:
    import zlib

    with open(path, "rb") as handle:
        data = handle.read()
    return f"{zlib.crc32(data):08x}-{len(data)}"


def _load_table():
    global _table, _table_prefixes, _table_names
    table, prefixes, names = {}, None, None
    try:
        with open(TABLE_FILE, encoding="utf-8") as handle:
            lines = handle.read().splitlines()
        fresh = False
        for line in lines:
            if line.startswith("@source "):
                fresh = line.split()[1] == _crc(DEFINITIONS_FILE)
            elif line.startswith("@prefixes "):
                prefixes = line.split()[1:]
            elif line.startswith("@names "):
                names = frozenset(line.split()[1:])
            elif line and not line.startswith("#"):
                name, factor, dimension = line.split("\t")
                table[name] = (factor, dimension)
        if not fresh or prefixes is None or names is None:
            table, prefixes, names = {}, None, None  # edited units.txt: ask pint for every name
    except (OSError, ValueError):  # missing or damaged: pint reads every name
        table, prefixes, names = {}, None, None
    _table, _table_prefixes, _table_names = table, prefixes, names


def _pint_could_read(name: str) -> bool:
    """Whether pint, reading units.txt, could know ``name``: a prefix, a unit and
    perhaps a plural s (pint's own rule), checked without loading pint."""
    if _table_names is None:
        return True  # no usable table: pint decides
    names = _table_names
    for prefix in ("", *_table_prefixes):
        if name.startswith(prefix):
            rest = name[len(prefix):]
            if rest in names or (rest.endswith("s") and len(rest) > 2 and rest[:-1] in names):
                return True
    return False


def _resolve(name: str):
    """(Decimal factor to pint's root units, {dimension: power}) for one unit name, or None."""
    name = _NAME_ALIASES.get(name, name)
    try:
        return _resolved[name]
    except KeyError:
        pass
    if _table is None:
        _load_table()
    import decimal

    entry = _table.get(name)
    if entry is not None:
        factor, dimension = entry
        dims = {}
        for item in dimension.split(","):
            if item:
                key, power = item.split("=")
                dims[key] = int(power)
        result = (decimal.Decimal(factor), dims)
    elif _pint_could_read(name):
        result = _pint_resolve(name)
    else:
        result = None
    _resolved[name] = result
    return result


def _pint_resolve(name: str, ureg=None):
    """pint's reading of one unit name (no expression parser involved), or None."""
    import decimal

    ureg = ureg or unit_registry()
    try:
        canonical = ureg.get_name(name)
        if not canonical:
            return None
        container = ureg.UnitsContainer({canonical: 1})
        factor, _ = ureg.get_root_units(container)
        dims = {key: int(power) for key, power in ureg.get_dimensionality(container).items()}
        return decimal.Decimal(factor), dims
    except Exception:  # pint's errors for a name it does not know (UndefinedUnitError, …): unknown
        return None


_registry = None


def unit_registry():
    """pint's registry for rotframe's units (units.txt), created once, with Decimal numbers.

    Only used for unit names that are not in units_table.txt. pint only ever
    sees single names here, so it is imported without its NumPy/SciPy
    integration (which would triple the cost of a one-liner with a unit).
    """
    global _registry
    if _registry is None:
        import decimal

        pint = _import_pint_without_arrays()
        _registry = pint.UnitRegistry(DEFINITIONS_FILE, non_int_type=decimal.Decimal, cache_folder=None)
    return _registry


def _import_pint_without_arrays():
    import sys

    if "pint" in sys.modules:
        return sys.modules["pint"]
    blocked = [name for name in ("numpy", "scipy") if name not in sys.modules]
    for name in blocked:
        sys.modules[name] = None  # makes `import numpy` inside pint fail: pint then runs without it
    try:
        import pint
    finally:
        for name in blocked:
            del sys.modules[name]
    return pint


_CONTEXT = None


def _context():
    """Decimal arithmetic with 50 digits: products of a typed number and a few
    28-digit factors stay exact or within 1e-45 before rounding to a float."""
    global _CONTEXT
    if _CONTEXT is None:
        import decimal

        _CONTEXT = decimal.Context(prec=50, Emax=999_999, Emin=-999_999)
    return _CONTEXT


_DIMENSION_WORDS = {
    (("[length]", 1),): "a length",
    (("[time]", 1),): "a time",
    (("[mass]", 1),): "a mass",
    (("[length]", 1), ("[time]", -1)): "a speed",
    (("[length]", 1), ("[time]", -2)): "an acceleration",
    (("[time]", -1),): "a rate (per time)",
    (): "an angle or a pure number",
}


def _dimension_words(dims: dict) -> str:
    key = tuple(sorted((k, v) for k, v in dims.items() if v))
    return _DIMENSION_WORDS.get(key) or " ".join(f"{k}^{v}" for k, v in key)


def _unit_ratio(unit_text: str, option: str, text: str, kind: Kind, expected: str):
    """The Decimal factor from ``unit_text`` to ``kind.unit``; InputError if
    unknown, malformed or of the wrong dimension."""

    def fail(reason):
        raise InputError(option, f"cannot read {_show(text)}: {reason}; expected {expected}")

    scanner = _Scanner(unit_text)
    terms = _unit_terms(scanner, fail)
    factor, dims = _combine(terms, option, text, expected)
    kind_factor, kind_dims = _kind_units(kind)
    if dims != kind_dims:
        raise InputError(option, f"{_show(text)} has the wrong dimension ({_dimension_words(dims)}); "
                                 f"expected {expected}")
    try:
        return _context().divide(factor, kind_factor)
    except ArithmeticError:
        raise InputError(option, f"{_show(text)} is not a finite number; expected {expected}") from None


def _combine(terms, option, text, expected):
    import decimal

    context = _context()
    factor, dims = decimal.Decimal(1), {}
    for name, power in terms:
        resolved = _resolve(name)
        if resolved is None:
            hint = ""
            if name[-1] in _DIGITS and name[-2] not in _DIGITS:  # "m2": a power written without ^
                hint = f" (write powers as {name[:-1]}^{name[-1]})"
            raise InputError(option, f"unknown unit {name!r} in {_show(text)}{hint}; expected {expected}")
        unit_factor, unit_dims = resolved
        try:
            factor = context.multiply(factor, context.power(unit_factor, power))
        except ArithmeticError:
            raise InputError(option, f"{_show(text)} is not a finite number; expected {expected}") from None
        for key, value in unit_dims.items():
            dims[key] = dims.get(key, 0) + value * power
    return factor, {k: v for k, v in dims.items() if v}


_kinds = {}


def _kind_units(kind: Kind):
    """(Decimal factor, dimensions) of a kind's own unit (e.g. 'meter / second ** 2')."""
    try:
        return _kinds[kind.unit]
    except KeyError:
        pass

    def fail(reason):
        raise ValueError(f"rotframe: the unit {kind.unit!r} of a Kind cannot be read: {reason}")

    result = _combine(_unit_terms(_Scanner(kind.unit), fail), "unit", kind.unit, kind.unit)
    _kinds[kind.unit] = result
    return result


# ── quantities ──────────────────────────────────────────────────────────────

_NOT_FINITE = frozenset(f"{sign}{word}" for sign in ("", "+", "-") for word in ("nan", "inf", "infinity"))


def _number_and_unit(text: str):
    """(number text, unit text — '' if none) when ``text`` starts with a number, else None."""
    scanner = _Scanner(text)
    scanner.spaces()
    number = scanner.number()
    if number is None:
        return None
    scanner.spaces()
    return number, scanner.rest().rstrip()


def is_bare_number(text: str) -> bool:
    """Whether ``text`` is a plain number with nothing after it ("9.8", "-33.87", "1e-05")."""
    if len(text) > MAX_VALUE_LENGTH:
        return False
    found = _number_and_unit(text)
    return found is not None and found[1] == ""


def _read_quantity(text: str, option: str, kind: Kind, expected: str) -> float:
    _check_length(text, option, MAX_VALUE_LENGTH, expected)
    parts = _number_and_unit(text)
    if parts is None:
        if text.strip().lower() in _NOT_FINITE:
            raise InputError(option, f"{_show(text)} is not a finite number; expected {expected}")
        raise InputError(option, f"cannot read {_show(text)}; expected {expected}")
    number, unit = parts
    if not unit:
        return _finite(float(number), option, text, expected)
    if not _starts_like_unit(unit):
        raise InputError(option, f"cannot read {_show(text)}; expected {expected}")
    ratio = _unit_ratio(unit, option, text, kind, expected)
    return _scaled(number, ratio, option, text, expected)


def _scaled(number: str, ratio, option: str, text: str, expected: str) -> float:
    import decimal

    try:
        value = float(_context().multiply(decimal.Decimal(number), ratio))
    except ArithmeticError:  # an exponent beyond Decimal's range
        raise InputError(option, f"{_show(text)} is not a finite number; expected {expected}") from None
    return _finite(value, option, text, expected)


def _finite(value: float, option: str, text: str, expected: str) -> float:
    if not math.isfinite(value):
        raise InputError(option, f"{_show(text)} is not a finite number; expected {expected}")
    return value


def parse_quantity(text: str, option: str, kind: Kind) -> float:
    """A bare number (in ``kind.unit``: SI, degrees for angles) or a number with a unit, converted."""
    return _read_quantity(text, option, kind, kind.examples)


class _QuantityParser:
    """``parse_one(text, option)`` for a kind; :func:`parse_sweep` reads its ``kind``."""

    __slots__ = ("kind",)

    def __init__(self, kind: Kind):
        self.kind = kind

    def __call__(self, text: str, option: str) -> float:
        return _read_quantity(text, option, self.kind, self.kind.examples)

    def __repr__(self):
        return f"quantity_parser({self.kind.unit!r})"


def quantity_parser(kind: Kind):
    """``parse_one(text, option)`` for a kind, for :func:`parse_sweep`."""
    return _QuantityParser(kind)


# ── latitudes ───────────────────────────────────────────────────────────────


# Minutes and seconds as typed, and as a word processor or a map's page turns the quotes:
# ’ ‘ (typographic apostrophes), ´ (an accent), ” “ (typographic double quotes), ′ ″ (primes).
_MINUTE_MARKS = ("′", "'", "’", "‘", "´", "m")
_SECOND_MARKS = ("″", '"', "”", "“", "''", "’’", "′′")


def _latitude(text: str, option: str):
    """(degrees north, hemisphere letter 'N'/'S' or '', whether a sign was written)."""
    _check_length(text, option, MAX_VALUE_LENGTH, LATITUDE_FORMATS)
    scanner = _Scanner(text)
    scanner.spaces()
    number = scanner.number()  # "45", "-33.87", and numbers as programs write them: "1e-05"
    scanner.spaces()
    if number is not None and scanner.at_end():
        value = _finite(float(number), option, text, LATITUDE_FORMATS)
        if abs(value) > 90:
            raise InputError(option, f"{_show(text)} is beyond the pole; expected {LATITUDE_FORMATS}")
        return value, "", number[0] in "+-"
    # [sign] [N|S] degrees [mark] [minutes [mark] [seconds [mark]]] [N|S]
    scanner = _Scanner(text)
    scanner.spaces()
    sign = scanner.take_char(_SIGNS)
    scanner.spaces()
    h1 = ""
    if scanner.peek() in ("N", "n", "S", "s") and not scanner.peek(1).isalpha():
        h1 = scanner.advance()
        scanner.spaces()
    degrees = scanner.decimal()
    minutes = seconds = None
    if degrees is not None:
        scanner.spaces()
        scanner.take("°", "º", "deg", "d")
        scanner.spaces()
        minutes = scanner.decimal()
    if minutes is not None:
        scanner.spaces()
        scanner.take(*_MINUTE_MARKS)
        scanner.spaces()
        seconds = scanner.decimal()
    if seconds is not None:
        if not scanner.take("s"):  # "24s" is seconds, "24 s" the southern hemisphere
            scanner.spaces()
            scanner.take(*_SECOND_MARKS)
    scanner.spaces()
    h2 = scanner.take_char("NnSs")
    scanner.spaces()
    if degrees is None or not scanner.at_end():
        rest = scanner.rest().strip()
        if degrees is not None and rest[:1] in ("E", "e", "W", "w"):
            raise InputError(option, f"{_show(text)}: E and W name a longitude; expected {LATITUDE_FORMATS}")
        raise InputError(option, f"cannot read {_show(text)} as {LATITUDE_FORMATS}")
    if h1 and h2:
        raise InputError(option, f"{_show(text)} names the hemisphere twice; write {LATITUDE_FORMATS}")
    if sign and (h1 or h2):
        raise InputError(option, f"{_show(text)} has both a sign and a hemisphere; use one ({LATITUDE_FORMATS})")
    if minutes is not None and "." in degrees:
        raise InputError(option, f"{_show(text)}: decimal degrees cannot be followed by minutes; "
                                 f"expected {LATITUDE_FORMATS}")
    if seconds is not None and "." in minutes:
        raise InputError(option, f"{_show(text)}: decimal minutes cannot be followed by seconds; "
                                 f"expected {LATITUDE_FORMATS}")
    minute_value = float(minutes) if minutes is not None else 0.0
    second_value = float(seconds) if seconds is not None else 0.0
    if minute_value >= 60 or second_value >= 60:
        raise InputError(option, f"{_show(text)}: minutes and seconds must be below 60; "
                                 f"expected {LATITUDE_FORMATS}")
    value = float(degrees) + minute_value / 60 + second_value / 3600
    if value > 90:
        raise InputError(option, f"{_show(text)} is beyond the pole; expected {LATITUDE_FORMATS}")
    hemisphere = (h1 or h2).upper()
    negative = sign in ("-", "\u2212") or hemisphere == "S"
    return (-value if negative else value), hemisphere, bool(sign)


def parse_latitude(text: str, option: str = "--lat") -> float:
    """Latitude in degrees, north positive, from any of the contract's formats."""
    return _latitude(text, option)[0]


# ── azimuths ────────────────────────────────────────────────────────────────


def parse_azimuth(text: str, option: str = "--azimuth") -> float:
    """Degrees clockwise from north, 0 to 360: a number, an angle with a unit, or a compass point."""
    _check_length(text, option, MAX_VALUE_LENGTH, AZIMUTH_FORMATS)
    point = COMPASS_POINTS.get(text.strip().upper())
    if point is not None:
        return point
    value = _read_quantity(text, option, ANGLE, AZIMUTH_FORMATS)
    if not 0 <= value <= 360:
        shown = _show(text) if not _number_and_unit(text)[1] else f"{_show(text)} ({value:g}°)"
        raise InputError(option, f"{shown} is outside 0 to 360; expected {AZIMUTH_FORMATS}")
    return value + 0.0  # -0 → 0


parse_azimuth.kind = ANGLE  # numbers with a unit: parse_sweep applies a unit written once to all


# ── sweeps ──────────────────────────────────────────────────────────────────


def parse_sweep(text: str, option: str, parse_one):
    """One value (``parse_one(text, option)``), or a :class:`Sweep` for a list
    ``a,b,c`` or a grid ``START:STOP:STEP``.

    Units: a unit on only the last item applies to all (``10,20,30 ft``,
    ``10:100:10 ft``); a unit on every item converts each (``100ft,0.3 km``);
    any other mix is refused. A grid includes STOP when it lies on the grid,
    and its STEP must not exceed its span (``48:50:46`` is refused: it is
    probably 48°50'46").
    """
    _check_length(text, option, MAX_TEXT_LENGTH, "a value, a list a,b,c or a grid START:STOP:STEP")
    if "," in text:
        return _list(text, option, parse_one)
    if ":" in text:
        return _grid(text, option, parse_one)
    return parse_one(text, option)


def _with_units(items: list, text: str, option: str, parse_one) -> list:
    """The items to read, with a unit written only on the last item copied to the bare numbers."""
    if getattr(parse_one, "kind", None) is None:
        return items
    split = [_number_and_unit(item) for item in items]
    # a number, or a number and something that starts like a unit ("10 ft", not "1:2:1")
    split = [parts if parts is None or not parts[1] or _starts_like_unit(parts[1]) else None for parts in split]
    numeric = [i for i, parts in enumerate(split) if parts is not None]
    with_unit = [i for i in numeric if split[i][1]]
    if not with_unit or len(with_unit) == len(numeric):
        return items
    last = len(items) - 1
    if with_unit != [last]:
        raise InputError(option, f"{_show(text)} has units on some items only; write the unit once at the end "
                                 "(10,20,30 ft) or on every item (10ft,20ft,30ft)")
    unit = split[last][1]
    return [f"{split[i][0]} {unit}" if split[i] is not None and not split[i][1] else items[i]
            for i in range(len(items))]


def _starts_like_unit(text: str) -> bool:
    return text[0].isalpha() or text[0] == "°" or text.startswith("1/") or text.startswith("1 ")


def _list(text: str, option: str, parse_one) -> Sweep:
    items = text.split(",")
    if any(not item.strip() for item in items):
        raise InputError(option, f"{_show(text)} has an empty item; write a list as a,b,c")
    if parse_one is parse_latitude:
        if len(items) == 2:
            _pasted_pair(text, items, option)
        read = [_latitude(item, option) for item in items]
        south = any(hemisphere == "S" for _, hemisphere, _ in read)
        unmarked = any(not hemisphere and not signed and value != 0 for value, hemisphere, signed in read)
        if south and unmarked:
            raise InputError(option, f"{_show(text)} marks some latitudes S and leaves others unmarked (north); "
                                     "write the hemisphere on every item (45S,50S) or use signs (-45,-50)")
        sweep = Sweep(value for value, _, _ in read)
        if len(items) == 2 and _looks_like_decimal_comma(*items):
            first, second = items
            sweep.notes.append(f"'{text}' is read as two latitudes, {first}° and {second}°; "
                               f"for {first}.{second}° write a point")
        return sweep
    return Sweep(parse_one(item, option) for item in _with_units(items, text, option, parse_one))


def _pasted_pair(text: str, items: list, option: str) -> None:
    """Refuse what a map gives as 'lat, lon' ('48.8567, 2.3508': the second is a longitude,
    it was run as a latitude 2.35° N), and a decimal comma whose second part is beyond a pole
    ('48,8567'), with the word a list gets."""
    first, second = (item.strip().replace("\u2212", "-") for item in items)
    numbers = [_plain_decimal(first), _plain_decimal(second)]
    if _looks_like_decimal_comma(first, second):
        try:
            _latitude(second, option)
        except InputError:
            raise InputError(option, f"{_show(text)} is read as a list of two latitudes, and {_show(second)} is "
                                     f"beyond the pole; for {first}.{second}° write a point") from None
    if None in numbers:
        return
    if abs(float(first)) > 90:
        return
    if 90 < abs(float(second)) <= 180:
        raise InputError(option, f"{_show(text)} looks like a latitude, longitude pair from a map: {second} is "
                                 f"beyond the pole, a longitude; give the latitude alone ({first})")
    if all(len(number.partition(".")[2]) >= 3 for number in numbers):  # a map's digits, not a sweep's

        def marked(number):
            return f"{number.lstrip('+-')}{'S' if number[:1] == '-' else 'N'}"

        raise InputError(option, f"{_show(text)} looks like a latitude, longitude pair from a map: {second} would "
                                 f"be the longitude; give the latitude alone ({first}), or for two latitudes mark "
                                 f"their hemispheres ({marked(first)},{marked(second)})")


def _plain_decimal(text: str):
    """The text if it is a plain decimal number ('-2.3508'), else None."""
    body = text[1:] if text[:1] in _SIGNS else text
    whole, point, fraction = body.partition(".")
    return text if _all_digits(whole) and (not point or _all_digits(fraction)) else None


def _looks_like_decimal_comma(first: str, second: str) -> bool:
    """'48,85': a one- or two-digit whole number, a comma and digits, nothing else."""
    whole = first[1:] if first[:1] in ("-", "+") else first
    if not (1 <= len(whole) <= 2 and _all_digits(whole) and 1 <= len(second) <= 10 and _all_digits(second)):
        return False
    return float(f"{whole}.{second}") <= 90


def _all_digits(text: str) -> bool:
    return bool(text) and all(char in _DIGITS for char in text)


def _dms_reading(parts: list):
    """How a latitude grid's parts read as degrees, minutes (and seconds), or None:
    ('48°50′46″', '48°50\'46"N', '48 50 46')."""
    parts = [part.strip() for part in parts]
    hemisphere = parts[-1][-1:].upper() if parts[-1][-1:] in ("N", "n", "S", "s") else ""
    if hemisphere:
        parts[-1] = parts[-1][:-1].rstrip()
    if not all(_all_digits(part) and len(part) <= 2 for part in parts):
        return None
    numbers = [int(part) for part in parts]
    if numbers[0] > 90 or any(n >= 60 for n in numbers[1:]):
        return None
    reading = "".join(f"{n}{mark}" for n, mark in zip(numbers, ("°", "′", "″")))
    typed = "".join(f"{n}{mark}" for n, mark in zip(numbers, ("°", "'", '"'))) + (hemisphere or "N")
    return reading + hemisphere, typed, " ".join(parts + ([hemisphere] if hemisphere else []))


def _grid(text: str, option: str, parse_one) -> Sweep:
    parts = text.split(":")
    latitude = parse_one is parse_latitude
    if len(parts) != 3 or any(not part.strip() for part in parts):
        message = f"{_show(text)}: write a grid as START:STOP:STEP, e.g. 0:90:15"
        reading = _dms_reading(parts) if latitude and len(parts) == 2 else None
        if reading:
            message += f"; for {reading[0]} write {reading[1]} or '{reading[2]}'"
        raise InputError(option, message)
    texts = _with_units(parts, text, option, parse_one)
    start, stop = parse_one(texts[0], option), parse_one(texts[1], option)
    step_text = texts[2].lstrip()
    if step_text[:1] in ("-", "\u2212"):  # a falling grid: the step need not be a valid value itself
        step = -parse_one(step_text[1:], option)
    else:
        step = parse_one(step_text, option)
    reading = _dms_reading(parts) if latitude else None
    hint = f"; for {reading[0]} write {reading[1]} or '{reading[2]}'" if reading else ""
    if not step:
        raise InputError(option, f"{_show(text)}: STEP must be non-zero; write START:STOP:STEP, e.g. 0:90:15{hint}")
    if (stop - start) * step < 0:
        raise InputError(option, f"{_show(text)}: STEP must lead from START to STOP, e.g. 0:90:15 or "
                                 f"90:0:-15{hint}")
    if stop != start and abs(step) > abs(stop - start):
        raise InputError(option, f"{_show(text)}: STEP {step:g} exceeds the span from {start:g} to {stop:g}"
                                 + (hint or "; write START:STOP:STEP with a step that fits, e.g. 0:90:15"))
    values = _exact_grid(texts, (start, stop, step), text, option, parse_one)
    if values is None:
        values = _float_grid(start, stop, step, text, option)
    sweep = Sweep(values)
    if reading and stop == start:
        sweep.notes.append(f"'{text}' is read as a grid with one latitude, {start:g}°; "
                           f"for {reading[0]} write {reading[1]} or '{reading[2]}'")
    return sweep


def _too_many(count: int, text: str, option: str):
    if count > MAX_CASES:
        shown = f"{count}" if count < 10 ** 12 else f"about 1e{len(str(count)) - 1}"
        raise InputError(option, f"{_show(text)} makes {shown} cases; at most {MAX_CASES} are allowed")


def _exact_grid(texts, values, text, option, parse_one):
    """start + i·step computed exactly from the typed decimals (so 0:1:0.1 gives 0.3,
    not 0.30000000000000004, and 10:100:10 ft gives exactly 30.48), or None when the
    parts are not plain numbers with one common unit."""
    import decimal

    split = [_number_and_unit(part) for part in texts]
    if any(parts is None for parts in split) or len({parts[1] for parts in split}) != 1:
        return None
    unit = split[0][1]
    try:
        decimals = [decimal.Decimal(parts[0]) for parts in split]
    except ArithmeticError:
        return None
    exponents = [number.as_tuple().exponent for number in decimals]
    low = min(min(exponents), 0)
    if low < -400 or max(exponents) > 400:
        return None
    a, b, c = (_scaled_integer(number, low) for number in decimals)
    if c == 0:
        return None
    count = (b - a) // c + 1 if b != a else 1
    _too_many(count, text, option)
    # STOP is on the grid when it is, or when it misses a grid point by at most 1e-9 of a
    # step (typed roundings: 0:1:0.3333333333, 0:6.283185307179586:1.5707963267948966).
    short = abs((b - a) - (count - 1) * c)  # from the last grid point on to STOP, under one step
    stop_on_grid = short * 10 ** 9 <= abs(c)
    if not stop_on_grid and (abs(c) - short) * 10 ** 9 <= abs(c):
        count += 1
        _too_many(count, text, option)
        stop_on_grid = True
    if not unit:
        scale = 10 ** -low
        grid = [(a + i * c) / scale for i in range(count)]
        check = [a / scale, b / scale, c / scale]
    else:
        kind = getattr(parse_one, "kind", None)
        if kind is None:
            return None
        ratio = _unit_ratio(unit, option, texts[0], kind, kind.examples)
        context = _context()
        try:
            grid = [float(context.multiply(decimal.Decimal(a + i * c).scaleb(low, context), ratio))
                    for i in range(count)]
            check = [float(context.multiply(decimal.Decimal(n).scaleb(low, context), ratio)) for n in (a, b, c)]
        except ArithmeticError:
            return None
    if check[0] != values[0] or check[1] != values[1] or check[2] != values[2]:
        return None  # parse_one reads plain numbers differently: use what it says
    if stop_on_grid:
        grid[-1] = values[1]
    return grid


def _scaled_integer(number, low: int) -> int:
    """number · 10^-low as an exact integer (number's exponent is at least ``low``)."""
    sign, digits, exponent = number.as_tuple()
    value = int("".join(map(str, digits)) or "0") * 10 ** (exponent - low)
    return -value if sign else value


def _float_grid(start: float, stop: float, step: float, text: str, option: str) -> list:
    ratio = (stop - start) / step
    if not ratio <= MAX_CASES:  # also inf: a span beyond the floats
        raise InputError(option, f"{_show(text)} makes more than {MAX_CASES} cases; at most {MAX_CASES} are "
                                 "allowed")
    count = math.floor(ratio * (1 + 1e-12) + 1e-9) + 1
    _too_many(count, text, option)
    values = [start + i * step for i in range(count)]
    if abs(values[-1] - stop) <= 1e-9 * abs(step):
        values[-1] = stop
    return values


# ── vectors ─────────────────────────────────────────────────────────────────


def parse_vector(text: str, option: str, kind: Kind):
    """Three comma-separated components (south, east, up), each a quantity; a unit
    written once at the end applies to all three (``0,100,0 km/h``)."""
    expected = f"three components S,E,U, each {kind.examples}"
    _check_length(text, option, 3 * MAX_VALUE_LENGTH + 2, expected)
    parts = text.split(",")
    if len(parts) != 3 or any(not part.strip() for part in parts):
        raise InputError(option, f"{_show(text)}: expected {expected}")
    parser = _QuantityParser(kind)
    return tuple(parser(part, option) for part in _with_units(parts, text, option, parser))


# ── the unit table (pint's answers for the names people type) ──────────────

# Units whose prefixed forms go into the table (km, mm, µm, kg, ms, mGal, mrad, …);
# other prefixed names (kft, Mmi) are still read, by asking pint.
_PREFIXED = ("meter", "gram", "second", "galileo", "radian", "pascal", "bar")


def _unit_table_text() -> str:
    """units_table.txt as pint reads units.txt today."""
    import decimal

    pint = _import_pint_without_arrays()
    fresh = pint.UnitRegistry(DEFINITIONS_FILE, non_int_type=decimal.Decimal, cache_folder=None)
    names = sorted(fresh._units)
    prefixes = [p for p in fresh._prefixes if p]
    spellings = set()
    for name in names:
        spellings.update((name, name + "s"))
    for unit in _PREFIXED:
        definition = fresh._units[unit]
        forms = {definition.name, *definition.aliases}
        if definition.defined_symbol:
            forms.add(definition.defined_symbol)
        for form in forms:
            for prefix in prefixes:
                spellings.update((prefix + form, prefix + form + "s"))
    lines = [
        "# What pint reads in units.txt for the unit names people type: name, factor to pint's",
        "# root units, dimensions. Generated by `python -m rotframe.parsing --write-unit-table`",
        f"# with pint {getattr(pint, '__version__', '?')}; do not edit.",
        f"@source {_crc(DEFINITIONS_FILE)}",
        "@prefixes " + " ".join(sorted(prefixes)),
        "@names " + " ".join(names),
    ]
    for spelling in sorted(spellings):
        if spelling != _Scanner(spelling).name() or len(spelling) > MAX_NAME_LENGTH:
            continue  # a name rotframe's tokenizer would not hand over
        resolved = _pint_resolve(spelling, fresh)
        if resolved is None:
            continue
        factor, dims = resolved
        dimension = ",".join(f"{k}={v}" for k, v in sorted(dims.items()) if v)
        lines.append(f"{spelling}\t{factor}\t{dimension}")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    import sys

    if sys.argv[1:] != ["--write-unit-table"]:
        sys.exit("usage: python -m rotframe.parsing --write-unit-table")
    with open(TABLE_FILE, "w", encoding="utf-8") as out:
        out.write(_unit_table_text())
    print(f"wrote {TABLE_FILE}")
