"""One declaration per command: its options, its output columns and its core call.

A command module (``rotframe.commands.fall`` …) builds one :class:`Command`
from these pieces. Everything else is derived from it: the Typer parameters
and their help, the parsing of flags and of ``--input`` cells (the same
code), range checks and error wording, the JSON/CSV/plain keys and their
order, the table's inputs, rows and model columns, the sweep table's columns,
the figures' data and axis units, and the Python API's keywords.

Nothing here parses by itself or prints; :mod:`rotframe.evaluate` runs a
declaration, :mod:`rotframe.tables` and :mod:`rotframe.cli` show the result.
"""

from __future__ import annotations

import math
from collections import namedtuple
from collections.abc import Callable

from . import formats
from .errors import InputError


class DeclarationError(Exception):
    """A command declared wrongly (a programmer's mistake, raised when the declaration
    is built, so importing the command module in the tests finds it)."""


class Model(namedtuple("Model", ["name", "header", "short", "exact", "family", "rank", "long"],
                       defaults=(False, "", 0, ""))):
    """Which model a number comes from: a table column, a key suffix, a legend entry.

    ``exact`` marks an exact solution of a model (what an approximation is
    compared with); ``family`` says which exact model an approximation
    expands (empty: shared by all); ``rank`` orders columns, and the most
    complete exact model present is the reference of the "vs" column.
    """

    __slots__ = ()  # fields: name, header, short, exact (False), family (""), rank (0), long ("": in a sentence,
    # "the exact solution of the uniform-g model"); a plain named tuple: importing typing costs a one-liner 3-10 ms


# The vocabulary every command shares (design: first, second, exact, sphere).
# Table headers break onto two lines ("\n") to keep a one-case table narrow.
NO_ROTATION = Model("flat", "ω = 0", "ω = 0", rank=5)
FIRST = Model("first", "1st order\nin ω", "1st order", rank=10)
SECOND = Model("second", "2nd order\nuniform g", "2nd order", family="uniform", rank=20)
SECOND_SPHERE = Model("second_sphere", "2nd order\nsphere", "2nd order, sphere", family="sphere", rank=30)
UNIFORM = Model("uniform", "exact\nuniform g", "exact, uniform g", exact=True, family="uniform", rank=40,
                long="the exact solution of the uniform-g model")
SPHERE = Model("sphere", "exact\nspherical Earth", "exact, spherical Earth", exact=True, family="sphere", rank=50,
               long="the exact solution on the spherical Earth")
# docs/physics.md model 4: the spherical Earth with drag, a numerical integration (exact in the sense that it is
# no expansion in ω); when present it is the most complete model, the "vs" column's reference.
AIR = Model("air", "air,\nspherical Earth", "air, spherical Earth", exact=True, family="air", rank=60,
            long="the spherical Earth with drag (model 4)")


class Kind:
    """How an option's text is read (``parse``) and a Python value taken (``si``)."""

    examples = ""
    sweeps = True

    def parse(self, text: str, flag: str):
        raise NotImplementedError

    def si(self, value, flag: str) -> float:
        """A number (already SI), text as typed, or a pint quantity, as a float in SI."""
        if isinstance(value, str):
            return self.parse_one(value, flag)
        if isinstance(value, bool):
            raise InputError(flag, f"{value!r} is not a number; expected {self.examples}")
        if hasattr(value, "to") and hasattr(value, "magnitude"):  # a pint Quantity
            return self.quantity_si(value, flag)
        if isinstance(value, (bytes, bytearray, memoryview)):
            raise InputError(flag, f"expected text (str) or a number, not {type(value).__name__}")
        try:
            number = float(value)
        except OverflowError:
            raise InputError(flag, f"a number too large for a float; expected {self.examples}") from None
        except (TypeError, ValueError):
            raise InputError(flag, f"{_short_repr(value)} is not a number; expected {self.examples}") from None
        if not math.isfinite(number):
            raise InputError(flag, f"{value!r} is not a finite number; expected {self.examples}")
        return number

    def quantity_si(self, quantity, flag: str) -> float:
        raise InputError(flag, f"{quantity!r}: expected {self.examples}")


def _short_repr(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


class Quantity(Kind):
    """A physical quantity: a bare number is in ``kind.unit`` (SI), a unit is converted."""

    def __init__(self, kind):
        self.kind = kind
        self.examples = kind.examples
        self.unit_symbol = kind.unit

    def parse(self, text, flag):
        from .parsing import parse_sweep, quantity_parser

        # quantity_parser carries the kind, so a unit after a list or grid applies to all of it
        return parse_sweep(text, flag, quantity_parser(self.kind))

    def parse_one(self, text, flag):
        from .parsing import parse_quantity

        return parse_quantity(text, flag, self.kind)

    def quantity_si(self, quantity, flag):
        try:
            return self.si(quantity.to(self.kind.unit).magnitude, flag)
        except Exception as error:  # pint's DimensionalityError and kin, without importing pint here
            if isinstance(error, InputError):
                raise
            raise InputError(flag, f"{quantity!r} has the wrong dimension; expected {self.examples}") from None


class _Latitude(Kind):
    def __init__(self):
        from .parsing import LATITUDE_FORMATS

        self.examples = LATITUDE_FORMATS

    def parse(self, text, flag):
        from .parsing import parse_latitude, parse_sweep

        return parse_sweep(text, flag, parse_latitude)

    def parse_one(self, text, flag):
        from .parsing import parse_latitude

        return parse_latitude(text, flag)

    def si(self, value, flag):
        """A number is degrees north, with the same message as text beyond a pole."""
        number = super().si(value, flag)
        if not -90.0 <= number <= 90.0:
            raise InputError(flag, f"{formats.shortest(number)} is beyond the pole; expected {self.examples}")
        return number


class _Azimuth(Kind):
    def __init__(self):
        from .parsing import AZIMUTH_FORMATS

        self.examples = AZIMUTH_FORMATS

    def parse(self, text, flag):
        from .parsing import parse_azimuth, parse_sweep

        return parse_sweep(text, flag, parse_azimuth)

    def parse_one(self, text, flag):
        from .parsing import parse_azimuth

        return parse_azimuth(text, flag)


class Vector(Kind):
    """Three components (south, east, up), each a quantity; never swept."""

    sweeps = False
    AXES = ("south", "east", "up")

    def __init__(self, kind):
        self.kind = kind
        self.examples = f"three components S,E,U, each {kind.examples}"

    def parse(self, text, flag):
        from .parsing import parse_vector

        return parse_vector(text, flag, self.kind)

    parse_one = parse

    def si(self, value, flag):
        if isinstance(value, str):
            return self.parse(value, flag)
        try:
            parts = list(value)
        except TypeError:
            raise InputError(flag, f"{value!r}: expected {self.examples}") from None
        if len(parts) != 3:
            raise InputError(flag, f"{value!r}: expected {self.examples}")
        scalar = Quantity(self.kind)
        return tuple(p if isinstance(p, float) else scalar.si(p, flag) for p in parts)


class _Text(Kind):
    """A name, taken as typed (never a sweep)."""

    sweeps = False
    examples = "a name"

    def parse(self, text, flag):
        return text.strip()

    parse_one = parse

    def si(self, value, flag):
        return str(value).strip()


class _Flag(Kind):
    """An on/off switch: a flag on the command line, yes/no (true/false, 1/0) in a batch cell."""

    sweeps = False
    examples = "yes or no (true/false, 1/0)"
    WORDS = {"yes": True, "true": True, "1": True, "on": True, "no": False, "false": False, "0": False, "off": False}

    def parse(self, text, flag):
        word = text.strip().lower()
        if word not in self.WORDS:
            raise InputError(flag, f"{text!r} is not {self.examples}")
        return 1.0 if self.WORDS[word] else None

    parse_one = parse

    def si(self, value, flag):
        if isinstance(value, str):
            return self.parse(value, flag)
        return 1.0 if bool(value) else None


LATITUDE = _Latitude()
AZIMUTH = _Azimuth()
TEXT = _Text()
FLAG = _Flag()


class Option:
    """One command-line option, ``--input`` column and API keyword.

    ``name`` is all three (``height`` → ``--height``, column ``height``,
    keyword ``height``); ``default`` is text as a user would type it (None:
    optional, or required when ``missing`` says how to give it); values
    outside ``low … high`` are refused with ``accepted`` as the explanation;
    ``key`` is the JSON key of the value used (SI, unit suffix), ``core`` the
    argument of the core call it feeds (default: ``key``).
    """

    def __init__(self, name: str, kind: Kind, help: str, *, key: str, default: str | None = None,
                 low: float = -math.inf, high: float = math.inf, accepted: str = "", core: str | None = None,
                 label: str | None = None, fmt: formats.Formatter = formats.shortest, sweep: bool = True,
                 metavar: str | None = None, missing: str | None = None, complete: Callable | None = None,
                 default_help: str | None = None):
        self._arguments = {k: v for k, v in locals().items() if k not in ("self", "__class__")}
        self.name, self.kind, self.help, self.key, self.default = name, kind, help, key, default
        self.low, self.high, self.accepted = low, high, accepted
        self.core = core or key
        self.label = label or name
        self.fmt = fmt
        self.sweep = sweep and kind.sweeps
        self.metavar = metavar or name.upper()
        self.missing = missing
        self.complete = complete
        self.default_help = default_help  # shown in --help for a default that is computed (L/20)

    @property
    def flag(self) -> str:
        """``--name``; an underscore (a Python keyword's, ``wind_from``) is a hyphen on the command line."""
        return "--" + self.name.replace("_", "-")

    @property
    def identifier(self) -> str:
        """The name as a Python parameter: ``from`` (a keyword) becomes ``from_``."""
        import keyword

        return self.name + "_" if keyword.iskeyword(self.name) else self.name

    def replace(self, **changes) -> "Option":
        """A copy with some fields changed (``LAT.replace(default="45")``), built again from
        its arguments, so what is derived follows the change: the label and metavar (when
        not given) from the name, whether it sweeps from the kind, the core name from the
        key. (A text naming the flag, ``missing``, is checked by :class:`Command`.)"""
        unknown = set(changes) - set(self._arguments)
        if unknown:
            raise DeclarationError(f"option {self.name!r}: replace() got {sorted(unknown)}, not fields of an Option")
        arguments = dict(self._arguments)
        if "key" in changes:
            arguments["core"] = None  # the core name follows the new key unless given
        arguments.update(changes)
        return Option(**arguments)

    def parse(self, text: str):
        """The value of a text (a float, a list for a sweep, a tuple for a vector), checked."""
        value = self.kind.parse(text, self.flag) if self.sweep else self.kind.parse_one(text, self.flag)
        self.check(value)
        return value

    def from_python(self, value):
        """The value of a Python argument: text as typed, a number in SI, a pint quantity,
        or a list/array of those for a sweep."""
        if isinstance(value, str):
            return self.parse(value)
        if getattr(value, "ndim", None) == 0 and hasattr(value, "item") and not hasattr(value, "magnitude"):
            value = value.item()  # a 0-d NumPy array is one number
        if isinstance(value, (bytes, bytearray, memoryview)):
            raise InputError(self.flag, f"expected text (str) or a number, not {type(value).__name__}")
        if isinstance(value, (set, frozenset, dict)):
            raise InputError(self.flag, f"expected a number, text, or a list of them in order, not a "
                                        f"{type(value).__name__}")
        if self.sweep and not hasattr(value, "magnitude") and hasattr(value, "__iter__"):
            from .parsing import Sweep

            fast = self._plain_array(value)
            if fast is not None:
                return fast

            values = Sweep(self.kind.si(v, self.flag) for v in value)
            if not values:
                raise InputError(self.flag, "an empty list; give at least one value")
            self.check(values)
            return values if len(values) > 1 else values[0]
        if hasattr(value, "magnitude") and hasattr(getattr(value, "magnitude"), "__len__") and self.sweep:
            return self.from_python([value[i] for i in range(len(value.magnitude))])
        number = self.kind.si(value, self.flag)
        self.check(number)
        return number

    def _plain_array(self, value):
        """A NumPy array of real numbers, every one accepted, as a sweep, checked over the
        array at once (10⁶ values one by one took seconds); None where anything needs a
        word (a bad value, another type): the general path then says what, as it did."""
        dtype = getattr(value, "dtype", None)
        if dtype is None or getattr(value, "ndim", 0) != 1 or dtype.kind not in "iuf" or len(value) < 2 or \
                type(self.kind).si is not Kind.si and not isinstance(self.kind, _Latitude):
            return None
        import numpy as np

        from .parsing import Sweep

        array = np.asarray(value, dtype=float)
        low, high = self.low, self.high
        if isinstance(self.kind, _Latitude):
            low, high = max(low, -90.0), min(high, 90.0)
        with np.errstate(invalid="ignore"):
            if not (np.isfinite(array).all() and (array >= low).all() and (array <= high).all()):
                return None
        return Sweep(array.tolist())

    def check(self, value) -> None:
        values = value if isinstance(value, (list, tuple)) else (value,)
        for v in values:
            if v is not None and not isinstance(v, str) and not self.low <= v <= self.high:
                raise InputError(self.flag, f"{formats.shortest(v)} is out of range; expected {self.accepted}")


class Input:
    """A column that shows an option's value (as used: a computed default shows too);
    ``key`` and ``label`` override the option's own for this variant."""

    __slots__ = ("name", "key", "label", "fmt")

    def __init__(self, name: str, key: str | None = None, label: str | None = None, fmt=None):
        self.name, self.key, self.label, self.fmt = name, key, label, fmt


def unit_of(key: str) -> str:
    """The display unit of a key, from its SI suffix: 'east_first_m' → 'm'."""
    for suffix, symbol in _SUFFIX_UNITS:
        if key.endswith(suffix):
            return symbol
    return ""


#: Keys that are pure numbers or words without a unit suffix (a key outside this list
#: must end in a unit suffix or declare ``unit=""``).
DIMENSIONLESS = frozenset({
    "sense", "exits", "h_over_r", "omega_t", "omega_z_over_Omega", "id", "name", "year", "place", "kind", "measured", "drops", "verified",
    "story", "citation", "east_ratio", "south_ratio", "east_residual_sigmas", "south_residual_sigmas", "airy_sense",
    "sense_total", "nonlinear", "period_effect", "amplitude_effect", "ellipse_effect", "horizontal_rotation_effect",
    "anisotropy_effect", "landing_status_exact", "landing_status_sphere", "range_status_sphere", "apex_status_exact",
    "apex_status_sphere", "flat_earth_strain", "unconfirmed", "measured_south_sign_stated",
    # the air (model 4): statuses, pure numbers, words
    "landing_status_air", "reynolds_max_air", "mach_max_air", "terminal_fraction_air", "cd", "drag", "lofted", "balls"})

_SUFFIX_UNITS = [("_kg_m3", "kg/m³"), ("_kg_m2", "kg/m²"), ("_Pa", "Pa"), ("_K", "K"), ("_m_s2", "m/s²"), ("_m_s", "m/s"), ("_rad_s", "rad/s"), ("_deg_h", "°/h"), ("_arcsec", "″"),
                 ("_deg", "°"), ("_N", "N"), ("_kg", "kg"), ("_s", "s"), ("_h", "h"), ("_m", "m")]


class Output:
    """A result column: its key, the table row it belongs to (``quantity``), its model
    and formatter. ``source`` is the field of the core result it is read from (the
    command's rename table; default: the key); ``convert`` maps the core's value
    (e.g. a sense code to a word); ``also`` lists further model columns the same
    value stands in (mex63's east deflection has no ω² term, so it is also the
    second-order value); ``table=False`` keeps it out of the people's table,
    ``sweep`` puts it in sweep tables and sweep figures. ``per_case(case)``, if
    given, returns the formatter for one case from that case's other values
    (a deflection "right (SSE)" names the side from the azimuth)."""

    __slots__ = ("key", "quantity", "model", "fmt", "source", "convert", "also", "table", "sweep", "unit", "short",
                 "per_case")

    def __init__(self, key: str, quantity: str, model: Model | None, fmt: formats.Formatter, *,
                 source: str | None = None, convert: Callable | None = None, also: tuple = (), table: bool = True,
                 sweep: bool = False, unit: str | None = None, short: str | None = None,
                 per_case: Callable | None = None):
        self.key, self.quantity, self.model, self.fmt = key, quantity, model, fmt
        self.per_case = per_case
        self.source = source or key
        self.convert = convert
        self.also = tuple(also)
        self.table, self.sweep = table, sweep
        self.unit = unit if unit is not None else unit_of(key)
        if unit is None and not self.unit and key not in DIMENSIONLESS:
            raise DeclarationError(f"output {key!r}: no known unit suffix ({', '.join(s for s, _ in _SUFFIX_UNITS)}); "
                                   "rename it, or give unit=\"\" for a pure number or a text")
        self.short = short or quantity

    def formatter(self, case) -> formats.Formatter:
        return self.per_case(case) if self.per_case is not None else self.fmt

    @property
    def header(self) -> str:
        """The sweep-table header: quantity and model, 'east (1st order)'."""
        return f"{self.short} ({self.model.short})" if self.model else self.short


class Check:
    """A validity warning. ``when(columns)`` returns a bool (or bool array, one per
    case) from the part's columns (attribute access: ``c.omega_t``); ``message``
    may use ``{value}`` (the column ``key`` of that case) and any key of the case."""

    __slots__ = ("when", "message", "key")

    def __init__(self, when: Callable, message: str, key: str | None = None):
        self.when, self.message, self.key = when, message, key


class Variant:
    """One kind of case of a command (a launch or a vertical throw): its columns in
    key order (:class:`Input` and :class:`Output`), the core call, warnings, title.

    ``compute(**si)`` receives the SI value of every option this variant shows,
    under the options' ``core`` names, and returns the core's result (a named
    tuple); ``figure(case)`` describes the picture of one case (see
    :mod:`rotframe.figures`), ``animation(case, frames, fps)`` its movie (see
    :mod:`rotframe.animation`); ``requires`` names the options that must be given.
    """

    def __init__(self, name: str, title: str, note: str, columns: list, compute: Callable, *,
                 checks: tuple = (), figure: Callable | None = None, requires: tuple = (), notes: Callable | None = None,
                 preface: Callable | None = None, compare: bool = True, figure_many: Callable | None = None,
                 listing: bool = False, rows: tuple = (), animation: Callable | None = None):
        self.name, self.title, self.note, self.columns, self.compute = name, title, note, columns, compute
        self.checks = tuple(checks)
        self.figure = figure
        self.figure_many = figure_many  # (report) -> Figure, instead of the generic sweep figure
        self.requires = tuple(requires)
        self.table_notes = notes  # (case, digits) -> extra lines under the table
        self.preface = preface  # (case) -> lines between the title and the table
        self.compare = compare  # whether the table has the "vs" column
        self.listing = listing  # compute returns its own list of cases (a catalogue, not a sweep)
        self.rows = tuple(rows)  # the table's row order, where it is not the keys' order
        self.animation = animation  # (case, frames, fps) -> rotframe.animation.Movie, for --save NAME.gif

    @property
    def inputs(self) -> list[Input]:
        return [c for c in self.columns if isinstance(c, Input)]

    @property
    def outputs(self) -> list[Output]:
        return [c for c in self.columns if isinstance(c, Output)]

    def output(self, key: str) -> Output:
        for column in self.outputs:
            if column.key == key:
                return column
        raise KeyError(key)


class Command:
    """A numeric command: options, variants and how a case picks its variant.

    ``select(given)`` gets the names of the options given for a case (texts
    from flags, cells or defaults) and the parsed values, and returns the
    index of the variant that computes it (an int, or an int array for a
    sweep); ``validate(given)`` refuses combinations of options that make
    no sense together.
    """

    def __init__(self, name: str, help: str | None = None, example: str = "", options: list[Option] = (),
                 variants: list[Variant] = (), *, select: Callable | None = None, validate: Callable | None = None,
                 pictures: bool = True):
        from .registry import BY_NAME

        if name not in BY_NAME:
            raise DeclarationError(f"command {name!r}: not in the registry; add its Entry to "
                                   "rotframe/registry.py")
        summary = BY_NAME[name].help
        if help is not None and help != summary:  # written once: the registry's
            raise DeclarationError(f"command {name!r}: its help {help!r} differs from the registry's {summary!r}; "
                                   "leave it out (help=None) and keep the registry's")
        self.name, self.help, self.example = name, summary, example
        self.options = list(options)
        self.variants = list(variants)
        self.select = select or (lambda given, values: 0)
        self.validate = validate or (lambda given: None)
        self.pictures = pictures
        self._check()

    def _check(self) -> None:
        """Refuse a declaration that would fail later, at a user's --plot or --json."""
        def fail(message):
            raise DeclarationError(f"command {self.name!r}: {message}")

        names = [o.name for o in self.options]
        if len(set(names)) != len(names):
            fail(f"an option declared twice among {names}")
        import re

        flags = {o.flag for o in self.options}
        for option in self.options:
            stale = [f for f in re.findall(r"--[A-Za-z][\w-]*", option.missing or "") if f not in flags]
            if stale:
                fail(f"option {option.name!r}: its 'missing' text {option.missing!r} names {stale}, not options "
                     "of this command (a copy made with replace(name=...) needs its own)")
        if not self.variants:
            fail("no variant")
        used = set()
        for variant in self.variants:
            for column in variant.inputs:
                if column.name not in names:
                    fail(f"variant {variant.name!r} shows {column.name!r}, which is not one of its options")
                used.add(column.name)
            for column in variant.inputs:
                for key in input_keys(self, column):
                    if not unit_of(key) and key not in DIMENSIONLESS:
                        fail(f"variant {variant.name!r}: the input key {key!r} has no known unit suffix "
                             f"({', '.join(s for s, _ in _SUFFIX_UNITS)}) and is not in declare.DIMENSIONLESS")
            keys = variant_keys(self, variant)
            twice = sorted({k for k in keys if keys.count(k) > 1})
            if twice:
                fail(f"variant {variant.name!r} has the key(s) {twice} twice")
            if not set(variant.requires) <= set(names):
                fail(f"variant {variant.name!r} requires {sorted(set(variant.requires) - set(names))}, not options")
            clash = sorted({o.key for o in variant.outputs} & set(names))
            if clash:
                fail(f"variant {variant.name!r}: the output key(s) {clash} are also option names")
            for check in variant.checks:
                if check.key is not None and check.key not in keys:
                    fail(f"variant {variant.name!r}: a check quotes {check.key!r}, not one of its keys")
            if self.pictures and (variant.figure_many if variant.listing else variant.figure) is None:
                fail(f"offers pictures (--plot, --save) but variant {variant.name!r} has no "
                     f"{'figure_many' if variant.listing else 'figure'}; give it one or declare pictures=False")
        if used != set(names):
            fail(f"the option(s) {sorted(set(names) - used)} are used by no variant")

    def option(self, name: str) -> Option:
        for option in self.options:
            if option.name == name:
                return option
        raise KeyError(name)

    def option_for_core(self, core_name: str) -> Option | None:
        for option in self.options:
            if option.core == core_name:
                return option
        return None

    def keys(self, variants=None) -> list[str]:
        """Every key these variants print, in declaration order (the CSV header)."""
        out: list[str] = []
        for variant in variants or self.variants:
            for key in variant_keys(self, variant):
                if key not in out:
                    out.append(key)
        return out


def input_keys(command: Command, column: Input) -> list[str]:
    """The key(s) of an input column: one, or one per axis for a vector."""
    option = command.option(column.name)
    key = column.key or option.key
    if isinstance(option.kind, Vector):
        return [key.format(axis=axis) for axis in Vector.AXES]
    return [key]


def variant_keys(command: Command, variant: Variant) -> list[str]:
    keys = []
    for column in variant.columns:
        keys += input_keys(command, column) if isinstance(column, Input) else [column.key]
    return keys
