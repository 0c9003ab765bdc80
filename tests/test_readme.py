"""The README is true, run the way a reader runs it.

- Every ```console example runs in plain bash (no pipefail), after the set-up's
  activation, and prints what the README shows.
- Every ```pycon example runs as a doctest.
- The set-up command works as written in a fresh clone, in a shell with nothing on
  PATH that the README did not put there, and leaves `rotframe` on that shell's PATH.
- CI runs the README's test command verbatim.
"""

import doctest
import os
import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import readme_examples  # noqa: E402

README = (ROOT / "README.md").read_text(encoding="utf-8")
EXAMPLES = list(readme_examples.examples(README))


def test_every_command_has_an_example():
    commands = {cmd.split("|")[-1].split()[0] if cmd.startswith("printf") else cmd.split()[1] for cmd, _ in EXAMPLES}
    commands |= {word for cmd, _ in EXAMPLES for word in re.findall(r"rotframe (\w+)", cmd)}
    assert {"fall", "launch", "range", "foucault", "plumb", "forces", "history", "derive"} <= commands
    assert any("| jq" in cmd for cmd, _ in EXAMPLES) and any("--input" in cmd for cmd, _ in EXAMPLES)


@pytest.mark.parametrize("command, shown", EXAMPLES, ids=[cmd for cmd, _ in EXAMPLES])
def test_example_output_matches(command, shown):
    actual = readme_examples.run(command)
    assert readme_examples.same(actual, shown), f"run `python scripts/readme_examples.py` to update:\n{actual}"


def test_examples_run_in_plain_bash_without_pipefail():
    """The exit-status example reports rotframe's own status, as a reader sees it."""
    [(command, shown)] = [(c, s) for c, s in EXAMPLES if "exit status" in c]
    assert "pipefail" not in command and shown.splitlines()[0] == "exit status 1"
    assert readme_examples.run("false | true; echo $?") == "0"  # plain bash, as pasted


def test_number_tolerance_is_only_for_full_precision():
    assert readme_examples.same("0.015523938388818053", "0.01552393838881805")
    assert not readme_examples.same("1.55 cm", "1.56 cm")
    assert not readme_examples.same("0.015523938388818053 east", "0.01552393838881805 west")


PYCON = re.findall(r"```pycon\n(.*?)```", README, re.DOTALL)


@pytest.mark.parametrize("block", PYCON, ids=[f"python-{i}" for i in range(len(PYCON))])
def test_python_examples_run(block):
    test = doctest.DocTestParser().get_doctest(block, {}, "README", "README.md", 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.failures == 0 and runner.tries >= 5


def setup_commands():
    return re.findall(r"```sh\n(.*?)\n```", README.split("## Set up", 1)[1].split("\n## ", 1)[0], re.DOTALL)


def test_two_setup_commands_one_runs_the_demo_one_the_tests():
    demo, tests = setup_commands()
    assert demo.endswith("rotframe demo") and "pytest" in tests
    assert ". .venv/bin/activate" in demo and ". .venv/bin/activate" in tests  # one way, used consistently


def test_ci_runs_the_readme_test_command_verbatim():
    _demo, tests = setup_commands()
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert tests in ci.splitlines()


def _reader_environment(home: pathlib.Path) -> dict:
    """A reader's shell: no venv of ours active, our venv's bin not on PATH."""
    ours = os.path.dirname(sys.executable)
    path = os.pathsep.join(p for p in os.environ["PATH"].split(os.pathsep) if p and os.path.abspath(p) != ours)
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH", "COLUMNS")}
    env.update(PATH=path, HOME=str(home), NO_COLOR="1")
    env.setdefault("PIP_CACHE_DIR", os.path.expanduser("~/.cache/pip"))  # reuse downloads, not packages
    return env


def test_the_setup_command_works_in_a_fresh_clone(tmp_path):
    clone = tmp_path / "rotframe"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True, timeout=900)
    demo, _tests = setup_commands()
    script = (f"{demo} > demo.txt && echo \"found $(command -v rotframe)\" && rotframe --version && "
              "rotframe fall --height 100 --lat 45")
    done = subprocess.run(["bash", "-c", script], cwd=clone, capture_output=True, text=True, timeout=900,
                          env=_reader_environment(tmp_path))
    assert done.returncode == 0, done.stderr[-3000:]
    assert f"found {clone / '.venv' / 'bin' / 'rotframe'}" in done.stdout.splitlines()
    assert "north–south deflection" in done.stdout
    text = (clone / "demo.txt").read_text(encoding="utf-8")
    for label in ("mex61", "mex62", "mex63", "mex64", "mex65", "mex66", "mex170", "mln22", "Reich"):
        assert label in text


def test_the_readme_defines_each_models_g():
    """The spherical model's --g (the measured g at the site, so GM changes along a latitude
    sweep) was only in --help; plumb's --g (pure gravitation, another default) nowhere."""
    from rotframe import commands

    section = README.split("What `--g` means in each model:", 1)[1].split("\n\n", 2)[1]
    rows = {line.split("|")[1].strip(): line for line in section.splitlines() if line.startswith("| ")}
    sphere = next(line for name, line in rows.items() if name.startswith("spherical Earth"))
    assert "measured g at the site" in sphere and "GM" in sphere and "latitude sweep" in sphere
    plumb = next(line for name, line in rows.items() if "plumb" in name)
    assert "pure gravitation g₀" in plumb
    assert commands.get("plumb").option("g").default is None  # its default is computed: GM/R²
    uniform = next(line for name, line in rows.items() if "uniform g" in name)
    assert commands.get("fall").option("g").default in uniform
