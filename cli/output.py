"""The output options every numeric command shares, declared once as data, and
:class:`Output`, one invocation's choice of them.

This module imports neither Typer nor ``typing``: the one-liner's fast path
(:mod:`rotframe.cli.entry`) reads the same options without building a Typer
command; :mod:`rotframe.cli.numeric` turns them into Typer options.
"""

from __future__ import annotations

from rotframe.errors import InputError

# (parameter, value kind, default, flag, settings): kind "switch" (an on/off flag),
# "int", "float" or "text" (an optional text).
OUTPUT = (
    ("json_output", "switch", False, "--json", dict(help="JSON Lines: one object per case, SI keys, full precision.")),
    ("csv_output", "switch", False, "--csv", dict(help="CSV: a header line, one line per case.")),
    ("plain_output", "switch", False, "--plain", dict(help="key<TAB>value lines, a blank line between cases.")),
    ("digits", "int", 3, "--digits", dict(min=1, max=17, metavar="N", help="Significant digits in tables.")),
    ("input_file", "text", None, "--input", dict(
        metavar="FILE",
        help="Batch: CSV (comma, semicolon or tab) with a header, JSON Lines or a JSON array (- for stdin); "
             "columns named after the options (height, lat, …), units allowed; other columns are carried "
             "through. One output record per data line.")),
)
PICTURES = (
    ("plot", "switch", False, "--plot", dict(help="Draw the result in the terminal.")),
    ("save", "text", None, "--save", dict(
        metavar="FILE",
        help="Write a picture: FILE.png, .svg or .pdf; FILE.gif (or .mp4 where ffmpeg is installed) animates it.")),
    ("force", "switch", False, "--force", dict(help="Let --save overwrite a file.")),
    ("dpi", "int", None, "--dpi", dict(
        min=50, max=600, metavar="DPI",
        help="Resolution of --save images: default 110 (150–200 for a projector), 80 for an animation.")),
    ("fps", "int", None, "--fps", dict(min=1, max=60, metavar="N", show_default="20",
                                       help="Frames per second of a --save FILE.gif or .mp4.")),
    ("seconds", "float", None, "--seconds", dict(
        min=0.5, max=120.0, metavar="S", show_default="6",
        help="Length of a --save FILE.gif or .mp4 in seconds; each frame says the time scale.")),
    ("talk", "switch", False, "--talk", dict(help="Pictures for a projector: large fonts, thick lines (with --save).")),
)


class Output:
    """The output options of one invocation."""

    def __init__(self, json_output=False, csv_output=False, plain_output=False, digits=3, input_file=None,
                 plot=False, save=None, force=False, dpi=None, fps=None, seconds=None, talk=False):
        chosen = [flag for flag, on in (("json", json_output), ("csv", csv_output), ("plain", plain_output)) if on]
        if len(chosen) > 1:
            raise InputError("--" + chosen[1], "choose one of --json, --csv and --plain")
        self.format = chosen[0] if chosen else "table"
        self.digits, self.input_file, self.plot, self.save, self.force, self.dpi = \
            digits, input_file, plot, save, force, dpi
        self.talk = talk
        self.save_format = None
        self.fps, self.seconds = fps, seconds
        if plot and chosen:
            raise InputError("--plot", f"draws for people; it cannot share stdout with --{chosen[0]} "
                                       "(use --save FILE for a picture)")
        if plot:
            from .plots import require_library

            require_library("plotext", "--plot")
        if save is not None:
            from .plots import check_save_path, require_library

            require_library("matplotlib", "--save")
            self.save_format = check_save_path(save, force)
        if (fps is not None or seconds is not None) and self.save_format not in ("gif", "mp4"):
            flag = "--fps" if fps is not None else "--seconds"
            raise InputError(flag, "times an animation: use it with --save FILE.gif (or .mp4)")
        if self.dpi is None and save is not None:
            from rotframe.animation import DEFAULT_DPI as MOVIE_DPI
            from rotframe.figures import DEFAULT_DPI

            self.dpi = MOVIE_DPI if self.save_format in ("gif", "mp4") else DEFAULT_DPI
        if self.save_format in ("gif", "mp4"):
            from rotframe.animation import frame_count

            frame_count(fps, seconds)  # refused before anything is computed

    @property
    def pictures(self) -> bool:
        return self.plot or self.save is not None
