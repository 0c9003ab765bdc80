"""Completion scripts are current, and completion really answers."""

import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import generate_completions  # noqa: E402

ROTFRAME = os.path.join(os.path.dirname(sys.executable), "rotframe")


def test_completion_files_match_a_fresh_generation():
    for name, text in generate_completions.scripts().items():
        assert (ROOT / "completions" / name).read_text(encoding="utf-8") == text, \
            "stale: run `python scripts/generate_completions.py`"


def complete_bash(words: str) -> list[str]:
    env = {**os.environ, "_ROTFRAME_COMPLETE": "complete_bash", "COMP_WORDS": words,
           "COMP_CWORD": str(len(words.split()) - (0 if words.endswith(" ") else 1))}
    done = subprocess.run([ROTFRAME], env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    return done.stdout.split()


def test_commands_complete():
    assert {"fall", "foucault"} <= set(complete_bash("rotframe f"))
    assert "launch" not in complete_bash("rotframe f")


def test_options_and_compass_points_complete():
    assert "--height" in complete_bash("rotframe fall --h")
    assert complete_bash("rotframe launch --azimuth NN") == ["NNE", "NNW"]


def test_the_platforms_complete():
    assert {"turntable"} <= set(complete_bash("rotframe tu"))
    assert "station" in complete_bash("rotframe st")
    assert complete_bash("rotframe turntable --direction s") == ["spinward"]
    assert "--from" in complete_bash("rotframe turntable --fr")


def test_zsh_and_fish_answer_too():
    env = {**os.environ, "_ROTFRAME_COMPLETE": "complete_zsh", "_TYPER_COMPLETE_ARGS": "rotframe fo"}
    zsh = subprocess.run([ROTFRAME], env=env, capture_output=True, text=True, timeout=900).stdout
    assert "foucault" in zsh and "forces" in zsh
    env = {**os.environ, "_ROTFRAME_COMPLETE": "complete_fish", "_TYPER_COMPLETE_ARGS": "rotframe pl",
           "_TYPER_COMPLETE_FISH_ACTION": "get-args"}
    fish = subprocess.run([ROTFRAME], env=env, capture_output=True, text=True, timeout=900).stdout
    assert fish.startswith("plumb")


def test_derive_systems_complete():
    assert complete_bash("rotframe derive ") == ["rotating", "meridian", "parabola", "fall", "launch"]
    assert complete_bash("rotframe derive pa") == ["parabola"]


def _first_word_descriptions(shell: str) -> dict[str, str]:
    """What TAB on `rotframe <TAB>` shows beside each command, in ``shell``."""
    env = {**os.environ, "_ROTFRAME_COMPLETE": f"complete_{shell}", "_TYPER_COMPLETE_ARGS": "rotframe ",
           "_TYPER_COMPLETE_FISH_ACTION": "get-args", "COLUMNS": "80"}
    out = subprocess.run([ROTFRAME], env=env, capture_output=True, text=True, timeout=900).stdout
    if shell == "fish":
        return dict(line.split("\t", 1) for line in out.splitlines())
    import re

    return {name: text.replace("\\\\:", ":").replace("''", "'") for name, text in re.findall(r'"([a-z]+)":"((?:[^"\\]|\\.)*)"', out)}


def _help_summary(name: str) -> str:
    """The first paragraph of `rotframe NAME --help`, from the command the app builds."""
    from typer.testing import CliRunner

    from rotframe.cli.app import app

    result = CliRunner().invoke(app, [name, "--help"], env={"COLUMNS": "10000"})
    assert result.exit_code == 0, result.output
    lines = [line.strip(" │") for line in result.output.splitlines()]
    start = next(n for n, line in enumerate(lines) if line.startswith("Usage:")) + 1
    while not lines[start].strip():
        start += 1
    end = start
    while end < len(lines) and lines[end].strip() and not lines[end].startswith("╭"):
        end += 1
    return " ".join(" ".join(lines[start:end]).split())


def test_every_commands_completion_text_is_its_help_summary():
    """The TAB description of each command is the summary its --help prints, for every
    command in the registry, in zsh and fish, on one line (Typer wraps at 80 columns
    when a shell captures it: fall's was cut in two)."""
    from rotframe.registry import REGISTRY

    for shell in ("zsh", "fish"):
        shown = _first_word_descriptions(shell)
        assert list(shown) == [entry.name for entry in REGISTRY], shell
        for entry in REGISTRY:
            assert "\n" not in shown[entry.name]
            assert shown[entry.name] == _help_summary(entry.name) == entry.help, (shell, entry.name)
