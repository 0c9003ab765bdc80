"""One formula, two back ends: ``math`` for plain numbers, NumPy for arrays.

Every physics function asks :func:`namespace` which module to compute with and
writes its formula once against that namespace (``xp.sin``, ``xp.where`` …).
A call with plain floats therefore never imports NumPy, which keeps the
command line's start-up fast; a call with arrays broadcasts like NumPy does.
"""

from __future__ import annotations

import math

_SCALAR_TYPES = (float, int)

#: Machine epsilon of float64 (2⁻⁵²).
EPS = 2.220446049250313e-16


class ScalarMath:
    """The subset of the NumPy API the core uses, for Python floats."""

    pi = math.pi
    inf = math.inf
    nan = math.nan
    sin = staticmethod(math.sin)
    cos = staticmethod(math.cos)
    tan = staticmethod(math.tan)
    sqrt = staticmethod(math.sqrt)
    arctan = staticmethod(math.atan)
    arcsin = staticmethod(math.asin)
    arctan2 = staticmethod(math.atan2)
    hypot = staticmethod(math.hypot)
    floor = staticmethod(math.floor)
    radians = staticmethod(math.radians)
    degrees = staticmethod(math.degrees)
    abs = staticmethod(abs)
    isfinite = staticmethod(math.isfinite)
    isnan = staticmethod(math.isnan)

    @staticmethod
    def where(condition, if_true, if_false):
        return if_true if condition else if_false

    @staticmethod
    def any(value):
        return bool(value)

    @staticmethod
    def all(value):
        return bool(value)

    @staticmethod
    def maximum(a, b):
        return a if a >= b else b

    @staticmethod
    def minimum(a, b):
        return a if a <= b else b

    @staticmethod
    def clip(value, low, high):
        return min(max(value, low), high)

    @staticmethod
    def sign(value):
        if value != value:
            return value  # NaN stays NaN, as np.sign
        return float((value > 0) - (value < 0))

    @staticmethod
    def asarray(value, dtype=None):
        return float(value)


class InvalidInput(ValueError):
    """An argument outside what a core function accepts.

    The fields let a caller word the message in its own terms (the command line
    names its option, a batch its row): ``parameter`` is the core argument's
    name (``height_m``), ``value`` the offending value, ``accepted`` what the
    argument takes, ``index`` the position of the first bad element of an
    array argument (None for a plain number). A constraint that ties several
    arguments together (ω²R < g₀) names them all: ``parameter`` is then a
    tuple of names and ``value`` the tuple of their values.
    """

    def __init__(self, parameter: str, value, accepted: str, index=None):
        self.parameter, self.value, self.accepted, self.index = parameter, value, accepted, index
        where = "" if index is None else f" at index {index[0] if len(index) == 1 else index}"
        names = parameter if isinstance(parameter, str) else " and ".join(parameter)
        super().__init__(f"{names} must be {accepted}, got {value!r}{where}")

    @property
    def parameters(self) -> tuple:
        """The names involved, always as a tuple."""
        return (self.parameter,) if isinstance(self.parameter, str) else tuple(self.parameter)


# Results are named tuples (collections.namedtuple subclasses: immutable, and
# 0.12 ms to define against typing.NamedTuple's 0.38 ms, which a one-liner that
# defines seven of them notices). Each field is a float, or a NumPy array of them
# when the inputs were arrays (every function broadcasts like NumPy).

def namespace(*values):
    """Return :class:`ScalarMath` when every value is a plain number, else NumPy."""
    if all(type(v) in _SCALAR_TYPES for v in values):
        return ScalarMath
    import numpy

    return numpy


def as_float(xp, value):
    """Convert one input to the back end's float type (float or float64 array)."""
    if xp is ScalarMath:
        return float(value)
    return xp.asarray(value, dtype=float)


def inputs(*values):
    """Namespace plus every value converted to it: ``xp, a, b = inputs(a, b)``."""
    xp = namespace(*values)
    return (xp, *(as_float(xp, v) for v in values))


def _first_bad_index(xp, ok):
    if xp is ScalarMath:
        return None
    bad = xp.argwhere(~ok)
    return tuple(int(i) for i in bad[0]) if bad.size else None


def require(xp, name: str, value, ok, accepted: str) -> None:
    """Raise :class:`InvalidInput` (a ValueError) naming ``name`` unless ``ok`` holds everywhere.

    ``ok`` is a boolean (or boolean array) computed by the caller; NaN compares
    false, so "value > 0" already refuses NaN. For arrays the message names the
    first failing element.
    """
    if xp is ScalarMath:
        if ok:
            return
        raise InvalidInput(name, value, accepted)
    ok = xp.asarray(ok)
    if bool(ok.all()):
        return
    index = _first_bad_index(xp, ok)
    shown = xp.broadcast_to(value, ok.shape)[index] if index is not None else value
    raise InvalidInput(name, float(shown), accepted, index)


def require_joint(xp, names: tuple, values: tuple, ok, accepted: str) -> None:
    """:func:`require` for a constraint that ties several arguments together (ω²R < g₀):
    the InvalidInput names them all, with their values at the first failing element."""
    if xp is ScalarMath:
        if ok:
            return
        raise InvalidInput(tuple(names), tuple(values), accepted)
    ok = xp.asarray(ok)
    if bool(ok.all()):
        return
    index = _first_bad_index(xp, ok)
    shown = tuple(float(xp.broadcast_to(v, ok.shape)[index]) for v in values)
    raise InvalidInput(tuple(names), shown, accepted, index)


def require_finite(xp, name: str, value) -> None:
    require(xp, name, value, xp.isfinite(value), "a finite number")


def require_latitude(xp, lat_deg) -> None:
    require(xp, "lat_deg", lat_deg, abs(lat_deg) <= 90, "between -90 and 90 degrees")


def require_positive(xp, name: str, value) -> None:
    require(xp, name, value, value > 0, "a finite number > 0")
    require_finite(xp, name, value)


def sincos_deg(xp, angle_deg):
    """(sin, cos) of an angle in degrees, exact at every multiple of 90°.

    The angle is reduced to the nearest quadrant first, so sin(180°) is 0 and
    cos(90°) is 0 rather than 1e-16: a launch due north has no east component,
    and the equator has no vertical component of ω.
    """
    quadrant = xp.floor(angle_deg / 90.0 + 0.5)
    rest = xp.radians(angle_deg - 90.0 * quadrant)
    s, c = xp.sin(rest), xp.cos(rest)
    q = quadrant % 4
    sin_out = xp.where(q == 0, s, xp.where(q == 1, c, xp.where(q == 2, -s, -c)))
    cos_out = xp.where(q == 0, c, xp.where(q == 1, -s, xp.where(q == 2, -c, s)))
    return sin_out, cos_out
