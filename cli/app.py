"""The ``rotframe`` command line: Typer commands generated from the declarations.

Each numeric command's options come from its declaration
(:mod:`rotframe.commands`), plus one shared stack of output options
(:mod:`rotframe.cli.numeric`).
Every option arrives as text; :mod:`rotframe.evaluate` reads, checks and
computes it. Bad input of any kind ends in one line on stderr naming the
option, exit status 2 (:class:`RotframeGroup` and :mod:`rotframe.cli.exits`, the
one error path); an internal failure is exit status 1 (the traceback with ``--debug``).

Commands are built when first asked for (Click's lazy-group pattern), so a
one-liner builds only its own. The console script (:mod:`rotframe.cli.entry`) reads
a plain numeric one-liner without Typer and runs this :data:`app`, which the tests
drive, for everything else.
"""

from __future__ import annotations

import sys
from typing import Annotated

import typer
from typer.core import TyperGroup

from rotframe.registry import NAMES as NUMERIC, ORDER
from rotframe.errors import INTERNAL_EXIT, USAGE_EXIT, InputError

from . import _startup
from .exits import command_name, fail, guarded

HELP = ("Dynamics on the rotating Earth: Coriolis deflection of falling and thrown bodies, projectiles, the Foucault "
        "pendulum, the plumb line and fictitious forces. Local frame: x south, y east, z up.")


class RotframeGroup(TyperGroup):
    """The app's group: builds commands on demand and owns the one error path."""

    def list_commands(self, ctx):
        return list(ORDER)

    def get_command(self, ctx, name):
        if name not in self.commands and name in ORDER:
            self.commands[name] = _startup.build(name, ctx)
        return self.commands.get(name)

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        args = list(sys.argv[1:] if args is None else args)
        _startup.bound_columns()
        debug = "--debug" in args
        args = [a for a in args if a != "--debug"]
        prog_name = prog_name or "rotframe"
        if _startup.completing():
            _startup.unwrapped_completion()
        if not args and complete_var is None and not _startup.completing():
            # A usage error (exit 2): the help goes to stderr, not to the output (Rich's help
            # prints itself on sys.stdout, so that is stderr while it is made).
            stdout, sys.stdout = sys.stdout, sys.stderr
            try:
                with self.make_context(prog_name, ["--help"], resilient_parsing=True) as ctx:
                    sys.stderr.write(ctx.get_help() + "\n")
            finally:
                sys.stdout = stdout
            sys.exit(USAGE_EXIT)
        def call():
            _check_stray_words(args)
            try:
                return super(RotframeGroup, self).main(args=args, prog_name=prog_name, complete_var=complete_var,
                                                       standalone_mode=False, **extra)
            except typer.TyperException as error:  # Click's usage errors (vendored by Typer) derive from it
                if getattr(error, "exit_code", 1) != USAGE_EXIT:
                    fail(command_name(args), error.format_message())
                fail(None, _usage_message(error, args), prefix=_command_path(error, prog_name, args))
            except typer.Abort:
                sys.stderr.write(f"{prog_name}: aborted\n")
                sys.exit(INTERNAL_EXIT)

        guarded(call, args, prog_name, debug)


def _command_path(error, prog_name: str, args) -> str:
    """'rotframe fall' for an error in fall's options (Click gives some, like a missing
    value, the group's context)."""
    ctx = getattr(error, "ctx", None)
    path = ctx.command_path if ctx is not None else prog_name
    name = command_name(args)
    if path == prog_name and name in ORDER:
        return f"{prog_name} {name}"
    return path


def _usage_message(error, args) -> str:
    """Click's message, with one suggestion for an unknown option or command (not a list)."""
    import difflib

    command = command_name(args)
    if command is not None and command not in ORDER and error.format_message().startswith("No such command"):
        near = difflib.get_close_matches(command, ORDER, n=1, cutoff=0.6)
        return (f"no such command {command!r}" + (f"; did you mean {near[0]!r}?" if near else "")
                + f" (the commands: {', '.join(ORDER)})")
    name = getattr(error, "option_name", None)
    if name is not None and hasattr(error, "possibilities"):
        ctx = getattr(error, "ctx", None)
        flags = [f for p in (ctx.command.params if ctx else []) for f in p.opts if f.startswith("--")]
        near = difflib.get_close_matches(name, flags, n=1, cutoff=0.6)
        return f"no such option {name}" + (f"; did you mean {near[0]}?" if near else "")
    if name is not None and error.format_message().endswith("requires an argument."):
        return f"{name}: expected a value after it"
    return error.format_message()


def _check_stray_words(args) -> None:
    """``--height 100 ft``: a word after an option's value is almost always a unit
    that lost its quotes; say so instead of Click's "unexpected extra argument"."""
    name = command_name(args)
    if name not in NUMERIC:
        return
    from rotframe import commands

    flags = {o.flag for o in commands.get(name).options} | {"--save", "--input", "--digits", "--dpi"}
    words = args[args.index(name) + 1:]
    for n, word in enumerate(words):
        if n and not word.startswith("-") and words[n - 1] not in flags and n >= 2 and words[n - 2] in flags:
            flag, value = words[n - 2], words[n - 1]
            raise InputError(flag, f"unexpected {word!r} after {flag} {value}: write {flag} {value}{word} "
                                   f"or quote it, {flag} '{value} {word}'")


def _version(value: bool):
    if value:
        from rotframe import __version__

        sys.stdout.write(f"rotframe {__version__}\n")
        raise typer.Exit()


def _root(
    version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                          help="Print the version and exit.")] = False,
    debug: Annotated[bool, typer.Option("--debug", help="Show the traceback of an internal error.")] = False,
):
    """rotframe: calculator for dynamics in rotating frames."""


app = typer.Typer(cls=RotframeGroup, name="rotframe", help=HELP if _startup.unicode_stdout() else HELP.replace("—", "-"), pretty_exceptions_enable=False,
                  add_completion=True, context_settings={"help_option_names": ["-h", "--help"]},
                  rich_markup_mode=None if not _startup.unicode_stdout() else "rich")
app.callback()(_root)


def main():
    """Console-script entry point."""
    _startup.prepare_streams()
    app()
