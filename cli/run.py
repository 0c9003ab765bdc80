"""Running a numeric command: read, compute, draw, write — in that order, through one
pipeline (:func:`write`) for a single case, a sweep and the blocks of an ``--input``
batch alike.

A picture for ``--save`` is written before anything is printed, so a file
problem is a clean exit-2 error with nothing on stdout; ``--plot`` draws after
the table. Warnings go to stderr once each, with how many cases they apply to.
"""

from __future__ import annotations

import sys

from rotframe import evaluate
from rotframe.errors import InputError
from rotframe.limits import MAX_PICTURE_CASES, MAX_TABLE_CASES, MAX_TABLE_ROWS


def texts_of(declaration, given: dict) -> dict:
    """What :func:`run_numeric` reads: every option of the declaration by name, its text
    or None, an on/off option "yes" or None (``given``: the texts and on/off values typed)."""
    from rotframe.declare import FLAG

    texts = {}
    for option in declaration.options:
        value = given.get(option.name)
        texts[option.name] = ("yes" if value else None) if option.kind is FLAG else value
    return texts


def run_numeric(declaration, texts: dict, output) -> int:
    if output.input_file is not None:
        from .batch import reports

        return write(declaration, reports(declaration, texts, output.input_file), output, batch=True)
    values = evaluate.parse(declaration, texts)
    _refuse_a_table_too_large(declaration, values, output)
    return write(declaration, [evaluate.evaluate(declaration, values)], output)


def _refuse_a_table_too_large(declaration, values, output) -> None:
    """A sweep of more cases than a table or a picture can take is refused before it is
    computed (2,000,000 cases drawn as a table took 1.5 GB and minutes, and printed nothing)."""
    if output.format != "table" and not output.pictures:
        return
    swept = evaluate.swept_names(declaration, values)
    if not swept:
        return  # one case
    count = 1
    for name in swept:
        count *= len(values.values[name])
    limit, what = ((MAX_PICTURE_CASES, "a picture (--plot, --save)") if output.pictures else
                   (MAX_TABLE_CASES, "a table"))
    if count > limit:
        raise InputError(declaration.option(swept[0]).flag,
                         f"{count} cases are too many for {what} (at most {limit}); use --csv, --json or --plain "
                         "for them" + (", without --plot/--save" if output.pictures else ""))


def show(report, output, out=None, err=None) -> int:
    """Write one report (``history`` computes one)."""
    return write(report.command, [report], output, batch=report.batch, out=out, err=err)


def write(command, reports, output, batch: bool = False, out=None, err=None) -> int:
    """Write the reports of one invocation in the chosen format, with the picture and the
    warnings: machine formats stream report by report (a batch's blocks as they are
    computed); a table or a picture needs them all, so a batch's blocks are held
    (at most MAX_TABLE_ROWS rows) and shown as one. Exit status 1 if a row failed."""
    from .render import Writer, warn_summary

    out = out or sys.stdout
    err = err or sys.stderr
    whole = output.format == "table" or output.pictures
    writer, held, rows, status = None, [], 0, 0
    for report in reports:
        status = status or (1 if report.errors else 0)
        if whole:
            held.append(report)
            rows += report.count + len(report.errors)
            if batch and rows > MAX_TABLE_ROWS:
                raise InputError("--input", f"more than {MAX_TABLE_ROWS} rows are too many for a table or a "
                                            "picture; use --csv, --json or --plain")
            continue
        if writer is None:
            writer = Writer(output.format, out, command.name, report.keys(), batch, report.carried_names)
        writer.write(report)
    if held:
        report = held[0] if len(held) == 1 else evaluate.Report.merged(command, held)
        writer = Writer(output.format, out, command.name, report.keys(), batch, report.carried_names)
        _draw_and_write(report, output, writer, out, err)
    elif writer is None:  # an --input file without a data line
        writer = Writer(output.format, out, command.name, command.keys(), batch)
        if output.pictures:
            nothing_to_draw(command.name, output, err)
        if output.format == "csv":
            writer.header()
    warn_summary(writer, err)
    return status


def _draw_and_write(report, output, writer, out, err) -> None:
    figure = None
    movie = getattr(output, "save_format", None) in ("gif", "mp4")
    if movie and report.count:
        from rotframe import animation

        from .plots import save_movie

        film = animation.movie_for(report, output.fps, output.seconds)
        save_movie(film, output.save, output.save_format, output.force, output.dpi)
        err.write(f"rotframe {report.command.name}: wrote {output.save} ({film.frames} frames at {film.fps} "
                  "a second)\n")
    if (output.plot or (output.save is not None and not movie)) and report.count:
        from rotframe.figures import figure_for

        figure = figure_for(report)
        if not figure.panels:
            figure = None
    if output.pictures and figure is None and not (movie and report.count):
        nothing_to_draw(report.command.name, output, err)
    if output.save is not None and figure is not None and not movie:
        from .plots import save

        save(figure, output.save, output.save_format, output.force, output.dpi, talk=output.talk)
        err.write(f"rotframe {report.command.name}: wrote {output.save}\n")
    if output.format == "table":
        from .render import write_table

        write_table(report, out, output.digits)
        writer.count(report)
    else:
        writer.write(report)
    if output.plot and figure is not None:
        from .plots import terminal

        out.write(terminal(figure, out))


def nothing_to_draw(name: str, output, err) -> None:
    asked = " and ".join(f for f, wanted in (("--save", output.save is not None), ("--plot", output.plot)) if wanted)
    err.write(f"rotframe {name}: note: nothing to draw, no case was computed: {asked} skipped\n")
