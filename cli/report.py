"""What a command hands to the renderer: the cases, their results and warnings.

A command parses its options into :class:`Inputs` (each value a float, or a
list for a sweep), expands sweeps into every combination with
:func:`expand`, calls the core once, and returns a :class:`Report`. Nothing
here prints.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from .errors import InputError
from .parsing import MAX_CASES


def expand(named_values: dict[str, Any]) -> tuple[dict[str, Any], int, list[str]]:
    """Cartesian product of the swept values, first option varying slowest.

    Returns the values (floats when nothing is swept, else flat NumPy arrays of
    equal length), the number of cases and the names that were swept.
    """
    swept = [name for name, value in named_values.items() if isinstance(value, list)]
    if not swept:
        return dict(named_values), 1, []
    import numpy as np

    sizes = [len(named_values[name]) for name in swept]
    count = 1
    for size in sizes:
        count *= size
    if count > MAX_CASES:
        raise InputError("sweep", f"the swept options make {count} cases; at most {MAX_CASES} are allowed")
    grids = np.meshgrid(*(np.asarray(named_values[name], dtype=float) for name in swept), indexing="ij")
    out = {}
    for name, value in named_values.items():
        if name in swept:
            out[name] = grids[swept.index(name)].ravel()
        else:
            out[name] = np.full(count, value, dtype=float)
    return out, count, swept


@dataclass(frozen=True)
class Check:
    """A validity warning: ``when`` (bool or bool array) and a message template
    that may use ``{value}`` (the column ``key`` of that case)."""

    when: Any
    template: str
    key: str | None = None


@dataclass(frozen=True)
class Row:
    """One line of the people's table: a quantity in up to three models."""

    label: str
    fmt: Callable
    first: str | None = None
    second: str | None = None
    exact: str | None = None


@dataclass
class Report:
    command: str
    title: str
    model: str
    columns: dict[str, Any]  # JSON key → float/str, or a sequence with one value per case
    count: int
    swept: list[str] = field(default_factory=list)
    checks: list[Check] = field(default_factory=list)
    inputs: list[tuple[str, str, Callable]] = field(default_factory=list)  # (label, key, format)
    rows: list[Row] = field(default_factory=list)
    sweep_columns: list[tuple[str, str, Callable]] = field(default_factory=list)
    extra_tables: list[Any] = field(default_factory=list)  # (header, rows) for views of their own
    first_label: str = "1st order in ω"
    second_label: str = "2nd order"

    def value(self, key: str, i: int):
        column = self.columns[key]
        if isinstance(column, (str, float, int, bool)) or column is None:
            return column
        item = column[i]
        return item.item() if hasattr(item, "item") else item

    def warnings(self, i: int) -> list[str]:
        out = []
        for check in self.checks:
            when = check.when
            hit = bool(when) if isinstance(when, bool) or not hasattr(when, "__len__") else bool(when[i])
            if hit:
                value = self.value(check.key, i) if check.key else None
                out.append(check.template.format(value=value))
        return out

    def record(self, i: int) -> dict[str, Any]:
        return {key: self.value(key, i) for key in self.columns}
