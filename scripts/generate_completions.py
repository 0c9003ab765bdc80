"""Write the shell completion scripts in completions/ from the installed app.

Run after changing commands or options:  python scripts/generate_completions.py
(tests/test_completions.py fails when the files are stale). Each script is the
hook Typer generates; it asks `rotframe` itself for the candidates at TAB time,
so option values (compass points for --azimuth) complete too.
"""

from __future__ import annotations

import pathlib
import sys

from typer._completion_shared import get_completion_script

PROG = "rotframe"
COMPLETE_VAR = "_ROTFRAME_COMPLETE"
FILES = {"bash": "rotframe.bash", "zsh": "_rotframe", "fish": "rotframe.fish", "pwsh": "rotframe.ps1"}


def scripts() -> dict[str, str]:
    return {name: get_completion_script(prog_name=PROG, complete_var=COMPLETE_VAR, shell=shell) + "\n"
            for shell, name in FILES.items()}


def main(directory: pathlib.Path) -> None:
    directory.mkdir(exist_ok=True)
    for name, text in scripts().items():
        (directory / name).write_text(text, encoding="utf-8")
        print(f"wrote {directory / name}")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent
         / "completions")
