"""The numeric commands' Typer callbacks, built from their declarations, and the one
stack of output options they share (:data:`OUTPUT_OPTIONS`, as sqlite-utils stacks its
``output_options``; ``history`` uses it too)."""

from __future__ import annotations

import inspect
from typing import Annotated, Optional

import typer

from .output import OUTPUT, PICTURES, Output  # noqa: F401  (Output: history's too)


# ── the shared output options (declared once, in rotframe.cli.output) ─────────

_ANNOTATIONS = {"switch": bool, "int": int, "float": float, "text": str}


def _option(name, kind, default, flag, settings):
    annotation = _ANNOTATIONS[kind] if default is not None else Optional[_ANNOTATIONS[kind]]
    return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default,
                             annotation=Annotated[annotation, typer.Option(flag, **settings)])


OUTPUT_OPTIONS = [_option(*spec) for spec in OUTPUT]
PICTURE_OPTIONS = [_option(*spec) for spec in PICTURES]


def numeric_command(name: str):
    """The Typer callback of a numeric command, its signature built from the declaration."""
    from rotframe import commands

    declaration = commands.get(name)
    options = declaration.options
    extra = OUTPUT_OPTIONS + (PICTURE_OPTIONS if declaration.pictures else [])

    from rotframe.declare import FLAG

    renamed = {o.identifier: o.name for o in options}  # --from arrives as from_

    def run(**kwargs):
        output = Output(**{p.name: kwargs.pop(p.name) for p in extra})
        given = {renamed[identifier]: value for identifier, value in kwargs.items()}
        from .run import run_numeric, texts_of

        return run_numeric(declaration, texts_of(declaration, given), output)

    required = set.intersection(*(set(v.requires) for v in declaration.variants))
    parameters = []
    for option in options:
        if option.kind is FLAG:
            parameters.append(inspect.Parameter(option.identifier, inspect.Parameter.KEYWORD_ONLY, default=False,
                                                annotation=Annotated[bool, typer.Option(option.flag, help=option.help)]))
            continue
        shown = option.default if option.default is not None else option.default_help
        help_text = option.help + (" Required." if option.name in required else "")
        parameters.append(inspect.Parameter(
            option.identifier, inspect.Parameter.KEYWORD_ONLY, default=None,
            annotation=Annotated[Optional[str], typer.Option(
                option.flag, metavar=option.metavar, help=help_text, show_default=shown or False,
                autocompletion=option.complete)]))
    run.__signature__ = inspect.Signature(parameters + extra)
    run.__annotations__ = {p.name: p.annotation for p in run.__signature__.parameters.values()}
    run.__name__ = f"{name}_command"
    return run, dict(help=declaration.help, epilog=f"Example: {declaration.example}")
