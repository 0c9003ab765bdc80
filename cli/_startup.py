"""What keeps a one-liner fast and any terminal working, in one place.

- A plain numeric one-liner does not reach Typer at all (:mod:`rotframe.cli.entry`).
- Otherwise commands are built on first use (:func:`build`): a ``rotframe fall …`` call
  imports and builds only ``fall``. Measured on a non-editable install: building
  one command takes 0.2–4 ms (declaration import, Typer's signature to Click
  parameters), all nine 11.7 ms, against a whole one-liner of about 70 ms.
- TAB on the first word (``rotframe f<TAB>``) needs only names and one-line
  help: it gets stand-in commands without options (0.05 ms for all nine), so no
  declaration is imported (benchmarks/run.py, "completion", keeps it within
  1.25× of a minimal Typer app's TAB).
- A stream that cannot encode rotframe's symbols (``PYTHONIOENCODING=ascii``,
  ``LC_ALL=C``) gets them spelled in ASCII by an encoding error handler
  instead of a UnicodeEncodeError (:func:`prepare_streams`).
"""

from __future__ import annotations

import codecs
import os
import sys

from rotframe.limits import MAX_COLUMNS  # imports nothing
from rotframe.registry import SHORT_HELP  # each command's one-line help; imports nothing

COMPLETE_VAR = "_ROTFRAME_COMPLETE"
ERROR_HANDLER = "rotframe-ascii"


def completing() -> bool:
    return COMPLETE_VAR in os.environ


def unwrapped_completion() -> None:
    """Keep each completion's description on one line: Typer renders it with Rich at the
    terminal's width, 80 columns when a shell captures the output, which broke a long
    help (``fall``'s) in two. This process only answers the shell, then exits."""
    os.environ["COLUMNS"] = str(1 << 16)


def _completing_first_word() -> bool:
    """Whether a shell asks to complete the command name itself."""
    if not completing():
        return False
    if os.environ[COMPLETE_VAR].endswith("bash"):  # not COMP_WORDS: bound_columns sets it for every shell
        words = os.environ["COMP_WORDS"].split()
        cword = os.environ.get("COMP_CWORD", "")
        cword = int(cword) if _is_int(cword) else len(words) - 1
        return cword <= 1
    line = os.environ.get("_TYPER_COMPLETE_ARGS", "")  # zsh, fish, PowerShell
    words = line.split()
    return len(words) <= 1 or (len(words) == 2 and not line.endswith(" "))


def build(name: str, ctx=None):
    """The Click command ``name``, built from its declaration (or a stand-in for TAB)."""
    import typer

    if _completing_first_word():
        return spelled(typer.core.TyperCommand(name, help=SHORT_HELP[name], short_help=SHORT_HELP[name]))
    from rotframe.registry import BY_NAME

    if BY_NAME[name].kind == "numeric":
        from .numeric import numeric_command

        callback, settings = numeric_command(name)
    else:
        from . import other_commands

        callback, settings = other_commands.command(name)
    one = typer.Typer(add_completion=False, pretty_exceptions_enable=False,
                      rich_markup_mode=None if not unicode_stdout() else "rich",
                      context_settings={"help_option_names": ["-h", "--help"]})
    one.command(name, **settings)(callback)
    return spelled(typer.main.get_command(one))


def spelled(click_command):
    """The command with its help texts in ASCII when stdout cannot show Unicode."""
    if unicode_stdout():
        return click_command
    from .terminal import to_ascii

    for attribute in ("help", "short_help", "epilog"):
        if getattr(click_command, attribute, None):
            setattr(click_command, attribute, to_ascii(getattr(click_command, attribute)))
    for parameter in click_command.params:
        if getattr(parameter, "help", None):
            parameter.help = to_ascii(parameter.help)
    return click_command


def unicode_stdout() -> bool:
    from .terminal import supports_unicode

    return supports_unicode(sys.stdout)


def _spell(error: UnicodeEncodeError):
    from .terminal import to_ascii

    return to_ascii(error.object[error.start:error.end]), error.end


def bound_columns() -> None:
    """COLUMNS, which Rich and Click read themselves, at most MAX_COLUMNS; and a COMP_CWORD
    that is not a whole number ('' or 'abc': Click's int() of it was an internal error) is
    the last word's index, the word a shell completes."""
    text = os.environ.get("COLUMNS", "")
    if text.strip().isdigit() and int(text) > MAX_COLUMNS:
        os.environ["COLUMNS"] = str(MAX_COLUMNS)
    if completing():  # a shell's variables that Click reads with os.environ[...]: missing is empty
        for name in ("COMP_WORDS", "_TYPER_COMPLETE_ARGS", "_TYPER_COMPLETE_WORD_TO_COMPLETE"):
            os.environ.setdefault(name, "")
        os.environ.setdefault("COMP_CWORD", "")
    cword = os.environ.get("COMP_CWORD")
    if cword is not None and not _is_int(cword):
        os.environ["COMP_CWORD"] = str(max(len(os.environ.get("COMP_WORDS", "").split()) - 1, 0))


def _is_int(text: str) -> bool:
    try:
        int(text)
    except ValueError:
        return False
    return True


def prepare_streams() -> None:
    """Make the standard streams usable: a closed stderr becomes a sink (warnings are
    then lost, the result is not); a closed stdout ends the call with exit status 1,
    as a write error does; unencodable characters are spelled in ASCII."""
    bound_columns()
    if sys.stderr is None:
        sys.stderr = open(os.devnull, "w", encoding="utf-8")
    if sys.stdout is None:
        sys.stderr.write("rotframe: error: standard output is closed; there is nowhere to write the result\n")
        sys.exit(1)
    try:
        codecs.lookup_error(ERROR_HANDLER)
    except LookupError:
        codecs.register_error(ERROR_HANDLER, _spell)
    from .terminal import supports_unicode

    for stream in (sys.stdout, sys.stderr):
        if stream is not None and not supports_unicode(stream) and hasattr(stream, "reconfigure"):
            try:
                stream.reconfigure(errors=ERROR_HANDLER)
            except (ValueError, OSError):
                pass
