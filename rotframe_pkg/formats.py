"""Formatters: an SI value in, readable text out ("1.55 cm east", "16.42 s").

Each formatter is a pure function ``fmt(value, digits) -> str`` of the value it
is given (and the number of significant digits), so the same declaration
formats a table cell, a sweep column and a notebook display. A value that is
missing (None) or not a number (NaN: no result) shows as "—".
"""

from __future__ import annotations

import math
from collections.abc import Callable

Formatter = Callable[[object, int], str]

DEFAULT_DIGITS = 3
MISSING = "—"


def _absent(value) -> bool:
    return value is None or value != value  # None, or NaN (the one value unequal to itself)


def significant(value: float, digits: int) -> str:
    """``value`` to ``digits`` significant digits, without exponent for ordinary sizes."""
    if value is None or value != value:
        return MISSING
    if value == 0:
        return "0"
    if not math.isfinite(value):
        return "∞" if value > 0 else "−∞"
    text = f"{value:.{digits - 1}e}"
    exponent = int(text[text.index("e") + 1:])  # the rounded value's: 9.9996 → 1.000e+01 moves up a decade
    if exponent >= 6 or exponent < -4:
        return text
    return f"{value:.{max(digits - 1 - exponent, 0)}f}"


#: The ladder of length units a length is shown in (tables and figures alike), largest first.
LENGTH_UNITS = ((1e3, "km"), (1.0, "m"), (1e-2, "cm"), (1e-3, "mm"), (1e-6, "µm"), (1e-9, "nm"))


def length(value: float, digits: int) -> str:
    """A length in the unit that suits it: 0.0155 → '1.55 cm'."""
    if _absent(value):
        return MISSING
    if value == 0 or not math.isfinite(value):
        return f"{significant(value, digits)} m"
    size = abs(value)
    # The largest unit in which the size shows as at least 1: the first whose ratio is ≥ 1,
    # or the one before it if its ratio, just under 1, rounds up to 1 (0.9996 km → 1.00 km).
    previous = None
    for factor, unit in LENGTH_UNITS:
        ratio = size / factor
        if ratio >= 1:
            break
        previous = (ratio, factor, unit)
    else:
        factor = None
    if previous is not None and previous[0] >= 0.9 and float(significant(previous[0], digits)) >= 1:
        _ratio, factor, unit = previous
    if factor is None:
        return f"{significant(value, digits)} m"
    return f"{significant(value / factor, digits)} {unit}"


#: The 16 compass points, clockwise from north, 22.5° apart (read by parsing.COMPASS_POINTS too).
COMPASS_16 = ("N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE", "S", "SSW", "SW", "WSW", "W", "WNW", "NW", "NNW")


def compass_point_name(azimuth_deg: float) -> str:
    """Nearest of the 16 compass points: 90 → 'E'."""
    return COMPASS_16[round((azimuth_deg % 360) / 22.5) % 16]


def directed(positive: str, negative: str) -> Formatter:
    """A signed length as magnitude and direction: '1.55 cm east', '3 mm west'; 0 has no direction."""

    def fmt(value, digits: int) -> str:
        if _absent(value):
            return MISSING
        if value == 0 or not math.isfinite(value):
            return length(value, digits)
        return f"{length(abs(value), digits)} {positive if value > 0 else negative}"

    return fmt


def unit(symbol: str) -> Formatter:
    """A number with a fixed unit symbol: '9.79 m/s²'."""
    return lambda value, digits: MISSING if _absent(value) else f"{significant(value, digits)} {symbol}"


def duration(value, digits: int) -> str:
    """Seconds, with hours added from one hour up: '86164 s (23.93 h)'."""
    if _absent(value):
        return MISSING
    if math.isinf(value):
        return "none"
    text = f"{significant(value, max(digits, 4))} s"
    if abs(value) >= 3600:
        text += f" ({significant(value / 3600, max(digits, 4))} h)"
    return text


def hours(value, digits: int) -> str:
    if _absent(value):
        return MISSING
    if math.isinf(value):
        return "none (no precession)"
    return f"{significant(value, max(digits, 4))} h"


def latitude(value, digits: int = 6) -> str:
    """A latitude as typed (up to 6 decimals), hemisphere in words: '33.87° S'."""
    if _absent(value):
        return MISSING
    if value == 0:
        return "0° (equator)"
    text = f"{abs(value):.6f}".rstrip("0").rstrip(".")
    return f"{text}° {'N' if value > 0 else 'S'}"


def degrees(value, digits: int) -> str:
    return MISSING if _absent(value) else f"{significant(value, digits)}°"


def rate_deg_h(value, digits: int) -> str:
    return MISSING if _absent(value) else f"{significant(value, max(digits, 4))} °/h"


def turn(value, digits: int) -> str:
    """A signed turn, clockwise positive seen from above: '271.1° clockwise'."""
    if _absent(value):
        return MISSING
    if value == 0:
        return "0° (no turn)"
    return f"{significant(abs(value), max(digits, 4))}° {'clockwise' if value > 0 else 'counterclockwise'}"


def arcsec(value, digits: int) -> str:
    """A plumb-line angle, signed + when the bob hangs south: '357″ S'."""
    if _absent(value):
        return MISSING
    if value == 0:
        return "0″"
    return f"{significant(abs(value), digits)}″ {'S' if value > 0 else 'N'}"


def text(value, digits: int) -> str:
    return MISSING if value is None else str(value)


def shortest(value: float) -> str:
    """An input as it was given, shortest exact form: 9.8, 100, 7.292115e-05."""
    if _absent(value):
        return MISSING
    text = f"{value:.15g}"
    return "0" if text == "-0" else text


def given(symbol: str = "") -> Formatter:
    """An input in its unit, as given: '9.8 m/s²', '100 m', '45°'."""

    def fmt(value, digits: int) -> str:
        if symbol == "°":
            return shortest(value) + "°"
        return f"{shortest(value)} {symbol}" if symbol else shortest(value)

    return fmt


def azimuth(value, digits: int) -> str:
    return MISSING if _absent(value) else f"{shortest(value)}° ({compass_point_name(value)})"


def given_vector(symbol: str) -> Formatter:
    return lambda vector, digits: ", ".join(shortest(v) for v in vector) + f" {symbol}"


def relative_difference(approx, exact) -> str:
    """|approx/exact − 1| as '3.4e-08'.

    '—' when either is missing, and when the approximation is exactly zero but
    the exact value is not (the effect first appears at a higher order: a
    relative error of 1 would say nothing)."""
    if isinstance(approx, str) or isinstance(exact, str):
        return ""  # words (a sense of rotation) are not compared
    if _absent(approx) or _absent(exact):
        return MISSING
    if exact == 0 or approx == 0:
        return "0" if approx == exact else MISSING
    return f"{abs(approx / exact - 1):.1e}"
