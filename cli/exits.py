"""How a run of ``rotframe`` ends: the one error path of the Typer app and of the
one-liner's fast path alike (exit statuses: :mod:`rotframe.errors`).

Bad input is one line on stderr naming the option, exit status 2; a closed pipe is a
quiet exit 1; Ctrl-C a quiet exit 130; a full disk says so, exit 1; an internal failure is one line (the
traceback with ``--debug``), exit 1. Imports no Typer.
"""

from __future__ import annotations

import errno
import os
import sys

from rotframe.errors import INTERNAL_EXIT, INTERRUPTED_EXIT, USAGE_EXIT, InputError


def guarded(call, args, prog_name: str, debug: bool):
    """Run ``call()`` (one invocation with the words ``args``) and end the process as
    described above, with its return value as the exit status when it is an int."""
    try:
        rv = call()
    except InputError as error:
        fail(command_name(args), str(error))
    except BrokenPipeError:
        quiet_broken_pipe()
    except OSError as error:
        if error.errno not in _WRITE_ERRORS:
            _internal_error(error, prog_name, debug)
        _write_failed(error, prog_name)
    except Exception as error:  # an internal failure, not the user's
        _internal_error(error, prog_name, debug)
    except KeyboardInterrupt:  # Ctrl-C: 128 + SIGINT, quietly, as Typer ends it in the Typer app
        sys.exit(INTERRUPTED_EXIT)
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        quiet_broken_pipe()
    except OSError as error:
        _write_failed(error, prog_name)
    sys.exit(rv if isinstance(rv, int) else 0)


def _internal_error(error: Exception, prog_name: str, debug: bool):
    """An internal failure, not the user's: one line, or the traceback with --debug."""
    if debug:
        raise error
    sys.stderr.write(f"{prog_name}: internal error: {type(error).__name__}: {error} "
                     "(run again with --debug for the traceback)\n")
    sys.exit(INTERNAL_EXIT)


_WRITE_ERRORS = {getattr(errno, name) for name in ("ENOSPC", "EDQUOT", "EFBIG", "EIO") if hasattr(errno, name)}


def _write_failed(error: OSError, prog_name: str):
    """The output could not be written (a full disk, /dev/full): say so, exit 1."""
    sys.stderr.write(f"{prog_name}: error: cannot write the output: {error.strerror or error}\n")
    quiet_broken_pipe()


def command_name(args) -> str | None:
    for arg in args:
        if not arg.startswith("-"):
            return arg
    return None


def fail(command, message, prefix=None):
    head = prefix or ("rotframe " + command if command else "rotframe")
    from .render import for_stream

    sys.stderr.write(for_stream(f"{head}: error: {' '.join(map(cut, str(message).split()))}\n", sys.stderr))
    sys.exit(USAGE_EXIT)


MAX_WORD = 100  # characters of one word of a message: a pasted 10⁵-character value is quoted cut


def cut(word: str) -> str:
    """A word of an error message, cut when it is a long value echoed back (a command name,
    --digits' text): its start, and how long it was."""
    if len(word) <= MAX_WORD:
        return word
    return f"{word[:60]}... ({len(word)} characters)"


def quiet_broken_pipe():
    # The reader went away (`rotframe … | head`): stop quietly, with status 1 as
    # Python documents for EPIPE (and as Rich and Typer do on their own).
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass
    sys.exit(INTERNAL_EXIT)
