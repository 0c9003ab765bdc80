"""The one error type the command line raises for bad input (exit status 2)."""

from __future__ import annotations

USAGE_EXIT = 2
INTERNAL_EXIT = 1
INTERRUPTED_EXIT = 130  # Ctrl-C: 128 + SIGINT, as Typer ends it


class InputError(ValueError):
    """Bad input: printed as one line naming the option, exit status 2."""

    def __init__(self, option: str, message: str):
        super().__init__(f"{option}: {message}")
        self.option = option
        self.message = message
