"""The wheel, not the source tree, works: built, installed into a fresh venv outside
the checkout, and run there (a file missing from the package fails here).

Building and installing take a minute, so it is done once for the module.
"""

import json
import os
import pathlib
import re
import subprocess
import sys
import tarfile
import tomllib
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["version"]


@pytest.fixture(scope="module")
def dist(tmp_path_factory):
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "build", "--sdist", "--wheel", "--outdir", str(out), str(ROOT)],
                   check=True, capture_output=True, timeout=600)
    [wheel] = out.glob("*.whl")
    [sdist] = out.glob("*.tar.gz")
    return wheel, sdist


@pytest.fixture(scope="module")
def installed(dist, tmp_path_factory):
    """A fresh venv, far from the checkout, with the wheel (and the plot extra) installed."""
    wheel, _sdist = dist
    home = tmp_path_factory.mktemp("elsewhere")
    venv = home / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=900)
    subprocess.run([str(venv / "bin" / "pip"), "install", "-q", f"{wheel}[plot]"], check=True, timeout=900,
                   capture_output=True)
    return venv, home


def run_installed(installed, *args, env=None):
    venv, home = installed
    return subprocess.run([str(venv / "bin" / "rotframe"), *args], capture_output=True, text=True, cwd=home,
                          timeout=900, env={"PATH": f"{venv / 'bin'}:/usr/bin:/bin", "NO_COLOR": "1", "HOME": str(home),
                                            **(env or {})})


def test_the_sdist_has_tests_readme_license_and_changelog(dist):
    _wheel, sdist = dist
    names = {name.split("/", 1)[1] for name in tarfile.open(sdist).getnames() if "/" in name}
    assert {"README.md", "LICENSE", "CHANGELOG.md", "pyproject.toml", "tests/test_packaging.py",
            "tests/reference.py", "docs/keys.md"} <= names


def test_the_wheel_has_no_tests_but_its_data(dist):
    wheel, _sdist = dist
    names = zipfile.ZipFile(wheel).namelist()
    assert not [n for n in names if n.startswith("tests/") or "/tests/" in n]
    assert "rotframe/data/experiments.toml" in names and "rotframe/units_table.txt" in names
    assert any(n.endswith("licenses/LICENSE") for n in names)


def test_the_metadata_an_index_shows(dist):
    wheel, _sdist = dist
    metadata = next(zipfile.ZipFile(wheel).read(n).decode() for n in zipfile.ZipFile(wheel).namelist()
                    if n.endswith("METADATA"))
    assert f"Version: {VERSION}" in metadata and "License-Expression: MIT" in metadata
    for classifier in ("Intended Audience :: Education", "Intended Audience :: Science/Research",
                       "Topic :: Scientific/Engineering :: Physics", "Operating System :: OS Independent",
                       "Programming Language :: Python :: 3.11"):
        assert f"Classifier: {classifier}" in metadata
    assert "Keywords:" in metadata and "Project-URL: Documentation" in metadata
    assert "Description-Content-Type: text/markdown" in metadata and "## The physics" in metadata


def test_the_changelog_names_this_release(dist):
    text = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    assert "## [Unreleased]" in text and re.search(rf"## \[{re.escape(VERSION)}\] - \d{{4}}-\d\d-\d\d", text)


def test_the_version_agrees_everywhere(installed):
    venv, home = installed
    assert run_installed(installed, "--version").stdout == f"rotframe {VERSION}\n"
    module = subprocess.run([str(venv / "bin" / "python"), "-m", "rotframe", "--version"], capture_output=True,
                            text=True, cwd=home, timeout=900)
    assert module.stdout == f"rotframe {VERSION}\n"
    api = subprocess.run([str(venv / "bin" / "python"), "-c", "import rotframe; print(rotframe.__version__)"],
                         capture_output=True, text=True, cwd=home, timeout=900)
    assert api.stdout.strip() == VERSION


@pytest.mark.parametrize("args", [
    ["demo"],
    ["fall", "--height", "100ft", "--lat", "45N"],
    ["launch", "--speed", "100", "--angle", "45", "--lat", "45", "--azimuth", "NE"],
    ["launch", "--height", "100", "--lat", "-30", "--json"],
    ["range", "--speed", "300km/h", "--lat", "45", "--angle", "15:75:15", "--csv"],
    ["foucault", "--length", "67", "--lat", "48d51m24sN"],
    ["plumb", "--lat=-90:90:45", "--plain"],
    ["forces", "--lat", "45", "--velocity", "0,100,0", "--mass", "2"],
    ["history", "reich"],
    ["derive", "parabola"],
    ["fall", "--height", "100", "--lat", "45", "--plot"],
])
def test_each_kind_of_command_runs_from_the_wheel(installed, args):
    done = run_installed(installed, *args)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() and "Traceback" not in done.stderr


def test_a_picture_from_the_wheel(installed):
    venv, home = installed
    done = run_installed(installed, "fall", "--height", "100", "--lat", "45", "--save", str(home / "f.png"))
    assert done.returncode == 0 and (home / "f.png").read_bytes()[:4] == b"\x89PNG"


def test_completion_comes_with_the_wheel(installed):
    """No repository needed: the app prints its own completion scripts."""
    for shell, mark in (("bash", "complete -o default -F _rotframe_completion rotframe"), ("zsh", "#compdef rotframe"),
                        ("fish", "complete --command rotframe"), ("pwsh", "Register-ArgumentCompleter")):
        done = run_installed(installed, env={"_ROTFRAME_COMPLETE": f"source_{shell}"})
        assert done.returncode == 0 and mark in done.stdout
    venv, home = installed
    # Typer finds the shell among the caller's parents, as a user's bash is: run it *from* bash (a
    # lone `bash -c CMD` execs CMD in bash's place, and the test's own parents may hold no shell).
    shown = subprocess.run(["bash", "-c", f"'{venv / 'bin' / 'rotframe'}' --show-completion; exit $?"],
                           capture_output=True, text=True, cwd=home, timeout=900)
    assert shown.returncode == 0 and "_rotframe_completion" in shown.stdout
    answer = run_installed(installed, env={"_ROTFRAME_COMPLETE": "complete_bash", "COMP_WORDS": "rotframe his",
                                           "COMP_CWORD": "1"})
    assert answer.stdout.split() == ["history"]


def test_the_python_api_from_the_wheel(installed):
    venv, home = installed
    code = ("import json, rotframe as rf; r = rf.fall(height='100 ft', lat=45); "
            "print(json.dumps({'east': r.east_exact_m, 'heavy': [m for m in ('sympy', 'matplotlib') "
            "if m in __import__('sys').modules]}))")
    done = subprocess.run([str(venv / "bin" / "python"), "-c", code], capture_output=True, text=True, cwd=home,
                          timeout=900)
    result = json.loads(done.stdout)
    assert result["east"] > 0 and result["heavy"] == []


def test_pipx_installs_the_wheel(dist, tmp_path):
    """The README's other install path: pipx puts `rotframe` on PATH in a venv of its own."""
    wheel, _sdist = dist
    tools = tmp_path / "tools"
    subprocess.run([sys.executable, "-m", "venv", str(tools)], check=True, timeout=900)
    subprocess.run([str(tools / "bin" / "pip"), "install", "-q", "pipx"], check=True, timeout=600, capture_output=True)
    home, bin_dir = tmp_path / "pipx-home", tmp_path / "pipx-bin"
    env = {"PATH": f"{tools / 'bin'}:/usr/bin:/bin", "HOME": str(tmp_path), "PIPX_HOME": str(home),
           "PIPX_BIN_DIR": str(bin_dir), "PIP_CACHE_DIR": os.path.expanduser("~/.cache/pip")}
    done = subprocess.run([str(tools / "bin" / "pipx"), "install", f"{wheel}[plot]"], env=env, capture_output=True,
                          text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    version = subprocess.run([str(bin_dir / "rotframe"), "--version"], capture_output=True, text=True, timeout=900,
                             cwd=tmp_path)
    assert version.stdout == f"rotframe {VERSION}\n"
