"""The ``rotframe`` console script and ``python -m rotframe``: a numeric one-liner's
fast path, and the Typer app for everything else.

A numeric command given only its own options and an output format —
``rotframe fall --height 100 --lat 45 --json`` — is read here against the same
declaration, then computed and written by the same pipeline as in the Typer app
(:func:`rotframe.cli.run.run_numeric`, errors through
:func:`rotframe.cli.exits.guarded`), without importing Typer. Measured on a
non-editable install: importing Typer and the Click it vendors is about 60 ms of
such a call's 105 ms, and building a 16-option command from its signature 3–4 ms
more; a loop of one-liners in a shell script pays that on every line.

Every other call goes to the Typer app (:mod:`rotframe.cli.app`), which stays the
reference: help and completion, pictures, ``--input``, ``--debug``, a word that is
not an option (a unit that lost its quotes), an option given twice or without its
value, an option's value that starts with "-" and is not a number, anything
unknown. tests/test_entry.py runs the fast path's calls both ways and compares
their bytes and exit statuses.
"""

from __future__ import annotations

import os
import sys

from rotframe.registry import BY_NAME

from ._startup import COMPLETE_VAR, prepare_streams
from .output import OUTPUT


def main():
    """Console-script entry point."""
    prepare_streams()
    args = sys.argv[1:]
    planned = plan(args)
    if planned is None:
        from .app import app

        app()
        return
    declaration, given, settings = planned
    from .exits import guarded
    from .output import Output
    from .run import run_numeric, texts_of

    guarded(lambda: run_numeric(declaration, texts_of(declaration, given), Output(**settings)), args, "rotframe",
            debug=False)


def plan(args):
    """``(declaration, given, output settings)`` of a call the fast path takes: ``given``
    maps option names to their texts (``True`` for an on/off option), the settings are
    :class:`rotframe.cli.output.Output`'s. None for a call the Typer app must read."""
    if not args or COMPLETE_VAR in os.environ:
        return None
    entry = BY_NAME.get(args[0])
    if entry is None or entry.kind != "numeric":
        return None
    from rotframe import commands
    from rotframe.declare import FLAG

    declaration = commands.get(args[0])
    options = {option.flag: option for option in declaration.options}
    switches = {flag: name for name, kind, _default, flag, _settings in OUTPUT if kind == "switch"}
    digits = {flag: (name, settings["min"], settings["max"])
              for name, kind, _default, flag, settings in OUTPUT if kind == "int"}
    given, settings, seen = {}, {}, set()
    words = iter(args[1:])
    for word in words:
        flag, equals, value = word.partition("=")
        if not flag.startswith("--") or flag in seen:
            return None
        seen.add(flag)
        option = options.get(flag)
        if flag in switches or (option is not None and option.kind is FLAG):
            if equals:
                return None  # Click's "does not take a value"
            if option is None:
                settings[switches[flag]] = True
            else:
                given[option.name] = True
            continue
        if option is None and flag not in digits:
            return None
        if not equals:
            value = next(words, None)
            if value is None or (value.startswith("-") and not _negative_number(value)):
                return None
        if option is not None:
            given[option.name] = value
            continue
        name, low, high = digits[flag]
        if not (value.isascii() and value.isdigit() and low <= int(value) <= high):
            return None  # Click's own message for a count out of its range
        settings[name] = int(value)
    return declaration, given, settings


def _negative_number(text: str) -> bool:
    """'-45', '-.5', '-1e3 m': a value Click takes after its option, as a number's text."""
    return len(text) > 1 and (text[1].isdigit() or (text[1] == "." and text[2:3].isdigit()))
